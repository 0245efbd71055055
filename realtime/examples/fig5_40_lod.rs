//! Fig. 5.40 with our own model: four levels of detail of the bunny, (a) side by side at one
//! size, where the differences are plain, and (b) each at the distance where the selector
//! first picks it, where they are hard to see.
//!
//! The levels are the standard chain's first four (full, 1/2, 1/4, 1/8 of the triangles, by
//! quadric collapse with optimal placement), as the chapter's football has 4348, 2425, 1326
//! and 705 triangles. In (b) level `i` stands at the distance where its Hausdorff error
//! projects to 1 pixel (so the selector switches to it there); the figure checks that the
//! selector picks that level there, and measures each panel's difference to the full model
//! drawn at the same distance.
//!
//! `cargo run --release -p realtime --example fig5_40_lod` writes
//! `out/realtime/fig5_40_lod.png` (top row (a), bottom row (b)).
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::fig5_40_lod::FIGURE)
}
