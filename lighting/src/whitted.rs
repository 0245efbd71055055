//! Whitted's global model, Eq. (5.14).
//!
//! A ray tracer adds to the local colour of a point the light arriving along
//! the mirror direction and along the refracted direction, each already
//! traced (recursively) by the tracer:
//!
//! `I = I_local + k_s·I_reflected + k_t·I_transmitted`
//!
//! where the chapter's `k_s` (our `Material::k_r`) and `k_t` say how much of
//! each the surface passes on. This crate only combines the three colours;
//! tracing the two rays is the `raytrace` crate's job (section 5.3).

use crate::Color;

/// Whitted's combination `I = I_local + k_r·I_reflected + k_t·I_transmitted`, Eq. (5.14).
///
/// - `local`: the local model's colour at the point (Eq. 5.15, with shadows);
/// - `k_r`: the weight of the reflected ray (the chapter's ks, `Material::k_r`);
/// - `reflected`: the colour traced along the mirror direction;
/// - `k_t`: the weight of the transmitted ray (`Material::k_t`);
/// - `transmitted`: the colour traced along the refracted direction (black
///   when there is none, e.g. on total internal reflection).
///
/// ```
/// use lighting::{whitted::whitted, Vec3};
/// let i = whitted(Vec3::splat(0.1), 0.5, Vec3::ONE, 0.25, Vec3::ONE);
/// assert_eq!(i, Vec3::splat(0.85));
/// ```
#[doc(alias = "global illumination")]
// ANCHOR: whitted
pub fn whitted(local: Color, k_r: f32, reflected: Color, k_t: f32, transmitted: Color) -> Color {
    local + k_r * reflected + k_t * transmitted
}
// ANCHOR_END: whitted
