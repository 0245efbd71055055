//! Shadow acne: a shadow ray that hits the very surface it leaves, measured, and its two remedies.
//!
//! For a grid of primary rays from the eye, each hit point on the lit side
//! sends a shadow ray towards a light that nothing else blocks; every hit of
//! that shadow ray is a self-hit (acne). The fraction of self-hits is
//! counted for a sphere and a tilted plane, near the origin and at
//! coordinates around 10⁴ and 10⁵, with no remedy (`t_min = 0`), with the fixed
//! [`SHADOW_EPSILON`] along t, and with the origin offset scaled to the hit
//! point's magnitude ([`spawn_ray`]).

use glam::Vec3;
use raytrace::offset::{SHADOW_EPSILON, spawn_ray};
use raytrace::plane::Plane;
use raytrace::sphere::Sphere;
use raytrace::{Intersect, Ray};

/// How a shadow ray is started at a hit point.
#[derive(Clone, Copy, Debug)]
enum Remedy {
    /// From the hit point itself, `t_min = 0`.
    None,
    /// From the hit point, ignoring hits at `t < SHADOW_EPSILON`.
    FixedEpsilon,
    /// From the hit point offset along the normal by ulps of its coordinates, `t_min = 0`.
    ScaledOffset,
}

/// The scene of one measurement: a shape, an eye, a point light, all moved by `shift`.
struct Setup<'a> {
    shape: &'a dyn Intersect,
    eye: Vec3,
    /// The point the primary rays are aimed around.
    aim: Vec3,
    light: Vec3,
}

/// The share of lit hit points whose shadow ray hits the shape itself, and how many points there were.
fn acne(setup: &Setup, remedy: Remedy) -> (f64, usize) {
    let n = 60;
    let mut lit = 0;
    let mut self_hits = 0;
    for j in 0..n {
        for i in 0..n {
            let offset = Vec3::new(i as f32 / n as f32 - 0.5, j as f32 / n as f32 - 0.5, 0.0) * 1.6;
            let ray = Ray::new(setup.eye, (setup.aim + offset - setup.eye).normalize());
            let Some(hit) = setup.shape.intersect(&ray, 0.0, f32::INFINITY) else {
                continue;
            };
            let to_light = setup.light - hit.point;
            let distance = to_light.length();
            let l = to_light / distance;
            if hit.normal.dot(l) <= 0.1 {
                continue; // in the shape's own shade, or grazing
            }
            lit += 1;
            let (shadow, t_min) = match remedy {
                Remedy::None => (Ray::new(hit.point, l), 0.0),
                Remedy::FixedEpsilon => (Ray::new(hit.point, l), SHADOW_EPSILON),
                Remedy::ScaledOffset => (spawn_ray(hit.point, hit.normal, l), 0.0),
            };
            if setup.shape.intersect(&shadow, t_min, distance).is_some() {
                self_hits += 1;
            }
        }
    }
    (self_hits as f64 / lit as f64, lit)
}

fn measure(what: &str, setup: &Setup) -> [f64; 3] {
    [Remedy::None, Remedy::FixedEpsilon, Remedy::ScaledOffset].map(|remedy| {
        let (fraction, lit) = acne(setup, remedy);
        println!(
            "{what}, {remedy:?}: {:.1}% of {lit} lit points shadow themselves",
            100.0 * fraction
        );
        fraction
    })
}

/// A sphere of radius 1.3 five units in front of the eye, lit from the upper right.
fn sphere_scene(shift: Vec3) -> [f64; 3] {
    let sphere = Sphere::new(shift + Vec3::new(0.5, 0.2, -5.0), 1.3);
    let setup = Setup {
        shape: &sphere,
        eye: shift,
        aim: sphere.center,
        light: shift + Vec3::new(5.0, 6.0, 2.0),
    };
    measure(&format!("sphere at {shift}"), &setup)
}

/// A plane tilted about 20° from the horizontal, seen from above, lit from above.
fn plane_scene(shift: Vec3) -> [f64; 3] {
    let plane = Plane::new(shift + Vec3::new(0.0, -1.0, 0.0), Vec3::new(0.3, 1.0, 0.2));
    let setup = Setup {
        shape: &plane,
        eye: shift + Vec3::new(0.0, 1.0, 3.0),
        aim: shift + Vec3::new(0.0, -1.0, -2.0),
        light: shift + Vec3::new(-3.0, 8.0, 1.0),
    };
    measure(&format!("tilted plane at {shift}"), &setup)
}

/// Far from the origin: one ulp of 10⁴ is 2⁻¹⁰ ≈ 10⁻³, as large as `SHADOW_EPSILON`.
const FAR: [Vec3; 2] = [Vec3::splat(1.0e4), Vec3::new(1.0e4, -3.0e3, 7.0e3)];

/// Farther: one ulp of 10⁵ is 2⁻⁷ ≈ 8·10⁻³, eight times `SHADOW_EPSILON`.
const FARTHER: [Vec3; 2] = [Vec3::splat(1.0e5), Vec3::new(1.0e5, -3.0e4, 7.0e4)];

#[test]
fn shadow_rays_from_f32_hit_points_hit_their_own_surface_without_an_offset() {
    let [sphere, ..] = sphere_scene(Vec3::ZERO);
    let [plane, ..] = plane_scene(Vec3::ZERO);
    // Measured: 50.8% of 3316 points on the sphere, 37.5% of 3600 on the plane.
    assert!(sphere > 0.1 && plane > 0.1, "{sphere}, {plane}");
}

#[test]
fn the_fixed_shadow_epsilon_removes_the_acne_near_the_origin() {
    let [_, sphere, _] = sphere_scene(Vec3::ZERO);
    let [_, plane, _] = plane_scene(Vec3::ZERO);
    assert_eq!((sphere, plane), (0.0, 0.0));
}

#[test]
fn the_fixed_shadow_epsilon_fails_at_coordinates_of_a_hundred_thousand() {
    for shift in FARTHER {
        let [none, sphere, _] = sphere_scene(shift);
        assert!(none > 0.1, "{none}");
        let [none, plane, _] = plane_scene(shift);
        assert!(none > 0.1, "{none}");
        // Measured: 43.3% and 43.4% on the sphere, 35.2% and 16.2% on the plane. (At 10⁴,
        // where one ulp is about SHADOW_EPSILON, it begins: 6.9% and 2.5% on the sphere.)
        assert!(sphere > 0.1 && plane > 0.1, "{shift}: {sphere}, {plane}");
    }
}

#[test]
fn the_offset_scaled_to_the_hit_points_magnitude_removes_the_acne_near_and_far() {
    for shift in [Vec3::ZERO, Vec3::splat(1.0e3)].into_iter().chain(FAR) {
        let [_, _, sphere] = sphere_scene(shift);
        let [_, _, plane] = plane_scene(shift);
        assert_eq!((sphere, plane), (0.0, 0.0), "{shift}");
    }
}

#[test]
fn a_ray_spawned_into_a_sphere_hits_its_far_side_not_the_point_it_leaves() {
    for shift in [Vec3::ZERO].into_iter().chain(FAR) {
        let sphere = Sphere::new(shift + Vec3::new(0.0, 0.0, -5.0), 1.0);
        for i in 0..100 {
            let target = sphere.center + Vec3::new(0.009 * i as f32 - 0.45, 0.3, 0.0);
            let ray = Ray::new(shift, (target - shift).normalize());
            let hit = sphere.intersect(&ray, 0.0, f32::INFINITY).unwrap();
            // Straight on, as a refracted ray with eta = 1 would go.
            let inside = spawn_ray(hit.point, hit.normal, ray.direction);
            let far = sphere.intersect(&inside, 0.0, f32::INFINITY).unwrap();
            let roots = sphere.roots(&ray).unwrap();
            let chord = roots.far - roots.near;
            // It leaves from the far side of the sphere, not from where it entered
            // (at 10⁴ the origin moved by up to 0.25 along the normal: 256 ulps).
            let off_surface = ((far.point - sphere.center).length() - sphere.radius).abs();
            assert!(off_surface < 2e-3, "{shift}: {off_surface}");
            assert!(far.t > 0.5 * chord, "{shift}: {} vs {chord}", far.t);
        }
    }
}
