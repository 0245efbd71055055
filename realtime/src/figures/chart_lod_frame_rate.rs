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

use super::image_difference;
use crate::lod::LodChain;
use crate::pipeline;
use crate::pipeline::{Frame, FrameReport, LodMode, Settings};
use crate::scene::{Scene, normalised};
use lighting::chart::{AxisUnit, Panel, Series, plot_log_log_panels};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "chart_lod_frame_rate",
    label: "Chart 5.6.2",
    caption: "A field of 400 bunnies at 640 × 480: frame time against triangles drawn at full \
    detail and with levels of detail chosen for pixel budgets of 0.5-4 px, with the \
    chapter's thresholds of 1, 6, 15 and 72 frames per second as lines; and the image \
    error against the full-detail frame. With a 1 px budget the frame rate passes a \
    threshold that full detail misses. The geometric error stays within the budget; what \
    differs is mostly the shading of the coarser levels (their normals move the \
    highlights), which the difference image shows four times amplified.",
    render,
};

/// The field: rows, columns and spacing (the unit bunny's bounding-box diagonal is 1).
pub const FIELD: (usize, usize, f32) = (20, 20, 0.8);

/// The frame size.
pub const SIZE: (u32, u32) = (640, 480);

/// The scene and camera of the chart.
pub fn field_scene() -> Result<(Scene, shading::camera::Camera), Box<dyn Error>> {
    let bunny = super::load_mesh("bunny")?;
    let chain = LodChain::standard(&normalised(&bunny.mesh));
    let scene = Scene::field("bunny", chain, FIELD.0, FIELD.1, FIELD.2, 7);
    let camera = shading::camera::Camera {
        look_from: glam::Vec3::new(0.0, 1.2, 2.5),
        look_at: glam::Vec3::new(0.0, 0.0, -4.0),
        vup: glam::Vec3::Y,
        vfov: 50.0,
        aspect: SIZE.0 as f32 / SIZE.1 as f32,
        near: 0.1,
        far: 100.0,
    };
    Ok((scene, camera))
}

/// The median frame of `frames` timed frames (after 2 warm-up ones) and the last image.
pub fn time_frames(
    scene: &Scene,
    camera: &shading::camera::Camera,
    settings: &Settings,
    frames: usize,
) -> (FrameReport, image::RgbImage) {
    let mut frame = Frame::new(SIZE.0, SIZE.1);
    for _ in 0..2 {
        pipeline::render(scene, camera, settings, &mut frame);
    }
    let mut reports: Vec<FrameReport> = (0..frames.max(1))
        .map(|_| pipeline::render(scene, camera, settings, &mut frame))
        .collect();
    reports.sort_by(|a, b| a.seconds().total_cmp(&b.seconds()));
    let median = reports.swap_remove(reports.len() / 2);
    (median, frame.to_rgb8())
}

/// Writes the chart, its CSV and the three frames into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let (scene, camera) = field_scene()?;
    let full_settings = Settings {
        lod: LodMode::Off,
        ..Settings::default()
    };
    let (full, full_image) = time_frames(&scene, &camera, &full_settings, 9);
    let mut rows = vec![("full detail".to_owned(), 0.0f32, full.clone(), 0.0, 0.0)];
    let mut lod_image = None;
    for budget in [0.5f32, 1.0, 2.0, 4.0] {
        let settings = Settings {
            lod: LodMode::PixelBudget(budget),
            ..Settings::default()
        };
        let (report, image) = time_frames(&scene, &camera, &settings, 9);
        let (rms, off) = image_difference(&image, &full_image);
        if budget == 1.0 {
            lod_image = Some(image);
        }
        rows.push(("LOD".to_owned(), budget, report, rms, off));
    }
    let lod_image = lod_image.expect("the 1 px budget is measured");
    let difference = image::RgbImage::from_fn(SIZE.0, SIZE.1, |x, y| {
        let (p, q) = (full_image.get_pixel(x, y).0, lod_image.get_pixel(x, y).0);
        image::Rgb(std::array::from_fn(|c| {
            ((p[c] as i32 - q[c] as i32).unsigned_abs() * 4).min(255) as u8
        }))
    });
    let files_png = [
        super::write_png(out_dir, "lod_field_full.png", &full_image)?,
        super::write_png(out_dir, "lod_field_lod.png", &lod_image)?,
        super::write_png(out_dir, "lod_field_difference.png", &difference)?,
    ];

    let csv = out_dir.join("chart_lod_frame_rate.csv");
    let mut text = String::from("method,param,error,seconds,triangles,fps,threshold,pixels_off\n");
    for (method, budget, report, rms, off) in &rows {
        let _ = writeln!(
            text,
            "{method},{budget},{rms},{},{},{},{},{off}",
            report.seconds(),
            report.triangles_drawn(),
            report.fps(),
            report.threshold().map_or(0.0, |t| t.fps)
        );
    }
    lighting::output::write_text(&csv, &text)?;

    let point = |r: &FrameReport| (r.triangles_drawn() as f64, r.seconds());
    let lod_points: Vec<(f64, f64)> = rows[1..].iter().map(|r| point(&r.2)).collect();
    let (x_min, x_max) = rows
        .iter()
        .map(|r| r.2.triangles_drawn() as f64)
        .fold((f64::INFINITY, 0.0f64), |(a, b), x| (a.min(x), b.max(x)));
    let mut time_series = vec![
        Series {
            name: "full detail".into(),
            points: vec![point(&full)],
        },
        Series {
            name: "LOD, budget 0.5-4 px".into(),
            points: lod_points,
        },
    ];
    for t in crate::pipeline::THRESHOLDS {
        let s = 1.0 / t.fps;
        if s < 4.0 * full.seconds()
            && s > 0.25
                * rows
                    .iter()
                    .map(|r| r.2.seconds())
                    .fold(f64::INFINITY, f64::min)
        {
            time_series.push(Series {
                name: format!("{} fps", t.fps),
                points: vec![(x_min * 0.7, s), (x_max * 1.4, s)],
            });
        }
    }
    let error_series = vec![Series {
        name: "LOD, budget 0.5-4 px".into(),
        points: rows[1..]
            .iter()
            .map(|r| (r.2.triangles_drawn() as f64, r.3.max(1e-6)))
            .collect(),
    }];
    let panels = [
        Panel {
            title: "frame time (median of 9)".into(),
            x_label: "triangles drawn".into(),
            x_unit: AxisUnit::Count,
            y_label: "seconds per frame".into(),
            y_unit: AxisUnit::Seconds,
            series: time_series,
        },
        Panel {
            title: "image error against full detail".into(),
            x_label: "triangles drawn".into(),
            x_unit: AxisUnit::Count,
            y_label: "RMS difference (8-bit sRGB / 255)".into(),
            y_unit: AxisUnit::Count,
            series: error_series,
        },
    ];
    let svg = out_dir.join("chart_lod_frame_rate.svg");
    plot_log_log_panels(
        &svg,
        "400 bunnies: level of detail against frame rate",
        &panels,
        2,
    )?;

    let one = &rows[2];
    let describe = |r: &FrameReport| {
        r.threshold().map_or("below 1 fps".to_owned(), |t| {
            format!("reaches {} fps", t.fps)
        })
    };
    let mut files = vec![svg, csv];
    files.extend(files_png);
    Ok(FigureOutput {
        files,
        measured: format!(
            "This run: full detail {} triangles, {:.1} fps ({}); LOD at 1 px {} triangles, \
             {:.1} fps ({}), image RMS difference {:.4}, {:.2} % of pixels off by more than 8/255.",
            full.triangles_drawn(),
            full.fps(),
            describe(&full),
            one.2.triangles_drawn(),
            one.2.fps(),
            describe(&one.2),
            one.3,
            100.0 * one.4
        ),
    })
}
