//! Fig. 5.5: a specular highlight: the bright spot a shiny sphere shows near the mirror direction of the light.
//!
//! `cargo run --release -p lighting --example fig5_05_highlight` writes
//! `out/lighting/fig5_05_highlight.png`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::fig5_05_highlight::FIGURE)
}
