//! `view_interpolation`: the middle view of two rendered views with depth, beside the true render.
//!
//! ```text
//! cargo run --release -p realtime --example view_interpolation -- --output DIR [--baseline B]
//! RESULT baseline=<b> psnr_db=<x> holes_filled=<n> ms_interpolated=<y> ms_rendered=<z>
//! ```
//!
//! Renders the room of blocks ([`crate::view_interpolation::blocks_room`])
//! from two cameras `B` apart (0.5 by default), makes the view half-way
//! between them by forward warping, filling from the other view and a
//! simple fill, and writes it as `DIR/interpolated.png` beside the true
//! render of that view, `DIR/truth.png` (both 8-bit sRGB, the same size).
//! `holes_filled` counts the pixels neither view saw; the times are those
//! of interpolating and of rendering the middle view.

use crate::view_interpolation::{camera_at, interpolate};
use clap::Parser;
use std::path::PathBuf;
use std::time::Instant;

/// Parses the baseline: a distance in (0, 20] (the room is 16 wide).
fn baseline(text: &str) -> Result<f32, String> {
    let b: f32 = text
        .parse()
        .map_err(|_| format!("{text:?} is not a number"))?;
    if !(b > 0.0 && b <= 20.0) {
        return Err(format!("{b} is outside (0, 20]"));
    }
    Ok(b)
}

/// Interpolates the view between two rendered views with depth.
#[derive(Debug, Parser)]
#[command(name = "view_interpolation", about)]
pub struct Args {
    /// The folder for `interpolated.png` and `truth.png` (created if missing).
    #[arg(long)]
    pub output: PathBuf,
    /// The distance between the two reference cameras.
    #[arg(long, default_value = "0.5", value_parser = baseline)]
    pub baseline: f32,
    /// Image width in pixels.
    #[arg(long, default_value_t = 480, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 360, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub height: u32,
}

/// Runs the tool and returns the `RESULT` line.
pub fn view_interpolation(args: Args) -> Result<String, String> {
    super::check_output_folder(&args.output)?;
    let scene = crate::view_interpolation::blocks_room();
    let (w, h) = (args.width, args.height);
    let aspect = w as f32 / h as f32;
    let a = scene.render(&camera_at(-0.5 * args.baseline, aspect), w, h);
    let b = scene.render(&camera_at(0.5 * args.baseline, aspect), w, h);
    let target = camera_at(0.0, aspect);
    let start = Instant::now();
    let interpolated = interpolate(&a, &b, &target, 0.5, w, h);
    let ms_interpolated = start.elapsed().as_secs_f64() * 1e3;
    let start = Instant::now();
    let truth = scene.render(&target, w, h);
    let ms_rendered = start.elapsed().as_secs_f64() * 1e3;
    let image = lighting::output::to_srgb8(&interpolated.image);
    let truth = truth.to_rgb8();
    let psnr = crate::image_error::psnr(&image, &truth, None);
    super::create_output_folder(&args.output)?;
    for (name, image) in [("interpolated.png", &image), ("truth.png", &truth)] {
        lighting::output::write_srgb8_png(image, &args.output.join(name))
            .map_err(|e| e.to_string())?;
    }
    Ok(format!(
        "RESULT baseline={} psnr_db={psnr:.2} holes_filled={} ms_interpolated={ms_interpolated:.3} ms_rendered={ms_rendered:.3}",
        args.baseline, interpolated.holes_after_merge
    ))
}
