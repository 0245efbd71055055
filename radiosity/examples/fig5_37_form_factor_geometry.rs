//! Fig. 5.37: the geometry of a form factor: two patches, a small piece dA of each, their normals, the line r between them and its angles θ_i, θ_j to the normals.
//!
//! `cargo run -p radiosity --example fig5_37_form_factor_geometry` writes
//! `out/radiosity/fig5_37_form_factor_geometry.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&radiosity::figures::fig5_37_form_factor_geometry::FIGURE)
}
