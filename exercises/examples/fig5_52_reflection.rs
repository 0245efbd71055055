//! Fig. 5.52 (exercise 7): the incident ray L meets the surface at P and leaves along the mirror direction R_r, with θ_i = θ_r.
//!
//! `cargo run -p exercises --example fig5_52_reflection` writes
//! `out/exercises/fig5_52_reflection.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&exercises::figures::fig5_52_reflection::FIGURE)
}
