//! Chart: how close and how fast are the anti-aliasing methods of section 5.3.4 (Fig. 5.22).
//!
//! Every sampler renders the same small image, and each image's error is
//! measured against a reference with far more rays per pixel, against its
//! primary rays per pixel and its time.
//!
//! - **Scene:** the framework scene `raytrace/assets/spheres.json` (Fig. 5.25)
//!   at 160 × 120: sphere outlines against the floor, the checker's edges, a
//!   horizon where the cells shrink below a pixel, and edges seen in the
//!   mirror and through the glass.
//! - **Methods** ([`Sampler`]): one ray through the pixel centre and the
//!   regular grids 2 × 2, 3 × 3, 4 × 4 (series "regular", labelled by grid);
//!   adaptive supersampling at thresholds 0.3, 0.1, 0.03 and 0.01, with one
//!   level of subdivision (three rays, then the 3 × 3 grid) and with two
//!   (each of the nine cells again three rays, then its own 3 × 3);
//!   jittered sampling with 2 × 2, 3 × 3, 4 × 4 and 8 × 8 cells (4, 9, 16
//!   and 64 rays), seeded per pixel; statistical ray tracing (random rays
//!   until the 95 % confidence interval of the mean is narrower than 0.2,
//!   0.1, 0.05, 0.025 in every channel; at least 8 rays, at most 256).
//! - **Reference:** 16 × 16 jittered (256 rays per pixel) with another seed.
//!   It has noise of its own: a second reference with a third seed differs
//!   from it by an RMSE of `√2·σ`, and the example prints σ, the floor
//!   below which no error here means anything (0.0012).
//! - **Error:** the RMSE of the colours clamped to `[0, 1]` (what the PNG
//!   shows), over all pixels and the three channels, linear RGB.
//! - **Cost:** `rays` = primary rays per pixel (summed `PixelSample.rays`
//!   over the image, divided by its pixels: exact and repeatable);
//!   `seconds` = the fastest of 3 renders on all cores (other processes can
//!   only add time; on a shared machine the times still move by up to 2x
//!   between runs, the rays do not).
//!
//! What to look for (errors and rays are deterministic; the times were
//! measured on a shared 2-core machine under load):
//!
//! - One ray per pixel is 0.045 off. Regular grids bring that down about as
//!   1/n: 2 × 2 0.021, 3 × 3 0.014, 4 × 4 0.0097.
//! - **Adaptive with one level** is the cheapest way to errors down to about
//!   0.018: 3.3 to 4.5 rays per pixel for 0.019 to 0.0175 (threshold 0.3 to
//!   0.01), closer than regular 2 × 2 with 4 rays (0.021). But it stalls
//!   there, short of 3 × 3's 0.014, however low its threshold: lowering it
//!   from 0.3 to 0.01 adds only a ray per pixel and 0.0016 of accuracy. What
//!   it misses is what its first three rays did not see: checker edges and
//!   horizon cells that cross a pixel between them.
//! - **Adaptive with two levels** pays 27 to 81 rays in each pixel that
//!   divides (each of the nine cells starts again with three rays): 10 to 15
//!   rays per pixel for 0.0154 to 0.0138, no better than 3 × 3 with 9. It
//!   is never the cheapest.
//! - **Jittered** sampling equals the regular grid at 2 × 2 (0.022) and
//!   beats it from 3 × 3 on, for the same rays: 0.0126 against 0.0141 at 9
//!   rays, 0.0083 against 0.0097 at 16; 8 × 8 reaches 0.0035 (of which the
//!   reference's own noise, σ = 0.0012, is a part). Its error is noise
//!   rather than the regular grid's structured steps and moiré at the
//!   horizon. Below about 0.014 it reaches any error with the fewest rays.
//! - **Statistical** ray tracing takes 8.0 to 23.9 rays per pixel for
//!   0.020 to 0.0103 (half-widths 0.2 to 0.025): beyond what adaptive
//!   reaches, but behind jittered grids (3 × 3: 0.0126 with 9 rays), whose
//!   stratified rays average an edge out faster than independent ones;
//!   a flat pixel still pays its minimum of 8.
//! - Time follows the rays: about 10 ms per ray per pixel for the whole
//!   image here, the adaptive sampler's bookkeeping included, so the chart of
//!   error against time has the same order as the one against rays.
//!
//! **Where adaptive supersampling fails.** A feature smaller than the gaps
//! between its first three rays, such as a thin pole or a distant sphere,
//! that none of them hits makes the three agree, so the pixel is not
//! divided and the feature is lost, where a regular grid fine enough finds
//! it. The unit test
//! `sampling::tests::adaptive_sampling_misses_a_pole_that_its_first_three_rays_do_not_see`
//! shows it on a pixel with a thin pole (adaptive, even at threshold 0.01
//! and three levels, returns the background; 16 × 16 regular sees the pole),
//! and `tests/adaptive_failure.rs` through the tracer, with a small distant
//! sphere off the pixel's diagonal.
//!
//! `cargo run --release -p raytrace --example chart_antialiasing` writes
//! `out/raytrace/chart_antialiasing.svg` (error against seconds, log-log,
//! each point labelled with its rays per pixel) and
//! `out/raytrace/chart_antialiasing.csv` (columns
//! `method,param,error,seconds,rays`: `param` is the grid or the
//! threshold, `seconds` per image, `rays` per pixel).

use super::load_scene;
use crate::render::RenderConfig;
use crate::sampling::Sampler;
use lighting::chart::{Measurement, pareto_front, plot_error_vs_seconds};
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{LinearImage, write_text};
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "chart_antialiasing",
    label: "Chart 5.3.1",
    caption: "RMSE against a 256-ray jittered reference, against seconds per \
    160 x 120 image of the framework scene, for one ray and regular 2x2-4x4 grids, adaptive \
    supersampling with one and two levels at thresholds 0.3-0.01, jittered 4-64 rays, and \
    statistical ray tracing to 95% confidence half-widths 0.2-0.025 (point \
    labels: rays per pixel). Adaptive with one level is the cheapest at moderate errors but \
    stalls short of 3 x 3; below that, jittered grids reach each error with the fewest rays.",
    render,
};

/// Image width and height in pixels.
const SIZE: (u32, u32) = (160, 120);
/// Cells per side of the reference's jittered grid.
const REFERENCE_N: u32 = 16;
/// The reference's seed, and a second one to measure the reference's own noise.
const REFERENCE_SEEDS: [u64; 2] = [0x5EED_0001, 0x5EED_0002];
/// The jittered methods' seed (unrelated to the reference's).
const SEED: u64 = 7;
/// Renders timed per method; the fastest is reported.
const RUNS: usize = 3;

/// One measured method: its name, parameter, sampler; filled in with error, seconds and rays.
struct Row {
    method: &'static str,
    param: String,
    sampler: Sampler,
    error: f64,
    seconds: f64,
    rays: f64,
}

/// The methods measured, in the chart's order.
fn methods() -> Vec<Row> {
    let row = |method, param: String, sampler| Row {
        method,
        param,
        sampler,
        error: f64::NAN,
        seconds: f64::NAN,
        rays: f64::NAN,
    };
    let mut rows = vec![row("regular", "1x1".into(), Sampler::Centre)];
    for n in 2..=4 {
        rows.push(row("regular", format!("{n}x{n}"), Sampler::Regular { n }));
    }
    for (method, max_level) in [("adaptive 1 level", 1), ("adaptive 2 levels", 2)] {
        for threshold in [0.3, 0.1, 0.03, 0.01] {
            let sampler = Sampler::Adaptive {
                threshold,
                max_level,
            };
            rows.push(row(method, threshold.to_string(), sampler));
        }
    }
    for n in [2, 3, 4, 8] {
        let sampler = Sampler::Jittered { n, seed: SEED };
        rows.push(row("jittered", format!("{n}x{n}"), sampler));
    }
    for half_width in [0.2, 0.1, 0.05, 0.025] {
        let sampler = Sampler::Statistical {
            min_rays: 8,
            max_rays: 256,
            half_width,
            seed: SEED,
        };
        rows.push(row("statistical", half_width.to_string(), sampler));
    }
    rows
}

/// The RMSE between two images of the same size, colours clamped to `[0, 1]`, over all channels.
fn rmse(a: &LinearImage, b: &LinearImage) -> f64 {
    let sum: f64 = a
        .as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(&x, &y)| (f64::from(x.clamp(0.0, 1.0)) - f64::from(y.clamp(0.0, 1.0))).powi(2))
        .sum();
    (sum / a.as_raw().len() as f64).sqrt()
}

/// Writes the rows as CSV with the columns `method,param,error,seconds,rays`.
fn write_csv(path: &Path, rows: &[Row]) -> Result<(), lighting::output::OutputError> {
    let mut text = String::from("method,param,error,seconds,rays\n");
    for r in rows {
        // No field holds a comma or a quote: the method names and params are ours.
        writeln!(
            text,
            "{},{},{},{},{}",
            r.method, r.param, r.error, r.seconds, r.rays
        )
        .expect("writing to a String cannot fail");
    }
    write_text(path, &text)
}

/// Writes the files into `out_dir` and returns their paths (SVG first).
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut scene = load_scene("spheres.json")?;
    (scene.width, scene.height) = SIZE;
    let pixels = f64::from(SIZE.0 * SIZE.1);
    let config = RenderConfig::default();

    let mut references = REFERENCE_SEEDS.map(|seed| {
        scene.sampler = Sampler::Jittered {
            n: REFERENCE_N,
            seed,
        };
        scene.render(&config).image
    });
    let sigma = rmse(&references[0], &references[1]) / 2f64.sqrt();
    let [reference, _] = &mut references;

    let mut rows = methods();
    println!("method              param  rays/pixel   RMSE      ms/image");
    for row in &mut rows {
        scene.sampler = row.sampler;
        let mut times = Vec::with_capacity(RUNS);
        let mut last = None;
        for _ in 0..RUNS {
            let start = Instant::now();
            let rendered = scene.render(&config);
            times.push(start.elapsed().as_secs_f64());
            last = Some(rendered);
        }
        times.sort_by(f64::total_cmp);
        let rendered = last.expect("at least one run");
        row.seconds = times[0];
        row.rays = rendered.primary_rays as f64 / pixels;
        row.error = rmse(&rendered.image, reference);
        println!(
            "{:19} {:>5}  {:10.2}  {:9.5}  {:8.2}",
            row.method,
            row.param,
            row.rays,
            row.error,
            row.seconds * 1e3
        );
    }
    println!(
        "(reference: {REFERENCE_N}x{REFERENCE_N} jittered, its own noise sigma = {sigma:.5}: \
         errors near it are the reference's, not the method's)"
    );

    // The chart's claims, checked: more rays on a regular grid are closer, and
    // one-level adaptive sampling beats one ray for fewer than 9 rays per pixel.
    let error_of = |method: &str, param: &str| {
        rows.iter()
            .find(|r| r.method == method && r.param == param)
            .map_or(f64::NAN, |r| r.error)
    };
    let regular: Vec<f64> = ["1x1", "2x2", "3x3", "4x4"]
        .iter()
        .map(|p| error_of("regular", p))
        .collect();
    if !regular.windows(2).all(|w| w[1] < w[0]) {
        return Err(format!("regular grids are not monotone: {regular:?}").into());
    }
    let adaptive = rows
        .iter()
        .find(|r| r.method == "adaptive 1 level" && r.param == "0.03")
        .ok_or("no adaptive row")?;
    if adaptive.rays >= 9.0 || adaptive.error >= regular[0] {
        return Err(format!(
            "adaptive (0.03) took {} rays for an error of {}",
            adaptive.rays, adaptive.error
        )
        .into());
    }

    let svg = out_dir.join(format!("{}.svg", FIGURE.name));
    let csv = out_dir.join(format!("{}.csv", FIGURE.name));
    // On the chart each point is labelled with its rays per pixel (which also orders each series).
    let chart_rows: Vec<Measurement> = rows
        .iter()
        .map(|r| {
            let rays = format!("{:.1}", r.rays);
            let rays = rays.strip_suffix(".0").unwrap_or(&rays);
            Measurement::new(r.method, rays, r.error, r.seconds)
        })
        .collect();
    plot_error_vs_seconds(
        &svg,
        "Anti-aliasing: RMSE against time (labels: primary rays per pixel)",
        "time per 160 x 120 image, all cores",
        "RMSE against 16 x 16 jittered",
        &chart_rows,
    )?;
    write_csv(&csv, &rows)?;
    Ok(FigureOutput {
        files: vec![svg, csv],
        measured: measured(&rows, &chart_rows, sigma),
    })
}

/// The caption's numbers from this run: one ray's error, the reference's own
/// noise, and the Pareto front (the lower left edge of the chart) with the
/// rays per pixel of each of its points.
///
/// `chart_rows` are `rows` in the same order, labelled with their rays.
fn measured(rows: &[Row], chart_rows: &[Measurement], sigma: f64) -> String {
    let front: Vec<String> = pareto_front(chart_rows)
        .iter()
        .map(|m| {
            let k = chart_rows
                .iter()
                .position(|c| std::ptr::eq(c, *m))
                .expect("a point of the front is one of the rows");
            let r = &rows[k];
            format!(
                "{} {} ({:.1} rays) {:.4}",
                r.method, r.param, r.rays, r.error
            )
        })
        .collect();
    format!(
        "Measured: one ray per pixel is {:.4} off; the reference's own noise is {sigma:.4}. \
         The Pareto front, fastest first: {}.",
        rows[0].error,
        front.join(", ")
    )
}
