//! The fast square roots against their documented error bounds.
//!
//! Every bound is checked exhaustively over the 2²⁴ floats of `[1, 4)`,
//! which covers all positive normal floats because the bit trick commutes
//! with scaling by 4 (checked below too). Each documented constant must hold
//! (measured ≤ constant) and must not be loose (measured ≥ 0.9 × constant).

use lighting::Vec3;
use lighting::fast_sqrt::{
    FAST_INV_SQRT_MAX_REL_ERROR, FAST_SQRT_MAX_REL_ERROR, LOMONT_MAGIC, QUAKE_MAGIC, fast_inv_sqrt,
    fast_inv_sqrt_with_magic, fast_normalize, fast_sqrt, max_relative_error,
};
use proptest::prelude::*;

fn inv_sqrt_exact(x: f64) -> f64 {
    1.0 / x.sqrt()
}

fn assert_tight(measured: f64, documented: f32, what: &str) {
    let documented = f64::from(documented);
    assert!(
        measured <= documented,
        "{what}: measured {measured:e} exceeds the documented {documented:e}"
    );
    assert!(
        measured >= 0.9 * documented,
        "{what}: documented {documented:e} is loose, measured only {measured:e}"
    );
}

#[test]
fn fast_inv_sqrt_meets_its_documented_error_for_0_1_and_2_newton_steps() {
    for steps in 0..3u32 {
        let measured = max_relative_error(|x| fast_inv_sqrt(x, steps), inv_sqrt_exact);
        assert_tight(
            measured,
            FAST_INV_SQRT_MAX_REL_ERROR[steps as usize],
            &format!("fast_inv_sqrt with {steps} steps"),
        );
    }
}

#[test]
fn fast_sqrt_meets_its_documented_error_for_0_1_and_2_newton_steps() {
    for steps in 0..3u32 {
        let measured = max_relative_error(|x| fast_sqrt(x, steps), f64::sqrt);
        assert_tight(
            measured,
            FAST_SQRT_MAX_REL_ERROR[steps as usize],
            &format!("fast_sqrt with {steps} steps"),
        );
    }
}

#[test]
fn each_newton_step_shrinks_the_error_roughly_quadratically() {
    let e = FAST_INV_SQRT_MAX_REL_ERROR.map(f64::from);
    // Newton: e₁ ≈ (3/2)·e₀², e₂ ≈ (3/2)·e₁².
    for k in 0..2 {
        let predicted = 1.5 * e[k] * e[k];
        assert!(e[k + 1] < e[k] / 10.0);
        assert!(
            (e[k + 1] / predicted - 1.0).abs() < 0.1,
            "step {k}: {} vs {predicted}",
            e[k + 1]
        );
    }
}

#[test]
fn three_newton_steps_reach_the_f32_rounding_floor() {
    let measured = max_relative_error(|x| fast_inv_sqrt(x, 3), inv_sqrt_exact);
    assert!(measured < 2e-7, "{measured:e}");
}

#[test]
fn lomonts_constant_is_slightly_better_than_quakes_after_one_step() {
    let quake = max_relative_error(
        |x| fast_inv_sqrt_with_magic(x, QUAKE_MAGIC, 1),
        inv_sqrt_exact,
    );
    let lomont = max_relative_error(
        |x| fast_inv_sqrt_with_magic(x, LOMONT_MAGIC, 1),
        inv_sqrt_exact,
    );
    assert!(lomont < quake, "Lomont {lomont:e}, Quake {quake:e}");
    assert!((lomont - 1.7513e-3).abs() < 1e-7, "{lomont:e}");
}

#[test]
fn the_hardware_square_roots_are_within_a_rounding_of_exact() {
    let sqrt = max_relative_error(f32::sqrt, f64::sqrt);
    let inv = max_relative_error(|x| 1.0 / x.sqrt(), inv_sqrt_exact);
    assert!(sqrt <= 2f64.powi(-24), "{sqrt:e}");
    assert!(inv < 8.95e-8, "{inv:e}");
}

#[test]
fn scaling_x_by_four_exactly_halves_the_fast_inverse_square_root() {
    // This is why a sweep of [1, 4) measures the error of all normal floats.
    for bits in (1.0f32.to_bits()..4.0f32.to_bits()).step_by(9973) {
        let x = f32::from_bits(bits);
        for steps in 0..3 {
            for k in -20..20 {
                let scale = 4f32.powi(k);
                assert_eq!(
                    fast_inv_sqrt(x * scale, steps),
                    fast_inv_sqrt(x, steps) / 2f32.powi(k),
                    "x = {x}, 4^{k}, {steps} steps"
                );
            }
        }
    }
}

#[test]
fn fast_inv_sqrt_of_zero_is_huge_but_finite() {
    for steps in 0..3 {
        let y = fast_inv_sqrt(0.0, steps);
        assert!(y.is_finite() && y > 1e19, "{steps} steps: {y}");
    }
}

#[test]
fn fast_sqrt_of_zero_is_zero_with_the_sign_of_zero() {
    for steps in 0..3 {
        assert_eq!(fast_sqrt(0.0, steps).to_bits(), 0.0f32.to_bits());
        assert_eq!(fast_sqrt(-0.0, steps).to_bits(), (-0.0f32).to_bits());
    }
}

#[test]
fn negative_inputs_give_meaningless_numbers_not_nan() {
    for x in [-1.0f32, -4.0, -1e-20, -1e20, f32::NEG_INFINITY] {
        for steps in 0..3 {
            assert!(!fast_inv_sqrt(x, steps).is_nan(), "x = {x}, {steps} steps");
            assert!(!fast_sqrt(x, steps).is_nan(), "x = {x}, {steps} steps");
        }
    }
    assert_eq!(fast_inv_sqrt(-1.0, 1), f32::NEG_INFINITY);
}

#[test]
fn infinity_and_nan_give_the_documented_results() {
    assert!(fast_inv_sqrt(f32::INFINITY, 0) > 0.0 && fast_inv_sqrt(f32::INFINITY, 0) < 1e-19);
    assert_eq!(fast_inv_sqrt(f32::INFINITY, 1), f32::NEG_INFINITY);
    assert_eq!(fast_inv_sqrt(f32::INFINITY, 2), f32::INFINITY);
    assert_eq!(fast_sqrt(f32::INFINITY, 0), f32::INFINITY);
    assert_eq!(fast_sqrt(f32::INFINITY, 1), f32::NEG_INFINITY);
    assert!(fast_inv_sqrt(f32::NAN, 0).is_finite());
    assert!(fast_inv_sqrt(f32::NAN, 1).is_nan());
    assert!(fast_sqrt(f32::NAN, 0).is_nan());
}

#[test]
fn subnormal_inputs_are_far_outside_the_error_bound() {
    // The exponent field of a subnormal is 0: the "bits are a logarithm" idea fails.
    for steps in 0..3 {
        let worst = (1u32..0x0080_0000)
            .step_by(101)
            .map(|bits| {
                let x = f32::from_bits(bits);
                let exact = inv_sqrt_exact(f64::from(x));
                (f64::from(fast_inv_sqrt(x, steps)) - exact).abs() / exact
            })
            .fold(0.0, f64::max);
        assert!(worst > 0.99, "{steps} steps: {worst}");
    }
}

#[test]
fn fast_normalize_of_the_zero_vector_is_the_zero_vector() {
    assert_eq!(fast_normalize(Vec3::ZERO, 2), Vec3::ZERO);
}

proptest! {
    #[test]
    fn fast_normalize_gives_unit_length_within_the_documented_error(
        x in -1e3f32..1e3, y in -1e3f32..1e3, z in -1e3f32..1e3, steps in 0u32..3,
    ) {
        let v = Vec3::new(x, y, z);
        prop_assume!(v.length() > 1e-3);
        let n = fast_normalize(v, steps);
        let bound = FAST_INV_SQRT_MAX_REL_ERROR[steps as usize] + 1e-6;
        prop_assert!((n.length() - 1.0).abs() <= bound, "{} for {v}", n.length());
        prop_assert!(n.dot(v.normalize()) > 1.0 - bound);
    }

    #[test]
    fn fast_sqrt_is_within_its_bound_for_any_positive_normal_float(
        x in f32::MIN_POSITIVE..f32::MAX, steps in 0u32..3,
    ) {
        let exact = f64::from(x).sqrt();
        let error = (f64::from(fast_sqrt(x, steps)) - exact).abs() / exact;
        prop_assert!(error <= f64::from(FAST_SQRT_MAX_REL_ERROR[steps as usize]));
    }
}
