//! Bump mapping (section 5.4.2): Blinn's perturbed normal, Eqs. (5.17)-(5.18).
//!
//! A bump map makes a smooth surface look rough without moving it. Blinn
//! asks what the normal *would* be if the surface `S(u, v)` were displaced
//! along its unit normal by a small height `P(u, v)`,
//!
//! `S'(u, v) = S(u, v) + P(u, v)·n/|n|`,  `n = S_u × S_v`            (5.17)
//!
//! and, dropping the terms that are small when P is small, finds
//!
//! `n' = n + P_u·(n × S_v)/|n| + P_v·(S_u × n)/|n|`                    (5.18)
//!
//! where `S_u = ∂S/∂u`, `S_v = ∂S/∂v` are the surface's tangents and
//! `P_u = ∂P/∂u`, `P_v = ∂P/∂v` the height's slopes. Only the *normal* is
//! changed ([`bump_normal`]); the surface stays where it is, so the
//! silhouette stays smooth (Fig. 5.27).
//!
//! **The sign convention.** `n` in (5.17)-(5.18) is `S_u × S_v`, so P > 0
//! raises the surface along `S_u × S_v`; for a flat patch with `S_u = x`,
//! `S_v = y`, `n = z`, a height rising along u (`P_u > 0`) gives
//! `n × S_v = z × y = −x`: the normal tilts *back*, away from the upward
//! slope, as the normal of a real ramp does. A surface whose outward normal
//! is `S_v × S_u` (the teapot's patches, the plane's (x, z)) must swap the
//! roles of u and v to raise its bumps outwards; [`BumpHook`] does that.
//!
//! **What was dropped.** Differentiating S' exactly,
//! `S'_u = S_u + P_u·n̂ + P·n̂_u` (n̂ = n/|n|, likewise in v), and (5.18) keeps
//! only `S_u × S_v` and the two `P_u`, `P_v` terms of `S'_u × S'_v`. The
//! largest term dropped, `P·(n̂_u × S_v + S_u × n̂_v)`, is *parallel to n*
//! (n̂_u and n̂_v are tangent vectors), so it lengthens the normal but does
//! not turn it; what turns it are terms of order `P·P_u`, `P²`. The angular
//! error of (5.18) therefore grows as the *square* of the bump's amplitude,
//! while the tilt it produces grows linearly: [`first_order_error`] measures
//! both on a sphere (the table in its doc).
//!
//! P comes from a formula ([`Dimples`], or any closure through
//! [`BumpFn`], e.g. noise) or from a look-up table, a height image whose
//! slopes are finite differences between texels ([`HeightMap`]); all of
//! them implement [`BumpFunction`].

use crate::texture::Texture;
use glam::{DVec3, Vec2, Vec3};
use raytrace::Hit;
use raytrace::tracer::{HitHook, SurfaceAttributes};
use std::f32::consts::{PI, TAU};

/// Blinn's perturbed normal, Eq. (5.18): `n' = n + P_u·(n × S_v)/|n| + P_v·(S_u × n)/|n|`, `n = S_u × S_v`.
///
/// - `s_u`, `s_v`: the surface's tangents `∂S/∂u`, `∂S/∂v` (any length, not parallel);
/// - `p_u`, `p_v`: the height's slopes `∂P/∂u`, `∂P/∂v`, per unit of u and v;
/// - returns n', *not* normalised, of the same scale as `n = S_u × S_v`
///   (normalise it before shading).
///
/// P > 0 displaces the surface along `S_u × S_v` (see the module doc for
/// surfaces whose outward normal is the other way). With `P_u = P_v = 0`
/// the result is `S_u × S_v` exactly. A degenerate frame (`S_u × S_v = 0`,
/// a pole) returns the zero vector: there is no normal to perturb.
///
/// ```
/// use texture::bump::bump_normal;
/// use glam::Vec3;
/// // A flat patch (n = z); the height rises along u with slope 1, a 45° ramp:
/// let n = bump_normal(Vec3::X, Vec3::Y, 1.0, 0.0);
/// assert_eq!(n, Vec3::new(-1.0, 0.0, 1.0)); // tilted back, away from the slope
/// ```
#[doc(alias = "Blinn")]
#[doc(alias = "perturbed normal")]
// ANCHOR: bump_normal
pub fn bump_normal(s_u: Vec3, s_v: Vec3, p_u: f32, p_v: f32) -> Vec3 {
    let n = s_u.cross(s_v);
    let length = n.length();
    if length == 0.0 {
        return Vec3::ZERO;
    }
    n + p_u * n.cross(s_v) / length + p_v * s_u.cross(n) / length
}
// ANCHOR_END: bump_normal

/// A height field P(u, v) over a surface's parameters, and its slopes `(P_u, P_v)`.
pub trait BumpFunction: Send + Sync {
    /// The height `P(u, v)`, in the surface's length units (along its unit normal).
    fn height(&self, u: f32, v: f32) -> f32;

    /// The slopes `(P_u, P_v) = (∂P/∂u, ∂P/∂v)`; by default central differences with step [`FINITE_DIFFERENCE_STEP`].
    fn slopes(&self, u: f32, v: f32) -> Vec2 {
        let h = FINITE_DIFFERENCE_STEP;
        Vec2::new(
            (self.height(u + h, v) - self.height(u - h, v)) / (2.0 * h),
            (self.height(u, v + h) - self.height(u, v - h)) / (2.0 * h),
        )
    }
}

/// The step of the default central differences `(P(u+h) − P(u−h))/2h`, in units of u and v.
///
/// Small against the features of a bump pattern (a noise bump of 16 cells
/// per unit has features ≈ 0.06 wide), large enough that f32 rounding of
/// P (about 10⁻⁷ relative) divided by 2h stays below 10⁻³ of the slope.
pub const FINITE_DIFFERENCE_STEP: f32 = 1e-3;

/// A regular pattern of dimples, analytically: `P(u, v) = A·sin(2π·m·u)·sin(2π·k·v)`.
///
/// Its slopes are exact: `P_u = 2π·m·A·cos(2π·m·u)·sin(2π·k·v)`, `P_v = 2π·k·A·sin(2π·m·u)·cos(2π·k·v)`.
///
/// ```
/// use texture::bump::{BumpFunction, Dimples};
/// let d = Dimples { amplitude: 0.1, cycles_u: 1.0, cycles_v: 1.0 };
/// assert!((d.height(0.25, 0.25) - 0.1).abs() < 1e-6); // a crest
/// assert!(d.slopes(0.25, 0.25).length() < 1e-6);      // flat on top
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dimples {
    /// A: the height of a crest (and depth of a dimple), in length units.
    pub amplitude: f32,
    /// m: whole periods across u ∈ [0, 1] (a whole number keeps a closed surface's seam smooth).
    pub cycles_u: f32,
    /// k: periods across v ∈ [0, 1].
    pub cycles_v: f32,
}

impl BumpFunction for Dimples {
    fn height(&self, u: f32, v: f32) -> f32 {
        self.amplitude * (TAU * self.cycles_u * u).sin() * (TAU * self.cycles_v * v).sin()
    }

    fn slopes(&self, u: f32, v: f32) -> Vec2 {
        let (su, cu) = (TAU * self.cycles_u * u).sin_cos();
        let (sv, cv) = (TAU * self.cycles_v * v).sin_cos();
        Vec2::new(
            TAU * self.cycles_u * self.amplitude * cu * sv,
            TAU * self.cycles_v * self.amplitude * su * cv,
        )
    }
}

/// A height given by any closure `P(u, v)`, its slopes by central differences (e.g. a noise bump).
///
/// ```
/// use texture::bump::{BumpFn, BumpFunction};
/// let ramp = BumpFn(|u: f32, _v: f32| 0.5 * u);
/// assert!((ramp.slopes(0.3, 0.7).x - 0.5).abs() < 1e-3);
/// ```
pub struct BumpFn<F>(pub F);

impl<F: Fn(f32, f32) -> f32 + Send + Sync> BumpFunction for BumpFn<F> {
    fn height(&self, u: f32, v: f32) -> f32 {
        (self.0)(u, v)
    }
}

/// A bump map as a look-up table: a height image, `P(u, v) = amplitude·h(u, v)`.
///
/// - `h` is the mean of a texel's three channels, interpolated bilinearly
///   between texel centres `((a + ½)/w, (b + ½)/h)`, with the texture's wrap
///   mode beyond the edges; (u, v) are used as (s, t), so `v` runs up the
///   image (row 0 of the texture is its bottom).
/// - Its slopes are central differences over one texel:
///   `P_u ≈ (P(u + 1/w, v) − P(u − 1/w, v))/(2/w)`, likewise in v with 1/h.
///
/// ```
/// use texture::bump::{BumpFunction, HeightMap};
/// use texture::{Texture, WrapMode};
/// use glam::Vec3;
/// // A ramp: texel a holds a/8, so h rises by 1 per unit of u.
/// let mut ramp = Texture::from_fn(8, 1, |a, _| Vec3::splat(a as f32 / 8.0));
/// ramp.wrap = WrapMode::Clamp;
/// let map = HeightMap { heights: ramp, amplitude: 0.1 };
/// assert!((map.slopes(0.5, 0.5).x - 0.1).abs() < 1e-5);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct HeightMap {
    /// The height image (its mean channel is the height, usually in [0, 1]).
    pub heights: Texture,
    /// The height of a texel of value 1, in length units.
    pub amplitude: f32,
}

impl HeightMap {
    /// The height image's value at (s, t), bilinear between texel centres.
    fn sample(&self, s: f32, t: f32) -> f32 {
        let (w, h) = (self.heights.width() as f32, self.heights.height() as f32);
        let (x, y) = (s * w - 0.5, t * h - 0.5);
        let (a, b) = (x.floor(), y.floor());
        let (fx, fy) = (x - a, y - b);
        let value = |da: i64, db: i64| {
            let c = self.heights.texel(a as i64 + da, b as i64 + db);
            (c.x + c.y + c.z) / 3.0
        };
        let bottom = value(0, 0) + fx * (value(1, 0) - value(0, 0));
        let top = value(0, 1) + fx * (value(1, 1) - value(0, 1));
        bottom + fy * (top - bottom)
    }
}

impl BumpFunction for HeightMap {
    fn height(&self, u: f32, v: f32) -> f32 {
        self.amplitude * self.sample(u, v)
    }

    fn slopes(&self, u: f32, v: f32) -> Vec2 {
        let du = 1.0 / self.heights.width() as f32;
        let dv = 1.0 / self.heights.height() as f32;
        Vec2::new(
            (self.height(u + du, v) - self.height(u - du, v)) / (2.0 * du),
            (self.height(u, v + dv) - self.height(u, v - dv)) / (2.0 * dv),
        )
    }
}

/// Where a bump hook finds the tangents `S_u`, `S_v` at a hit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TangentFrame {
    /// A sphere of this radius with raytrace's (u, v) = (longitude, latitude) ([`raytrace::sphere::Sphere::uv`]):
    /// `S_u = 2π·r·cos λ·(cos φ, 0, −sin φ)` (east), `S_v = π·r·(−sin λ sin φ, cos λ, −sin λ cos φ)` (north),
    /// with longitude φ = 2π(u − ½) and latitude λ = π(v − ½); `S_u × S_v` points out.
    Sphere {
        /// r.
        radius: f32,
    },
    /// A plane whose (u, v) are lengths along two fixed axes (raytrace's [`raytrace::plane::Plane`]).
    Plane {
        /// S_u: the axis of u.
        s_u: Vec3,
        /// S_v: the axis of v.
        s_v: Vec3,
    },
}

impl TangentFrame {
    /// `(S_u, S_v)` at a point with outward unit `normal`; `None` at a sphere's poles (`S_u = 0`).
    pub fn tangents(&self, normal: Vec3) -> Option<(Vec3, Vec3)> {
        match *self {
            TangentFrame::Sphere { radius } => {
                let cos_lat = (normal.x * normal.x + normal.z * normal.z).sqrt();
                if cos_lat < 1e-6 {
                    return None;
                }
                let (sin_lon, cos_lon) = (normal.x / cos_lat, normal.z / cos_lat);
                let sin_lat = normal.y;
                let s_u = TAU * radius * cos_lat * Vec3::new(cos_lon, 0.0, -sin_lon);
                let s_v = PI * radius * Vec3::new(-sin_lat * sin_lon, cos_lat, -sin_lat * cos_lon);
                Some((s_u, s_v))
            }
            TangentFrame::Plane { s_u, s_v } => Some((s_u, s_v)),
        }
    }
}

/// The per-hit hook of a bump map: the tracer's normal replaced by Blinn's n' (Eq. 5.18).
///
/// P is evaluated at the hit's (u, v) (`hit.uv`), the tangents come from
/// `frame`, and if `S_u × S_v` points *into* the surface (against
/// `base.normal`) the roles of u and v are swapped, so that P > 0 always
/// raises the surface outwards. The colour is left as it is; the normal
/// returned is unit length. At a degenerate point (a pole) the normal is
/// left unchanged.
pub struct BumpHook<B> {
    /// P(u, v).
    pub bump: B,
    /// Where `S_u`, `S_v` come from.
    pub frame: TangentFrame,
}

impl<B: BumpFunction> BumpHook<B> {
    /// Blinn's unit normal at a point with parameters `uv` and outward unit `normal`.
    pub fn perturbed_normal(&self, uv: Vec2, normal: Vec3) -> Vec3 {
        let Some((s_u, s_v)) = self.frame.tangents(normal) else {
            return normal;
        };
        let slopes = self.bump.slopes(uv.x, uv.y);
        let n = if s_u.cross(s_v).dot(normal) >= 0.0 {
            bump_normal(s_u, s_v, slopes.x, slopes.y)
        } else {
            bump_normal(s_v, s_u, slopes.y, slopes.x)
        };
        n.try_normalize().unwrap_or(normal)
    }
}

impl<B: BumpFunction> HitHook for BumpHook<B> {
    fn attributes(&self, hit: &Hit, base: SurfaceAttributes) -> SurfaceAttributes {
        SurfaceAttributes {
            normal: self.perturbed_normal(hit.uv, base.normal),
            ..base
        }
    }
}

/// The unit sphere's point at raytrace's (u, v): `(cos λ sin φ, sin λ, cos λ cos φ)`, φ = 2π(u − ½), λ = π(v − ½).
///
/// The inverse of [`raytrace::sphere::Sphere::uv`].
///
/// ```
/// use texture::bump::sphere_point;
/// let p = sphere_point(0.75, 0.5); // u = 3/4: east, on the equator
/// assert!((p - glam::DVec3::X).length() < 1e-12);
/// ```
pub fn sphere_point(u: f64, v: f64) -> DVec3 {
    let lon = std::f64::consts::TAU * (u - 0.5);
    let lat = std::f64::consts::PI * (v - 0.5);
    DVec3::new(lat.cos() * lon.sin(), lat.sin(), lat.cos() * lon.cos())
}

/// The unit normal of the *truly* displaced surface `S' = S + P·n̂` (Eq. 5.17), in f64, by central differences of S'.
///
/// `surface` is S(u, v), `height` is P(u, v); the tangents of S' are
/// `(S'(u ± h, v))` differences with `h = 10⁻⁵`, and the normal is
/// `normalize(S'_u × S'_v)`. What Blinn's (5.18) approximates.
pub fn displaced_normal(
    surface: impl Fn(f64, f64) -> DVec3,
    height: impl Fn(f64, f64) -> f64,
    u: f64,
    v: f64,
) -> DVec3 {
    let h = 1e-5;
    let unit_normal = |u: f64, v: f64| {
        let s_u = (surface(u + h, v) - surface(u - h, v)) / (2.0 * h);
        let s_v = (surface(u, v + h) - surface(u, v - h)) / (2.0 * h);
        s_u.cross(s_v).normalize()
    };
    let displaced = |u: f64, v: f64| surface(u, v) + height(u, v) * unit_normal(u, v);
    let s_u = (displaced(u + h, v) - displaced(u - h, v)) / (2.0 * h);
    let s_v = (displaced(u, v + h) - displaced(u, v - h)) / (2.0 * h);
    s_u.cross(s_v).normalize()
}

/// How far Blinn's first-order normal is from the truly displaced surface's, at one bump amplitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BumpError {
    /// A: the dimples' amplitude on the unit sphere.
    pub amplitude: f32,
    /// The largest angle between the smooth normal n and Blinn's n', degrees: how much the bump tilts.
    pub max_tilt_deg: f64,
    /// The largest angle between Blinn's n' and the displaced surface's normal, degrees.
    pub max_error_deg: f64,
}

/// The angle between two vectors in degrees, `atan2(|a × b|, a·b)` (accurate for small angles too).
fn angle_deg(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b)).to_degrees()
}

/// Measures [`bump_normal`] against [`displaced_normal`] on the unit sphere with dimples of amplitude A.
///
/// The bump is [`Dimples`] with 8 periods in u (around) and 4 in v (pole
/// to pole), so the dimples are about as wide as they are tall; the points
/// are a 48 × 24 grid over `u ∈ [0, 1)`, `v ∈ [0.2, 0.8]` (latitudes within
/// ±54°, away from the poles where `S_u → 0`). Blinn's normal is computed
/// in f32 from the exact tangents and slopes, the reference in f64.
///
/// Measured (`bump_error_grows_as_the_square_of_the_amplitude` prints it):
///
/// | amplitude A | max tilt | max error of (5.18) | error / A² |
/// |---:|---:|---:|---:|
/// | 0.001 | 0.5° | 0.00024° | 240 |
/// | 0.002 | 1.1° | 0.00096° | 239 |
/// | 0.005 | 2.7° | 0.0060° | 239 |
/// | 0.01 | 5.3° | 0.024° | 238 |
/// | 0.02 | 10.6° | 0.094° | 235 |
/// | 0.05 | 25.1° | 0.54° | 215 |
/// | 0.07 | 33.2° | 1.02° | 207 |
/// | 0.1 | 43.1° | 1.9° | 191 |
/// | 0.2 | 61.9° | 5.1° | 126 |
///
/// The tilt grows linearly with A (the dimples' slope is about 8·A per
/// unit length of the sphere), the error as A² (the last column is
/// constant while A is small: first order exactly). With an error budget of
/// 1° the formula is good up to A ≈ 0.065-0.07 of the radius, where the
/// bumps already tilt the normal by about 33°: for bumps that look like
/// bumps, not mountains, (5.18) is as good as the displaced surface, and
/// past it the shading is still plausible, only no longer that of S'.
pub fn first_order_error(amplitude: f32) -> BumpError {
    let bump = Dimples {
        amplitude,
        cycles_u: 8.0,
        cycles_v: 4.0,
    };
    let frame = TangentFrame::Sphere { radius: 1.0 };
    let (mut max_tilt_deg, mut max_error_deg) = (0.0f64, 0.0f64);
    for i in 0..48 {
        for j in 0..24 {
            let u = (f64::from(i) + 0.5) / 48.0;
            let v = 0.2 + 0.6 * (f64::from(j) + 0.5) / 24.0;
            let n = sphere_point(u, v);
            let (s_u, s_v) = frame.tangents(n.as_vec3()).expect("away from the poles");
            let slopes = bump.slopes(u as f32, v as f32);
            let blinn = bump_normal(s_u, s_v, slopes.x, slopes.y).as_dvec3();
            let truth = displaced_normal(
                sphere_point,
                |u, v| {
                    let a = f64::from(amplitude);
                    a * (std::f64::consts::TAU * 8.0 * u).sin()
                        * (std::f64::consts::TAU * 4.0 * v).sin()
                },
                u,
                v,
            );
            max_tilt_deg = max_tilt_deg.max(angle_deg(n, blinn));
            max_error_deg = max_error_deg.max(angle_deg(blinn, truth));
        }
    }
    BumpError {
        amplitude,
        max_tilt_deg,
        max_error_deg,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::WrapMode;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn a_zero_height_leaves_the_normal_unchanged(
            a in -1f32..1.0, b in -1f32..1.0, c in -1f32..1.0,
            d in -1f32..1.0, e in -1f32..1.0, f in -1f32..1.0,
        ) {
            let (s_u, s_v) = (Vec3::new(a, b, c), Vec3::new(d, e, f));
            prop_assume!(s_u.cross(s_v).length() > 1e-3);
            prop_assert_eq!(bump_normal(s_u, s_v, 0.0, 0.0), s_u.cross(s_v));
        }
    }

    #[test]
    fn a_raised_bump_tilts_the_normal_away_from_its_upward_slope() {
        // A flat patch n = z. P rising along u: the normal leans towards −u, as a ramp's does.
        let n = bump_normal(Vec3::X, Vec3::Y, 0.2, 0.0).normalize();
        assert!(n.x < 0.0 && n.y.abs() < 1e-7 && n.z > 0.0);
        // Along v: towards −v.
        let n = bump_normal(Vec3::X, Vec3::Y, 0.0, 0.2).normalize();
        assert!(n.y < 0.0 && n.x.abs() < 1e-7);
        // And it is exactly the normal of the ramp S' = (u, v, 0.2u): (−0.2, 0, 1).
        assert_eq!(
            bump_normal(Vec3::X, Vec3::Y, 0.2, 0.0),
            Vec3::new(-0.2, 0.0, 1.0)
        );
    }

    #[test]
    fn on_a_plane_blinns_normal_is_exact_for_any_amplitude() {
        // n̂ is constant on a plane, so nothing is dropped in (5.18).
        let plane = |u: f64, v: f64| DVec3::new(u, v, 0.0);
        let bump = Dimples {
            amplitude: 0.3,
            cycles_u: 2.0,
            cycles_v: 1.0,
        };
        for (u, v) in [(0.1, 0.2), (0.4, 0.7), (0.9, 0.35)] {
            let p = bump.slopes(u as f32, v as f32);
            let blinn = bump_normal(Vec3::X, Vec3::Y, p.x, p.y).as_dvec3();
            let truth = displaced_normal(
                plane,
                |u, v| {
                    0.3 * (std::f64::consts::TAU * 2.0 * u).sin()
                        * (std::f64::consts::TAU * v).sin()
                },
                u,
                v,
            );
            assert!(
                angle_deg(blinn, truth) < 1e-3,
                "{}",
                angle_deg(blinn, truth)
            );
        }
    }

    #[test]
    fn bump_error_grows_as_the_square_of_the_amplitude() {
        let amplitudes = [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.07, 0.1, 0.2];
        let rows: Vec<BumpError> = amplitudes.iter().map(|&a| first_order_error(a)).collect();
        eprintln!("| amplitude A | max tilt | max error of (5.18) | error / A² |");
        for r in &rows {
            eprintln!(
                "| {} | {:.1}° | {:.2e}° | {:.0} |",
                r.amplitude,
                r.max_tilt_deg,
                r.max_error_deg,
                r.max_error_deg / f64::from(r.amplitude).powi(2)
            );
        }
        // Small amplitudes: doubling A doubles the tilt and quadruples the error.
        let (a1, a2) = (&rows[0], &rows[1]);
        let tilt_ratio = a2.max_tilt_deg / a1.max_tilt_deg;
        let error_ratio = a2.max_error_deg / a1.max_error_deg;
        assert!((1.9..2.1).contains(&tilt_ratio), "tilt ratio {tilt_ratio}");
        assert!(
            (3.6..4.4).contains(&error_ratio),
            "error ratio {error_ratio}"
        );
        let (b1, b2) = (&rows[2], &rows[3]);
        let error_ratio = b2.max_error_deg / b1.max_error_deg;
        assert!(
            (3.6..4.4).contains(&error_ratio),
            "error ratio {error_ratio}"
        );
        // Where the error reaches 1°: the A² law fitted at the smallest amplitude
        // predicts it (a little early: error/A² falls slowly as A grows), to within 20%.
        let c = rows[0].max_error_deg / f64::from(rows[0].amplitude).powi(2);
        let predicted = (1.0 / c).sqrt() as f32;
        let at_predicted = first_order_error(predicted).max_error_deg;
        assert!(
            (0.8..1.1).contains(&at_predicted),
            "A = {predicted}: {at_predicted}°"
        );
        let first_over_1deg = rows.iter().find(|r| r.max_error_deg > 1.0).unwrap();
        assert_eq!(first_over_1deg.amplitude, 0.07);
        eprintln!("error reaches 1° at A ≈ {predicted:.4} ({at_predicted:.3}° measured there)");
        // Errors grow monotonically.
        assert!(
            rows.windows(2)
                .all(|w| w[1].max_error_deg > w[0].max_error_deg)
        );
    }

    #[test]
    fn a_height_map_of_the_dimples_matches_their_analytic_slopes() {
        let dimples = Dimples {
            amplitude: 1.0,
            cycles_u: 2.0,
            cycles_v: 1.0,
        };
        // The table: the dimples sampled at the texel centres, heights in [0, 1].
        let (w, h) = (256, 128);
        let heights = Texture::from_fn(w, h, |a, b| {
            let (u, v) = ((a as f32 + 0.5) / w as f32, (b as f32 + 0.5) / h as f32);
            Vec3::splat(0.5 + 0.5 * dimples.height(u, v))
        });
        let map = HeightMap {
            heights,
            amplitude: 2.0,
        };
        let max_slope = TAU * 2.0;
        for (u, v) in [(0.1, 0.2), (0.37, 0.61), (0.8, 0.9), (0.0, 0.5)] {
            let analytic = dimples.slopes(u, v);
            let table = map.slopes(u, v);
            assert!(
                (analytic - table).length() < 0.01 * max_slope,
                "at ({u}, {v}): {analytic} vs {table}"
            );
            assert!((map.height(u, v) - (1.0 + dimples.height(u, v))).abs() < 0.01);
        }
    }

    #[test]
    fn a_height_map_runs_v_up_the_image() {
        // Row 0 is the bottom (t = 0): heights rising with the row give P_v > 0.
        let mut t = Texture::from_fn(4, 4, |_, b| Vec3::splat(b as f32));
        t.wrap = WrapMode::Clamp;
        let map = HeightMap {
            heights: t,
            amplitude: 1.0,
        };
        let slopes = map.slopes(0.5, 0.5);
        assert!((slopes.y - 4.0).abs() < 1e-4 && slopes.x == 0.0, "{slopes}");
    }

    #[test]
    fn the_sphere_frame_matches_the_derivatives_of_the_sphere_point() {
        let frame = TangentFrame::Sphere { radius: 2.0 };
        for (u, v) in [(0.1, 0.3), (0.5, 0.5), (0.83, 0.71)] {
            let n = sphere_point(u, v);
            let (s_u, s_v) = frame.tangents(n.as_vec3()).unwrap();
            let h = 1e-6;
            let fd_u = 2.0 * (sphere_point(u + h, v) - sphere_point(u - h, v)) / (2.0 * h);
            let fd_v = 2.0 * (sphere_point(u, v + h) - sphere_point(u, v - h)) / (2.0 * h);
            assert!((s_u.as_dvec3() - fd_u).length() < 1e-4, "{s_u} vs {fd_u}");
            assert!((s_v.as_dvec3() - fd_v).length() < 1e-4, "{s_v} vs {fd_v}");
            assert!(s_u.cross(s_v).normalize().dot(n.as_vec3()) > 0.9999);
            // And raytrace's (u, v) of that point are (u, v).
            let uv = raytrace::sphere::Sphere::uv(n.as_vec3());
            assert!((uv - Vec2::new(u as f32, v as f32)).length() < 1e-5);
        }
    }

    #[test]
    fn the_bump_hook_raises_bumps_outwards_whichever_way_the_frame_turns() {
        // The floor y = 0 of raytrace has (u, v) = (x, z): S_u × S_v = x × z = −y, into the floor.
        let ramp = BumpFn(|u: f32, _v: f32| 0.1 * u);
        let floor = BumpHook {
            bump: ramp,
            frame: TangentFrame::Plane {
                s_u: Vec3::X,
                s_v: Vec3::Z,
            },
        };
        let n = floor.perturbed_normal(Vec2::ZERO, Vec3::Y);
        // A ramp rising along +x: its outward normal leans to −x, and stays up.
        assert!(n.y > 0.99 && n.x < -0.09, "{n}");
        // A zero bump changes nothing.
        let flat = BumpHook {
            bump: BumpFn(|_: f32, _: f32| 0.0),
            frame: TangentFrame::Sphere { radius: 1.0 },
        };
        let normal = sphere_point(0.3, 0.6).as_vec3();
        let same = flat.perturbed_normal(Vec2::new(0.3, 0.6), normal);
        assert!((same - normal).length() < 1e-6);
    }
}
