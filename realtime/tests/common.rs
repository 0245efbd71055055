//! What the tests share: the shipped meshes, loaded by the bench's rules.
#![allow(dead_code)]

use realtime::input::InputMesh;

/// A shipped mesh (`bunny`, `teapot-lowpoly`) from shading's assets.
pub fn shipped(name: &str) -> InputMesh {
    let path = format!(
        "{}/../shading/assets/{name}.obj",
        env!("CARGO_MANIFEST_DIR")
    );
    realtime::input::load(path).unwrap()
}

/// A unit icosphere with every vertex pushed in or out by up to `amplitude`, from `seed`.
pub fn noisy_sphere(subdivisions: u32, amplitude: f32, seed: u64) -> shading::mesh::Mesh {
    let mut sphere = shading::sphere::icosphere(subdivisions);
    sphere.normals = None;
    sphere.uvs = None;
    let mut random = lighting::random::SplitMix64::new(seed);
    for p in &mut sphere.positions {
        *p *= 1.0 + amplitude * (2.0 * random.next_f32() - 1.0);
    }
    sphere
}
