//! Chart 5.6.6: PSNR of views re-projected from panoramas of four sizes against the true
//! renders as the viewer zooms in (panoramas 512 to 4096 texels round), and the time of a view re-projected or rasterized against
//! the scene's triangles.
//!
//! `cargo run --release -p realtime --example chart_panorama` writes
//! `out/realtime/chart_panorama.svg` and `.csv`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::chart_panorama::FIGURE)
}
