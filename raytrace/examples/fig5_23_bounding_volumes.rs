//! Fig. 5.23: common bounding volumes of one object: (a) a sphere, (b) an axis-aligned box, (c) a parallel 2n-hedron (k-DOP).
//!
//! `cargo run --release -p raytrace --example fig5_23_bounding_volumes` writes
//! `out/raytrace/fig5_23_bounding_volumes.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::fig5_23_bounding_volumes::FIGURE)
}
