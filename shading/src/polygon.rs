//! The chapter's scan-line interpolation over a polygon, and barycentric interpolation over a triangle.
//!
//! Gouraud's method interpolates the vertex intensities of a polygon in two
//! steps (Fig. 5.13b): down the two edges that the scan
//! line `y_s` crosses, then along the scan line between the two crossings:
//!
//! ```text
//! I_a = I_1 + (I_2 − I_1)·(y_s − y_1)/(y_2 − y_1)     (edge from vertex 1 to 2)
//! I_b = I_1 + (I_3 − I_1)·(y_s − y_1)/(y_3 − y_1)     (edge from vertex 1 to 3)
//! I_p = I_a + (I_b − I_a)·(x_p − x_a)/(x_b − x_a)
//! ```
//!
//! [`scan_line_interpolate`] does exactly that for any polygon, in screen
//! space. On a triangle it is the same as [`barycentric`] interpolation (both
//! are *the* linear function through three values); on a polygon with more
//! vertices it depends on which edges the scan line happens to cross, so it
//! changes when the polygon is turned on the screen (exercise 4). The
//! rasterizer ([`crate::raster`]) only draws triangles, where this problem
//! does not arise.

use crate::varying::Varying;
use glam::{Vec2, Vec3};

/// The chapter's scan-line (bilinear) interpolation of vertex values at `point` (Fig. 5.13b).
///
/// - `polygon`: the screen positions of the vertices, in order around the
///   polygon (either direction), any number ≥ 3;
/// - `values`: the value at each vertex (`values.len() == polygon.len()`);
/// - `point`: where to interpolate, e.g. a pixel centre.
///
/// The scan line `y_s = point.y` crosses the edges from vertex `k` to `k+1`
/// with `y_k ≤ y_s < y_{k+1}` (or the other way up); at each crossing
/// `I = I_k + (I_{k+1} − I_k)·(y_s − y_k)/(y_{k+1} − y_k)`. Sorted by x, the
/// crossings pair up into spans (two crossings for a convex polygon); in the
/// span `x_a ≤ x_p ≤ x_b` that holds the point,
/// `I_p = I_a + (I_b − I_a)·(x_p − x_a)/(x_b − x_a)`.
///
/// `None` if the point is outside the polygon or the lengths differ.
///
/// ```
/// use shading::polygon::scan_line_interpolate;
/// use glam::Vec2;
/// // A square with 1 at its top-left corner and 0 at the others.
/// let square = [Vec2::new(0.0, 0.0), Vec2::new(2.0, 0.0), Vec2::new(2.0, 2.0), Vec2::new(0.0, 2.0)];
/// let i = scan_line_interpolate(&square, &[1.0f32, 0.0, 0.0, 0.0], Vec2::new(1.0, 1.0));
/// // Half-way down the left edge I_a = 0.5, the right edge I_b = 0; half-way across: 0.25.
/// assert_eq!(i, Some(0.25));
/// ```
#[doc(alias = "bilinear interpolation")]
#[doc(alias = "Gouraud")]
pub fn scan_line_interpolate<V: Varying>(polygon: &[Vec2], values: &[V], point: Vec2) -> Option<V> {
    if polygon.len() < 3 || polygon.len() != values.len() {
        return None;
    }
    let y_s = point.y;
    let mut crossings: Vec<(f32, V)> = Vec::new();
    for k in 0..polygon.len() {
        let next = (k + 1) % polygon.len();
        // Walk each edge from its upper end (smaller y), as the rasterizer does.
        let (one, two) = if polygon[k].y <= polygon[next].y {
            (k, next)
        } else {
            (next, k)
        };
        let (p1, p2) = (polygon[one], polygon[two]);
        if p1.y <= y_s && y_s < p2.y {
            let t = (y_s - p1.y) / (p2.y - p1.y);
            crossings.push((
                p1.x + (p2.x - p1.x) * t,
                values[one].lerp_to(values[two], t),
            ));
        }
    }
    crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
    crossings.chunks_exact(2).find_map(|span| {
        let ((x_a, i_a), (x_b, i_b)) = (span[0], span[1]);
        if x_a <= point.x && point.x <= x_b {
            let t = if x_b > x_a {
                (point.x - x_a) / (x_b - x_a)
            } else {
                0.0
            };
            Some(i_a.lerp_to(i_b, t))
        } else {
            None
        }
    })
}

/// The barycentric coordinates `(λ_0, λ_1, λ_2)` of `point` in a triangle: `point = Σ λ_i·p_i`, `Σ λ_i = 1`.
///
/// `λ_0 = area(point, p_1, p_2)/area(p_0, p_1, p_2)` and likewise for the
/// others, with signed areas, so a point outside has a negative coordinate.
/// `None` for a degenerate (zero-area) triangle.
///
/// ```
/// use shading::polygon::barycentric;
/// use glam::{Vec2, Vec3};
/// let t = [Vec2::ZERO, Vec2::new(3.0, 0.0), Vec2::new(0.0, 3.0)];
/// let l = barycentric(t, Vec2::new(1.0, 1.0)).unwrap(); // the centroid
/// assert!((l - Vec3::splat(1.0 / 3.0)).abs().max_element() < 1e-6);
/// assert_eq!(barycentric(t, Vec2::new(3.0, 0.0)), Some(Vec3::new(0.0, 1.0, 0.0)));
/// ```
pub fn barycentric(triangle: [Vec2; 3], point: Vec2) -> Option<Vec3> {
    let [p0, p1, p2] = triangle;
    let area = (p1 - p0).perp_dot(p2 - p0);
    if area == 0.0 || !area.is_finite() {
        return None;
    }
    let l1 = (point - p0).perp_dot(p2 - p0) / area;
    let l2 = (p1 - p0).perp_dot(point - p0) / area;
    Some(Vec3::new(1.0 - l1 - l2, l1, l2))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn a_point_outside_the_polygon_has_no_value() {
        let t = [Vec2::ZERO, Vec2::X, Vec2::Y];
        assert_eq!(
            scan_line_interpolate(&t, &[1.0f32, 2.0, 3.0], Vec2::new(2.0, 0.5)),
            None
        );
    }

    proptest! {
        #[test]
        fn on_a_triangle_scan_line_interpolation_equals_barycentric_interpolation(
            p in prop::array::uniform3((-10.0f32..10.0, -10.0f32..10.0)),
            values in prop::array::uniform3(-1.0f32..1.0),
            w in prop::array::uniform3(0.05f32..1.0),
        ) {
            let t = p.map(|(x, y)| Vec2::new(x, y));
            prop_assume!((t[1] - t[0]).perp_dot(t[2] - t[0]).abs() > 1.0);
            let sum = w[0] + w[1] + w[2];
            let point = (t[0] * w[0] + t[1] * w[1] + t[2] * w[2]) / sum;
            let l = barycentric(t, point).unwrap();
            let exact = l.dot(Vec3::from(values));
            let i = scan_line_interpolate(&t, &values, point).unwrap();
            prop_assert!((i - exact).abs() < 1e-3, "{i} vs {exact}");
        }
    }
}
