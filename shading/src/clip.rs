//! Clipping against the near plane, in clip space.
//!
//! A triangle that reaches behind the eye cannot be projected: its vertices
//! there have `w ≤ 0`, and dividing by `w` flips them to the wrong side of
//! the screen. So the part in front of the near plane is cut out *before*
//! the perspective divide, in clip space, where the near plane is the linear
//! condition `d = z + w ≥ 0` (OpenGL's convention, NDC `z ≥ −1`). Along an
//! edge from a vertex inside (`d_in ≥ 0`) to one outside (`d_out < 0`), `d`
//! changes linearly, so it crosses zero at `t = d_in/(d_in − d_out)`, and
//! the new vertex is `P = P_in + (P_out − P_in)·t` with its varyings
//! interpolated by the same `t` (linear in clip space is correct: clip space
//! is before the divide).
//!
//! A triangle keeps 3, 2, 1 or 0 of its vertices, so it becomes one
//! triangle, two (a quadrilateral split along a diagonal), one, or nothing
//! ([`clip_near`]). The vertex order, and so the facing, is kept.
//!
//! The other five planes need no clipping here: the rasterizer only visits
//! pixels inside the image (a guard band as large as the screen coordinates
//! allow), and depth beyond the far plane is > 1, which the depth test
//! against a buffer cleared to 1 rejects.

use crate::varying::Varying;
use glam::Vec4;

/// A vertex after the vertex stage: its clip-space position and the values to interpolate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVertex<V> {
    /// Homogeneous clip coordinates `(x, y, z, w)`, e.g. `view_projection · (p, 1)`.
    pub position: Vec4,
    /// The vertex's attributes (normal, colour, texture coordinates...).
    pub varying: V,
}

/// The signed distance-like value `d = z + w` of a clip-space position to the near plane: inside when `d ≥ 0`.
///
/// ```
/// use shading::clip::near_distance;
/// use glam::Vec4;
/// assert_eq!(near_distance(Vec4::new(0.0, 0.0, -1.0, 1.0)), 0.0); // on the plane
/// ```
pub fn near_distance(position: Vec4) -> f32 {
    position.z + position.w
}

/// What is left of a triangle after near clipping: zero, one or two triangles.
#[derive(Clone, Copy, Debug)]
pub struct Clipped<V> {
    triangles: [[ClipVertex<V>; 3]; 2],
    count: usize,
}

impl<V> Clipped<V> {
    /// The triangles in front of the near plane (0, 1 or 2), each in the original vertex order.
    pub fn triangles(&self) -> &[[ClipVertex<V>; 3]] {
        &self.triangles[..self.count]
    }
}

/// The point where the edge from `inside` to `outside` crosses the near plane.
///
/// Always called in the order (inside, outside), so the two triangles that
/// share an edge compute the same new vertex, bit for bit, and the fill rule
/// still fills their shared edge exactly once.
fn crossing<V: Varying>(inside: ClipVertex<V>, outside: ClipVertex<V>) -> ClipVertex<V> {
    let d_in = near_distance(inside.position);
    let d_out = near_distance(outside.position);
    let t = d_in / (d_in - d_out);
    ClipVertex {
        position: inside.position + (outside.position - inside.position) * t,
        varying: inside.varying.lerp_to(outside.varying, t),
    }
}

/// Clips a triangle against the near plane `z + w ≥ 0`: 0, 1 or 2 triangles.
///
/// With `k` vertices inside: `k = 3` keeps the triangle, `k = 0` drops it.
/// Otherwise name the vertices `(a, b, c)` in their order, starting from the
/// odd one out, and `ab` the crossing on edge `ab`: `k = 1` (only `a` inside)
/// keeps the corner `(a, ab, ac)`; `k = 2` (only `a` outside) keeps the
/// quadrilateral `(b, c, ca, ab)` as the triangles `(b, c, ca)` and
/// `(b, ca, ab)`. The
/// vertex order (and so the front or back facing) is kept. A vertex exactly
/// on the plane counts as inside.
///
/// ```
/// use shading::clip::{clip_near, ClipVertex};
/// use glam::Vec4;
/// let v = |z: f32, value: f32| ClipVertex { position: Vec4::new(0.0, 0.0, z, 1.0), varying: value };
/// // One vertex behind the near plane (z = −1 is on it): two triangles remain.
/// let clipped = clip_near([v(0.0, 0.0), v(0.5, 1.0), v(-3.0, 2.0)]);
/// assert_eq!(clipped.triangles().len(), 2);
/// // The edge from z = 0 to z = −3 is cut at z = −1, a third of the way: value 2/3.
/// assert!((clipped.triangles()[1][2].varying - 2.0 / 3.0).abs() < 1e-6);
/// ```
pub fn clip_near<V: Varying>(triangle: [ClipVertex<V>; 3]) -> Clipped<V> {
    let inside = triangle.map(|v| near_distance(v.position) >= 0.0);
    let none = Clipped {
        triangles: [triangle; 2],
        count: 0,
    };
    match inside {
        [true, true, true] => Clipped { count: 1, ..none },
        [false, false, false] => none,
        _ => {
            // Rotate so that the odd one out is first, keeping the order.
            let lonely = if inside[0] == inside[1] {
                2
            } else if inside[0] == inside[2] {
                1
            } else {
                0
            };
            let a = triangle[lonely];
            let b = triangle[(lonely + 1) % 3];
            let c = triangle[(lonely + 2) % 3];
            if inside[lonely] {
                // One inside: the corner at a.
                let one = [a, crossing(a, b), crossing(a, c)];
                Clipped {
                    triangles: [one, one],
                    count: 1,
                }
            } else {
                // Two inside (b and c): the quadrilateral (b, c, ca, ab).
                let ab = crossing(b, a);
                let ca = crossing(c, a);
                Clipped {
                    triangles: [[b, c, ca], [b, ca, ab]],
                    count: 2,
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec2;
    use proptest::prelude::*;

    fn signed_area(t: &[ClipVertex<f32>; 3]) -> f32 {
        let p = t.map(|v| Vec2::new(v.position.x, v.position.y) / v.position.w);
        (p[1] - p[0]).perp_dot(p[2] - p[0])
    }

    #[test]
    fn a_triangle_wholly_behind_the_near_plane_is_removed() {
        let v = |x: f32| ClipVertex {
            position: Vec4::new(x, 0.0, -2.0, 1.0),
            varying: 0.0f32,
        };
        assert!(clip_near([v(0.0), v(1.0), v(2.0)]).triangles().is_empty());
    }

    proptest! {
        #[test]
        fn clipped_triangles_lie_in_front_of_the_near_plane_and_keep_their_facing(
            c in prop::array::uniform3((-2.0f32..2.0, -2.0f32..2.0, -3.0f32..3.0)),
        ) {
            // A flat triangle in clip space with w = 1, so facing is defined before and after.
            let t = c.map(|(x, y, z)| ClipVertex { position: Vec4::new(x, y, z, 1.0), varying: z });
            let area = signed_area(&t);
            for out in clip_near(t).triangles() {
                for v in out {
                    prop_assert!(near_distance(v.position) >= -1e-5);
                    // The varying (here z itself) is interpolated with the position.
                    prop_assert!((v.varying - v.position.z).abs() < 1e-4);
                }
                let a = signed_area(out);
                prop_assert!(a * area >= 0.0, "facing flipped: {area} -> {a}");
            }
        }
    }
}
