//! Fig. 5.43 with our own models: the bunny and the low-poly teapot as strips, fans and lone
//! triangles, each object in its own colour, with the chapter's counts.
//!
//! Strips get pale random colours, fans are drawn in shades of white and lone triangles in
//! dark red, so a student can see where the stripifier found long runs (the teapot's regular
//! rows) and where it gave up (the bunny's irregular spots). The measured line gives the
//! chapter's three numbers for each mesh: triangles, vertices sent and objects, and the two
//! ratios the chapter quotes (about 2/5 of the vertices, about 1/9 of the objects).
//!
//! `cargo run --release -p realtime --example fig5_43_strips` writes
//! `out/realtime/fig5_43_strips.png`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::fig5_43_strips::FIGURE)
}
