//! Chart 5.6.7: view interpolation's PSNR against the true middle view as the baseline grows,
//! two views beside a row of four (the remedy), the times, and a strip of the images.
//!
//! `cargo run --release -p realtime --example chart_view_interpolation` writes
//! `out/realtime/chart_view_interpolation.svg`, `.csv` and `.png`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::chart_view_interpolation::FIGURE)
}
