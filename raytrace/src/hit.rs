//! What a ray learns where it hits a surface, and the one trait every shape implements.

use crate::ray::Ray;
use glam::{Vec2, Vec3};

/// The nearest intersection of a ray with a shape.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Distance along the ray (the ray's direction is unit length).
    pub t: f32,
    /// The hit point `O + t·D`.
    pub point: Vec3,
    /// The unit surface normal at the hit point, pointing *out* of the
    /// surface (for a solid: out of the solid), whichever side the ray comes
    /// from. The tracer turns it towards the ray when it shades, and uses its
    /// sign to know whether the ray enters or leaves a solid.
    pub normal: Vec3,
    /// The surface's own parameters (u, v) at the hit point, for textures
    /// (the sphere's longitude and latitude, a triangle's barycentric
    /// coordinates or its mesh's (u, v), a plane's in-plane coordinates).
    pub uv: Vec2,
}

/// A shape a ray can hit: the one operation a ray tracer needs.
pub trait Intersect {
    /// The nearest hit with `t_min < t < t_max`, or `None` when the ray misses.
    ///
    /// `ray.direction` must be unit length. The open interval is how a
    /// secondary ray ignores the surface it leaves (`t_min` = a small
    /// epsilon) and how a shadow ray stops at the light (`t_max` = the
    /// distance to the light).
    fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit>;
}
