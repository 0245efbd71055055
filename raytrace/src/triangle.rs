//! The triangle: the chapter's two steps, Möller-Trumbore, and the watertight test.
//!
//! All three find the `t` and the barycentric coordinates `(b0, b1, b2)` of
//! the point where the ray `O + t·D` meets the triangle `v0 v1 v2`, the
//! weights with `X = b0·v0 + b1·v1 + b2·v2`, `b0 + b1 + b2 = 1`, all ≥ 0
//! inside. Edges and vertices count as inside. Both faces are hit (no
//! back-face culling); the normal of a [`Triangle`] is its front face's,
//! `(v1 − v0) × (v2 − v0)`, counter-clockwise seen from outside, as in
//! `shading`'s meshes.
//!
//! - [`Triangle::intersect_two_step`], the chapter's method (exercise 9):
//!   meet the triangle's plane, then test whether the point is on the inner
//!   side of each edge.
//! - [`Triangle::intersect_moller_trumbore`] (Möller and Trumbore 1997):
//!   solve `O + t·D = v0 + b1·(v1 − v0) + b2·(v2 − v0)` for `(t, b1, b2)`
//!   by Cramer's rule, no plane equation stored.
//! - [`Triangle::intersect_watertight`] (Woop, Benthin and Wald 2013,
//!   "Watertight ray/triangle intersection"): transform the triangle into
//!   the ray's own frame, where the ray is the z axis, and evaluate the
//!   three 2D edge functions there.
//!
//! The first two compute the inside test from quantities that depend on the
//! whole triangle (the rounded hit point, or `det` and `1 − b1 − b2`), so
//! the two triangles sharing an edge can both reject a ray that passes
//! through that edge: the ray leaks through a closed mesh. The watertight
//! test evaluates the edge function of a shared edge from the two edge
//! vertices alone (the same numbers in both triangles, up to sign), so at
//! least one of the two triangles accepts it; `tests/triangles.rs` counts
//! the leaks of each.

use crate::aabb::{Aabb, Bounded};
use crate::accel::grid::triangle_overlaps_box;
use crate::accel::{PreparedRay, Primitive, Slab, project};
use crate::hit::{Hit, Intersect};
use crate::ray::Ray;
use glam::{DVec2, Vec2, Vec3};

/// A triangle with corners `v0, v1, v2`, front face counter-clockwise.
///
/// ```
/// use raytrace::{triangle::Triangle, Intersect, Ray};
/// use glam::{Vec2, Vec3};
/// let tri = Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y);
/// let hit = tri.intersect(&Ray::new(Vec3::new(0.25, 0.25, 1.0), -Vec3::Z), 0.0, 10.0).unwrap();
/// assert_eq!(hit.t, 1.0);
/// assert_eq!(hit.normal, Vec3::Z);
/// assert_eq!(hit.uv, Vec2::new(0.25, 0.25)); // (b1, b2)
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Triangle {
    /// The corners, counter-clockwise seen from the front.
    pub vertices: [Vec3; 3],
}

/// Where a ray meets a triangle: its `t` and barycentric coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleHit {
    /// Distance along the ray.
    pub t: f32,
    /// `(b0, b1, b2)`: the weights of `v0, v1, v2` at the hit point; they sum to 1.
    pub barycentric: Vec3,
}

impl Triangle {
    /// The triangle `v0 v1 v2`.
    pub fn new(v0: Vec3, v1: Vec3, v2: Vec3) -> Triangle {
        Triangle {
            vertices: [v0, v1, v2],
        }
    }

    /// The unit front-face normal `(v1 − v0) × (v2 − v0)/|…|`, or `None` for a degenerate triangle.
    pub fn normal(&self) -> Option<Vec3> {
        let [v0, v1, v2] = self.vertices;
        (v1 - v0).cross(v2 - v0).try_normalize()
    }

    /// The chapter's two steps (exercise 9): the plane, then the inside test.
    ///
    /// 1. *The plane.* With `N = (v1 − v0) × (v2 − v0)`, the plane is
    ///    `(X − v0)·N = 0`; the ray meets it at `t = (v0 − O)·N / (D·N)`
    ///    (no hit if `D·N = 0`), at the point `P = O + t·D`.
    /// 2. *Inside.* P is inside when it lies on the inner side of all three
    ///    edges: `((v1 − v0) × (P − v0))·N ≥ 0`, `((v2 − v1) × (P − v1))·N ≥ 0`,
    ///    `((v0 − v2) × (P − v2))·N ≥ 0`. Each of these is twice the area of
    ///    the sub-triangle opposite one vertex times |N|, so dividing by
    ///    `N·N` gives the barycentric coordinates `b2, b0, b1`.
    ///
    /// ```
    /// use raytrace::{triangle::Triangle, Ray};
    /// use glam::Vec3;
    /// let tri = Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y);
    /// let ray = Ray::new(Vec3::new(0.5, 0.5, 2.0), -Vec3::Z); // on the edge v1 v2
    /// assert_eq!(tri.intersect_two_step(&ray, 0.0, 10.0).unwrap().t, 2.0);
    /// ```
    #[doc(alias = "point in triangle")]
    // ANCHOR: two_step
    pub fn intersect_two_step(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<TriangleHit> {
        let [v0, v1, v2] = self.vertices;
        let n = (v1 - v0).cross(v2 - v0);
        let denominator = ray.direction.dot(n);
        if denominator == 0.0 {
            return None;
        }
        let t = (v0 - ray.origin).dot(n) / denominator;
        if !(t > t_min && t < t_max) {
            return None;
        }
        let p = ray.at(t);
        let e2 = (v1 - v0).cross(p - v0).dot(n);
        let e0 = (v2 - v1).cross(p - v1).dot(n);
        let e1 = (v0 - v2).cross(p - v2).dot(n);
        if e0 < 0.0 || e1 < 0.0 || e2 < 0.0 {
            return None;
        }
        let nn = n.dot(n);
        Some(TriangleHit {
            t,
            barycentric: Vec3::new(e0, e1, e2) / nn,
        })
    }
    // ANCHOR_END: two_step

    /// Möller-Trumbore: `(t, b1, b2)` from Cramer's rule on `O + t·D = v0 + b1·e1 + b2·e2`.
    ///
    /// `e1 = v1 − v0`, `e2 = v2 − v0`, `s = O − v0`; with `p = D × e2`,
    /// `q = s × e1` and `det = e1·p`:
    /// `b1 = s·p/det`, `b2 = D·q/det`, `t = e2·q/det`. Inside when
    /// `b1 ≥ 0`, `b2 ≥ 0` and `b1 + b2 ≤ 1`. `det = 0` (ray parallel to
    /// the plane, or a degenerate triangle) is a miss.
    ///
    /// ```
    /// use raytrace::{triangle::Triangle, Ray};
    /// use glam::Vec3;
    /// let tri = Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y);
    /// let hit = tri.intersect_moller_trumbore(&Ray::new(Vec3::new(0.5, 0.25, 1.0), -Vec3::Z), 0.0, 10.0).unwrap();
    /// assert_eq!(hit.barycentric, Vec3::new(0.25, 0.5, 0.25));
    /// ```
    #[doc(alias = "Moller-Trumbore")]
    pub fn intersect_moller_trumbore(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
    ) -> Option<TriangleHit> {
        let [v0, v1, v2] = self.vertices;
        let e1 = v1 - v0;
        let e2 = v2 - v0;
        let p = ray.direction.cross(e2);
        let det = e1.dot(p);
        if det == 0.0 {
            return None;
        }
        let inv_det = 1.0 / det;
        let s = ray.origin - v0;
        let b1 = s.dot(p) * inv_det;
        if !(0.0..=1.0).contains(&b1) {
            return None;
        }
        let q = s.cross(e1);
        let b2 = ray.direction.dot(q) * inv_det;
        if b2 < 0.0 || b1 + b2 > 1.0 {
            return None;
        }
        let t = e2.dot(q) * inv_det;
        if !(t > t_min && t < t_max) {
            return None;
        }
        Some(TriangleHit {
            t,
            barycentric: Vec3::new(1.0 - b1 - b2, b1, b2),
        })
    }

    /// The watertight test of Woop, Benthin and Wald (2013): never lets a ray through a shared edge.
    ///
    /// 1. Take as z the axis along which `D` is largest, `kz`, and x, y the
    ///    two others (swapped if `D_kz < 0`, which keeps the winding).
    /// 2. Shear and translate so the ray becomes the +z axis from the
    ///    origin: a vertex `A = v − O` maps to
    ///    `(A_x − S_x·A_z, A_y − S_y·A_z, S_z·A_z)` with `S_x = D_x/D_z`,
    ///    `S_y = D_y/D_z`, `S_z = 1/D_z`.
    /// 3. The 2D edge functions at the origin, `U = C_x·B_y − C_y·B_x`,
    ///    `V = A_x·C_y − A_y·C_x`, `W = B_x·A_y − B_y·A_x` (for the vertices
    ///    A, B, C = v0, v1, v2), are twice the signed areas of the
    ///    sub-triangles opposite A, B and C. If any is exactly 0 it is
    ///    recomputed in `f64`, where the product of two `f32`s is exact.
    /// 4. Hit if U, V, W are all ≥ 0 or all ≤ 0 (and not all 0);
    ///    `(b0, b1, b2) = (U, V, W)/(U + V + W)` and
    ///    `t = (U·A_z + V·B_z + W·C_z)/(U + V + W)`.
    ///
    /// The edge function of the edge B C is computed from B and C alone, so
    /// the two triangles sharing it see the same number with opposite signs;
    /// a ray through the edge is inside one of them or (at 0) both.
    ///
    /// ```
    /// use raytrace::{triangle::Triangle, Ray};
    /// use glam::Vec3;
    /// let tri = Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y);
    /// let hit = tri.intersect_watertight(&Ray::new(Vec3::new(0.5, 0.25, 1.0), -Vec3::Z), 0.0, 10.0).unwrap();
    /// assert_eq!(hit.t, 1.0);
    /// assert_eq!(hit.barycentric, Vec3::new(0.25, 0.5, 0.25));
    /// ```
    #[doc(alias = "Woop")]
    #[doc(alias = "watertight")]
    pub fn intersect_watertight(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<TriangleHit> {
        WatertightRay::new(ray).intersect(self, t_min, t_max)
    }

    /// The hit record of a [`TriangleHit`]: the face normal and `(u, v) = (b1, b2)`.
    ///
    /// A degenerate triangle has no normal; its hits are reported with a zero one
    /// (none of the tests above accepts a degenerate triangle, `det = 0`).
    pub fn hit_record(&self, ray: &Ray, hit: TriangleHit) -> Hit {
        Hit {
            t: hit.t,
            point: ray.at(hit.t),
            normal: self.normal().unwrap_or(Vec3::ZERO),
            uv: Vec2::new(hit.barycentric.y, hit.barycentric.z),
        }
    }
}

/// The ray-dependent half of the watertight test (steps 1 and 2 of [`Triangle::intersect_watertight`]), computed once per ray.
///
/// The axis `kz` along which `D` is largest, the two others `kx, ky`
/// (swapped if `D_kz < 0`), and the shear `S = (D_kx/D_kz, D_ky/D_kz, 1/D_kz)`
/// depend on the ray only. A structure that tests one ray against many
/// triangles computes them once (three divisions saved per triangle test);
/// [`Triangle::intersect_watertight`] is this with a fresh `WatertightRay`,
/// so both give the same answer, bit for bit.
///
/// ```
/// use raytrace::triangle::{Triangle, WatertightRay};
/// use raytrace::Ray;
/// use glam::Vec3;
/// let ray = Ray::new(Vec3::new(0.25, 0.25, 1.0), -Vec3::Z);
/// let prepared = WatertightRay::new(&ray);
/// let tri = Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y);
/// assert_eq!(prepared.intersect(&tri, 0.0, 10.0), tri.intersect_watertight(&ray, 0.0, 10.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WatertightRay {
    origin: Vec3,
    kx: usize,
    ky: usize,
    kz: usize,
    s_x: f32,
    s_y: f32,
    s_z: f32,
}

impl WatertightRay {
    /// Steps 1 and 2's per-ray numbers for `ray`.
    pub fn new(ray: &Ray) -> WatertightRay {
        let d = ray.direction;
        let abs = d.abs();
        let kz = if abs.x > abs.y && abs.x > abs.z {
            0
        } else if abs.y > abs.z {
            1
        } else {
            2
        };
        let mut kx = (kz + 1) % 3;
        let mut ky = (kx + 1) % 3;
        if d[kz] < 0.0 {
            std::mem::swap(&mut kx, &mut ky);
        }
        WatertightRay {
            origin: ray.origin,
            kx,
            ky,
            kz,
            s_x: d[kx] / d[kz],
            s_y: d[ky] / d[kz],
            s_z: 1.0 / d[kz],
        }
    }

    /// Steps 2 to 4 of [`Triangle::intersect_watertight`] for one triangle: its hit with `t_min < t < t_max`.
    #[inline(always)]
    pub fn intersect(&self, triangle: &Triangle, t_min: f32, t_max: f32) -> Option<TriangleHit> {
        let [a, b, c] = triangle.vertices.map(|v| (v - self.origin).to_array());
        let (kx, ky, kz) = (self.kx, self.ky, self.kz);
        let sheared = |v: [f32; 3]| [v[kx] - self.s_x * v[kz], v[ky] - self.s_y * v[kz]];
        let (a2, b2, c2) = (sheared(a), sheared(b), sheared(c));
        let mut u = c2[0] * b2[1] - c2[1] * b2[0];
        let mut v = a2[0] * c2[1] - a2[1] * c2[0];
        let mut w = b2[0] * a2[1] - b2[1] * a2[0];
        if u == 0.0 || v == 0.0 || w == 0.0 {
            // On an edge in f32: the exact products of two f32s in f64 decide.
            let d = |p: [f32; 2]| DVec2::new(f64::from(p[0]), f64::from(p[1]));
            let (a2, b2, c2) = (d(a2), d(b2), d(c2));
            let edge = |p: DVec2, q: DVec2| (p.x * q.y - p.y * q.x) as f32;
            u = edge(c2, b2);
            v = edge(a2, c2);
            w = edge(b2, a2);
        }
        if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
            return None;
        }
        let det = u + v + w;
        if det == 0.0 {
            return None;
        }
        let t_scaled = u * (self.s_z * a[kz]) + v * (self.s_z * b[kz]) + w * (self.s_z * c[kz]);
        let t = t_scaled / det;
        if !(t > t_min && t < t_max) {
            return None;
        }
        Some(TriangleHit {
            t,
            barycentric: Vec3::new(u, v, w) / det,
        })
    }
}

impl Intersect for Triangle {
    /// The watertight test; normal = the front face's, `(u, v) = (b1, b2)`.
    fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        let hit = self.intersect_watertight(ray, t_min, t_max)?;
        Some(self.hit_record(ray, hit))
    }
}

impl Bounded for Triangle {
    /// The box of the three corners.
    fn bounds(&self) -> Aabb {
        Aabb::from_points(&self.vertices)
    }
}

impl Primitive for Triangle {
    /// The watertight test with the ray's half computed once ([`WatertightRay`]).
    #[inline(always)]
    fn intersect_t(&self, ray: &PreparedRay, t_min: f32, t_max: f32) -> Option<f32> {
        ray.watertight()
            .intersect(self, t_min, t_max)
            .map(|hit| hit.t)
    }

    /// The separating-axis test [`triangle_overlaps_box`].
    fn overlaps_box(&self, centre: Vec3, half: Vec3) -> bool {
        triangle_overlaps_box(&self.vertices, centre, half)
    }

    /// The three corners projected: a triangle is the convex hull of its corners.
    fn slab(&self, n: Vec3) -> Slab {
        let mut slab = Slab {
            lo: f32::INFINITY,
            hi: f32::NEG_INFINITY,
        };
        for v in self.vertices {
            let (s, error) = project(n, v);
            slab.lo = slab.lo.min(s - error);
            slab.hi = slab.hi.max(s + error);
        }
        slab
    }

    /// The unit normal of the triangle's plane, `None` for a degenerate triangle.
    fn supporting_normal(&self) -> Option<Vec3> {
        let [a, b, c] = self.vertices;
        (b - a).cross(c - a).try_normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn corner(x: f32, y: f32, z: f32) -> Vec3 {
        Vec3::new(x, y, z)
    }

    proptest! {
        #[test]
        fn the_three_tests_agree_inside_a_triangle(
            b1 in 0.05f32..0.9, frac in 0.05f32..0.95,
            ox in -2f32..2.0, oy in -2f32..2.0,
            ax in -1f32..1.0, ay in -1f32..1.0, bz in -1f32..1.0,
        ) {
            let tri = Triangle::new(corner(ax, ay, -3.0), corner(1.5, -0.5, -3.0 + bz), corner(-0.3, 1.7, -2.5));
            prop_assume!(tri.normal().is_some());
            let b2 = (1.0 - b1) * frac * 0.95;
            let [v0, v1, v2] = tri.vertices;
            let target = (1.0 - b1 - b2) * v0 + b1 * v1 + b2 * v2;
            let origin = corner(ox, oy, 2.0);
            let ray = Ray::new(origin, (target - origin).normalize());
            // At grazing incidence t is ill-conditioned: its rounding error grows as
            // 1/|N·D| (Möller-Trumbore was 1.3e-4 relative off at |N·D| = 6e-4 in f32).
            // So the tolerance is scaled by 1/|N·D|, and the nearly parallel rays
            // (|N·D| < 0.01, a few percent of the cases) are left out.
            let cos = tri.normal().unwrap().dot(ray.direction).abs();
            prop_assume!(cos > 0.01);
            let expected = (target - origin).length();
            let hits = [
                tri.intersect_two_step(&ray, 0.0, f32::INFINITY),
                tri.intersect_moller_trumbore(&ray, 0.0, f32::INFINITY),
                tri.intersect_watertight(&ray, 0.0, f32::INFINITY),
            ];
            for hit in hits {
                let hit = hit.expect("a ray through the inside hits");
                prop_assert!((hit.t - expected).abs() < 1e-5 * expected / cos);
                prop_assert!((hit.barycentric - Vec3::new(1.0 - b1 - b2, b1, b2)).abs().max_element() < 1e-3);
            }
        }
    }

    #[test]
    fn both_faces_are_hit_and_the_normal_is_the_front_face() {
        let tri = Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y);
        let from_behind = Ray::new(Vec3::new(0.2, 0.2, -1.0), Vec3::Z);
        let hit = tri.intersect(&from_behind, 0.0, 10.0).unwrap();
        assert_eq!(hit.t, 1.0);
        assert_eq!(hit.normal, Vec3::Z);
    }

    #[test]
    fn a_degenerate_triangle_is_never_hit() {
        let tri = Triangle::new(Vec3::ZERO, Vec3::X, 2.0 * Vec3::X);
        let ray = Ray::new(Vec3::new(0.5, 0.0, 1.0), -Vec3::Z);
        assert_eq!(tri.intersect_two_step(&ray, 0.0, 10.0), None);
        assert_eq!(tri.intersect_moller_trumbore(&ray, 0.0, 10.0), None);
        assert_eq!(tri.intersect_watertight(&ray, 0.0, 10.0), None);
    }
}
