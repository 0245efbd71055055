//! # Exercise 4: scan-line interpolation depends on orientation
//!
//! **The question** (习题 4). Gouraud shading interpolates the intensities at
//! the vertices of a polygon along the scan lines (Fig. 5.13b): a scan line
//! `y_s` crosses two edges, and the intensity is first interpolated down each
//! edge to the crossings `x_a`, `x_b`, then along the span between them,
//!
//! ```text
//! I_a = I_1 + (I_2 − I_1)·(y_s − y_1)/(y_2 − y_1),    x_a = x_1 + (x_2 − x_1)·(y_s − y_1)/(y_2 − y_1)
//! I_p = I_a + (I_b − I_a)·(x_p − x_a)/(x_b − x_a)
//! ```
//!
//! (`I_b`, `x_b` likewise on the other edge). Derive these steps, and the
//! formula they give together for a point `(x_p, y_s)` inside the polygon,
//! and show that it is bilinear. Then show what follows: for a polygon with
//! more than three vertices the result depends on how the polygon is turned
//! on the screen (the same polygon, turned, is shaded differently at the same
//! point), and for a triangle it does not. [`square_at_centre`] and
//! [`triangle_at_centroid`] are the two measurements, with
//! [`shading::polygon`]'s interpolation.
//!
//! **The answer.**
// ANSWER: ex04
//! **The steps.** On the edge from vertex 1 to vertex 2 the scan line's
//! crossing is a fraction `t = (y_s − y_1)/(y_2 − y_1)` of the way down, and
//! an intensity that changes linearly along the edge is `I_1 + t·(I_2 − I_1)`
//! there, which is `I_a`; `x_a` is the same fraction of the way from `x_1`
//! to `x_2`. Likewise `I_b`, `x_b` on the other edge (from vertex 1 to 3, or
//! whichever edge the scan line crosses on that side). Along the span the
//! intensity changes linearly again, and `x_p` is a fraction
//! `(x_p − x_a)/(x_b − x_a)` of the way from `x_a` to `x_b`: that is `I_p`.
//!
//! Substituting, `I_p` is linear in `x_p` on a scan line and, for a fixed
//! pair of edges, a *bilinear* function of `(x_p, y_s)`: the product
//! `(x_p − x_a(y_s))/(x_b(y_s) − x_a(y_s))` times `I_b(y_s) − I_a(y_s)`
//! mixes x and y. This is [`shading::polygon::scan_line_interpolate`].
//!
//! **Why a triangle is safe.** There is exactly one function `a + b·x + c·y`
//! through three values at three points (not on a line): the barycentric
//! interpolation `I = λ_1·I_1 + λ_2·I_2 + λ_3·I_3`. Both edge steps and the
//! span step are linear, and on a triangle `I_a` and `I_b` lie on that plane,
//! so `I_p` does too, whatever the orientation: the scan-line and the
//! barycentric value agree ([`triangle_at_centroid`]).
//!
//! **Why a quadrilateral is not.** Four values at four points are in general
//! not on a plane, so something other than a plane must be chosen, and the
//! scan-line method chooses it by *which edges the scan line crosses*: the
//! two edges left and right of the point. Turn the polygon on the screen and
//! a point is reached through other edges, from other vertices.
//!
//! **Measured.** A square of side 40 centred at `(50, 50)`, with intensity 1
//! at one corner and 0 at the other three, turned by `θ` about its centre;
//! [`square_at_centre`] interpolates at the centre, which is the same point
//! of the square at every angle:
//!
//! | θ | 0° | 15° | 30° | 45° | 60° | 75° | 90° | 105° | 120° | 135° | 180° |
//! |---|---|---|---|---|---|---|---|---|---|---|---|
//! | `I` at the centre | 0.250 | 0.183 | 0.106 | 0.000 | 0.106 | 0.183 | 0.250 | 0.317 | 0.394 | 0.500 | 0.250 |
//!
//! At 0° and 90° the scan line through the centre crosses two opposite sides,
//! each half-way, and `I = (0.5 + 0)/2 = 0.25` (the bilinear patch's value).
//! At 45° it runs through two corners (the lit one at the top), both 0, and
//! `I = 0`; at 135° the lit corner is one of the two on the scan line and
//! `I = (1 + 0)/2 = 0.5`. So a square that spins on the screen flickers at its
//! centre between 0 and 0.5. The same triangle, turned
//! ([`triangle_at_centroid`], intensities 1, 0, 0), gives `1/3` at its
//! centroid at every angle, and equals the barycentric value to within
//! `1e-6` (the tests check 0° to 345° in steps of 15°).
//!
//! **Remedy.** Split polygons into triangles before shading (the rasterizer
//! of [`shading::raster`] only draws triangles), or interpolate with a
//! rotation-invariant scheme (mean value coordinates) for n-gons.
// ANSWER_END: ex04
//!
//! See also: [`shading::raster`], whose `Interpolation::ScreenLinear` is the
//! same interpolation on triangles.

use glam::Vec2;
use shading::polygon::{barycentric, scan_line_interpolate};

/// The points `points` turned by `angle_degrees` about `centre`, on the screen.
///
/// The screen's y points down, so a positive angle turns clockwise as seen.
pub fn rotate_about(points: &[Vec2], centre: Vec2, angle_degrees: f32) -> Vec<Vec2> {
    let rotation = Vec2::from_angle(angle_degrees.to_radians());
    points
        .iter()
        .map(|&p| centre + rotation.rotate(p - centre))
        .collect()
}

/// The centre of the square of [`square_at_centre`].
pub const CENTRE: Vec2 = Vec2::new(50.0, 50.0);

/// The scan-line interpolated intensity at the centre of a square turned by `angle_degrees`.
///
/// The square has side 40 and is centred at [`CENTRE`]; its corners,
/// unturned, are `(30, 30)` (intensity 1), `(70, 30)`, `(70, 70)`, `(30, 70)`
/// (intensity 0).
pub fn square_at_centre(angle_degrees: f32) -> f32 {
    // ANSWER: ex04
    let square = [
        Vec2::new(30.0, 30.0),
        Vec2::new(70.0, 30.0),
        Vec2::new(70.0, 70.0),
        Vec2::new(30.0, 70.0),
    ];
    let turned = rotate_about(&square, CENTRE, angle_degrees);
    scan_line_interpolate(&turned, &[1.0, 0.0, 0.0, 0.0], CENTRE).expect("the centre is inside")
    // ANSWER_END: ex04
}

/// The intensity at the centroid of a triangle, by scan-line and by barycentric interpolation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleValues {
    /// [`scan_line_interpolate`]: down the edges, then along the span.
    pub scan_line: f32,
    /// `λ_1·I_1 + λ_2·I_2 + λ_3·I_3` with the barycentric coordinates of the point.
    pub barycentric: f32,
}

/// Both interpolations at the centroid of a triangle turned by `angle_degrees` about its centroid.
///
/// The triangle, unturned, is `(30, 70)` (intensity 1), `(80, 60)`, `(45, 20)`
/// (intensity 0): no edge horizontal, all three different lengths.
pub fn triangle_at_centroid(angle_degrees: f32) -> TriangleValues {
    // ANSWER: ex04
    let triangle = [
        Vec2::new(30.0, 70.0),
        Vec2::new(80.0, 60.0),
        Vec2::new(45.0, 20.0),
    ];
    let values = [1.0f32, 0.0, 0.0];
    let centroid = (triangle[0] + triangle[1] + triangle[2]) / 3.0;
    let turned = rotate_about(&triangle, centroid, angle_degrees);
    let l = barycentric([turned[0], turned[1], turned[2]], centroid).expect("not degenerate");
    TriangleValues {
        scan_line: scan_line_interpolate(&turned, &values, centroid)
            .expect("the centroid is inside"),
        barycentric: l.dot(glam::Vec3::from(values)),
    }
    // ANSWER_END: ex04
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_square_unturned_has_the_bilinear_value_a_quarter_at_its_centre() {
        assert!((square_at_centre(0.0) - 0.25).abs() < 1e-6);
        assert!((square_at_centre(90.0) - 0.25).abs() < 1e-5);
    }

    #[test]
    fn the_same_square_turned_is_shaded_differently_at_the_same_point() {
        // Through two unlit corners at 45°, through the lit one at 135°.
        assert!(square_at_centre(45.0).abs() < 1e-5);
        assert!((square_at_centre(135.0) - 0.5).abs() < 1e-5);
        let angles = [0, 15, 30, 45, 60, 75, 90, 105, 120, 135, 180];
        let expected = [
            0.250, 0.183, 0.106, 0.000, 0.106, 0.183, 0.250, 0.317, 0.394, 0.500, 0.250,
        ];
        for (angle, want) in angles.into_iter().zip(expected) {
            let got = square_at_centre(angle as f32);
            assert!((got - want).abs() < 1e-3, "{angle}°: {got} vs {want}");
        }
    }

    #[test]
    fn on_a_triangle_scan_line_interpolation_is_barycentric_and_does_not_depend_on_the_angle() {
        for step in 0..24 {
            let angle = 15.0 * step as f32;
            let v = triangle_at_centroid(angle);
            assert!(
                (v.scan_line - v.barycentric).abs() < 1e-6,
                "{angle}°: {v:?}"
            );
            assert!((v.scan_line - 1.0 / 3.0).abs() < 1e-6, "{angle}°: {v:?}");
        }
    }
}
