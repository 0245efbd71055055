//! Self-intersection: how a secondary ray avoids the surface it leaves ("shadow acne").
//!
//! A hit point computed in `f32` is not exactly on the surface: it is off by
//! a few units in the last place of its coordinates, inside the surface about
//! as often as outside. A shadow (or reflected) ray started there with
//! `t_min = 0` then meets its own surface again at a tiny `t > 0` for roughly
//! every other point: the surface shadows itself in a speckle pattern,
//! *shadow acne* (`tests/acne.rs` measures it). Two remedies:
//!
//! - **A fixed epsilon along t**: ignore hits closer than [`RAY_EPSILON`]
//!   (primary, reflected and transmitted rays) or [`SHADOW_EPSILON`] (shadow
//!   rays, at both ends of the segment to the light). These are POV-Ray's
//!   values and those of `spheres.json` (`ray_epsilon`, `shadow_epsilon`),
//!   the defaults of [`TraceSettings`](crate::tracer::TraceSettings), and
//!   the one place the workspace keeps them; a scene file may set its own.
//!   Simple, and enough for a scene of size about 1 near the origin. But the
//!   rounding error of a coordinate grows with its magnitude (one ulp of 10⁴
//!   in `f32` is 2⁻¹⁰ ≈ 10⁻³), so for geometry far from the origin a fixed
//!   epsilon is too small, and the acne returns; and an epsilon big enough
//!   for that lets rays pass through thin objects and detaches shadows from
//!   their casters near the origin.
//! - **An offset scaled to the point's floating-point magnitude**:
//!   [`offset_ray_origin`] moves the ray's origin off the surface along the
//!   normal by a fixed number of ulps of each coordinate (Wächter and
//!   Binder, "A fast and robust method for avoiding self-intersection", Ray
//!   Tracing Gems ch. 6, 2019; pbrt's `OffsetRayOrigin` does the same with
//!   computed error bounds), then traces with `t_min = 0`. It works at any
//!   distance from the origin.

use crate::ray::Ray;
use glam::Vec3;

/// The fixed distance along a primary, reflected or transmitted ray within which its hits are ignored, `10⁻⁴`.
///
/// Hits at `t ≤ RAY_EPSILON` are taken to be the surface a secondary ray
/// leaves (its own rounding error). It must be larger than the hit point's
/// error (about `10⁻⁷·|P|` for points at distance `|P|` from the origin,
/// times a small factor for grazing rays) and smaller than the thinnest
/// thing the scene wants hit (a glass sphere's wall seen edge on). POV-Ray's
/// value, and `spheres.json`'s `ray_epsilon`.
#[doc(alias = "epsilon")]
pub const RAY_EPSILON: f32 = 1e-4;

/// The fixed distance at both ends of a shadow ray's segment within which blockers are ignored, `10⁻³`.
///
/// A shadow ray from `P` towards a light at distance `d` counts blockers
/// at `SHADOW_EPSILON < t < d − SHADOW_EPSILON`: the lower end keeps the
/// shaded surface from shadowing itself (shadow acne), the upper one keeps
/// a light placed on a surface from being blocked by it. `10⁻³` suits scenes
/// of size 1-10 around the origin; at coordinates of 10⁴ the hit point's
/// error is about 10⁻³ and it fails (`tests/acne.rs`). POV-Ray's value, and
/// `spheres.json`'s `shadow_epsilon`.
///
/// ```
/// use raytrace::{offset::SHADOW_EPSILON, sphere::Sphere, Intersect, Ray};
/// use glam::Vec3;
/// let s = Sphere::new(Vec3::ZERO, 1.0);
/// // A point a hair inside the surface (as rounding leaves it), a shadow ray outwards:
/// let p = Vec3::new(0.0, 0.99999994, 0.0);
/// let shadow = Ray::new(p, Vec3::new(0.0, 1.0, 0.0));
/// assert!(s.intersect(&shadow, 0.0, f32::INFINITY).is_some()); // acne
/// assert!(s.intersect(&shadow, SHADOW_EPSILON, f32::INFINITY).is_none()); // remedied
/// ```
#[doc(alias = "epsilon")]
#[doc(alias = "shadow acne")]
pub const SHADOW_EPSILON: f32 = 1e-3;

/// Below this magnitude a coordinate is offset by a fixed distance instead of by ulps, `1/32` (RTG ch. 6).
///
/// Near zero the ulps of a coordinate become tiny while the error of the
/// computation that produced it does not; there the offset is
/// [`OFFSET_FLOAT_SCALE`]`·N`.
pub const OFFSET_ORIGIN: f32 = 1.0 / 32.0;

/// The fixed offset, as a multiple of the normal, for coordinates below [`OFFSET_ORIGIN`], `1/65536` (RTG ch. 6).
pub const OFFSET_FLOAT_SCALE: f32 = 1.0 / 65536.0;

/// The offset in ulps per unit of the normal's component, `256` (RTG ch. 6).
///
/// A coordinate moves by `256·N_i` units in its last place: a relative
/// offset of about `256·2⁻²³ ≈ 3·10⁻⁵` of the coordinate, conservative
/// enough for the hit points of every shape in this crate (their error is a
/// few ulps).
pub const OFFSET_INT_SCALE: f32 = 256.0;

/// The point `point` moved off its surface along `normal` by an amount scaled to its coordinates' magnitude.
///
/// Wächter and Binder's method (Ray Tracing Gems ch. 6): each coordinate
/// `p_i` with `|p_i| ≥ 1/32` moves by `⌊256·N_i⌋` units in its last place
/// (integer arithmetic on its bits, in the direction of `N_i`); a
/// coordinate nearer to zero moves by `N_i/65536` instead.
///
/// `normal` is a unit normal *on the side the new ray leaves to*: for a
/// shadow or reflected ray the side of the outgoing direction, for a
/// refracted ray the other one ([`spawn_ray`] chooses it from the
/// direction). Trace the ray from the result with `t_min = 0`.
///
/// ```
/// use raytrace::offset::offset_ray_origin;
/// use glam::Vec3;
/// // 10⁴ has an ulp of 2⁻¹⁰; 256 of them are 0.25.
/// let p = offset_ray_origin(Vec3::new(1.0e4, 0.0, 0.0), Vec3::X);
/// assert_eq!(p, Vec3::new(1.0e4 + 0.25, 0.0, 0.0));
/// // Near the origin: a fixed 1/65536.
/// assert_eq!(offset_ray_origin(Vec3::ZERO, Vec3::Y), Vec3::new(0.0, 1.0 / 65536.0, 0.0));
/// ```
#[doc(alias = "OffsetRayOrigin")]
#[doc(alias = "self-intersection")]
pub fn offset_ray_origin(point: Vec3, normal: Vec3) -> Vec3 {
    debug_assert!(normal.is_normalized(), "the normal must be unit length");
    let mut out = point;
    for i in 0..3 {
        let p = point[i];
        let n = normal[i];
        out[i] = if p.abs() < OFFSET_ORIGIN {
            p + OFFSET_FLOAT_SCALE * n
        } else {
            // Moving the bits of p away from zero makes |p| larger: that is
            // the direction of n when p and n have the same sign.
            let ulps = (OFFSET_INT_SCALE * n) as i32;
            let ulps = if p < 0.0 { -ulps } else { ulps };
            f32::from_bits((p.to_bits() as i32).wrapping_add(ulps) as u32)
        };
    }
    out
}

/// A secondary ray from a hit point, its origin moved off the surface to the side `direction` leaves to.
///
/// `normal` is the surface's unit normal (either side); `direction` the new
/// ray's unit direction. The origin is [`offset_ray_origin`] with the
/// normal turned towards `direction`. Trace it with `t_min = 0`.
///
/// ```
/// use raytrace::offset::spawn_ray;
/// use glam::Vec3;
/// let ray = spawn_ray(Vec3::new(0.0, 1.0, 0.0), Vec3::Y, -Vec3::Y); // into the surface
/// assert!(ray.origin.y < 1.0);
/// ```
pub fn spawn_ray(point: Vec3, normal: Vec3, direction: Vec3) -> Ray {
    let side = if normal.dot(direction) < 0.0 {
        -normal
    } else {
        normal
    };
    Ray::new(offset_ray_origin(point, side), direction)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_offset_follows_the_normal_for_negative_coordinates() {
        let p = Vec3::new(-1.0e4, -1.0e4, 1.0e4);
        let n = Vec3::new(-1.0, 1.0, 1.0).normalize();
        let q = offset_ray_origin(p, n);
        assert!(q.x < p.x && q.y > p.y && q.z > p.z);
        let back = offset_ray_origin(p, -n);
        assert!(back.x > p.x && back.y < p.y && back.z < p.z);
    }
}
