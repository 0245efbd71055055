//! Fig. 5.24: the Utah teapot, ray traced (section 5.3).
//!
//! Extends `fig5_17_glass_and_mirror` from spheres to a triangle mesh: the
//! stage comes from the scene file `raytrace/assets/teapot_floor.json` (a
//! checkered floor, two point lights, 3 × 3 supersampling, MAXDEPTH 6), and
//! the teapot is added here: Newell's 32 Bezier patches, tessellated by the
//! shading crate (`shading::teapot::teapot`) at 12 × 12 quads per patch
//! (9 216 triangles, with the patches' exact normals at the vertices), scaled
//! by one half, turned and set on the floor, and wrapped in a
//! `TriangleMesh`, whose bounding volume hierarchy lets each ray test a
//! few dozen boxes and triangles instead of 9 216. The material is a glazed
//! red ceramic: a sharp Blinn-Phong highlight and a mirror ray of weight
//! ks = 0.2.
//!
//! What to look for: the checker reflected in the body, bent by its curves;
//! the lid, the handle and the spout reflected in the body (inter-reflection
//! needs MAXDEPTH > 2); the teapot's hard shadows on the floor and the
//! spout's and handle's shadows on the body; smooth shading from the
//! interpolated normals inside the outline, and an outline that is a
//! polygon only if you look very closely.
//!
//! `cargo run --release -p raytrace --example fig5_24_teapot`
//! writes `out/raytrace/fig5_24_teapot.png`.
//!
//! The scene and the rendering are library code: `raytrace::figures::fig5_24_teapot`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::fig5_24_teapot::FIGURE)
}
