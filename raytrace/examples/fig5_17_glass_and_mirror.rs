//! Fig. 5.17: a glass and a mirror, ray traced by Whitted's method (section 5.3.2).
//!
//! The scene file `raytrace/assets/glass_and_mirror.json`: a mirror sphere
//! (ks = 0.8, back left) and a glass sphere (kt = 0.9, ks = 0.1, η = 1.5,
//! front right) over a checkered floor, lit by two point lights, 3 × 3
//! supersampling, MAXDEPTH 8. What to look for:
//!
//! - the mirror shows the floor, the sky and the glass sphere, and its own
//!   highlights of both lights;
//! - the glass sphere bends the checker behind it and turns it upside down
//!   (it is a thick lens), with a faint ks reflection on top; where a ray
//!   inside the glass meets the surface beyond the critical angle the tracer
//!   follows the totally reflected ray instead (in a sphere that a ray
//!   entered this happens only by rounding, at the rim);
//! - both spheres cast hard shadows from both lights: the scene files'
//!   convention lets the glass block shadow rays like any other object.
//!
//! `fig5_18_ray_casting` renders the same file with MAXDEPTH 1.
//!
//! `cargo run --release -p raytrace --example fig5_17_glass_and_mirror`
//! writes `out/raytrace/fig5_17_glass_and_mirror.png`.
//!
//! The scene and the rendering are library code: `raytrace::figures::fig5_17_glass_and_mirror`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::fig5_17_glass_and_mirror::FIGURE)
}
