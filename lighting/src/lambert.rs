//! Lambert's diffuse reflection: Eqs. (5.3)-(5.6).
//!
//! A matte surface scatters light equally in all directions, so how bright it
//! looks does not depend on where the viewer is; it depends only on how much
//! light falls on each unit of area. A beam of cross-section `A` lands on an
//! area `A / cos α`, where `α` is the angle between the normal `N` and the
//! direction `L` to the light (Lambert's cosine law), so `I = I_l·K_d·cos α`.
//! For unit vectors `cos α = N·L`, and a light behind the surface
//! (`N·L < 0`) contributes nothing: `I = I_l·K_d·max(0, N·L)`.

use crate::Color;
use glam::Vec3;

/// Lambert's diffuse term `I = I_l·K_d·max(0, N·L)`, Eqs. (5.3)-(5.6).
///
/// - `k_d`: the diffuse coefficient per channel (the material's Kd times C);
/// - `i_l`: the light's intensity `I_l`;
/// - `normal` (N): unit surface normal, pointing out of the surface;
/// - `to_light` (L): unit vector from the surface point *towards* the light.
///
/// The clamp at zero is what keeps a light behind the surface from
/// subtracting light.
///
/// ```
/// use lighting::{lambert::lambert, Vec3};
/// let n = Vec3::Y;
/// // Light at 60 degrees from the normal: cos 60° = 1/2.
/// let l = Vec3::new(60f32.to_radians().sin(), 60f32.to_radians().cos(), 0.0);
/// let i = lambert(Vec3::ONE, Vec3::ONE, n, l);
/// assert!((i.x - 0.5).abs() < 1e-6);
/// // Light below the horizon: nothing.
/// assert_eq!(lambert(Vec3::ONE, Vec3::ONE, n, -l), Vec3::ZERO);
/// ```
#[doc(alias = "Lambertian")]
#[doc(alias = "diffuse")]
#[doc(alias = "N·L")]
// ANCHOR: lambert
pub fn lambert(k_d: Color, i_l: Color, normal: Vec3, to_light: Vec3) -> Color {
    debug_assert!(normal.is_normalized(), "normal must be unit length");
    debug_assert!(to_light.is_normalized(), "to_light must be unit length");
    let cos_alpha = normal.dot(to_light).max(0.0);
    k_d * i_l * cos_alpha
}
// ANCHOR_END: lambert
