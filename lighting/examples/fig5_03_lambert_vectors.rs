//! Fig. 5.3: Lambert's diffuse reflection at a point A: the normal N, the direction L to the light and the angle α.
//!
//! `cargo run -p lighting --example fig5_03_lambert_vectors` writes
//! `out/lighting/fig5_03_lambert_vectors.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::fig5_03_lambert_vectors::FIGURE)
}
