//! One conformance suite for every acceleration structure of section 5.3.5, always checked against brute force.
//!
//! Each test is one property, checked for every structure in turn
//! ([`AcceleratorKind::ALL`]); every assertion names the structure. The
//! oracle is [`BruteForce`]'s nearest *primitive* (not the nearest box, the
//! bug of bvh #159), and the agreement is exact: the same `t`, bit for bit,
//! and the same primitive (where two are hit at exactly the same `t`, the
//! lower index, by the structures' common rule). Every comparison also
//! checks the shadow-ray query: `any_hit` must agree with brute force's
//! `closest_hit(..).is_some()`.
//!
//! The scenes: random triangle soups, the teapot (N = 8) and the bunny,
//! overlapping and nested primitives, all primitives in one plane (flat
//! boxes), rays parallel to an axis from points on the boxes' faces (`0·∞`
//! in a slab test), rays starting inside the scene, an empty scene, one
//! primitive, rays that miss; and scenes of spheres and triangles mixed, as
//! the tracer builds them ([`ScenePrimitive`]: a sphereflake, nested and
//! duplicated spheres, a teapot), queried the way the tracer queries them:
//! primary rays, secondary rays from the hit points with `t_min` =
//! [`RAY_EPSILON`], and shadow segments to lights over
//! `(SHADOW_EPSILON, d − SHADOW_EPSILON)`.

use glam::Vec3;
use lighting::random::SplitMix64;
use raytrace::Ray;
use raytrace::accel::{Accelerator, AcceleratorKind, BruteForce, Primitive, Stats};
use raytrace::figures::primary_rays::{PrimaryRays, benchmark_teapot, mesh_triangles};
use raytrace::objects::ScenePrimitive;
use raytrace::offset::{RAY_EPSILON, SHADOW_EPSILON};
use raytrace::sphere::Sphere;
use raytrace::sphereflake::sphereflake;
use raytrace::triangle::Triangle;
use shading::mesh::Mesh;
use shading::mesh::Up;

// ---------------------------------------------------------------------------
// Scenes and rays
// ---------------------------------------------------------------------------

/// A point with components uniform in `[-scale, scale)`.
fn random_point(rng: &mut SplitMix64, scale: f32) -> Vec3 {
    Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * (2.0 * scale) - scale
}

/// A uniformly distributed unit vector.
fn random_direction(rng: &mut SplitMix64) -> Vec3 {
    let z = 2.0 * rng.next_f32() - 1.0;
    let phi = std::f32::consts::TAU * rng.next_f32();
    let s = (1.0 - z * z).max(0.0).sqrt();
    Vec3::new(s * phi.cos(), s * phi.sin(), z).normalize()
}

/// `n` triangles scattered in a cube of half-size 2: mostly small, every tenth one large.
fn random_soup(n: usize, seed: u64) -> Vec<Triangle> {
    let mut rng = SplitMix64::new(seed);
    (0..n)
        .map(|k| {
            let size = if k % 10 == 0 { 1.5 } else { 0.2 };
            let c = random_point(&mut rng, 2.0);
            Triangle::new(
                c + random_point(&mut rng, size),
                c + random_point(&mut rng, size),
                c + random_point(&mut rng, size),
            )
        })
        .collect()
}

/// The benchmark's teapot at N = 8: 4,096 triangles, z up.
fn teapot() -> Vec<Triangle> {
    mesh_triangles(&benchmark_teapot(8))
}

/// The Stanford bunny: 3,674 triangles, y up.
fn bunny() -> Vec<Triangle> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../shading/assets/bunny.obj");
    mesh_triangles(&Mesh::load_obj(path).expect("the bunny loads"))
}

/// The benchmark camera's primary rays at `size × size`, all of them.
fn camera_rays(triangles: &[Triangle], up: Up, size: u32) -> Vec<Ray> {
    let rays = PrimaryRays::new(triangles, up, size, size).expect("a mesh with triangles");
    (0..rays.len()).map(|k| rays.ray(k)).collect()
}

/// The smallest box around the primitives, as `(min, max)`.
fn bounds<P: Primitive>(primitives: &[P]) -> (Vec3, Vec3) {
    primitives
        .iter()
        .map(|p| p.bounds())
        .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), b| {
            (lo.min(b.min), hi.max(b.max))
        })
}

/// `n` rays from points around the scene's box aimed at random points inside it.
fn rays_into<P: Primitive>(primitives: &[P], n: usize, seed: u64) -> Vec<Ray> {
    let (lo, hi) = bounds(primitives);
    let (centre, radius) = ((lo + hi) * 0.5, (hi - lo).length());
    let mut rng = SplitMix64::new(seed);
    (0..n)
        .map(|_| {
            let origin = centre + random_direction(&mut rng) * radius;
            let target = lo + (hi - lo) * Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32());
            Ray::new(origin, (target - origin).normalize())
        })
        .collect()
}

/// Overlapping and nested primitives: duplicates, nested copies in one plane and across planes, crossing pairs, a big one over small ones.
fn overlapping_and_nested() -> Vec<Triangle> {
    let base = Triangle::new(
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
    );
    let mut triangles = Vec::new();
    // Ten exact duplicates: every hit is a tie.
    triangles.extend(std::iter::repeat_n(base, 10));
    // Nested copies, shrinking around the same centre, in the same plane and at rising z.
    for k in 1..12 {
        let s = 1.0 - k as f32 * 0.08;
        let shrink = |v: Vec3, z: f32| Vec3::new(v.x * s, v.y * s, z);
        let [a, b, c] = base.vertices;
        triangles.push(Triangle::new(
            shrink(a, 0.0),
            shrink(b, 0.0),
            shrink(c, 0.0),
        ));
        let z = 0.05 * k as f32;
        triangles.push(Triangle::new(shrink(a, z), shrink(b, z), shrink(c, z)));
    }
    // Crossing pairs: each pierces the other.
    let mut rng = SplitMix64::new(99);
    for _ in 0..20 {
        let c = random_point(&mut rng, 1.0);
        triangles.push(Triangle::new(
            c + Vec3::new(-0.5, 0.0, -0.5),
            c + Vec3::new(0.5, 0.0, -0.5),
            c + Vec3::new(0.0, 0.0, 0.5),
        ));
        triangles.push(Triangle::new(
            c + Vec3::new(0.0, -0.5, -0.5),
            c + Vec3::new(0.0, 0.5, -0.5),
            c + Vec3::new(0.0, 0.0, 0.5),
        ));
    }
    // A big triangle whose box holds many small ones.
    triangles.push(Triangle::new(
        Vec3::new(-3.0, -3.0, -1.0),
        Vec3::new(3.0, -3.0, 1.0),
        Vec3::new(0.0, 3.0, 0.3),
    ));
    for _ in 0..60 {
        let c = random_point(&mut rng, 1.5);
        triangles.push(Triangle::new(
            c,
            c + Vec3::new(0.1, 0.0, 0.0),
            c + Vec3::new(0.0, 0.1, 0.02),
        ));
    }
    triangles
}

/// 400 triangles all in the plane y = 0.5: every box is flat in y.
fn coplanar() -> Vec<Triangle> {
    let mut triangles = Vec::new();
    for i in 0..10 {
        for j in 0..20 {
            let (x, z) = (i as f32 * 0.3, j as f32 * 0.15);
            let p = |dx: f32, dz: f32| Vec3::new(x + dx, 0.5, z + dz);
            triangles.push(Triangle::new(p(0.0, 0.0), p(0.3, 0.0), p(0.3, 0.15)));
            triangles.push(Triangle::new(p(0.0, 0.0), p(0.3, 0.15), p(0.0, 0.15)));
        }
    }
    triangles
}

/// The faces of 4 × 4 × 4 unit cubes with integer corners (every other one present), as triangles.
///
/// Every box is flat in some axis and every coordinate is an integer, so
/// rays from integer and half-integer points along the axes start on box
/// faces and run along them.
fn voxels() -> Vec<Triangle> {
    let mut triangles = Vec::new();
    for x in 0..4 {
        for y in 0..4 {
            for z in 0..4 {
                if (x + y + z) % 2 == 1 {
                    continue;
                }
                let o = Vec3::new(x as f32, y as f32, z as f32);
                for axis in 0..3 {
                    let (u, v) = (Vec3::AXES[(axis + 1) % 3], Vec3::AXES[(axis + 2) % 3]);
                    for side in [0.0, 1.0] {
                        let p = o + Vec3::AXES[axis] * side;
                        triangles.push(Triangle::new(p, p + u, p + u + v));
                        triangles.push(Triangle::new(p, p + u + v, p + v));
                    }
                }
            }
        }
    }
    triangles
}

/// Spheres and triangles as the tracer holds them: a level-2 sphereflake, a teapot beside it, a floor of two triangles,
/// a sphere nested in another, and two duplicate spheres (every hit on them a tie).
fn mixed_scene() -> Vec<ScenePrimitive> {
    let mut scene: Vec<ScenePrimitive> = sphereflake(Vec3::new(0.0, 1.0, 0.0), 1.0, 2)
        .into_iter()
        .map(ScenePrimitive::Sphere)
        .collect();
    let teapot = mesh_triangles(&benchmark_teapot(4));
    scene.extend(teapot.into_iter().map(|t| {
        let [a, b, c] = t.vertices.map(|v| v * 0.4 + Vec3::new(2.5, 0.0, 0.5));
        ScenePrimitive::Triangle(Triangle::new(a, b, c))
    }));
    let floor = [
        Vec3::new(-30.0, 0.0, -30.0),
        Vec3::new(30.0, 0.0, -30.0),
        Vec3::new(30.0, 0.0, 30.0),
        Vec3::new(-30.0, 0.0, 30.0),
    ];
    scene.push(ScenePrimitive::Triangle(Triangle::new(
        floor[0], floor[2], floor[1],
    )));
    scene.push(ScenePrimitive::Triangle(Triangle::new(
        floor[0], floor[3], floor[2],
    )));
    let outer = Sphere::new(Vec3::new(-2.5, 0.8, 0.5), 0.8);
    scene.push(ScenePrimitive::Sphere(outer));
    scene.push(ScenePrimitive::Sphere(Sphere::new(outer.center, 0.3)));
    let twin = Sphere::new(Vec3::new(0.5, 0.4, 2.5), 0.4);
    scene.extend([ScenePrimitive::Sphere(twin), ScenePrimitive::Sphere(twin)]);
    scene
}

/// Primary rays through a `size × size` image of a camera looking at the mixed scene.
fn mixed_camera_rays(size: u32) -> Vec<Ray> {
    let eye = Vec3::new(1.0, 3.0, 7.0);
    let look_at = Vec3::new(0.0, 0.8, 0.0);
    let w = (look_at - eye).normalize();
    let u = w.cross(Vec3::Y).normalize();
    let v = u.cross(w);
    (0..size * size)
        .map(|k| {
            let (i, j) = (k % size, k / size);
            let s = (i as f32 + 0.5) / size as f32 - 0.5;
            let t = 0.5 - (j as f32 + 0.5) / size as f32;
            Ray::new(eye, (w + 1.2 * s * u + 1.2 * t * v).normalize())
        })
        .collect()
}

// ---------------------------------------------------------------------------
// The oracle
// ---------------------------------------------------------------------------

/// Every structure built over `scene`, brute force first.
fn all_structures<P: Primitive + 'static>(scene: &[P]) -> Vec<Box<dyn Accelerator<P>>> {
    AcceleratorKind::ALL
        .into_iter()
        .map(|kind| kind.build(scene))
        .collect()
}

/// Checks every structure's closest_hit and any_hit against brute force on every ray, over `(t_min, t_max)`.
fn check_rays<P: Primitive + 'static>(
    structures: &[Box<dyn Accelerator<P>>],
    scene: &[P],
    rays: &[Ray],
    t_min: f32,
    t_max: f32,
) {
    let oracle = BruteForce::new(scene);
    let mut stats = Stats::default();
    for ray in rays {
        let expected = oracle.closest_hit(ray, t_min, t_max, &mut stats);
        for accel in structures {
            let name = accel.name();
            assert_eq!(
                accel.closest_hit(ray, t_min, t_max, &mut stats),
                expected,
                "{name}: not brute force's nearest hit over ({t_min}, {t_max}) for {ray:?}"
            );
            assert_eq!(
                accel.any_hit(ray, t_min, t_max, &mut stats),
                expected.is_some(),
                "{name}: any_hit disagrees with brute force over ({t_min}, {t_max}) for {ray:?}"
            );
        }
    }
}

/// [`check_rays`] on a scene of its own: builds every structure over it first.
fn check_scene<P: Primitive + 'static>(scene: &[P], rays: &[Ray], t_min: f32, t_max: f32) {
    check_rays(&all_structures(scene), scene, rays, t_min, t_max);
}

// ---------------------------------------------------------------------------
// The properties: one test each, for every structure
// ---------------------------------------------------------------------------

#[test]
fn closest_hit_matches_brute_force_on_random_soups() {
    for (n, seed) in [(1, 1), (10, 2), (300, 3), (2000, 4)] {
        let scene = random_soup(n, seed);
        let structures = all_structures(&scene);
        let rays = rays_into(&scene, 400, seed + 100);
        check_rays(&structures, &scene, &rays, 0.0, f32::INFINITY);
        // A t_min > 0, as for a secondary ray.
        let rays = rays_into(&scene, 100, seed + 200);
        check_rays(&structures, &scene, &rays, 0.5, f32::INFINITY);
    }
}

/// The benchmark's teapot at N = 8 (closed patches, shared edges, degenerate triangles) through its own camera.
#[test]
fn closest_hit_matches_brute_force_on_the_teapot() {
    let scene = teapot();
    let structures = all_structures(&scene);
    let rays = camera_rays(&scene, Up::Z, 24);
    check_rays(&structures, &scene, &rays, 0.0, f32::INFINITY);
    check_rays(
        &structures,
        &scene,
        &rays_into(&scene, 200, 5),
        0.0,
        f32::INFINITY,
    );
}

#[test]
fn closest_hit_matches_brute_force_on_the_bunny() {
    let scene = bunny();
    let structures = all_structures(&scene);
    let rays = camera_rays(&scene, Up::Y, 24);
    check_rays(&structures, &scene, &rays, 0.0, f32::INFINITY);
    check_rays(
        &structures,
        &scene,
        &rays_into(&scene, 200, 6),
        0.0,
        f32::INFINITY,
    );
}

/// Duplicates, nested and crossing triangles: overlapping and nested boxes, and ties in t.
#[test]
fn overlapping_and_nested_primitives_match_brute_force() {
    let scene = overlapping_and_nested();
    let structures = all_structures(&scene);
    check_rays(
        &structures,
        &scene,
        &rays_into(&scene, 600, 7),
        0.0,
        f32::INFINITY,
    );
    // Straight down through the nested copies.
    let mut rng = SplitMix64::new(8);
    let down: Vec<Ray> = (0..200)
        .map(|_| {
            let p = random_point(&mut rng, 1.0);
            Ray::new(Vec3::new(p.x, p.y, 5.0), -Vec3::Z)
        })
        .collect();
    check_rays(&structures, &scene, &down, 0.0, f32::INFINITY);
}

/// All triangles in one plane: flat boxes, hit across the plane and missed by rays in it.
#[test]
fn coplanar_primitives_in_flat_boxes_match_brute_force() {
    let scene = coplanar();
    let structures = all_structures(&scene);
    check_rays(
        &structures,
        &scene,
        &rays_into(&scene, 400, 9),
        0.0,
        f32::INFINITY,
    );
    let mut rng = SplitMix64::new(10);
    let mut rays = Vec::new();
    for _ in 0..200 {
        let p = Vec3::new(3.0 * rng.next_f32(), 0.5, 3.0 * rng.next_f32());
        // Straight across the plane, and obliquely.
        rays.push(Ray::new(p + Vec3::Y, -Vec3::Y));
        rays.push(Ray::new(
            p - Vec3::new(0.3, 1.0, 0.2),
            Vec3::new(0.3, 1.0, 0.2).normalize(),
        ));
        // In the plane itself (D_y = 0): along an axis and obliquely.
        rays.push(Ray::new(p - Vec3::X * 4.0, Vec3::X));
        let phi = std::f32::consts::TAU * rng.next_f32();
        rays.push(Ray::new(p, Vec3::new(phi.cos(), 0.0, phi.sin())));
    }
    check_rays(&structures, &scene, &rays, 0.0, f32::INFINITY);
}

/// Rays along ±x, ±y, ±z from integer and half-integer points: on box faces, so `(min − O)·(1/0)` would be `0·∞`.
#[test]
fn rays_parallel_to_an_axis_match_brute_force() {
    let scene = voxels();
    let mut rays = Vec::new();
    for a in 0..9 {
        for b in 0..9 {
            let (u, v) = (a as f32 * 0.5, b as f32 * 0.5);
            for axis in 0..3 {
                let d = Vec3::AXES[axis];
                let mut start = [0.0; 3];
                start[(axis + 1) % 3] = u;
                start[(axis + 2) % 3] = v;
                for (from, dir) in [(-1.0, d), (5.0, -d), (1.5, d), (2.0, -d)] {
                    start[axis] = from;
                    rays.push(Ray::new(Vec3::from_array(start), dir));
                }
            }
        }
    }
    check_scene(&scene, &rays, 0.0, f32::INFINITY);
    // The same on the teapot, whose boxes have arbitrary coordinates.
    let scene = teapot();
    let mut rng = SplitMix64::new(11);
    let rays: Vec<Ray> = (0..300)
        .map(|k| {
            let p = random_point(&mut rng, 3.0) + Vec3::new(0.0, 0.0, 1.5);
            let d = Vec3::AXES[k % 3] * if k % 2 == 0 { 1.0 } else { -1.0 };
            Ray::new(p - 6.0 * d, d)
        })
        .collect();
    check_scene(&scene, &rays, 0.0, f32::INFINITY);
}

/// Rays that start inside the scene's bounds (and inside the teapot), in every direction.
#[test]
fn rays_starting_inside_the_bounds_match_brute_force() {
    for scene in [random_soup(500, 12), teapot()] {
        let (lo, hi) = bounds(&scene);
        let mut rng = SplitMix64::new(13);
        let rays: Vec<Ray> = (0..400)
            .map(|_| {
                let origin =
                    lo + (hi - lo) * Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32());
                Ray::new(origin, random_direction(&mut rng))
            })
            .collect();
        check_scene(&scene, &rays, 0.0, f32::INFINITY);
    }
}

/// No primitives: nothing is hit, by either query, and nothing is tested.
#[test]
fn an_empty_scene_hits_nothing() {
    let mut rng = SplitMix64::new(14);
    let rays: Vec<Ray> = (0..50)
        .map(|_| Ray::new(random_point(&mut rng, 2.0), random_direction(&mut rng)))
        .chain([Ray::new(Vec3::ZERO, Vec3::X)])
        .collect();
    for accel in all_structures::<ScenePrimitive>(&[]) {
        let mut stats = Stats::default();
        for ray in &rays {
            assert_eq!(
                accel.closest_hit(ray, 0.0, f32::INFINITY, &mut stats),
                None,
                "{}",
                accel.name()
            );
            assert!(
                !accel.any_hit(ray, 0.0, f32::INFINITY, &mut stats),
                "{}",
                accel.name()
            );
        }
        assert_eq!(stats.primitive_tests, 0, "{}", accel.name());
    }
}

/// A single triangle: hit where brute force hits it, at its index 0, missed beside it and beyond `t_max`.
#[test]
fn one_primitive_is_found() {
    let scene = [Triangle::new(
        Vec3::new(0.0, 0.0, -2.0),
        Vec3::new(1.0, 0.0, -2.0),
        Vec3::new(0.0, 1.0, -2.0),
    )];
    let through = Ray::new(Vec3::new(0.25, 0.25, 0.0), -Vec3::Z);
    let structures = all_structures(&scene);
    for accel in &structures {
        let hit = accel.closest_hit(&through, 0.0, f32::INFINITY, &mut Stats::default());
        assert_eq!(
            hit.map(|h| (h.t, h.primitive)),
            Some((2.0, 0)),
            "{}",
            accel.name()
        );
        assert!(
            !accel.any_hit(&through, 0.0, 1.9, &mut Stats::default()),
            "{}: a hit beyond t_max",
            accel.name()
        );
    }
    // Through its vertex and along its edge: brute force decides.
    let rays = [
        Ray::new(Vec3::new(0.0, 0.0, 0.0), -Vec3::Z),
        Ray::new(Vec3::new(0.5, 0.0, 0.0), -Vec3::Z),
        Ray::new(Vec3::new(0.5, 0.5, 0.0), -Vec3::Z),
        Ray::new(Vec3::new(0.6, 0.6, 0.0), -Vec3::Z),
        Ray::new(Vec3::new(0.25, 0.25, -4.0), Vec3::Z),
    ];
    check_rays(&structures, &scene, &rays, 0.0, f32::INFINITY);
    check_rays(
        &structures,
        &scene,
        &rays_into(&scene, 100, 15),
        0.0,
        f32::INFINITY,
    );
}

/// Rays pointing away from the scene, or passing beside it: no hit, and (but for brute force) no primitive tested.
#[test]
fn rays_that_miss_everything_hit_nothing() {
    let scene = teapot();
    let structures = all_structures(&scene);
    let (lo, hi) = bounds(&scene);
    let (centre, radius) = ((lo + hi) * 0.5, (hi - lo).length());
    let mut rng = SplitMix64::new(16);
    for _ in 0..200 {
        let away = random_direction(&mut rng);
        let origin = centre + away * radius * 1.5;
        // Straight away from the centre, and at a random angle away.
        let beside = (away + random_direction(&mut rng) * 0.5).normalize();
        for d in [away, beside] {
            if (origin + d * 1e4 - centre).length() < radius {
                continue;
            }
            let ray = Ray::new(origin, d);
            for accel in &structures {
                let mut stats = Stats::default();
                let name = accel.name();
                assert_eq!(
                    accel.closest_hit(&ray, 0.0, f32::INFINITY, &mut stats),
                    None,
                    "{name}: {ray:?}"
                );
                assert!(
                    !accel.any_hit(&ray, 0.0, f32::INFINITY, &mut stats),
                    "{name}"
                );
                // Brute force tests every primitive: the point of the others is not to.
                if d == away && name != "brute_force" {
                    assert_eq!(
                        stats.primitive_tests, 0,
                        "{name}: a ray leaving the scene's box tests no primitive"
                    );
                }
            }
        }
    }
}

/// Shadow rays: any_hit agrees with closest_hit and brute force, stops at the first occluder, and tests no more primitives than closest_hit.
#[test]
fn any_hit_agrees_with_closest_hit_and_tests_no_more() {
    let scene = teapot();
    let oracle = BruteForce::new(&scene);
    let (lo, hi) = bounds(&scene);
    for accel in all_structures(&scene) {
        let name = accel.name();
        let mut rng = SplitMix64::new(17);
        let mut fewer = 0;
        for k in 0..400 {
            // A segment from a point in the box to a "light" outside it: t_max is the light's distance.
            let p = lo + (hi - lo) * Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32());
            let light = (lo + hi) * 0.5 + random_direction(&mut rng) * 8.0;
            let to_light = light - p;
            let ray = Ray::new(p, to_light.normalize());
            let t_max = if k % 2 == 0 {
                to_light.length()
            } else {
                f32::INFINITY
            };
            let (mut closest_stats, mut any_stats) = (Stats::default(), Stats::default());
            let closest = accel.closest_hit(&ray, 0.0, t_max, &mut closest_stats);
            let any = accel.any_hit(&ray, 0.0, t_max, &mut any_stats);
            assert_eq!(
                any,
                closest.is_some(),
                "{name}: any_hit against closest_hit, {ray:?}"
            );
            assert_eq!(
                any,
                oracle.any_hit(&ray, 0.0, t_max, &mut Stats::default()),
                "{name}: any_hit against brute force, {ray:?}"
            );
            assert!(
                any_stats.primitive_tests <= closest_stats.primitive_tests,
                "{name}: any_hit tested {} primitives, closest_hit {}",
                any_stats.primitive_tests,
                closest_stats.primitive_tests
            );
            fewer += usize::from(any_stats.primitive_tests < closest_stats.primitive_tests);
        }
        assert!(fewer > 0, "{name}: any_hit never stopped early");
    }
}

/// Spheres and triangles in one structure, queried as the tracer queries it:
/// primary rays, a secondary ray from each hit, and shadow segments to two lights.
#[test]
fn mixed_spheres_and_triangles_match_brute_force_with_the_tracers_t_ranges() {
    let scene = mixed_scene();
    let structures = all_structures(&scene);
    let oracle = BruteForce::new(&scene);
    let primary = mixed_camera_rays(40);
    check_rays(&structures, &scene, &primary, RAY_EPSILON, f32::INFINITY);
    let lights = [Vec3::new(-4.0, 8.0, 5.0), Vec3::new(6.0, 4.0, 2.0)];
    let mut hits = 0;
    for ray in &primary {
        let Some(hit) = oracle.closest_hit(ray, RAY_EPSILON, f32::INFINITY, &mut Stats::default())
        else {
            continue;
        };
        hits += 1;
        let point = ray.at(hit.t);
        // A secondary ray from the hit point, starting exactly there (the tracer's rule), in a random direction.
        let mut rng = SplitMix64::new(u64::from(hit.primitive));
        let onward = Ray::new(point, random_direction(&mut rng));
        check_rays(&structures, &scene, &[onward], RAY_EPSILON, f32::INFINITY);
        for light in lights {
            let to_light = light - point;
            let distance = to_light.length();
            let shadow = Ray::new(point, to_light / distance);
            let segment = (SHADOW_EPSILON, distance - SHADOW_EPSILON);
            check_rays(&structures, &scene, &[shadow], segment.0, segment.1);
        }
    }
    assert!(
        hits > 1000,
        "only {hits} of 1600 primary rays hit the scene"
    );
}

/// Where primitives are hit at exactly the same t (duplicates), every structure reports the lower index, as brute force does.
#[test]
fn a_tie_in_t_goes_to_the_lower_index_in_every_structure() {
    // The duplicate spheres are the last two primitives of the mixed scene.
    let scene = mixed_scene();
    let twin = scene.len() - 2;
    let ScenePrimitive::Sphere(sphere) = scene[twin] else {
        panic!("the mixed scene ends with two spheres");
    };
    let mut rng = SplitMix64::new(18);
    for accel in all_structures(&scene) {
        for _ in 0..50 {
            let target = sphere.center + random_point(&mut rng, 0.2);
            let origin = sphere.center + Vec3::new(0.3, 1.0, 3.0);
            let ray = Ray::new(origin, (target - origin).normalize());
            let hit = accel.closest_hit(&ray, 0.0, f32::INFINITY, &mut Stats::default());
            assert_eq!(
                hit.map(|h| h.primitive as usize),
                Some(twin),
                "{}: the first of the two identical spheres",
                accel.name()
            );
        }
    }
}
