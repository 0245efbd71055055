//! The bench's metric against brute force.

mod common;

use glam::DVec3;
use proptest::prelude::*;
use realtime::metric::{
    SurfaceDistance, closest_point_on_triangle, diagonal, hausdorff_distance, sample_surface,
};
use shading::mesh::Mesh;

/// The distance from `p` to the triangles of `mesh`, by trying every triangle.
fn brute_distance(p: DVec3, mesh: &Mesh) -> f64 {
    (0..mesh.triangle_count())
        .map(|t| {
            let [a, b, c] = mesh.triangle_positions(t).map(|q| q.as_dvec3());
            closest_point_on_triangle(p, a, b, c).distance(p)
        })
        .fold(f64::INFINITY, f64::min)
}

proptest! {
    #[test]
    fn the_closest_point_is_on_the_triangle_and_no_farther_than_any_sampled_point(
        c in prop::array::uniform4((-2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0)),
    ) {
        let [a, b, cc, p] = c.map(|(x, y, z)| DVec3::new(x, y, z));
        let q = closest_point_on_triangle(p, a, b, cc);
        let d = q.distance(p);
        let n = 40;
        for i in 0..=n {
            for j in 0..=n - i {
                let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
                let s = a + (b - a) * u + (cc - a) * v;
                prop_assert!(d <= s.distance(p) + 1e-9);
            }
        }
        // q is inside the triangle: its barycentric coordinates are in [0, 1].
        let area = (b - a).cross(cc - a).length();
        if area > 1e-6 {
            let sub = [(b - q).cross(cc - q).length(), (cc - q).cross(a - q).length(), (a - q).cross(b - q).length()];
            prop_assert!((sub.iter().sum::<f64>() - area).abs() < 1e-6 * (1.0 + area));
        }
    }
}

#[test]
fn the_hierarchy_finds_the_same_nearest_distance_as_brute_force() {
    let mesh = common::noisy_sphere(2, 0.1, 9);
    let surface = SurfaceDistance::new(&mesh);
    let mut random = lighting::random::SplitMix64::new(4);
    for _ in 0..300 {
        let p = DVec3::new(random.next_f64(), random.next_f64(), random.next_f64()) * 4.0 - 2.0;
        assert!((surface.nearest(p).0 - brute_distance(p, &mesh)).abs() < 1e-12);
    }
}

#[test]
fn the_rms_error_equals_brute_force_on_the_same_samples() {
    let a = common::noisy_sphere(1, 0.1, 1);
    let b = common::noisy_sphere(1, 0.1, 2);
    let samples = 500;
    let mut random = lighting::random::SplitMix64::new(11);
    let on_a = sample_surface(&a, samples, &mut random);
    let on_b = sample_surface(&b, samples, &mut random);
    let sum: f64 = on_a
        .iter()
        .map(|&p| brute_distance(p, &b).powi(2))
        .sum::<f64>()
        + on_b
            .iter()
            .map(|&q| brute_distance(q, &a).powi(2))
            .sum::<f64>();
    let brute = (sum / (2 * samples) as f64).sqrt() / diagonal(&a);
    let fast = realtime::metric::rms_error(&a, &b, samples, 11);
    assert!(
        (fast - brute).abs() < 1e-12 * brute.max(1.0),
        "{fast} vs {brute}"
    );
}

/// The largest distance from a fine grid of points on every triangle of `x` to `y`, and the grid's spacing.
fn sampled_one_sided(x: &Mesh, y: &Mesh, n: usize) -> (f64, f64) {
    let mut worst = 0.0f64;
    let mut spacing = 0.0f64;
    for t in 0..x.triangle_count() {
        let [a, b, c] = x.triangle_positions(t).map(|q| q.as_dvec3());
        spacing = spacing.max(a.distance(b).max(b.distance(c)).max(c.distance(a)) / n as f64);
        for i in 0..=n {
            for j in 0..=n - i {
                let p = a + (b - a) * (i as f64 / n as f64) + (c - a) * (j as f64 / n as f64);
                worst = worst.max(brute_distance(p, y));
            }
        }
    }
    (worst, spacing)
}

#[test]
fn the_hausdorff_distance_by_branch_and_bound_agrees_with_dense_brute_force_sampling() {
    let a = common::noisy_sphere(1, 0.08, 5);
    let b = common::noisy_sphere(1, 0.08, 6);
    let d = diagonal(&a);
    let (ab, s1) = sampled_one_sided(&a, &b, 24);
    let (ba, s2) = sampled_one_sided(&b, &a, 24);
    let sampled = ab.max(ba) / d;
    let spacing = s1.max(s2) / d;
    let h = hausdorff_distance(&a, &b);
    // The samples are points of the surfaces: the true H is at least `sampled`, and at most
    // `sampled` + the spacing (d is 1-Lipschitz). Branch and bound reaches within 1 % of it.
    assert!(
        h.h >= sampled / 1.01 - 1e-12,
        "H {} below the samples' {sampled}",
        h.h
    );
    assert!(
        h.h <= sampled + spacing,
        "H {} above the samples' {sampled} + {spacing}",
        h.h
    );
    assert!(h.upper >= h.h && h.upper <= 1.01 * h.h + 1e-9);
}

#[test]
fn a_mesh_is_at_hausdorff_distance_zero_from_itself() {
    let a = common::noisy_sphere(1, 0.1, 3);
    let h = hausdorff_distance(&a, &a);
    assert!(h.h < 1e-9 && h.upper < 1e-9, "{h:?}");
}
