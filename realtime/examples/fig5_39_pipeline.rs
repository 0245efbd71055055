//! Fig. 5.39: the graphics pipeline, drawn from the stage list of [`crate::pipeline`], with one
//! measured frame's counters and times under each stage.
//!
//! The frame is a 6 × 6 field of bunnies (each at the level of detail its
//! projected error allows) at 640 × 480, seen from one end: stage 1 drops
//! the bunnies outside the view and picks levels, stage 2 the back faces,
//! stage 3 writes the G-buffer, stage 4 lights it, stage 5 encodes it.
//!
//! `cargo run --release -p realtime --example fig5_39_pipeline` writes
//! `out/realtime/fig5_39_pipeline.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::fig5_39_pipeline::FIGURE)
}
