//! Light sources: points and directions.
//!
//! The chapter's lights are points (a bulb at a position) and directional
//! lights (the sun: so far away that every surface point sees it in the same
//! direction). Each has an RGB intensity `I_i`. Like the chapter, and like
//! POV-Ray's default, the intensity does not fall off with distance. The
//! ambient light `I_a` is not a source with a position; it is passed to the
//! lighting functions on its own (see [`crate::ambient`]).

use crate::Color;
use glam::Vec3;

/// A light source of the local model (Eqs. 5.12-5.13).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Light {
    /// A point light: light leaves `position` in every direction.
    Point {
        /// Where the light is, in world coordinates.
        position: Vec3,
        /// Its intensity `I_i`, linear RGB.
        intensity: Color,
    },
    /// A directional light, infinitely far away.
    Directional {
        /// Unit vector pointing from any surface point *towards* the light.
        to_light: Vec3,
        /// Its intensity `I_i`, linear RGB.
        intensity: Color,
    },
}

/// What a surface point sees of one light: the chapter's `L_i` and `I_i`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightSample {
    /// Unit vector from the surface point towards the light (`L_i`).
    pub to_light: Vec3,
    /// Distance to the light (`f32::INFINITY` for a directional light): a
    /// shadow ray looks for occluders closer than this.
    pub distance: f32,
    /// The light's intensity `I_i` arriving at the point.
    pub intensity: Color,
}

impl Light {
    /// The direction, distance and intensity of this light seen from `point`.
    ///
    /// Returns `None` only for a point light sitting exactly on `point`, where
    /// no direction `L` exists.
    ///
    /// ```
    /// use lighting::{Light, Vec3};
    /// let bulb = Light::Point { position: Vec3::new(0.0, 2.0, 0.0), intensity: Vec3::ONE };
    /// let s = bulb.sample(Vec3::ZERO).unwrap();
    /// assert_eq!(s.to_light, Vec3::Y);
    /// assert_eq!(s.distance, 2.0);
    /// ```
    pub fn sample(&self, point: Vec3) -> Option<LightSample> {
        match *self {
            Light::Point {
                position,
                intensity,
            } => {
                let d = position - point;
                let distance = d.length();
                (distance > 0.0).then(|| LightSample {
                    to_light: d / distance,
                    distance,
                    intensity,
                })
            }
            Light::Directional {
                to_light,
                intensity,
            } => {
                debug_assert!(to_light.is_normalized(), "to_light must be unit length");
                Some(LightSample {
                    to_light,
                    distance: f32::INFINITY,
                    intensity,
                })
            }
        }
    }
}
