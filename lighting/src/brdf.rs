//! # 5.1.5 The physically based step: BRDFs
//!
//! The models of 5.1.1-5.1.4 say how *bright* a point looks; a BRDF says how
//! much of the light arriving from one direction leaves in another. The
//! bidirectional reflectance distribution function
//!
//! ```text
//! f(l, v) = dL_o(v) / (L_i(l) · cos θ_l · dω_l)        [1/sr]
//! ```
//!
//! turns incoming radiance into outgoing radiance through the reflection
//! integral `L_o(v) = ∫_Ω f(l, v) · L_i(l) · cos θ_l dω_l`. A BRDF is
//! *physically plausible* when
//!
//! 1. it is never negative;
//! 2. it is **reciprocal**: `f(l, v) = f(v, l)` (Helmholtz);
//! 3. it **conserves energy**: its directional albedo
//!    `ρ(v) = ∫_Ω f(l, v) cos θ_l dω_l` is at most 1 for every `v`.
//!
//! This module gives four BRDFs that share the [`Brdf`] trait, so the same
//! numerical test ([`directional_albedo`], the "white furnace": a surface lit
//! by radiance 1 from every direction must not look brighter than 1) can be
//! run on all of them:
//!
//! | BRDF | formula | reciprocal | ρ ≤ 1 when `k_d + k_s ≤ 1` |
//! |---|---|---|---|
//! | [`Lambertian`] | `k_d/π` | yes | yes, `ρ = k_d` exactly |
//! | [`ClassicPhong`] | `k_d/π + k_s·(r·v)^n` | yes | **no**: `ρ = k_d + k_s·2π/(n+2)` at normal view |
//! | [`NormalizedBlinnPhong`] | `k_d/π + k_s·N(n)·(n·h)^n` | yes | yes |
//! | [`CookTorrance`] | `k_d/π + k_s·D·G·F / (4 (n·l)(n·v))` | yes | yes |
//!
//! The rest of 5.1.5 uses the same trait: Ward's anisotropic BRDF in
//! [`crate::ward`], and the representations of a BRDF as data, a table
//! ([`crate::brdf_table`]), a sum of separable terms ([`crate::separable`])
//! and spherical harmonics of a lobe ([`crate::sh_lobe`]), whose error
//! against the model they stand for is [`relative_rms_error`].
//!
//! The reflectances are scalars (one channel, "monochrome"): a colour
//! version multiplies `k_d` and the Fresnel `F0` per channel, nothing else
//! changes. Every BRDF here returns 0 when the light or the viewer is on or
//! below the horizon (`n·l ≤ 0` or `n·v ≤ 0`), so no NaN appears at grazing
//! angles or for `l = -v`.
//!
//! Conventions as everywhere in the crate: `normal`, `to_light` and
//! `to_viewer` point *away* from the surface point and are unit length
//! (checked with `debug_assert!`).
//!
//! ```
//! use lighting::brdf::{directional_albedo, ClassicPhong, NormalizedBlinnPhong};
//! use lighting::Vec3;
//! // Half diffuse, half specular, a broad highlight, seen from straight above.
//! let classic = ClassicPhong { k_d: 0.5, k_s: 0.5, shininess: 1.0 };
//! let normalized = NormalizedBlinnPhong { k_d: 0.5, k_s: 0.5, shininess: 1.0 };
//! let a = directional_albedo(&classic, Vec3::Y, Vec3::Y, 65_536);
//! let b = directional_albedo(&normalized, Vec3::Y, Vec3::Y, 65_536);
//! assert!(a > 1.5); // 0.5 + 0.5·2π/3 = 1.547: more light out than in
//! assert!(b <= 1.0 + 1e-3); // exactly 1 up to the quadrature error
//! ```

use glam::Vec3;
use std::f32::consts::PI;

/// A bidirectional reflectance distribution function: `f(l, v)` in 1/sr.
///
/// `normal` points out of the surface, `to_light` from the surface point
/// towards the light (`l`), `to_viewer` from the surface point towards the
/// eye (`v`); all three unit length. Implementations return 0 when `n·l ≤ 0`
/// or `n·v ≤ 0` and never return NaN for unit inputs.
#[doc(alias = "BRDF")]
#[doc(alias = "BxDF")]
// ANCHOR: brdf_trait
pub trait Brdf {
    /// The value `f(l, v)` (1/sr, monochrome) for the light direction
    /// `to_light` and the view direction `to_viewer` at a surface with
    /// `normal`, all unit length and pointing away from the surface.
    fn eval(&self, normal: Vec3, to_light: Vec3, to_viewer: Vec3) -> f32;
}
// ANCHOR_END: brdf_trait

/// Checks the crate's precondition on directions (debug builds only).
pub(crate) fn debug_assert_unit(normal: Vec3, to_light: Vec3, to_viewer: Vec3) {
    debug_assert!(
        normal.is_normalized(),
        "normal must be unit length: {normal}"
    );
    debug_assert!(
        to_light.is_normalized(),
        "to_light must be unit length: {to_light}"
    );
    debug_assert!(
        to_viewer.is_normalized(),
        "to_viewer must be unit length: {to_viewer}"
    );
}

/// Lambert's ideal diffuse reflector as a BRDF.
///
/// `f = k_d / π`
///
/// (the BRDF form of equation (5.3); the `1/π` makes the directional albedo
/// exactly `k_d`, because `∫_Ω cos θ dω = π`). `k_d` in `[0, 1]` is the
/// diffuse reflectance. Zero when `n·l ≤ 0` or `n·v ≤ 0`.
///
/// ```
/// use lighting::brdf::{Brdf, Lambertian};
/// use lighting::Vec3;
/// let f = Lambertian { k_d: 0.5 }.eval(Vec3::Y, Vec3::Y, Vec3::X.lerp(Vec3::Y, 0.5).normalize());
/// assert!((f - 0.5 / std::f32::consts::PI).abs() < 1e-7);
/// ```
#[doc(alias = "Lambert")]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lambertian {
    /// Diffuse reflectance `k_d`, in `[0, 1]`: the fraction of light reflected.
    pub k_d: f32,
}

impl Brdf for Lambertian {
    fn eval(&self, normal: Vec3, to_light: Vec3, to_viewer: Vec3) -> f32 {
        debug_assert_unit(normal, to_light, to_viewer);
        if normal.dot(to_light) <= 0.0 || normal.dot(to_viewer) <= 0.0 {
            return 0.0;
        }
        self.k_d / PI
    }
}

/// The chapter's Phong model read as a BRDF (the "unnormalised Phong" BRDF).
///
/// `f = k_d/π + k_s · max(0, r·v)^n`,   `r = 2(n·l)n − l`
///
/// Legend: `n` the normal, `l` towards the light, `v` towards the viewer,
/// `r` the mirror reflection of `l` (pointing away from the surface; glam's
/// `(-l).reflect(n)` is the same vector), exponent `n` = `shininess`.
///
/// Which reading of equation (5.9) this is, and why: the chapter writes the
/// reflected intensity as `I_l·(k_d (n·l) + k_s (r·v)^n)`. Read literally as a
/// BRDF, the specular term would be `k_s (r·v)^n / (π (n·l))`, which is not
/// even reciprocal (swap `l` and `v` and the `1/(n·l)` changes) and blows up
/// for grazing light. Following Lewis (1994), physically based renderers keep
/// the lobe and drop the division: that is this type. It is reciprocal, so
/// its only defect is energy, and it is the form that
/// [`NormalizedBlinnPhong`] fixes by a normalisation factor alone, which keeps
/// the comparison honest. Here `k_s` is in 1/sr.
///
/// Seen from straight above (`v = n`) its albedo is
/// `ρ = k_d + k_s · 2π/(n+2)`, more than 1 for e.g. `k_d = k_s = 0.5, n = 1`
/// (ρ ≈ 1.547): the classic model can reflect more light than it receives.
///
/// Zero when `n·l ≤ 0` or `n·v ≤ 0`.
///
/// ```
/// use lighting::brdf::{Brdf, ClassicPhong};
/// use lighting::Vec3;
/// // Light, viewer and normal aligned: r = v, (r·v)^n = 1, f = k_s.
/// let phong = ClassicPhong { k_d: 0.0, k_s: 0.5, shininess: 10.0 };
/// assert_eq!(phong.eval(Vec3::Y, Vec3::Y, Vec3::Y), 0.5);
/// ```
#[doc(alias = "Phong BRDF")]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClassicPhong {
    /// Diffuse reflectance `k_d`, in `[0, 1]`.
    pub k_d: f32,
    /// Specular coefficient `k_s`: the BRDF's peak value above the diffuse part, in 1/sr.
    pub k_s: f32,
    /// Phong exponent `n` (≥ 0): larger is a smaller, sharper highlight.
    pub shininess: f32,
}

impl Brdf for ClassicPhong {
    fn eval(&self, normal: Vec3, to_light: Vec3, to_viewer: Vec3) -> f32 {
        debug_assert_unit(normal, to_light, to_viewer);
        let (n, l, v) = (normal, to_light, to_viewer);
        let n_dot_l = n.dot(l);
        if n_dot_l <= 0.0 || n.dot(v) <= 0.0 {
            return 0.0;
        }
        let r = 2.0 * n_dot_l * n - l;
        self.k_d / PI + self.k_s * r.dot(v).max(0.0).powf(self.shininess)
    }
}

/// The exact energy normalisation `N(n)` of the Blinn-Phong lobe with its cosine.
///
/// `N(n) = (n+2)(n+4) / (8π (2^(−n/2) + n))`
///
/// chosen so that `∫_Ω N(n)·(n·h)^n·cos θ_l dω_l = 1` for a viewer straight
/// above the surface, where the lobe reflects most (Giesen, "The Blinn-Phong
/// normalization zoo", 2009). `n` = `shininess` ≥ 0.
///
/// It is close to the popular approximation
/// [`blinn_phong_normalization_approx`] `(n+8)/(8π)`, which is larger by up
/// to 7.5 % (near `n = 10`) and so lets a white lobe reflect up to 1.075.
///
/// ```
/// use lighting::brdf::blinn_phong_normalization;
/// // n = 0: the lobe is constant, 2·4/(8π·(1+0)) = 1/π, Lambert's value.
/// assert!((blinn_phong_normalization(0.0) - 1.0 / std::f32::consts::PI).abs() < 1e-7);
/// ```
// ANCHOR: blinn_phong_normalization
pub fn blinn_phong_normalization(shininess: f32) -> f32 {
    let n = shininess;
    (n + 2.0) * (n + 4.0) / (8.0 * PI * ((-n / 2.0).exp2() + n))
}
// ANCHOR_END: blinn_phong_normalization

/// The popular approximate normalisation of the Blinn-Phong lobe, `(n+8)/(8π)`.
///
/// From Akenine-Möller, Haines and Hoffman, *Real-Time Rendering*. It is
/// slightly too large (see [`blinn_phong_normalization`]); kept here so the
/// tests can show by how much. `n` = `shininess` ≥ 0.
///
/// ```
/// use lighting::brdf::blinn_phong_normalization_approx;
/// assert!((blinn_phong_normalization_approx(8.0) - 2.0 / std::f32::consts::PI).abs() < 1e-7);
/// ```
pub fn blinn_phong_normalization_approx(shininess: f32) -> f32 {
    (shininess + 8.0) / (8.0 * PI)
}

/// Blinn's half-vector highlight, normalised so that it conserves energy.
///
/// `f = k_d/π + k_s · N(n) · max(0, n·h)^n`,   `h = (l + v)/|l + v|`
///
/// with `N(n)` = [`blinn_phong_normalization`]. Legend: `n` the normal, `l`
/// towards the light, `v` towards the viewer, `h` the half vector (equation
/// (5.11)), exponent `n` = `shininess`.
///
/// With `k_d + k_s ≤ 1` the directional albedo is at most 1 for every view
/// (exactly `k_d + k_s` seen from straight above): the highlight gets
/// *brighter* as it gets smaller, instead of losing energy as in
/// [`ClassicPhong`]. Reciprocal because `h` is symmetric in `l` and `v`.
/// Zero when `n·l ≤ 0` or `n·v ≤ 0`.
///
/// ```
/// use lighting::brdf::{Brdf, NormalizedBlinnPhong};
/// use lighting::Vec3;
/// // n = 0 makes the lobe constant, N(0) = 1/π: a Lambertian of reflectance k_s.
/// let b = NormalizedBlinnPhong { k_d: 0.0, k_s: 1.0, shininess: 0.0 };
/// let f = b.eval(Vec3::Y, Vec3::Y, Vec3::new(0.6, 0.8, 0.0));
/// assert!((f - 1.0 / std::f32::consts::PI).abs() < 1e-6);
/// ```
#[doc(alias = "energy conserving Blinn-Phong")]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalizedBlinnPhong {
    /// Diffuse reflectance `k_d`, in `[0, 1]`.
    pub k_d: f32,
    /// Specular reflectance `k_s`, in `[0, 1]`, with `k_d + k_s ≤ 1`.
    pub k_s: f32,
    /// Blinn exponent `n` (≥ 0).
    pub shininess: f32,
}

impl Brdf for NormalizedBlinnPhong {
    fn eval(&self, normal: Vec3, to_light: Vec3, to_viewer: Vec3) -> f32 {
        debug_assert_unit(normal, to_light, to_viewer);
        let (n, l, v) = (normal, to_light, to_viewer);
        if n.dot(l) <= 0.0 || n.dot(v) <= 0.0 {
            return 0.0;
        }
        // l and v are both above the horizon, so l + v is never zero.
        let h = (l + v).normalize();
        self.k_d / PI
            + self.k_s
                * blinn_phong_normalization(self.shininess)
                * n.dot(h).max(0.0).powf(self.shininess)
    }
}

/// The GGX (Trowbridge-Reitz) microfacet distribution `D(h)`.
///
/// `D = α² / (π ((n·h)² (α² − 1) + 1)²)`
///
/// the density of microfacet normals around `h` (1/sr), normalised so that
/// `∫_Ω D(h) (n·h) dω_h = 1`. `n_dot_h` = cos of the angle between the
/// normal and the half vector; `alpha` > 0 is the roughness α (0 mirror-like,
/// 1 very rough).
///
/// ```
/// use lighting::brdf::ggx_distribution;
/// // α = 1 is the uniform distribution of projected area: 1/π everywhere.
/// assert!((ggx_distribution(0.3, 1.0) - 1.0 / std::f32::consts::PI).abs() < 1e-7);
/// ```
#[doc(alias = "Trowbridge-Reitz")]
pub fn ggx_distribution(n_dot_h: f32, alpha: f32) -> f32 {
    let a2 = alpha * alpha;
    let d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    a2 / (PI * d * d)
}

/// Smith's height-correlated masking-shadowing term `G₂` for GGX.
///
/// `G₂ = 1 / (1 + Λ(l) + Λ(v))`,   `Λ(ω) = (√(1 + α² tan²θ_ω) − 1) / 2`
///
/// the fraction of microfacets that are both lit and seen (Heitz 2014,
/// "Understanding the masking-shadowing function"). `n_dot_l`, `n_dot_v` are
/// the cosines of the light and view directions with the normal, in `(0, 1]`;
/// `alpha` the GGX roughness. In `[0, 1]`, 1 at normal incidence.
///
/// ```
/// use lighting::brdf::smith_g2;
/// assert_eq!(smith_g2(1.0, 1.0, 0.5), 1.0); // looking straight down: nothing hidden
/// ```
#[doc(alias = "masking-shadowing")]
pub fn smith_g2(n_dot_l: f32, n_dot_v: f32, alpha: f32) -> f32 {
    let lambda = |c: f32| {
        let tan2 = (1.0 - c * c).max(0.0) / (c * c);
        ((1.0 + alpha * alpha * tan2).sqrt() - 1.0) / 2.0
    };
    1.0 / (1.0 + lambda(n_dot_l) + lambda(n_dot_v))
}

/// Schlick's approximation of the Fresnel reflectance.
///
/// `F = F0 + (1 − F0)(1 − cos θ)^5`
///
/// where `f0` is the reflectance at normal incidence (about 0.04 for glass and
/// plastics, 0.5-1 for metals) and `cos_theta` = `v·h` = `l·h` the cosine
/// between the view (or light) direction and the microfacet normal.
///
/// ```
/// use lighting::brdf::schlick_fresnel;
/// assert_eq!(schlick_fresnel(0.04, 1.0), 0.04); // head on: F0
/// assert_eq!(schlick_fresnel(0.04, 0.0), 1.0); // grazing: a perfect mirror
/// ```
pub fn schlick_fresnel(f0: f32, cos_theta: f32) -> f32 {
    f0 + (1.0 - f0) * (1.0 - cos_theta).clamp(0.0, 1.0).powi(5)
}

/// The smallest GGX roughness [`CookTorrance`] uses: below it `D` is a spike
/// too narrow for `f32` (and a true mirror, α = 0, is a delta, not a function).
pub const MIN_ROUGHNESS: f32 = 1e-3;

/// The Cook-Torrance microfacet BRDF (GGX, height-correlated Smith, Schlick).
///
/// `f = k_d/π + k_s · D(h) · G₂(l, v) · F(v·h) / (4 (n·l)(n·v))`
///
/// with `D` = [`ggx_distribution`], `G₂` = [`smith_g2`], `F` =
/// [`schlick_fresnel`]. Legend: `n` normal, `l` towards the light, `v`
/// towards the viewer, `h = (l+v)/|l+v|` the half vector, all unit length.
///
/// The surface is modelled as tiny mirrors whose normals are spread by `D`;
/// `G₂` removes those that are hidden or in shadow, `F` says how much each
/// mirror reflects. `G₂/(4 (n·l)(n·v))` is evaluated in the algebraically
/// equal, division-safe form `0.5 / (n·l·√((n·v)²(1−α²)+α²) + n·v·√((n·l)²(1−α²)+α²))`.
/// This single-scattering model never creates energy (it loses the light
/// that bounces between microfacets: seen from above, a white surface with
/// α = 1 keeps only `1 − ln 2 ≈ 0.31`), so with `k_d + k_s ≤ 1` and `F0 ≤ 1` the albedo is at
/// most 1. Roughness is clamped to at least [`MIN_ROUGHNESS`]. Zero when
/// `n·l ≤ 0` or `n·v ≤ 0`.
///
/// ```
/// use lighting::brdf::{Brdf, CookTorrance};
/// use lighting::Vec3;
/// // l = v = n: D = 1/(π α²) = 4/π, G₂ = 1, F = F0 = 1, 4(n·l)(n·v) = 4, so f = 1/π.
/// let ct = CookTorrance { k_d: 0.0, k_s: 1.0, roughness: 0.5, f0: 1.0 };
/// assert!((ct.eval(Vec3::Y, Vec3::Y, Vec3::Y) - 1.0 / std::f32::consts::PI).abs() < 1e-6);
/// ```
#[doc(alias = "microfacet")]
#[doc(alias = "GGX")]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CookTorrance {
    /// Diffuse reflectance `k_d`, in `[0, 1]`.
    pub k_d: f32,
    /// Weight of the specular (microfacet) part, in `[0, 1]`, with `k_d + k_s ≤ 1`.
    pub k_s: f32,
    /// GGX roughness α, in `(0, 1]`: the spread of the microfacet normals.
    pub roughness: f32,
    /// Fresnel reflectance at normal incidence `F0`, in `[0, 1]`.
    pub f0: f32,
}

impl CookTorrance {
    /// The Cook-Torrance BRDF with the distribution `D` given as a function
    /// of `n·h`: [`Brdf::eval`] is this with [`ggx_distribution`].
    ///
    /// `f = k_d/π + k_s · distribution(n·h) · G₂(l, v) · F(v·h) / (4 (n·l)(n·v))`
    ///
    /// Used by [`crate::sh_lobe`], which replaces the GGX lobe by its
    /// spherical-harmonic expansion and keeps `G₂` and `F` exact. Same
    /// conventions and the same 0 below the horizon as `eval`.
    pub fn eval_with_distribution(
        &self,
        normal: Vec3,
        to_light: Vec3,
        to_viewer: Vec3,
        distribution: impl Fn(f32) -> f32,
    ) -> f32 {
        debug_assert_unit(normal, to_light, to_viewer);
        let (n, l, v) = (normal, to_light, to_viewer);
        let n_dot_l = n.dot(l);
        let n_dot_v = n.dot(v);
        if n_dot_l <= 0.0 || n_dot_v <= 0.0 {
            return 0.0;
        }
        let alpha = self.roughness.max(MIN_ROUGHNESS);
        let a2 = alpha * alpha;
        let h = (l + v).normalize();
        let d = distribution(n.dot(h).max(0.0));
        // G₂ / (4 (n·l)(n·v)) for the height-correlated Smith GGX term.
        let visibility = 0.5
            / (n_dot_l * (n_dot_v * n_dot_v * (1.0 - a2) + a2).sqrt()
                + n_dot_v * (n_dot_l * n_dot_l * (1.0 - a2) + a2).sqrt());
        let f = schlick_fresnel(self.f0, v.dot(h));
        self.k_d / PI + self.k_s * d * visibility * f
    }
}

impl Brdf for CookTorrance {
    fn eval(&self, normal: Vec3, to_light: Vec3, to_viewer: Vec3) -> f32 {
        let alpha = self.roughness.max(MIN_ROUGHNESS);
        self.eval_with_distribution(normal, to_light, to_viewer, |n_dot_h| {
            ggx_distribution(n_dot_h, alpha)
        })
    }
}

/// The directional albedo `ρ(v) = ∫_Ω f(l, v) cos θ_l dω_l`, by quadrature.
///
/// The fraction of light that a surface lit by the same radiance from every
/// direction (a "white furnace") sends towards `to_viewer`; energy
/// conservation demands `ρ ≤ 1`. For a reciprocal BRDF it is also the
/// fraction of the light arriving *from* `to_viewer` that is reflected at all.
///
/// Deterministic: a midpoint grid of `k × k` cells, `k = round(√samples)`
/// (at least 1), in the cosine-weighted coordinates `sin²θ_l = u₁`,
/// `φ_l = 2π u₂`, where `cos θ_l dω_l = π du₁ du₂`, so
/// `ρ ≈ π/k² · Σ f(l_ij, v)`. A constant BRDF is integrated exactly; for the
/// lobes of this module with shininess ≤ 200 or roughness ≥ 0.1, 65 536
/// samples are accurate to about 1e-3 (see the crate's `tests/brdf.rs`).
///
/// `normal` (out of the surface) and `to_viewer` (towards the eye) must be
/// unit length.
///
/// ```
/// use lighting::brdf::{directional_albedo, Lambertian};
/// use lighting::Vec3;
/// let rho = directional_albedo(&Lambertian { k_d: 0.8 }, Vec3::Y, Vec3::Y, 16);
/// assert!((rho - 0.8).abs() < 1e-6);
/// ```
#[doc(alias = "white furnace")]
#[doc(alias = "hemispherical-directional reflectance")]
// ANCHOR: directional_albedo
pub fn directional_albedo<B: Brdf + ?Sized>(
    brdf: &B,
    normal: Vec3,
    to_viewer: Vec3,
    samples: u32,
) -> f32 {
    debug_assert!(
        normal.is_normalized(),
        "normal must be unit length: {normal}"
    );
    debug_assert!(
        to_viewer.is_normalized(),
        "to_viewer must be unit length: {to_viewer}"
    );
    let k = (f64::from(samples).sqrt().round() as u32).max(1);
    let (tangent, bitangent) = normal.any_orthonormal_pair();
    let mut sum = 0.0f64;
    for i in 0..k {
        let u1 = (i as f32 + 0.5) / k as f32;
        let sin_theta = u1.sqrt();
        let cos_theta = (1.0 - u1).sqrt();
        for j in 0..k {
            let phi = 2.0 * PI * (j as f32 + 0.5) / k as f32;
            let (sin_phi, cos_phi) = phi.sin_cos();
            let to_light = (tangent * (sin_theta * cos_phi)
                + bitangent * (sin_theta * sin_phi)
                + normal * cos_theta)
                .normalize();
            sum += f64::from(brdf.eval(normal, to_light, to_viewer));
        }
    }
    (sum * std::f64::consts::PI / (f64::from(k) * f64::from(k))) as f32
}
// ANCHOR_END: directional_albedo

/// `count` pairs `(l, v)` of directions above a surface with normal `+z`,
/// each drawn independently from the cosine-weighted hemisphere (density
/// `cos θ/π`), from a [`SplitMix64`](crate::random::SplitMix64) seeded with `seed`.
///
/// The sample set of [`relative_rms_error`]: averaging over these pairs
/// weighs every pair of directions by `cos θ_l · cos θ_v`, so an error
/// counts as much as the light it puts on the screen, and the weight is
/// symmetric in `l` and `v` like a reciprocal BRDF.
///
/// ```
/// use lighting::brdf::cosine_weighted_pairs;
/// let pairs = cosine_weighted_pairs(100, 1);
/// assert_eq!(pairs.len(), 100);
/// assert!(pairs.iter().all(|(l, v)| l.z > 0.0 && v.z > 0.0 && l.is_normalized()));
/// ```
pub fn cosine_weighted_pairs(count: usize, seed: u64) -> Vec<(Vec3, Vec3)> {
    let mut rng = crate::random::SplitMix64::new(seed);
    let mut direction = || {
        // sin²θ = u₁ is cosine-weighted; 1 − u₁ ∈ (0, 1] keeps cos θ > 0.
        let u1 = rng.next_f32();
        let phi = 2.0 * PI * rng.next_f32();
        let (sin_theta, cos_theta) = (u1.sqrt(), (1.0 - u1).sqrt());
        Vec3::new(sin_theta * phi.cos(), sin_theta * phi.sin(), cos_theta).normalize()
    };
    (0..count).map(|_| (direction(), direction())).collect()
}

/// The relative RMS difference of two BRDFs over `pairs` (normal `+z`),
/// each pair weighted by `c = cos θ_l · cos θ_v`:
///
/// `e = √(Σ c·(f_approx(l, v) − f_reference(l, v))² / Σ c·f_reference(l, v)²)`
///
/// computed in `f64`. With the pairs of [`cosine_weighted_pairs`] (density
/// `cos θ_l cos θ_v/π²`) this is the `L²` norm, over all pairs of
/// directions, of the error of the *cosine-weighted BRDF*
/// `f·cos θ_l·cos θ_v`, the factor by which a pair of directions passes
/// light on, relative to the reference's own norm: 0 for a perfect copy,
/// 1 for a BRDF that is everywhere 0. (Without the weight, the pairs near
/// the horizon, where a microfacet BRDF grows like `1/(cos θ_l cos θ_v)` but
/// passes on almost no light, would dominate it.) The measure of every
/// representation of 5.1.5: a table, a sum of separable terms, a truncated
/// spherical-harmonic series.
///
/// ```
/// use lighting::brdf::{cosine_weighted_pairs, relative_rms_error, Lambertian};
/// let pairs = cosine_weighted_pairs(64, 2);
/// let e = relative_rms_error(&Lambertian { k_d: 0.4 }, &Lambertian { k_d: 0.5 }, &pairs);
/// assert!((e - 0.2).abs() < 1e-6); // everywhere 20 % too low
/// ```
pub fn relative_rms_error<A: Brdf + ?Sized, R: Brdf + ?Sized>(
    approx: &A,
    reference: &R,
    pairs: &[(Vec3, Vec3)],
) -> f64 {
    let (mut difference, mut norm) = (0.0f64, 0.0f64);
    for &(l, v) in pairs {
        let c = f64::from(l.z) * f64::from(v.z);
        let f_ref = f64::from(reference.eval(Vec3::Z, l, v));
        let f = f64::from(approx.eval(Vec3::Z, l, v));
        difference += c * (f - f_ref).powi(2);
        norm += c * f_ref * f_ref;
    }
    (difference / norm).sqrt()
}
