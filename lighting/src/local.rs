//! The local model with many lights, Eqs. (5.12)-(5.13), and with shadows, Eqs. (5.15)-(5.16).
//!
//! With `m` lights the intensity at a point adds the ambient term once and
//! the diffuse and specular terms of every light (5.12)-(5.13):
//!
//! `I = K_a·I_a·C + Σ_i I_i·(K_d·C·max(0, N·L_i) + K_s·max(0, R_i·V)^n)`
//!
//! A point in the shadow of light `i` does not receive that light's direct
//! terms: the chapter multiplies them by `f_i(P)`, 1 where light `i` is
//! visible from P and 0 where it is not (5.15)-(5.16). Finding `f_i` needs
//! the rest of the scene (a ray tracer casts a shadow ray), so the caller
//! supplies it as a closure.

use crate::light::{Light, LightSample};
use crate::{Color, Material, ambient, lambert, phong};
use glam::Vec3;

/// Which terms of the local model to evaluate: the chapter's three models,
/// with the highlight in Phong's or Blinn's form.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
// ANCHOR: lighting_model
pub enum LightingModel {
    /// Ambient only, Eqs. (5.1)-(5.2): a flat silhouette (Fig. 5.1).
    Ambient,
    /// Ambient plus Lambert's diffuse term, Eq. (5.6) (Fig. 5.4).
    Lambert,
    /// Ambient, diffuse and Phong's highlight `(R·V)^n`, Eq. (5.7) with R from (5.10) (Fig. 5.9).
    Phong,
    /// Ambient, diffuse and Blinn's highlight `(N·H)^n` with unit H, Eq. (5.11).
    BlinnPhong,
}
// ANCHOR_END: lighting_model

/// The point being shaded: where it is and the two directions that matter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadingPoint {
    /// The surface point P, in world coordinates.
    pub position: Vec3,
    /// N: the unit surface normal, turned towards the viewer.
    pub normal: Vec3,
    /// V: the unit vector from P towards the viewer.
    pub to_viewer: Vec3,
}

/// The local model of Eqs. (5.12)-(5.13): ambient plus every light's diffuse and specular terms.
///
/// - `model`: which terms;
/// - `material`: Ka, Kd, Ks, n (`k_r`, `k_t`, `eta` are not used here);
/// - `color`: the surface colour C at this point (the material's `color`, or
///   a texture's);
/// - `ambient_light`: I_a;
/// - `lights`: the m lights with their I_i;
/// - `at`: P, N and V (unit vectors, pointing away from the surface).
///
/// Every light is visible; [`local_illumination_shadowed`] adds shadows.
///
/// ```
/// use lighting::local::{local_illumination, ShadingPoint};
/// use lighting::{Light, LightingModel, Material, Vec3};
/// let sun = Light::Directional { to_light: Vec3::Y, intensity: Vec3::ONE };
/// let at = ShadingPoint { position: Vec3::ZERO, normal: Vec3::Y, to_viewer: Vec3::Y };
/// let m = Material { k_a: 0.1, k_d: 0.8, ..Material::default() };
/// let i = local_illumination(LightingModel::Lambert, &m, Vec3::ONE, Vec3::ONE, &[sun], &at);
/// assert!((i.x - 0.9).abs() < 1e-6); // 0.1·1 + 0.8·1·cos 0
/// ```
pub fn local_illumination(
    model: LightingModel,
    material: &Material,
    color: Color,
    ambient_light: Color,
    lights: &[Light],
    at: &ShadingPoint,
) -> Color {
    local_illumination_shadowed(model, material, color, ambient_light, lights, at, |_| 1.0)
}

/// The shadowed local model of Eq. (5.15), with `f_i(P)` of Eq. (5.16): light `i`'s terms are weighted by `f_i(P)`.
///
/// Same arguments as [`local_illumination`], plus `visibility`, which gets
/// what P sees of each light (its direction and distance, for a shadow ray)
/// and returns `f_i(P)`: 1 if the light is visible, 0 if it is blocked, and
/// anything in between for a partly blocked one. The ambient term is never
/// shadowed. A light with `f_i = 0` is skipped without evaluating its terms.
///
/// ```
/// use lighting::local::{local_illumination_shadowed, ShadingPoint};
/// use lighting::{Light, LightingModel, Material, Vec3};
/// let sun = Light::Directional { to_light: Vec3::Y, intensity: Vec3::ONE };
/// let at = ShadingPoint { position: Vec3::ZERO, normal: Vec3::Y, to_viewer: Vec3::Y };
/// let m = Material::default();
/// let in_shadow = local_illumination_shadowed(LightingModel::Lambert, &m, Vec3::ONE, Vec3::ONE, &[sun], &at, |_| 0.0);
/// assert_eq!(in_shadow, Vec3::splat(m.k_a)); // only the ambient term is left
/// ```
// ANCHOR: local_illumination_shadowed
pub fn local_illumination_shadowed(
    model: LightingModel,
    material: &Material,
    color: Color,
    ambient_light: Color,
    lights: &[Light],
    at: &ShadingPoint,
    mut visibility: impl FnMut(&LightSample) -> f32,
) -> Color {
    let mut i = ambient::ambient(material.k_a * color, ambient_light);
    if model == LightingModel::Ambient {
        return i;
    }
    let k_d = material.k_d * color;
    // The highlight takes the light's colour, not the surface's (Material's doc).
    let k_s = Color::splat(material.k_s);
    for light in lights {
        let Some(sample) = light.sample(at.position) else {
            continue;
        };
        // A light behind the surface adds nothing (and needs no shadow ray).
        if at.normal.dot(sample.to_light) <= 0.0 {
            continue;
        }
        let f = visibility(&sample);
        if f <= 0.0 {
            continue;
        }
        let (n, l, v, i_l) = (at.normal, sample.to_light, at.to_viewer, sample.intensity);
        let mut direct = lambert::lambert(k_d, i_l, n, l);
        direct += match model {
            LightingModel::Phong => phong::phong_specular(k_s, material.shininess, i_l, n, l, v),
            LightingModel::BlinnPhong => {
                phong::blinn_phong_specular(k_s, material.shininess, i_l, n, l, v)
            }
            LightingModel::Ambient | LightingModel::Lambert => Color::ZERO,
        };
        i += f * direct;
    }
    i
}
// ANCHOR_END: local_illumination_shadowed
