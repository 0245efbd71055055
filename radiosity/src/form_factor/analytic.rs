//! Closed-form form factors: the reference values every estimator is checked against.
//!
//! Each formula comes from the radiative heat transfer literature (Howell's
//! catalog of configuration factors, numbered C-11, C-14, C-41 there;
//! Siegel and Howell, *Thermal Radiation Heat Transfer*) as collected in
//! `shared/bench/radiosity.md`, and is evaluated in `f64`. None of them knows
//! about occluders: they give the form factor of two surfaces that see each
//! other freely (the inside of an empty box, two patches in empty space).
//!
//! - [`parallel_rectangles`]: identical, parallel, directly opposed rectangles (C-11);
//! - [`perpendicular_rectangles`]: two rectangles at 90° with a common edge (C-14);
//! - [`point_to_disk`]: a differential element to a parallel coaxial disk;
//! - [`point_to_polygon`]: a differential element to any polygon (Lambert's
//!   formula), clipped at the element's horizon;
//! - [`coaxial_disks`]: two parallel coaxial disks (C-41);
//! - [`rectangles`]: any two axis-aligned rectangles in parallel or
//!   perpendicular planes, by superposition (the `Phi` and `G` functions of
//!   C-9b/C-13); this gives the exact matrix of the empty cube.

use crate::patch::Patch;
use glam::DVec3;
use std::f64::consts::PI;

/// F_12 between identical, parallel, directly opposed rectangles `a × b` at distance `c` (Howell C-11).
///
/// With `X = a/c`, `Y = b/c`:
///
/// ```text
/// F12 = 2/(π X Y) · { ln[ ((1+X²)(1+Y²)/(1+X²+Y²))^½ ]
///                     + X (1+Y²)^½ atan(X/(1+Y²)^½) + Y (1+X²)^½ atan(Y/(1+X²)^½)
///                     − X atan X − Y atan Y }
/// ```
///
/// `a`, `b`, `c` > 0 in any one unit. The two opposite faces of a cube
/// (`a = b = c`) exchange 0.19982.
///
/// ```
/// use radiosity::form_factor::analytic::parallel_rectangles;
/// assert!((parallel_rectangles(1.0, 1.0, 1.0) - 0.199825).abs() < 1e-6);
/// ```
#[doc(alias = "C-11")]
pub fn parallel_rectangles(a: f64, b: f64, c: f64) -> f64 {
    debug_assert!(a > 0.0 && b > 0.0 && c > 0.0, "need positive sizes");
    let (x, y) = (a / c, b / c);
    let (x2, y2) = (x * x, y * y);
    let log = 0.5 * ((1.0 + x2) * (1.0 + y2) / (1.0 + x2 + y2)).ln();
    let sy = (1.0 + y2).sqrt();
    let sx = (1.0 + x2).sqrt();
    2.0 / (PI * x * y)
        * (log + x * sy * (x / sy).atan() + y * sx * (y / sx).atan() - x * x.atan() - y * y.atan())
}

/// F_12 from the rectangle `A1 = w × l` to `A2 = h × l`, at 90° with the common edge `l` (Howell C-14).
///
/// With `W = w/l`, `H = h/l`:
///
/// ```text
/// F12 = 1/(π W) · { W atan(1/W) + H atan(1/H) − (H²+W²)^½ atan((H²+W²)^−½)
///       + ¼ ln( [(1+W²)(1+H²)/(1+W²+H²)]
///               · [W²(1+W²+H²)/((1+W²)(W²+H²))]^(W²)
///               · [H²(1+H²+W²)/((1+H²)(H²+W²))]^(H²) ) }
/// ```
///
/// `w`, `h`, `l` > 0. Two adjacent faces of a cube exchange 0.20004; the
/// logarithm is summed term by term so that large `W`, `H` do not overflow.
///
/// ```
/// use radiosity::form_factor::analytic::perpendicular_rectangles;
/// assert!((perpendicular_rectangles(1.0, 1.0, 1.0) - 0.200044).abs() < 1e-6);
/// ```
#[doc(alias = "C-14")]
pub fn perpendicular_rectangles(w: f64, h: f64, l: f64) -> f64 {
    debug_assert!(w > 0.0 && h > 0.0 && l > 0.0, "need positive sizes");
    let (w, h) = (w / l, h / l);
    let (w2, h2) = (w * w, h * h);
    let s = (w2 + h2).sqrt();
    let log = ((1.0 + w2) * (1.0 + h2) / (1.0 + w2 + h2)).ln()
        + w2 * (w2 * (1.0 + w2 + h2) / ((1.0 + w2) * (w2 + h2))).ln()
        + h2 * (h2 * (1.0 + h2 + w2) / ((1.0 + h2) * (h2 + w2))).ln();
    1.0 / (PI * w)
        * (w * (1.0 / w).atan() + h * (1.0 / h).atan() - s * (1.0 / s).atan() + log / 4.0)
}

/// F from a differential element to a parallel coaxial disk of radius `r` at distance `h`.
///
/// `F = r²/(r² + h²)`: the disk fills the cone of half-angle θ with
/// `sin²θ = r²/(r²+h²)`, and a cone's projected solid angle is `π sin²θ`.
///
/// ```
/// use radiosity::form_factor::analytic::point_to_disk;
/// assert_eq!(point_to_disk(1.0, 1.0), 0.5);
/// ```
pub fn point_to_disk(r: f64, h: f64) -> f64 {
    r * r / (r * r + h * h)
}

/// F_12 between parallel coaxial disks, from the emitter of radius `r1` to the one of radius `r2`, at distance `h` (Howell C-41).
///
/// With `R1 = r1/h`, `R2 = r2/h`, `X = 1 + (1 + R2²)/R1²`:
/// `F12 = ½ [X − (X² − 4 (R2/R1)²)^½]`.
///
/// ```
/// use radiosity::form_factor::analytic::coaxial_disks;
/// // R1 = R2 = 1: X = 3, F = (3 − √5)/2.
/// assert!((coaxial_disks(1.0, 1.0, 1.0) - (3.0 - 5f64.sqrt()) / 2.0).abs() < 1e-15);
/// ```
#[doc(alias = "C-41")]
pub fn coaxial_disks(r1: f64, r2: f64, h: f64) -> f64 {
    let (big_r1, big_r2) = (r1 / h, r2 / h);
    let x = 1.0 + (1.0 + big_r2 * big_r2) / (big_r1 * big_r1);
    let ratio = big_r2 / big_r1;
    0.5 * (x - (x * x - 4.0 * ratio * ratio).sqrt())
}

/// F from a differential element to the rectangle `a × b` parallel to it, with one corner straight above the element at height `c`.
///
/// With `A = a/c`, `B = b/c` (Howell B-3):
/// `F = 1/(2π) [ A/(1+A²)^½ atan(B/(1+A²)^½) + B/(1+B²)^½ atan(A/(1+B²)^½) ]`.
/// Four of them make a point below the centre of a rectangle.
///
/// ```
/// use radiosity::form_factor::analytic::point_to_rectangle_corner;
/// // An infinite quadrant above the element sees a quarter of the hemisphere.
/// assert!((point_to_rectangle_corner(1e9, 1e9, 1.0) - 0.25).abs() < 1e-8);
/// ```
#[doc(alias = "B-3")]
pub fn point_to_rectangle_corner(a: f64, b: f64, c: f64) -> f64 {
    let (a, b) = (a / c, b / c);
    let (sa, sb) = ((1.0 + a * a).sqrt(), (1.0 + b * b).sqrt());
    (a / sa * (b / sa).atan() + b / sb * (a / sb).atan()) / (2.0 * PI)
}

/// Clips a planar polygon to the half-space `normal · (x − point) ≥ 0` (one Sutherland–Hodgman pass).
pub fn clip_to_horizon(point: DVec3, normal: DVec3, vertices: &[DVec3]) -> Vec<DVec3> {
    let mut out = Vec::with_capacity(vertices.len() + 1);
    let n = vertices.len();
    for i in 0..n {
        let (a, b) = (vertices[i], vertices[(i + 1) % n]);
        let (da, db) = (normal.dot(a - point), normal.dot(b - point));
        if da >= 0.0 {
            out.push(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            out.push(a + (b - a) * (da / (da - db)));
        }
    }
    out
}

/// Lambert's sum `(1/2π) |Σ_i Θ_i (n · g_i)|` *without* clipping at the horizon: wrong for a polygon that reaches below it.
///
/// Kept to show the failure: the part below the tangent plane counts with a
/// negative cosine and cancels some of the part above (see [`point_to_polygon`]).
pub fn point_to_polygon_unclipped(point: DVec3, normal: DVec3, vertices: &[DVec3]) -> f64 {
    let n = vertices.len();
    let mut sum = 0.0;
    for i in 0..n {
        let (r0, r1) = (vertices[i] - point, vertices[(i + 1) % n] - point);
        let cross = r0.cross(r1);
        let length = cross.length();
        if length > 0.0 {
            let theta = length.atan2(r0.dot(r1));
            sum += theta * normal.dot(cross / length);
        }
    }
    sum.abs() / (2.0 * PI)
}

/// F from a differential element at `point` with unit `normal` to a planar polygon (Lambert's formula), clipped at the horizon.
///
/// ```text
/// F = (1/2π) |Σ_i Θ_i (n · g_i)|,   R_i = v_i − p,
/// Θ_i = atan2(|R_i × R_{i+1}|, R_i · R_{i+1}),   g_i = (R_i × R_{i+1}) / |R_i × R_{i+1}|
/// ```
///
/// Exact for any simple polygon (convex or not) that nothing occludes, but
/// only for the part above the element's tangent plane: the polygon is
/// first clipped to `n · (x − p) ≥ 0` ([`clip_to_horizon`]); unclipped, a
/// polygon straddling the horizon comes out about 9 % low
/// ([`point_to_polygon_unclipped`]). Either winding gives the same value.
///
/// ```
/// use radiosity::form_factor::analytic::point_to_polygon;
/// use glam::DVec3;
/// // A spherical octant seen from its apex: the flat triangle spans the same solid angle.
/// let f = point_to_polygon(DVec3::ZERO, DVec3::Z, &[DVec3::X, DVec3::Y, DVec3::Z]);
/// assert!((f - 0.25).abs() < 1e-15);
/// ```
#[doc(alias = "Lambert")]
#[doc(alias = "contour integral")]
pub fn point_to_polygon(point: DVec3, normal: DVec3, vertices: &[DVec3]) -> f64 {
    debug_assert!(
        (normal.length() - 1.0).abs() < 1e-9,
        "normal must be unit length"
    );
    let clipped = clip_to_horizon(point, normal, vertices);
    if clipped.len() < 3 {
        return 0.0;
    }
    point_to_polygon_unclipped(point, normal, &clipped)
}

/// A rectangle whose sides run along the coordinate axes: the input of [`rectangles`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisRectangle {
    /// The axis (0 = x, 1 = y, 2 = z) the normal points along.
    pub axis: usize,
    /// `+1` if the normal points along `+axis`, `−1` along `−axis`.
    pub sign: f64,
    /// The smallest corner (its `axis` coordinate is the rectangle's plane).
    pub min: DVec3,
    /// The largest corner (same `axis` coordinate as `min`).
    pub max: DVec3,
}

/// Relative tolerance for "this patch is an axis-aligned rectangle".
const AXIS_TOLERANCE: f64 = 1e-9;

impl AxisRectangle {
    /// The rectangle a patch is, if it is an axis-aligned rectangle (four corners, normal along an axis, filling its bounding box).
    ///
    /// ```
    /// use radiosity::{form_factor::analytic::AxisRectangle, patch::Patch};
    /// use glam::DVec3;
    /// let floor = Patch::new(vec![DVec3::ZERO, DVec3::Y, DVec3::new(1.0, 1.0, 0.0), DVec3::X], DVec3::ZERO, DVec3::ZERO);
    /// let r = AxisRectangle::from_patch(&floor).unwrap();
    /// assert_eq!((r.axis, r.sign), (2, -1.0)); // corners clockwise seen from +z: faces down
    /// ```
    pub fn from_patch(patch: &Patch) -> Option<AxisRectangle> {
        if patch.vertices.len() != 4 {
            return None;
        }
        let normal = patch.normal();
        let axis = (0..3).find(|&k| (normal[k].abs() - 1.0).abs() < AXIS_TOLERANCE)?;
        let min = patch
            .vertices
            .iter()
            .fold(DVec3::splat(f64::INFINITY), |m, &v| m.min(v));
        let max = patch
            .vertices
            .iter()
            .fold(DVec3::splat(f64::NEG_INFINITY), |m, &v| m.max(v));
        let size = max - min;
        let (p, q) = ((axis + 1) % 3, (axis + 2) % 3);
        let box_area = size[p] * size[q];
        let flat = size[axis] <= AXIS_TOLERANCE * box_area.sqrt();
        let full = (patch.area() - box_area).abs() <= AXIS_TOLERANCE * box_area;
        (flat && full).then_some(AxisRectangle {
            axis,
            sign: normal[axis].signum(),
            min,
            max,
        })
    }

    /// The area.
    pub fn area(&self) -> f64 {
        let size = self.max - self.min;
        size[(self.axis + 1) % 3] * size[(self.axis + 2) % 3]
    }

    /// The coordinate of its plane along its `axis`.
    pub fn plane(&self) -> f64 {
        self.min[self.axis]
    }
}

/// `Phi(u, v)`: the double antiderivative of `c²/(π (u²+v²+c²)²)` in `u` and `v`, for parallel planes at distance `c`.
///
/// `Phi(u,v) = 1/(2π) [u s_v atan(u/s_v) + v s_u atan(v/s_u) − (c²/2) ln(u²+v²+c²)]`,
/// `s_v = (v²+c²)^½`, `s_u = (u²+c²)^½`.
fn phi(u: f64, v: f64, c: f64) -> f64 {
    let (s_u, s_v) = ((u * u + c * c).sqrt(), (v * v + c * c).sqrt());
    (u * s_v * (u / s_v).atan() + v * s_u * (v / s_u).atan()
        - c * c / 2.0 * (u * u + v * v + c * c).ln())
        / (2.0 * PI)
}

/// `G(q, v) = v q^½ atan(v/q^½) − (q − v²) ln(q + v²)/4`, with its limits `G(0, v) = v² ln(v²)/4`, `G(0, 0) = 0`.
fn g(q: f64, v: f64) -> f64 {
    if q <= 0.0 {
        return if v == 0.0 {
            0.0
        } else {
            v * v * (v * v).ln() / 4.0
        };
    }
    let s = q.sqrt();
    v * s * (v / s).atan() - (q - v * v) * (q + v * v).ln() / 4.0
}

/// `Σ_{i,j,k,l ∈ {0,1}} (−1)^(i+j+k+l) f(i, j, k, l)`: the superposition over the corners of two rectangles.
fn alternating_sum(f: impl Fn(usize, usize, usize, usize) -> f64) -> f64 {
    let mut sum = 0.0;
    for index in 0..16usize {
        let (i, j, k, l) = (
            index & 1,
            (index >> 1) & 1,
            (index >> 2) & 1,
            (index >> 3) & 1,
        );
        let sign = if index.count_ones() % 2 == 0 {
            1.0
        } else {
            -1.0
        };
        sum += sign * f(i, j, k, l);
    }
    sum
}

/// F_12 between two axis-aligned rectangles in parallel or perpendicular planes, by superposition (Howell C-9b/C-13).
///
/// * Parallel planes at distance `c`, `A1 = [x1,x2]×[y1,y2]`, `A2 = [ξ1,ξ2]×[η1,η2]`:
///   `A1 F12 = Σ_{i,j,k,l ∈ {1,2}} (−1)^(i+j+k+l) Phi(ξ_k − x_i, η_l − y_j)`.
/// * Perpendicular planes: `d1` is the distance of A1's points from A2's
///   plane, `d2` likewise, `y`/`η` the ranges along the common axis:
///   `A1 F12 = 1/(2π) Σ (−1)^(i+j+k+l) G(d1_i² + d2_k², η_l − y_j)`.
///
/// Each rectangle is first clipped to the half-space in front of the other
/// (where both cosines are positive), so the pair may face each other,
/// face away (0), or straddle each other's planes. There is no occlusion.
/// A rectangle and itself, or two in one plane, give 0 (F_ii = 0).
/// The result is exact to about 1e-15 absolute for patches of a unit cube.
///
/// # Panics
/// If either patch is not an axis-aligned rectangle ([`AxisRectangle::from_patch`]).
///
/// ```
/// use radiosity::{form_factor::analytic::rectangles, patch::Patch};
/// use glam::DVec3;
/// let q = |v: [DVec3; 4]| Patch::new(v.to_vec(), DVec3::ZERO, DVec3::ZERO);
/// let floor = q([DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y]); // faces +z
/// let wall = q([DVec3::ZERO, DVec3::Y, DVec3::new(0.0, 1.0, 1.0), DVec3::Z]); // x = 0, faces +x
/// assert!((rectangles(&floor, &wall) - 0.200044).abs() < 1e-6);
/// ```
pub fn rectangles(a: &Patch, b: &Patch) -> f64 {
    let ra = AxisRectangle::from_patch(a).expect("patch a is not an axis-aligned rectangle");
    let rb = AxisRectangle::from_patch(b).expect("patch b is not an axis-aligned rectangle");
    axis_rectangles(&ra, &rb)
}

/// [`rectangles`] for rectangles already in [`AxisRectangle`] form.
pub fn axis_rectangles(a: &AxisRectangle, b: &AxisRectangle) -> f64 {
    let (s, t) = (a.axis, b.axis);
    if s == t {
        // Parallel planes: b must lie in front of a and face back at it.
        let c = (b.plane() - a.plane()) * a.sign;
        if c <= 0.0 || b.sign != -a.sign {
            return 0.0;
        }
        let (p, q) = ((s + 1) % 3, (s + 2) % 3);
        let (x, y) = ([a.min[p], a.max[p]], [a.min[q], a.max[q]]);
        let (xi, eta) = ([b.min[p], b.max[p]], [b.min[q], b.max[q]]);
        let sum = alternating_sum(|i, j, k, l| phi(xi[k] - x[i], eta[l] - y[j], c));
        return (sum / a.area()).max(0.0);
    }
    // Perpendicular planes; r is the common axis. d1: how far a's points are in
    // front of b's plane (clipped at 0), d2: how far b's are in front of a's.
    let r = 3 - s - t;
    let front = |lo: f64, hi: f64, plane: f64, sign: f64| {
        let (d_lo, d_hi) = ((lo - plane) * sign, (hi - plane) * sign);
        let (d_lo, d_hi) = (d_lo.min(d_hi).max(0.0), d_lo.max(d_hi).max(0.0));
        (d_hi > d_lo).then_some([d_lo, d_hi])
    };
    let (Some(d1), Some(d2)) = (
        front(a.min[t], a.max[t], b.plane(), b.sign),
        front(b.min[s], b.max[s], a.plane(), a.sign),
    ) else {
        return 0.0;
    };
    let (y, eta) = ([a.min[r], a.max[r]], [b.min[r], b.max[r]]);
    let sum = alternating_sum(|i, j, k, l| g(d1[i] * d1[i] + d2[k] * d2[k], eta[l] - y[j]));
    (sum / (2.0 * PI) / a.area()).max(0.0)
}
