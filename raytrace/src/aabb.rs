//! Axis-aligned bounding boxes and the slab test: what every shape reports for acceleration (section 5.3.5).
//!
//! An axis-aligned box is the set `min ≤ p ≤ max` (componentwise). A ray
//! `P(t) = O + t·D` is inside the *slab* `min_x ≤ x ≤ max_x` for `t` between
//! `(min_x − O_x)/D_x` and `(max_x − O_x)/D_x`; it is inside the box where it
//! is inside all three slabs at once, the intersection of three intervals
//! (Kay and Kajiya's slab test, the chapter's "parallel 2n-hedra" with n = 3).
//!
//! Every shape of this crate implements [`Bounded`], so the acceleration
//! structures of section 5.3.5 (issue #5) can put any of them in a box.

use crate::ray::Ray;
use glam::Vec3;

/// An axis-aligned box `min ≤ p ≤ max`, componentwise.
///
/// A box may be flat (`min.y == max.y` for a triangle in the plane y = 0)
/// or unbounded (infinite components, for a plane). [`Aabb::EMPTY`], with
/// `min > max`, contains nothing and is the identity of [`Aabb::union`].
///
/// ```
/// use raytrace::aabb::Aabb;
/// use glam::Vec3;
/// let b = Aabb::from_points(&[Vec3::ZERO, Vec3::new(2.0, 1.0, -1.0)]);
/// assert_eq!(b.min, Vec3::new(0.0, 0.0, -1.0));
/// assert_eq!(b.max, Vec3::new(2.0, 1.0, 0.0));
/// assert_eq!(b.surface_area(), 2.0 * (2.0 + 2.0 + 1.0));
/// ```
#[doc(alias = "AABB")]
#[doc(alias = "bounding box")]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    /// The smallest x, y and z of the box.
    pub min: Vec3,
    /// The largest x, y and z of the box.
    pub max: Vec3,
}

/// Anything that can be enclosed in an axis-aligned box: every shape of this crate.
pub trait Bounded {
    /// A box that contains the whole shape (not necessarily the smallest one).
    fn bounds(&self) -> Aabb;
}

/// `γ_n = n·u/(1 − n·u)`, `u = 2⁻²⁴`: the bound on the relative rounding error of `n` f32 operations (pbrt §6.8.1).
pub fn gamma(n: i32) -> f32 {
    let nu = n as f32 * f32::EPSILON * 0.5;
    nu / (1.0 - nu)
}

impl Aabb {
    /// The empty box (`min = +∞`, `max = −∞`): contains no point; `EMPTY ∪ b = b`.
    pub const EMPTY: Aabb = Aabb {
        min: Vec3::INFINITY,
        max: Vec3::NEG_INFINITY,
    };

    /// The whole space (`min = −∞`, `max = +∞`), the bounds of a tilted plane.
    pub const EVERYTHING: Aabb = Aabb {
        min: Vec3::NEG_INFINITY,
        max: Vec3::INFINITY,
    };

    /// The box with corners `min` and `max` (`min ≤ max` componentwise).
    pub fn new(min: Vec3, max: Vec3) -> Aabb {
        debug_assert!(min.cmple(max).all(), "min must not exceed max");
        Aabb { min, max }
    }

    /// The smallest box containing all `points` ([`Aabb::EMPTY`] for none).
    pub fn from_points(points: &[Vec3]) -> Aabb {
        points.iter().fold(Aabb::EMPTY, |b, &p| b.grow(p))
    }

    /// The smallest box containing this box and the point `p`.
    pub fn grow(self, p: Vec3) -> Aabb {
        Aabb {
            min: self.min.min(p),
            max: self.max.max(p),
        }
    }

    /// The smallest box containing both boxes.
    pub fn union(self, other: Aabb) -> Aabb {
        Aabb {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// True for a box that contains no point (`min > max` in some axis).
    pub fn is_empty(&self) -> bool {
        self.min.cmpgt(self.max).any()
    }

    /// True when `p` lies in the box, boundary included.
    pub fn contains(&self, p: Vec3) -> bool {
        self.min.cmple(p).all() && p.cmple(self.max).all()
    }

    /// The centre `(min + max)/2`.
    pub fn centre(&self) -> Vec3 {
        0.5 * (self.min + self.max)
    }

    /// The edge lengths `max − min`.
    pub fn extent(&self) -> Vec3 {
        self.max - self.min
    }

    /// The surface area `2(xy + yz + zx)` of the box's edges `(x, y, z)`, the cost measure of the surface area heuristic.
    pub fn surface_area(&self) -> f32 {
        let e = self.extent();
        2.0 * (e.x * e.y + e.y * e.z + e.z * e.x)
    }

    /// The slab test: the `t` at which the ray enters the box within `(t_min, t_max)`, or `None`.
    ///
    /// `t_enter = max(t_min, max_axis min(t0, t1))`, `t_exit = min(t_max,
    /// min_axis max(t0, t1))` with `t0 = (min − O)/D` and `t1 = (max − O)/D`
    /// per axis; the ray meets the box if `t_enter ≤ t_exit`. A ray starting
    /// inside the box enters it at `t_min`.
    ///
    /// `inv_direction` is `1/D` componentwise (computed once per ray). Two
    /// details make the test robust:
    ///
    /// - **Zero direction components** (rays parallel to an axis): `1/0 = ±∞`,
    ///   and `(min − O)·∞` is NaN when the origin lies exactly on the slab's
    ///   plane (`0·∞`). Such an axis is not computed: the ray is inside that
    ///   slab for every `t` if `min ≤ O ≤ max`, and never otherwise. So flat
    ///   boxes and rays in a box's face behave, and no NaN can arise.
    /// - **Rounding**: `t_exit` is enlarged by `1 + 2γ₃` (pbrt §6.8.2), so a
    ///   ray through a box's edge or corner (a mesh vertex) is not lost to
    ///   one ulp of rounding.
    ///
    /// ```
    /// use raytrace::{aabb::Aabb, Ray};
    /// use glam::Vec3;
    /// let b = Aabb::new(Vec3::splat(-1.0), Vec3::splat(1.0));
    /// let ray = Ray::new(Vec3::new(-3.0, 0.0, 0.0), Vec3::X);
    /// assert_eq!(b.slab_test(ray.origin, ray.direction.recip(), 0.0, f32::INFINITY), Some(2.0));
    /// // Parallel to the box's top face, in it: y = 1 exactly, D_y = 0.
    /// let grazing = Ray::new(Vec3::new(-3.0, 1.0, 0.0), Vec3::X);
    /// assert_eq!(b.slab_test(grazing.origin, grazing.direction.recip(), 0.0, 10.0), Some(2.0));
    /// ```
    #[doc(alias = "slab")]
    #[doc(alias = "Kay-Kajiya")]
    pub fn slab_test(
        &self,
        origin: Vec3,
        inv_direction: Vec3,
        t_min: f32,
        t_max: f32,
    ) -> Option<f32> {
        self.slab_interval(origin, inv_direction, t_min, t_max)
            .map(|(t_enter, _)| t_enter)
    }

    /// The interval `[t_enter, t_exit]` of `(t_min, t_max)` in which the ray is inside the box.
    ///
    /// The same test as [`Aabb::slab_test`], with both ends: what a structure
    /// that walks cells or split planes along the ray (kd-tree, octree) needs.
    pub fn slab_interval(
        &self,
        origin: Vec3,
        inv_direction: Vec3,
        t_min: f32,
        t_max: f32,
    ) -> Option<(f32, f32)> {
        let mut t_enter = t_min;
        let mut t_exit = t_max;
        for axis in 0..3 {
            let o = origin[axis];
            let inv = inv_direction[axis];
            if inv.is_infinite() {
                // D = ±0 on this axis: inside the slab always, or never.
                if o < self.min[axis] || o > self.max[axis] {
                    return None;
                }
                continue;
            }
            let t0 = (self.min[axis] - o) * inv;
            let t1 = (self.max[axis] - o) * inv;
            // Order by the direction's sign, not by value, so an empty box
            // (min > max) stays empty.
            let (near, far) = if inv >= 0.0 { (t0, t1) } else { (t1, t0) };
            t_enter = t_enter.max(near);
            t_exit = t_exit.min(far * (1.0 + 2.0 * gamma(3)));
            if t_enter > t_exit {
                return None;
            }
        }
        Some((t_enter, t_exit))
    }

    /// [`slab_test`](Self::slab_test) for a ray (computes `1/D` itself).
    pub fn hit(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<f32> {
        self.slab_test(ray.origin, ray.direction.recip(), t_min, t_max)
    }
}

impl Bounded for Aabb {
    fn bounds(&self) -> Aabb {
        *self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ray_parallel_to_an_axis_gives_no_nan() {
        let b = Aabb::new(Vec3::ZERO, Vec3::ONE);
        // On the face x = 0, travelling along +y: 0·∞ would be NaN.
        let r = Ray::new(Vec3::new(0.0, -1.0, 0.5), Vec3::Y);
        assert_eq!(b.hit(&r, 0.0, f32::INFINITY), Some(1.0));
        // Beside the box, parallel to it: a miss.
        let r = Ray::new(Vec3::new(-0.1, -1.0, 0.5), Vec3::Y);
        assert_eq!(b.hit(&r, 0.0, f32::INFINITY), None);
    }

    #[test]
    fn a_flat_box_is_hit_by_rays_in_its_plane_and_across_it() {
        let flat = Aabb::new(Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, 0.0, 1.0));
        let across = Ray::new(Vec3::new(0.5, 1.0, 0.5), -Vec3::Y);
        assert_eq!(flat.hit(&across, 0.0, f32::INFINITY), Some(1.0));
        let in_plane = Ray::new(Vec3::new(-1.0, 0.0, 0.5), Vec3::X);
        assert_eq!(flat.hit(&in_plane, 0.0, f32::INFINITY), Some(1.0));
    }

    #[test]
    fn a_ray_starting_inside_enters_at_t_min() {
        let b = Aabb::new(Vec3::splat(-1.0), Vec3::splat(1.0));
        let r = Ray::new(Vec3::ZERO, Vec3::new(1.0, 1.0, 0.0).normalize());
        assert_eq!(b.hit(&r, 0.0, 5.0), Some(0.0));
        assert_eq!(b.hit(&r, 0.0, -1.0), None);
    }

    #[test]
    fn the_empty_box_is_the_identity_of_union() {
        let b = Aabb::new(Vec3::ZERO, Vec3::ONE);
        assert_eq!(Aabb::EMPTY.union(b), b);
        assert!(Aabb::EMPTY.is_empty());
        assert!(!b.is_empty());
        assert_eq!(
            Aabb::EMPTY.hit(&Ray::new(Vec3::ZERO, Vec3::X), 0.0, 1.0),
            None
        );
    }
}
