//! Chart 5.6.2: a field of 400 bunnies, drawn at full detail and with levels of detail chosen by
//! projected error: the frame rate against the chapter's thresholds, and the image error.
//!
//! 20 × 20 bunnies (one model, its standard chain of six levels from 3674 down to 114
//! triangles) stand on a grid receding from a camera at 640 × 480. Full detail sends about
//! a million triangles after frustum culling; with a pixel budget of 1 px most bunnies are far
//! enough for a coarse level. Each setting is timed over 9 frames after 2 warm-up frames
//! (median; the machine's load shows in the times, not in the counts). The image error is the
//! RMS difference of the 8-bit sRGB images to the full-detail frame, and the share of pixels
//! that differ by more than 8/255 in some channel.
//!
//! `cargo run --release -p realtime --example chart_lod_frame_rate` writes
//! `out/realtime/chart_lod_frame_rate.svg` and `.csv` (columns `method,param,error,seconds`:
//! error = image RMS difference, seconds = median frame time; then
//! `triangles,fps,threshold,pixels_off`), and the frames `lod_field_full.png`,
//! `lod_field_lod.png` (1 px) and `lod_field_difference.png` (|difference| × 4).
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::chart_lod_frame_rate::FIGURE)
}
