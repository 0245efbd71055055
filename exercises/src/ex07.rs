//! # Exercise 7: the reflection direction
//!
//! **The question** (习题 7, Fig. 5.52). A ray travelling in the unit
//! direction `d` hits a mirror at a point where the unit surface normal is
//! `n`. The law of reflection says that the angle between the outgoing ray
//! and the normal equals the angle between the incoming ray and the normal.
//! Find the unit direction `r` in which the ray leaves, as a formula in `d`
//! and `n`, and show why it holds; then write [`reflect`].
//!
//! **The answer, step by step.**
// ANSWER: ex07
//!
//! 1. *Split the incident direction* into a part along the normal and a part
//!    in the plane of the surface (the tangential part):
//!
//!    ```text
//!    d = d_n + d_t,   d_n = (d·n) n,   d_t = d − (d·n) n
//!    ```
//!
//!    Because the ray comes *towards* the surface from the side `n` points
//!    to, `d·n ≤ 0`: the normal part points into the surface.
//!
//! 2. *A mirror flips the normal part and keeps the tangential part.* The
//!    ray keeps sliding along the surface exactly as before, but now moves
//!    away from it instead of towards it:
//!
//!    ```text
//!    r = d_t − d_n = (d − (d·n) n) − (d·n) n
//!    ```
//!
//! 3. *Hence*
//!
//!    ```text
//!    r = d − 2 (d·n) n
//!    ```
//!
//!    Only the sign of one component has changed, so `r` lies in the plane
//!    spanned by `d` and `n`, the plane of incidence.
//!
//! 4. *Unit length is preserved*, because the two parts are perpendicular and
//!    neither changed its length:
//!    `|r|² = |d_t|² + |d_n|² = |d|² = 1`. Written out,
//!    `|r|² = |d|² − 4 (d·n)² + 4 (d·n)² |n|² = 1` since `|n| = 1`.
//!
//! 5. *The angle of incidence equals the angle of reflection.* The angle of
//!    incidence θi is measured between the normal and the direction back
//!    along the incoming ray, `−d`; the angle of reflection θr between the
//!    normal and `r`:
//!
//!    ```text
//!    cos θi = −d·n
//!    cos θr =  r·n = d·n − 2 (d·n)(n·n) = −d·n = cos θi
//!    ```
//!
//!    and both angles lie in [0, π/2], so θr = θi.
//!
//! 6. *The Phong form.* The lighting model of section 5.1 writes the same
//!    mirror direction as `R = 2 (N·L) N − L`, Eq. (5.10), where `L` points
//!    from the surface *towards the light*, i.e. against the travel of the
//!    light: `L = −d`. Substituting `d = −L` in step 3 gives
//!    `r = −L − 2 (−L·N) N = 2 (N·L) N − L = R`. The two formulas give the
//!    *same* outgoing vector (both point away from the surface); they only
//!    take the incoming direction with opposite signs. The workspace has one
//!    convention, Eq. (5.10)'s ([`lighting::reflect`], every vector pointing
//!    away from the surface), so [`reflect`] is written with it:
//!
//!    ```text
//!    ex07::reflect(d, n) = lighting::reflect(−d, n)
//!    ```
//!
//!    and a test checks that this is the formula of step 3, to the last bit.
//!    glam's [`Vec3::reflect`] takes the incident vector as this exercise
//!    does (`d.reflect(n) == lighting::reflect(−d, n)`, another test): mixing
//!    the two conventions up flips the reflected ray.
//!
//! A side remark that the tests check: the formula does not change when `n`
//! is replaced by `−n` (the two sign changes in `(d·n) n` cancel), so for
//! reflection it does not matter which side of the surface the normal
//! points to. For refraction (Exercise 8) it does.
// ANSWER_END: ex07
//!
//! ## Activity
//!
//! - Work out `reflect` by hand for `d = (1, −1, 0)/√2` and `n = (0, 1, 0)`,
//!   then run the doc test of [`reflect`].
//! - Write the body of [`reflect`] and run the tests; then break it on
//!   purpose (flip a sign, or drop a factor) and see which of the tests
//!   below fail, and why each one catches it.
//! - Pass a normal that is not unit length (say `2n`) in a debug build: the
//!   `debug_assert!` stops you. What would `r` have been without it?
//! - Reflecting twice: which normal must the second call get, and why does
//!   the precondition force that choice? (See
//!   `reflecting_twice_with_the_flipped_normal_gives_back_the_incident_ray`.)
//!
//! ## See also
//!
//! - [`lighting::optics`], the section crate's reflection and refraction
//!   directions, and [`lighting::reflect`] in the Phong convention.
//! - [`lighting::phong`], where the mirror direction `R` drives the
//!   highlight, Eq. (5.10).
//! - [Exercise 8](crate::ex08), the refraction direction.

use glam::Vec3;

/// The direction in which a ray leaves a mirror.
// ANSWER: ex07
///
/// `r = d − 2 (d·n) n`
// ANSWER_END: ex07
///
/// Legend: `d` = `incident`, the unit direction in which the ray travels
/// (towards the surface); `n` = `normal`, the unit surface normal on the side
/// the ray comes from, so `d·n ≤ 0`; `r`, the returned unit direction in
/// which the ray leaves (away from the surface, `r·n ≥ 0`).
///
/// The function takes the ray's travel direction, as glam's
/// [`Vec3::reflect`] does.
// ANSWER: ex07
/// It computes the workspace's one mirror direction, the Phong form
/// `R = 2 (N·L) N − L` of Eq. (5.10) ([`lighting::reflect`]) with `L = −d`,
/// which step 6 of the module doc shows to be `d − 2 (d·n) n`.
// ANSWER_END: ex07
///
/// # Preconditions
///
/// `incident` and `normal` must be unit length (checked with
/// `debug_assert!`). The side of the normal does not change the result, so
/// it is not checked here.
///
/// # Example
///
/// A ray going down and to the right at 45° bounces off a floor and goes up
/// and to the right:
///
/// ```
/// use exercises::ex07::reflect;
/// use glam::Vec3;
/// let d = Vec3::new(1.0, -1.0, 0.0).normalize();
/// let r = reflect(d, Vec3::Y);
/// assert!(r.abs_diff_eq(Vec3::new(1.0, 1.0, 0.0).normalize(), 1e-6));
/// ```
#[doc(alias = "mirror direction")]
#[doc(alias = "reflection vector")]
#[must_use]
pub fn reflect(incident: Vec3, normal: Vec3) -> Vec3 {
    // ANSWER: ex07
    debug_assert!(
        incident.is_normalized(),
        "incident must be unit length: {incident}"
    );
    debug_assert!(
        normal.is_normalized(),
        "normal must be unit length: {normal}"
    );
    // L = −d points back along the incoming ray, away from the surface:
    // R = 2 (N·L) N − L = d − 2 (d·n) n, the normal part flipped, the tangential part kept.
    lighting::reflect(-incident, normal)
    // ANSWER_END: ex07
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::f32::consts::{FRAC_PI_2, PI, TAU};

    /// Tolerance for comparing unit vectors and cosines in `f32`.
    const EPS: f32 = 1e-5;

    /// A unit vector from a point on the sphere given by its height `z` and
    /// azimuth `phi` (uniform on the sphere for uniform `z` and `phi`).
    fn unit(z: f32, phi: f32) -> Vec3 {
        let s = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(s * phi.cos(), s * phi.sin(), z).normalize()
    }

    /// The incident direction that meets a surface with normal `n` at the
    /// angle of incidence `theta` (from the normal), turned by `psi` about
    /// the normal. It travels towards the surface: `d·n = −cos θ ≤ 0`.
    fn incident(n: Vec3, theta: f32, psi: f32) -> Vec3 {
        let (t, b) = n.any_orthonormal_pair();
        let tangent = psi.cos() * t + psi.sin() * b;
        (theta.sin() * tangent - theta.cos() * n).normalize()
    }

    /// Normal, angle of incidence in [0, π/2], azimuth.
    fn configuration() -> impl Strategy<Value = (Vec3, f32, f32)> {
        (-1.0f32..=1.0, 0.0f32..TAU, 0.0f32..=FRAC_PI_2, 0.0f32..TAU)
            .prop_map(|(z, phi, theta, psi)| (unit(z, phi), theta, psi))
    }

    #[test]
    fn a_ray_at_45_degrees_bounces_off_a_floor_at_45_degrees() {
        let d = Vec3::new(1.0, -1.0, 0.0).normalize();
        let r = reflect(d, Vec3::Y);
        let expected = Vec3::new(1.0, 1.0, 0.0).normalize();
        assert!(r.abs_diff_eq(expected, EPS), "r = {r}");
    }

    #[test]
    fn normal_incidence_reflects_straight_back() {
        for n in [Vec3::X, Vec3::NEG_Y, Vec3::new(1.0, 2.0, -3.0).normalize()] {
            let r = reflect(-n, n);
            assert!(r.abs_diff_eq(n, EPS), "n = {n}, r = {r}");
        }
    }

    #[test]
    fn grazing_incidence_passes_unchanged() {
        // d·n = 0: there is no normal part to flip.
        assert_eq!(reflect(Vec3::X, Vec3::Y), Vec3::X);
        let n = Vec3::new(1.0, 1.0, 1.0).normalize();
        let d = incident(n, FRAC_PI_2, 1.0);
        let r = reflect(d, n);
        assert!(r.abs_diff_eq(d, EPS), "d = {d}, r = {r}");
    }

    proptest! {
        #[test]
        fn reflect_keeps_unit_length((n, theta, psi) in configuration()) {
            let r = reflect(incident(n, theta, psi), n);
            prop_assert!((r.length() - 1.0).abs() < EPS, "|r| = {}", r.length());
        }

        #[test]
        fn the_angle_of_incidence_equals_the_angle_of_reflection(
            (n, theta, psi) in configuration()
        ) {
            let d = incident(n, theta, psi);
            let r = reflect(d, n);
            // cos θi = −d·n, cos θr = r·n; equal cosines in [0, 1] mean equal angles.
            prop_assert!((r.dot(n) - (-d.dot(n))).abs() < EPS);
            prop_assert!(r.dot(n) >= -EPS, "the reflected ray leaves the surface");
        }

        #[test]
        fn the_reflected_ray_lies_in_the_plane_of_incidence(
            (n, theta, psi) in configuration()
        ) {
            let d = incident(n, theta, psi);
            let r = reflect(d, n);
            // The plane spanned by d and n has the normal d × n.
            prop_assert!(d.cross(n).dot(r).abs() < EPS);
        }

        #[test]
        fn the_tangential_part_is_kept_and_the_normal_part_flipped(
            (n, theta, psi) in configuration()
        ) {
            let d = incident(n, theta, psi);
            let r = reflect(d, n);
            let (d_n, d_t) = (d.dot(n) * n, d - d.dot(n) * n);
            let (r_n, r_t) = (r.dot(n) * n, r - r.dot(n) * n);
            prop_assert!(r_t.abs_diff_eq(d_t, EPS));
            prop_assert!(r_n.abs_diff_eq(-d_n, EPS));
        }

        /// The law: `reflect(reflect(d, n), −n) == d`. The reflected ray
        /// travels away from the side `n` points to, so to meet the
        /// precondition (normal on the incident side) the second call takes
        /// `−n`; a Householder reflection is its own inverse.
        #[test]
        fn reflecting_twice_with_the_flipped_normal_gives_back_the_incident_ray(
            (n, theta, psi) in configuration()
        ) {
            let d = incident(n, theta, psi);
            let r = reflect(d, n);
            prop_assert!(r.dot(-n) <= EPS, "the second call meets the precondition");
            prop_assert!(reflect(r, -n).abs_diff_eq(d, EPS));
        }

        /// Light paths are reversible: sending a ray back along `−r` reflects
        /// it into `−d`, with the same normal.
        #[test]
        fn a_ray_sent_back_along_the_reflection_returns_along_the_incident_ray(
            (n, theta, psi) in configuration()
        ) {
            let d = incident(n, theta, psi);
            let r = reflect(d, n);
            prop_assert!(reflect(-r, n).abs_diff_eq(-d, EPS));
        }

        #[test]
        fn reflect_does_not_depend_on_the_side_the_normal_points_to(
            (n, theta, psi) in configuration()
        ) {
            let d = incident(n, theta, psi);
            prop_assert!(reflect(d, -n).abs_diff_eq(reflect(d, n), EPS));
        }

        /// Step 3's derivation and Eq. (5.10)'s convention are one formula:
        /// `reflect` (written with `lighting::reflect(−d, n)`) is
        /// `d − 2 (d·n) n` bit for bit (negation and the order of an
        /// addition are exact in floating point).
        #[test]
        fn reflect_is_the_derived_formula_to_the_last_bit(
            (n, theta, psi) in configuration()
        ) {
            let d = incident(n, theta, psi);
            prop_assert_eq!(reflect(d, n), d - 2.0 * d.dot(n) * n);
        }

        /// `lighting::reflect(l, n) = 2 (n·l) n − l` takes `l` towards the
        /// light, the reverse of the travel direction: with `l = −d` both
        /// give the same outgoing vector.
        #[test]
        fn reflect_of_d_equals_the_phong_reflect_of_minus_d(
            (n, theta, psi) in configuration()
        ) {
            let d = incident(n, theta, psi);
            let l = -d;
            let phong_r = lighting::reflect(l, n);
            prop_assert_eq!(reflect(d, n), phong_r);
            prop_assert!(phong_r.abs_diff_eq(2.0 * n.dot(l) * n - l, EPS));
        }

        /// glam's `Vec3::reflect` takes the incident direction, like this
        /// exercise: in the workspace's convention it is `lighting::reflect(−d, n)`.
        #[test]
        fn glam_reflect_is_the_workspace_reflect_of_minus_d(
            (n, theta, psi) in configuration()
        ) {
            let d = incident(n, theta, psi);
            prop_assert!(d.reflect(n).abs_diff_eq(lighting::reflect(-d, n), EPS));
        }

        /// The reflection angle swept over a full turn of incidence
        /// directions: θr = θi for every one of them, measured as angles.
        #[test]
        fn the_reflection_angle_in_radians_equals_the_incidence_angle(
            theta in 0.0f32..=FRAC_PI_2, psi in 0.0f32..TAU
        ) {
            let n = Vec3::Z;
            let d = incident(n, theta, psi);
            let theta_r = reflect(d, n).angle_between(n);
            // angle_between uses acos, which loses accuracy near 0 and π.
            prop_assert!((theta_r - theta).abs() < 1e-3, "θr = {theta_r}, θi = {theta}");
            prop_assert!(theta_r <= PI / 2.0 + 1e-3);
        }
    }
}
