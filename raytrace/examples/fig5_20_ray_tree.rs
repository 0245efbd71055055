//! Fig. 5.20: the ray tree of Fig. 5.19's pixel: every ray an edge, every hit a node.
//!
//! `cargo run --release -p raytrace --example fig5_20_ray_tree` writes
//! `out/raytrace/fig5_20_ray_tree.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::fig5_20_ray_tree::FIGURE)
}
