//! The chapter's material: its reflection coefficients.

use crate::Color;

/// How a surface reflects and transmits light, in the chapter's terms.
///
/// | chapter | field | meaning | used in |
/// |---|---|---|---|
/// | C | `color` | the surface's colour (a texture may replace it) | (5.2), (5.6) |
/// | Ka | `k_a` | ambient reflection coefficient | (5.1)-(5.2) |
/// | Kd | `k_d` | diffuse reflection coefficient | (5.3), (5.6) |
/// | Ks | `k_s` | specular (highlight) coefficient | (5.7), (5.11) |
/// | n | `shininess` | the highlight's exponent | (5.7), (5.11) |
/// | ks | `k_r` | weight of the reflected ray (named `k_r` so it is not confused with Ks) | (5.14) |
/// | kt | `k_t` | weight of the transmitted ray | (5.14) |
/// | η | `eta` | index of refraction of the solid | Snell's law |
///
/// The ambient and diffuse terms are filtered by `color`; the highlight has
/// the light's colour (a white highlight on red plastic), as in the chapter's
/// figures and in POV-Ray. The coefficients are scalars: the colour carries
/// the spectrum, the coefficients carry how much of it each term reflects.
///
/// ```
/// use lighting::{Material, Vec3};
/// let red_plastic = Material { color: Vec3::new(0.8, 0.1, 0.1), k_s: 0.5, shininess: 40.0, ..Material::default() };
/// assert_eq!(red_plastic.k_t, 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// The surface colour C, linear RGB.
    pub color: Color,
    /// Ka: the fraction of the ambient light reflected.
    pub k_a: f32,
    /// Kd: the fraction of direct light reflected diffusely (Lambert).
    pub k_d: f32,
    /// Ks: the height of the specular highlight.
    pub k_s: f32,
    /// n: the highlight exponent; larger is a smaller, sharper highlight.
    pub shininess: f32,
    /// The chapter's ks in (5.14): the weight of the mirror-reflected ray.
    pub k_r: f32,
    /// The chapter's kt in (5.14): the weight of the transmitted (refracted) ray.
    pub k_t: f32,
    /// η: the index of refraction inside the solid (1 = no bending).
    pub eta: f32,
}

impl Default for Material {
    /// A matte white surface: Ka = 0.1, Kd = 0.8, no highlight, opaque, no mirror.
    fn default() -> Self {
        Material {
            color: Color::ONE,
            k_a: 0.1,
            k_d: 0.8,
            k_s: 0.0,
            shininess: 1.0,
            k_r: 0.0,
            k_t: 0.0,
            eta: 1.0,
        }
    }
}
