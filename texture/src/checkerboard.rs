//! The receding-checkerboard benchmark (`shared/bench/texture-checkerboard.md`):
//! the scene on which every antialiasing method of 5.4.3 is measured.
//!
//! A checkerboard on the ground plane, seen from a pinhole camera one unit
//! above it looking at the horizon: near the bottom of the image a check
//! covers many pixels (magnification), near the top a pixel covers many
//! checks and the footprint is hundreds of times longer than wide (the
//! aliasing of Figs. 5.29-5.30). Everything is known in closed form, so the
//! pixel footprints are exact and the ground truth is computed, not guessed.
//!
//! - **Image** `W × H` (the benchmark: 512 × 256, [`Checkerboard::BENCHMARK`]),
//!   square pixels; pixel `(i, j)` is column i from the left, row j from the
//!   top, covering the film rectangle `[i, i+1] × [j, j+1]`.
//! - **Camera** at `(0, 1, 0)` looking along +z, image plane at distance 1,
//!   90° horizontal field of view: film point `(px, py)` → screen
//!   `sx = 2px/W − 1`, `sy = −2py/W` (for the benchmark `−py/256`: the top
//!   edge is the horizon, the bottom row looks 45° down); ray `(sx, sy, 1)`.
//! - **Plane** y = 0: `u = sx/(−sy)`, `v = 1/(−sy)`, with `−sy ≥ 10⁻⁹`; with
//!   `k = 2/W`: `du/dpx = k/(−sy)`, `du/dpy = −sx·k/sy²`, `dv/dpx = 0`,
//!   `dv/dpy = −k/sy²` ([`Checkerboard::footprint`]).
//! - **Checks** 0.25 wide: 1 where `⌊u/0.25⌋ + ⌊v/0.25⌋` is even, else 0
//!   ([`checker`]).
//! - **Texture** `n × n` holding 8 × 8 checks (512: 64 texels per check; 128:
//!   16, so that the near rows magnify), repeat wrap, period 2:
//!   `(s, t) = (u/2, v/2)`; its nearest-texel reconstruction *is* the
//!   analytic checkerboard ([`checker_texture`]).
//! - **Ground truth** ([`Checkerboard::ground_truth`]): the box-filtered
//!   pixel integral of the analytic checkerboard. Along x it is exact: on a
//!   scan line `u` is linear in `px`, and the integral of a square wave is
//!   closed-form ([`Checkerboard::scanline_average`]); along y it takes
//!   stratified jittered samples, 1024 per pixel, 8192 in rows 0-31.
//! - **Methods** ([`Method`]) and **metrics** ([`Metrics`]) as the
//!   benchmark lists them.
//!
//! Renders are deterministic and parallel by rows (rayon): jittered samples
//! come from a generator seeded per pixel.

use crate::catmull::{Subdivision, SurfaceView, catmull};
use crate::footprint::{Footprint, LevelRule};
use crate::mapping::LinearMap;
use crate::mipmap::MipFilter;
use crate::sampler::{Filter, FilteredTexture, Lookup, crow};
use crate::texture::Texture;
use glam::{DVec2, Vec2, Vec3};
use lighting::random::SplitMix64;
use rayon::prelude::*;
use raytrace::checker::is_even_cell;
use std::ops::Range;

/// The width of one check on the plane, in world units.
pub const CHECK_SIZE: f64 = 0.25;

/// The texture's period on the plane: `(s, t) = (u, v)/PERIOD`.
pub const PERIOD: f64 = 2.0;

/// The smallest `−sy` (how far below the horizon a film point looks): the
/// horizon itself would be infinitely far.
pub const HORIZON_CLAMP: f64 = 1e-9;

/// The plane's (u, v) to the texture's (s, t): `(u, v)/PERIOD`.
pub const TO_ST: LinearMap = LinearMap {
    scale: Vec2::splat((1.0 / PERIOD) as f32),
    offset: Vec2::ZERO,
};

/// The limits (in pixels) of Catmull's subdivision on the chart: too coarse (4, 2), his one
/// pixel, and half a pixel (each halving quadruples the time: 0.5 takes about a minute a frame).
pub const CATMULL_LIMITS: [f64; 4] = [4.0, 2.0, 1.0, 0.5];

/// The analytic checkerboard: 1 where `⌊u/0.25⌋ + ⌊v/0.25⌋` is even, else 0
/// ([`raytrace::checker::is_even_cell`] on `(u, v)` in units of checks).
///
/// ```
/// use texture::checkerboard::checker;
/// assert_eq!(checker(0.1, 0.1), 1.0);
/// assert_eq!(checker(0.3, 0.1), 0.0);
/// assert_eq!(checker(-0.1, 0.1), 0.0); // ⌊−0.4⌋ = −1
/// ```
pub fn checker(u: f64, v: f64) -> f64 {
    if is_even_cell([u / CHECK_SIZE, v / CHECK_SIZE]) {
        1.0
    } else {
        0.0
    }
}

/// The `n × n` checker texture of 8 × 8 checks: texel `(a, b)` is 1 where
/// `⌊a/(n/8)⌋ + ⌊b/(n/8)⌋` is even (`n` a multiple of 8; the same
/// [`is_even_cell`] as [`checker`]), repeat wrap.
///
/// # Panics
/// If `n` is not a positive multiple of 8.
pub fn checker_texture(n: u32) -> Texture {
    assert!(
        n > 0 && n.is_multiple_of(8),
        "8 × 8 checks need n a multiple of 8"
    );
    let per_check = n / 8;
    let checks = |a: u32| f64::from(a) / f64::from(per_check);
    Texture::from_fn(n, n, |a, b| {
        Vec3::splat(u32::from(is_even_cell([checks(a), checks(b)])) as f32)
    })
}

/// Stratified jittered samples of the ground truth along y.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TruthSamples {
    /// Samples per pixel in the rows below the far band.
    pub per_pixel: u32,
    /// How many rows from the top (the horizon) get [`TruthSamples::far_per_pixel`].
    pub far_rows: u32,
    /// Samples per pixel there.
    pub far_per_pixel: u32,
}

impl TruthSamples {
    /// The benchmark's: 1024 per pixel, 8192 in rows 0-31.
    pub const BENCHMARK: TruthSamples = TruthSamples {
        per_pixel: 1024,
        far_rows: 32,
        far_per_pixel: 8192,
    };
}

/// A grey image of the benchmark, row by row from the top, and what it cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The pixel values, linear, row by row from the top.
    pub values: Vec<f32>,
    /// Texel (or table entry) reads over the whole frame.
    pub texel_reads: u64,
}

impl Frame {
    /// The frame as a grey linear image, for [`lighting::output::write_png`].
    pub fn to_image(&self) -> lighting::output::LinearImage {
        lighting::output::LinearImage::from_fn(self.width, self.height, |x, y| {
            image::Rgb([self.values[(y * self.width + x) as usize]; 3])
        })
    }
}

/// The benchmark's methods: one lookup per pixel from its footprint, several point samples,
/// or Catmull's subdivision of the plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// The nearest texel of level 0 at the pixel centre.
    Point,
    /// Bilinear in level 0 at the pixel centre.
    Bilinear,
    /// Crow's four-corner average: the nearest texel at each of the pixel's corners, averaged.
    Crow,
    /// Bilinear in level `round(λ)`, λ by the rule.
    MipNearest(LevelRule),
    /// Trilinear between the two levels around λ, λ by the rule.
    Trilinear(LevelRule),
    /// The summed-area table over the footprint's bounding rectangle.
    SummedArea,
    /// EWA, α = 2, maximum anisotropy 8.
    Ewa,
    /// Catmull's prefilter: the plane subdivided until its pieces are small
    /// enough by the rule, each piece's texels averaged ([`crate::catmull`]).
    Catmull(Subdivision),
    /// `k × k` ordered-grid supersampling with point samples.
    Supersample {
        /// Samples per side.
        k: u32,
    },
    /// 3 × 3 ordered-grid supersampling with a trilinear (OpenGL λ) lookup per
    /// sample, its derivatives scaled by 1/3.
    Supersample3Trilinear,
    /// `k × k` jittered supersampling with point samples.
    Jittered {
        /// Strata per side.
        k: u32,
    },
}

impl Method {
    /// Every method of the benchmark, in the chart's order.
    pub fn all() -> Vec<Method> {
        let mut all = vec![
            Method::Point,
            Method::Bilinear,
            Method::Crow,
            Method::MipNearest(LevelRule::OpenGl),
            Method::Trilinear(LevelRule::OpenGl),
            Method::Trilinear(LevelRule::Pbrt),
            Method::SummedArea,
            Method::Ewa,
        ];
        all.extend(
            CATMULL_LIMITS.map(|limit| Method::Catmull(Subdivision::ProjectedSize { limit })),
        );
        all.extend([2, 3, 4, 8, 16].map(|k| Method::Supersample { k }));
        all.push(Method::Supersample3Trilinear);
        all.push(Method::Jittered { k: 32 });
        all
    }

    /// The method's name in the CSV: `point`, `bilinear`, `crow`, `mip_nearest`,
    /// `trilinear`, `sat`, `ewa`, `catmull` (on the projected size),
    /// `catmull_depth` (a fixed depth), `ss`, `ss3_trilinear`, `jitter32`.
    pub fn name(&self) -> String {
        match self {
            Method::Point => "point".into(),
            Method::Bilinear => "bilinear".into(),
            Method::Crow => "crow".into(),
            Method::MipNearest(_) => "mip_nearest".into(),
            Method::Trilinear(_) => "trilinear".into(),
            Method::SummedArea => "sat".into(),
            Method::Ewa => "ewa".into(),
            Method::Catmull(Subdivision::ProjectedSize { .. }) => "catmull".into(),
            Method::Catmull(Subdivision::FixedDepth { .. }) => "catmull_depth".into(),
            Method::Supersample { .. } => "ss".into(),
            Method::Supersample3Trilinear => "ss3_trilinear".into(),
            Method::Jittered { k } => format!("jitter{k}"),
        }
    }

    /// The method's parameter in the CSV: the level rule (`gl`, `pbrt`), `k`,
    /// Catmull's limit in pixels or his fixed depth, or empty.
    pub fn param(&self) -> String {
        match self {
            Method::MipNearest(rule) | Method::Trilinear(rule) => rule.name().into(),
            Method::Catmull(Subdivision::ProjectedSize { limit }) => limit.to_string(),
            Method::Catmull(Subdivision::FixedDepth { depth }) => depth.to_string(),
            Method::Supersample { k } => k.to_string(),
            _ => String::new(),
        }
    }
}

/// The benchmark's scene at some image size.
///
/// ```
/// use texture::checkerboard::Checkerboard;
/// let c = Checkerboard::BENCHMARK;
/// // The centre of the bottom row's middle pixel looks 45° down, just right of straight ahead.
/// let p = c.plane(256.5, 255.5);
/// assert!((p.y - 256.0 / 255.5).abs() < 1e-12 && p.x > 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Checkerboard {
    /// Image width in pixels (90° across).
    pub width: u32,
    /// Image height in pixels (the top edge is the horizon).
    pub height: u32,
}

impl Checkerboard {
    /// The benchmark's image: 512 × 256.
    pub const BENCHMARK: Checkerboard = Checkerboard {
        width: 512,
        height: 256,
    };

    /// `k = 2/W`: screen units per pixel.
    fn k(&self) -> f64 {
        2.0 / self.width as f64
    }

    /// Film point `(px, py)` → `(sx, −sy)`, `−sy` clamped to [`HORIZON_CLAMP`].
    fn screen(&self, px: f64, py: f64) -> (f64, f64) {
        let k = self.k();
        (k * px - 1.0, (k * py).max(HORIZON_CLAMP))
    }

    /// Where film point `(px, py)` meets the plane: `(u, v) = (sx/(−sy), 1/(−sy))`.
    pub fn plane(&self, px: f64, py: f64) -> DVec2 {
        let (sx, d) = self.screen(px, py);
        DVec2::new(sx / d, 1.0 / d)
    }

    /// The texture coordinates of film point `(px, py)`: `(u, v)/2`, wrapped to
    /// `[0, 1)` in `f64` before rounding to `f32` (far away u and v are huge).
    pub fn st(&self, px: f64, py: f64) -> Vec2 {
        let uv = self.plane(px, py) / PERIOD;
        Vec2::new(uv.x.rem_euclid(1.0) as f32, uv.y.rem_euclid(1.0) as f32)
    }

    /// The footprint at film point `(px, py)`: [`Checkerboard::st`] and the
    /// analytic derivatives of the module doc, divided by the period.
    // ANCHOR: footprint
    pub fn footprint(&self, px: f64, py: f64) -> Footprint {
        let k = self.k();
        let (sx, d) = self.screen(px, py);
        let v = 1.0 / d;
        let du_dpx = k * v;
        let du_dpy = -sx * k * v * v;
        let dv_dpy = -k * v * v;
        Footprint {
            st: self.st(px, py),
            dst_dx: Vec2::new((du_dpx / PERIOD) as f32, 0.0),
            dst_dy: Vec2::new((du_dpy / PERIOD) as f32, (dv_dpy / PERIOD) as f32),
        }
    }
    // ANCHOR_END: footprint

    /// The exact average of the checkerboard along the scan line at film height
    /// `py`, over pixel column `i` (`px ∈ [i, i+1]`).
    ///
    /// At fixed `py`, `v` is fixed and `u = (k·px − 1)·v` runs linearly from
    /// `u₀` to `u₁`. In units of checks, `w = u/0.25`, the indicator of an even
    /// `⌊w⌋` integrates to `G(w) = ⌊w/2⌋ + min(w − 2⌊w/2⌋, 1)`, so its average is
    /// `(G(w₁) − G(w₀))/(w₁ − w₀)`; where `⌊v/0.25⌋` is odd the checks are
    /// swapped, `1 −` that.
    pub fn scanline_average(&self, i: u32, py: f64) -> f64 {
        let k = self.k();
        let (_, d) = self.screen(0.0, py);
        let v = 1.0 / d;
        let w0 = (k * i as f64 - 1.0) * v / CHECK_SIZE;
        let w1 = (k * (i + 1) as f64 - 1.0) * v / CHECK_SIZE;
        let g = |w: f64| {
            let q = (w / 2.0).floor();
            q + (w - 2.0 * q).min(1.0)
        };
        let even = (g(w1) - g(w0)) / (w1 - w0);
        if is_even_cell([v / CHECK_SIZE]) {
            even
        } else {
            1.0 - even
        }
    }

    /// The ground truth of row `j` with `n` stratified jittered samples along y.
    ///
    /// The row's pixels share the sample heights (one generator per row,
    /// seeded by `(0, j, seed)`): each pixel still gets `n` stratified jittered
    /// samples of its own interval `[j, j+1]`, and the scan line's integral
    /// function `G` is evaluated once per pixel edge instead of twice
    /// ([`Checkerboard::scanline_average`] written out for a whole row).
    fn truth_row(&self, j: u32, n: u32, seed: u64) -> Vec<f64> {
        let mut rng = SplitMix64::for_pixel(0, j, seed);
        let k = self.k();
        let g = |w: f64| {
            let q = (w / 2.0).floor();
            q + (w - 2.0 * q).min(1.0)
        };
        let mut row = vec![0.0; self.width as usize];
        for m in 0..n {
            let xi = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            let py = j as f64 + (m as f64 + xi) / n as f64;
            let (_, d) = self.screen(0.0, py);
            let v = 1.0 / d;
            let odd = !is_even_cell([v / CHECK_SIZE]);
            let edge = |i: u32| (k * i as f64 - 1.0) * v / CHECK_SIZE;
            let (mut w0, mut g0) = (edge(0), g(edge(0)));
            for (i, out) in row.iter_mut().enumerate() {
                let w1 = edge(i as u32 + 1);
                let g1 = g(w1);
                let even = (g1 - g0) / (w1 - w0);
                *out += if odd { 1.0 - even } else { even };
                (w0, g0) = (w1, g1);
            }
        }
        row.iter_mut().for_each(|v| *v /= n as f64);
        row
    }

    /// The ground truth image, row by row from the top: each pixel's box-filtered
    /// integral of the analytic checkerboard, exact along x, `samples` along y.
    ///
    /// Deterministic for a `seed` (one generator per row), whatever the
    /// number of threads. Two seeds give two independent estimates: half the
    /// mean square of their difference is the truth's own noise variance.
    pub fn ground_truth(&self, samples: TruthSamples, seed: u64) -> Vec<f64> {
        (0..self.height)
            .into_par_iter()
            .flat_map_iter(|j| {
                let n = if j < samples.far_rows {
                    samples.far_per_pixel
                } else {
                    samples.per_pixel
                };
                self.truth_row(j, n, seed)
            })
            .collect()
    }

    /// The value of pixel `(i, j)` by `method` from `texture`; `seed` drives the jitter.
    pub fn pixel(
        &self,
        method: Method,
        texture: &FilteredTexture,
        i: u32,
        j: u32,
        seed: u64,
    ) -> Lookup {
        let (x, y) = (i as f64, j as f64);
        let centre = || self.footprint(x + 0.5, y + 0.5);
        let level0 = texture.texture();
        // Point samples at film points, averaged.
        let point_samples = |points: &mut dyn Iterator<Item = (f64, f64)>| {
            let (mut sum, mut n) = (Vec3::ZERO, 0u32);
            for (px, py) in points {
                let st = self.st(px, py);
                sum += level0.nearest(st.x, st.y);
                n += 1;
            }
            Lookup {
                value: sum / n as f32,
                texel_reads: n,
            }
        };
        match method {
            Method::Point => texture.sample(Filter::Point, &centre()),
            Method::Bilinear => texture.sample(Filter::Bilinear, &centre()),
            Method::Crow => crow(
                level0,
                [(x, y), (x + 1.0, y), (x, y + 1.0), (x + 1.0, y + 1.0)]
                    .map(|(px, py)| self.st(px, py)),
            ),
            Method::MipNearest(rule) => texture.sample(
                Filter::Mip {
                    filter: MipFilter::Nearest,
                    rule,
                },
                &centre(),
            ),
            Method::Trilinear(rule) => texture.sample(
                Filter::Mip {
                    filter: MipFilter::Trilinear,
                    rule,
                },
                &centre(),
            ),
            Method::SummedArea => texture.sample(Filter::SummedArea, &centre()),
            Method::Ewa => texture.sample(Filter::Ewa(crate::ewa::Ewa::default()), &centre()),
            Method::Catmull(subdivision) => catmull(self, &TO_ST, &texture.sat, subdivision, i, j),
            Method::Supersample { k } => {
                let kf = k as f64;
                point_samples(&mut (0..k * k).map(|m| {
                    (
                        x + ((m % k) as f64 + 0.5) / kf,
                        y + ((m / k) as f64 + 0.5) / kf,
                    )
                }))
            }
            Method::Supersample3Trilinear => {
                let (mut sum, mut reads) = (Vec3::ZERO, 0);
                for m in 0..9 {
                    let px = x + ((m % 3) as f64 + 0.5) / 3.0;
                    let py = y + ((m / 3) as f64 + 0.5) / 3.0;
                    let fp = self.footprint(px, py).scaled(1.0 / 3.0);
                    let l = texture.mipmap.trilinear(&fp, LevelRule::OpenGl);
                    sum += l.value;
                    reads += l.texel_reads;
                }
                Lookup {
                    value: sum / 9.0,
                    texel_reads: reads,
                }
            }
            Method::Jittered { k } => {
                let mut rng = SplitMix64::for_pixel(i, j, seed);
                let kf = k as f64;
                let mut u = move || (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
                point_samples(&mut (0..k * k).map(|m| {
                    (
                        x + ((m % k) as f64 + u()) / kf,
                        y + ((m / k) as f64 + u()) / kf,
                    )
                }))
            }
        }
    }

    /// Renders the whole image by `method` (rows in parallel, deterministic).
    pub fn render(&self, method: Method, texture: &FilteredTexture, seed: u64) -> Frame {
        let rows: Vec<(Vec<f32>, u64)> = (0..self.height)
            .into_par_iter()
            .map(|j| {
                let mut reads = 0u64;
                let row = (0..self.width)
                    .map(|i| {
                        let l = self.pixel(method, texture, i, j, seed);
                        reads += l.texel_reads as u64;
                        l.value.x
                    })
                    .collect();
                (row, reads)
            })
            .collect();
        Frame {
            width: self.width,
            height: self.height,
            texel_reads: rows.iter().map(|r| r.1).sum(),
            values: rows.into_iter().flat_map(|r| r.0).collect(),
        }
    }

    /// The benchmark's three bands of rows: far (rows 0-31 of 256: anisotropy
    /// 8 to 512), middle (32-127) and near (128-255), scaled to the height.
    pub fn bands(&self) -> Bands<Range<u32>> {
        let h = self.height;
        Bands {
            far: 0..h / 8,
            middle: h / 8..h / 2,
            near: h / 2..h,
        }
    }

    /// The benchmark's metrics of `frame` against `truth` (both row by row from the top).
    pub fn metrics(&self, frame: &Frame, truth: &[f64]) -> Metrics {
        assert_eq!(
            frame.values.len(),
            truth.len(),
            "frame and truth differ in size"
        );
        let w = self.width as usize;
        let band_rmse = |rows: Range<u32>| {
            let range = rows.start as usize * w..rows.end as usize * w;
            let values: Vec<f64> = frame.values[range.clone()]
                .iter()
                .map(|&v| v as f64)
                .collect();
            rmse(&values, &truth[range])
        };
        let values: Vec<f64> = frame.values.iter().map(|&v| v as f64).collect();
        let rmse_all = rmse(&values, truth);
        let bands = self.bands();
        Metrics {
            rmse: rmse_all,
            psnr: -20.0 * rmse_all.log10(),
            bands: Bands {
                far: band_rmse(bands.far),
                middle: band_rmse(bands.middle),
                near: band_rmse(bands.near),
            },
            mean_signed_error: values.iter().zip(truth).map(|(v, t)| v - t).sum::<f64>()
                / truth.len() as f64,
            texel_reads_per_pixel: frame.texel_reads as f64 / truth.len() as f64,
        }
    }
}

/// The plane seen by the benchmark's camera, for [`catmull`]: `(u, v) ↔ (px, py)`.
impl SurfaceView for Checkerboard {
    /// `py = 1/(k·v)`, `px = (u/v + 1)/k`, `k = 2/W`: the inverse of [`Checkerboard::plane`].
    fn film(&self, uv: DVec2) -> DVec2 {
        let k = self.k();
        DVec2::new((uv.x / uv.y + 1.0) / k, 1.0 / (k * uv.y))
    }

    /// [`Checkerboard::plane`].
    fn surface(&self, film: DVec2) -> DVec2 {
        self.plane(film.x, film.y)
    }
}

/// Something per band of rows: far (near the horizon), middle and near.
#[derive(Clone, Debug, PartialEq)]
pub struct Bands<T> {
    /// Rows 0-31 of 256: the far band, anisotropy 8 to 512.
    pub far: T,
    /// Rows 32-127.
    pub middle: T,
    /// Rows 128-255: the near band (magnification with the 128² texture).
    pub near: T,
}

/// The benchmark's metrics of one method.
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics {
    /// The RMSE over all pixels.
    pub rmse: f64,
    /// `PSNR = −20·log10(RMSE)` in dB (the signal's peak is 1).
    pub psnr: f64,
    /// The RMSE in each band.
    pub bands: Bands<f64>,
    /// The mean of (method − truth): a blur towards grey or a bias.
    pub mean_signed_error: f64,
    /// Texel (or table entry) reads per pixel, the machine-independent cost.
    pub texel_reads_per_pixel: f64,
}

/// The root-mean-square difference of two equally long slices.
///
/// ```
/// use texture::checkerboard::rmse;
/// assert_eq!(rmse(&[0.0, 0.0], &[1.0, 1.0]), 1.0);
/// ```
pub fn rmse(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "rmse of slices of different lengths");
    let sum: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    (sum / a.len() as f64).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A reduced benchmark for tests (opt-level 1): a quarter of the image per side,
    /// the same camera, plane and 512² texture, and fewer samples of the truth.
    const SMALL: Checkerboard = Checkerboard {
        width: 128,
        height: 64,
    };
    const SMALL_SAMPLES: TruthSamples = TruthSamples {
        per_pixel: 128,
        far_rows: 8,
        far_per_pixel: 512,
    };

    #[test]
    fn the_nearest_texel_reconstructs_the_analytic_checkerboard_exactly() {
        let t = checker_texture(512);
        let mut rng = SplitMix64::new(1);
        for _ in 0..10_000 {
            let u = (rng.next_f32() as f64 - 0.5) * 40.0;
            let v = rng.next_f32() as f64 * 40.0;
            let st = Vec2::new(
                (u / PERIOD).rem_euclid(1.0) as f32,
                (v / PERIOD).rem_euclid(1.0) as f32,
            );
            // Skip points within float rounding of a check edge.
            let near_edge = |x: f64| {
                let f = (x / CHECK_SIZE).fract().abs();
                !(1e-4..=1.0 - 1e-4).contains(&f)
            };
            if near_edge(u) || near_edge(v) {
                continue;
            }
            assert_eq!(
                t.nearest(st.x, st.y).x as f64,
                checker(u, v),
                "at ({u}, {v})"
            );
        }
    }

    #[test]
    fn the_scanline_average_is_the_integral_of_the_checkerboard_along_x() {
        let c = Checkerboard::BENCHMARK;
        for (i, py) in [(10, 200.3), (256, 100.7), (400, 40.1), (3, 5.5)] {
            let n = 200_000;
            let brute: f64 = (0..n)
                .map(|m| {
                    let uv = c.plane(i as f64 + (m as f64 + 0.5) / n as f64, py);
                    checker(uv.x, uv.y)
                })
                .sum::<f64>()
                / n as f64;
            let exact = c.scanline_average(i, py);
            assert!(
                (exact - brute).abs() < 1e-4,
                "{i}, {py}: {exact} vs {brute}"
            );
        }
    }

    #[test]
    fn the_ground_truth_agrees_with_a_dense_midpoint_rule_along_y() {
        let truth = SMALL.ground_truth(SMALL_SAMPLES, 5);
        for (i, j) in [(3, 60), (64, 30), (100, 10), (70, 2)] {
            let n = 8192;
            let dense = (0..n)
                .map(|m| SMALL.scanline_average(i, j as f64 + (m as f64 + 0.5) / n as f64))
                .sum::<f64>()
                / n as f64;
            let t = truth[(j * SMALL.width + i) as usize];
            assert!((t - dense).abs() < 0.01, "({i}, {j}): {t} vs {dense}");
        }
    }

    #[test]
    fn the_analytic_derivatives_match_finite_differences() {
        let c = Checkerboard::BENCHMARK;
        let h = 1e-4;
        for (px, py) in [(100.5, 200.5), (400.5, 20.5), (256.5, 128.5)] {
            let fp = c.footprint(px, py);
            let ddx = (c.plane(px + h, py) - c.plane(px - h, py)) / (2.0 * h) / PERIOD;
            let ddy = (c.plane(px, py + h) - c.plane(px, py - h)) / (2.0 * h) / PERIOD;
            assert!((fp.dst_dx.as_dvec2() - ddx).length() < 1e-5 * ddx.length().max(1.0));
            assert!((fp.dst_dy.as_dvec2() - ddy).length() < 1e-5 * ddy.length().max(1.0));
        }
    }

    #[test]
    fn the_far_band_is_anisotropic_from_8_to_512() {
        let c = Checkerboard::BENCHMARK;
        let aniso = |py: f64| c.footprint(256.5, py).anisotropy(512, 512);
        assert!((aniso(0.5) - 512.0).abs() < 1.0, "{}", aniso(0.5));
        assert!((aniso(31.5) - 256.0 / 31.5).abs() < 0.01, "{}", aniso(31.5));
    }

    #[test]
    fn the_ground_truth_is_the_same_for_any_number_of_threads_and_its_noise_is_small() {
        let a = SMALL.ground_truth(SMALL_SAMPLES, 1);
        let single = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        assert_eq!(single.install(|| SMALL.ground_truth(SMALL_SAMPLES, 1)), a);
        let b = SMALL.ground_truth(SMALL_SAMPLES, 2);
        let sigma = rmse(&a, &b) / 2f64.sqrt();
        // Well under the smallest error it measures here (9x + mipmap's).
        let [_, _, _, best] = panels();
        assert!(sigma < 0.2 * best, "truth noise {sigma}, best error {best}");
        assert!(a.iter().all(|v| (0.0..=1.0).contains(v)));
    }

    /// The four panels of Fig. 5.34 on the reduced benchmark.
    fn panels() -> [f64; 4] {
        let truth = SMALL.ground_truth(SMALL_SAMPLES, 1);
        let texture = FilteredTexture::new(&checker_texture(512));
        [
            Method::Point,
            Method::Trilinear(LevelRule::OpenGl),
            Method::Supersample { k: 3 },
            Method::Supersample3Trilinear,
        ]
        .map(|m| SMALL.metrics(&SMALL.render(m, &texture, 7), &truth).rmse)
    }

    #[test]
    fn a_mipmap_is_closer_to_the_truth_than_no_filtering() {
        let [none, mipmap, _, _] = panels();
        assert!(mipmap < 0.7 * none, "mipmap {mipmap}, none {none}");
    }

    #[test]
    fn nine_samples_with_a_mipmap_are_the_best_of_the_four_panels_of_fig_5_34() {
        let [none, mipmap, ss9, both] = panels();
        assert!(
            both < mipmap && both < ss9 && both < none,
            "none {none}, mipmap {mipmap}, 9x {ss9}, 9x + mipmap {both}"
        );
    }

    #[test]
    fn every_method_stays_in_zero_to_one_and_counts_its_reads() {
        let texture = FilteredTexture::new(&checker_texture(128));
        let c = Checkerboard {
            width: 32,
            height: 16,
        };
        for m in Method::all() {
            let f = c.render(m, &texture, 3);
            assert!(
                f.values.iter().all(|v| (-1e-6..=1.0 + 1e-6).contains(v)),
                "{m:?}"
            );
            assert!(f.texel_reads >= 32 * 16, "{m:?}");
        }
    }

    #[test]
    fn the_summed_area_table_is_exact_for_a_footprint_aligned_with_the_checks() {
        // Straight ahead (sx = 0 at the pixel centre) the footprint is nearly a rectangle;
        // the SAT and the truth agree there far better than point sampling.
        let c = Checkerboard::BENCHMARK;
        let texture = FilteredTexture::new(&checker_texture(512));
        let (i, j) = (255, 100);
        let truth = (0..4096)
            .map(|m| c.scanline_average(i, j as f64 + (m as f64 + 0.5) / 4096.0))
            .sum::<f64>()
            / 4096.0;
        let sat = c.pixel(Method::SummedArea, &texture, i, j, 0).value.x as f64;
        assert!((sat - truth).abs() < 0.02, "sat {sat}, truth {truth}");
    }
}
