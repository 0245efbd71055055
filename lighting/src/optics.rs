//! The mirror and refraction directions (Eq. 5.10 and Snell's law).
//!
//! Two conventions meet here, and mixing them up is the classic bug:
//!
//! - [`reflect`] follows the lighting chapter: `L` points from the surface
//!   *towards* the light, and `R = 2(N·L)N − L` (5.10) also points away from
//!   the surface. glam's `Vec3::reflect` instead takes the *incident*
//!   direction `d` (travelling towards the surface) and returns
//!   `d − 2(d·N)N`; the two agree when `d = −L`.
//! - [`refract`] follows ray tracing: `incident` is the direction in which
//!   the ray travels, towards the surface, and `normal` is on the side the
//!   ray comes from (`incident·normal ≤ 0`). Exercise 8 derives it.

use glam::Vec3;

/// The mirror direction of `L` about `N`: `R = 2(N·L)N − L`, Eq. (5.10).
///
/// - `to_light` (L): unit vector from the surface towards the light;
/// - `normal` (N): unit surface normal.
///
/// `R` is unit length, makes the same angle with N as L does, lies in the
/// plane of N and L, and reflecting it again gives back L.
///
/// ```
/// use lighting::{reflect, Vec3};
/// let l = Vec3::new(1.0, 1.0, 0.0).normalize();
/// let r = reflect(l, Vec3::Y);
/// assert!((r - Vec3::new(-1.0, 1.0, 0.0).normalize()).length() < 1e-6);
/// ```
#[doc(alias = "mirror direction")]
// ANCHOR: reflect
pub fn reflect(to_light: Vec3, normal: Vec3) -> Vec3 {
    debug_assert!(normal.is_normalized(), "normal must be unit length");
    debug_assert!(to_light.is_normalized(), "to_light must be unit length");
    2.0 * normal.dot(to_light) * normal - to_light
}
// ANCHOR_END: reflect

/// The refracted direction by Snell's law `η1·sin θ1 = η2·sin θ2`, or `None` on total internal reflection.
///
/// With `r = η1/η2` and `c = −d·N = cos θ1`:
/// `T = r·d + (r·c − √k)·N`, where `k = 1 − r²(1 − c²) = cos² θ2`.
/// `k < 0` means `sin θ2 > 1`: the ray is totally reflected and there is no
/// transmitted direction.
///
/// - `incident` (d): unit direction in which the ray travels, towards the surface;
/// - `normal` (N): unit normal on the side the ray comes from (`d·N ≤ 0`);
/// - `eta1`: index of refraction of the medium the ray travels in;
/// - `eta2`: index of the medium it enters.
///
/// The result is unit length and points into the second medium.
///
/// ```
/// use lighting::{refract, Vec3};
/// // Straight down into glass: no bending.
/// assert_eq!(refract(-Vec3::Y, Vec3::Y, 1.0, 1.5), Some(-Vec3::Y));
/// // Leaving glass at 60° (beyond its critical angle of 41.8°): total internal reflection.
/// let d = Vec3::new(60f32.to_radians().sin(), -60f32.to_radians().cos(), 0.0);
/// assert_eq!(refract(d, Vec3::Y, 1.5, 1.0), None);
/// ```
#[doc(alias = "Snell")]
#[doc(alias = "transmission")]
// ANCHOR: refract
pub fn refract(incident: Vec3, normal: Vec3, eta1: f32, eta2: f32) -> Option<Vec3> {
    debug_assert!(incident.is_normalized(), "incident must be unit length");
    debug_assert!(normal.is_normalized(), "normal must be unit length");
    let r = eta1 / eta2;
    let c = -incident.dot(normal);
    // k = 1 − r²(1 − c²), rearranged as (1 − r)(1 + r) + r²c²: the same
    // number, but without subtracting two values near 1 at grazing incidence
    // (with r = 1 it gives k = c² exactly, so equal indices pass the ray
    // straight through even at 89.98°, where the plain form is 2·10⁻⁵ off).
    let k = (1.0 - r) * (1.0 + r) + r * r * c * c;
    if k < 0.0 {
        return None;
    }
    Some(r * incident + (r * c - k.sqrt()) * normal)
}
// ANCHOR_END: refract
