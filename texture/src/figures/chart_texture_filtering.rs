//! Chart: how close and how fast is every texture-antialiasing method of
//! section 5.4.3, on the receding-checkerboard benchmark
//! (`shared/bench/texture-checkerboard.md`, [`crate::checkerboard`]).
//!
//! - **Scene:** a checkerboard plane receding to the horizon at the top edge
//!   of a 512 × 256 image; texture 512 × 512 (64 texels per check), and a
//!   second run with 128 × 128 (16 per check, so that the near rows magnify).
//! - **Methods:** point, bilinear, Crow's four corners, mip-nearest (OpenGL
//!   λ), trilinear (OpenGL λ and pbrt's), the summed-area table, EWA,
//!   Catmull's subdivision ([`crate::catmull`]) down to 4, 2, 1 and ½ pixel, k × k
//!   ordered-grid supersampling with point samples (k = 2, 3, 4, 8, 16),
//!   3 × 3 with a trilinear lookup per sample, 32 × 32 jittered.
//! - **Ground truth:** the box-filtered pixel integral of the analytic
//!   checkerboard, exact along x, 1024 stratified jittered samples along y
//!   (8192 in rows 0-31). It is computed with two seeds; the RMSE of their
//!   difference over √2 is its own noise σ, printed and checked to be well
//!   under the smallest error measured.
//! - **Error:** the RMSE over all pixels (the chart and `chart_texture_filtering.csv`);
//!   the detail CSV adds the RMSE of the far (rows 0-31), middle (32-127)
//!   and near (128-255) bands, the mean signed error, the PSNR and the texel
//!   reads per pixel, for both texture sizes.
//! - **Time:** seconds per frame, the fastest of a few renders on all cores
//!   (rows in parallel), in the build you run (use `--release`).
//!
//! What to look for (errors are deterministic; times were measured on a
//! shared 2-core machine under load and move by up to 2x between runs;
//! RMSE over all pixels, then far / middle / near bands, texture 512²):
//!
//! - **No filtering aliases:** point 0.197 (far band 0.457: the moiré is
//!   as wrong as a coin toss), bilinear 0.185 (it smooths the near edges,
//!   0.039, but is no help where a pixel covers many texels), Crow's four
//!   corners 0.162 (far 0.30, but *worse* than point in the middle band:
//!   four samples at the corners are still far too few).
//! - **Mipmaps** cut the error by 2.5 for 4-8 reads and a few milliseconds per
//!   frame (5-8 ms on the shared 2-core machine): mip-nearest 0.080, trilinear 0.077 (OpenGL's λ); pbrt's λ, one
//!   level blurrier, 0.128. What is left is the isotropic blur: far band 0.149.
//! - **The summed-area table** (36 table reads) 0.058, and **EWA** (about 35
//!   texel reads, a Gaussian, not a box) 0.041, far band 0.076: the only
//!   single-lookup filter that keeps the grazing rows. EWA's near band (0.024)
//!   is worse than the SAT's (0.013) because its Gaussian is not the truth's box.
//! - **Catmull's subdivision** (36 reads a piece) 0.025 with pieces up to 4
//!   pixels, 0.011 at one pixel (100 pieces per pixel, far band 0.015), 0.0046
//!   at half a pixel: the most accurate deterministic filter, and the slowest
//!   (at one pixel 230 times the SAT's time, as long as 32 × 32 jittered).
//! - **Supersampling** with point samples converges as about 1/k: 2 × 2
//!   0.109, 3 × 3 0.071, 4 × 4 0.056, 8 × 8 0.030, 16 × 16 0.016, at k²
//!   reads; 32 × 32 jittered (1024 reads, seconds per frame) 0.0031.
//! - **3 × 3 with a trilinear lookup per sample** 0.036 (57 reads): the best
//!   of Fig. 5.34's four panels (none 0.197, mipmap 0.077, 9x 0.071), close to
//!   8 × 8 point supersampling (0.030 with 64 reads) with 57 reads and one
//!   ninth of the samples.
//! - With the **128² texture** (16 texels per check, the near rows magnified)
//!   the point-sampled methods do not change (nearest-texel reconstruction is
//!   still exact), but every bilinear-based one blurs the sharp edges of the
//!   near checks: trilinear's near band goes from 0.019 to 0.062, 3 × 3 +
//!   trilinear from 0.012 to 0.064; the SAT (exact box over the texels) is
//!   unchanged, 0.058.
//! - The ground truth's own noise is σ = 1.3e-4, 24 times below the smallest
//!   error (jitter32's 3.1e-3).
//!
//! `cargo run --release -p texture --example chart_texture_filtering` writes
//! `out/texture/chart_texture_filtering.svg`, `.csv` (columns
//! `method,param,error,seconds`) and `chart_texture_filtering_detail.csv`.

use crate::checkerboard::{
    Checkerboard, Frame, Method, Metrics, TruthSamples, checker_texture, rmse,
};
use crate::sampler::FilteredTexture;
use lighting::chart::{Measurement, describe_pareto_front, plot_error_vs_seconds, write_csv};
use lighting::figure::{Figure, FigureOutput};
use lighting::output::write_text;
use std::error::Error;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "texture",
    name: "chart_texture_filtering",
    label: "Chart 5.4.1",
    caption: "RMSE against the exact box-filtered image against time per frame, \
    for every texture-antialiasing method on the receding checkerboard (512 x 256, 512^2 \
    texture), log-log. Point sampling, bilinear and Crow's corners alias; mipmaps cut the \
    error for a few texel reads (pbrt's blurrier level less); the summed-area table and EWA \
    keep more of the grazing rows; Catmull's subdivision converges as its pieces shrink, at \
    about four times the texel reads per halving of its limit; point supersampling converges at k^2 reads; 3 x 3 with a \
    trilinear lookup per sample is the best of Fig. 5.34's four panels.",
    render,
};

/// Seed of the ground truth the errors are measured against, and of its twin for the noise.
const TRUTH_SEEDS: [u64; 2] = [1, 2];
/// Seed of the jittered supersampling (different from the truth's).
const JITTER_SEED: u64 = 99;

/// The fastest of a few renders of `method`: fewer repeats for the slow ones.
fn timed(scene: &Checkerboard, method: Method, texture: &FilteredTexture) -> (Frame, f64) {
    let start = Instant::now();
    let frame = scene.render(method, texture, JITTER_SEED);
    let mut best = start.elapsed().as_secs_f64();
    let repeats = if best < 0.02 {
        9
    } else if best < 0.2 {
        3
    } else {
        0
    };
    for _ in 0..repeats {
        let start = Instant::now();
        let again = scene.render(method, texture, JITTER_SEED);
        best = best.min(start.elapsed().as_secs_f64());
        std::hint::black_box(again);
    }
    (frame, best)
}

/// Whether `method` sees only the nearest-texel texture of level 0, which is the analytic
/// checkerboard at both sizes: point samples of it, or Catmull's exact averages of it over
/// pieces of the plane (through the summed-area table).
fn point_sampled(method: Method) -> bool {
    matches!(
        method,
        Method::Point
            | Method::Crow
            | Method::Catmull(_)
            | Method::Supersample { .. }
            | Method::Jittered { .. }
    )
}

/// Writes the files into `out_dir` and returns their paths (SVG first).
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let scene = Checkerboard::BENCHMARK;
    let start = Instant::now();
    let truth = scene.ground_truth(TruthSamples::BENCHMARK, TRUTH_SEEDS[0]);
    let twin = scene.ground_truth(TruthSamples::BENCHMARK, TRUTH_SEEDS[1]);
    let truth_seconds = start.elapsed().as_secs_f64() / 2.0;
    let sigma = rmse(&truth, &twin) / 2f64.sqrt();
    let bands = scene.bands();
    let band_sigma = |rows: std::ops::Range<u32>| {
        let r = rows.start as usize * 512..rows.end as usize * 512;
        rmse(&truth[r.clone()], &twin[r]) / 2f64.sqrt()
    };
    println!(
        "ground truth: {truth_seconds:.2} s per seed; its noise sigma = {sigma:.2e} \
         (far {:.2e}, middle {:.2e}, near {:.2e})",
        band_sigma(bands.far.clone()),
        band_sigma(bands.middle.clone()),
        band_sigma(bands.near.clone())
    );

    let mut rows = Vec::new();
    let mut detail = String::from(
        "texture,method,param,rmse,rmse_far,rmse_middle,rmse_near,mean_signed_error,psnr,texel_reads_per_pixel,seconds\n",
    );
    let mut frames_512: Vec<(Method, Frame, f64)> = Vec::new();
    for n in [512, 128] {
        let texture = FilteredTexture::new(&checker_texture(n));
        println!("texture {n} x {n}");
        println!(
            "  {:14} {:5} {:>8} {:>8} {:>8} {:>8} {:>9} {:>6} {:>8} {:>9}",
            "method",
            "param",
            "RMSE",
            "far",
            "middle",
            "near",
            "mean err",
            "PSNR",
            "reads",
            "ms/frame"
        );
        for method in Method::all() {
            // Methods that only point-sample level 0 see the analytic checkerboard itself
            // (nearest-texel reconstruction is exact at both sizes): their frames do not
            // depend on the texture's size, so the 128² run reuses the 512² frames.
            let (frame, seconds) = match frames_512.iter().find(|(m, _, _)| *m == method) {
                Some((_, frame, seconds)) if n == 128 && point_sampled(method) => {
                    (frame.clone(), *seconds)
                }
                _ => timed(&scene, method, &texture),
            };
            let Metrics {
                rmse,
                psnr,
                bands,
                mean_signed_error,
                texel_reads_per_pixel,
            } = scene.metrics(&frame, &truth);
            println!(
                "  {:14} {:5} {rmse:8.5} {:8.5} {:8.5} {:8.5} {mean_signed_error:+9.5} {psnr:6.2} {texel_reads_per_pixel:8.1} {:9.2}",
                method.name(),
                method.param(),
                bands.far,
                bands.middle,
                bands.near,
                seconds * 1e3
            );
            detail += &format!(
                "{n},{},{},{rmse},{},{},{},{mean_signed_error},{psnr},{texel_reads_per_pixel},{seconds}\n",
                method.name(),
                method.param(),
                bands.far,
                bands.middle,
                bands.near,
            );
            if n == 512 {
                rows.push(Measurement::new(
                    method.name(),
                    method.param(),
                    rmse,
                    seconds,
                ));
                frames_512.push((method, frame, seconds));
            }
        }
    }

    // The truth's noise must sit well under the smallest error it measures.
    let smallest = rows.iter().map(|r| r.error).fold(f64::MAX, f64::min);
    if sigma > 0.1 * smallest {
        return Err(format!(
            "ground-truth noise {sigma:.2e} is not well under the smallest error {smallest:.2e}"
        )
        .into());
    }

    let svg = out_dir.join(format!("{}.svg", FIGURE.name));
    let csv = out_dir.join(format!("{}.csv", FIGURE.name));
    let csv_detail = out_dir.join(format!("{}_detail.csv", FIGURE.name));
    plot_error_vs_seconds(
        &svg,
        "Texture filtering on the receding checkerboard (512 x 256, texture 512^2)",
        "time per frame (2 threads)",
        "RMSE against the box-filtered truth",
        &rows,
    )?;
    write_csv(&csv, &rows)?;
    write_text(&csv_detail, &detail)?;
    Ok(FigureOutput {
        files: vec![svg, csv, csv_detail],
        measured: measured(&rows, sigma),
    })
}

/// The caption's numbers from this run: every method's RMSE (texture 512²),
/// how fast point supersampling converges, the truth's own noise, and the
/// Pareto front (the lower left edge of the chart).
fn measured(rows: &[Measurement], sigma: f64) -> String {
    let label = |r: &Measurement| match r.param.as_str() {
        "" => r.method.clone(),
        param => format!("{} {param}", r.method),
    };
    let errors: Vec<String> = rows
        .iter()
        .map(|r| format!("{} {:.3}", label(r), r.error))
        .collect();
    // The order of convergence p of E ∝ k^-p between the coarsest and the finest grid.
    let ss = |k: &str| rows.iter().find(|r| r.method == "ss" && r.param == k);
    let order = match (ss("2"), ss("16")) {
        (Some(a), Some(b)) => (a.error / b.error).ln() / 8f64.ln(),
        _ => f64::NAN,
    };
    // Catmull's subdivision from the coarsest limit to the finest.
    let catmull: Vec<&Measurement> = rows.iter().filter(|r| r.method == "catmull").collect();
    let catmull = match (catmull.first(), catmull.last()) {
        (Some(a), Some(b)) => format!(
            " Catmull's subdivision from limit {} to {} pixel: RMSE {:.4} to {:.4}, time x{:.0}.",
            a.param,
            b.param,
            a.error,
            b.error,
            b.seconds / a.seconds
        ),
        _ => String::new(),
    };
    format!(
        "Measured: RMSE {}. Point supersampling's error falls as k^-{order:.2} from k = 2 to \
         16.{catmull} The truth's own noise is {sigma:.1e}. The Pareto front, fastest first: {}.",
        errors.join(", "),
        describe_pareto_front(rows)
    )
}
