//! One conformance suite for every acceleration structure of section 5.3.5, always checked against brute force.
//!
//! Each test below is a plain generic function, `fn test<A: Accelerator>(build:
//! impl Fn(&[Triangle]) -> A)`, run on the same deterministic scenes for every
//! structure by one `#[test]` wrapper per (structure, test), grouped in one
//! module per structure. The oracle is [`BruteForce`]'s nearest *primitive*
//! (not the nearest box, the bug of bvh #159): a structure must report the
//! same `t` and the same triangle, except that where two triangles are hit
//! at the same `t` (a shared edge, a duplicate) either may be reported, as
//! long as the reported triangle really is hit there.
//!
//! Every comparison also checks the shadow-ray query: `any_hit` must agree
//! with brute force's `closest_hit(..).is_some()`. The scenes: random
//! triangle soups, the teapot (N = 8) and the bunny, overlapping and nested
//! primitives, all primitives in one plane (flat boxes), rays parallel to an
//! axis from points on the boxes' faces (`0·∞` in a slab test), rays
//! starting inside the scene, an empty scene, one primitive, rays that miss.

use glam::Vec3;
use lighting::random::SplitMix64;
use raytrace::Ray;
use raytrace::accel::bvh::Bvh;
use raytrace::accel::kdop::{Kdop3, Kdop7, Kdop13};
use raytrace::accel::primary_rays::{PrimaryRays, benchmark_teapot, mesh_triangles};
use raytrace::accel::{Accelerator, BruteForce, PrimitiveHit, Stats};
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

/// The smallest box around the triangles, as `(min, max)`.
fn bounds(triangles: &[Triangle]) -> (Vec3, Vec3) {
    triangles
        .iter()
        .flat_map(|t| t.vertices)
        .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p), hi.max(p))
        })
}

/// `n` rays from points around the scene's box aimed at random points inside it.
fn rays_into(triangles: &[Triangle], n: usize, seed: u64) -> Vec<Ray> {
    let (lo, hi) = bounds(triangles);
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

// ---------------------------------------------------------------------------
// The oracle
// ---------------------------------------------------------------------------

/// Asserts that `got` is brute force's nearest hit `expected` (same t; same triangle unless t ties).
fn assert_same_nearest(
    name: &str,
    scene: &[Triangle],
    ray: &Ray,
    t_range: (f32, f32),
    expected: Option<PrimitiveHit>,
    got: Option<PrimitiveHit>,
) {
    match (expected, got) {
        (None, None) => {}
        (Some(e), Some(g)) => {
            let tolerance = 1e-6 * e.t.abs().max(1.0);
            assert!(
                (e.t - g.t).abs() <= tolerance,
                "{name}: nearest t {} instead of {} (triangle {} instead of {}) for {ray:?}",
                g.t,
                e.t,
                g.triangle,
                e.triangle
            );
            if e.triangle != g.triangle {
                // A tie: the reported triangle must really be hit at that t.
                let again =
                    scene[g.triangle as usize].intersect_watertight(ray, t_range.0, t_range.1);
                assert_eq!(
                    again.map(|h| h.t),
                    Some(g.t),
                    "{name}: triangle {} reported at t = {} is not hit there, for {ray:?}",
                    g.triangle,
                    g.t
                );
            }
        }
        (e, g) => panic!("{name}: {g:?} instead of brute force's {e:?} for {ray:?}"),
    }
}

/// Checks closest_hit and any_hit of `accel` against brute force on every ray, over `(t_min, t_max)`.
fn check_rays<A: Accelerator>(accel: &A, scene: &[Triangle], rays: &[Ray], t_min: f32, t_max: f32) {
    let oracle = BruteForce::new(scene);
    let name = accel.name();
    let mut stats = Stats::default();
    for ray in rays {
        let expected = oracle.closest_hit(ray, t_min, t_max, &mut stats);
        let got = accel.closest_hit(ray, t_min, t_max, &mut stats);
        assert_same_nearest(&name, scene, ray, (t_min, t_max), expected, got);
        assert_eq!(
            accel.any_hit(ray, t_min, t_max, &mut stats),
            expected.is_some(),
            "{name}: any_hit disagrees with brute force for {ray:?}"
        );
    }
}

// ---------------------------------------------------------------------------
// The generic tests: one function per property, for any structure
// ---------------------------------------------------------------------------

/// Random soups of 1, 10, 300 and 2,000 triangles, rays aimed into them.
fn closest_hit_matches_brute_force_on_random_soups<A: Accelerator>(
    build: impl Fn(&[Triangle]) -> A,
) {
    for (n, seed) in [(1, 1), (10, 2), (300, 3), (2000, 4)] {
        let scene = random_soup(n, seed);
        let accel = build(&scene);
        check_rays(
            &accel,
            &scene,
            &rays_into(&scene, 400, seed + 100),
            0.0,
            f32::INFINITY,
        );
        // A t_min > 0, as for a secondary ray.
        check_rays(
            &accel,
            &scene,
            &rays_into(&scene, 100, seed + 200),
            0.5,
            f32::INFINITY,
        );
    }
}

/// The benchmark's teapot at N = 8 (closed patches, shared edges, degenerate triangles) through its own camera.
fn closest_hit_matches_brute_force_on_the_teapot<A: Accelerator>(build: impl Fn(&[Triangle]) -> A) {
    let scene = teapot();
    let accel = build(&scene);
    check_rays(
        &accel,
        &scene,
        &camera_rays(&scene, Up::Z, 24),
        0.0,
        f32::INFINITY,
    );
    check_rays(
        &accel,
        &scene,
        &rays_into(&scene, 200, 5),
        0.0,
        f32::INFINITY,
    );
}

/// The bunny through its benchmark camera.
fn closest_hit_matches_brute_force_on_the_bunny<A: Accelerator>(build: impl Fn(&[Triangle]) -> A) {
    let scene = bunny();
    let accel = build(&scene);
    check_rays(
        &accel,
        &scene,
        &camera_rays(&scene, Up::Y, 24),
        0.0,
        f32::INFINITY,
    );
    check_rays(
        &accel,
        &scene,
        &rays_into(&scene, 200, 6),
        0.0,
        f32::INFINITY,
    );
}

/// Duplicates, nested and crossing triangles: overlapping and nested boxes.
fn overlapping_and_nested_primitives_match_brute_force<A: Accelerator>(
    build: impl Fn(&[Triangle]) -> A,
) {
    let scene = overlapping_and_nested();
    let accel = build(&scene);
    check_rays(
        &accel,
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
    check_rays(&accel, &scene, &down, 0.0, f32::INFINITY);
}

/// All triangles in one plane: flat boxes, hit across the plane and missed by rays in it.
fn coplanar_primitives_in_flat_boxes_match_brute_force<A: Accelerator>(
    build: impl Fn(&[Triangle]) -> A,
) {
    let scene = coplanar();
    let accel = build(&scene);
    check_rays(
        &accel,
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
    check_rays(&accel, &scene, &rays, 0.0, f32::INFINITY);
}

/// Rays along ±x, ±y, ±z from integer and half-integer points: on box faces, so `(min − O)·(1/0)` would be `0·∞`.
fn rays_parallel_to_an_axis_match_brute_force<A: Accelerator>(build: impl Fn(&[Triangle]) -> A) {
    let scene = voxels();
    let accel = build(&scene);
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
    check_rays(&accel, &scene, &rays, 0.0, f32::INFINITY);
    // The same on the teapot, whose boxes have arbitrary coordinates.
    let scene = teapot();
    let accel = build(&scene);
    let mut rng = SplitMix64::new(11);
    let rays: Vec<Ray> = (0..300)
        .map(|k| {
            let p = random_point(&mut rng, 3.0) + Vec3::new(0.0, 0.0, 1.5);
            let d = Vec3::AXES[k % 3] * if k % 2 == 0 { 1.0 } else { -1.0 };
            Ray::new(p - 6.0 * d, d)
        })
        .collect();
    check_rays(&accel, &scene, &rays, 0.0, f32::INFINITY);
}

/// Rays that start inside the scene's bounds (and inside the teapot), in every direction.
fn rays_starting_inside_the_bounds_match_brute_force<A: Accelerator>(
    build: impl Fn(&[Triangle]) -> A,
) {
    for scene in [random_soup(500, 12), teapot()] {
        let accel = build(&scene);
        let (lo, hi) = bounds(&scene);
        let mut rng = SplitMix64::new(13);
        let rays: Vec<Ray> = (0..400)
            .map(|_| {
                let origin =
                    lo + (hi - lo) * Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32());
                Ray::new(origin, random_direction(&mut rng))
            })
            .collect();
        check_rays(&accel, &scene, &rays, 0.0, f32::INFINITY);
    }
}

/// No triangles: nothing is hit, by either query.
fn an_empty_scene_hits_nothing<A: Accelerator>(build: impl Fn(&[Triangle]) -> A) {
    let accel = build(&[]);
    let mut rng = SplitMix64::new(14);
    let mut stats = Stats::default();
    for _ in 0..50 {
        let ray = Ray::new(random_point(&mut rng, 2.0), random_direction(&mut rng));
        assert_eq!(
            accel.closest_hit(&ray, 0.0, f32::INFINITY, &mut stats),
            None
        );
        assert!(!accel.any_hit(&ray, 0.0, f32::INFINITY, &mut stats));
    }
    let axis = Ray::new(Vec3::ZERO, Vec3::X);
    assert_eq!(
        accel.closest_hit(&axis, 0.0, f32::INFINITY, &mut stats),
        None
    );
    assert_eq!(stats.primitive_tests, 0);
}

/// A single triangle: hit where brute force hits it, at its index 0, and missed beside it.
fn one_primitive_is_found<A: Accelerator>(build: impl Fn(&[Triangle]) -> A) {
    let scene = [Triangle::new(
        Vec3::new(0.0, 0.0, -2.0),
        Vec3::new(1.0, 0.0, -2.0),
        Vec3::new(0.0, 1.0, -2.0),
    )];
    let accel = build(&scene);
    let mut stats = Stats::default();
    let hit = accel
        .closest_hit(
            &Ray::new(Vec3::new(0.25, 0.25, 0.0), -Vec3::Z),
            0.0,
            f32::INFINITY,
            &mut stats,
        )
        .expect("a ray through the triangle hits it");
    assert_eq!((hit.t, hit.triangle), (2.0, 0));
    // Through its vertex and along its edge: brute force decides.
    let rays = [
        Ray::new(Vec3::new(0.0, 0.0, 0.0), -Vec3::Z),
        Ray::new(Vec3::new(0.5, 0.0, 0.0), -Vec3::Z),
        Ray::new(Vec3::new(0.5, 0.5, 0.0), -Vec3::Z),
        Ray::new(Vec3::new(0.6, 0.6, 0.0), -Vec3::Z),
        Ray::new(Vec3::new(0.25, 0.25, -4.0), Vec3::Z),
    ];
    check_rays(&accel, &scene, &rays, 0.0, f32::INFINITY);
    check_rays(
        &accel,
        &scene,
        &rays_into(&scene, 100, 15),
        0.0,
        f32::INFINITY,
    );
    // Not beyond t_max.
    assert!(!accel.any_hit(
        &Ray::new(Vec3::new(0.25, 0.25, 0.0), -Vec3::Z),
        0.0,
        1.9,
        &mut stats
    ));
}

/// Rays pointing away from the scene, or passing beside it: no hit, and no triangle tested.
fn rays_that_miss_everything_hit_nothing<A: Accelerator>(build: impl Fn(&[Triangle]) -> A) {
    let scene = teapot();
    let accel = build(&scene);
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
            let mut stats = Stats::default();
            assert_eq!(
                accel.closest_hit(&ray, 0.0, f32::INFINITY, &mut stats),
                None,
                "{ray:?}"
            );
            assert!(!accel.any_hit(&ray, 0.0, f32::INFINITY, &mut stats));
            if d == away {
                assert_eq!(
                    stats.primitive_tests,
                    0,
                    "{}: a ray leaving the scene's box tests no triangle",
                    accel.name()
                );
            }
        }
    }
}

/// Shadow rays: any_hit agrees with closest_hit, stops at the first occluder, and tests no more triangles than closest_hit.
fn any_hit_agrees_with_closest_hit_and_tests_no_more<A: Accelerator>(
    build: impl Fn(&[Triangle]) -> A,
) {
    let scene = teapot();
    let accel = build(&scene);
    let oracle = BruteForce::new(&scene);
    let (lo, hi) = bounds(&scene);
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
        let name = accel.name();
        assert_eq!(
            any,
            closest.is_some(),
            "{name}: any_hit disagrees with closest_hit for {ray:?}"
        );
        assert_eq!(
            any,
            oracle.any_hit(&ray, 0.0, t_max, &mut Stats::default()),
            "{name}: {ray:?}"
        );
        assert!(
            any_stats.primitive_tests <= closest_stats.primitive_tests,
            "{name}: any_hit tested {} triangles, closest_hit {}",
            any_stats.primitive_tests,
            closest_stats.primitive_tests
        );
        fewer += usize::from(any_stats.primitive_tests < closest_stats.primitive_tests);
    }
    assert!(fewer > 0, "any_hit never stopped early");
}

// ---------------------------------------------------------------------------
// The structures: one module each, one #[test] per generic test
// ---------------------------------------------------------------------------

mod brute_force {
    use super::*;

    fn build(triangles: &[Triangle]) -> BruteForce {
        BruteForce::new(triangles)
    }

    #[test]
    fn closest_hit_matches_brute_force_on_random_soups() {
        super::closest_hit_matches_brute_force_on_random_soups(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_teapot() {
        super::closest_hit_matches_brute_force_on_the_teapot(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_bunny() {
        super::closest_hit_matches_brute_force_on_the_bunny(build);
    }
    #[test]
    fn overlapping_and_nested_primitives_match_brute_force() {
        super::overlapping_and_nested_primitives_match_brute_force(build);
    }
    #[test]
    fn coplanar_primitives_in_flat_boxes_match_brute_force() {
        super::coplanar_primitives_in_flat_boxes_match_brute_force(build);
    }
    #[test]
    fn rays_parallel_to_an_axis_match_brute_force() {
        super::rays_parallel_to_an_axis_match_brute_force(build);
    }
    #[test]
    fn rays_starting_inside_the_bounds_match_brute_force() {
        super::rays_starting_inside_the_bounds_match_brute_force(build);
    }
    #[test]
    fn an_empty_scene_hits_nothing() {
        super::an_empty_scene_hits_nothing(build);
    }
    #[test]
    fn one_primitive_is_found() {
        super::one_primitive_is_found(build);
    }
    #[test]
    fn any_hit_agrees_with_closest_hit_and_tests_no_more() {
        super::any_hit_agrees_with_closest_hit_and_tests_no_more(build);
    }
    // Brute force tests every triangle, so `rays_that_miss_everything_hit_nothing`
    // (which asks for no triangle tests) does not apply to it.
}

mod bvh_median {
    use super::*;

    fn build(triangles: &[Triangle]) -> Bvh {
        Bvh::median(triangles)
    }

    #[test]
    fn closest_hit_matches_brute_force_on_random_soups() {
        super::closest_hit_matches_brute_force_on_random_soups(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_teapot() {
        super::closest_hit_matches_brute_force_on_the_teapot(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_bunny() {
        super::closest_hit_matches_brute_force_on_the_bunny(build);
    }
    #[test]
    fn overlapping_and_nested_primitives_match_brute_force() {
        super::overlapping_and_nested_primitives_match_brute_force(build);
    }
    #[test]
    fn coplanar_primitives_in_flat_boxes_match_brute_force() {
        super::coplanar_primitives_in_flat_boxes_match_brute_force(build);
    }
    #[test]
    fn rays_parallel_to_an_axis_match_brute_force() {
        super::rays_parallel_to_an_axis_match_brute_force(build);
    }
    #[test]
    fn rays_starting_inside_the_bounds_match_brute_force() {
        super::rays_starting_inside_the_bounds_match_brute_force(build);
    }
    #[test]
    fn an_empty_scene_hits_nothing() {
        super::an_empty_scene_hits_nothing(build);
    }
    #[test]
    fn one_primitive_is_found() {
        super::one_primitive_is_found(build);
    }
    #[test]
    fn rays_that_miss_everything_hit_nothing() {
        super::rays_that_miss_everything_hit_nothing(build);
    }
    #[test]
    fn any_hit_agrees_with_closest_hit_and_tests_no_more() {
        super::any_hit_agrees_with_closest_hit_and_tests_no_more(build);
    }
}

mod bvh_sah {
    use super::*;

    fn build(triangles: &[Triangle]) -> Bvh {
        Bvh::sah(triangles)
    }

    #[test]
    fn closest_hit_matches_brute_force_on_random_soups() {
        super::closest_hit_matches_brute_force_on_random_soups(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_teapot() {
        super::closest_hit_matches_brute_force_on_the_teapot(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_bunny() {
        super::closest_hit_matches_brute_force_on_the_bunny(build);
    }
    #[test]
    fn overlapping_and_nested_primitives_match_brute_force() {
        super::overlapping_and_nested_primitives_match_brute_force(build);
    }
    #[test]
    fn coplanar_primitives_in_flat_boxes_match_brute_force() {
        super::coplanar_primitives_in_flat_boxes_match_brute_force(build);
    }
    #[test]
    fn rays_parallel_to_an_axis_match_brute_force() {
        super::rays_parallel_to_an_axis_match_brute_force(build);
    }
    #[test]
    fn rays_starting_inside_the_bounds_match_brute_force() {
        super::rays_starting_inside_the_bounds_match_brute_force(build);
    }
    #[test]
    fn an_empty_scene_hits_nothing() {
        super::an_empty_scene_hits_nothing(build);
    }
    #[test]
    fn one_primitive_is_found() {
        super::one_primitive_is_found(build);
    }
    #[test]
    fn rays_that_miss_everything_hit_nothing() {
        super::rays_that_miss_everything_hit_nothing(build);
    }
    #[test]
    fn any_hit_agrees_with_closest_hit_and_tests_no_more() {
        super::any_hit_agrees_with_closest_hit_and_tests_no_more(build);
    }
}

mod kdop3 {
    use super::*;

    fn build(triangles: &[Triangle]) -> Kdop3 {
        Kdop3::new(triangles)
    }

    #[test]
    fn closest_hit_matches_brute_force_on_random_soups() {
        super::closest_hit_matches_brute_force_on_random_soups(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_teapot() {
        super::closest_hit_matches_brute_force_on_the_teapot(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_bunny() {
        super::closest_hit_matches_brute_force_on_the_bunny(build);
    }
    #[test]
    fn overlapping_and_nested_primitives_match_brute_force() {
        super::overlapping_and_nested_primitives_match_brute_force(build);
    }
    #[test]
    fn coplanar_primitives_in_flat_boxes_match_brute_force() {
        super::coplanar_primitives_in_flat_boxes_match_brute_force(build);
    }
    #[test]
    fn rays_parallel_to_an_axis_match_brute_force() {
        super::rays_parallel_to_an_axis_match_brute_force(build);
    }
    #[test]
    fn rays_starting_inside_the_bounds_match_brute_force() {
        super::rays_starting_inside_the_bounds_match_brute_force(build);
    }
    #[test]
    fn an_empty_scene_hits_nothing() {
        super::an_empty_scene_hits_nothing(build);
    }
    #[test]
    fn one_primitive_is_found() {
        super::one_primitive_is_found(build);
    }
    #[test]
    fn rays_that_miss_everything_hit_nothing() {
        super::rays_that_miss_everything_hit_nothing(build);
    }
    #[test]
    fn any_hit_agrees_with_closest_hit_and_tests_no_more() {
        super::any_hit_agrees_with_closest_hit_and_tests_no_more(build);
    }
}

mod kdop7 {
    use super::*;

    fn build(triangles: &[Triangle]) -> Kdop7 {
        Kdop7::new(triangles)
    }

    #[test]
    fn closest_hit_matches_brute_force_on_random_soups() {
        super::closest_hit_matches_brute_force_on_random_soups(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_teapot() {
        super::closest_hit_matches_brute_force_on_the_teapot(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_bunny() {
        super::closest_hit_matches_brute_force_on_the_bunny(build);
    }
    #[test]
    fn overlapping_and_nested_primitives_match_brute_force() {
        super::overlapping_and_nested_primitives_match_brute_force(build);
    }
    #[test]
    fn coplanar_primitives_in_flat_boxes_match_brute_force() {
        super::coplanar_primitives_in_flat_boxes_match_brute_force(build);
    }
    #[test]
    fn rays_parallel_to_an_axis_match_brute_force() {
        super::rays_parallel_to_an_axis_match_brute_force(build);
    }
    #[test]
    fn rays_starting_inside_the_bounds_match_brute_force() {
        super::rays_starting_inside_the_bounds_match_brute_force(build);
    }
    #[test]
    fn an_empty_scene_hits_nothing() {
        super::an_empty_scene_hits_nothing(build);
    }
    #[test]
    fn one_primitive_is_found() {
        super::one_primitive_is_found(build);
    }
    #[test]
    fn rays_that_miss_everything_hit_nothing() {
        super::rays_that_miss_everything_hit_nothing(build);
    }
    #[test]
    fn any_hit_agrees_with_closest_hit_and_tests_no_more() {
        super::any_hit_agrees_with_closest_hit_and_tests_no_more(build);
    }
}

mod kdop13 {
    use super::*;

    fn build(triangles: &[Triangle]) -> Kdop13 {
        Kdop13::new(triangles)
    }

    #[test]
    fn closest_hit_matches_brute_force_on_random_soups() {
        super::closest_hit_matches_brute_force_on_random_soups(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_teapot() {
        super::closest_hit_matches_brute_force_on_the_teapot(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_bunny() {
        super::closest_hit_matches_brute_force_on_the_bunny(build);
    }
    #[test]
    fn overlapping_and_nested_primitives_match_brute_force() {
        super::overlapping_and_nested_primitives_match_brute_force(build);
    }
    #[test]
    fn coplanar_primitives_in_flat_boxes_match_brute_force() {
        super::coplanar_primitives_in_flat_boxes_match_brute_force(build);
    }
    #[test]
    fn rays_parallel_to_an_axis_match_brute_force() {
        super::rays_parallel_to_an_axis_match_brute_force(build);
    }
    #[test]
    fn rays_starting_inside_the_bounds_match_brute_force() {
        super::rays_starting_inside_the_bounds_match_brute_force(build);
    }
    #[test]
    fn an_empty_scene_hits_nothing() {
        super::an_empty_scene_hits_nothing(build);
    }
    #[test]
    fn one_primitive_is_found() {
        super::one_primitive_is_found(build);
    }
    #[test]
    fn rays_that_miss_everything_hit_nothing() {
        super::rays_that_miss_everything_hit_nothing(build);
    }
    #[test]
    fn any_hit_agrees_with_closest_hit_and_tests_no_more() {
        super::any_hit_agrees_with_closest_hit_and_tests_no_more(build);
    }
}

// ---------------------------------------------------------------------------
// The other structures of section 5.3.5 (uniform grid, kd-tree, octree):
// one module each, with the same wrappers as above, below this line.
// ---------------------------------------------------------------------------

mod grid {
    use super::*;
    use raytrace::accel::grid::UniformGrid;

    fn build(triangles: &[Triangle]) -> UniformGrid {
        UniformGrid::new(triangles)
    }

    #[test]
    fn closest_hit_matches_brute_force_on_random_soups() {
        super::closest_hit_matches_brute_force_on_random_soups(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_teapot() {
        super::closest_hit_matches_brute_force_on_the_teapot(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_bunny() {
        super::closest_hit_matches_brute_force_on_the_bunny(build);
    }
    #[test]
    fn overlapping_and_nested_primitives_match_brute_force() {
        super::overlapping_and_nested_primitives_match_brute_force(build);
    }
    #[test]
    fn coplanar_primitives_in_flat_boxes_match_brute_force() {
        super::coplanar_primitives_in_flat_boxes_match_brute_force(build);
    }
    #[test]
    fn rays_parallel_to_an_axis_match_brute_force() {
        super::rays_parallel_to_an_axis_match_brute_force(build);
    }
    #[test]
    fn rays_starting_inside_the_bounds_match_brute_force() {
        super::rays_starting_inside_the_bounds_match_brute_force(build);
    }
    #[test]
    fn an_empty_scene_hits_nothing() {
        super::an_empty_scene_hits_nothing(build);
    }
    #[test]
    fn one_primitive_is_found() {
        super::one_primitive_is_found(build);
    }
    #[test]
    fn any_hit_agrees_with_closest_hit_and_tests_no_more() {
        super::any_hit_agrees_with_closest_hit_and_tests_no_more(build);
    }
    #[test]
    fn rays_that_miss_everything_hit_nothing() {
        super::rays_that_miss_everything_hit_nothing(build);
    }
}

mod kdtree {
    use super::*;
    use raytrace::accel::kdtree::KdTree;

    fn build(triangles: &[Triangle]) -> KdTree {
        KdTree::new(triangles)
    }

    #[test]
    fn closest_hit_matches_brute_force_on_random_soups() {
        super::closest_hit_matches_brute_force_on_random_soups(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_teapot() {
        super::closest_hit_matches_brute_force_on_the_teapot(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_bunny() {
        super::closest_hit_matches_brute_force_on_the_bunny(build);
    }
    #[test]
    fn overlapping_and_nested_primitives_match_brute_force() {
        super::overlapping_and_nested_primitives_match_brute_force(build);
    }
    #[test]
    fn coplanar_primitives_in_flat_boxes_match_brute_force() {
        super::coplanar_primitives_in_flat_boxes_match_brute_force(build);
    }
    #[test]
    fn rays_parallel_to_an_axis_match_brute_force() {
        super::rays_parallel_to_an_axis_match_brute_force(build);
    }
    #[test]
    fn rays_starting_inside_the_bounds_match_brute_force() {
        super::rays_starting_inside_the_bounds_match_brute_force(build);
    }
    #[test]
    fn an_empty_scene_hits_nothing() {
        super::an_empty_scene_hits_nothing(build);
    }
    #[test]
    fn one_primitive_is_found() {
        super::one_primitive_is_found(build);
    }
    #[test]
    fn any_hit_agrees_with_closest_hit_and_tests_no_more() {
        super::any_hit_agrees_with_closest_hit_and_tests_no_more(build);
    }
    #[test]
    fn rays_that_miss_everything_hit_nothing() {
        super::rays_that_miss_everything_hit_nothing(build);
    }
}

mod octree {
    use super::*;
    use raytrace::accel::octree::Octree;

    fn build(triangles: &[Triangle]) -> Octree {
        Octree::new(triangles)
    }

    #[test]
    fn closest_hit_matches_brute_force_on_random_soups() {
        super::closest_hit_matches_brute_force_on_random_soups(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_teapot() {
        super::closest_hit_matches_brute_force_on_the_teapot(build);
    }
    #[test]
    fn closest_hit_matches_brute_force_on_the_bunny() {
        super::closest_hit_matches_brute_force_on_the_bunny(build);
    }
    #[test]
    fn overlapping_and_nested_primitives_match_brute_force() {
        super::overlapping_and_nested_primitives_match_brute_force(build);
    }
    #[test]
    fn coplanar_primitives_in_flat_boxes_match_brute_force() {
        super::coplanar_primitives_in_flat_boxes_match_brute_force(build);
    }
    #[test]
    fn rays_parallel_to_an_axis_match_brute_force() {
        super::rays_parallel_to_an_axis_match_brute_force(build);
    }
    #[test]
    fn rays_starting_inside_the_bounds_match_brute_force() {
        super::rays_starting_inside_the_bounds_match_brute_force(build);
    }
    #[test]
    fn an_empty_scene_hits_nothing() {
        super::an_empty_scene_hits_nothing(build);
    }
    #[test]
    fn one_primitive_is_found() {
        super::one_primitive_is_found(build);
    }
    #[test]
    fn any_hit_agrees_with_closest_hit_and_tests_no_more() {
        super::any_hit_agrees_with_closest_hit_and_tests_no_more(build);
    }
    #[test]
    fn rays_that_miss_everything_hit_nothing() {
        super::rays_that_miss_everything_hit_nothing(build);
    }
}
