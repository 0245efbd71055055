//! `occlusion_culling`: the housing of Fig. 5.44 drawn with and without occlusion culling.
//!
//! ```text
//! cargo run --release -p realtime --example occlusion_culling -- --output DIR [--view inside|outside] [--method pvs|hzb]
//! RESULT objects=<n> triangles_drawn_with=<a> triangles_drawn_without=<b> ms_with=<x> ms_without=<y>
//! ```
//!
//! Writes `DIR/with_culling.png` and `DIR/without_culling.png`, the same
//! view drawn with the chosen occlusion culling and without it (both with
//! back-face and view-frustum culling, the pipeline's default), which must
//! be the same image. `objects` counts the scene's objects; the
//! triangles are those drawn (after back-face culling); the times are the
//! median of `--frames` frames after a warm-up. The PVS of the eye's cell
//! is built first (its rays and time are printed to standard error).

use crate::figures::{culling_settings, median_frame};
use crate::housing::Housing;
use crate::pipeline::Occlusion;
use crate::pvs::PvsSettings;
use clap::{Parser, ValueEnum};
use std::path::PathBuf;
use std::time::Instant;

/// Which view of the housing.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum View {
    /// From inside a corner compartment.
    Inside,
    /// From outside, above a corner.
    Outside,
}

/// Which occlusion culling.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// The potentially visible set of the eye's cell, computed ahead of time.
    Pvs,
    /// Occlusion queries against a hierarchical z-buffer of the walls.
    Hzb,
}

/// Draws the housing of Fig. 5.44 with and without occlusion culling.
#[derive(Debug, Parser)]
#[command(name = "occlusion_culling", about)]
pub struct Args {
    /// The folder for `with_culling.png` and `without_culling.png` (created if missing).
    #[arg(long)]
    pub output: PathBuf,
    /// The view.
    #[arg(long, value_enum, default_value_t = View::Inside)]
    pub view: View,
    /// The occlusion culling.
    #[arg(long, value_enum, default_value_t = Method::Pvs)]
    pub method: Method,
    /// Image width in pixels.
    #[arg(long, default_value_t = 640, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 480, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub height: u32,
    /// Frames timed for each way (the median is printed).
    #[arg(long, default_value_t = 9, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub frames: u32,
    /// Where the meshes of the parts are (bunny.obj, teapot-lowpoly.obj): shading's assets by default.
    #[arg(long)]
    pub assets: Option<PathBuf>,
}

/// Runs the tool and returns the `RESULT` line.
pub fn occlusion_culling(args: Args) -> Result<String, String> {
    super::check_output_folder(&args.output)?;
    let assets = match &args.assets {
        Some(dir) => dir.clone(),
        None => lighting::output::assets_dir("shading").map_err(|e| e.to_string())?,
    };
    let load = |name: &str| {
        crate::input::load(assets.join(name))
            .map(|m| m.mesh)
            .map_err(|e| e.to_string())
    };
    let housing = Housing::new(&[load("bunny.obj")?, load("teapot-lowpoly.obj")?]);
    let aspect = args.width as f32 / args.height as f32;
    let camera = match args.view {
        View::Inside => Housing::inside_camera(aspect),
        View::Outside => Housing::outside_camera(aspect),
    };
    let start = Instant::now();
    // Only the eye's cell is needed for one view (`chart_culling` builds and times them all).
    let pvs = (args.method == Method::Pvs)
        .then(|| housing.build_pvs_for(&PvsSettings::default(), &[camera.look_from]));
    let build = start.elapsed().as_secs_f64();
    let occlusion = match &pvs {
        Some(pvs) => Occlusion::Pvs(pvs),
        None => Occlusion::HierarchicalZ(&housing.occluders),
    };
    let settings = culling_settings();
    let frames = args.frames as usize;
    let (w, h) = (args.width, args.height);
    let (with, with_image) =
        median_frame(&housing.scene, &camera, &settings, occlusion, frames, w, h);
    let (without, without_image) = median_frame(
        &housing.scene,
        &camera,
        &settings,
        Occlusion::Off,
        frames,
        w,
        h,
    );
    let differ = with_image
        .pixels()
        .zip(without_image.pixels())
        .filter(|(a, b)| a != b)
        .count();
    super::create_output_folder(&args.output)?;
    let png = |name: &str, image: &image::RgbImage| {
        lighting::output::write_srgb8_png(image, &args.output.join(name)).map_err(|e| e.to_string())
    };
    png("with_culling.png", &with_image)?;
    png("without_culling.png", &without_image)?;
    if let Some(pvs) = &pvs {
        eprintln!(
            "PVS of the eye's cell (of {}): {} rays, built in {build:.2} s; all cells take {} bytes",
            pvs.grid.cell_count(),
            pvs.rays_cast,
            pvs.memory_bytes()
        );
    }
    eprintln!(
        "objects drawn with {} without {}; pixels that differ: {differ}",
        with.objects_drawn(),
        without.objects_drawn()
    );
    Ok(format!(
        "RESULT objects={} triangles_drawn_with={} triangles_drawn_without={} ms_with={:.3} ms_without={:.3}",
        housing.scene.objects.len(),
        with.triangles_drawn(),
        without.triangles_drawn(),
        with.seconds() * 1e3,
        without.seconds() * 1e3
    ))
}
