//! The shapes against `f64` references, against each other, and against brute force.

use glam::{Vec2, Vec3};
use proptest::prelude::*;
use raytrace::aabb::{Aabb, Bounded};
use raytrace::accel::AcceleratorKind;
use raytrace::mesh::TriangleMesh;
use raytrace::objects::Objects;
use raytrace::plane::Plane;
use raytrace::sphere::{Roots, Sphere};
use raytrace::tracer::Object;
use raytrace::triangle::Triangle;
use raytrace::{Intersect, Ray};

/// The exact roots (to f64 precision) for the f32 ray and sphere as given.
fn reference_roots(sphere: &Sphere, ray: &Ray) -> Option<(f64, f64)> {
    let c = sphere.center.as_dvec3();
    let o = ray.origin.as_dvec3();
    let d = ray.direction.as_dvec3();
    let r = f64::from(sphere.radius);
    let a = (c - o).dot(d) / d.dot(d);
    let dist2 = (c - (o + a * d)).length_squared();
    let d_sqr = r * r - dist2;
    if d_sqr < 0.0 {
        return None;
    }
    let h = (d_sqr / d.dot(d)).sqrt();
    Some((a - h, a + h))
}

type RootsFn = fn(&Sphere, &Ray) -> Option<Roots>;
const METHODS: [(&str, RootsFn); 3] = [
    ("naive quadratic", Sphere::roots_naive_quadratic),
    ("geometric", Sphere::roots_geometric),
    ("precise", Sphere::roots),
];

/// How a method did on a set of rays, against the f64 reference.
#[derive(Debug)]
struct Score {
    /// Rays that hit in f64 but not by the method.
    lost: usize,
    /// Rays that miss in f64 but hit by the method.
    false_hits: usize,
    /// The largest error of the near root among the rays that hit in both.
    worst: f64,
}

fn score(sphere: &Sphere, rays: &[Ray], method: RootsFn) -> Score {
    let mut lost = 0;
    let mut worst: f64 = 0.0;
    let mut false_hits = 0;
    for ray in rays {
        match (reference_roots(sphere, ray), method(sphere, ray)) {
            (Some(_), None) => lost += 1,
            (None, Some(_)) => false_hits += 1,
            (Some((near, _)), Some(r)) => worst = worst.max((f64::from(r.near) - near).abs()),
            (None, None) => {}
        }
    }
    Score {
        lost,
        false_hits,
        worst,
    }
}

/// `n` rays from `origin` towards points in the plane through the centre, at
/// `from·r` to `to·r` from the centre (their distance from the centre, up to the
/// small tilt of the ray), spread round it by the golden angle.
fn rays_towards(sphere: &Sphere, origin: Vec3, from: f32, to: f32, n: usize) -> Vec<Ray> {
    (0..n)
        .map(|i| {
            let s = from + (to - from) * (i as f32 + 0.5) / n as f32;
            let phi = i as f32 * 2.399_963; // the golden angle
            let target = sphere.center + sphere.radius * s * Vec3::new(phi.cos(), phi.sin(), 0.0);
            Ray::new(origin, (target - origin).normalize())
        })
        .collect()
}

/// Scores the three methods on `rays`, printing the numbers.
fn scores(what: &str, sphere: &Sphere, rays: &[Ray]) -> [Score; 3] {
    let hits = rays
        .iter()
        .filter(|r| reference_roots(sphere, r).is_some())
        .count();
    METHODS.map(|(name, method)| {
        let s = score(sphere, rays, method);
        println!(
            "{what}: {name}: {} of {hits} hits lost, {} false hits among {} misses, worst |t − t_f64| = {:.2e}",
            s.lost,
            s.false_hits,
            rays.len() - hits,
            s.worst
        );
        s
    })
}

#[test]
fn a_unit_sphere_ten_thousand_units_away_defeats_the_naive_quadratic_and_the_geometric_method() {
    // |PO|² = 10⁸: one ulp of it is 8, so r² − (|PO|² − a²) (and b² − 4ac,
    // ulp 32) keeps no digit of the squared half chord, which is ≤ 1.
    let sphere = Sphere::new(Vec3::new(0.0, 0.0, -1.0e4), 1.0);
    let rays = rays_towards(&sphere, Vec3::ZERO, 0.0, 1.0, 1000);
    let [naive, geometric, precise] = scores("unit sphere at 1e4", &sphere, &rays);
    // Measured: 1.0, 0.97 (a whole radius off) and 5.8e-4 (ulp(1e4) = 9.8e-4).
    assert!(
        naive.worst > 0.5 && geometric.worst > 0.5,
        "{naive:?} {geometric:?}"
    );
    assert!(precise.worst < 1e-3, "{precise:?}");
    assert_eq!(precise.lost, 0);

    // Rays passing 0.9 to 1.1 radii from the centre: half of them miss.
    let rays = rays_towards(&sphere, Vec3::ZERO, 0.9, 1.1, 1000);
    let [naive, geometric, precise] = scores("unit sphere at 1e4, near tangent", &sphere, &rays);
    // Measured: both hit all 500 rays that pass outside the sphere; the precise form none.
    assert!(
        naive.false_hits > 250 && geometric.false_hits > 250,
        "{naive:?} {geometric:?}"
    );
    assert_eq!((precise.false_hits, precise.lost), (0, 0));
}

#[test]
fn near_tangent_rays_lose_their_hit_on_a_sphere_a_thousand_units_away() {
    let sphere = Sphere::new(Vec3::new(0.0, 0.0, -1000.0), 1.0);
    let rays = rays_towards(&sphere, Vec3::ZERO, 0.9, 1.1, 1000);
    let [naive, geometric, precise] = scores("unit sphere at 1e3, near tangent", &sphere, &rays);
    // Measured: 41 and 240 of the 500 hits lost; none.
    assert!(
        naive.lost >= 10 && geometric.lost >= 100,
        "{naive:?} {geometric:?}"
    );
    assert_eq!((precise.lost, precise.false_hits), (0, 0));
    assert!(precise.worst < 1e-3, "{precise:?}");
}

#[test]
fn a_tiny_sphere_gets_a_fifth_of_its_radius_wrong_with_the_naive_forms() {
    // r = 10⁻³ at distance 1: the squared half chord (≤ 10⁻⁶) is computed
    // as the difference of two numbers near 1, whose ulp is 1.2·10⁻⁷.
    let sphere = Sphere::new(Vec3::new(0.0, 0.0, -1.0), 1e-3);
    let rays = rays_towards(&sphere, Vec3::ZERO, 0.0, 1.0, 1000);
    let [naive, geometric, precise] = scores("r = 1e-3 at 1", &sphere, &rays);
    // Measured: 2.1e-4 and 2.1e-4 (21% of r), 1.0e-7 (0.01% of r).
    assert!(
        naive.worst > 5e-5 && geometric.worst > 5e-5,
        "{naive:?} {geometric:?}"
    );
    assert!(precise.worst < 1e-6, "{precise:?}");

    let rays = rays_towards(&sphere, Vec3::ZERO, 0.9, 1.1, 1000);
    let [naive, geometric, precise] = scores("r = 1e-3 at 1, near tangent", &sphere, &rays);
    // Measured: 33 and 321 false hits among 500 misses; none.
    assert!(
        naive.false_hits >= 5 && geometric.false_hits >= 50,
        "{naive:?} {geometric:?}"
    );
    assert_eq!((precise.false_hits, precise.lost), (0, 0));
}

#[test]
fn a_ray_through_a_floor_has_the_hit_points_x_and_z_as_its_uv() {
    let floor = Plane::new(Vec3::ZERO, Vec3::Y);
    let eye = Vec3::new(0.3, 2.0, 5.0);
    for i in 0..100 {
        let target = Vec3::new(i as f32 * 0.37 - 18.0, 0.0, -(i as f32) * 0.71);
        let ray = Ray::new(eye, (target - eye).normalize());
        let hit = floor.intersect(&ray, 0.0, f32::INFINITY).unwrap();
        assert_eq!(hit.uv, Vec2::new(hit.point.x, hit.point.z));
        assert_eq!(hit.normal, Vec3::Y);
    }
}

#[test]
fn every_scene_structure_finds_a_meshs_nearest_hit_as_testing_every_triangle_does() {
    // The teapot at N = 6: 32·2·36 = 2304 triangles, with vertex normals.
    let teapot = TriangleMesh::new(shading::teapot::teapot(6));
    let bounds = teapot.bounds();
    let eye = bounds.centre() + Vec3::new(0.5, 1.5, 6.0);
    for kind in AcceleratorKind::ALL {
        let object = Object {
            shape: Box::new(teapot.clone()),
            material: Default::default(),
            hook: None,
        };
        let objects = Objects::with_accelerator(vec![object], kind);
        let mut hits = 0;
        for j in 0..24 {
            for i in 0..24 {
                let target =
                    bounds.min + bounds.extent() * Vec3::new(i as f32 / 23.0, j as f32 / 23.0, 0.5);
                let ray = Ray::new(eye, (target - eye).normalize());
                let fast = objects.closest_hit(&ray, 0.0, f32::INFINITY);
                let slow = teapot.intersect(&ray, 0.0, f32::INFINITY);
                assert_eq!(fast, slow.map(|hit| (hit, 0)), "{kind}: ray {i}, {j}");
                hits += usize::from(slow.is_some());
            }
        }
        assert!(hits > 100, "only {hits} rays hit the teapot");
    }
}

#[test]
fn a_mesh_with_vertex_normals_interpolates_them_and_one_without_uses_the_face_normal() {
    let smooth = TriangleMesh::new(shading::sphere::icosphere(3));
    let mut bare_mesh = shading::sphere::icosphere(3);
    bare_mesh.normals = None;
    let faceted = TriangleMesh::new(bare_mesh);
    for i in 0..50 {
        let d = Vec3::new((i as f32 * 0.7).sin(), (i as f32 * 1.3).cos(), -1.0).normalize();
        let ray = Ray::new(-3.0 * d, d);
        let s = smooth.intersect(&ray, 0.0, f32::INFINITY).unwrap();
        let f = faceted.intersect(&ray, 0.0, f32::INFINITY).unwrap();
        assert_eq!(s.t, f.t);
        // The interpolated normal is close to the true sphere's at the point...
        assert!((s.normal - s.point.normalize()).length() < 0.02);
        // ...and the face normal is the triangle's, perpendicular to its edges.
        assert!(f.normal.is_normalized() && f.normal.dot(f.point) > 0.98 * f.point.length());
        // No (u, v) in the mesh: the barycentric (b1, b2).
        assert!(f.uv.cmpge(Vec2::ZERO).all() && f.uv.x + f.uv.y <= 1.0 + 1e-6);
    }
}

#[test]
fn a_mesh_sphere_and_an_analytic_sphere_agree_to_the_tessellation_error() {
    let mesh = TriangleMesh::new(shading::sphere::icosphere(4));
    let sphere = Sphere::new(Vec3::ZERO, 1.0);
    for i in 0..100 {
        let d = Vec3::new((i as f32 * 0.9).sin(), (i as f32 * 0.4).cos(), -1.0).normalize();
        let ray = Ray::new(-4.0 * d, d);
        let m = mesh.intersect(&ray, 0.0, f32::INFINITY).unwrap();
        let s = sphere.intersect(&ray, 0.0, f32::INFINITY).unwrap();
        // Level 4: the polyhedron lies within 0.3% of the unit sphere.
        assert!(m.t >= s.t - 1e-5 && m.t - s.t < 0.01, "{} vs {}", m.t, s.t);
        assert!(m.normal.dot(s.normal) > 0.999);
    }
}

/// The box, grown by a relative 10⁻⁵ (plus 10⁻⁶) for the hit point's rounding.
fn loosely_contains(b: Aabb, p: Vec3) -> bool {
    let slack = Vec3::splat(1e-6) + 1e-5 * b.min.abs().max(b.max.abs());
    Aabb::new(b.min - slack, b.max + slack).contains(p)
}

proptest! {
    #[test]
    fn every_hit_point_lies_in_its_shapes_bounds(
        ox in -5f32..5.0, oy in -5f32..5.0, tx in -1f32..1.0, ty in -1f32..1.0, tz in -1f32..1.0,
    ) {
        let origin = Vec3::new(ox, oy, 6.0);
        let target = Vec3::new(tx, ty, tz);
        let ray = Ray::new(origin, (target - origin).normalize());
        let sphere = Sphere::new(Vec3::new(0.2, -0.1, 0.3), 0.9);
        let triangle = Triangle::new(Vec3::new(-1.0, -1.0, 0.5), Vec3::new(1.0, -0.8, -0.5), Vec3::new(0.1, 1.0, 0.0));
        let floor = Plane::new(Vec3::new(0.0, -0.5, 0.0), Vec3::Y);
        let mesh = TriangleMesh::new(shading::sphere::icosphere(1));
        let shapes: [(&dyn Intersect, Aabb); 4] = [
            (&sphere, sphere.bounds()),
            (&triangle, triangle.bounds()),
            (&floor, floor.bounds()),
            (&mesh, mesh.bounds()),
        ];
        for (shape, bounds) in shapes {
            if let Some(hit) = shape.intersect(&ray, 0.0, f32::INFINITY) {
                prop_assert!(loosely_contains(bounds, hit.point), "{hit:?} outside {bounds:?}");
                // And the ray does enter the box.
                prop_assert!(bounds.hit(&ray, 0.0, f32::INFINITY).is_some());
            }
        }
    }
}
