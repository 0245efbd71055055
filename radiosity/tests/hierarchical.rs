//! Hierarchical radiosity against the exact empty cube of `shared/bench/radiosity.md`.
//!
//! The reference is the exact discrete solution at n = 8 (384 patches, the
//! closed-form form factors, solved directly); the hierarchy starts from the
//! cube's ten input patches (`figures::empty_cube::cube_input_patches`) and links down to a
//! minimum area of 1/64 (the same 8 × 8 patches per face) or below.
//! Measured with `HierarchicalOptions { f_eps, min_area, .. }` at ρ = 0.75 (links averaged at
//! 3 × 3 Gauss-Legendre points of the receiver, `GAUSS_LEGENDRE`):
//!
//! | F_ε | A_ε | leaves | links | Σ A B / exact | floor mean error |
//! |---|---|---|---|---|---|
//! | 0.02 | 1/64 | 400 | 17 656 | 1.0051 | +0.7 % |
//! | 0.01 | 1/64 | 400 | 46 960 | 1.0011 | +0.2 % |
//! | 0.005 | 1/64 | 400 | 91 936 | 0.9986 | −0.2 % |
//! | 0.01 | 1/256 | 1 528 | 100 384 | 1.0056 | +0.7 % |
//! | 0.01 | 1/1024 | 4 396 | 211 552 | 1.0084 | +1.1 % |
//!
//! against 384² = 147 456 form factors for the matrix at n = 8, and
//! 4 396² ≈ 1.9·10⁷ for a matrix over the finest hierarchy's leaves.

use glam::DVec3;
use radiosity::figures::empty_cube::{CubeFace, cube_input_patches, empty_cube};
use radiosity::form_factor::{Method, form_factor_matrix};
use radiosity::hierarchical::{HierarchicalOptions, Hierarchy};
use radiosity::patch::Patch;
use radiosity::system::RadiositySystem;

const RHO: f64 = 0.75;

/// The exact n = 8 solution of the empty cube.
fn exact_cube() -> Vec<f64> {
    let fine = empty_cube(8, RHO);
    let f = form_factor_matrix(&fine, Method::Analytic);
    RadiositySystem::from_patches_channel(&fine, f, 0)
        .solve_direct()
        .unwrap()
}

fn solved(f_eps: f64, min_area: f64) -> Hierarchy {
    let mut h = Hierarchy::build(
        &cube_input_patches(RHO),
        HierarchicalOptions {
            f_eps,
            min_area,
            ..Default::default()
        },
    );
    h.solve();
    h
}

/// The area-weighted mean B of the inputs `range` of `cube_input_patches`.
fn mean(h: &Hierarchy, range: std::ops::Range<usize>) -> f64 {
    let area: f64 = range.clone().map(|i| h.inputs()[i].area()).sum();
    range
        .map(|i| h.inputs()[i].area() * h.input_mean(i).x)
        .sum::<f64>()
        / area
}

/// Σ A_i B_i over the whole cube, whose exact value is Σ A_i E_i / (1 − ρ) = (1/4)/(1 − ρ).
fn energy(h: &Hierarchy) -> f64 {
    mean(h, 0..10) * 6.0
}

#[test]
fn hierarchical_radiosity_matches_the_exact_cube_in_mean_and_per_face() {
    let exact = exact_cube();
    let face = |f: CubeFace| f.patches(8).map(|k| exact[k]).sum::<f64>() / 64.0;
    let h = solved(0.005, 1.0 / 64.0);
    let mean_exact = exact.iter().sum::<f64>() / exact.len() as f64;
    let pairs = [
        (mean(&h, 0..10), mean_exact),
        (mean(&h, 0..1), face(CubeFace::Floor)),
        (mean(&h, 1..6), face(CubeFace::Ceiling)),
        (mean(&h, 6..7), face(CubeFace::WallX0)),
        (mean(&h, 9..10), face(CubeFace::WallZ1)),
    ];
    for (got, want) in pairs {
        assert!((got / want - 1.0).abs() < 0.01, "{got} vs {want}");
    }
    // Point by point, at the centres of the 8 × 8 floor patches.
    let floor = &empty_cube(8, RHO)[CubeFace::Floor.patches(8)];
    for (p, &want) in floor.iter().zip(&exact[CubeFace::Floor.patches(8)]) {
        let got = h.radiosity_at(0, p.centre()).x;
        assert!((got / want - 1.0).abs() < 0.06, "{got} vs {want}");
    }
}

#[test]
fn the_energy_identity_holds_to_the_accuracy_of_the_links() {
    let exact = 0.25 / (1.0 - RHO);
    let coarse = energy(&solved(0.02, 1.0 / 64.0));
    let fine = energy(&solved(0.005, 1.0 / 64.0));
    assert!((coarse / exact - 1.0).abs() < 0.02, "{coarse}");
    assert!((fine / exact - 1.0).abs() < 0.002, "{fine}");
}

#[test]
fn links_grow_about_linearly_with_the_leaves_not_quadratically() {
    let counts: Vec<(usize, usize)> = [1.0 / 64.0, 1.0 / 256.0, 1.0 / 1024.0]
        .into_iter()
        .map(|min_area| {
            let h = Hierarchy::build(
                &cube_input_patches(RHO),
                HierarchicalOptions {
                    f_eps: 0.01,
                    min_area,
                    ..Default::default()
                },
            );
            (h.leaf_count(), h.link_count())
        })
        .collect();
    for w in counts.windows(2) {
        let leaves = w[1].0 as f64 / w[0].0 as f64;
        let links = w[1].1 as f64 / w[0].1 as f64;
        assert!(leaves > 2.5, "{counts:?}");
        assert!(
            links < leaves,
            "links grow faster than the leaves: {counts:?}"
        );
    }
    let (leaves, links) = counts[2];
    assert!(links * 50 < leaves * leaves, "{counts:?}");
}

#[test]
fn the_hierarchy_needs_fewer_form_factors_than_the_matrix_at_the_same_accuracy() {
    // Within 0.3 % of the exact n = 8 solution's floor mean with under 2/3 of its 384² form factors.
    let exact = exact_cube();
    let floor = CubeFace::Floor.patches(8).map(|k| exact[k]).sum::<f64>() / 64.0;
    let h = solved(0.005, 1.0 / 64.0);
    assert!((mean(&h, 0..1) / floor - 1.0).abs() < 0.003);
    assert!(h.link_count() * 3 < 384 * 384 * 2, "{}", h.link_count());
}

#[test]
fn the_gather_and_push_pull_sweeps_converge_like_jacobi() {
    let h = solved(0.01, 1.0 / 64.0);
    let sweeps = h.sweep_changes().len();
    // ln(1e-6)/ln(0.75) ≈ 48 sweeps of Jacobi; the changes shrink by about ρ per sweep.
    assert!((30..=50).contains(&sweeps), "{sweeps}");
    let c = h.sweep_changes();
    assert!(c[sweeps - 1] < 1e-6 && c[10] / c[9] < RHO + 0.05);
}

#[test]
fn visibility_changes_nothing_inside_the_convex_cube() {
    let options = HierarchicalOptions {
        f_eps: 0.02,
        min_area: 1.0 / 64.0,
        ..Default::default()
    };
    let mut open = Hierarchy::build(&cube_input_patches(RHO), options);
    let mut shadowed = Hierarchy::build(
        &cube_input_patches(RHO),
        HierarchicalOptions {
            visibility: true,
            ..options
        },
    );
    assert_eq!(open.link_count(), shadowed.link_count());
    open.solve();
    shadowed.solve();
    for (a, b) in open.radiosity().iter().zip(shadowed.radiosity()) {
        assert!((*a - *b).abs().max_element() < 1e-12);
    }
}

#[test]
fn an_occluder_between_two_squares_removes_their_links() {
    // Floor z = 0 facing +z, ceiling z = 2 facing −z, and a bigger blocker at z = 1.
    let square = |z: f64, up: bool, half: f64, e: f64| {
        let mut v: Vec<DVec3> = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
            .iter()
            .map(|&(x, y)| DVec3::new(half * x, half * y, z))
            .collect();
        if !up {
            v.reverse();
        }
        Patch::new(v, DVec3::splat(0.5), DVec3::splat(e))
    };
    let inputs = [
        square(0.0, true, 0.5, 0.0),
        square(2.0, false, 0.5, 1.0),
        square(1.0, true, 2.0, 0.0),
    ];
    let options = HierarchicalOptions {
        f_eps: 0.05,
        min_area: 1.0 / 64.0,
        ..Default::default()
    };
    let between = |h: &Hierarchy| {
        h.links()
            .iter()
            .filter(|l| {
                let (r, s) = (h.nodes()[l.receiver].input, h.nodes()[l.source].input);
                (r, s) == (0, 1) || (r, s) == (1, 0)
            })
            .count()
    };
    let open = Hierarchy::build(&inputs, options);
    let shadowed = Hierarchy::build(
        &inputs,
        HierarchicalOptions {
            visibility: true,
            ..options
        },
    );
    assert!(between(&open) > 0);
    assert_eq!(between(&shadowed), 0);
    let mut shadowed = shadowed;
    shadowed.solve();
    // The floor sees only the back of the one-sided blocker, which sends nothing: no light arrives.
    assert_eq!(shadowed.input_mean(0), DVec3::ZERO);
}

#[test]
fn push_pull_makes_every_parent_the_area_mean_of_its_children() {
    let h = solved(0.02, 1.0 / 64.0);
    let b = h.radiosity();
    for (k, node) in h.nodes().iter().enumerate() {
        if let Some(children) = node.children {
            let mean: f64 = children
                .iter()
                .map(|&c| h.nodes()[c].area * b[c].x)
                .sum::<f64>()
                / node.area;
            assert!((mean - b[k].x).abs() < 1e-12, "node {k}");
        }
    }
}
