//! # The fast (inverse) square root from the bits of a float
//!
//! Every lighting equation of the section needs unit vectors, and a unit
//! vector costs a square root: `l = (p_light − p)/|p_light − p|`, or the
//! `√(N·N)·√(L·L)` of Eq. (5.5). Renderers of the 1990s could not afford an
//! exact one per pixel and per light, and the graphics literature collected
//! fast approximations. Lalonde and Dawson's Graphics Gems square root (1990),
//! which the chapter cites, looks the answer up in a table indexed by the
//! float's exponent and leading mantissa bits ([`crate::sqrt_table`]); its best-known descendant,
//! shipped in Quake III (1999) and analysed by Lomont (2003), needs no table
//! at all. Both rest on one fact: **the bits of a positive float, read as an
//! integer, are roughly a scaled and shifted `log₂` of its value.** So
//!
//! ```text
//! bits(x) ≈ 2²³ · (log₂ x + 127)
//! log₂(1/√x) = −½ log₂ x   ⇒   bits(1/√x) ≈ MAGIC − bits(x)/2
//! ```
//!
//! an integer shift and a subtraction give `1/√x` to about 3.4 %, and each
//! Newton-Raphson step `y ← y·(3/2 − x·y²/2)` roughly squares the error.
//! Multiply by `x` and you have `√x`; multiply a vector by it and you have
//! [`fast_normalize`].
//!
//! The errors below were measured exhaustively: the bit trick and the Newton
//! steps commute exactly with multiplying `x` by 4 (the result halves,
//! exactly), so the relative error over all 2²⁴ floats of `[1, 4)` is the
//! relative error over all normal floats. [`max_relative_error`] is that
//! measurement, and the tests repeat it against the constants.
//!
//! | Newton steps | [`fast_inv_sqrt`] | [`fast_sqrt`] |
//! |---|---|---|
//! | 0 | 3.438e-2 | 3.438e-2 |
//! | 1 | 1.753e-3 | 1.753e-3 |
//! | 2 | 4.734e-6 | 4.756e-6 |
//!
//! For comparison, `f32::sqrt` is correctly rounded (2⁻²⁴ ≈ 5.96e-8) and
//! `1.0 / x.sqrt()` is within 8.94e-8. The example `chart_sqrt` draws error
//! against time per call; `benches/sqrt.rs` times them with criterion. On a
//! modern CPU the trick without Newton steps is still a few times faster
//! than the hardware square root, but two steps, which are still 80 times
//! less accurate, cost about as much: a history lesson more than a
//! recommendation.

use glam::Vec3;

/// The magic constant of the Quake III inverse square root, `0x5f3759df`.
///
/// It is `bits(1/√x) + bits(x)/2` with a bias tuned so that the first guess
/// errs about equally above and below. See [`fast_inv_sqrt`].
pub const QUAKE_MAGIC: u32 = 0x5f37_59df;

/// Lomont's (2003) constant, `0x5f375a86`, slightly better after one Newton step.
///
/// After one step its maximum relative error is 1.7513e-3 against
/// [`QUAKE_MAGIC`]'s 1.7523e-3; after two steps the two are equal to within
/// rounding. Use it with [`fast_inv_sqrt_with_magic`].
pub const LOMONT_MAGIC: u32 = 0x5f37_5a86;

/// Maximum relative error `|y − 1/√x| · √x` of [`fast_inv_sqrt`], indexed by
/// the number of Newton steps (0, 1, 2), over all positive normal `x`.
///
/// Measured exhaustively over `[1, 4)` with [`max_relative_error`] and
/// rounded up in the fourth digit: 3.43758e-2, 1.75234e-3, 4.73299e-6.
/// For 3 or more steps the error reaches the `f32` rounding floor,
/// about 1.5e-7.
// ANCHOR: inv_sqrt_error_bound
pub const FAST_INV_SQRT_MAX_REL_ERROR: [f32; 3] = [3.438e-2, 1.753e-3, 4.734e-6];
// ANCHOR_END: inv_sqrt_error_bound

/// Maximum relative error `|y − √x| / √x` of [`fast_sqrt`], indexed by the
/// number of Newton steps (0, 1, 2), over all positive normal `x`.
///
/// Measured like [`FAST_INV_SQRT_MAX_REL_ERROR`]: 3.43758e-2, 1.75232e-3,
/// 4.75568e-6 (the final multiplication by `x` adds one rounding).
// ANCHOR: sqrt_error_bound
pub const FAST_SQRT_MAX_REL_ERROR: [f32; 3] = [3.438e-2, 1.753e-3, 4.756e-6];
// ANCHOR_END: sqrt_error_bound

/// The fast inverse square root `1/√x` with [`QUAKE_MAGIC`] and `newton_steps`
/// Newton-Raphson steps.
///
/// ```text
/// y₀ = from_bits(0x5f3759df − to_bits(x)/2)
/// y_{k+1} = y_k · (3/2 − (x/2) · y_k²)        (Newton's method on 1/y² − x = 0)
/// ```
///
/// Maximum relative error over positive normal `x`:
/// [`FAST_INV_SQRT_MAX_REL_ERROR`]`[newton_steps]` (3.4 %, 0.18 %, 4.7e-6
/// for 0, 1, 2 steps); the error has both signs. It never panics.
///
/// Outside the positive normal floats the trick has no special cases, which
/// is why it is fast. What it returns (measured; `s` = `newton_steps`):
///
/// | `x` | `s = 0` | `s = 1` | `s = 2` |
/// |---|---|---|---|
/// | `+0.0` | 1.32e19 (not ∞) | 1.98e19 | 2.97e19 |
/// | subnormal | too small by up to ×2000 | still far off | still far off |
/// | negative | meaningless (e.g. −3.3e38 for −1), not NaN | `−∞` | `−∞` |
/// | `+∞` | 5.2e-20 (not 0) | `−∞` | `+∞` |
/// | NaN | a finite number | NaN | NaN |
///
/// ```
/// use lighting::fast_sqrt::fast_inv_sqrt;
/// // 1/√4 = 0.5, within 3.5 % with no Newton step and 0.2 % with one.
/// assert!((fast_inv_sqrt(4.0, 0) - 0.5).abs() <= 0.5 * 0.0344);
/// assert!((fast_inv_sqrt(4.0, 1) - 0.5).abs() <= 0.5 * 0.00176);
/// ```
#[doc(alias = "rsqrt")]
#[doc(alias = "Quake")]
#[doc(alias = "0x5f3759df")]
#[inline]
pub fn fast_inv_sqrt(x: f32, newton_steps: u32) -> f32 {
    fast_inv_sqrt_with_magic(x, QUAKE_MAGIC, newton_steps)
}

/// The fast inverse square root with a chosen magic constant.
///
/// `y₀ = from_bits(magic − to_bits(x)/2)`, then `newton_steps` steps of
/// `y ← y·(3/2 − (x/2)·y²)`, as in [`fast_inv_sqrt`] (which uses
/// [`QUAKE_MAGIC`]; try [`LOMONT_MAGIC`]). The subtraction wraps, so any
/// `x` and `magic` are accepted without panicking.
///
/// ```
/// use lighting::fast_sqrt::{fast_inv_sqrt_with_magic, LOMONT_MAGIC};
/// assert!((fast_inv_sqrt_with_magic(16.0, LOMONT_MAGIC, 2) - 0.25).abs() < 0.25 * 5e-6);
/// ```
#[inline]
// ANCHOR: fast_inv_sqrt_with_magic
pub fn fast_inv_sqrt_with_magic(x: f32, magic: u32, newton_steps: u32) -> f32 {
    let half_x = 0.5 * x;
    let mut y = f32::from_bits(magic.wrapping_sub(x.to_bits() >> 1));
    for _ in 0..newton_steps {
        y *= 1.5 - half_x * y * y;
    }
    y
}
// ANCHOR_END: fast_inv_sqrt_with_magic

/// The fast square root `√x = x · (1/√x)`, built on [`fast_inv_sqrt`].
///
/// Maximum relative error over positive normal `x`:
/// [`FAST_SQRT_MAX_REL_ERROR`]`[newton_steps]`. Never panics. At `x = ±0`
/// it returns `±0` (the huge finite inverse times zero), which is why it is
/// safer than the inverse; for negative `x` it returns a large positive
/// number or `+∞` (not NaN), for `+∞` it returns `+∞` for 0 or 2 steps and
/// `−∞` for 1 step, NaN stays NaN, and subnormal `x` come out too small by up
/// to a factor of 2000.
///
/// ```
/// use lighting::fast_sqrt::fast_sqrt;
/// assert!((fast_sqrt(9.0, 2) - 3.0).abs() < 3.0 * 5e-6);
/// assert_eq!(fast_sqrt(0.0, 1), 0.0);
/// ```
#[inline]
pub fn fast_sqrt(x: f32, newton_steps: u32) -> f32 {
    x * fast_inv_sqrt(x, newton_steps)
}

/// Normalises `v` with the fast inverse square root: `v · fast_inv_sqrt(v·v)`.
///
/// The chapter's use of the trick: every `l`, `v`, `h` and interpolated `n`
/// of the lighting equations has to be made unit length. The length of the
/// result is `1 ± FAST_INV_SQRT_MAX_REL_ERROR[newton_steps]` (plus a few
/// roundings). The zero vector maps to the zero vector (not NaN, unlike
/// [`Vec3::normalize`]); vectors whose squared length is subnormal (length
/// below about 1e-19) or overflows come out wrong.
///
/// ```
/// use lighting::fast_sqrt::fast_normalize;
/// use lighting::Vec3;
/// let n = fast_normalize(Vec3::new(3.0, 0.0, 4.0), 1); // length 5
/// assert!((n.length() - 1.0).abs() < 2e-3);
/// assert_eq!(fast_normalize(Vec3::ZERO, 1), Vec3::ZERO);
/// ```
#[inline]
// ANCHOR: fast_normalize
pub fn fast_normalize(v: Vec3, newton_steps: u32) -> Vec3 {
    v * fast_inv_sqrt(v.length_squared(), newton_steps)
}
// ANCHOR_END: fast_normalize

/// The maximum relative error `|approx(x) − exact(x)| / |exact(x)|` over every
/// `f32` in `[1, 4)` (all 2²⁴ of them), computed in `f64`.
///
/// Because relative error is invariant when `x` is scaled by a power of 4
/// for the bit trick (and for correctly rounded functions up to the same
/// rounding behaviour), this is the maximum over all positive normal floats.
/// `exact` receives `x` widened to `f64`, e.g. `|x| 1.0 / x.sqrt()`. Takes
/// about 0.1 s in a release build; the tests and `chart_sqrt` use it.
///
/// ```
/// use lighting::fast_sqrt::max_relative_error;
/// // f32::sqrt is correctly rounded: half an ulp of [1, 2), 2⁻²⁴.
/// let e = max_relative_error(f32::sqrt, f64::sqrt);
/// assert!(e <= 2f64.powi(-24) && e > 0.99 * 2f64.powi(-24));
/// ```
pub fn max_relative_error(approx: impl Fn(f32) -> f32, exact: impl Fn(f64) -> f64) -> f64 {
    (1.0f32.to_bits()..4.0f32.to_bits())
        .map(|bits| {
            let x = f32::from_bits(bits);
            let e = exact(f64::from(x));
            (f64::from(approx(x)) - e).abs() / e.abs()
        })
        .fold(0.0, f64::max)
}
