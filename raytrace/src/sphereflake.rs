//! The sphereflake: a sphere with nine children a third its size, each with nine of its own, and so on.
//!
//! Haines' "balls" scene of the Standard Procedural Databases (1987) is the
//! classic test of a ray tracer's acceleration: level `L` has
//! `1 + 9 + 9² + … + 9^L = (9^(L+1) − 1)/8` spheres (7,381 at level 4), most
//! of them tiny, and a ray that tests them all is hopeless. This flake is
//! built the same way, with its own placement of the children:
//!
//! - a child's radius is a third of its parent's, and it touches its parent
//!   (its centre is `r_parent + r_child` from the parent's);
//! - seen along the parent's *axis* (for the root, up; for a child, the
//!   direction from its parent to it), six children sit around the equator,
//!   60° apart, and three above it, at an elevation of 55°, between them
//!   (at 60° or more the flakes of two upper children grow into each other
//!   from level 4 on; at 55° no two of the 7,381 spheres overlap, a test);
//! - so every child grows away from its parent.
//!
//! Positions are computed in `f64` and rounded once to `f32`, so they are the
//! same on every machine. The scene files describe a flake with one object,
//! `{ "type": "sphereflake", "center", "radius", "levels", "material" }`
//! (`assets/sphereflake.json`), which the reader expands with
//! [`sphereflake`].

use crate::aabb::{Aabb, Bounded};
use crate::hit::{Hit, Intersect};
use crate::objects::{ScenePrimitive, Shape, ShapePrimitives};
use crate::ray::Ray;
use crate::sphere::Sphere;
use glam::{DVec3, Vec3};

/// The elevation of a sphere's three upper children above its equator, `55°` (see the module doc).
pub const UPPER_ELEVATION_DEG: f64 = 55.0;

/// The most levels a flake may have, `6` (597,871 spheres).
pub const MAX_LEVELS: u32 = 6;

/// The number of spheres of a flake of `levels` levels: `(9^(levels+1) − 1)/8`.
///
/// ```
/// use raytrace::sphereflake::sphere_count;
/// assert_eq!(sphere_count(0), 1);
/// assert_eq!(sphere_count(4), 7_381);
/// ```
pub fn sphere_count(levels: u32) -> usize {
    (9usize.pow(levels + 1) - 1) / 8
}

/// The spheres of a flake around `center` with root radius `radius` and `levels` levels below the root, root first, then each child's flake in turn.
///
/// The root's axis is +y: its three upper children are above it.
///
/// ```
/// use raytrace::sphereflake::sphereflake;
/// use glam::Vec3;
/// let flake = sphereflake(Vec3::new(0.0, 1.0, 0.0), 1.0, 1);
/// assert_eq!(flake.len(), 10);
/// for child in &flake[1..] {
///     assert!((child.radius - 1.0 / 3.0).abs() < 1e-6);
///     // Touching the root: centres r + r/3 apart.
///     assert!(((child.center - flake[0].center).length() - 4.0 / 3.0).abs() < 1e-6);
/// }
/// ```
pub fn sphereflake(center: Vec3, radius: f32, levels: u32) -> Vec<Sphere> {
    let mut spheres = Vec::with_capacity(sphere_count(levels));
    grow(
        center.as_dvec3(),
        f64::from(radius),
        DVec3::Y,
        levels,
        &mut spheres,
    );
    spheres
}

/// Appends the sphere at `center` and, `levels` deep, its children around `axis`.
fn grow(center: DVec3, radius: f64, axis: DVec3, levels: u32, out: &mut Vec<Sphere>) {
    out.push(Sphere::new(center.as_vec3(), radius as f32));
    if levels == 0 {
        return;
    }
    // A frame (u, axis, w) around the axis.
    let helper = if axis.y.abs() < 0.9 {
        DVec3::Y
    } else {
        DVec3::X
    };
    let u = axis.cross(helper).normalize();
    let w = axis.cross(u);
    let child_radius = radius / 3.0;
    let distance = radius + child_radius;
    let around = |azimuth_deg: f64, elevation_deg: f64| {
        let (a, e) = (azimuth_deg.to_radians(), elevation_deg.to_radians());
        (e.cos() * (a.cos() * u + a.sin() * w) + e.sin() * axis).normalize()
    };
    let equator = (0..6).map(|k| around(60.0 * f64::from(k), 0.0));
    let upper = (0..3).map(|k| around(30.0 + 120.0 * f64::from(k), UPPER_ELEVATION_DEG));
    for direction in equator.chain(upper) {
        grow(
            center + distance * direction,
            child_radius,
            direction,
            levels - 1,
            out,
        );
    }
}

/// A sphereflake as one shape: its spheres go into the scene's acceleration structure one by one.
///
/// ```
/// use raytrace::{sphereflake::Sphereflake, Intersect, Ray};
/// use glam::Vec3;
/// let flake = Sphereflake::new(Vec3::new(0.0, 1.0, 0.0), 1.0, 2);
/// assert_eq!(flake.spheres().len(), 91);
/// let hit = flake.intersect(&Ray::new(Vec3::new(0.0, 1.0, 5.0), -Vec3::Z), 0.0, f32::INFINITY).unwrap();
/// assert!(hit.t < 4.0); // a child in front of the root
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Sphereflake {
    spheres: Vec<Sphere>,
    bounds: Aabb,
}

impl Sphereflake {
    /// The flake of [`sphereflake`].
    pub fn new(center: Vec3, radius: f32, levels: u32) -> Sphereflake {
        let spheres = sphereflake(center, radius, levels);
        let bounds = spheres.iter().fold(Aabb::EMPTY, |b, s| b.union(s.bounds()));
        Sphereflake { spheres, bounds }
    }

    /// Its spheres, root first.
    pub fn spheres(&self) -> &[Sphere] {
        &self.spheres
    }
}

impl Intersect for Sphereflake {
    /// The nearest hit, testing every sphere (in a scene, the scene's structure finds it instead).
    fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        let mut nearest = None;
        let mut t_max = t_max;
        for sphere in &self.spheres {
            if let Some(hit) = sphere.intersect(ray, t_min, t_max) {
                t_max = hit.t;
                nearest = Some(hit);
            }
        }
        nearest
    }
}

impl Bounded for Sphereflake {
    fn bounds(&self) -> Aabb {
        self.bounds
    }
}

impl Shape for Sphereflake {
    /// Its spheres.
    fn primitives(&self) -> ShapePrimitives {
        ShapePrimitives::Bounded(
            self.spheres
                .iter()
                .map(|&s| ScenePrimitive::Sphere(s))
                .collect(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_level_four_flake_has_7381_spheres_and_none_overlaps_another() {
        let flake = sphereflake(Vec3::new(0.0, 1.0, 0.0), 1.0, 4);
        assert_eq!(flake.len(), 7_381);
        // Every pair of spheres is apart or touching (to rounding).
        let mut overlaps = 0;
        for (i, a) in flake.iter().enumerate() {
            for b in &flake[i + 1..] {
                let gap = (a.center - b.center).length() - (a.radius + b.radius);
                if gap < -1e-5 {
                    overlaps += 1;
                }
            }
        }
        assert_eq!(overlaps, 0);
    }

    #[test]
    fn the_flake_stays_within_twice_the_root_radius_of_its_centre() {
        // r·(1 + 2/3 + 2/9 + …) < 2r: the children's reach is a geometric series.
        let centre = Vec3::new(0.0, 1.0, 0.0);
        for s in sphereflake(centre, 1.0, 4) {
            assert!((s.center - centre).length() + s.radius < 2.0);
        }
    }
}
