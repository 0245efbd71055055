//! The sphere: three ways to intersect a ray with it, and why the third is the default.
//!
//! A sphere with centre `C` and radius `r` is the set `|X − C| = r`. The ray
//! `X = O + t·D` (unit `D`) meets it where
//!
//! `|O + t·D − C|² = r²`, i.e. `t² + 2t·(f·D) + |f|² − r² = 0`, `f = O − C`.
//!
//! - [`Sphere::roots_naive_quadratic`] solves that quadratic as written,
//!   `t = (−b ∓ √(b² − 4ac))/2a`. Its discriminant subtracts two large,
//!   nearly equal squares when the sphere is far away or small compared
//!   with its distance, and `f32` loses the hit or most digits of `t`.
//! - [`Sphere::roots_geometric`] is the chapter's geometric method
//!   (exercise 10): `a = PO·D` is the distance along the ray to the point
//!   closest to the centre, `d_sqr = r² − (|PO|² − a²)` the squared half
//!   chord, `t = a ∓ √d_sqr` (here `P` = the ray's origin `O` and `O` = the
//!   centre `C`, in the chapter's letters). It decides a miss early
//!   (`d_sqr < 0`), but `|PO|² − a²` is the same subtraction of two large
//!   squares.
//! - [`Sphere::roots`], used by [`Intersect`], follows Ray Tracing Gems
//!   chapter 7 (Haines, Günther, Akenine-Möller, "Precision improvements
//!   for ray/sphere intersection", 2019): the squared distance from the
//!   centre to the ray is computed *from the vector* `PO − a·D` (the
//!   centre's offset from its foot on the ray, a small vector whose
//!   components carry the digits), `d_sqr = r² − |PO − a·D|²`; and the
//!   root nearer to the origin of the two is found without cancellation,
//!   `q = a + sign(a)·√d_sqr`, `t = c/q` and `t = q`, `c = |PO|² − r²`
//!   (the product of the roots is `c`, Vieta).
//!
//! `tests/shapes.rs` measures the difference against an `f64` reference.
//!
//! The sphere's (u, v) are longitude and latitude (see [`Sphere::uv`]).

use crate::aabb::{Aabb, Bounded, gamma};
use crate::accel::{PreparedRay, Primitive, Slab, project};
use crate::hit::{Hit, Intersect};
use crate::ray::Ray;
use glam::{Vec2, Vec3};
use std::f32::consts::{PI, TAU};

/// A sphere with centre `center` and radius `radius > 0`.
///
/// ```
/// use raytrace::{sphere::Sphere, Intersect, Ray};
/// use glam::Vec3;
/// let s = Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0);
/// let hit = s.intersect(&Ray::new(Vec3::ZERO, -Vec3::Z), 0.0, f32::INFINITY).unwrap();
/// assert_eq!(hit.t, 4.0); // 5 − r
/// assert_eq!(hit.normal, Vec3::Z); // outward, towards the eye
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    /// C: the centre.
    pub center: Vec3,
    /// r: the radius.
    pub radius: f32,
}

/// The two ray parameters where a ray's line meets a sphere, `near ≤ far`.
///
/// Either may be negative (behind the origin); a tangent ray has `near == far`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Roots {
    /// The smaller `t`.
    pub near: f32,
    /// The larger `t`.
    pub far: f32,
}

impl Roots {
    /// The smaller root in the open interval `(t_min, t_max)`, if any.
    pub fn first_in(self, t_min: f32, t_max: f32) -> Option<f32> {
        [self.near, self.far]
            .into_iter()
            .find(|&t| t > t_min && t < t_max)
    }

    /// The two roots, ordered.
    fn ordered(a: f32, b: f32) -> Roots {
        Roots {
            near: a.min(b),
            far: a.max(b),
        }
    }
}

impl Sphere {
    /// The sphere with centre `center` and radius `radius` (`> 0`, checked with `debug_assert!`).
    pub fn new(center: Vec3, radius: f32) -> Sphere {
        debug_assert!(radius > 0.0, "a sphere's radius must be positive");
        Sphere { center, radius }
    }

    /// The roots by the quadratic formula as written: `t = (−b ∓ √(b² − 4ac))/2a`.
    ///
    /// `a = D·D`, `b = 2 f·D`, `c = f·f − r²`, `f = O − C`. `None` when
    /// `b² − 4ac < 0`. Kept to show where it fails: for a sphere far away,
    /// `b²` and `4ac` are nearly equal large numbers and their difference is
    /// rounding noise (`tests/shapes.rs`).
    ///
    /// ```
    /// use raytrace::{sphere::{Roots, Sphere}, Ray};
    /// use glam::Vec3;
    /// let s = Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0);
    /// let roots = s.roots_naive_quadratic(&Ray::new(Vec3::ZERO, -Vec3::Z));
    /// assert_eq!(roots, Some(Roots { near: 4.0, far: 6.0 }));
    /// ```
    pub fn roots_naive_quadratic(&self, ray: &Ray) -> Option<Roots> {
        let f = ray.origin - self.center;
        let a = ray.direction.dot(ray.direction);
        let b = 2.0 * f.dot(ray.direction);
        let c = f.dot(f) - self.radius * self.radius;
        let discriminant = b * b - 4.0 * a * c;
        if discriminant < 0.0 {
            return None;
        }
        let root = discriminant.sqrt();
        Some(Roots::ordered(
            (-b - root) / (2.0 * a),
            (-b + root) / (2.0 * a),
        ))
    }

    /// The roots by the chapter's geometric method (exercise 10): `t = a ∓ √d_sqr`.
    ///
    /// - `PO = C − O`, from the ray's origin to the centre;
    /// - `a = PO·D`, the distance along the (unit) ray to the point closest to the centre;
    /// - `|PO|² − a²` is the squared distance from the centre to the ray (Pythagoras), so
    ///   `d_sqr = r² − (|PO|² − a²)` is the squared half chord;
    /// - `d_sqr < 0`: the ray's line passes farther than `r` from the centre, a miss.
    ///
    /// `ray.direction` must be unit length.
    ///
    /// ```
    /// use raytrace::{sphere::{Roots, Sphere}, Ray};
    /// use glam::Vec3;
    /// let s = Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0);
    /// assert_eq!(s.roots_geometric(&Ray::new(Vec3::ZERO, -Vec3::Z)), Some(Roots { near: 4.0, far: 6.0 }));
    /// // Passing 2 from the centre: d_sqr = 1 − 4 < 0.
    /// assert_eq!(s.roots_geometric(&Ray::new(Vec3::new(2.0, 0.0, 0.0), -Vec3::Z)), None);
    /// ```
    #[doc(alias = "geometric method")]
    // ANCHOR: roots_geometric
    pub fn roots_geometric(&self, ray: &Ray) -> Option<Roots> {
        debug_assert!(ray.direction.is_normalized(), "D must be unit length");
        let po = self.center - ray.origin;
        let a = po.dot(ray.direction);
        let d_sqr = self.radius * self.radius - (po.dot(po) - a * a);
        if d_sqr < 0.0 {
            return None;
        }
        let half_chord = d_sqr.sqrt();
        Some(Roots::ordered(a - half_chord, a + half_chord))
    }
    // ANCHOR_END: roots_geometric

    /// The roots computed to nearly full `f32` precision (Ray Tracing Gems ch. 7), the default.
    ///
    /// - `PO = C − O`, `a = PO·D` as in the geometric method;
    /// - `d_sqr = r² − |PO − a·D|²`: the squared distance from the centre to
    ///   the ray computed from the vector `PO − a·D` itself, not as the
    ///   difference `|PO|² − a²` of two large squares;
    /// - `q = a + sign(a)·√d_sqr` adds two numbers of the same sign (no
    ///   cancellation): it is the root farther from `t = 0`;
    /// - the other root is `c/q` with `c = |PO|² − r²`, since the product of
    ///   the two roots of `t² − 2a·t + c = 0` is `c` (Vieta).
    ///
    /// `ray.direction` must be unit length.
    ///
    /// ```
    /// use raytrace::{sphere::{Roots, Sphere}, Ray};
    /// use glam::Vec3;
    /// let s = Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0);
    /// assert_eq!(s.roots(&Ray::new(Vec3::ZERO, -Vec3::Z)), Some(Roots { near: 4.0, far: 6.0 }));
    /// ```
    #[doc(alias = "Ray Tracing Gems")]
    // ANCHOR: roots_precise
    pub fn roots(&self, ray: &Ray) -> Option<Roots> {
        debug_assert!(ray.direction.is_normalized(), "D must be unit length");
        let po = self.center - ray.origin;
        let a = po.dot(ray.direction);
        let to_centre = po - a * ray.direction;
        let d_sqr = self.radius * self.radius - to_centre.dot(to_centre);
        if d_sqr < 0.0 {
            return None;
        }
        let half_chord = d_sqr.sqrt();
        let q = a + half_chord.copysign(a);
        if q == 0.0 {
            // a = 0 and d_sqr = 0: the origin lies on the sphere, tangentially.
            return Some(Roots {
                near: 0.0,
                far: 0.0,
            });
        }
        let c = po.dot(po) - self.radius * self.radius;
        Some(Roots::ordered(c / q, q))
    }
    // ANCHOR_END: roots_precise

    /// The sphere's (u, v) at a point with outward unit normal `normal`: longitude and latitude, in `[0, 1]²`.
    ///
    /// `u = 1/2 + atan2(N_x, N_z)/2π`, `v = 1/2 + asin(N_y)/π`: with y up,
    /// `v = 0` at the south pole, `1` at the north pole; `u = 1/2` on the
    /// side facing +z (towards the default camera), growing eastwards
    /// (towards +x), with the seam at −z.
    ///
    /// ```
    /// use raytrace::sphere::Sphere;
    /// use glam::{Vec2, Vec3};
    /// assert_eq!(Sphere::uv(Vec3::Z), Vec2::new(0.5, 0.5));
    /// assert_eq!(Sphere::uv(Vec3::Y).y, 1.0);
    /// assert_eq!(Sphere::uv(Vec3::X), Vec2::new(0.75, 0.5));
    /// ```
    #[doc(alias = "longitude")]
    #[doc(alias = "latitude")]
    pub fn uv(normal: Vec3) -> Vec2 {
        let u = 0.5 + normal.x.atan2(normal.z) / TAU;
        let v = 0.5 + normal.y.clamp(-1.0, 1.0).asin() / PI;
        Vec2::new(u.clamp(0.0, 1.0), v)
    }

    /// The hit record at ray parameter `t`: point `O + t·D`, outward normal `(P − C)/r`, (u, v).
    pub fn hit_at(&self, ray: &Ray, t: f32) -> Hit {
        let point = ray.at(t);
        let normal = ((point - self.center) / self.radius).normalize();
        Hit {
            t,
            point,
            normal,
            uv: Sphere::uv(normal),
        }
    }

    /// The nearest hit in `(t_min, t_max)` by [`roots_naive_quadratic`](Self::roots_naive_quadratic).
    pub fn intersect_naive_quadratic(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        let t = self.roots_naive_quadratic(ray)?.first_in(t_min, t_max)?;
        Some(self.hit_at(ray, t))
    }

    /// The nearest hit in `(t_min, t_max)` by the chapter's [`roots_geometric`](Self::roots_geometric).
    pub fn intersect_geometric(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        let t = self.roots_geometric(ray)?.first_in(t_min, t_max)?;
        Some(self.hit_at(ray, t))
    }
}

impl Intersect for Sphere {
    /// The nearest hit in `(t_min, t_max)` by the precise [`Sphere::roots`].
    ///
    /// A ray starting inside the sphere hits its far side (the normal then
    /// points along the ray: out of the solid).
    fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        let t = self.roots(ray)?.first_in(t_min, t_max)?;
        Some(self.hit_at(ray, t))
    }
}

impl Bounded for Sphere {
    /// The cube `C ± r`.
    fn bounds(&self) -> Aabb {
        Aabb::new(
            self.center - Vec3::splat(self.radius),
            self.center + Vec3::splat(self.radius),
        )
    }
}

impl Primitive for Sphere {
    /// The nearer root of the precise [`Sphere::roots`] in `(t_min, t_max)`.
    #[inline(always)]
    fn intersect_t(&self, ray: &PreparedRay, t_min: f32, t_max: f32) -> Option<f32> {
        self.roots(&ray.ray)?.first_in(t_min, t_max)
    }

    /// Arvo's test: the squared distance from the centre to the box is at most `r²`.
    ///
    /// ```
    /// use raytrace::{accel::Primitive, sphere::Sphere};
    /// use glam::Vec3;
    /// let s = Sphere::new(Vec3::ZERO, 1.0);
    /// assert!(s.overlaps_box(Vec3::new(1.4, 0.0, 0.0), Vec3::splat(0.5))); // a face 0.9 away
    /// // The box's corner nearest the centre is (0.6, 0.6, 0.6), 1.04 away: its box overlaps, the sphere does not.
    /// assert!(!s.overlaps_box(Vec3::splat(1.1), Vec3::splat(0.5)));
    /// ```
    fn overlaps_box(&self, centre: Vec3, half: Vec3) -> bool {
        let outside = ((self.center - centre).abs() - half).max(Vec3::ZERO);
        outside.length_squared() <= self.radius * self.radius
    }

    /// `n·C ± r·|n|`, widened by the rounding of both.
    fn slab(&self, n: Vec3) -> Slab {
        let (s, error) = project(n, self.center);
        let reach = self.radius * n.length() * (1.0 + gamma(3));
        Slab {
            lo: s - error - reach,
            hi: s + error + reach,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn an_origin_inside_hits_the_far_side_with_the_normal_pointing_out() {
        let s = Sphere::new(Vec3::ZERO, 2.0);
        let hit = s
            .intersect(&Ray::new(Vec3::ZERO, Vec3::X), 0.0, f32::INFINITY)
            .unwrap();
        assert_eq!(hit.t, 2.0);
        assert_eq!(hit.normal, Vec3::X);
    }

    #[test]
    fn a_sphere_behind_the_ray_is_missed() {
        let s = Sphere::new(Vec3::new(0.0, 0.0, 5.0), 1.0);
        assert_eq!(
            s.intersect(&Ray::new(Vec3::ZERO, -Vec3::Z), 0.0, f32::INFINITY),
            None
        );
    }

    proptest! {
        #[test]
        fn the_three_methods_agree_on_an_ordinary_sphere(
            x in -0.9f32..0.9, y in -0.9f32..0.9, cx in -3f32..3.0, cy in -3f32..3.0,
        ) {
            prop_assume!(x * x + y * y < 0.8);
            let s = Sphere::new(Vec3::new(cx, cy, -6.0), 1.0);
            let target = s.center + Vec3::new(x, y, 0.0);
            let ray = Ray::new(Vec3::ZERO, target.normalize());
            let naive = s.roots_naive_quadratic(&ray).unwrap();
            let geometric = s.roots_geometric(&ray).unwrap();
            let precise = s.roots(&ray).unwrap();
            for other in [naive, geometric] {
                prop_assert!((other.near - precise.near).abs() < 1e-4);
                prop_assert!((other.far - precise.far).abs() < 1e-4);
            }
        }

        #[test]
        fn the_uv_lie_in_the_unit_square(x in -1f32..1.0, y in -1f32..1.0, z in -1f32..1.0) {
            let n = Vec3::new(x, y, z);
            prop_assume!(n.length() > 1e-3);
            let uv = Sphere::uv(n.normalize());
            prop_assert!(uv.cmpge(Vec2::ZERO).all() && uv.cmple(Vec2::ONE).all());
        }
    }
}
