//! Chart 5.6.8: error against time per view of environment maps, panoramas and view
//! interpolation, each beside the traced or rasterized view it replaces.
//!
//! `cargo run --release -p realtime --example chart_image_based` writes
//! `out/realtime/chart_image_based.svg` and `.csv`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::chart_image_based::FIGURE)
}
