//! Fig. 5.42: a triangle strip (a row of four quads) and a triangle fan (five triangles round
//! one vertex) as the crate's stripifier sends them: vertices numbered V1 V2 … in the order
//! sent, arrows from each to the next, each triangle numbered in the order drawn; under each
//! panel the vertices sent against a triangle list's 3m.
//!
//! `cargo run --release -p realtime --example fig5_42_strips_and_fans` writes
//! `out/realtime/fig5_42_strips_and_fans.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::fig5_42_strips_and_fans::FIGURE)
}
