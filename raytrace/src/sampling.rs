//! Anti-aliasing, section 5.3.4: how many rays a pixel gets, and where.
//!
//! One ray through each pixel centre samples the image once per pixel, so an
//! edge or a checker finer than a pixel aliases (jaggies, moiré). The section's
//! remedies, all as [`Sampler`]s:
//!
//! - **one ray** through the pixel centre `(i + 0.5, j + 0.5)` (the scene
//!   files' `"none"`);
//! - **regular supersampling**: an `n × n` grid at `(i + (a + 0.5)/n, j + (b + 0.5)/n)`,
//!   `a, b = 0..n−1`, box-averaged; `n = 3` is the scene files' `"ss3"`, the
//!   same sample positions as rendering at 3W × 3H and averaging 3 × 3 blocks;
//! - **adaptive supersampling**: three rays first, on the diagonal of the
//!   pixel's 3 × 3 grid (its centre and the sub-pixel centres of the top-left
//!   and bottom-right cells); only where they differ by more than a threshold
//!   (the largest channel difference) is the pixel divided into its 3 × 3
//!   cells, each treated the same way one level down (the diagonal cells
//!   reuse the rays already traced). It spends rays only at edges, but a
//!   feature that none of the first three rays sees (a pole thinner than a
//!   third of a pixel off the diagonal, a distant sphere) is missed entirely;
//! - **stochastic (jittered) sampling**: one ray at a random point of each
//!   cell of an `n × n` grid, trading aliasing for noise. The random numbers
//!   come from a [`SplitMix64`] seeded from the pixel's `(i, j)` and a seed,
//!   so every pixel's rays — and the image — are the same, bit for bit,
//!   whatever the number of threads or the order the pixels are rendered in.
//!
//! - **statistical ray tracing**: random rays one at a time, until the mean
//!   is known well enough: after each ray the 95 % confidence interval of the
//!   mean colour, `mean ± 1.96·s/√n` (`s` the sample standard deviation of
//!   the `n` colours, per channel), is compared with a tolerance, and the
//!   pixel stops when it is narrower in every channel (or at a maximum). Flat
//!   pixels stop at the minimum, edges and noisy ones take many rays. Its
//!   failure: where the first few rays agree by chance (all of them miss a
//!   small feature), `s = 0` and the interval has no width, so the pixel
//!   stops at once with the wrong colour; the minimum count is the remedy
//!   (`statistical_sampling_with_two_rays_minimum_stops_on_a_chance_agreement`).
//!
//! Every sampler calls `radiance(x, y)` with image-plane coordinates in
//! pixels (`x` right, `y` down from the image's top-left corner, as
//! [`crate::camera::ViewingTransform::primary_ray`] takes them).

use lighting::Color;
use lighting::random::SplitMix64;

/// How the rays of one pixel are placed (section 5.3.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Sampler {
    /// One ray through the pixel centre.
    Centre,
    /// An `n × n` regular grid, box-averaged (`n = 3`: the scene files' `ss3`).
    Regular {
        /// Rays per side, ≥ 1.
        n: u32,
    },
    /// Three rays on the 3 × 3 grid's diagonal, subdivided 3 × 3 where they differ.
    Adaptive {
        /// Subdivide when two of the three colours differ by more than this in some channel.
        threshold: f32,
        /// How many times a cell may be divided (1: at most the 3 × 3 grid).
        max_level: u32,
    },
    /// One ray at a random point of each cell of an `n × n` grid.
    Jittered {
        /// Cells per side, ≥ 1.
        n: u32,
        /// Mixed with the pixel's `(i, j)` to seed its random numbers.
        seed: u64,
    },
    /// Random rays until the 95 % confidence interval of the mean is narrower than `half_width`.
    Statistical {
        /// Rays always traced before the interval is looked at, ≥ 2.
        min_rays: u32,
        /// Rays at most.
        max_rays: u32,
        /// Stop when `1.96·s/√n ≤ half_width` in every channel.
        half_width: f32,
        /// Mixed with the pixel's `(i, j)` to seed its random numbers.
        seed: u64,
    },
}

/// The 95 % normal quantile: the interval `mean ± Z_95·s/√n` holds the true mean 95 % of the time.
pub const Z_95: f32 = 1.96;

/// The running mean and spread of a pixel's colours (Welford's update, stable in `f32`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RunningMean {
    /// Colours seen.
    pub n: u32,
    /// Their mean.
    pub mean: Color,
    /// The sum of squared differences from the mean, per channel.
    m2: Color,
}

impl RunningMean {
    /// Adds one colour.
    pub fn add(&mut self, c: Color) {
        self.n += 1;
        let delta = c - self.mean;
        self.mean += delta / self.n as f32;
        self.m2 += delta * (c - self.mean);
    }

    /// The half-width `Z_95·s/√n` of the 95 % confidence interval of the mean, per channel (∞ below 2 colours).
    ///
    /// ```
    /// use raytrace::sampling::RunningMean;
    /// use glam::Vec3;
    /// let mut m = RunningMean::default();
    /// for c in [0.0, 1.0, 0.0, 1.0] {
    ///     m.add(Vec3::splat(c));
    /// }
    /// // s² = 1/3 (4 colours, unbiased), so 1.96·√(1/3)/2 = 0.566.
    /// assert!((m.half_width().x - 0.566).abs() < 1e-3);
    /// ```
    pub fn half_width(&self) -> Color {
        if self.n < 2 {
            return Color::splat(f32::INFINITY);
        }
        let variance = self.m2 / (self.n - 1) as f32;
        Z_95 * (variance / self.n as f32).max(Color::ZERO).powf(0.5)
    }
}

/// A pixel's colour and the number of rays it took.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelSample {
    /// The average of the rays' colours (weighted by the cells they stand for).
    pub color: Color,
    /// How many primary rays were traced.
    pub rays: u32,
}

impl Sampler {
    /// The scene files' `"ss3"`: the 3 × 3 regular grid.
    pub const SS3: Sampler = Sampler::Regular { n: 3 };

    /// The colour of pixel `(i, j)`, from rays placed by this sampler.
    ///
    /// `radiance(x, y)` traces the primary ray through the image point `(x, y)`.
    ///
    /// ```
    /// use raytrace::sampling::Sampler;
    /// use glam::Vec3;
    /// // An edge at x = 10.5 crossing pixel 10: the left half is white.
    /// let edge = |x: f32, _y: f32| if x < 10.5 { Vec3::ONE } else { Vec3::ZERO };
    /// assert_eq!(Sampler::Centre.sample_pixel(10, 0, edge).color, Vec3::ZERO);
    /// let ss = Sampler::Regular { n: 4 }.sample_pixel(10, 0, edge);
    /// assert_eq!((ss.color, ss.rays), (Vec3::splat(0.5), 16));
    /// ```
    pub fn sample_pixel(
        &self,
        i: u32,
        j: u32,
        mut radiance: impl FnMut(f32, f32) -> Color,
    ) -> PixelSample {
        let (x0, y0) = (i as f32, j as f32);
        match *self {
            Sampler::Centre => PixelSample {
                color: radiance(x0 + 0.5, y0 + 0.5),
                rays: 1,
            },
            Sampler::Regular { n } => {
                let n = n.max(1);
                let mut sum = Color::ZERO;
                for b in 0..n {
                    for a in 0..n {
                        let x = x0 + (a as f32 + 0.5) / n as f32;
                        let y = y0 + (b as f32 + 0.5) / n as f32;
                        sum += radiance(x, y);
                    }
                }
                PixelSample {
                    color: sum / (n * n) as f32,
                    rays: n * n,
                }
            }
            Sampler::Adaptive {
                threshold,
                max_level,
            } => {
                let mut rays = 0;
                let mut counted = |x: f32, y: f32| {
                    rays += 1;
                    radiance(x, y)
                };
                let color = adaptive_cell(
                    (x0 + 0.5, y0 + 0.5),
                    1.0,
                    max_level,
                    threshold,
                    None,
                    &mut counted,
                );
                PixelSample { color, rays }
            }
            Sampler::Jittered { n, seed } => {
                let n = n.max(1);
                let mut rng = SplitMix64::for_pixel(i, j, seed);
                let mut sum = Color::ZERO;
                for b in 0..n {
                    for a in 0..n {
                        let x = x0 + (a as f32 + rng.next_f32()) / n as f32;
                        let y = y0 + (b as f32 + rng.next_f32()) / n as f32;
                        sum += radiance(x, y);
                    }
                }
                PixelSample {
                    color: sum / (n * n) as f32,
                    rays: n * n,
                }
            }
            Sampler::Statistical {
                min_rays,
                max_rays,
                half_width,
                seed,
            } => {
                let (min_rays, max_rays) = (min_rays.max(2), max_rays.max(min_rays.max(2)));
                let mut rng = SplitMix64::for_pixel(i, j, seed);
                let mut mean = RunningMean::default();
                while mean.n < max_rays
                    && (mean.n < min_rays || mean.half_width().max_element() > half_width)
                {
                    mean.add(radiance(x0 + rng.next_f32(), y0 + rng.next_f32()));
                }
                PixelSample {
                    color: mean.mean,
                    rays: mean.n,
                }
            }
        }
    }
}

// ANCHOR: adaptive_cell
/// The adaptive colour of the square cell of side `size` centred at `centre`.
///
/// At the last level the cell is its centre ray. Otherwise three rays on the
/// diagonal of its 3 × 3 grid (`known` is the centre's colour if a parent
/// traced it already); if they agree within `threshold` their mean is the
/// cell's colour, else the average of its nine sub-cells, one level down.
fn adaptive_cell(
    centre: (f32, f32),
    size: f32,
    levels_left: u32,
    threshold: f32,
    known: Option<Color>,
    radiance: &mut impl FnMut(f32, f32) -> Color,
) -> Color {
    let (cx, cy) = centre;
    let c = known.unwrap_or_else(|| radiance(cx, cy));
    if levels_left == 0 {
        return c;
    }
    let step = size / 3.0;
    let top_left = radiance(cx - step, cy - step);
    let bottom_right = radiance(cx + step, cy + step);
    let differ = |p: Color, q: Color| (p - q).abs().max_element() > threshold;
    if !(differ(c, top_left) || differ(c, bottom_right) || differ(top_left, bottom_right)) {
        return (c + top_left + bottom_right) / 3.0;
    }
    let mut sum = Color::ZERO;
    for b in -1i32..=1 {
        for a in -1i32..=1 {
            let known = match (a, b) {
                (0, 0) => Some(c),
                (-1, -1) => Some(top_left),
                (1, 1) => Some(bottom_right),
                _ => None,
            };
            let sub = (cx + a as f32 * step, cy + b as f32 * step);
            sum += adaptive_cell(sub, step, levels_left - 1, threshold, known, radiance);
        }
    }
    sum / 9.0
}
// ANCHOR_END: adaptive_cell

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn ss3_samples_the_nine_centres_of_the_three_times_larger_image() {
        let mut seen = Vec::new();
        Sampler::SS3.sample_pixel(2, 5, |x, y| {
            seen.push((x * 3.0, y * 3.0));
            Vec3::ZERO
        });
        // Pixel (2, 5) of the W × H image is pixels 6..9 × 15..18 of the 3W × 3H one.
        let expected: Vec<_> = (15..18)
            .flat_map(|b| (6..9).map(move |a| (a as f32 + 0.5, b as f32 + 0.5)))
            .collect();
        for ((x, y), (ex, ey)) in seen.iter().zip(&expected) {
            assert!((x - ex).abs() < 1e-4 && (y - ey).abs() < 1e-4);
        }
        assert_eq!(seen.len(), 9);
    }

    #[test]
    fn adaptive_sampling_spends_three_rays_where_the_pixel_is_flat() {
        let s = Sampler::Adaptive {
            threshold: 0.1,
            max_level: 2,
        };
        assert_eq!(s.sample_pixel(0, 0, |_, _| Vec3::ONE).rays, 3);
    }

    #[test]
    fn adaptive_sampling_at_one_level_and_zero_threshold_is_ss3_at_an_edge() {
        let edge = |x: f32, _y: f32| if x < 0.4 { Vec3::ONE } else { Vec3::ZERO };
        let adaptive = Sampler::Adaptive {
            threshold: 0.0,
            max_level: 1,
        }
        .sample_pixel(0, 0, edge);
        let ss3 = Sampler::SS3.sample_pixel(0, 0, edge);
        assert_eq!(adaptive.rays, 9);
        assert!((adaptive.color - ss3.color).abs().max_element() < 1e-6);
    }

    #[test]
    fn adaptive_sampling_misses_a_pole_that_its_first_three_rays_do_not_see() {
        // A thin vertical pole at x in [0.75, 0.8): off the diagonal samples at x = 1/6, 1/2, 5/6.
        let pole = |x: f32, _y: f32| {
            if (0.75..0.8).contains(&x) {
                Vec3::ONE
            } else {
                Vec3::ZERO
            }
        };
        let adaptive = Sampler::Adaptive {
            threshold: 0.01,
            max_level: 3,
        }
        .sample_pixel(0, 0, pole);
        let regular = Sampler::Regular { n: 16 }.sample_pixel(0, 0, pole);
        assert_eq!(adaptive.color, Vec3::ZERO);
        assert!(regular.color.x > 0.0);
    }

    #[test]
    fn jittered_samples_stay_in_their_cells_and_repeat_for_the_same_pixel() {
        let sampler = Sampler::Jittered { n: 4, seed: 9 };
        let mut first = Vec::new();
        sampler.sample_pixel(3, 7, |x, y| {
            first.push((x, y));
            Vec3::ZERO
        });
        for (k, &(x, y)) in first.iter().enumerate() {
            let (a, b) = ((k % 4) as f32, (k / 4) as f32);
            assert!((3.0 + a / 4.0..3.0 + (a + 1.0) / 4.0).contains(&x));
            assert!((7.0 + b / 4.0..7.0 + (b + 1.0) / 4.0).contains(&y));
        }
        let mut again = Vec::new();
        sampler.sample_pixel(3, 7, |x, y| {
            again.push((x, y));
            Vec3::ZERO
        });
        assert_eq!(first, again);
        let mut neighbour = Vec::new();
        sampler.sample_pixel(4, 7, |x, y| {
            neighbour.push((x - 1.0, y));
            Vec3::ZERO
        });
        assert_ne!(first, neighbour);
    }

    /// A pixel whose left quarter is white: a small feature (true mean 0.25).
    fn quarter(x: f32, _y: f32) -> Color {
        if x.fract() < 0.25 {
            Vec3::ONE
        } else {
            Vec3::ZERO
        }
    }

    fn statistical(min_rays: u32, half_width: f32) -> Sampler {
        Sampler::Statistical {
            min_rays,
            max_rays: 1024,
            half_width,
            seed: 11,
        }
    }

    #[test]
    fn statistical_sampling_stops_at_the_minimum_where_the_pixel_is_flat() {
        let s = statistical(8, 0.01).sample_pixel(3, 4, |_, _| Vec3::splat(0.7));
        assert_eq!((s.rays, s.color), (8, Vec3::splat(0.7)));
    }

    #[test]
    fn statistical_sampling_stops_when_the_confidence_interval_is_narrow_enough() {
        // A half-covered pixel: s ≈ 0.5, so 1.96·0.5/√n ≤ 0.05 at n ≈ 384.
        let half = |x: f32, _y: f32| {
            if x.fract() < 0.5 {
                Vec3::ONE
            } else {
                Vec3::ZERO
            }
        };
        let mut covered = 0;
        // At least 16 rays: all 16 on one side by chance has p = 2·0.5¹⁶ (with 8 it is 0.8 %
        // per pixel, and one pixel in these hundred stops at 8 rays: the failure below).
        for i in 0..100 {
            let s = statistical(16, 0.05).sample_pixel(i, 0, half);
            assert!((330..=450).contains(&s.rays), "{} rays", s.rays);
            covered += usize::from((s.color.x - 0.5).abs() <= 0.05);
        }
        // The interval holds the true mean about 95 % of the time.
        assert!(covered >= 88, "{covered} of 100");
        // Halving the tolerance takes about four times the rays.
        let finer = Sampler::Statistical {
            min_rays: 8,
            max_rays: 4096,
            half_width: 0.025,
            seed: 11,
        }
        .sample_pixel(0, 0, half);
        assert!((1350..=1750).contains(&finer.rays), "{} rays", finer.rays);
    }

    #[test]
    fn statistical_sampling_with_two_rays_minimum_stops_on_a_chance_agreement() {
        let missed = |min_rays: u32| {
            (0..400)
                .filter(|&i| {
                    let s = statistical(min_rays, 0.05).sample_pixel(i, 7, quarter);
                    s.color == Vec3::ZERO
                })
                .count()
        };
        // Failure: both first rays miss the quarter (p = 0.75² = 0.56): s = 0, the pixel stops black.
        let two = missed(2);
        assert!(two > 180, "{two} of 400 missed");
        // Remedy: a minimum of 16 rays, all of which miss with p = 0.75¹⁶ = 1 %.
        let sixteen = missed(16);
        assert!(sixteen < 15, "{sixteen} of 400 missed");
    }
}
