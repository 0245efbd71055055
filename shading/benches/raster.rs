//! The rasterizer on the benchmark scene of `shared/bench/raster.md`: the
//! 16×16 Bezier teapot (16,384 triangles) at 640×480 and 1920×1080, one
//! frame = clear, vertex stage, draw with per-pixel Blinn-Phong into RGBA8.
//!
//! ```text
//! cargo bench -p shading --bench raster
//! ```
//!
//! The camera follows raster.md's rule in `f32` (the benchmark's own numbers
//! are in double; the image differs by rounding only). Each size is measured
//! on one thread and on all cores.

use criterion::{Criterion, criterion_main};
use glam::{Mat4, Vec3};
use shading::camera::{look_at, perspective};
use shading::clip::ClipVertex;
use shading::mesh::Mesh;
use shading::raster::{FrameBuffer, Rasterizer};

/// The benchmark's camera for the y-up teapot: (eye, view-projection).
fn bench_camera(mesh: &Mesh, width: u32, height: u32) -> (Vec3, Mat4) {
    let lo = mesh
        .positions
        .iter()
        .fold(Vec3::splat(f32::MAX), |a, &p| a.min(p));
    let hi = mesh
        .positions
        .iter()
        .fold(Vec3::splat(f32::MIN), |a, &p| a.max(p));
    let c = (lo + hi) * 0.5;
    // The teapot is y up here: raster.md's z-up view o = (1, −2, 1) turned, (x, y, z) → (x, z, −y).
    let up = Vec3::Y;
    let o = Vec3::new(1.0, 1.0, 2.0).normalize();
    let f = -o;
    let r = f.cross(up).normalize();
    let v = r.cross(f);
    let t = 0.363_970_23_f32; // tan 20°
    let aspect = width as f32 / height as f32;
    let tf = 0.9 * t;
    let d = mesh
        .positions
        .iter()
        .map(|&p| {
            let q = p - c;
            (q.dot(o) + q.dot(r).abs() / (tf * aspect)).max(q.dot(o) + q.dot(v).abs() / tf)
        })
        .fold(0.0f32, f32::max);
    let eye = c + o * d;
    let radius = 0.5 * (hi - lo).length();
    let near = (d - radius).max(0.01 * d);
    let far = d + radius;
    let m = perspective(40f32.to_radians(), aspect, near, far) * look_at(eye, c, up);
    (eye, m)
}

struct Scene {
    mesh: Mesh,
    normals: Vec<Vec3>,
    eye: Vec3,
    light: Vec3,
    view_projection: Mat4,
}

fn scene(width: u32, height: u32) -> Scene {
    let mesh = shading::teapot::teapot(16);
    let normals = mesh.normals.clone().expect("the teapot has normals");
    let (eye, view_projection) = bench_camera(&mesh, width, height);
    // Light above and to the left of the camera: eye + D·(−0.5 R + 0.5 V).
    let lo = mesh
        .positions
        .iter()
        .fold(Vec3::splat(f32::MAX), |a, &p| a.min(p));
    let hi = mesh
        .positions
        .iter()
        .fold(Vec3::splat(f32::MIN), |a, &p| a.max(p));
    let centre = (lo + hi) * 0.5;
    let f = (centre - eye).normalize();
    let r = f.cross(Vec3::Y).normalize();
    let v = r.cross(f);
    let d = (eye - centre).length();
    let light = eye + (r * -0.5 + v * 0.5) * d;
    Scene {
        mesh,
        normals,
        eye,
        light,
        view_projection,
    }
}

/// One frame, as raster.md times it.
fn frame(
    scene: &Scene,
    image: &mut FrameBuffer<[u8; 4]>,
    vertices: &mut Vec<ClipVertex<(Vec3, Vec3)>>,
) {
    const KD: Vec3 = Vec3::new(0.80, 0.50, 0.25);
    const KS: Vec3 = Vec3::new(0.50, 0.50, 0.50);
    image.clear([26, 26, 31, 255]);
    vertices.clear();
    vertices.extend(
        scene
            .mesh
            .positions
            .iter()
            .zip(&scene.normals)
            .map(|(&p, &n)| ClipVertex {
                position: scene.view_projection * p.extend(1.0),
                varying: (p, n),
            }),
    );
    Rasterizer::default().draw(image, vertices, &scene.mesh.triangles, |f| {
        let (p, n) = f.varying;
        let n = n.normalize();
        let l = (scene.light - p).normalize();
        let v = (scene.eye - p).normalize();
        let h = (l + v).normalize();
        let ndl = n.dot(l).max(0.0);
        let spec = if ndl > 0.0 {
            n.dot(h).max(0.0).powi(64)
        } else {
            0.0
        };
        let c = (KD * (0.15 + ndl) + KS * spec).clamp(Vec3::ZERO, Vec3::ONE) * 255.0;
        let c = c.round();
        Some([c.x as u8, c.y as u8, c.z as u8, 255])
    });
}

fn bench_teapot(criterion: &mut Criterion) {
    let all = std::thread::available_parallelism().map_or(1, |n| n.get());
    for (width, height) in [(640, 480), (1920, 1080)] {
        let scene = scene(width, height);
        let mut image = FrameBuffer::new(width, height, [0u8; 4]);
        let mut vertices = Vec::new();
        for threads in [1, all] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            criterion.bench_function(
                &format!("teapot-bpt16 {width}x{height} threads={threads}"),
                |b| b.iter(|| pool.install(|| frame(&scene, &mut image, &mut vertices))),
            );
        }
        let covered = image
            .pixels()
            .iter()
            .filter(|&&p| p != [26, 26, 31, 255])
            .count();
        println!("teapot-bpt16 {width}x{height}: {covered} pixels covered");
    }
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::bench_teapot;
    criterion::criterion_group!(benches, bench_teapot);
}
criterion_main!(groups::benches);
