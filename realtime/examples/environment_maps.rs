//! Extra 5.6.1: a room's cube map and sphere map, and a mirror ball's reflection looked up in
//! them beside the traced one, for a far room (right) and a near one (walls and pillars
//! misplaced), with the parallax-corrected cube map as the remedy for the walls.
//!
//! `cargo run --release -p realtime --example environment_maps` writes
//! `out/realtime/environment_maps.png`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::environment_maps::FIGURE)
}
