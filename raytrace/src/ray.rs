//! Rays: a point and a direction, P(t) = O + t·D.

use glam::Vec3;

/// A ray `P(t) = origin + t·direction`, `t ≥ 0`.
///
/// `direction` is unit length everywhere in this crate (checked with
/// `debug_assert!` where it matters), so `t` is the distance along the ray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    /// O: where the ray starts (the eye, or a surface point for a secondary ray).
    pub origin: Vec3,
    /// D: the unit direction in which the ray travels.
    pub direction: Vec3,
}

impl Ray {
    /// A ray from `origin` along the unit `direction`.
    pub fn new(origin: Vec3, direction: Vec3) -> Ray {
        debug_assert!(
            direction.is_normalized(),
            "a ray's direction must be unit length"
        );
        Ray { origin, direction }
    }

    /// The point at distance `t` along the ray, `O + t·D`.
    ///
    /// ```
    /// use raytrace::ray::Ray;
    /// use glam::Vec3;
    /// let r = Ray::new(Vec3::ZERO, Vec3::X);
    /// assert_eq!(r.at(2.0), Vec3::new(2.0, 0.0, 0.0));
    /// ```
    pub fn at(&self, t: f32) -> Vec3 {
        self.origin + t * self.direction
    }
}
