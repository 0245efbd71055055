//! Shadow acne: a shadow ray that hits the very surface it leaves, measured, and its two remedies.
//!
//! For a grid of primary rays from the eye, each hit point on the lit side
//! sends a shadow ray towards a light that nothing else blocks; every hit of
//! that shadow ray is a self-hit (acne). The fraction of self-hits is
//! counted for a sphere and a tilted plane, near the origin and at
//! coordinates around 10⁴, with no remedy (`t_min = 0`), with the fixed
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
        println!("{what}, {remedy:?}: {:.1}% of {lit} lit points shadow themselves", 100.0 * fraction);
        fraction
    })
}

fn sphere_scene(shift: Vec3, c: Vec3, r: f32) -> [f64; 3] {
    let sphere = Sphere::new(shift + c, r);
    let setup = Setup { shape: &sphere, eye: shift, aim: sphere.center, light: shift + Vec3::new(5.0, 6.0, 2.0) };
    measure(&format!("sphere at {shift}"), &setup)
}

fn plane_scene(shift: Vec3) -> [f64; 3] {
    let plane = Plane::new(shift + Vec3::new(0.0, -1.0, 0.0), Vec3::new(0.3, 1.0, 0.2));
    let setup = Setup { shape: &plane, eye: shift + Vec3::new(0.0, 1.0, 3.0), aim: shift + Vec3::new(0.0, -1.0, -2.0), light: shift + Vec3::new(-3.0, 8.0, 1.0) };
    measure(&format!("tilted plane at {shift}"), &setup)
}

#[test]
fn explore() {
    for shift in [Vec3::ZERO, Vec3::splat(1.0e4), Vec3::new(1.0e4, -3.0e3, 7.0e3), Vec3::splat(1.0e3)] {
        for (c, r) in [(Vec3::new(0.3, 0.2, -4.0), 1.0), (Vec3::new(0.5, 0.2, -5.0), 1.3), (Vec3::new(0.5, 0.2, -3.0), 0.7), (Vec3::new(1.5, 2.2, -7.0), 1.1), (Vec3::new(0.5, 0.2, -9.0), 1.3)] {
        sphere_scene(shift, c, r); }
        plane_scene(shift);
    }
}
