//! Ambient light: Eqs. (5.1)-(5.2).
//!
//! The ambient model gives every point of an object the same reflected
//! intensity `I_env = K_a·I_a` (5.1): `I_a` is the ambient light, scattered
//! by all the surfaces of the scene, and `K_a` the surface's ambient
//! reflectance. Written per colour channel it is (5.2), `R = K_aR·R_a`, and
//! likewise for G and B. Every point reflects the same amount whatever its orientation,
//! so a sphere lit this way is a flat disk (Fig. 5.1, `fig5_01_ambient`).

use crate::Color;

/// The ambient term `I_env = K_a·I_a`, Eq. (5.1), per channel as in Eq. (5.2).
///
/// - `k_a`: the ambient reflection coefficient per channel (the material's
///   scalar Ka times its colour C);
/// - `i_a`: the ambient light `I_a`.
///
/// ```
/// use lighting::{ambient::ambient, Vec3};
/// let i = ambient(Vec3::splat(0.2), Vec3::new(1.0, 0.5, 0.0));
/// assert_eq!(i, Vec3::new(0.2, 0.1, 0.0));
/// ```
#[doc(alias = "ambient light")]
// ANCHOR: ambient
pub fn ambient(k_a: Color, i_a: Color) -> Color {
    k_a * i_a
}
// ANCHOR_END: ambient
