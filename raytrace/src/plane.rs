//! The infinite plane: a point and a unit normal.
//!
//! The plane through `Q` with unit normal `N` is the set `(X − Q)·N = 0`.
//! Substituting the ray `X = O + t·D`:
//!
//! `t = (Q − O)·N / (D·N)`,
//!
//! defined unless `D·N = 0` (the ray runs parallel to the plane: no hit).
//! The plane is two-sided; its `normal` is the side called "out".
//!
//! Its (u, v) are the hit point's coordinates along two fixed tangent axes,
//! chosen from the world axes so that a floor `y = 0` has `(u, v) = (x, z)`
//! exactly: the convention the scene files' checker texture asks for
//! ("on a plane evaluate the checker from the plane's own coordinates": the
//! hit point's `y`, computed in `f32`, is only accurate to about 10⁻⁷, and
//! `floor(y)` would flip between 0 and −1).

use crate::aabb::{Aabb, Bounded};
use crate::hit::{Hit, Intersect};
use crate::ray::Ray;
use glam::{Vec2, Vec3};

/// An infinite plane through `point` with unit `normal`, and two tangent axes for its (u, v).
///
/// ```
/// use raytrace::{plane::Plane, Intersect, Ray};
/// use glam::{Vec2, Vec3};
/// let floor = Plane::new(Vec3::ZERO, Vec3::Y);
/// let ray = Ray::new(Vec3::new(2.0, 1.0, 3.0), -Vec3::Y);
/// let hit = floor.intersect(&ray, 0.0, f32::INFINITY).unwrap();
/// assert_eq!(hit.t, 1.0);
/// assert_eq!(hit.uv, Vec2::new(2.0, 3.0)); // (x, z)
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    /// Q: a point of the plane.
    pub point: Vec3,
    /// N: the unit normal, the plane's "outside".
    pub normal: Vec3,
    /// The first tangent axis, whose coordinate is u.
    u_axis: Vec3,
    /// The second tangent axis, whose coordinate is v.
    v_axis: Vec3,
}

impl Plane {
    /// The plane through `point` with normal `normal` (normalised here; it must not be zero).
    ///
    /// The tangent axes are the two world axes the normal is farthest from,
    /// made perpendicular to it and to each other (Gram-Schmidt): for a
    /// normal mostly along y they come from (x, z), mostly along z from
    /// (x, y), mostly along x from (z, y). For a normal exactly along an
    /// axis they *are* those world axes, whatever the normal's sign.
    pub fn new(point: Vec3, normal: Vec3) -> Plane {
        let normal = normal.normalize();
        debug_assert!(normal.is_finite(), "a plane's normal must not be zero");
        let a = normal.abs();
        let (first, second) = if a.y >= a.x && a.y >= a.z {
            (Vec3::X, Vec3::Z)
        } else if a.z >= a.x {
            (Vec3::X, Vec3::Y)
        } else {
            (Vec3::Z, Vec3::Y)
        };
        let u_axis = (first - first.dot(normal) * normal).normalize();
        let v_axis =
            (second - second.dot(normal) * normal - second.dot(u_axis) * u_axis).normalize();
        Plane {
            point,
            normal,
            u_axis,
            v_axis,
        }
    }

    /// The tangent axes `[u_axis, v_axis]` along which (u, v) are measured.
    pub fn tangent_axes(&self) -> [Vec3; 2] {
        [self.u_axis, self.v_axis]
    }

    /// The plane's (u, v) at a point: `(X·u_axis, X·v_axis)`, world coordinates projected on the tangent axes.
    ///
    /// Measured from the world origin, not from `point`, so a checker in
    /// world coordinates lines up with every plane: on `y = c` planes the
    /// result is `(x, z)` exactly.
    pub fn uv(&self, point: Vec3) -> Vec2 {
        Vec2::new(point.dot(self.u_axis), point.dot(self.v_axis))
    }
}

impl Intersect for Plane {
    /// `t = (Q − O)·N / (D·N)` if it lies in `(t_min, t_max)`; a ray parallel to the plane misses.
    fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        let denominator = ray.direction.dot(self.normal);
        if denominator == 0.0 {
            return None;
        }
        let t = (self.point - ray.origin).dot(self.normal) / denominator;
        if !(t > t_min && t < t_max) {
            return None;
        }
        let point = ray.at(t);
        Some(Hit {
            t,
            point,
            normal: self.normal,
            uv: self.uv(point),
        })
    }
}

impl Bounded for Plane {
    /// Unbounded: flat in the normal's axis for an axis-aligned plane, the whole space otherwise.
    fn bounds(&self) -> Aabb {
        let mut bounds = Aabb::EVERYTHING;
        for axis in 0..3 {
            if self.normal[axis].abs() == 1.0 {
                bounds.min[axis] = self.point[axis];
                bounds.max[axis] = self.point[axis];
            }
        }
        bounds
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_floor_has_x_and_z_as_its_coordinates_from_either_side() {
        for normal in [Vec3::Y, -Vec3::Y] {
            let floor = Plane::new(Vec3::new(5.0, 0.0, 7.0), normal);
            assert_eq!(floor.tangent_axes(), [Vec3::X, Vec3::Z]);
            assert_eq!(floor.uv(Vec3::new(1.5, 0.0, -2.5)), Vec2::new(1.5, -2.5));
        }
    }

    #[test]
    fn the_tangent_axes_are_orthonormal_and_in_the_plane() {
        let plane = Plane::new(Vec3::ONE, Vec3::new(1.0, 2.0, 3.0));
        let [u, v] = plane.tangent_axes();
        for d in [u.dot(v), u.dot(plane.normal), v.dot(plane.normal)] {
            assert!(d.abs() < 1e-6);
        }
        assert!(u.is_normalized() && v.is_normalized());
    }

    #[test]
    fn a_ray_parallel_to_the_plane_misses() {
        let floor = Plane::new(Vec3::ZERO, Vec3::Y);
        let ray = Ray::new(Vec3::new(0.0, 1.0, 0.0), Vec3::X);
        assert_eq!(floor.intersect(&ray, 0.0, f32::INFINITY), None);
    }

    #[test]
    fn an_axis_aligned_plane_has_flat_bounds() {
        let b = Plane::new(Vec3::new(0.0, 2.0, 0.0), Vec3::Y).bounds();
        assert_eq!((b.min.y, b.max.y), (2.0, 2.0));
        assert_eq!(b.min.x, f32::NEG_INFINITY);
        let tilted = Plane::new(Vec3::ZERO, Vec3::ONE).bounds();
        assert_eq!(tilted, Aabb::EVERYTHING);
    }
}
