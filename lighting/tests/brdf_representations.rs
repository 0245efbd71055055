//! The representations of a BRDF that section 5.1.5 names, against the
//! model they represent: a table over Rusinkiewicz's half and difference
//! angles (the data-driven BRDF), Kautz and McCool's separable
//! approximation, and spherical harmonics of a lobe. Each one's laws, and
//! each one's failure beside its remedy, with the numbers measured.
//!
//! The error is `brdf::relative_rms_error` over [`PAIRS`] cosine-weighted
//! pairs of directions: the relative `L²` error of `f·cos θ_l·cos θ_v`.
//! Two seeds give the same errors to within about 10 % at this count, so
//! the tests compare errors by factors, not to the last digit.

use lighting::Vec3;
use lighting::brdf::{
    Brdf, CookTorrance, cosine_weighted_pairs, ggx_distribution, relative_rms_error,
};
use lighting::brdf_table::{BrdfTable, Parameterization};
use lighting::separable::SeparableBrdf;
use lighting::sh_lobe::{ShCookTorrance, Window, ZonalLobe};
use proptest::prelude::*;
use std::f64::consts::PI;

/// The model every representation approximates: a glossy lobe over a diffuse base.
const MODEL: CookTorrance = CookTorrance {
    k_d: 0.3,
    k_s: 0.7,
    roughness: 0.15,
    f0: 0.9,
};

const PAIRS: usize = 1 << 17;

fn error(brdf: &dyn Brdf) -> f64 {
    relative_rms_error(brdf, &MODEL, &cosine_weighted_pairs(PAIRS, 11))
}

fn table(parameterization: Parameterization, n: usize) -> BrdfTable {
    BrdfTable::from_brdf(&MODEL, parameterization, [n, n, n])
}

const PARAMETERIZATIONS: [Parameterization; 3] = [
    Parameterization::IncidentOutgoing,
    Parameterization::HalfDifference,
    Parameterization::HalfDifferenceSqrt,
];

fn direction(theta_deg: f32, phi_deg: f32) -> Vec3 {
    let (t, p) = (theta_deg.to_radians(), phi_deg.to_radians());
    Vec3::new(t.sin() * p.cos(), t.sin() * p.sin(), t.cos())
}

// ---- Rusinkiewicz's coordinates ------------------------------------------

#[test]
fn the_coordinates_of_the_directions_of_a_node_are_the_node() {
    for p in PARAMETERIZATIONS {
        for i in 1..8 {
            for j in 1..8 {
                for k in 1..8 {
                    let u = [i as f32 / 8.0, j as f32 / 8.0, k as f32 / 8.0];
                    let (l, v) = p.directions(u);
                    if l.z <= 1e-3 || v.z <= 1e-3 {
                        continue; // below the horizon: no BRDF there
                    }
                    let back = p.coordinates(Vec3::Z, l, v);
                    for axis in 0..3 {
                        assert!(
                            (back[axis] - u[axis]).abs() < 1e-3,
                            "{p:?} {u:?} -> {back:?}"
                        );
                    }
                }
            }
        }
    }
}

proptest! {
    #[test]
    fn swapping_light_and_viewer_leaves_the_half_difference_coordinates_alone(
        theta_l in 0.0f32..89.0, phi_l in 0.0f32..360.0,
        theta_v in 0.0f32..89.0, phi_v in 0.0f32..360.0,
    ) {
        // Reciprocity turns d by π about h; the fold of φ_d absorbs it.
        let (l, v) = (direction(theta_l, phi_l), direction(theta_v, phi_v));
        let p = Parameterization::HalfDifference;
        let (a, b) = (p.coordinates(Vec3::Z, l, v), p.coordinates(Vec3::Z, v, l));
        // θ_d = angle(h, l) = angle(h, v) exactly; φ_d up to the rounding of atan2.
        prop_assert!((a[0] - b[0]).abs() < 1e-5 && (a[1] - b[1]).abs() < 1e-4, "{:?} vs {:?}", a, b);
        prop_assert!((a[2] - b[2]).abs() < 1e-3, "{:?} vs {:?}", a, b);
    }

    #[test]
    fn every_representation_is_reciprocal_finite_and_zero_below_the_horizon(
        theta_l in 0.0f32..180.0, phi_l in 0.0f32..360.0,
        theta_v in 0.0f32..180.0, phi_v in 0.0f32..360.0,
    ) {
        let (l, v) = (direction(theta_l, phi_l), direction(theta_v, phi_v));
        for (name, brdf) in small_representations() {
            let (f_lv, f_vl) = (brdf.eval(Vec3::Z, l, v), brdf.eval(Vec3::Z, v, l));
            prop_assert!(f_lv.is_finite(), "{}: {}", name, f_lv);
            if l.z <= 0.0 || v.z <= 0.0 {
                prop_assert_eq!(f_lv, 0.0, "{} below the horizon", name);
            }
            // Coordinates are rounded independently for (l, v) and (v, l).
            prop_assert!((f_lv - f_vl).abs() <= 2e-3 * f_lv.abs().max(1.0), "{}: {} vs {}", name, f_lv, f_vl);
        }
    }
}

fn small_representations() -> Vec<(&'static str, Box<dyn Brdf>)> {
    let half = table(Parameterization::HalfDifferenceSqrt, 8);
    vec![
        (
            "table (θ_i, θ_o, Δφ)",
            Box::new(table(Parameterization::IncidentOutgoing, 8)),
        ),
        ("separable", Box::new(SeparableBrdf::factorize(&half, 2))),
        ("table (√θ_h, θ_d, φ_d)", Box::new(half)),
        ("SH", Box::new(ShCookTorrance::new(MODEL, 8, Window::None))),
    ]
}

// ---- the data-driven BRDF: a table ---------------------------------------

#[test]
fn a_table_is_its_model_at_its_nodes() {
    for p in PARAMETERIZATIONS {
        let t = table(p, 9);
        for (i, j, k) in [(1, 2, 3), (2, 5, 1), (4, 4, 4), (3, 1, 7)] {
            let (l, v) = p.directions([i as f32 / 8.0, j as f32 / 8.0, k as f32 / 8.0]);
            let (f_table, f_model) = (t.eval(Vec3::Z, l, v), MODEL.eval(Vec3::Z, l, v));
            assert!(
                (f_table - f_model).abs() <= 2e-3 * f_model,
                "{p:?} node ({i}, {j}, {k}): {f_table} vs {f_model}"
            );
        }
    }
}

#[test]
fn the_error_of_a_table_falls_at_least_twofold_each_time_its_resolution_doubles() {
    for p in PARAMETERIZATIONS {
        let errors = [8, 16, 32].map(|n| error(&table(p, n)));
        for pair in errors.windows(2) {
            assert!(pair[1] < pair[0] / 2.0, "{p:?}: {errors:?}");
        }
    }
}

#[test]
fn crowding_the_nodes_towards_the_highlight_cuts_the_error_of_a_small_table() {
    // 16³ = 4096 values each. Measured: (θ_i, θ_o, Δφ) 0.171, (θ_h, θ_d, φ_d)
    // 0.099, (√θ_h, θ_d, φ_d) 0.047 (Matusik et al.'s indexing of θ_h).
    let [incident_outgoing, uniform, crowded] = PARAMETERIZATIONS.map(|p| error(&table(p, 16)));
    assert!(
        uniform > 1.7 * crowded,
        "uniform θ_h {uniform}, √θ_h {crowded}"
    );
    assert!(
        incident_outgoing > 3.0 * crowded,
        "(θ_i, θ_o, Δφ) {incident_outgoing}, √θ_h {crowded}"
    );
}

// ---- Kautz and McCool's separable approximation ---------------------------

/// `f·cos θ_l·cos θ_v` at a node, the matrix the SVD factorises.
fn weighted_node(t: &BrdfTable, node: [usize; 3]) -> f64 {
    let r = t.resolution();
    let u = [0, 1, 2].map(|a| node[a] as f32 / (r[a] - 1) as f32);
    let (l, v) = t.parameterization().directions(u);
    let f = t.values()[(node[0] * r[1] + node[1]) * r[2] + node[2]];
    f64::from(f) * f64::from(l.z.max(0.0)) * f64::from(v.z.max(0.0))
}

fn nodes(n: usize) -> impl Iterator<Item = [usize; 3]> {
    (0..n).flat_map(move |i| (0..n).flat_map(move |j| (0..n).map(move |k| [i, j, k])))
}

#[test]
fn the_error_of_k_terms_is_the_root_sum_of_squares_of_the_dropped_singular_values() {
    // Eckart-Young, over the nodes, in the Frobenius norm.
    let t = table(Parameterization::HalfDifferenceSqrt, 16);
    for terms in [1usize, 2, 4, 16] {
        let s = SeparableBrdf::factorize(&t, terms);
        let frobenius: f64 = nodes(16)
            .map(|node| (s.node_value(node) - weighted_node(&t, node)).powi(2))
            .sum::<f64>()
            .sqrt();
        let dropped: f64 = s.singular_values()[terms..]
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        let scale = s.singular_values()[0];
        assert!(
            (frobenius - dropped).abs() <= 1e-3 * dropped + 1e-5 * scale,
            "{terms} terms: {frobenius} vs {dropped}"
        );
    }
}

#[test]
fn the_singular_values_are_sorted_and_not_negative() {
    let t = table(Parameterization::IncidentOutgoing, 12);
    let s = SeparableBrdf::factorize(&t, 3);
    assert_eq!(s.singular_values().len(), 12);
    assert_eq!(s.terms(), 3);
    assert_eq!(s.coefficient_count(), 3 * (12 + 144));
    for pair in s.singular_values().windows(2) {
        assert!(pair[0] >= pair[1] && pair[1] >= 0.0, "{pair:?}");
    }
}

#[test]
fn one_term_is_close_in_half_difference_angles_and_far_in_incident_outgoing_ones() {
    // Kautz and McCool's change of variables. 32³ tables, one term each.
    // Measured: 0.805 in (θ_i | θ_o, Δφ), 0.081 in (√θ_h | θ_d, φ_d); the
    // second singular value is 47 % of the first, against 3.4 %.
    let chapter = SeparableBrdf::factorize(&table(Parameterization::IncidentOutgoing, 32), 1);
    let half = SeparableBrdf::factorize(&table(Parameterization::HalfDifferenceSqrt, 32), 1);
    let (e_chapter, e_half) = (error(&chapter), error(&half));
    assert!(e_chapter > 5.0 * e_half, "{e_chapter} vs {e_half}");
    let ratio = |s: &SeparableBrdf| s.singular_values()[1] / s.singular_values()[0];
    assert!(
        ratio(&chapter) > 0.4 && ratio(&half) < 0.05,
        "{} vs {}",
        ratio(&chapter),
        ratio(&half)
    );
}

#[test]
fn the_error_falls_with_the_terms_down_to_the_error_of_the_table() {
    let t = table(Parameterization::HalfDifferenceSqrt, 32);
    let errors = [1, 2, 4, 8].map(|k| error(&SeparableBrdf::factorize(&t, k)));
    for pair in errors.windows(2) {
        assert!(pair[1] < pair[0], "{errors:?}");
    }
    let all_terms = error(&SeparableBrdf::factorize(&t, 32));
    let of_table = error(&t);
    // Every term kept interpolates f·cos θ_l·cos θ_v instead of f: as good as the table.
    assert!(
        (0.5..1.5).contains(&(all_terms / of_table)),
        "{all_terms} {of_table} {errors:?}"
    );
}

/// A separable BRDF without the clamp at zero.
struct Unclamped(SeparableBrdf, Parameterization);
impl Brdf for Unclamped {
    fn eval(&self, n: Vec3, l: Vec3, v: Vec3) -> f32 {
        if n.dot(l) <= 0.0 || n.dot(v) <= 0.0 {
            return 0.0;
        }
        self.0.sum_of_terms(self.1.coordinates(n, l, v)) / (n.dot(l) * n.dot(v))
    }
}

#[test]
fn a_truncated_svd_goes_negative_and_clamping_it_at_zero_only_lowers_the_error() {
    // In (θ_i | θ_o, Δφ), where the terms fight over the ridge of the
    // highlight. Measured on 32³: the lowest node value is −0.41 with three
    // terms, and 2170 of the 131 072 pairs get a negative sum.
    let p = Parameterization::IncidentOutgoing;
    let t = table(p, 32);
    // One term is the product of the leading singular vectors of a
    // non-negative matrix, which are non-negative (Perron-Frobenius).
    let one = SeparableBrdf::factorize(&t, 1);
    let three = SeparableBrdf::factorize(&t, 3);
    let lowest = |s: &SeparableBrdf| {
        nodes(32)
            .map(|node| s.node_value(node))
            .fold(f64::MAX, f64::min)
    };
    let scale = one.singular_values()[0];
    assert!(lowest(&one) >= -1e-9 * scale, "{}", lowest(&one));
    assert!(lowest(&three) < -0.3, "{}", lowest(&three));
    let negative = cosine_weighted_pairs(PAIRS, 11)
        .iter()
        .filter(|(l, v)| three.sum_of_terms(p.coordinates(Vec3::Z, *l, *v)) < 0.0)
        .count();
    assert!(negative > PAIRS / 100, "{negative} pairs");
    let clamped = error(&three);
    let unclamped = error(&Unclamped(three, p));
    assert!(clamped < 0.99 * unclamped, "{clamped} vs {unclamped}");
}

// ---- spherical harmonics of a lobe ----------------------------------------

fn ggx(mu: f64) -> f64 {
    f64::from(ggx_distribution(mu as f32, MODEL.roughness))
}

#[test]
fn a_polynomial_lobe_of_degree_at_most_the_order_is_reproduced() {
    let lobe = |mu: f64| 0.25 + mu * mu - 0.5 * mu * mu * mu;
    let zonal = ZonalLobe::project(lobe, 3, Window::None, true);
    for mu in [-1.0f32, -0.4, 0.0, 0.3, 0.9, 1.0] {
        let exact = lobe(f64::from(mu)) as f32;
        assert!(
            (zonal.eval(mu) - exact).abs() < 1e-5,
            "{mu}: {} vs {exact}",
            zonal.eval(mu)
        );
    }
    // The degree-4 term is missing at order 3, so μ⁴ is not reproduced.
    let quartic = ZonalLobe::project(|mu| mu.powi(4), 3, Window::None, true);
    assert!((quartic.eval(1.0) - 1.0).abs() > 0.1);
}

#[test]
fn the_first_order_coefficient_of_the_ggx_lobe_is_its_projected_area_one() {
    // c₁ = 2π ∫ D(μ) μ dμ = ∫ D(h)(n·h) dω_h = 1 for every roughness.
    for alpha in [0.1f32, 0.15, 0.5, 1.0] {
        let z = ZonalLobe::project(
            |mu| f64::from(ggx_distribution(mu as f32, alpha)),
            1,
            Window::None,
            false,
        );
        assert!(
            (z.coefficients()[1] - 1.0).abs() < 1e-4,
            "α = {alpha}: {}",
            z.coefficients()[1]
        );
    }
}

#[test]
fn parseval_gives_the_truncation_error_and_it_never_grows_with_the_order() {
    // ∫ (g − g_L)² dω = Σ_{l>L} (2l+1)/(4π) c_l², with g = D above the horizon, 0 below.
    let full = ZonalLobe::project(ggx, 256, Window::None, false);
    let steps = 20_000;
    let mut previous = f64::MAX;
    for order in [4usize, 8, 16, 32, 64] {
        let truncated = ZonalLobe::project(ggx, order, Window::None, false);
        let mut direct = 0.0;
        for i in 0..steps {
            let theta = (i as f64 + 0.5) * PI / steps as f64;
            let g = if theta < PI / 2.0 {
                ggx(theta.cos())
            } else {
                0.0
            };
            let d = g - f64::from(truncated.eval(theta.cos() as f32));
            direct += d * d * 2.0 * PI * theta.sin() * PI / steps as f64;
        }
        let tail: f64 = full.coefficients()[order + 1..]
            .iter()
            .enumerate()
            .map(|(k, c)| (2 * (order + 1 + k) + 1) as f64 / (4.0 * PI) * c * c)
            .sum();
        assert!(
            (direct - tail).abs() < 1e-3 * tail + 1e-6,
            "L = {order}: {direct} vs {tail}"
        );
        assert!(direct < previous, "L = {order}");
        previous = direct;
    }
}

/// The most negative and the largest value of a lobe's series over the upper hemisphere.
fn range(z: &ZonalLobe) -> (f32, f32) {
    (0..=2000)
        .map(|i| z.eval(i as f32 / 2000.0))
        .fold((f32::MAX, f32::MIN), |(lo, hi), g| (lo.min(g), hi.max(g)))
}

#[test]
fn a_truncated_series_of_a_sharp_lobe_rings_below_zero_and_hanns_window_removes_it() {
    // α = 0.15: the peak D(1) = 1/(πα²) = 14.1. Measured most negative
    // values: −0.334 (order 8) and −0.127 (order 16) truncated; −0.0016 and
    // +0.0028 with the window.
    let peak = ggx_distribution(1.0, MODEL.roughness);
    for order in [8usize, 16] {
        let (lo_plain, _) = range(&ZonalLobe::project(ggx, order, Window::None, false));
        let (lo_hann, _) = range(&ZonalLobe::project(ggx, order, Window::Hann, false));
        assert!(lo_plain < -0.008 * peak, "order {order}: {lo_plain}");
        assert!(lo_hann > -0.0002 * peak, "order {order}: {lo_hann}");
        assert!(
            lo_plain.abs() > 50.0 * lo_hann.min(0.0).abs(),
            "order {order}"
        );
    }
}

#[test]
fn the_window_buys_its_smoothness_with_accuracy() {
    // At the same order the windowed lobe is lower and wider: larger L² error.
    for order in [8usize, 16, 32] {
        let plain = error(&ShCookTorrance::new(MODEL, order, Window::None));
        let hann = error(&ShCookTorrance::new(MODEL, order, Window::Hann));
        assert!(
            hann > 1.2 * plain,
            "order {order}: Hann {hann}, plain {plain}"
        );
    }
}

#[test]
fn the_error_of_the_series_falls_with_the_order_to_below_a_thousandth_at_64() {
    let errors =
        [8usize, 16, 32, 64].map(|order| error(&ShCookTorrance::new(MODEL, order, Window::None)));
    for pair in errors.windows(2) {
        assert!(pair[1] < pair[0] / 2.0, "{errors:?}");
    }
    assert!(errors[3] < 1e-3, "{errors:?}");
}
