//! Wavelet radiosity: hierarchical radiosity is its Haar case; the linear basis against the exact
//! radiosity of a floor lit by a square lamp (`figures::wavelet_floor`), and in the closed cube.
//!
//! Measured on the floor (relative L2 error of B, largest jump of B across
//! an element edge over the floor's mean B), the lamp parallel above the
//! floor (`Lamp::Ceiling`, B smooth) or standing on its edge (`Lamp::Wall`,
//! the squares touch):
//!
//! | lamp | F_ε | A_ε | links | Haar L2 | linear L2 | Haar jump | linear jump |
//! |---|---|---|---|---|---|---|---|
//! | ceiling | 0 (uniform) | 1/16 | 256 | 6.0e-2 | 6.2e-3 | 0.149 | 0.0045 |
//! | ceiling | 0 (uniform) | 1/64 | 4 096 | 3.0e-2 | 1.6e-3 | 0.107 | 0.0008 |
//! | ceiling | 0.05 | 1/64 | 76 | 1.1e-1 | 1.2e-2 | 0 (B constant: see below) | 0 |
//! | ceiling | 0.01 | 1/64 | 2 812 | 3.8e-2 | 1.7e-3 | 0.112 | 0.0031 |
//! | wall | 0 (uniform) | 1/16 | 256 | 1.7e-1 | 2.9e-2 | 0.79 | 0.141 |
//! | wall | 0 (uniform) | 1/64 | 4 096 | 9.5e-2 | 1.4e-2 | 0.57 | 0.142 |
//!
//! (`cargo test -p radiosity --test wavelet -- --nocapture` prints them.) At F_ε = 0.05 the
//! Haar solution is exactly constant over the floor: each of its 16 elements gathers from the
//! quarter of the lamp above its own quarter of the floor through links of its own, the same
//! total for each by symmetry, and from the other three quarters through links of its quarter,
//! which push the same constant to all four. The same links carry slopes in the linear basis.

use glam::{DVec2, DVec3};
use radiosity::figures::empty_cube::cube_input_patches;
use radiosity::figures::wavelet_floor::{
    FloorError, Lamp, floor_error, lamp_and_floor, solve_both,
};
use radiosity::hierarchical::{GAUSS_LEGENDRE, HierarchicalOptions, Hierarchy};
use radiosity::patch::Patch;
use radiosity::wavelet::{Basis, WaveletRadiosity};

const RHO: f64 = 0.75;

/// Both bases on the floor of `lamp`, solved, with their errors; printed for the table above.
fn measured(lamp: Lamp, f_eps: f64, min_area: f64) -> ([WaveletRadiosity; 2], [FloorError; 2]) {
    let solutions = solve_both(lamp, f_eps, min_area);
    let errors = solutions.each_ref().map(|s| floor_error(lamp, s));
    println!(
        "{} F_ε={f_eps} A_ε={min_area}: {} links; L2 {:.2e} / {:.2e}, jump {:.3} / {:.4}, mean {:.6} / {:.6}",
        lamp.name(),
        solutions[0].link_count(),
        errors[0].l2,
        errors[1].l2,
        errors[0].max_jump,
        errors[1].max_jump,
        errors[0].mean_ratio,
        errors[1].mean_ratio,
    );
    (solutions, errors)
}

#[test]
fn hierarchical_radiosity_is_wavelet_radiosity_in_the_haar_basis() {
    // The empty cube without visibility, and a lamp, a floor and a blocker between them with it.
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
    let scenes = [
        (cube_input_patches(RHO), false),
        (
            vec![
                square(0.0, true, 0.5, 0.0),
                square(2.0, false, 0.5, 1.0),
                square(1.0, true, 0.3, 0.0),
            ],
            true,
        ),
    ];
    for (inputs, visibility) in scenes {
        let options = HierarchicalOptions {
            f_eps: 0.02,
            min_area: 1.0 / 64.0,
            visibility,
            ..Default::default()
        };
        let mut hierarchical = Hierarchy::build(&inputs, options);
        let sweeps = hierarchical.solve();
        let mut haar = WaveletRadiosity::build(&inputs, options, Basis::Haar);
        assert_eq!(haar.solve(), sweeps);
        assert_eq!(haar.link_count(), hierarchical.link_count());
        assert_eq!(haar.coupling_count(), hierarchical.link_count());
        for (k, b) in hierarchical.radiosity().iter().enumerate() {
            assert_eq!(haar.coefficients(k)[0], *b, "node {k}");
        }
        assert_eq!(haar.sweep_changes(), hierarchical.sweep_changes());
    }
}

#[test]
fn every_linear_link_carries_the_haar_form_factor_and_couplings_that_match_brute_force() {
    // The floor and the ceiling lamp 1 above it, linked at F_ε = 0.05 (76 links of nodes a half
    // or a quarter of the squares' side). A link of the whole squares (F_ε = 1) is off by
    // 1.2·10⁻³ of its K_00, mostly from the 3 × 3 receiver points over so large a node; the
    // error falls fast with the nodes' size (3·10⁻⁷ of K_00 for the links of F_ε = 0.01).
    let options = HierarchicalOptions {
        f_eps: 0.05,
        ..Default::default()
    };
    let linear = WaveletRadiosity::build(&lamp_and_floor(Lamp::Ceiling), options, Basis::Linear);
    let nodes = linear.hierarchy().nodes();
    let at = |v: &[DVec3; 4], st: DVec2| v[0] + (v[1] - v[0]) * st.x + (v[3] - v[0]) * st.y;
    // Composite Gauss-Legendre: 4 panels of 3 points along each of the four sides.
    let panels = 4;
    let rule: Vec<(DVec2, f64)> = (0..panels * 3)
        .flat_map(|i| (0..panels * 3).map(move |j| (i, j)))
        .map(|(i, j)| {
            let (s, w_s) = GAUSS_LEGENDRE[i % 3];
            let (t, w_t) = GAUSS_LEGENDRE[j % 3];
            let st = DVec2::new((i / 3) as f64 + s, (j / 3) as f64 + t) / panels as f64;
            (st, w_s * w_t / (panels * panels) as f64)
        })
        .collect();
    let mut worst: f64 = 0.0;
    for (l, link) in linear.hierarchy().links().iter().enumerate() {
        let k = linear.couplings(l);
        assert_eq!(k[0], link.form_factor);
        let (q, p) = (&nodes[link.receiver], &nodes[link.source]);
        // K_ab = ∫_q ∫_p φ_a G φ_b (means over q), G = cos θ_x cos θ_y / (π r²).
        let mut want = [0.0; 16];
        for &(x_st, w_x) in &rule {
            let x = at(&q.vertices, x_st);
            for &(y_st, w_y) in &rule {
                let d = at(&p.vertices, y_st) - x;
                let r2 = d.length_squared();
                let g = q.normal.dot(d) * -p.normal.dot(d) / (std::f64::consts::PI * r2 * r2);
                let w = w_x * w_y * g * p.area;
                for a in 0..4 {
                    for b in 0..4 {
                        want[a * 4 + b] +=
                            w * Basis::Linear.value(a, x_st) * Basis::Linear.value(b, y_st);
                    }
                }
            }
        }
        for ab in 0..16 {
            worst = worst.max((k[ab] - want[ab]).abs() / want[0]);
        }
    }
    println!("the couplings' largest error is {worst:.2e} of their link's K_00");
    assert!(worst < 1e-4, "{worst}");
}

#[test]
fn both_bases_bring_the_exact_power_to_the_floor() {
    // The floor's mean B is ρ E F_floor→lamp (Howell C-11, C-14), whatever the basis.
    for lamp in Lamp::ALL {
        let (_, [haar, linear]) = measured(lamp, 0.01, 1.0 / 64.0);
        assert!((haar.mean_ratio - 1.0).abs() < 1e-4, "{haar:?}");
        assert!((linear.mean_ratio - haar.mean_ratio).abs() < 1e-12);
    }
}

#[test]
fn halving_the_elements_halves_the_haar_error_and_quarters_the_linear_one() {
    // F_ε = 0: every pair is linked at the smallest elements (uniform refinement).
    let (_, coarse) = measured(Lamp::Ceiling, 0.0, 1.0 / 16.0);
    let (_, fine) = measured(Lamp::Ceiling, 0.0, 1.0 / 64.0);
    let haar = coarse[0].l2 / fine[0].l2;
    let linear = coarse[1].l2 / fine[1].l2;
    assert!((1.8..2.2).contains(&haar), "Haar: {haar}");
    assert!((3.6..4.4).contains(&linear), "linear: {linear}");
}

#[test]
fn a_smaller_link_threshold_lowers_the_error_until_the_elements_limit_it() {
    let min_area = 1.0 / 64.0;
    let (_, uniform) = measured(Lamp::Ceiling, 0.0, min_area);
    for basis in [0, 1] {
        let mut last = (0, f64::INFINITY);
        for f_eps in [0.1, 0.05, 0.02, 0.01, 0.005, 0.002] {
            let (solutions, errors) = measured(Lamp::Ceiling, f_eps, min_area);
            let (links, error) = (solutions[basis].link_count(), errors[basis].l2);
            assert!(
                links >= last.0 && error <= last.1,
                "{f_eps}: {links} {error}"
            );
            last = (links, error);
        }
        // At F_ε = 0.002 the links reach the elements of A_ε: the error is the uniform one.
        assert!((last.1 / uniform[basis].l2 - 1.0).abs() < 0.01);
    }
}

#[test]
fn the_haar_solution_is_blocky_and_the_linear_basis_on_the_same_links_is_not() {
    // The failure: constant on each element, Haar's B jumps at every element edge, by a tenth
    // of the mean here. The remedy: the linear basis on the very same links.
    let (solutions, [haar, linear]) = measured(Lamp::Ceiling, 0.01, 1.0 / 64.0);
    assert_eq!(solutions[0].link_count(), solutions[1].link_count());
    assert!(haar.max_jump > 0.1, "{haar:?}");
    assert!(linear.max_jump < haar.max_jump / 25.0, "{linear:?}");
    assert!(linear.l2 < haar.l2 / 15.0, "{linear:?}");
    // As many links as the linear basis needs for that error would leave Haar far behind.
    let (coarse, coarse_errors) = measured(Lamp::Ceiling, 0.05, 1.0 / 64.0);
    assert!(coarse[1].link_count() * 30 < solutions[0].link_count());
    assert!(coarse_errors[1].l2 < haar.l2 / 3.0);
}

#[test]
fn where_the_lamp_touches_the_floor_the_linear_basis_falls_to_first_order() {
    // At the corners where the wall lamp meets the floor, B has no limit (it depends on the
    // direction one comes from): an element there errs by the same amount however small it is,
    // and no polynomial on it helps. The linear basis keeps a constant factor over Haar, no more.
    let (_, coarse) = measured(Lamp::Wall, 0.0, 1.0 / 16.0);
    let (_, fine) = measured(Lamp::Wall, 0.0, 1.0 / 64.0);
    let linear = coarse[1].l2 / fine[1].l2;
    assert!((1.7..2.4).contains(&linear), "linear: {linear}");
    assert!(fine[1].l2 < fine[0].l2 / 5.0);
    assert!((fine[1].max_jump / coarse[1].max_jump - 1.0).abs() < 0.1);
    assert!(fine[1].max_jump > 0.1);
}

#[test]
fn the_closed_cube_keeps_its_energy_better_with_the_linear_basis() {
    // Σ A_i B_i = Σ A_i E_i / (1 − ρ) in a closed scene of one reflectance, here (1/4) / (1 − ρ):
    // light that bounces between the faces, so the sources' slopes matter too.
    let options = HierarchicalOptions {
        f_eps: 0.05,
        min_area: 1.0 / 64.0,
        ..Default::default()
    };
    let inputs = cube_input_patches(RHO);
    let energy = |basis| {
        let mut w = WaveletRadiosity::build(&inputs, options, basis);
        w.solve();
        let power: f64 = (0..inputs.len())
            .map(|i| inputs[i].area() * w.input_mean(i).x)
            .sum();
        power / (0.25 / (1.0 - RHO)) - 1.0
    };
    let (haar, linear) = (energy(Basis::Haar), energy(Basis::Linear));
    println!("energy off by {haar:+.2e} (Haar) and {linear:+.2e} (linear)");
    assert!(haar.abs() < 0.05 && linear.abs() < haar.abs() / 10.0);
}

#[test]
fn in_a_uniformly_glowing_cube_the_linear_basis_errs_three_times_less_but_not_zero() {
    // Every face emits E = 1: B = E / (1 − ρ) = 4 everywhere. Both bases represent it; their
    // errors come from links that average G over coarse nodes, worst along the cube's edges.
    let options = HierarchicalOptions {
        f_eps: 0.05,
        min_area: 1.0 / 64.0,
        ..Default::default()
    };
    let mut inputs = cube_input_patches(RHO);
    for patch in &mut inputs {
        patch.emission = DVec3::ONE;
    }
    let worst = |basis| {
        let mut w = WaveletRadiosity::build(&inputs, options, basis);
        w.solve();
        let mut worst: f64 = 0.0;
        for (k, node) in w.hierarchy().nodes().iter().enumerate() {
            if node.children.is_none() {
                for (s, _) in GAUSS_LEGENDRE {
                    for (t, _) in GAUSS_LEGENDRE {
                        let b = w.radiosity_in(k, DVec2::new(s, t)).x;
                        worst = worst.max((b / 4.0 - 1.0).abs());
                    }
                }
            }
        }
        worst
    };
    let (haar, linear) = (worst(Basis::Haar), worst(Basis::Linear));
    println!("largest error {haar:.3} (Haar) and {linear:.3} (linear)");
    assert!(linear > 0.05 && linear < haar / 3.0);
}
