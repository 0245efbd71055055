//! Fig. 5.10: Whitted's model at a point P of glass: the mirror direction r and the transmitted direction t of the view ray.
//!
//! `cargo run -p lighting --example fig5_10_reflection_transmission` writes
//! `out/lighting/fig5_10_reflection_transmission.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::fig5_10_reflection_transmission::FIGURE)
}
