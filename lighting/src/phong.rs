//! Phong's specular highlight and Blinn's half-vector form: Eqs. (5.7)-(5.11).
//!
//! A shiny surface reflects most light near the mirror direction `R` of the
//! light. Phong modelled the highlight as `cos^n θ`, where `θ` is the angle
//! between `R` and the direction `V` to the viewer (5.7): with unit
//! vectors `cos θ = R·V`, and `L + R = 2S` (5.8) with `S = (N·L)N` (5.9)
//! gives `R = 2(N·L)N − L` (5.10). A larger `n` gives a
//! smaller, sharper highlight.
//!
//! Blinn replaced `R·V` by `N·H`, where `H` is the *half vector* between `L`
//! and `V`, so that `cos θ` becomes `cos γ = N·H` (5.11): it is cheaper with a directional light and a distant
//! viewer (`H` is then the same at every point) and better behaved at grazing
//! angles. The chapter writes `H = (L + V)/2`. That vector is *not* unit
//! length (its length is `cos(ψ/2)`, with ψ the angle between L and V), so
//! `N·H` never reaches 1 and the highlight fades as the light moves away from
//! the viewer. [`half_vector`] normalises it: `H = (L + V)/|L + V|`.
//! [`chapter_half_vector`] keeps the chapter's form so a test can show what
//! it does.
//!
//! The angle between N and H is half the angle between R and V (in the plane
//! of incidence), so Blinn's lobe with exponent `4n` has about the width of
//! Phong's with exponent `n` ([`blinn_exponent_matching_phong`],
//! `phong_vs_blinn` example).

use crate::Color;
use crate::optics::reflect;
use glam::Vec3;

/// Phong's highlight `I = I_l·K_s·max(0, R·V)^n`, Eqs. (5.7)-(5.10).
///
/// - `k_s`: the specular coefficient per channel (Ks; white for plastic);
/// - `shininess` (n): the exponent;
/// - `i_l`: the light's intensity;
/// - `normal` (N), `to_light` (L), `to_viewer` (V): unit vectors pointing
///   away from the surface point; `R = 2(N·L)N − L` is computed here.
///
/// A light behind the surface (`N·L ≤ 0`) gives no highlight.
///
/// ```
/// use lighting::{phong::phong_specular, Vec3};
/// let n = Vec3::Y;
/// let l = Vec3::new(1.0, 1.0, 0.0).normalize();
/// let r = Vec3::new(-1.0, 1.0, 0.0).normalize(); // the mirror direction
/// // Looking straight along R: cos 0 = 1, the full Ks·I_l.
/// let i = phong_specular(Vec3::splat(0.5), 20.0, Vec3::ONE, n, l, r);
/// assert!((i.x - 0.5).abs() < 1e-6);
/// ```
#[doc(alias = "Phong")]
#[doc(alias = "specular")]
// ANCHOR: phong_specular
pub fn phong_specular(
    k_s: Color,
    shininess: f32,
    i_l: Color,
    normal: Vec3,
    to_light: Vec3,
    to_viewer: Vec3,
) -> Color {
    debug_assert!(to_viewer.is_normalized(), "to_viewer must be unit length");
    if normal.dot(to_light) <= 0.0 {
        return Color::ZERO;
    }
    let r = reflect(to_light, normal);
    let cos_phi = r.dot(to_viewer).max(0.0);
    k_s * i_l * cos_phi.powf(shininess)
}
// ANCHOR_END: phong_specular

/// The unit half vector `H = (L + V)/|L + V|` of Eq. (5.11), normalised.
///
/// `to_light` (L) and `to_viewer` (V) are unit vectors pointing away from the
/// surface. When they point in opposite directions (`L = −V`) there is no
/// half vector and the result is `None`, not a NaN from dividing by zero.
///
/// ```
/// use lighting::{phong::half_vector, Vec3};
/// assert_eq!(half_vector(Vec3::X, Vec3::Y), Some(Vec3::new(1.0, 1.0, 0.0).normalize()));
/// assert_eq!(half_vector(Vec3::X, -Vec3::X), None);
/// ```
#[doc(alias = "half vector")]
// ANCHOR: half_vector
pub fn half_vector(to_light: Vec3, to_viewer: Vec3) -> Option<Vec3> {
    debug_assert!(to_light.is_normalized(), "to_light must be unit length");
    debug_assert!(to_viewer.is_normalized(), "to_viewer must be unit length");
    let sum = to_light + to_viewer;
    // |L + V| = 2·cos(θ/2); below 1e-6 its direction is rounding noise.
    let length = sum.length();
    (length > 1e-6).then(|| sum / length)
}
// ANCHOR_END: half_vector

/// The half vector exactly as the chapter writes it, `H = (L + V)/2`: NOT unit length.
///
/// Its length is `cos(θ/2)`, θ the angle between L and V, so `(N·H)^n` is at
/// most `cos^n(θ/2)`: with the light 90° away from the viewer and `n = 50`
/// the brightest highlight is `0.707^50 ≈ 3·10⁻⁸` instead of 1. Kept only to
/// show that failure; use [`half_vector`].
///
/// ```
/// use lighting::{phong::chapter_half_vector, Vec3};
/// let h = chapter_half_vector(Vec3::X, Vec3::Y);
/// assert!((h.length() - 45f32.to_radians().cos()).abs() < 1e-6);
/// ```
// ANCHOR: chapter_half_vector
pub fn chapter_half_vector(to_light: Vec3, to_viewer: Vec3) -> Vec3 {
    (to_light + to_viewer) / 2.0
}
// ANCHOR_END: chapter_half_vector

/// Blinn's highlight `I = I_l·K_s·max(0, N·H)^n` with the unit half vector, Eq. (5.11).
///
/// Same arguments and conventions as [`phong_specular`]. A light behind the
/// surface (`N·L ≤ 0`), or `L = −V` (no half vector), gives no highlight.
///
/// ```
/// use lighting::{phong::blinn_phong_specular, Vec3};
/// let n = Vec3::Y;
/// let l = Vec3::new(1.0, 1.0, 0.0).normalize();
/// let v = Vec3::new(-1.0, 1.0, 0.0).normalize(); // V = R, so H = N
/// let i = blinn_phong_specular(Vec3::ONE, 100.0, Vec3::ONE, n, l, v);
/// assert!((i.x - 1.0).abs() < 1e-6);
/// ```
#[doc(alias = "Blinn")]
#[doc(alias = "Blinn-Phong")]
// ANCHOR: blinn_phong_specular
pub fn blinn_phong_specular(
    k_s: Color,
    shininess: f32,
    i_l: Color,
    normal: Vec3,
    to_light: Vec3,
    to_viewer: Vec3,
) -> Color {
    debug_assert!(normal.is_normalized(), "normal must be unit length");
    if normal.dot(to_light) <= 0.0 {
        return Color::ZERO;
    }
    match half_vector(to_light, to_viewer) {
        Some(h) => k_s * i_l * normal.dot(h).max(0.0).powf(shininess),
        None => Color::ZERO,
    }
}
// ANCHOR_END: blinn_phong_specular

/// The Blinn exponent whose highlight has about the width of Phong's with exponent `n`: `4n`.
///
/// In the plane of incidence the angle between N and H is half the angle φ
/// between R and V, so Blinn's `cos^m(φ/2)` is compared with Phong's
/// `cos^n(φ)`. Near the peak `cos x ≈ e^(−x²/2)`, giving `e^(−m·φ²/8)` and
/// `e^(−n·φ²/2)`: equal when `m = 4n`. Out of the plane the two lobes differ
/// in shape (Blinn's is elongated at grazing angles), which no exponent fixes.
///
/// ```
/// assert_eq!(lighting::phong::blinn_exponent_matching_phong(10.0), 40.0);
/// ```
// ANCHOR: blinn_exponent_matching_phong
pub fn blinn_exponent_matching_phong(phong_shininess: f32) -> f32 {
    4.0 * phong_shininess
}
// ANCHOR_END: blinn_exponent_matching_phong
