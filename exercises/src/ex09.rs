//! # Exercise 9: intersecting a ray with a triangle
//!
//! **The question** (习题 9). A ray is written as a line with a parameter,
//! `P(t) = O + t·D`. Give an algorithm that intersects it with the triangle
//! `V1 V2 V3`, in the two steps the chapter suggests: first find where the
//! ray meets the triangle's plane (the parameter `t` and the point), then
//! decide whether that point lies inside the triangle or on its boundary
//! (edges and vertices count as inside). Write it as [`ray_triangle`].
//!
//! **The answer, step by step.**
// ANSWER: ex09
//!
//! 1. *The triangle's plane.* Its normal is the cross product of two edges,
//!
//!    ```text
//!    N = (V2 − V1) × (V3 − V1)
//!    ```
//!
//!    and the plane is the set of points `X` with `(X − V1)·N = 0` (every
//!    vector within the plane is perpendicular to `N`). `N = 0` when the
//!    three vertices lie on a line: a degenerate triangle, which no ray hits.
//!
//! 2. *Where the ray meets the plane.* Substitute `X = O + t·D`:
//!
//!    ```text
//!    (O + t·D − V1)·N = 0   ⇔   t = (V1 − O)·N / (D·N)
//!    ```
//!
//!    If `D·N = 0` the ray runs parallel to the plane (in it or beside it)
//!    and there is no single hit point: a miss. If `t ≤ 0` the plane is
//!    behind the ray: a miss. Otherwise the hit point is `Q = O + t·D`.
//!
//! 3. *Is Q inside?* `Q` is inside the triangle when it lies on the inner
//!    side of each of the three edges. For the edge `V1 → V2`, the vector
//!    `(V2 − V1) × (Q − V1)` is perpendicular to the plane, and points
//!    along `N` when `Q` is to the left of the edge (seen from the side
//!    `N` points to, as `V3` is) and against `N` when it is to the right.
//!    So with
//!
//!    ```text
//!    e3 = ((V2 − V1) × (Q − V1))·N
//!    e1 = ((V3 − V2) × (Q − V2))·N
//!    e2 = ((V1 − V3) × (Q − V3))·N
//!    ```
//!
//!    `Q` is inside exactly when `e1 ≥ 0`, `e2 ≥ 0` and `e3 ≥ 0`; an
//!    `e = 0` puts `Q` on that edge's line, so edges and vertices count as
//!    inside. The test does not depend on the winding: reversing it flips
//!    `N` and every edge, and the signs cancel.
//!
//! 4. *A by-product: the barycentric coordinates.* `|(V2 − V1) × (Q − V1)|`
//!    is twice the area of the triangle `V1 V2 Q`, and `|N|` twice the
//!    whole area, so `e3/(N·N)` is the share of the area opposite `V3`: the
//!    barycentric weight `b3` of `V3` in `Q = b1·V1 + b2·V2 + b3·V3`, and
//!    likewise `b1 = e1/(N·N)`, `b2 = e2/(N·N)`. They sum to 1, and the
//!    inside test is `b1, b2, b3 ≥ 0`. A mesh uses them to interpolate
//!    normals and texture coordinates.
//!
//! **Where it fails.** `Q` is computed from a rounded `t`, so a point
//! exactly on an edge shared by two triangles can land a hair outside
//! *both*: a ray can slip through a closed mesh. `raytrace/tests/triangles.rs`
//! counts the leaks (292 of 2562 rays aimed from the centre of an icosphere
//! at its edges and vertices), and the crate's default, the watertight test
//! [`Triangle::intersect_watertight`], lets none through.
// ANSWER_END: ex09
//!
//! See also: [`raytrace::triangle`], [`Triangle::intersect_two_step`] (the
//! same two steps with a `Ray`).
//!
//! [`Triangle::intersect_watertight`]: raytrace::triangle::Triangle::intersect_watertight
//! [`Triangle::intersect_two_step`]: raytrace::triangle::Triangle::intersect_two_step

use glam::Vec3;

/// The nearest `t > 0` at which the ray `origin + t·dir` hits the triangle `v1 v2 v3`, by the chapter's two steps.
///
// ANSWER: ex09
/// `N = (v2 − v1) × (v3 − v1)`, `t = (v1 − O)·N / (D·N)`, `Q = O + t·D`,
/// inside if `((v2 − v1) × (Q − v1))·N`, `((v3 − v2) × (Q − v2))·N` and
/// `((v1 − v3) × (Q − v3))·N` are all ≥ 0.
// ANSWER_END: ex09
/// `None` for a ray parallel to the plane, a plane behind the ray, a point
/// outside, or a degenerate triangle.
///
/// - `origin` (O), `dir` (D): the ray; `dir` need not be unit length (`t`
///   is then measured in lengths of `dir`), but must not be zero;
/// - `v1, v2, v3`: the corners, in either winding (both faces are hit).
///
/// ```
/// use exercises::ex09::ray_triangle;
/// use glam::Vec3;
/// let (v1, v2, v3) = (Vec3::new(0.0, 0.0, -2.0), Vec3::new(1.0, 0.0, -2.0), Vec3::new(0.0, 1.0, -2.0));
/// // Straight down −z through the inside, 2 away.
/// assert_eq!(ray_triangle(Vec3::new(0.25, 0.25, 0.0), -Vec3::Z, v1, v2, v3), Some(2.0));
/// // Exactly through the vertex v2: counts as inside.
/// assert_eq!(ray_triangle(Vec3::new(1.0, 0.0, 0.0), -Vec3::Z, v1, v2, v3), Some(2.0));
/// // Beside it.
/// assert_eq!(ray_triangle(Vec3::new(0.75, 0.75, 0.0), -Vec3::Z, v1, v2, v3), None);
/// ```
#[doc(alias = "point in triangle")]
// ANCHOR: ray_triangle
pub fn ray_triangle(origin: Vec3, dir: Vec3, v1: Vec3, v2: Vec3, v3: Vec3) -> Option<f32> {
    // ANSWER: ex09
    // Step 1: the plane (X − v1)·N = 0.
    let n = (v2 - v1).cross(v3 - v1);
    let d_dot_n = dir.dot(n);
    if d_dot_n == 0.0 {
        return None; // parallel to the plane, or a degenerate triangle (N = 0)
    }
    let t = (v1 - origin).dot(n) / d_dot_n;
    if t <= 0.0 {
        return None; // the plane is behind the ray
    }
    let q = origin + t * dir;
    // Step 2: on the inner side of all three edges (0 = on the edge).
    let inside = (v2 - v1).cross(q - v1).dot(n) >= 0.0
        && (v3 - v2).cross(q - v2).dot(n) >= 0.0
        && (v1 - v3).cross(q - v3).dot(n) >= 0.0;
    inside.then_some(t)
    // ANSWER_END: ex09
}
// ANCHOR_END: ray_triangle

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use raytrace::Ray;
    use raytrace::triangle::Triangle;

    fn vec3(range: std::ops::Range<f32>) -> impl Strategy<Value = Vec3> {
        (range.clone(), range.clone(), range).prop_map(|(x, y, z)| Vec3::new(x, y, z))
    }

    /// A triangle whose area is not tiny compared with its size.
    fn triangle() -> impl Strategy<Value = [Vec3; 3]> {
        [vec3(-2.0..2.0), vec3(-2.0..2.0), vec3(-2.0..2.0)].prop_filter(
            "well shaped",
            |[a, b, c]| {
                let longest = (b - a).length().max((c - b).length()).max((a - c).length());
                (b - a).cross(c - a).length() > 0.2 * longest * longest
            },
        )
    }

    /// Points at barycentric (b1, b2, b3) of the triangle.
    fn at([v1, v2, v3]: [Vec3; 3], b1: f32, b2: f32) -> Vec3 {
        b1 * v1 + b2 * v2 + (1.0 - b1 - b2) * v3
    }

    #[test]
    fn a_ray_through_an_edge_midpoint_hits() {
        // Exactly representable numbers: Q = (0.5, 0.5, -1) on the edge v2 v3.
        let (v1, v2, v3) = (
            Vec3::new(0.0, 0.0, -1.0),
            Vec3::new(1.0, 0.0, -1.0),
            Vec3::new(0.0, 1.0, -1.0),
        );
        assert_eq!(
            ray_triangle(Vec3::new(0.5, 0.5, 3.0), -Vec3::Z, v1, v2, v3),
            Some(4.0)
        );
        assert_eq!(
            ray_triangle(Vec3::new(0.5, 0.0, 3.0), -Vec3::Z, v1, v2, v3),
            Some(4.0)
        );
        assert_eq!(
            ray_triangle(Vec3::new(0.0, 0.5, 3.0), -Vec3::Z, v1, v2, v3),
            Some(4.0)
        );
    }

    #[test]
    fn a_ray_parallel_to_the_plane_or_at_a_degenerate_triangle_misses() {
        let (v1, v2, v3) = (Vec3::ZERO, Vec3::X, Vec3::Y);
        assert_eq!(
            ray_triangle(Vec3::new(-1.0, 0.2, 0.0), Vec3::X, v1, v2, v3),
            None
        );
        assert_eq!(
            ray_triangle(Vec3::new(0.5, 0.0, 1.0), -Vec3::Z, v1, v2, 2.0 * v2),
            None
        );
    }

    #[test]
    fn a_triangle_behind_the_ray_is_missed() {
        let (v1, v2, v3) = (
            Vec3::new(0.0, 0.0, 1.0),
            Vec3::new(1.0, 0.0, 1.0),
            Vec3::new(0.0, 1.0, 1.0),
        );
        assert_eq!(
            ray_triangle(Vec3::new(0.2, 0.2, 0.0), -Vec3::Z, v1, v2, v3),
            None
        );
        assert_eq!(
            ray_triangle(Vec3::new(0.2, 0.2, 0.0), Vec3::Z, v1, v2, v3),
            Some(1.0)
        );
    }

    proptest! {
        #[test]
        fn a_ray_through_an_inner_point_hits_it_from_either_side(
            tri in triangle(), b1 in 0.02f32..0.96, share in 0.02f32..0.98, origin in vec3(-6.0..6.0),
        ) {
            let b2 = (1.0 - b1) * share;
            prop_assume!(1.0 - b1 - b2 > 0.01);
            let target = at(tri, b1, b2);
            let [v1, v2, v3] = tri;
            let n = (v2 - v1).cross(v3 - v1).normalize();
            // Not grazing: at least 10° from the plane.
            let dir = (target - origin).normalize();
            prop_assume!(dir.dot(n).abs() > 0.17 && (target - origin).length() > 0.5);
            let expected = (target - origin).length();
            let t = ray_triangle(origin, dir, v1, v2, v3).expect("through the inside");
            prop_assert!((t - expected).abs() < 1e-4 * (1.0 + expected));
            // The other winding: the same hit.
            prop_assert_eq!(ray_triangle(origin, dir, v1, v3, v2), Some(t));
        }

        #[test]
        fn a_ray_through_a_point_outside_misses(
            tri in triangle(), b1 in -0.5f32..-0.01, b2 in 0.0f32..1.0, origin in vec3(-6.0..6.0),
        ) {
            // b1 < 0: beyond the edge v2 v3.
            let target = at(tri, b1, b2);
            let [v1, v2, v3] = tri;
            let n = (v2 - v1).cross(v3 - v1).normalize();
            let dir = (target - origin).normalize();
            prop_assume!(dir.dot(n).abs() > 0.17 && (target - origin).length() > 0.5);
            prop_assert_eq!(ray_triangle(origin, dir, v1, v2, v3), None);
        }

        #[test]
        fn the_answer_agrees_with_the_crates_triangle_tests(
            tri in triangle(), origin in vec3(-6.0..6.0), towards in vec3(-2.5..2.5),
        ) {
            let [v1, v2, v3] = tri;
            let dir = (towards - origin).normalize();
            let (t64, b64) = reference(origin, dir, tri);
            // Away from the edges, grazing angles and t = 0, where rounding decides.
            let n = (v2 - v1).cross(v3 - v1).normalize();
            prop_assume!(b64.iter().all(|b| b.abs() > 1e-3) && dir.dot(n).abs() > 0.05 && t64.abs() > 1e-3);
            let should_hit = b64.iter().all(|&b| b > 0.0) && t64 > 0.0;
            let ours = ray_triangle(origin, dir, v1, v2, v3);
            let ray = Ray::new(origin, dir);
            let triangle = Triangle::new(v1, v2, v3);
            let theirs = [
                triangle.intersect_moller_trumbore(&ray, 0.0, f32::INFINITY),
                triangle.intersect_watertight(&ray, 0.0, f32::INFINITY),
            ];
            prop_assert_eq!(ours.is_some(), should_hit);
            for hit in theirs {
                prop_assert_eq!(hit.is_some(), should_hit);
                if let (Some(t), Some(hit)) = (ours, hit) {
                    prop_assert!((t - hit.t).abs() < 1e-4 * (1.0 + t));
                }
            }
        }
    }

    /// The line's `t` and barycentric `(b1, b2, b3)` in `f64` (Cramer's rule).
    fn reference(origin: Vec3, dir: Vec3, [v1, v2, v3]: [Vec3; 3]) -> (f64, [f64; 3]) {
        let (o, d) = (origin.as_dvec3(), dir.as_dvec3());
        let (v1, v2, v3) = (v1.as_dvec3(), v2.as_dvec3(), v3.as_dvec3());
        let (e1, e2) = (v2 - v1, v3 - v1);
        let p = d.cross(e2);
        let det = e1.dot(p);
        let s = o - v1;
        let q = s.cross(e1);
        let (b2, b3) = (s.dot(p) / det, d.dot(q) / det);
        (e2.dot(q) / det, [1.0 - b2 - b3, b2, b3])
    }
}
