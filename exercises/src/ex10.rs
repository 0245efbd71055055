//! # Exercise 10: intersecting a ray with a sphere, the geometric method
//!
//! **The question** (习题 10, Fig. 5.54). A ray leaves the point `P` in the
//! unit direction `D`; a sphere has centre `O` and radius `r`. In the figure
//! `E` is the foot of the perpendicular from `O` onto the ray, `a = |PE|`,
//! and `P_i` is where the ray meets the sphere, if it does. With
//! `d_sqr = r² − (|PO|² − a²)`, (1) prove that the ray misses the sphere when
//! `d_sqr < 0`, and (2) find the intersection point `P_i` when `d_sqr ≥ 0`.
//! This is the geometric way, without solving the quadratic directly; write
//! it as [`ray_sphere`]. (Below, `Q` is the figure's `E`.)
//!
//! **The answer, step by step.**
// ANSWER: ex10
//!
//! 1. *Project the centre onto the ray.* With `PO = O − P`, the distance
//!    along the ray to the foot `Q` of the perpendicular from `O` is
//!
//!    ```text
//!    a = PO·D,   Q = P + a·D
//!    ```
//!
//!    (`D` is unit length, so `PO·D` is the length of `PO`'s projection on
//!    the ray, negative if the centre lies behind `P`).
//!
//! 2. *The distance from the centre to the ray, by Pythagoras.* The
//!    triangle `P Q O` has a right angle at `Q` (`OQ ⟂ D` by the choice of
//!    `a`: `(Q − O)·D = a − PO·D = 0`), so
//!
//!    ```text
//!    |OQ|² = |PO|² − a²
//!    ```
//!
//! 3. *Every point of the line, by Pythagoras again.* A point of the ray's
//!    line is `X(t) = P + t·D = Q + (t − a)·D`, and `X − Q` is along `D`,
//!    perpendicular to `Q − O`, so
//!
//!    ```text
//!    |X(t) − O|² = |OQ|² + (t − a)²
//!    ```
//!
//! 4. *Proof (1): `d_sqr < 0` means no intersection.* Define
//!
//!    ```text
//!    d_sqr = r² − (|PO|² − a²) = r² − |OQ|²
//!    ```
//!
//!    If `d_sqr < 0` then `|OQ| > r`, and by step 3 every point of the line
//!    has `|X(t) − O|² ≥ |OQ|² > r²`: the whole line, not only the ray,
//!    passes outside the sphere. So the test rejects a miss before any
//!    square root is taken. (`d_sqr = 0`: the line touches the sphere at `Q`.)
//!
//! 5. *Proof (2): the intersection points.* `X(t)` is on the sphere when
//!    `|X(t) − O|² = r²`, i.e. by step 3 `(t − a)² = r² − |OQ|² = d_sqr`:
//!
//!    ```text
//!    t = a ∓ √d_sqr,   P_i = P + t·D
//!    ```
//!
//!    `√d_sqr` is half the chord the line cuts from the sphere; the two
//!    points lie symmetrically about `Q`.
//!
//! 6. *The nearest one in front of the ray.* The nearer root `t = a − √d_sqr`
//!    is the answer if it is positive (the origin is outside the sphere,
//!    which lies ahead). If it is not but `a + √d_sqr > 0`, the origin is
//!    inside the sphere (`|PO| < r`), and the ray leaves it through the far
//!    side at `t = a + √d_sqr`: the case of a ray refracted into a glass
//!    sphere. If both are ≤ 0, the sphere is behind the ray: no hit.
//!
//! **Numerics.** `|PO|² − a²` subtracts two large, nearly equal numbers for
//! a sphere that is small or far away compared with its distance, and `f32`
//! then loses the hit or most digits of `t`: for a unit sphere 10⁴ away the
//! error in `t` is a whole radius. The crate's default,
//! [`raytrace::sphere::Sphere::roots`], computes `|OQ|²` from the vector
//! `PO − a·D` instead and the nearer root by a formula without cancellation
//! (`raytrace/tests/shapes.rs` measures both). This answer keeps the
//! chapter's form, as [`Sphere::roots_geometric`] does.
// ANSWER_END: ex10
//!
//! See also: [`raytrace::sphere`], [`Sphere::intersect_geometric`].
//!
//! [`Sphere::roots_geometric`]: raytrace::sphere::Sphere::roots_geometric
//! [`Sphere::intersect_geometric`]: raytrace::sphere::Sphere::intersect_geometric

use glam::Vec3;

/// The nearest point `P_i = P + t·D`, `t > 0`, where the ray meets the sphere, by the chapter's geometric method.
///
// ANSWER: ex10
/// `a = PO·D`, `d_sqr = r² − (|PO|² − a²)`; `None` if `d_sqr < 0`;
/// `t = a − √d_sqr`, or `a + √d_sqr` from inside the sphere; `None` if
/// neither is positive (the sphere is behind the ray).
// ANSWER_END: ex10
/// `None` when the ray misses; from inside the sphere, the far side.
///
/// - `origin` (P): where the ray starts;
/// - `dir` (D): its direction, unit length (checked with `debug_assert!`);
/// - `center` (O), `radius` (r > 0): the sphere.
///
/// ```
/// use exercises::ex10::ray_sphere;
/// use glam::Vec3;
/// // Straight at a unit sphere 5 away: it meets the near side, 4 away.
/// let p = ray_sphere(Vec3::ZERO, -Vec3::Z, Vec3::new(0.0, 0.0, -5.0), 1.0);
/// assert_eq!(p, Some(Vec3::new(0.0, 0.0, -4.0)));
/// // From the centre: the far side.
/// assert_eq!(ray_sphere(Vec3::ZERO, Vec3::X, Vec3::ZERO, 2.0), Some(Vec3::new(2.0, 0.0, 0.0)));
/// ```
#[doc(alias = "geometric method")]
// ANCHOR: ray_sphere
pub fn ray_sphere(origin: Vec3, dir: Vec3, center: Vec3, radius: f32) -> Option<Vec3> {
    // ANSWER: ex10
    debug_assert!(dir.is_normalized(), "dir must be unit length");
    let po = center - origin;
    let a = po.dot(dir);
    let d_sqr = radius * radius - (po.dot(po) - a * a);
    if d_sqr < 0.0 {
        return None; // the line passes farther than r from the centre
    }
    let half_chord = d_sqr.sqrt();
    let t = if a - half_chord > 0.0 {
        a - half_chord // the near side
    } else if a + half_chord > 0.0 {
        a + half_chord // from inside: the far side
    } else {
        return None; // behind the ray
    };
    Some(origin + t * dir)
    // ANSWER_END: ex10
}
// ANCHOR_END: ray_sphere

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use raytrace::sphere::Sphere;
    use raytrace::{Intersect, Ray};

    fn vec3(range: std::ops::Range<f32>) -> impl Strategy<Value = Vec3> {
        (range.clone(), range.clone(), range).prop_map(|(x, y, z)| Vec3::new(x, y, z))
    }

    fn unit() -> impl Strategy<Value = Vec3> {
        vec3(-1.0..1.0)
            .prop_filter("not too short", |v| v.length() > 0.1)
            .prop_map(Vec3::normalize)
    }

    #[test]
    fn a_sphere_behind_the_ray_is_missed() {
        assert_eq!(
            ray_sphere(Vec3::ZERO, Vec3::Z, Vec3::new(0.0, 0.0, -5.0), 1.0),
            None
        );
    }

    #[test]
    fn a_tangent_ray_touches_the_sphere_at_the_foot_of_the_perpendicular() {
        let p = ray_sphere(
            Vec3::new(1.0, 0.0, 0.0),
            -Vec3::Z,
            Vec3::new(0.0, 0.0, -5.0),
            1.0,
        );
        assert_eq!(p, Some(Vec3::new(1.0, 0.0, -5.0)));
    }

    proptest! {
        #[test]
        fn a_ray_aimed_at_the_centre_hits_at_the_distance_minus_the_radius(
            origin in vec3(-10.0..10.0), center in vec3(-10.0..10.0), radius in 0.1f32..3.0,
        ) {
            let distance = (center - origin).length();
            prop_assume!(distance > radius + 0.01);
            let dir = (center - origin) / distance;
            let p = ray_sphere(origin, dir, center, radius).expect("aimed at the centre");
            prop_assert!((p - (center - radius * dir)).length() < 1e-4 * (1.0 + distance));
        }

        #[test]
        fn a_ray_passing_farther_than_r_from_the_centre_misses(
            origin in vec3(-10.0..10.0), dir in unit(), center in vec3(-10.0..10.0), radius in 0.1f32..3.0,
        ) {
            let po = center - origin;
            let distance_to_line = (po - po.dot(dir) * dir).length();
            prop_assume!(distance_to_line > radius * 1.001 + 1e-4);
            prop_assert_eq!(ray_sphere(origin, dir, center, radius), None);
        }

        #[test]
        fn the_point_lies_on_the_sphere_and_ahead_of_the_ray(
            origin in vec3(-10.0..10.0), dir in unit(), center in vec3(-10.0..10.0), radius in 0.1f32..3.0,
        ) {
            if let Some(p) = ray_sphere(origin, dir, center, radius) {
                // f32 keeps |PO|² (up to 1200 here) to about 10⁻⁴: that much of
                // d_sqr is rounding, so the half chord is accurate where d_sqr is not tiny.
                let po = center - origin;
                let d_sqr = radius * radius - (po - po.dot(dir) * dir).length_squared();
                if d_sqr > 0.01 {
                    prop_assert!(((p - center).length() - radius).abs() < 2e-3);
                }
                prop_assert!((p - origin).dot(dir) > 0.0);
            }
        }

        #[test]
        fn from_inside_the_ray_hits_the_far_side(
            inside in vec3(-0.5..0.5), dir in unit(), center in vec3(-10.0..10.0), radius in 1.0f32..3.0,
        ) {
            let origin = center + inside;
            let p = ray_sphere(origin, dir, center, radius).expect("from inside, always a hit");
            // The far side: the outward normal points along the ray.
            prop_assert!((p - center).dot(dir) > 0.0);
            prop_assert!(((p - center).length() - radius).abs() < 1e-4 * (1.0 + center.length()));
        }

        #[test]
        fn the_answer_agrees_with_the_crates_sphere(
            origin in vec3(-10.0..10.0), dir in unit(), center in vec3(-10.0..10.0), radius in 0.1f32..3.0,
        ) {
            let ours = ray_sphere(origin, dir, center, radius);
            let sphere = Sphere::new(center, radius);
            let theirs = sphere.intersect(&Ray::new(origin, dir), 0.0, f32::INFINITY);
            // Away from tangency and from an origin on the surface, where rounding decides.
            let po = center - origin;
            let margin = (radius * radius - (po - po.dot(dir) * dir).length_squared()).abs();
            prop_assume!(margin > 1e-2 && (po.length() - radius).abs() > 1e-2);
            match (ours, theirs) {
                (Some(p), Some(hit)) => prop_assert!((p - hit.point).length() < 1e-3),
                (None, None) => {}
                (ours, theirs) => prop_assert!(false, "{ours:?} vs {theirs:?}"),
            }
        }
    }
}
