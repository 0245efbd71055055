//! # 5.1.5 A basis-function representation: spherical harmonics of a lobe
//!
//! Section 5.1.5 lists spherical harmonics among the orthogonal bases a BRDF
//! can be fitted in, and warns that a good fit may take tens to thousands of
//! coefficients. The smallest case shows both the method and its cost: a
//! *lobe* that is symmetric about an axis, like the microfacet distribution
//! `D(h)` of [`CookTorrance`] about the normal. Its expansion in spherical
//! harmonics has only the zonal terms `m = 0`, the Legendre polynomials
//! `P_l` of the cosine to the axis (Funk and Hecke):
//!
//! ```text
//! g(μ) ≈ Σ_{l=0}^{L} (2l+1)/(4π) · w_l · c_l · P_l(μ),      c_l = 2π ∫_{−1}^{1} g(μ) P_l(μ) dμ
//! ```
//!
//! `L + 1` numbers `c_l` for order `L`; the window `w_l` is 1 for the plain
//! truncation. By Parseval's identity the squared `L²` error over the sphere
//! is `Σ_{l>L} (2l+1)/(4π) c_l²`, so it never grows with the order (tested).
//! [`ShCookTorrance`] is the Cook-Torrance BRDF with `D` replaced by such a
//! series; `G₂` and `F` stay exact, so the error is the lobe's alone.
//!
//! **Where it fails, and the remedy.** A truncated series of a sharp peak
//! rings (Gibbs): it swings above and below the lobe far from the peak, and
//! goes negative, a BRDF below zero; on a sphere the swings are bright and
//! dark rings all round the highlight (Fig. 5.11).
//! The standard remedy is to taper the coefficients with a window, here
//! Hann's `w_l = (1 + cos(π l/(L+1)))/2` (Sloan, "Stupid spherical harmonics
//! tricks", 2008): the rings almost vanish, for a wider, lower highlight, so
//! the `L²` error at the same order is *larger*. Both are measured in
//! `tests/brdf_representations.rs`.

use crate::brdf::{Brdf, CookTorrance, MIN_ROUGHNESS, ggx_distribution};
use glam::Vec3;
use std::f64::consts::PI;

/// How the coefficients of a truncated series are tapered.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Window {
    /// `w_l = 1`: the plain truncation, the best in `L²`, which rings.
    None,
    /// Hann's `w_l = (1 + cos(π l/(L+1)))/2`: little ringing, a blurrier lobe.
    Hann,
}

/// Quadrature points of [`ZonalLobe::project`] per quarter turn of `θ` (midpoint rule in `θ`).
pub const PROJECTION_POINTS: usize = 8192;

/// A rotationally symmetric lobe `g(μ)`, `μ` the cosine to its axis, as a
/// truncated, optionally windowed Legendre (zonal harmonic) series (module doc).
///
/// ```
/// use lighting::sh_lobe::{Window, ZonalLobe};
/// // A constant lobe is the l = 0 term alone, exact at any order: c₀ = ∫ 1 dω = 4π.
/// let lobe = ZonalLobe::project(|_| 1.0, 4, Window::None, true);
/// assert!((lobe.coefficients()[0] - 4.0 * std::f64::consts::PI).abs() < 1e-6);
/// assert!((lobe.eval(0.3) - 1.0).abs() < 1e-6);
/// ```
#[doc(alias = "spherical harmonics")]
#[doc(alias = "Legendre")]
#[derive(Clone, Debug, PartialEq)]
pub struct ZonalLobe {
    coefficients: Vec<f64>,
    window: Window,
    /// `(2l+1)/(4π) · w_l · c_l`, the weights of `P_l` in the sum.
    weights: Vec<f32>,
    /// Bonnet's factors `((2l+1)/(l+1), l/(l+1))` for `l = 1 ... L`: with a
    /// division per order instead, [`ShCookTorrance`] took 203 ns per
    /// evaluation at order 32 against 111 ns (measured by `chart_brdf`).
    recurrence: Vec<(f32, f32)>,
}

impl ZonalLobe {
    /// Projects `lobe` onto `P_0 ... P_order` and applies `window`.
    ///
    /// `c_l = 2π ∫ g(cos θ) P_l(cos θ) sin θ dθ` by the midpoint rule with
    /// [`PROJECTION_POINTS`] points on `θ ∈ [0, π/2]`, and as many on
    /// `[π/2, π]` if `whole_sphere` (else the lobe is taken as 0 there, as
    /// `D` is below the horizon), in `f64`. The points are uniform in `θ`,
    /// not in `μ`, because near the axis `P_l(cos θ)` swings on the scale
    /// `θ ~ 1/l`, which is `μ ~ 1/l²`: a grid uniform in `μ` fine enough
    /// for order 128 would need 16 times more points.
    pub fn project(
        lobe: impl Fn(f64) -> f64,
        order: usize,
        window: Window,
        whole_sphere: bool,
    ) -> ZonalLobe {
        let mut coefficients = vec![0.0; order + 1];
        let n = PROJECTION_POINTS;
        let step = std::f64::consts::FRAC_PI_2 / n as f64;
        let points = if whole_sphere { 2 * n } else { n };
        let mut p = vec![0.0; order + 1];
        for i in 0..points {
            let theta = (i as f64 + 0.5) * step;
            let mu = theta.cos();
            legendre_all(mu, &mut p);
            let g = lobe(mu) * 2.0 * PI * theta.sin() * step;
            for (c, p_l) in coefficients.iter_mut().zip(&p) {
                *c += g * p_l;
            }
        }
        let weights = coefficients
            .iter()
            .enumerate()
            .map(|(l, c)| {
                let w = match window {
                    Window::None => 1.0,
                    Window::Hann => (1.0 + (PI * l as f64 / (order + 1) as f64).cos()) / 2.0,
                };
                ((2 * l + 1) as f64 / (4.0 * PI) * w * c) as f32
            })
            .collect();
        let recurrence = (1..=order.max(1))
            .map(|l| {
                let l = l as f32;
                ((2.0 * l + 1.0) / (l + 1.0), l / (l + 1.0))
            })
            .collect();
        ZonalLobe {
            coefficients,
            window,
            weights,
            recurrence,
        }
    }

    /// The projections `c_0 ... c_L` (before the window).
    pub fn coefficients(&self) -> &[f64] {
        &self.coefficients
    }

    /// The order `L`: the highest degree kept; `L + 1` coefficients.
    pub fn order(&self) -> usize {
        self.coefficients.len() - 1
    }

    /// The window applied.
    pub fn window(&self) -> Window {
        self.window
    }

    // ANCHOR: zonal_eval
    /// The series at `μ` = `cos_theta` ∈ `[−1, 1]`: `Σ_l weight_l · P_l(μ)`,
    /// with Bonnet's recurrence `(l+1) P_{l+1} = (2l+1) μ P_l − l P_{l−1}`
    /// (`O(L)`, stable upwards), its factors precomputed. Can be negative
    /// (module doc).
    pub fn eval(&self, cos_theta: f32) -> f32 {
        let mu = cos_theta;
        let (mut p_prev, mut p) = (1.0f32, mu);
        let mut sum = self.weights[0];
        for (&w, &(a, b)) in self.weights[1..].iter().zip(&self.recurrence) {
            sum += w * p;
            (p_prev, p) = (p, a * mu * p - b * p_prev);
        }
        sum
    }
    // ANCHOR_END: zonal_eval
}

/// `P_0(μ) ... P_L(μ)` into `p` (length `L + 1`), by Bonnet's recurrence in `f64`.
fn legendre_all(mu: f64, p: &mut [f64]) {
    for l in 0..p.len() {
        p[l] = match l {
            0 => 1.0,
            1 => mu,
            _ => {
                let k = (l - 1) as f64;
                ((2.0 * k + 1.0) * mu * p[l - 1] - k * p[l - 2]) / (k + 1.0)
            }
        };
    }
}

/// The Cook-Torrance BRDF whose GGX lobe `D(n·h)` is a [`ZonalLobe`].
///
/// `f = k_d/π + k_s · D_L(n·h) · G₂ · F / (4 (n·l)(n·v))` through
/// [`CookTorrance::eval_with_distribution`]; `D_L` may be negative at low
/// order without a window (module doc), and so may `f`. Zero when
/// `n·l ≤ 0` or `n·v ≤ 0`.
///
/// ```
/// use lighting::brdf::{Brdf, CookTorrance};
/// use lighting::sh_lobe::{ShCookTorrance, Window};
/// use lighting::Vec3;
/// let model = CookTorrance { k_d: 0.3, k_s: 0.7, roughness: 0.5, f0: 0.9 };
/// let sh = ShCookTorrance::new(model, 48, Window::None);
/// let (l, v) = (Vec3::new(0.6, 0.0, 0.8), Vec3::Z);
/// assert!((sh.eval(Vec3::Z, l, v) - model.eval(Vec3::Z, l, v)).abs() < 1e-3);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ShCookTorrance {
    /// The model whose `D` is expanded (its `k_d`, `k_s`, `F0` and `α` are used as they are).
    pub model: CookTorrance,
    /// The series of its GGX lobe `D(μ)`, `μ = n·h`, zero below the horizon.
    pub lobe: ZonalLobe,
}

impl ShCookTorrance {
    /// Expands `model`'s GGX lobe to `order` with `window`.
    pub fn new(model: CookTorrance, order: usize, window: Window) -> ShCookTorrance {
        let alpha = model.roughness.max(MIN_ROUGHNESS);
        let lobe = ZonalLobe::project(
            |mu| f64::from(ggx_distribution(mu as f32, alpha)),
            order,
            window,
            false,
        );
        ShCookTorrance { model, lobe }
    }
}

impl Brdf for ShCookTorrance {
    fn eval(&self, normal: Vec3, to_light: Vec3, to_viewer: Vec3) -> f32 {
        self.model
            .eval_with_distribution(normal, to_light, to_viewer, |mu| self.lobe.eval(mu))
    }
}
