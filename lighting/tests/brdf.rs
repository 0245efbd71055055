//! Section 5.1.5 as tests: which BRDFs are physically plausible.
//!
//! The white-furnace test: light a surface with radiance 1 from every
//! direction; what it sends to the eye is its directional albedo ρ(v), which
//! must not exceed 1. The quadrature is deterministic; its error for the
//! lobes used here is below [`QUADRATURE_TOLERANCE`] at [`SAMPLES`] samples
//! (checked against closed forms below).

use lighting::Vec3;
use lighting::brdf::{
    Brdf, ClassicPhong, CookTorrance, Lambertian, NormalizedBlinnPhong, blinn_phong_normalization,
    blinn_phong_normalization_approx, directional_albedo, ggx_distribution, smith_g2,
};
use proptest::prelude::*;
use std::f32::consts::PI;

/// Samples per albedo: a 256 × 256 grid.
const SAMPLES: u32 = 65_536;
/// What the quadrature may be off by at [`SAMPLES`] for the lobes tested here.
const QUADRATURE_TOLERANCE: f32 = 1e-3;

/// The view direction at `theta_deg` from the normal `Vec3::Y`.
fn view(theta_deg: f32) -> Vec3 {
    let t = theta_deg.to_radians();
    Vec3::new(t.sin(), t.cos(), 0.0)
}

const VIEW_ANGLES: [f32; 9] = [0.0, 15.0, 30.0, 45.0, 60.0, 70.0, 80.0, 85.0, 89.5];

/// A BRDF whose value is the same constant everywhere above the horizon.
struct Constant(f32);
impl Brdf for Constant {
    fn eval(&self, normal: Vec3, to_light: Vec3, to_viewer: Vec3) -> f32 {
        if normal.dot(to_light) <= 0.0 || normal.dot(to_viewer) <= 0.0 {
            0.0
        } else {
            self.0
        }
    }
}

/// The chapter's specular term read literally as a BRDF: the reflected
/// intensity `k_s (r·v)^n` carries no `n·l`, so `f = k_s (r·v)^n / (π n·l)`
/// (with `1/π` as in `k_d/π`). Kept here, not in the crate, to show why
/// [`ClassicPhong`] drops the division.
struct LiteralChapterPhong {
    k_s: f32,
    shininess: f32,
}
impl Brdf for LiteralChapterPhong {
    fn eval(&self, n: Vec3, l: Vec3, v: Vec3) -> f32 {
        let n_dot_l = n.dot(l);
        if n_dot_l <= 0.0 || n.dot(v) <= 0.0 {
            return 0.0;
        }
        let r = 2.0 * n_dot_l * n - l;
        self.k_s * r.dot(v).max(0.0).powf(self.shininess) / (PI * n_dot_l)
    }
}

/// `f(v, l)` in place of `f(l, v)`: integrating it over `l` gives the energy
/// reflected from a light at `v`, over all view directions.
struct Swapped<B>(B);
impl<B: Brdf> Brdf for Swapped<B> {
    fn eval(&self, normal: Vec3, to_light: Vec3, to_viewer: Vec3) -> f32 {
        self.0.eval(normal, to_viewer, to_light)
    }
}

fn all_brdfs() -> Vec<(&'static str, Box<dyn Brdf>)> {
    vec![
        ("Lambertian", Box::new(Lambertian { k_d: 0.7 })),
        (
            "ClassicPhong",
            Box::new(ClassicPhong {
                k_d: 0.3,
                k_s: 0.7,
                shininess: 20.0,
            }),
        ),
        (
            "NormalizedBlinnPhong",
            Box::new(NormalizedBlinnPhong {
                k_d: 0.3,
                k_s: 0.7,
                shininess: 20.0,
            }),
        ),
        (
            "CookTorrance",
            Box::new(CookTorrance {
                k_d: 0.3,
                k_s: 0.7,
                roughness: 0.3,
                f0: 0.9,
            }),
        ),
    ]
}

// ---- the quadrature -------------------------------------------------------

#[test]
fn a_constant_brdf_of_one_over_pi_has_albedo_one() {
    for theta in VIEW_ANGLES {
        let rho = directional_albedo(&Constant(1.0 / PI), Vec3::Y, view(theta), SAMPLES);
        assert!((rho - 1.0).abs() < 1e-5, "{theta}°: {rho}");
    }
}

#[test]
fn the_quadrature_converges_to_the_closed_form_phong_albedo() {
    // Seen from above, ∫ (r·v)^n cos θ dω = 2π/(n+2): a sharp, non-constant integrand.
    for shininess in [1.0f32, 10.0, 100.0] {
        let phong = ClassicPhong {
            k_d: 0.0,
            k_s: 1.0,
            shininess,
        };
        let exact = 2.0 * PI / (shininess + 2.0);
        let coarse = (directional_albedo(&phong, Vec3::Y, Vec3::Y, 1024) - exact).abs();
        let fine = (directional_albedo(&phong, Vec3::Y, Vec3::Y, SAMPLES) - exact).abs();
        assert!(fine < QUADRATURE_TOLERANCE, "n = {shininess}: error {fine}");
        assert!(fine <= coarse, "n = {shininess}: {fine} > {coarse}");
    }
}

#[test]
fn the_albedo_does_not_depend_on_how_the_normal_is_oriented() {
    let brdf = CookTorrance {
        k_d: 0.2,
        k_s: 0.8,
        roughness: 0.4,
        f0: 0.5,
    };
    let up = directional_albedo(&brdf, Vec3::Y, view(60.0), SAMPLES);
    let tilt = glam::Quat::from_axis_angle(Vec3::new(1.0, 2.0, 3.0).normalize(), 1.1);
    let tilted = directional_albedo(&brdf, tilt * Vec3::Y, tilt * view(60.0), SAMPLES);
    assert!(
        (up - tilted).abs() < QUADRATURE_TOLERANCE,
        "{up} vs {tilted}"
    );
}

// ---- Lambert ----------------------------------------------------------------

#[test]
fn lamberts_albedo_equals_k_d() {
    for k_d in [0.0f32, 0.25, 0.8, 1.0] {
        for theta in VIEW_ANGLES {
            let rho = directional_albedo(&Lambertian { k_d }, Vec3::Y, view(theta), SAMPLES);
            assert!((rho - k_d).abs() < 1e-5, "k_d = {k_d}, {theta}°: {rho}");
        }
    }
}

// ---- the classic Phong lobe creates energy ----------------------------------

#[test]
fn classic_phong_reflects_more_than_it_receives_though_k_d_plus_k_s_is_one() {
    // k_d + k_s = 1, broad highlight, seen from straight above:
    // ρ = k_d + k_s·2π/(n+2) = 0.5 + 0.5·2π/3 = 1.5472.
    let phong = ClassicPhong {
        k_d: 0.5,
        k_s: 0.5,
        shininess: 1.0,
    };
    let rho = directional_albedo(&phong, Vec3::Y, Vec3::Y, SAMPLES);
    assert!((rho - 1.5472).abs() < 1e-3, "{rho}");
    // Still more than 1 at 60° from the normal, where the horizon clips the lobe.
    let rho_60 = directional_albedo(&phong, Vec3::Y, view(60.0), SAMPLES);
    assert!((rho_60 - 1.1377).abs() < 1e-3, "{rho_60}");
}

#[test]
fn classic_phong_with_all_energy_in_the_lobe_exceeds_one_below_exponent_four() {
    // k_s = 1, k_d = 0: ρ = 2π/(n+2) > 1 exactly when n < 2π − 2 ≈ 4.28.
    for shininess in [1.0f32, 2.0, 4.0] {
        let expected = std::f32::consts::TAU / (shininess + 2.0); // 2.094, 1.571, 1.047
        let phong = ClassicPhong {
            k_d: 0.0,
            k_s: 1.0,
            shininess,
        };
        let rho = directional_albedo(&phong, Vec3::Y, Vec3::Y, SAMPLES);
        assert!((rho - expected).abs() < 1e-3, "n = {shininess}: {rho}");
        assert!(rho > 1.0);
    }
    let sharper = ClassicPhong {
        k_d: 0.0,
        k_s: 1.0,
        shininess: 5.0,
    };
    assert!(directional_albedo(&sharper, Vec3::Y, Vec3::Y, SAMPLES) < 1.0);
}

#[test]
fn the_literal_chapter_phong_is_not_reciprocal() {
    let literal = LiteralChapterPhong {
        k_s: 1.0,
        shininess: 10.0,
    };
    let (l, v) = (view(20.0), view(-40.0)); // r·v = 0.94, but n·l ≠ n·v
    let (f_lv, f_vl) = (literal.eval(Vec3::Y, l, v), literal.eval(Vec3::Y, v, l));
    assert!(
        (f_lv - f_vl).abs() > 0.1 * f_lv.max(f_vl),
        "{f_lv} vs {f_vl}"
    );
}

#[test]
fn the_literal_chapter_phong_reflects_a_grazing_light_with_more_energy_than_it_brings() {
    // Seen by the viewer it looks dim (ρ(v) = 2/(n+1) ≤ 1 from above), but a
    // light 89° from the normal is reflected, summed over all view
    // directions, 1.26 times: the 1/(n·l) creates energy.
    let literal = LiteralChapterPhong {
        k_s: 1.0,
        shininess: 10.0,
    };
    let seen_from_above = directional_albedo(&literal, Vec3::Y, Vec3::Y, SAMPLES);
    assert!(
        (seen_from_above - 2.0 / 11.0).abs() < 1e-3,
        "{seen_from_above}"
    );
    let grazing_light = directional_albedo(&Swapped(literal), Vec3::Y, view(89.0), SAMPLES);
    assert!((grazing_light - 1.260).abs() < 0.01, "{grazing_light}");
}

// ---- the normalised Blinn-Phong lobe conserves energy -----------------------

#[test]
fn normalized_blinn_phong_reflects_exactly_k_s_seen_from_above() {
    for shininess in [0.0f32, 1.0, 5.0, 10.0, 50.0, 200.0] {
        let b = NormalizedBlinnPhong {
            k_d: 0.0,
            k_s: 1.0,
            shininess,
        };
        let rho = directional_albedo(&b, Vec3::Y, Vec3::Y, SAMPLES);
        assert!(
            (rho - 1.0).abs() < QUADRATURE_TOLERANCE,
            "n = {shininess}: {rho}"
        );
    }
}

#[test]
fn normalized_blinn_phong_never_exceeds_one_when_k_d_plus_k_s_is_one() {
    for shininess in [0.0f32, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0] {
        for (k_d, k_s) in [(0.0, 1.0), (0.5, 0.5), (0.9, 0.1)] {
            for theta in VIEW_ANGLES {
                let b = NormalizedBlinnPhong {
                    k_d,
                    k_s,
                    shininess,
                };
                let rho = directional_albedo(&b, Vec3::Y, view(theta), SAMPLES);
                assert!(
                    rho <= 1.0 + QUADRATURE_TOLERANCE,
                    "n = {shininess}, k_d = {k_d}, {theta}°: {rho}"
                );
            }
        }
    }
}

#[test]
fn the_popular_n_plus_8_normalisation_overshoots_by_up_to_seven_percent() {
    // (n+8)/(8π) is the Real-Time Rendering approximation of the exact factor.
    let ratio = blinn_phong_normalization_approx(10.0) / blinn_phong_normalization(10.0);
    assert!((ratio - 1.0748).abs() < 1e-3, "{ratio}");
    struct ApproxBlinnPhong;
    impl Brdf for ApproxBlinnPhong {
        fn eval(&self, n: Vec3, l: Vec3, v: Vec3) -> f32 {
            if n.dot(l) <= 0.0 || n.dot(v) <= 0.0 {
                return 0.0;
            }
            blinn_phong_normalization_approx(10.0) * n.dot((l + v).normalize()).powf(10.0)
        }
    }
    let rho = directional_albedo(&ApproxBlinnPhong, Vec3::Y, Vec3::Y, SAMPLES);
    assert!((rho - 1.0748).abs() < 1e-3, "{rho}");
}

// ---- Cook-Torrance conserves energy -----------------------------------------

#[test]
fn cook_torrance_never_exceeds_one_when_k_d_plus_k_s_is_one() {
    for roughness in [0.1f32, 0.2, 0.3, 0.5, 0.7, 1.0] {
        for f0 in [0.04f32, 0.5, 1.0] {
            for (k_d, k_s) in [(0.0, 1.0), (0.5, 0.5)] {
                for theta in VIEW_ANGLES {
                    let ct = CookTorrance {
                        k_d,
                        k_s,
                        roughness,
                        f0,
                    };
                    let rho = directional_albedo(&ct, Vec3::Y, view(theta), SAMPLES);
                    assert!(
                        rho <= 1.0 + QUADRATURE_TOLERANCE,
                        "α = {roughness}, F0 = {f0}, k_d = {k_d}, {theta}°: {rho}"
                    );
                }
            }
        }
    }
}

#[test]
fn a_white_rough_microfacet_surface_keeps_only_a_third_of_the_light_seen_from_above() {
    // Single scattering only: light that bounces twice between microfacets is
    // lost. For α = 1, F = 1: D = 1/π and G₂/(4 (n·l)(n·v)) = 1/(2 (n·l + n·v)),
    // so from above ρ = ∫₀¹ μ/(1+μ) dμ = 1 − ln 2 = 0.3069.
    let ct = CookTorrance {
        k_d: 0.0,
        k_s: 1.0,
        roughness: 1.0,
        f0: 1.0,
    };
    let above = directional_albedo(&ct, Vec3::Y, Vec3::Y, SAMPLES);
    assert!((above - (1.0 - 2f32.ln())).abs() < 1e-3, "{above}");
}

#[test]
fn the_ggx_distribution_projects_to_unit_area() {
    // ∫ D(h) (n·h) dω_h = 1: integrate D(n·l) with the quadrature's cos θ.
    struct GgxAsIntegrand(f32);
    impl Brdf for GgxAsIntegrand {
        fn eval(&self, n: Vec3, l: Vec3, _v: Vec3) -> f32 {
            ggx_distribution(n.dot(l).max(0.0), self.0)
        }
    }
    for alpha in [0.2f32, 0.5, 1.0] {
        let area = directional_albedo(&GgxAsIntegrand(alpha), Vec3::Y, Vec3::Y, 262_144);
        assert!(
            (area - 1.0).abs() < QUADRATURE_TOLERANCE,
            "α = {alpha}: {area}"
        );
    }
}

#[test]
fn cook_torrance_computes_d_g_f_over_four_cosines() {
    let ct = CookTorrance {
        k_d: 0.0,
        k_s: 1.0,
        roughness: 0.35,
        f0: 1.0,
    };
    let (n, l, v) = (Vec3::Y, view(50.0), Vec3::new(-0.3, 0.6, 0.4).normalize());
    let h = (l + v).normalize();
    let expected = ggx_distribution(n.dot(h), 0.35) * smith_g2(n.dot(l), n.dot(v), 0.35)
        / (4.0 * n.dot(l) * n.dot(v));
    let f = ct.eval(n, l, v);
    assert!((f - expected).abs() < 1e-5 * expected, "{f} vs {expected}");
}

// ---- every BRDF: reciprocity, no NaN, never negative ------------------------

#[test]
fn no_brdf_returns_nan_on_the_horizon_or_for_opposite_directions() {
    let horizon = Vec3::X;
    let above = view(30.0);
    let cases = [
        (horizon, above),    // n·l = 0
        (above, horizon),    // n·v = 0
        (horizon, -horizon), // l = −v, both on the horizon
        (above, -above),     // l = −v, v below
        (horizon, horizon),
    ];
    for (name, brdf) in all_brdfs() {
        for (l, v) in cases {
            let f = brdf.eval(Vec3::Y, l, v);
            assert!(f.is_finite(), "{name}: f({l}, {v}) = {f}");
            assert_eq!(f, 0.0, "{name}: f({l}, {v}) = {f}");
        }
    }
}

fn hemisphere_direction(cos_theta: f32, phi: f32) -> Vec3 {
    let sin_theta = (1.0 - cos_theta * cos_theta).max(0.0).sqrt();
    Vec3::new(sin_theta * phi.cos(), cos_theta, sin_theta * phi.sin()).normalize()
}

proptest! {
    #[test]
    fn every_brdf_is_reciprocal(
        cos_l in 0.0f32..=1.0, phi_l in 0.0f32..6.3,
        cos_v in 0.0f32..=1.0, phi_v in 0.0f32..6.3,
    ) {
        let (l, v) = (hemisphere_direction(cos_l, phi_l), hemisphere_direction(cos_v, phi_v));
        for (name, brdf) in all_brdfs() {
            let (f_lv, f_vl) = (brdf.eval(Vec3::Y, l, v), brdf.eval(Vec3::Y, v, l));
            prop_assert!(
                (f_lv - f_vl).abs() <= 1e-5 * f_lv.abs().max(1.0),
                "{}: f(l, v) = {}, f(v, l) = {}", name, f_lv, f_vl
            );
        }
    }

    #[test]
    fn every_brdf_is_finite_and_never_negative(
        cos_l in -1.0f32..=1.0, phi_l in 0.0f32..6.3,
        cos_v in -1.0f32..=1.0, phi_v in 0.0f32..6.3,
    ) {
        let (l, v) = (hemisphere_direction(cos_l, phi_l), hemisphere_direction(cos_v, phi_v));
        for (name, brdf) in all_brdfs() {
            let f = brdf.eval(Vec3::Y, l, v);
            prop_assert!(f.is_finite() && f >= 0.0, "{}: {}", name, f);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn energy_is_not_created_by_the_physically_based_brdfs(
        k_d in 0.0f32..=1.0, roughness in 0.1f32..=1.0, f0 in 0.0f32..=1.0,
        shininess in 0.0f32..=200.0, theta in 0.0f32..89.9,
    ) {
        let k_s = 1.0 - k_d;
        let v = view(theta);
        let b = NormalizedBlinnPhong { k_d, k_s, shininess };
        let rho_b = directional_albedo(&b, Vec3::Y, v, SAMPLES);
        prop_assert!(rho_b <= 1.0 + QUADRATURE_TOLERANCE, "{:?} at {}°: {}", b, theta, rho_b);
        let ct = CookTorrance { k_d, k_s, roughness, f0 };
        let rho_ct = directional_albedo(&ct, Vec3::Y, v, SAMPLES);
        prop_assert!(rho_ct <= 1.0 + QUADRATURE_TOLERANCE, "{:?} at {}°: {}", ct, theta, rho_ct);
    }
}
