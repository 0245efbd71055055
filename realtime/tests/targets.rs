//! The targets against meshoptimizer (shared/bench/mesh-optimisation.md), by its metric.

mod common;

use common::shipped;
use realtime::collapse::QuadricCollapse;
use realtime::metric::{RMS_SAMPLES, hausdorff_distance, rms_error};
use realtime::simplify::{Simplifier, target_triangles};

/// meshopt's `simplify+update` (mesh, ratio, RMS, H) and our allowance on H (1.5x, 2x at 5 %).
const MESHOPT: [(&str, f64, f64, f64, f64); 4] = [
    ("bunny", 0.1, 0.00252, 0.0168, 1.5),
    ("bunny", 0.05, 0.00552, 0.0277, 2.0),
    ("teapot-lowpoly", 0.1, 0.00878, 0.0381, 1.5),
    ("teapot-lowpoly", 0.05, 0.0153, 0.0772, 2.0),
];

#[test]
fn quadric_collapse_with_placement_is_within_the_targets_of_meshopt() {
    for (name, ratio, rms_meshopt, h_meshopt, h_allowance) in MESHOPT {
        let input = shipped(name);
        let target = target_triangles(input.mesh.triangle_count(), ratio);
        let out = QuadricCollapse::PLACED.simplify(&input.mesh, target).mesh;
        let rms = rms_error(&input.mesh, &out, RMS_SAMPLES, 1);
        let h = hausdorff_distance(&input.mesh, &out).h;
        assert!(
            rms <= 1.3 * rms_meshopt,
            "{name} {ratio}: RMS {rms} against meshopt's {rms_meshopt}"
        );
        assert!(
            h <= h_allowance * h_meshopt,
            "{name} {ratio}: H {h} against meshopt's {h_meshopt}"
        );
        assert!(target.abs_diff(out.triangle_count()) <= 3);
    }
}

#[test]
fn strips_send_no_more_vertices_than_the_greedy_reference() {
    for (name, reference) in [("bunny", 1.303), ("teapot-lowpoly", 1.117)] {
        let input = shipped(name);
        let strips = realtime::strips::stripify(&input.mesh);
        assert!(
            realtime::strips::draws_exactly(&strips, &input.mesh.triangles),
            "{name}"
        );
        assert!(
            strips.per_triangle() <= reference,
            "{name}: {} per triangle",
            strips.per_triangle()
        );
    }
}

#[test]
fn the_vertex_cache_order_is_within_005_of_meshopts_best() {
    // meshopt's best FIFO-16 ACMR: bunny 0.666; teapot-lowpoly 0.663 (its file order).
    for (name, best) in [("bunny", 0.666), ("teapot-lowpoly", 0.663)] {
        let input = shipped(name);
        let (order, _) = realtime::vertex_cache::optimise(&input.mesh, 16);
        let acmr = realtime::vertex_cache::acmr(&order, 16, input.mesh.vertex_count());
        assert!(acmr <= best + 0.05, "{name}: ACMR {acmr}");
        let mut sorted = order.clone();
        sorted.sort_unstable();
        let mut original = input.mesh.triangles.clone();
        original.sort_unstable();
        assert_eq!(sorted, original, "{name}: not the same triangles");
    }
}
