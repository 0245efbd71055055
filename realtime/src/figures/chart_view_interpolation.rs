//! Chart 5.6.7: view interpolation's failure measured. PSNR of the middle view interpolated
//! from two rendered views with depth, against its true render, as the baseline between the
//! two grows; beside it the remedy (a row of four reference views, the two nearest used), and
//! the time of a view interpolated or rendered. A strip of images shows the default baseline
//! and a wide one.
//!
//! The scene is [`crate::view_interpolation::blocks_room`] at 320 × 240:
//! a room 16 wide with blocks at several depths, the cameras 2.5 in front
//! of its open side, all looking the same way. As the baseline grows, more
//! of the middle view was seen by neither reference (the simple fill
//! guesses it) and the warped pixels of near surfaces spread apart; the
//! row of views keeps the two used close together. Times are medians of
//! [`TIMED_RUNS`] runs on a shared machine; the row's time (which renders its two views) is
//! in the CSV only.
//!
//! `cargo run --release -p realtime --example chart_view_interpolation` writes
//! `out/realtime/chart_view_interpolation.svg`, `.csv` (columns `method,param,error,seconds`:
//! param = the baseline, error = RMS difference in 8-bit levels, seconds = the interpolation's
//! time; then `psnr_db` and `holes_filled`) and `chart_view_interpolation.png` (left to right:
//! the two references, the interpolated view, the truth; the default baseline above, 4 below).

use super::lines::{LinePanel, plot_lines};
use super::side_by_side;
use crate::image_error::psnr;
use crate::view_interpolation::{blocks_room, camera_at, interpolate, interpolate_from_row};
use lighting::chart::Series;
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "chart_view_interpolation",
    label: "Chart 5.6.7",
    caption: "View interpolation: PSNR of the middle view made by forward warping two rendered \
    views with depth (holes filled from the other view, then by a simple fill) against its true \
    render, as the baseline between the views grows, with the 28 dB target; the remedy, a row \
    of four views of which the two nearest are used; and the time of a view interpolated or \
    rendered (medians of 5 runs). Below, the images: references, interpolated view and truth at the default \
    baseline (top) and a wide one (bottom).",
    render,
};

/// The view's size.
pub const VIEW: (u32, u32) = (320, 240);

/// The baselines charted (the room is 16 wide, the cameras 2.5 from its open side).
pub const BASELINES: [f32; 8] = [0.1, 0.25, 0.5, 1.0, 2.0, 4.0, 6.0, 8.0];

/// The default baseline of the `view_interpolation` tool.
pub const DEFAULT_BASELINE: f32 = 0.5;

/// The baseline of the strip's lower row.
pub const WIDE_BASELINE: f32 = 4.0;

/// The median time of `TIMED_RUNS` runs of `work` (the machine is shared: one run is noisy).
fn median_seconds(mut work: impl FnMut()) -> f64 {
    let mut samples: Vec<f64> = (0..TIMED_RUNS)
        .map(|_| {
            let start = Instant::now();
            work();
            start.elapsed().as_secs_f64()
        })
        .collect();
    crate::tools::median(&mut samples)
}

/// Timed runs per point of the time panel.
pub const TIMED_RUNS: usize = 5;

/// Writes the chart, its CSV and the strip of images into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let scene = blocks_room();
    let (w, h) = VIEW;
    let aspect = w as f32 / h as f32;
    let mut csv = String::from("method,param,error,seconds,psnr_db,holes_filled\n");
    let rms = |psnr: f64| 255.0 * 10f64.powf(-psnr / 20.0);
    let target = camera_at(0.0, aspect);
    let truth = scene.render(&target, w, h);
    let render_seconds = median_seconds(|| {
        scene.render(&target, w, h);
    });
    let truth8 = truth.to_rgb8();
    let (mut two, mut row, mut times, mut rendered) = (vec![], vec![], vec![], vec![]);
    let mut strip = Vec::new();
    for b in BASELINES {
        let a = scene.render(&camera_at(-0.5 * b, aspect), w, h);
        let c = scene.render(&camera_at(0.5 * b, aspect), w, h);
        let i = interpolate(&a, &c, &target, 0.5, w, h);
        let seconds = median_seconds(|| {
            interpolate(&a, &c, &target, 0.5, w, h);
        });
        let image = lighting::output::to_srgb8(&i.image);
        let p = psnr(&image, &truth8, None);
        let _ = writeln!(
            csv,
            "two views,{b},{},{seconds},{p},{}",
            rms(p),
            i.holes_after_merge
        );
        two.push((b as f64, p));
        times.push((b as f64, seconds * 1e3));
        rendered.push((b as f64, render_seconds * 1e3));
        let start = Instant::now();
        let r = interpolate_from_row(&scene, b, 4, w, h);
        let seconds_row = start.elapsed().as_secs_f64();
        let pr = psnr(&lighting::output::to_srgb8(&r.image), &truth8, None);
        let _ = writeln!(
            csv,
            "row of four views,{b},{},{seconds_row},{pr},{}",
            rms(pr),
            r.holes_after_merge
        );
        row.push((b as f64, pr));
        if b == DEFAULT_BASELINE || b == WIDE_BASELINE {
            strip.extend([a.to_rgb8(), c.to_rgb8(), image, truth8.clone()]);
        }
    }
    let _ = writeln!(csv, "rendered,0,0,{render_seconds},inf,0");
    let path_csv = out_dir.join("chart_view_interpolation.csv");
    lighting::output::write_text(&path_csv, &csv)?;
    let (x0, x1) = (BASELINES[0] as f64, BASELINES[BASELINES.len() - 1] as f64);
    let svg = out_dir.join("chart_view_interpolation.svg");
    plot_lines(
        &svg,
        "View interpolation: error against the baseline",
        &[
            LinePanel {
                title: format!("PSNR of the middle view ({w} × {h})"),
                x_label: "baseline between the references".into(),
                y_label: "PSNR against the true view (dB)".into(),
                x_log: true,
                y_log: false,
                series: vec![
                    Series {
                        name: "two views".into(),
                        points: two.clone(),
                    },
                    Series {
                        name: "row of four views".into(),
                        points: row.clone(),
                    },
                    Series {
                        name: "28 dB target".into(),
                        points: vec![(x0, 28.0), (x1, 28.0)],
                    },
                ],
            },
            LinePanel {
                title: "time of one view".into(),
                x_label: "baseline between the references".into(),
                y_label: "milliseconds".into(),
                x_log: true,
                y_log: true,
                series: vec![
                    Series {
                        name: "two views".into(),
                        points: times.clone(),
                    },
                    Series {
                        name: "rendered".into(),
                        points: rendered,
                    },
                ],
            },
        ],
        2,
    )?;
    let png = super::write_png(
        out_dir,
        "chart_view_interpolation.png",
        &side_by_side(&strip, 4, 6),
    )?;
    let at =
        |s: &[(f64, f64)], b: f32| s.iter().find(|p| p.0 == b as f64).map_or(f64::NAN, |p| p.1);
    let last_good = two
        .iter()
        .filter(|p| p.1 >= 28.0)
        .map(|p| p.0)
        .fold(f64::NAN, f64::max);
    Ok(FigureOutput {
        files: vec![svg, path_csv, png],
        measured: format!(
            "This run: {:.1} dB at baseline {DEFAULT_BASELINE}, {:.1} dB at {WIDE_BASELINE} \
             (row of four views: {:.1}); two views stay above 28 dB up to baseline {last_good}; \
             a view took {:.1} ms interpolated and {:.1} ms rendered.",
            at(&two, DEFAULT_BASELINE),
            at(&two, WIDE_BASELINE),
            at(&row, WIDE_BASELINE),
            at(&times, DEFAULT_BASELINE),
            render_seconds * 1e3
        ),
    })
}
