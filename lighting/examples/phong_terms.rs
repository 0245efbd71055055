//! The three terms of the Phong model of one sphere, side by side and summed (Eqs. 5.1, 5.3, 5.7, 5.12).
//!
//! Left to right: the ambient term `K_a·I_a·C`, the diffuse term
//! `I_l·K_d·C·max(0, N·L)`, the specular term `I_l·K_s·max(0, R·V)^n`, and
//! their sum, which is what `fig5_09_phong` shows. The sum is computed by
//! `local_illumination` and the terms by the term functions, so the image
//! also shows that Eq. (5.12) is exactly the sum of its parts.
//!
//! `cargo run --release -p lighting --example phong_terms` writes
//! `out/lighting/phong_terms.png`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::phong_terms::FIGURE)
}
