//! Quadric edge collapse and clustering: the properties and the failures with their remedies.

mod common;

use common::{noisy_sphere, shipped};
use proptest::prelude::*;
use realtime::cluster::VertexClustering;
use realtime::collapse::QuadricCollapse;
use realtime::simplify::{Simplifier, boundary_edges, target_triangles, turned_over};
use shading::mesh::Mesh;
use std::collections::HashMap;

/// How many triangles share each edge.
fn edge_use(mesh: &Mesh) -> HashMap<(u32, u32), usize> {
    let mut counts = HashMap::new();
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *counts.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    counts
}

#[test]
fn the_triangle_count_lands_within_3_of_the_target_on_every_shipped_mesh() {
    for name in ["bunny", "teapot-lowpoly"] {
        let input = shipped(name);
        for ratio in [0.1, 0.05] {
            let target = target_triangles(input.mesh.triangle_count(), ratio);
            for method in [QuadricCollapse::PLACED, QuadricCollapse::ENDPOINTS] {
                let n = method.simplify(&input.mesh, target).mesh.triangle_count();
                assert!(
                    n <= target && target - n <= 3,
                    "{name} {ratio} {}: {n} for {target}",
                    method.name()
                );
            }
        }
    }
}

#[test]
fn a_closed_mesh_stays_closed_and_keeps_its_genus() {
    let bunny = shipped("bunny");
    assert!(boundary_edges(&bunny.mesh).is_empty());
    for method in [QuadricCollapse::PLACED, QuadricCollapse::ENDPOINTS] {
        let coarse = method.simplify(&bunny.mesh, 367).mesh;
        let edges = edge_use(&coarse);
        assert!(
            edges.values().all(|&n| n == 2),
            "{}: an edge is not shared by exactly two triangles",
            method.name()
        );
        // Euler: V − E + F = 2 for a closed surface of genus 0, as the bunny is.
        let euler =
            coarse.vertex_count() as i64 - edges.len() as i64 + coarse.triangle_count() as i64;
        assert_eq!(euler, 2, "{}", method.name());
    }
}

/// The largest distance from the input's boundary (5 points per edge) to the output's boundary
/// edges, as a fraction of the bounding-box diagonal: how far the rim has moved.
fn rim_erosion(input: &Mesh, output: &Mesh) -> f32 {
    let rim = boundary_edges(output);
    let mut worst = 0.0f32;
    for (a, b) in boundary_edges(input) {
        for s in 0..=4 {
            let p = input.positions[a as usize].lerp(input.positions[b as usize], s as f32 / 4.0);
            let d = rim
                .iter()
                .map(|&(u, v)| {
                    let (pu, pv) = (output.positions[u as usize], output.positions[v as usize]);
                    let t = ((p - pu).dot(pv - pu) / (pv - pu).length_squared()).clamp(0.0, 1.0);
                    (pu + (pv - pu) * t).distance(p)
                })
                .fold(f32::INFINITY, f32::min);
            worst = worst.max(d);
        }
    }
    worst / input.bounds().unwrap().diagonal()
}

#[test]
fn boundary_edges_stay_on_the_boundary() {
    let teapot = shipped("teapot-lowpoly");
    let input_boundary: std::collections::HashSet<u32> = boundary_edges(&teapot.mesh)
        .iter()
        .flat_map(|&(a, b)| [a, b])
        .collect();
    assert_eq!(boundary_edges(&teapot.mesh).len(), 64);
    let coarse = QuadricCollapse::PLACED.simplify(&teapot.mesh, 99);
    let rim = boundary_edges(&coarse.mesh);
    assert!(!rim.is_empty());
    for (a, b) in rim {
        for v in [a, b] {
            assert!(
                input_boundary.contains(&coarse.origin[v as usize]),
                "boundary vertex {v} descends from the inside vertex {}",
                coarse.origin[v as usize]
            );
        }
    }
    assert!(rim_erosion(&teapot.mesh, &coarse.mesh) < 0.03);
}

#[test]
fn without_boundary_planes_the_teapots_rim_erodes() {
    let teapot = shipped("teapot-lowpoly");
    let held = QuadricCollapse::PLACED.simplify(&teapot.mesh, 99).mesh;
    let free = QuadricCollapse {
        boundary_planes: false,
        ..QuadricCollapse::PLACED
    }
    .simplify(&teapot.mesh, 99)
    .mesh;
    let (held, free) = (
        rim_erosion(&teapot.mesh, &held),
        rim_erosion(&teapot.mesh, &free),
    );
    // Measured: about 0.019 with the planes, 0.10 without.
    assert!(
        free > 3.0 * held,
        "rim moved {free} without the planes, {held} with"
    );
}

#[test]
fn without_the_flip_check_faces_fold_over() {
    let teapot = shipped("teapot-lowpoly");
    let target = target_triangles(teapot.mesh.triangle_count(), 0.2);
    let unchecked = QuadricCollapse {
        check_flips: false,
        ..QuadricCollapse::ENDPOINTS
    };
    let folded = unchecked.simplify(&teapot.mesh, target);
    assert!(
        turned_over(&teapot.mesh, &folded) > 0,
        "no fold without the check"
    );
    assert!(folded.stats.folding_collapses > 0);
    let checked = QuadricCollapse::ENDPOINTS.simplify(&teapot.mesh, target);
    assert_eq!(turned_over(&teapot.mesh, &checked), 0);
    assert!(checked.stats.rejected_flip > 0, "the check refused nothing");
}

#[test]
fn clustering_reaches_the_target_or_below_and_keeps_no_degenerate_triangle() {
    let bunny = shipped("bunny");
    let coarse = VertexClustering.simplify(&bunny.mesh, 367).mesh;
    assert!(coarse.triangle_count() <= 367 && coarse.triangle_count() > 200);
    assert!(
        coarse
            .triangles
            .iter()
            .all(|&[a, b, c]| a != b && b != c && c != a)
    );
}

#[test]
fn optimal_placement_is_at_least_as_accurate_as_keeping_input_positions() {
    let bunny = shipped("bunny");
    let placed = QuadricCollapse::PLACED.simplify(&bunny.mesh, 367).mesh;
    let endpoints = QuadricCollapse::ENDPOINTS.simplify(&bunny.mesh, 367).mesh;
    let rms = |m: &Mesh| realtime::metric::rms_error(&bunny.mesh, m, 20_000, 3);
    assert!(rms(&placed) < rms(&endpoints));
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]
    #[test]
    fn collapse_never_flips_a_face(seed in 0u64..1000, amplitude in 0.0f32..0.15, ratio in 0.05f64..0.6, placed in any::<bool>()) {
        let mesh = noisy_sphere(2, amplitude, seed);
        let method = if placed { QuadricCollapse::PLACED } else { QuadricCollapse::ENDPOINTS };
        let out = method.simplify(&mesh, target_triangles(mesh.triangle_count(), ratio));
        prop_assert_eq!(turned_over(&mesh, &out), 0);
        prop_assert_eq!(out.stats.folding_collapses, 0);
        // Every surviving triangle still has an area.
        for t in 0..out.mesh.triangle_count() {
            prop_assert!(out.mesh.triangle_area(t) > 0.0);
        }
    }
}
