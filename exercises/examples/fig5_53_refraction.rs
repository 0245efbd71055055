//! Fig. 5.53 (exercise 8): the incident ray L in medium 1 (η1) bends into medium 2 (η2) along R_t, by Snell's law.
//!
//! `cargo run -p exercises --example fig5_53_refraction` writes
//! `out/exercises/fig5_53_refraction.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&exercises::figures::fig5_53_refraction::FIGURE)
}
