//! Fig. 5.2: a matte surface reflects the light it receives equally in all directions.
//!
//! `cargo run -p lighting --example fig5_02_diffuse_scattering` writes
//! `out/lighting/fig5_02_diffuse_scattering.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::fig5_02_diffuse_scattering::FIGURE)
}
