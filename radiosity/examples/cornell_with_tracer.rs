//! Extra 5.5.2: radiosity and ray tracing together: a mirror and a glass sphere in the Cornell box.
//!
//! The chapter ends by combining the two methods: radiosity for the light
//! that diffuse surfaces exchange (it does not depend on the viewer),
//! ray tracing for the mirror reflection and refraction that radiosity
//! cannot carry (they do). This example runs both passes.
//!
//! 1. *Diffuse pass.* The box's patches (45 mm, as `fig5_36_cornell_box`)
//!    plus the two spheres, each an icosphere of 320 triangles. The spheres
//!    take part only as black bodies (ρ = 0): they block light and cast
//!    soft shadows, but the light they would send on by mirror reflection
//!    or refraction (caustics) is left out, as in the simplest two-pass
//!    method. Form factors by the hemicube at N = 64, Gauss-Seidel.
//! 2. *View pass.* Whitted's tracer (`raytrace::tracer`) from the file's
//!    camera. A ray that hits a wall, the floor, the ceiling, a block or the
//!    light takes the radiosity there as its colour: a `HitHook` asks the
//!    `RadiosityField` for the radiance `B/π` interpolated from the vertex
//!    radiosities at the hit point, and the material (`Ka = 1`, no lights,
//!    ambient 1) returns it unchanged. A ray that hits a sphere is reflected
//!    (the mirror, `k_r = 0.9`) or refracted (the glass, `η = 1.5`,
//!    `k_t = 0.9`, `k_r = 0.1`) and continues, so the spheres show the
//!    radiosity-lit box reflected and refracted, and no shadow rays are
//!    traced at all.
//!
//! `cargo run --release -p radiosity --example cornell_with_tracer` writes
//! `out/radiosity/cornell_with_tracer.png` and prints the time of each stage.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&radiosity::figures::cornell_with_tracer::FIGURE)
}
