//! Fig. 5.6: specular reflection: (a) an ideal mirror, (b) a glossy surface whose reflection spreads about R.
//!
//! `cargo run -p lighting --example fig5_06_specular_vectors` writes
//! `out/lighting/fig5_06_specular_vectors.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::fig5_06_specular_vectors::FIGURE)
}
