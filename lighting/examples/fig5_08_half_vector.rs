//! Fig. 5.8: the half vector H, the normal of the mirror that would reflect L into V, and the angle γ between N and H.
//!
//! `cargo run -p lighting --example fig5_08_half_vector` writes
//! `out/lighting/fig5_08_half_vector.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::fig5_08_half_vector::FIGURE)
}
