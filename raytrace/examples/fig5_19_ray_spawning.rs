//! Fig. 5.19: the rays one pixel spawns: the primary ray, and at each hit a shadow ray per light, a reflected and a transmitted ray.
//!
//! `cargo run --release -p raytrace --example fig5_19_ray_spawning` writes
//! `out/raytrace/fig5_19_ray_spawning.svg` and the tree as JSON,
//! `out/raytrace/fig5_19_ray_tree.json`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::fig5_19_ray_spawning::FIGURE)
}
