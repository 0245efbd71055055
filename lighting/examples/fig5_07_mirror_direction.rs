//! Fig. 5.7: computing the mirror direction: L + R = 2S (5.8), S = (N·L)N (5.9), R = 2(N·L)N − L (5.10).
//!
//! `cargo run -p lighting --example fig5_07_mirror_direction` writes
//! `out/lighting/fig5_07_mirror_direction.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::fig5_07_mirror_direction::FIGURE)
}
