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
//! - **Methods** (`Sampler`): one ray through the pixel centre and the
//!   regular grids 2 × 2, 3 × 3, 4 × 4 (series "regular", labelled by grid);
//!   adaptive supersampling at thresholds 0.3, 0.1, 0.03 and 0.01, with one
//!   level of subdivision (three rays, then the 3 × 3 grid) and with two
//!   (each of the nine cells again three rays, then its own 3 × 3);
//!   jittered sampling with 2 × 2, 3 × 3, 4 × 4 and 8 × 8 cells (4, 9, 16
//!   and 64 rays), seeded per pixel.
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
//!
//! The scene and the rendering are library code: `raytrace::figures::chart_antialiasing`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::chart_antialiasing::FIGURE)
}
