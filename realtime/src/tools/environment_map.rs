//! `environment_map`: a mirror ball's reflection looked up in an environment map, beside the traced one.
//!
//! ```text
//! cargo run --release -p realtime --example environment_map -- --output DIR [--distance D] [--map cube|sphere] [--size N]
//! RESULT distance=<d> map=<cube|sphere> psnr_db=<x> ms_map=<y> ms_traced=<z>
//! ```
//!
//! Writes `DIR/envmap.png` (the view of the ball in the room of
//! [`crate::environment_map::room`], its reflection looked up in the map)
//! and `DIR/traced.png` (the same view, the reflected rays cast through the
//! room exactly). By default the room is 300 ball radii away, far enough
//! for the map; `psnr_db` is over the ball's pixels; the times are those of
//! shading the view each way (the map's own rendering is printed to
//! standard error).

use crate::environment_map::{MapKind, NEAREST_ROOM, compare};
use clap::{Parser, ValueEnum};
use std::path::PathBuf;

/// Which map.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Map {
    /// A cube map (six 90° views).
    Cube,
    /// A sphere map (the mirror ball's picture), resampled from the cube map.
    Sphere,
}

/// Parses the room's distance: a number of ball radii, at least [`NEAREST_ROOM`] (the camera
/// must be inside the room) and at most 100,000.
fn distance(text: &str) -> Result<f32, String> {
    let d: f32 = text
        .parse()
        .map_err(|_| format!("{text:?} is not a number"))?;
    if !(NEAREST_ROOM..=1e5).contains(&d) {
        return Err(format!("{d} is outside [{NEAREST_ROOM}, 100000]"));
    }
    Ok(d)
}

/// Renders a mirror ball's reflection by an environment map and by ray tracing.
#[derive(Debug, Parser)]
#[command(name = "environment_map", about)]
pub struct Args {
    /// The folder for `envmap.png` and `traced.png` (created if missing).
    #[arg(long)]
    pub output: PathBuf,
    /// How far the room's walls are from the ball's centre, in ball radii.
    #[arg(long, default_value = "300", value_parser = distance)]
    pub distance: f32,
    /// The map.
    #[arg(long, value_enum, default_value_t = Map::Cube)]
    pub map: Map,
    /// Texels along a cube face (the sphere map has twice as many).
    #[arg(long, default_value_t = 256, value_parser = clap::value_parser!(u32).range(4..=4096))]
    pub size: u32,
    /// Image width in pixels.
    #[arg(long, default_value_t = 400, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 300, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub height: u32,
}

/// Runs the tool and returns the `RESULT` line.
pub fn environment_map(args: Args) -> Result<String, String> {
    super::check_output_folder(&args.output)?;
    let kind = match args.map {
        Map::Cube => MapKind::Cube,
        Map::Sphere => MapKind::Sphere,
    };
    let c = compare(args.distance, kind, args.size, args.width, args.height);
    super::create_output_folder(&args.output)?;
    for (name, image) in [
        ("envmap.png", &c.map_image),
        ("traced.png", &c.traced_image),
    ] {
        lighting::output::write_srgb8_png(image, &args.output.join(name))
            .map_err(|e| e.to_string())?;
    }
    eprintln!(
        "map rendered in {:.1} ms; {} pixels of ball",
        c.seconds_build * 1e3,
        c.ball_pixels
    );
    Ok(format!(
        "RESULT distance={} map={} psnr_db={:.2} ms_map={:.3} ms_traced={:.3}",
        args.distance,
        match args.map {
            Map::Cube => "cube",
            Map::Sphere => "sphere",
        },
        c.psnr,
        c.seconds_map * 1e3,
        c.seconds_traced * 1e3
    ))
}
