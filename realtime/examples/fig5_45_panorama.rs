//! Fig. 5.45 in small: a hall's cylindrical panorama with its hot spots, views re-projected
//! from it (pan, tilt within the cylinder, zoom, a hot spot followed to the next node) beside
//! the true renders of the same views.
//!
//! `cargo run --release -p realtime --example fig5_45_panorama` writes
//! `out/realtime/fig5_45_panorama.png`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::fig5_45_panorama::FIGURE)
}
