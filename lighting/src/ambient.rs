//! Ambient light: Eqs. (5.1)-(5.2).
//!
//! The simplest model gives every point of an object the same intensity
//! (5.1); the ambient model makes that intensity the ambient light `I_a`,
//! scattered by all the surfaces of the scene, reflected with the coefficient
//! `K_a` (5.2). Every point reflects the same amount whatever its orientation,
//! so a sphere lit this way is a flat disk (Fig. 5.1, `fig5_01_ambient`).

use crate::Color;

/// The ambient term `I = K_a·I_a`, Eq. (5.2).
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
