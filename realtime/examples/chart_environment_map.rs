//! Chart 5.6.5: the environment map's failure measured: PSNR of the reflection by a cube map,
//! a sphere map and a wall-corrected cube map against the traced reflection as the room comes
//! near, and against the cube face's size for a far room.
//!
//! `cargo run --release -p realtime --example chart_environment_map` writes
//! `out/realtime/chart_environment_map.svg` and `.csv`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::chart_environment_map::FIGURE)
}
