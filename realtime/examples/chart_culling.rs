//! Chart 5.6.4: visibility culling along a camera path round and through the housing of
//! Fig. 5.44: triangles and objects drawn and frame times with no culling, back-face culling,
//! view-frustum culling, the PVS and the hierarchical z-buffer, each occlusion-culled frame
//! compared pixel by pixel with the frame drawn without it.
//!
//! `cargo run --release -p realtime --example chart_culling` writes
//! `out/realtime/chart_culling.svg`, `.csv` and `.md` (the table of the outside and inside views).
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::chart_culling::FIGURE)
}
