//! Chart 5.6.8: speed against accuracy of the image-based methods of 5.6.2, each beside the
//! geometric method it replaces, on one log-log chart.
//!
//! Every point is one view: its RMS error in 8-bit levels against the true
//! image (the traced reflection over the mirror ball, the rendered view)
//! and its time, the median of [`TIMED_RUNS`] runs on a shared machine
//! (2 cores). The exact methods (traced reflection, rasterized views) are
//! drawn at the chart's floor with "(0)".
//!
//! - environment map (`room` 300 ball radii away, 400 × 300): the cube map
//!   at faces of 64, 256 and 1024 texels, the sphere map, the corrected
//!   cube map; against the reflection traced through the room's boxes;
//! - panorama (the hall, 320 × 240, 60°): panoramas 512 to 4096 texels
//!   round, re-projected; against the view rasterized;
//! - view interpolation (the room of blocks, 320 × 240): baselines 0.5, 2
//!   and 4; against the view rasterized.
//!
//! The maps' and panoramas' build time is not in a view's time (it is paid
//! once: Charts 5.6.5 and 5.6.6 give it). In scenes this small the
//! geometric method is about as fast as the image: what the image saves
//! grows with the scene (Chart 5.6.6's second panel).
//!
//! `cargo run --release -p realtime --example chart_image_based` writes
//! `out/realtime/chart_image_based.svg` and `.csv` (columns `method,param,error,seconds`).

use crate::environment_map::{
    CubeMap, LocalCubeMap, MirrorBall, MirrorView, SphereMap, TracedReflection, mirror_camera, room,
};
use crate::image_error::mean_squared_error;
use crate::panorama::{HALL_NODES, Panorama, PanoramaSettings, ViewDirection, hall};
use crate::view_interpolation::{blocks_room, camera_at, interpolate};
use lighting::chart::{Measurement, plot_error_vs_seconds, write_csv};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "chart_image_based",
    label: "Chart 5.6.8",
    caption: "Speed against accuracy of the image-based methods, one view each: RMS error \
    against the true image and time (median of 5 runs) of a mirror ball's reflection looked up \
    in environment maps of several sizes against the traced reflection, of views re-projected \
    from panoramas of several sizes against the rasterized view, and of views interpolated \
    across several baselines against the rasterized view. The exact methods sit at the floor, \
    marked (0). The build of the maps and panoramas is paid once and is not counted.",
    render,
};

/// Timed runs per point.
pub const TIMED_RUNS: usize = 5;

/// The median time of [`TIMED_RUNS`] runs of `work`, and its last result.
fn timed<T>(mut work: impl FnMut() -> T) -> (T, f64) {
    let mut samples = Vec::with_capacity(TIMED_RUNS);
    let mut last = None;
    for _ in 0..TIMED_RUNS {
        let start = Instant::now();
        last = Some(work());
        samples.push(start.elapsed().as_secs_f64());
    }
    (
        last.expect("TIMED_RUNS > 0"),
        crate::tools::median(&mut samples),
    )
}

/// The RMS difference in 8-bit levels (over `mask`'s pixels, or all).
fn rms(a: &image::RgbImage, b: &image::RgbImage, mask: Option<&[bool]>) -> f64 {
    mean_squared_error(a, b, mask).unwrap_or(0.0).sqrt()
}

/// Writes the chart and its CSV into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut rows = Vec::new();

    // Environment maps.
    let (w, h) = (400, 300);
    let distance = 300.0;
    let scene = room(distance);
    let ball = MirrorBall::default();
    let camera = mirror_camera(distance, w as f32 / h as f32);
    let view = MirrorView::new(&scene, ball, &camera, w, h);
    let mask = view.ball_mask(&scene);
    let (traced, seconds) = timed(|| view.shade(&scene, &TracedReflection { scene: &scene }));
    let traced = lighting::output::to_srgb8(&traced);
    rows.push(Measurement::new("reflection traced", "", 0.0, seconds));
    for size in [64u32, 256, 1024] {
        let cube = CubeMap::render(&scene, ball.centre, size, 0.25 * distance, 4.0 * distance);
        let (image, seconds) = timed(|| view.shade(&scene, &cube));
        let e = rms(&lighting::output::to_srgb8(&image), &traced, Some(&mask));
        rows.push(Measurement::new("cube map", size.to_string(), e, seconds));
        if size == 256 {
            let sphere =
                SphereMap::from_cube_map(&cube, camera.look_at - camera.look_from, 2 * size);
            let (image, seconds) = timed(|| view.shade(&scene, &sphere));
            let e = rms(&lighting::output::to_srgb8(&image), &traced, Some(&mask));
            rows.push(Measurement::new("sphere map", "512", e, seconds));
            let local = LocalCubeMap {
                map: &cube,
                proxy: shading::mesh::Bounds {
                    min: glam::Vec3::splat(-distance),
                    max: glam::Vec3::splat(distance),
                },
            };
            let (image, seconds) = timed(|| view.shade(&scene, &local));
            let e = rms(&lighting::output::to_srgb8(&image), &traced, Some(&mask));
            rows.push(Measurement::new("cube map, corrected", "256", e, seconds));
        }
    }

    // Panoramas.
    let (w, h) = (320, 240);
    let aspect = w as f32 / h as f32;
    let hall = hall();
    let direction = ViewDirection {
        pan: 1.5,
        tilt: 0.0,
        vfov: 60.0,
    };
    let hall_camera = direction.camera(HALL_NODES[0], aspect);
    let (truth, seconds) = timed(|| hall.render(&hall_camera, w, h).to_rgb8());
    rows.push(Measurement::new("panorama: rasterized", "", 0.0, seconds));
    for width in [512u32, 1024, 2048, 4096] {
        let p = Panorama::render(
            &hall,
            HALL_NODES[0],
            &PanoramaSettings {
                width,
                ..PanoramaSettings::default()
            },
        );
        let (image, seconds) = timed(|| p.reproject(&direction, w, h));
        let e = rms(&lighting::output::to_srgb8(&image), &truth, None);
        rows.push(Measurement::new(
            "panorama re-projected",
            width.to_string(),
            e,
            seconds,
        ));
    }

    // View interpolation.
    let blocks = blocks_room();
    let target = camera_at(0.0, aspect);
    let (truth, seconds) = timed(|| blocks.render(&target, w, h).to_rgb8());
    rows.push(Measurement::new("view: rasterized", "", 0.0, seconds));
    for baseline in [0.5f32, 2.0, 4.0] {
        let a = blocks.render(&camera_at(-0.5 * baseline, aspect), w, h);
        let b = blocks.render(&camera_at(0.5 * baseline, aspect), w, h);
        let (i, seconds) = timed(|| interpolate(&a, &b, &target, 0.5, w, h));
        let e = rms(&lighting::output::to_srgb8(&i.image), &truth, None);
        rows.push(Measurement::new(
            "view interpolated",
            baseline.to_string(),
            e,
            seconds,
        ));
    }

    let csv = out_dir.join("chart_image_based.csv");
    write_csv(&csv, &rows)?;
    let svg = out_dir.join("chart_image_based.svg");
    plot_error_vs_seconds(
        &svg,
        "Image-based methods: error against time per view",
        "time per view (median of 5)",
        "RMS error against the true image (8-bit levels)",
        &rows,
    )?;
    let find = |method: &str, param: &str| {
        rows.iter()
            .find(|r| r.method == method && r.param == param)
            .map_or((f64::NAN, f64::NAN), |r| (r.error, r.seconds * 1e3))
    };
    let (cube_e, cube_ms) = find("cube map", "256");
    let (_, traced_ms) = find("reflection traced", "");
    let (pano_e, pano_ms) = find("panorama re-projected", "2048");
    let (_, hall_ms) = find("panorama: rasterized", "");
    let (vi_e, vi_ms) = find("view interpolated", "0.5");
    let (_, blocks_ms) = find("view: rasterized", "");
    Ok(FigureOutput {
        files: vec![svg, csv],
        measured: format!(
            "This run: cube map 256 {cube_e:.1} levels in {cube_ms:.1} ms against the traced \
             reflection's {traced_ms:.1} ms; panorama 2048 {pano_e:.1} levels in {pano_ms:.1} ms \
             against {hall_ms:.1} ms rasterized; view interpolation at baseline 0.5 {vi_e:.1} \
             levels in {vi_ms:.1} ms against {blocks_ms:.1} ms rasterized."
        ),
    })
}
