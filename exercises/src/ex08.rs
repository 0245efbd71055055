//! # Exercise 8: Snell's law and the refraction direction
//!
//! **The question** (习题 8, Fig. 5.53). A ray travels in the unit direction
//! `d` through a medium of refractive index η1 and reaches the surface of a
//! medium of index η2; the unit normal there is `n`, on the side the ray comes
//! from. Snell's law relates the angles the two rays make with the normal.
//! Given `d`, `n`, η1 and η2, find the direction `t` of the refracted ray
//! from it, and say when there is no refracted ray at all; then write
//! [`refract`] and [`critical_angle`].
//!
//! **The answer, step by step.**
// ANSWER: ex08
//!
//! 1. *Snell's law.* The angle of incidence θ1 (between `−d` and `n`) and the
//!    angle of refraction θ2 (between `t` and `−n`) satisfy
//!
//!    ```text
//!    η1 sin θ1 = η2 sin θ2
//!    ```
//!
//!    and the refracted ray stays in the plane of incidence, the plane of
//!    `d` and `n`.
//!
//! 2. *Split the incident direction* as in Exercise 7. With
//!    `cos θ1 = −d·n` (≥ 0, because the ray comes towards the surface):
//!
//!    ```text
//!    d = d_t + d_n,   d_n = (d·n) n = −cos θ1 n,   d_t = d + cos θ1 n,
//!    |d_t| = sin θ1
//!    ```
//!
//! 3. *The tangential part scales by r = η1/η2.* The transmitted ray's
//!    tangential part points the same way as `d_t` (plane of incidence) and
//!    has length `sin θ2 = (η1/η2) sin θ1 = r |d_t|` (Snell), so
//!
//!    ```text
//!    t_t = r d_t = r (d + cos θ1 n)
//!    ```
//!
//! 4. *The normal part follows from unit length.* The ray goes on through
//!    the surface, so its normal part points along `−n`, with length
//!    `cos θ2`; and `|t| = 1` fixes it:
//!
//!    ```text
//!    cos² θ2 = 1 − sin² θ2 = 1 − r² (1 − cos² θ1)
//!    t_n = −cos θ2 n
//!    ```
//!
//! 5. *Hence*
//!
//!    ```text
//!    t = r d + (r cos θ1 − cos θ2) n,
//!    cos θ1 = −d·n,   cos θ2 = sqrt(1 − r² (1 − cos² θ1))
//!    ```
//!
//!    which is what [`refract`] computes. It is unit length by construction:
//!    `|t|² = |t_t|² + |t_n|² = sin² θ2 + cos² θ2 = 1`.
//!
//! 6. *Total internal reflection.* If `1 − r² (1 − cos² θ1) < 0`, Snell's law
//!    asks for `sin θ2 > 1`: there is no refracted ray, and all the light is
//!    reflected (Exercise 7). That needs `r > 1`, i.e. a ray leaving a denser
//!    medium (η1 > η2), and an angle of incidence beyond the *critical angle*
//!
//!    ```text
//!    sin θc = η2 / η1,   θc = asin(η2 / η1)
//!    ```
//!
//!    (about 41.8° from glass, η = 1.5, into air). [`refract`] then returns
//!    `None`, never a zero or made-up vector; [`critical_angle`] gives θc.
//!
//! Special cases that follow and that the tests check: at normal incidence
//! (θ1 = 0) the ray passes straight through; between equal indices (r = 1)
//! it passes straight through at every angle; at grazing incidence from air
//! into glass (θ1 = 90°) it bends to θ2 = asin(1/1.5), the critical angle of
//! the way back; and a refracted ray sent back along `−t`, with the normal
//! `−n` and the indices swapped, comes out along `−d` (light paths are
//! reversible).
//!
//! **Numerics.** Near grazing incidence (`cos θ1 ≈ 0`) and for `r ≈ 1`,
//! `1 − r² (1 − cos² θ1)` is the difference of two numbers close to 1, and
//! `f32` loses most of its digits there: between equal indices at 89.98° the
//! textbook form gives a direction off by about 2·10⁻⁵ instead of passing the
//! ray straight through. [`refract`] evaluates the same quantity as
//! `(1 − r)(1 + r) + r² cos² θ1`, where `1 − r` is exact whenever
//! 1/2 ≤ r ≤ 2 (Sterbenz's lemma) and nothing large cancels. Close to the
//! critical angle no rewriting helps: there the answer itself changes fast
//! with θ1 (the problem is ill-conditioned), and whether an `f32` angle lands
//! just below or just above θc is decided by rounding.
//!
//! glam's [`Vec3::refract`] computes the same formula with `eta = η1/η2`, but
//! returns the zero vector on total internal reflection; this exercise, like
//! [`lighting::refract`], returns an `Option` instead (STYLE.md P5).
// ANSWER_END: ex08
//!
//! ## Activity
//!
//! - By hand: a ray enters water (η = 1.33) from air at θ1 = 30°. What is
//!   θ2? Check it with [`refract`].
//! - Find the critical angle of diamond (η ≈ 2.42) into air, and explain why
//!   a cut diamond sparkles.
//! - Remove the `None` branch and take the square root of the negative
//!   number: which test fails, and what does the "direction" look like?
//! - Give the normal on the wrong side (`n·d > 0`) in a debug build: the
//!   `debug_assert!` stops you. Unlike reflection, refraction cares which
//!   side the normal is on. Why?
//!
//! ## See also
//!
//! - [`lighting::optics`] and [`lighting::refract`], the section crate's
//!   refraction, with the same signature and conventions (the tests below
//!   check that the two agree).
//! - [`lighting::whitted`], Whitted's model, Eq. (5.14), where the
//!   transmitted ray carries the `kt` term.
//! - [Exercise 7](crate::ex07), the reflection direction, which takes over
//!   where [`refract`] returns `None`.

use glam::Vec3;

/// How far past grazing (`d·n > 0`) the incident direction may be and still
/// count as arriving from the normal's side.
///
/// A ray built at exactly 90° can come out with `d·n` a few ulps above zero,
/// so the side check allows this much (a cosine, about 0.006° past grazing);
/// beyond it the normal is on the wrong side and the caller has a bug.
pub const GRAZING_TOLERANCE: f32 = 1e-4;

/// The direction of a refracted ray, from Snell's law
/// `η1 sin θ1 = η2 sin θ2`, or `None` on total internal reflection.
// ANSWER: ex08
///
/// ```text
/// t = r d + (r cos θ1 − cos θ2) n,   r = η1/η2,
/// cos θ1 = −d·n,   cos θ2 = sqrt(1 − r² (1 − cos² θ1))
/// ```
// ANSWER_END: ex08
///
/// Legend: `d` = `incident`, the unit direction in which the ray travels
/// (towards the surface); `n` = `normal`, the unit surface normal on the side
/// the ray comes from (`d·n ≤ 0`); `eta1` (η1), the refractive index of the
/// medium the ray travels in; `eta2` (η2), that of the medium on the other
/// side; θ1 the angle of incidence (between `−d` and `n`), θ2 the angle of
/// refraction (between `t` and `−n`); `t`, the returned unit direction, on
/// the far side of the surface (`t·n ≤ 0`).
///
/// Returns `None` exactly on total internal reflection: when η1 > η2 and θ1
/// is beyond the [`critical_angle`].
///
/// # Preconditions
///
/// `incident` and `normal` must be unit length, `incident·normal` must not
/// exceed [`GRAZING_TOLERANCE`], and both indices must be positive and
/// finite (all checked with `debug_assert!`).
///
/// # Example
///
/// A ray from air into glass with sin θ1 = 0.75 leaves with
/// sin θ2 = 0.75 / 1.5 = 0.5 (Snell):
///
/// ```
/// use exercises::ex08::refract;
/// use glam::Vec3;
/// let (s1, c1) = (0.75f32, (1.0f32 - 0.75 * 0.75).sqrt());
/// let d = Vec3::new(s1, -c1, 0.0);
/// let t = refract(d, Vec3::Y, 1.0, 1.5).unwrap();
/// assert!((t.x - 0.5).abs() < 1e-6); // sin θ2, along the surface
/// assert!(t.y < 0.0); // it went through
/// // From glass into air at the same angle there is no refracted ray:
/// assert_eq!(refract(d, Vec3::Y, 1.5, 1.0), None);
/// ```
#[doc(alias = "Snell")]
#[doc(alias = "transmission direction")]
#[must_use]
pub fn refract(incident: Vec3, normal: Vec3, eta1: f32, eta2: f32) -> Option<Vec3> {
    // ANSWER: ex08
    debug_assert!(
        incident.is_normalized(),
        "incident must be unit length: {incident}"
    );
    debug_assert!(
        normal.is_normalized(),
        "normal must be unit length: {normal}"
    );
    debug_assert!(
        incident.dot(normal) <= GRAZING_TOLERANCE,
        "normal must be on the side the ray comes from: d·n = {}",
        incident.dot(normal)
    );
    debug_assert!(
        eta1 > 0.0 && eta1.is_finite() && eta2 > 0.0 && eta2.is_finite(),
        "refractive indices must be positive: η1 = {eta1}, η2 = {eta2}"
    );
    let d = incident;
    let n = normal;
    let r = eta1 / eta2;
    // Clamped so that a grazing ray a few ulps past 90° counts as grazing.
    let cos_theta1 = (-d.dot(n)).clamp(0.0, 1.0);
    // Snell: sin θ2 = r sin θ1, so cos² θ2 = 1 − r² (1 − cos² θ1), written
    // as (1 − r)(1 + r) + r² cos² θ1 so that it does not cancel near grazing
    // (see "Numerics" in the module doc).
    let cos2_theta2 = (1.0 - r) * (1.0 + r) + r * r * cos_theta1 * cos_theta1;
    if cos2_theta2 < 0.0 {
        return None; // total internal reflection: sin θ2 would exceed 1
    }
    let cos_theta2 = cos2_theta2.sqrt();
    Some(r * d + (r * cos_theta1 - cos_theta2) * n)
    // ANSWER_END: ex08
}

/// The critical angle θc in radians, beyond which a ray going
/// from index η1 into index η2 is totally internally reflected; `None` when
/// there is none (η1 ≤ η2: a ray entering an equal or denser medium is
/// always refracted).
///
/// Legend: `eta1` (η1), the index of the medium the ray travels in; `eta2`
/// (η2), the index on the other side of the surface. Both must be positive.
///
/// # Example
///
/// ```
/// use exercises::ex08::critical_angle;
/// // From glass (1.5) into air (1.0): about 41.8°.
/// let theta_c = critical_angle(1.5, 1.0).unwrap();
/// assert!((theta_c.to_degrees() - 41.81).abs() < 0.01);
/// assert_eq!(critical_angle(1.0, 1.5), None);
/// ```
#[must_use]
pub fn critical_angle(eta1: f32, eta2: f32) -> Option<f32> {
    // ANSWER: ex08
    debug_assert!(
        eta1 > 0.0 && eta2 > 0.0,
        "refractive indices must be positive: η1 = {eta1}, η2 = {eta2}"
    );
    (eta1 > eta2).then(|| (eta2 / eta1).asin())
    // ANSWER_END: ex08
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use proptest::prelude::*;
    use std::f32::consts::{FRAC_PI_2, TAU};

    /// Tolerance for comparing unit vectors, sines and cosines in `f32`.
    const EPS: f32 = 1e-5;
    /// Angles this close to the critical angle are left out of the
    /// "`None` exactly beyond θc" property, where `f32` rounding decides.
    const NEAR_CRITICAL: f32 = 1e-3;
    /// How far short of 90° the reversibility test keeps its angle of
    /// incidence (radians, about 1.1°): the way back is then at least about
    /// 10⁻⁴ rad below its critical angle, far more than `f32` rounding.
    const GRAZING_MARGIN: f32 = 0.02;
    /// Air and (crown) glass.
    const AIR: f32 = 1.0;
    const GLASS: f32 = 1.5;

    fn unit(z: f32, phi: f32) -> Vec3 {
        let s = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(s * phi.cos(), s * phi.sin(), z).normalize()
    }

    /// The incident direction at the angle of incidence `theta` to the
    /// normal `n`, turned by `psi` about it; `d·n = −cos θ ≤ 0`.
    fn incident(n: Vec3, theta: f32, psi: f32) -> Vec3 {
        let (t, b) = n.any_orthonormal_pair();
        let tangent = psi.cos() * t + psi.sin() * b;
        (theta.sin() * tangent - theta.cos() * n).normalize()
    }

    /// sin of the angle between a unit direction and the normal line.
    fn sin_to_normal(v: Vec3, n: Vec3) -> f32 {
        v.cross(n).length()
    }

    /// Normal, angle of incidence in [0, π/2], azimuth.
    fn configuration() -> impl Strategy<Value = (Vec3, f32, f32)> {
        (-1.0f32..=1.0, 0.0f32..TAU, 0.0f32..=FRAC_PI_2, 0.0f32..TAU)
            .prop_map(|(z, phi, theta, psi)| (unit(z, phi), theta, psi))
    }

    /// Refractive indices of everyday materials, from air to diamond.
    fn index() -> impl Strategy<Value = f32> {
        1.0f32..=2.5
    }

    #[test]
    fn the_critical_angle_from_glass_into_air_is_about_41_8_degrees() {
        let theta_c = critical_angle(GLASS, AIR).unwrap();
        assert_abs_diff_eq!(theta_c, (1.0f32 / 1.5).asin(), epsilon = 1e-7);
        assert_abs_diff_eq!(theta_c.to_degrees(), 41.81, epsilon = 0.01);
    }

    #[test]
    fn there_is_no_critical_angle_into_an_equal_or_denser_medium() {
        assert_eq!(critical_angle(AIR, GLASS), None);
        assert_eq!(critical_angle(GLASS, GLASS), None);
    }

    #[test]
    fn refract_returns_none_just_beyond_the_critical_angle_and_some_just_below() {
        let theta_c = critical_angle(GLASS, AIR).unwrap();
        let n = Vec3::Y;
        let below = incident(n, theta_c - NEAR_CRITICAL, 0.0);
        let above = incident(n, theta_c + NEAR_CRITICAL, 0.0);
        let t = refract(below, n, GLASS, AIR).expect("refracted below θc");
        // Just below θc the refracted ray almost grazes the surface.
        assert!(t.dot(-n) < 0.06, "cos θ2 = {}", t.dot(-n));
        assert_eq!(refract(above, n, GLASS, AIR), None);
    }

    #[test]
    fn normal_incidence_passes_straight_through() {
        let n = Vec3::new(1.0, 2.0, 2.0) / 3.0;
        for (eta1, eta2) in [(AIR, GLASS), (GLASS, AIR), (1.33, 2.42)] {
            let t = refract(-n, n, eta1, eta2).unwrap();
            assert!(t.abs_diff_eq(-n, EPS), "η {eta1}→{eta2}: t = {t}");
        }
    }

    #[test]
    fn grazing_incidence_from_air_into_glass_bends_to_the_critical_angle() {
        let n = Vec3::Y;
        let t = refract(Vec3::X, n, AIR, GLASS).unwrap();
        let theta2 = t.angle_between(-n);
        assert_abs_diff_eq!(theta2, critical_angle(GLASS, AIR).unwrap(), epsilon = 1e-5);
    }

    #[test]
    fn a_ray_from_air_into_water_at_30_degrees_refracts_to_about_22_degrees() {
        let n = Vec3::Y;
        let d = incident(n, 30f32.to_radians(), 0.0);
        let t = refract(d, n, AIR, 1.33).unwrap();
        // sin θ2 = 0.5 / 1.33 = 0.3759..., θ2 = 22.08°
        assert_abs_diff_eq!(t.angle_between(-n).to_degrees(), 22.08, epsilon = 0.01);
    }

    proptest! {
        #[test]
        fn refract_obeys_snells_law(
            (n, theta, psi) in configuration(), eta1 in index(), eta2 in index()
        ) {
            let d = incident(n, theta, psi);
            if let Some(t) = refract(d, n, eta1, eta2) {
                let lhs = eta1 * sin_to_normal(d, n);
                let rhs = eta2 * sin_to_normal(t, n);
                prop_assert!((lhs - rhs).abs() < 1e-4, "η1 sin θ1 = {lhs}, η2 sin θ2 = {rhs}");
            }
        }

        #[test]
        fn the_refracted_ray_stays_in_the_plane_of_incidence(
            (n, theta, psi) in configuration(), eta1 in index(), eta2 in index()
        ) {
            let d = incident(n, theta, psi);
            if let Some(t) = refract(d, n, eta1, eta2) {
                prop_assert!(d.cross(n).dot(t).abs() < EPS);
                // ... and on the same side of the normal as it came from:
                // its tangential part points along d's.
                let (d_t, t_t) = (d - d.dot(n) * n, t - t.dot(n) * n);
                prop_assert!(d_t.dot(t_t) >= -EPS);
            }
        }

        #[test]
        fn the_refracted_ray_is_unit_length(
            (n, theta, psi) in configuration(), eta1 in index(), eta2 in index()
        ) {
            let d = incident(n, theta, psi);
            if let Some(t) = refract(d, n, eta1, eta2) {
                prop_assert!((t.length() - 1.0).abs() < EPS, "|t| = {}", t.length());
            }
        }

        #[test]
        fn the_refracted_ray_goes_through_the_surface(
            (n, theta, psi) in configuration(), eta1 in index(), eta2 in index()
        ) {
            let d = incident(n, theta, psi);
            if let Some(t) = refract(d, n, eta1, eta2) {
                prop_assert!(t.dot(n) <= EPS, "t·n = {}", t.dot(n));
            }
        }

        #[test]
        fn refract_returns_none_exactly_beyond_the_critical_angle(
            (n, theta, psi) in configuration(), eta1 in index(), eta2 in index()
        ) {
            let d = incident(n, theta, psi);
            let t = refract(d, n, eta1, eta2);
            match critical_angle(eta1, eta2) {
                None => prop_assert!(t.is_some(), "no TIR when η1 ≤ η2"),
                Some(theta_c) => {
                    prop_assume!((theta - theta_c).abs() > NEAR_CRITICAL);
                    prop_assert_eq!(t.is_none(), theta > theta_c);
                }
            }
        }

        #[test]
        fn entering_a_denser_medium_bends_the_ray_towards_the_normal(
            (n, theta, psi) in configuration(), eta1 in index(), denser_by in 0.01f32..=1.0
        ) {
            let eta2 = eta1 + denser_by;
            let d = incident(n, theta, psi);
            let t = refract(d, n, eta1, eta2).unwrap();
            prop_assert!(sin_to_normal(t, n) <= sin_to_normal(d, n) + EPS);
        }

        #[test]
        fn equal_indices_pass_the_ray_straight_through(
            (n, theta, psi) in configuration(), eta in index()
        ) {
            let d = incident(n, theta, psi);
            let t = refract(d, n, eta, eta).unwrap();
            prop_assert!(t.abs_diff_eq(d, EPS));
        }

        /// The law: if `t = refract(d, n, η1, η2)` then
        /// `refract(−t, −n, η2, η1) == Some(−d)`. The reversed ray travels
        /// along `−t` in the second medium, where the normal on its side is
        /// `−n`; it comes out along the incident ray, reversed.
        ///
        /// The angle of incidence stops `GRAZING_MARGIN` short of 90°: a
        /// grazing ray refracts to exactly the critical angle of the way
        /// back, where rounding decides between `Some` and `None`.
        #[test]
        fn refraction_is_reversible(
            (n, _, psi) in configuration(),
            theta in 0.0f32..=FRAC_PI_2 - GRAZING_MARGIN,
            eta1 in index(),
            eta2 in index()
        ) {
            let d = incident(n, theta, psi);
            if let Some(t) = refract(d, n, eta1, eta2) {
                let back = refract(-t, -n, eta2, eta1);
                prop_assert!(back.is_some(), "the way back is never beyond θc");
                let back = back.unwrap();
                // The way back starts close to its critical angle, where
                // cos θ is small and ill-conditioned: a wider tolerance.
                prop_assert!(back.abs_diff_eq(-d, 1e-4), "back = {back}, −d = {}", -d);
            }
        }

        #[test]
        fn refract_agrees_with_glam_except_that_glam_returns_zero_on_tir(
            (n, theta, psi) in configuration(), eta1 in index(), eta2 in index()
        ) {
            let d = incident(n, theta, psi);
            if let Some(theta_c) = critical_angle(eta1, eta2) {
                prop_assume!((theta - theta_c).abs() > NEAR_CRITICAL);
            }
            let glam_t = d.refract(n, eta1 / eta2);
            match refract(d, n, eta1, eta2) {
                Some(t) => prop_assert!(t.abs_diff_eq(glam_t, EPS)),
                None => prop_assert_eq!(glam_t, Vec3::ZERO),
            }
        }
    }

    /// `lighting::refract` has the same signature and conventions; the two
    /// must agree, `None` for `None`, on a sweep of angles and of index
    /// pairs (denser to lighter, lighter to denser, equal), skipping the
    /// angles within `NEAR_CRITICAL` of θc where rounding decides.
    #[test]
    fn refract_agrees_with_the_lighting_crate_on_a_sweep() {
        let pairs = [
            (AIR, GLASS),
            (GLASS, AIR),
            (AIR, 1.33),
            (1.33, AIR),
            (2.42, AIR),
            (1.33, GLASS),
            (GLASS, GLASS),
        ];
        let normals = [Vec3::Y, Vec3::NEG_Z, Vec3::new(1.0, -2.0, 2.0) / 3.0];
        const STEPS: u32 = 90;
        for (eta1, eta2) in pairs {
            let theta_c = critical_angle(eta1, eta2);
            for n in normals {
                for i in 0..=STEPS {
                    let theta = FRAC_PI_2 * i as f32 / STEPS as f32;
                    if theta_c.is_some_and(|c| (theta - c).abs() <= NEAR_CRITICAL) {
                        continue;
                    }
                    let d = incident(n, theta, 0.7 * i as f32);
                    let ours = refract(d, n, eta1, eta2);
                    let theirs = lighting::refract(d, n, eta1, eta2);
                    match (ours, theirs) {
                        (Some(a), Some(b)) => assert!(
                            a.abs_diff_eq(b, EPS),
                            "η {eta1}→{eta2}, θ {theta}: ours {a}, lighting {b}"
                        ),
                        (None, None) => {}
                        _ => {
                            panic!("η {eta1}→{eta2}, θ {theta}: ours {ours:?}, lighting {theirs:?}")
                        }
                    }
                }
            }
        }
    }
}
