//! # Exercise 14: the principle of mipmapping
//!
//! **The question** (习题 14). Explain in a few sentences how a mipmap keeps
//! a texture from aliasing (Figs. 5.32-5.34): what is stored, how a level is
//! chosen for a pixel, and what it costs in memory, in reads and in
//! accuracy. Back the explanation with numbers: [`memory_ratio`] measures
//! the pyramid's memory, [`error_table`] the error of a mipmapped
//! checkerboard against no filtering.
//!
//! **The answer**, with the measured pyramid ([`texture::mipmap::MipMap`]) and errors.
// ANSWER: ex14
//!
//! 1. **Prefilter once, not per pixel.** A pixel that covers `m × m` texels
//!    should show their average; computing it per pixel costs `m²` reads.
//!    The mipmap computes all such averages in advance, for `m = 1, 2, 4, …`:
//!    level `L + 1` is level `L` averaged in 2 × 2 boxes (Fig. 5.32), down to
//!    one texel. For the 512 × 512 checker texture the levels are 512, 256,
//!    …, 1 (ten levels), and every level has the same mean, 0.5: the box
//!    filter keeps the mean (exactly for power-of-two sizes; odd sizes
//!    `n → ⌊n/2⌋` use the exact box average over the `n/⌊n/2⌋` texels each new
//!    texel covers, so they keep it too). The 8 × 8 checks are sharp up to
//!    level 6 (a check is 1 texel there), and from level 7 on, where a texel
//!    is larger than a check, every texel is 0.5: grey, as a pixel that
//!    covers several checks should be.
//! 2. **Memory: one third more.** `1 + 1/4 + 1/16 + … = 4/3`: measured,
//!    349 525 texels for 262 144 in level 0, a ratio of 1.33333. (Williams
//!    packed the three colour planes of all levels into a square twice the
//!    texture's side: the same 4/3.)
//! 3. **Choose the level from the footprint.** The pixel's footprint in
//!    level-0 texels, `ρ = max(|d(a,b)/dpx|, |d(a,b)/dpy|)`, gives the level
//!    `λ = log2 ρ` ([`texture::footprint::Footprint::lambda`]); in level λ
//!    a texel is as large as the pixel's footprint, so one bilinear lookup
//!    there is (about) the average over the footprint: constant cost, 4 reads,
//!    whatever the distance. Trilinear filtering blends the two levels
//!    around λ (8 reads), so the level changes smoothly (no visible seams
//!    where λ crosses an integer, Fig. 5.33).
//! 4. **What it costs in accuracy.** Measured on the receding checkerboard
//!    ([`texture::checkerboard`]) at a reduced size (128 × 64 pixels, same
//!    camera and texture, truth with 256 samples along y), RMSE against the
//!    exact box-filtered image (the test below recomputes them):
//!
//!    | method | RMSE | reads per pixel |
//!    |---|---|---|
//!    | none (point sampling) | 0.283 | 1 |
//!    | mipmap, nearest level | 0.094 | 4 |
//!    | mipmap, trilinear | 0.091 | 7.6 |
//!
//!    and on the full benchmark (512 × 256, `chart_texture_filtering`):
//!    0.197, 0.080 and 0.077. The mipmap removes most of the aliasing for
//!    4 to 8 reads. What is left is its blur: λ follows the *longer* side of
//!    the footprint, so where the footprint is long and thin (near the
//!    horizon, anisotropy 8 to 512) the mipmap averages across the short
//!    side too, and the far checks turn grey too early; anisotropic filters
//!    (EWA, 0.041) and supersampling with a mipmap per sample (0.036) do better.
// ANSWER_END: ex14
//!
//! ## Activity
//!
//! - Run `cargo run --release -p texture --example fig5_34_antialiasing` and
//!   compare the mipmap panel with the none panel near the horizon.
//! - Change the level rule to [`texture::footprint::LevelRule::Pbrt`] (one
//!   level blurrier): how much does the error grow?
//!
//! ## See also
//!
//! [`texture::mipmap`], [`texture::sampler`], [`texture::checkerboard`].

use texture::checkerboard::{Checkerboard, Method, TruthSamples, checker_texture};
use texture::footprint::LevelRule;
use texture::mipmap::MipMap;
use texture::sampler::FilteredTexture;

/// The ratio of a mipmap's texels (all levels) to its level 0's: the memory overhead plus one.
///
/// ```
/// let ratio = exercises::ex14::memory_ratio(512);
/// assert!((ratio - 4.0 / 3.0).abs() < 1e-5);
/// ```
pub fn memory_ratio(size: u32) -> f64 {
    // ANSWER: ex14
    let m = MipMap::new(&checker_texture(size));
    m.texel_count() as f64 / (size as f64 * size as f64)
    // ANSWER_END: ex14
}

/// One row of the error table: a method's RMSE and its texel reads per pixel.
#[derive(Clone, Debug, PartialEq)]
pub struct ErrorRow {
    /// The method.
    pub method: Method,
    /// The RMSE against the exact box-filtered image.
    pub rmse: f64,
    /// Texel reads per pixel.
    pub reads_per_pixel: f64,
}

/// The error table of the answer on the reduced benchmark (128 × 64): none, mip-nearest, trilinear.
pub fn error_table() -> Vec<ErrorRow> {
    // ANSWER: ex14
    let scene = Checkerboard {
        width: 128,
        height: 64,
    };
    let samples = TruthSamples {
        per_pixel: 256,
        far_rows: 8,
        far_per_pixel: 1024,
    };
    let truth = scene.ground_truth(samples, 1);
    let texture = FilteredTexture::new(&checker_texture(512));
    [
        Method::Point,
        Method::MipNearest(LevelRule::OpenGl),
        Method::Trilinear(LevelRule::OpenGl),
    ]
    .into_iter()
    .map(|method| {
        let m = scene.metrics(&scene.render(method, &texture, 0), &truth);
        ErrorRow {
            method,
            rmse: m.rmse,
            reads_per_pixel: m.texel_reads_per_pixel,
        }
    })
    .collect()
    // ANSWER_END: ex14
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pyramid_costs_one_third_more_memory() {
        assert!((memory_ratio(512) - 4.0 / 3.0).abs() < 1e-5);
        let m = MipMap::new(&checker_texture(512));
        assert_eq!(m.texel_count(), 349_525);
        assert_eq!(m.level_count(), 10);
    }

    #[test]
    fn every_level_keeps_the_mean_and_the_checks_turn_grey_where_a_texel_outgrows_a_check() {
        let m = MipMap::new(&checker_texture(512));
        for (l, level) in m.levels().iter().enumerate() {
            let mean = level.texels().iter().map(|c| c.x as f64).sum::<f64>()
                / level.texels().len() as f64;
            assert_eq!(mean, 0.5, "level {l}");
            let grey = level.texels().iter().all(|c| c.x == 0.5);
            assert_eq!(grey, l >= 7, "level {l}");
        }
    }

    #[test]
    fn the_error_table_is_as_the_answer_states_and_the_mipmap_beats_no_filtering() {
        let rows = error_table();
        let rmse: Vec<f64> = rows.iter().map(|r| r.rmse).collect();
        for (got, stated) in rmse.iter().zip([0.283, 0.094, 0.091]) {
            assert!((got - stated).abs() < 0.002, "{rmse:?}");
        }
        assert!(rmse[2] < rmse[1] && rmse[1] < rmse[0]);
        assert_eq!(rows[0].reads_per_pixel, 1.0);
        assert_eq!(rows[1].reads_per_pixel, 4.0);
        assert!((rows[2].reads_per_pixel - 7.6).abs() < 0.05);
    }
}
