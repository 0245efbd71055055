//! Chart 5.5.1: form factors, speed against accuracy (Section 5.5.1, Fig. 5.37).
//!
//! Every configuration has a closed form ([`crate::form_factor::analytic`],
//! from `shared/bench/radiosity.md`), and each estimator is run at several
//! costs against it:
//!
//! - `parallel_squares_c`: directly opposed unit squares at distance c =
//!   0.1, 0.5, 1, 2, 10 (Howell C-11);
//! - `perpendicular_WxH`: rectangles with a common edge of length 1, from
//!   the side of width w to the side of height h (C-14), 1x1, 1x2, 2x1;
//! - `disks_h`: coaxial disks of radius 1 at distance h = 0.5, 1, 3 (C-41);
//! - `point_disk_h`: a differential element to a coaxial disk of radius 1
//!   at height h = 0.5, 1, 2;
//! - `point_square_1`: a differential element to a centred unit square at
//!   height 1 (Lambert's formula).
//!
//! Methods: `analytic` (error 0; its time is the formula's); `hemicube`,
//! the chapter's hemicube at the patch centre, N = 8 ... 256; `hemicube_k<k>`,
//! k × k hemicubes placed over the source patch with their delta form factors
//! averaged ([`Hemicube::patch_row_k`]), k = 2, 4, 8, 16, at the same N (the
//! CSV's `param` is N; only for the area-to-area pairs, since from a point
//! there is nothing to average); `rays` (cosine-distributed rays from
//! stratified points, the nearest hit by a BVH) at 125 ... 512 000 rays
//! (×8 each step); and `point_pairs` (stratified point pairs with a shadow
//! ray each) at the same counts, only for the pairs where it is safe: not
//! for the perpendicular rectangles, which share an edge (the estimator's
//! 1/r² has infinite variance there), and not from a point. The disks are
//! regular polygons of [`DISK_SIDES`] sides for the hemicubes and the rays:
//! an inscribed 256-gon lacks `1 − sin(2π/n)·n/(2π)` ≈ 1.0e-4 of the disk's
//! area, so those rows carry a bias of about 1e-4 relative that the closed
//! form does not have.
//!
//! What to look for: the centre hemicube converges like 1/N² for the
//! points, but to the wrong value (the centre's) for the area pairs:
//! however fine the hemicube, its error stays at the error of taking the
//! centre for the whole patch (the `hemicube` curves of the first file fall
//! flat), and for small distant patches (squares 10 apart) it jumps with the
//! way the patch falls between pixel centres. The hemicubes over the patch
//! converge to the closed form as k and N grow, for k² times the cost; their
//! points also see a distant patch from k² positions against the pixel
//! grid, which averages away the centre hemicube's jumps. The rays' error
//! falls like 1/√rays (a little faster, stratified) for every
//! configuration. The point pairs are much better than the rays for
//! patches far apart (the integrand is almost constant there) but erratic
//! for near ones (0.1 apart). The counts are not squares on purpose: from
//! a point, `k²` rays hit a disk *exactly* whenever `F·k` is whole, because
//! the stratified `s = sin²θ` of the cosine sampling puts exactly `F·k` of
//! the `k` rows inside the disk; a lucky zero that says nothing about the
//! method.
//!
//! `cargo run --release -p radiosity --example chart_form_factors` writes
//! into `out/radiosity/`: `chart_form_factors.csv` (columns
//! `config,method,param,value,error,seconds`: the estimate, its error
//! relative to the closed form, and the seconds one estimate takes on one
//! thread for the rays, with the rasterizer's threads for the hemicubes),
//! and four charts of legible size: `chart_form_factors_hemicube.svg`
//! (relative error against N for the centre hemicube and the hemicubes over
//! the patch, four configurations), then relative error against seconds per
//! estimate for every method, `chart_form_factors_parallel.svg` (the
//! parallel squares), `chart_form_factors_perpendicular_disks.svg` and
//! `chart_form_factors_points.svg`.

use crate::form_factor::analytic;
use crate::form_factor::hemicube::Hemicube;
use crate::form_factor::rays::RayScene;
use crate::patch::Patch;
use glam::DVec3;
use lighting::chart::{AxisUnit, Panel, Series, plot_log_log_panels};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "radiosity",
    name: "chart_form_factors",
    label: "Chart 5.5.1",
    caption: "Form factors against their closed forms, log-log. First chart: relative error \
        against the hemicube's resolution N for the chapter's hemicube at the patch centre and \
        for k × k hemicubes over the patch (k = 2 to 16): the centre's error stalls at the \
        error of taking the centre for the whole patch, the hemicubes over the patch converge. \
        Then relative error against seconds per estimate for every method (hemicubes, ray \
        shooting and point pairs, 125 to 512 000 samples), one panel per configuration: \
        parallel squares; perpendicular rectangles and coaxial disks; a point to a disk or a \
        square, where the centre hemicube converges too.",
    render,
};

/// Sides of the polygons that stand for the disks.
pub const DISK_SIDES: usize = 256;
/// The hemicube resolutions N.
pub const RESOLUTIONS: [u32; 6] = [8, 16, 32, 64, 128, 256];
/// The k of the hemicubes over the patch (k × k hemicubes).
pub const K_VALUES: [u32; 4] = [2, 4, 8, 16];
/// The ray and point-pair counts.
pub const COUNTS: [u32; 5] = [125, 1_000, 8_000, 64_000, 512_000];
/// The random seed of every ray estimate.
const SEED: u64 = 2026;
/// Repeat a measurement until it has taken this long, then report the mean.
const MIN_SECONDS: f64 = 0.01;
/// The configurations of the first chart (error against N).
const HEMICUBE_PANELS: [&str; 4] = [
    "parallel_squares_0.1",
    "perpendicular_2x1",
    "disks_0.5",
    "parallel_squares_10",
];

/// Where the form factor is taken from: a differential element, or patch 0 of the scene.
enum Source {
    Point { point: DVec3, normal: DVec3 },
    Patch,
}

/// One configuration: its scene (the receiver is the last patch), the source and the closed form.
struct Config {
    name: String,
    scene: Vec<Patch>,
    source: Source,
    exact: fn(f64) -> f64,
    parameter: f64,
    point_pairs_safe: bool,
}

fn patch(vertices: Vec<DVec3>) -> Patch {
    Patch::new(vertices, DVec3::splat(0.5), DVec3::ZERO)
}

/// A square `[x0, x1] × [y0, y1]` at height z, facing up (+z) or down.
fn horizontal(x: [f64; 2], y: [f64; 2], z: f64, up: bool) -> Patch {
    let mut v = vec![
        DVec3::new(x[0], y[0], z),
        DVec3::new(x[1], y[0], z),
        DVec3::new(x[1], y[1], z),
        DVec3::new(x[0], y[1], z),
    ];
    if !up {
        v.reverse();
    }
    patch(v)
}

/// A regular `DISK_SIDES`-gon inscribed in the circle of radius 1 about the z axis at height z.
fn disk(z: f64, up: bool) -> Patch {
    let mut v: Vec<DVec3> = (0..DISK_SIDES)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / DISK_SIDES as f64;
            DVec3::new(a.cos(), a.sin(), z)
        })
        .collect();
    if !up {
        v.reverse();
    }
    patch(v)
}

fn configs() -> Vec<Config> {
    let mut configs = Vec::new();
    for (c, label) in [
        (0.1, "0.1"),
        (0.5, "0.5"),
        (1.0, "1"),
        (2.0, "2"),
        (10.0, "10"),
    ] {
        configs.push(Config {
            name: format!("parallel_squares_{label}"),
            scene: vec![
                horizontal([0.0, 1.0], [0.0, 1.0], 0.0, true),
                horizontal([0.0, 1.0], [0.0, 1.0], c, false),
            ],
            source: Source::Patch,
            exact: |c| analytic::parallel_rectangles(1.0, 1.0, c),
            parameter: c,
            point_pairs_safe: true,
        });
    }
    for (w, h) in [(1.0, 1.0), (1.0, 2.0), (2.0, 1.0)] {
        // A1 = w × 1 on the floor (x from 0 to w), A2 = h × 1 on the wall x = 0.
        let wall = patch(vec![
            DVec3::ZERO,
            DVec3::Y,
            DVec3::new(0.0, 1.0, h),
            DVec3::new(0.0, 0.0, h),
        ]);
        configs.push(Config {
            name: format!("perpendicular_{w}x{h}"),
            scene: vec![horizontal([0.0, w], [0.0, 1.0], 0.0, true), wall],
            source: Source::Patch,
            // The parameter packs (w, h) as w + h/16 (both ≤ 2, exact in binary).
            exact: |p| {
                let w = p.floor();
                analytic::perpendicular_rectangles(w, (p - w) * 16.0, 1.0)
            },
            parameter: w + h / 16.0,
            point_pairs_safe: false,
        });
    }
    for (h, label) in [(0.5, "0.5"), (1.0, "1"), (3.0, "3")] {
        configs.push(Config {
            name: format!("disks_{label}"),
            scene: vec![disk(0.0, true), disk(h, false)],
            source: Source::Patch,
            exact: |h| analytic::coaxial_disks(1.0, 1.0, h),
            parameter: h,
            point_pairs_safe: true,
        });
    }
    let point = || Source::Point {
        point: DVec3::ZERO,
        normal: DVec3::Z,
    };
    for (h, label) in [(0.5, "0.5"), (1.0, "1"), (2.0, "2")] {
        configs.push(Config {
            name: format!("point_disk_{label}"),
            scene: vec![disk(h, false)],
            source: point(),
            exact: |h| analytic::point_to_disk(1.0, h),
            parameter: h,
            point_pairs_safe: false,
        });
    }
    configs.push(Config {
        name: "point_square_1".into(),
        scene: vec![horizontal([-0.5, 0.5], [-0.5, 0.5], 1.0, false)],
        source: point(),
        exact: |h| 4.0 * analytic::point_to_rectangle_corner(0.5, 0.5, h),
        parameter: 1.0,
        point_pairs_safe: false,
    });
    configs
}

/// Runs `f` until it has taken [`MIN_SECONDS`] (at least once) and returns its value and mean seconds.
fn timed(mut f: impl FnMut() -> f64) -> (f64, f64) {
    let start = Instant::now();
    let mut runs = 0u32;
    let mut value;
    loop {
        value = f();
        runs += 1;
        if start.elapsed().as_secs_f64() >= MIN_SECONDS {
            break;
        }
    }
    (value, start.elapsed().as_secs_f64() / runs as f64)
}

/// One row of the CSV.
struct Row {
    config: String,
    method: String,
    param: String,
    value: f64,
    error: f64,
    seconds: f64,
}

/// The measurements of one configuration, as the chart's series.
struct Measured {
    /// The configuration's name.
    name: String,
    /// Its closed form.
    exact: f64,
    /// Error against seconds, one series per method.
    by_seconds: Vec<Series>,
    /// Error against N, one series per hemicube method.
    by_resolution: Vec<Series>,
}

impl Measured {
    /// A panel of relative error against `x_label`, titled with the configuration and its F.
    fn panel(&self, x_label: &str, x_unit: AxisUnit, series: &[Series]) -> Panel {
        Panel {
            title: format!("{} (F = {:.5})", self.name, self.exact),
            x_label: x_label.into(),
            x_unit,
            y_label: "relative error".into(),
            y_unit: AxisUnit::Count,
            series: series.to_vec(),
        }
    }
}

/// Measures every method on `config`, appending its CSV rows to `rows`.
fn measure(config: &Config, rows: &mut Vec<Row>) -> Measured {
    let receiver = config.scene.len() - 1;
    let (exact, seconds) = timed(|| (config.exact)(config.parameter));
    let mut row = |method: &str, param: String, value: f64, seconds| {
        let error = (value - exact).abs() / exact;
        rows.push(Row {
            config: config.name.clone(),
            method: method.to_owned(),
            param,
            value,
            error,
            seconds,
        });
        (seconds, error)
    };
    row("analytic", String::new(), exact, seconds);

    // The centre hemicube, then k × k hemicubes over the patch (k = 0 stands for the centre).
    let ks: Vec<u32> = match config.source {
        Source::Point { .. } => vec![0],
        Source::Patch => std::iter::once(0).chain(K_VALUES).collect(),
    };
    let (mut by_seconds, mut by_resolution) = (Vec::new(), Vec::new());
    for k in ks {
        let method = if k == 0 {
            "hemicube".to_owned()
        } else {
            format!("hemicube_k{k}")
        };
        let mut points = Vec::new();
        let mut errors = Vec::new();
        for n in RESOLUTIONS {
            let hemicube = Hemicube::new(n);
            let (value, seconds) = timed(|| match config.source {
                Source::Point { point, normal } => {
                    hemicube.from_point(point, normal, &config.scene, None)[receiver]
                }
                Source::Patch if k == 0 => hemicube.patch_row(&config.scene, 0)[receiver],
                Source::Patch => hemicube.patch_row_k(&config.scene, 0, k)[receiver],
            });
            let (seconds, error) = row(&method, n.to_string(), value, seconds);
            points.push((seconds, error));
            errors.push((n as f64, error));
        }
        by_seconds.push(Series {
            name: method.clone(),
            points,
        });
        by_resolution.push(Series {
            name: method,
            points: errors,
        });
    }
    let mut ray_points = Vec::new();
    let mut pair_points = Vec::new();
    for count in COUNTS {
        let (value, seconds) = timed(|| {
            let scene = RayScene::new(&config.scene);
            match config.source {
                Source::Point { point, normal } => {
                    scene.shoot_from_point(point, normal, count, SEED)[receiver]
                }
                Source::Patch => scene.shoot_row(0, count, SEED)[receiver],
            }
        });
        ray_points.push(row("rays", count.to_string(), value, seconds));
        if config.point_pairs_safe {
            let (value, seconds) =
                timed(|| RayScene::new(&config.scene).point_pairs(0, receiver, count, SEED));
            pair_points.push(row("point_pairs", count.to_string(), value, seconds));
        }
    }
    by_seconds.push(Series {
        name: "rays".into(),
        points: ray_points,
    });
    if !pair_points.is_empty() {
        by_seconds.push(Series {
            name: "point_pairs".into(),
            points: pair_points,
        });
    }
    Measured {
        name: config.name.clone(),
        exact,
        by_seconds,
        by_resolution,
    }
}

/// The error of `method` at the largest N, if it was measured.
fn finest_error(measured: &Measured, method: &str) -> Option<f64> {
    measured
        .by_resolution
        .iter()
        .find(|s| s.name == method)
        .and_then(|s| s.points.last())
        .map(|&(_, error)| error)
}

/// Writes the files into `out_dir`: the CSV, then the four charts.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut rows = Vec::new();
    let measured: Vec<Measured> = configs()
        .iter()
        .map(|config| measure(config, &mut rows))
        .collect();

    let csv = out_dir.join("chart_form_factors.csv");
    let mut text = String::from("config,method,param,value,error,seconds\n");
    for r in &rows {
        writeln!(
            text,
            "{},{},{},{:.12e},{:.6e},{:.6e}",
            r.config, r.method, r.param, r.value, r.error, r.seconds
        )?;
    }
    lighting::output::write_text(&csv, &text)?;

    let mut files = vec![csv];
    let by_n: Vec<Panel> = HEMICUBE_PANELS
        .iter()
        .filter_map(|name| measured.iter().find(|m| m.name == *name))
        .map(|m| m.panel("hemicube resolution N", AxisUnit::Count, &m.by_resolution))
        .collect();
    let path = out_dir.join("chart_form_factors_hemicube.svg");
    plot_log_log_panels(
        &path,
        "The centre hemicube stalls, k × k hemicubes over the patch converge",
        &by_n,
        2,
    )?;
    files.push(path);
    let groups: [(&str, &str, &[&str]); 3] = [
        ("parallel", "parallel squares", &["parallel_squares"]),
        (
            "perpendicular_disks",
            "perpendicular rectangles and coaxial disks",
            &["perpendicular", "disks"],
        ),
        (
            "points",
            "a point to a disk or a square",
            &["point_disk", "point_square"],
        ),
    ];
    for (file, title, prefixes) in groups {
        let panels: Vec<Panel> = measured
            .iter()
            .filter(|m| prefixes.iter().any(|p| m.name.starts_with(p)))
            .map(|m| m.panel("seconds per estimate", AxisUnit::Seconds, &m.by_seconds))
            .collect();
        let path = out_dir.join(format!("chart_form_factors_{file}.svg"));
        plot_log_log_panels(
            &path,
            &format!("Form factors, {title}: relative error against seconds"),
            &panels,
            2,
        )?;
        files.push(path);
    }
    // The CSV last in the gallery, after the charts.
    files.rotate_left(1);

    // The largest error at the finest N over the area-to-area pairs, centre against k × k.
    let n_max = RESOLUTIONS[RESOLUTIONS.len() - 1];
    let k_max = K_VALUES[K_VALUES.len() - 1];
    // Only the area-to-area pairs have the hemicubes over the patch (and more than one series).
    let area_pairs: Vec<&Measured> = measured
        .iter()
        .filter(|m| m.by_resolution.len() > 1)
        .collect();
    let worst = |method: &str| {
        area_pairs
            .iter()
            .filter_map(|m| finest_error(m, method).map(|e| (e, m.name.as_str())))
            .fold((0.0, ""), |a, b| if b.0 > a.0 { b } else { a })
    };
    let (centre_worst, centre_worst_at) = worst("hemicube");
    let (k_worst, k_worst_at) = worst(&format!("hemicube_k{k_max}"));
    let listed: Vec<String> = HEMICUBE_PANELS
        .iter()
        .filter_map(|name| measured.iter().find(|m| m.name == *name))
        .filter_map(|m| {
            Some(format!(
                "{} {:.1} % against {:.2} %",
                m.name,
                100.0 * finest_error(m, "hemicube")?,
                100.0 * finest_error(m, &format!("hemicube_k{k_max}"))?
            ))
        })
        .collect();
    Ok(FigureOutput {
        files,
        measured: format!(
            "Measured at N = {n_max}: the centre hemicube's error against {k_max} × {k_max} \
             hemicubes over the patch: {}. Over all {} area-to-area configurations the largest \
             error is {:.1} % for the centre hemicube ({}) and {:.2} % for the hemicubes over the \
             patch ({k_worst_at}).",
            listed.join(", "),
            area_pairs.len(),
            100.0 * centre_worst,
            centre_worst_at,
            100.0 * k_worst,
        ),
    })
}
