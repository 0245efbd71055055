//! Chart 5.3.4: shadow maps, shadow volumes and shadow rays on one scene, error against time (section 5.3.3).
//!
//! `cargo run --release -p raytrace --example chart_shadows` writes
//! `out/raytrace/chart_shadows.svg`, `.csv` and `.png` (the six pictures:
//! exact, map 128² nearest, map 128² PCF, no bias, bias 1.5, volume z-fail).
//! The scene and the rendering are library code: `raytrace::figures::chart_shadows`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::chart_shadows::FIGURE)
}
