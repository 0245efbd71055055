//! Fig. 5.15: Phong shading interpolates normals: between the vertices P_A and P_B, the points P1, P2, P3 get normals interpolated from theirs.
//!
//! `cargo run -p shading --example fig5_15_normal_interpolation` writes
//! `out/shading/fig5_15_normal_interpolation.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&shading::figures::fig5_15_normal_interpolation::FIGURE)
}
