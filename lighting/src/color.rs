//! Colours as linear RGB.
//!
//! Light adds up linearly, so every colour inside the workspace is *linear*
//! RGB: a [`Color`] of `(1, 1, 1)` carries twice the light of `(0.5, 0.5, 0.5)`.
//! Only when an image is written to a PNG for a screen are the values encoded
//! to sRGB ([`srgb_encode`]), which spends more of the 256 codes on the dark
//! values the eye tells apart best. Encoding earlier, or shading in sRGB
//! values, makes the sum of two lights wrong.

use glam::Vec3;

/// A linear RGB colour or light intensity; each channel is usually in `[0, 1]`
/// for reflectances and may be larger for intensities.
///
/// It is a plain [`Vec3`], so `a * b` multiplies channel by channel (a filter:
/// the light `b` reflected by a surface of colour `a`). That componentwise
/// product is *only* for colours: for the dot product of two directions always
/// write `a.dot(b)`.
pub type Color = Vec3;

/// Encodes a linear value in `[0, 1]` to sRGB (IEC 61966-2-1), also in `[0, 1]`.
///
/// `s = 12.92·c` for `c ≤ 0.0031308`, else `s = 1.055·c^(1/2.4) − 0.055`.
/// Values outside `[0, 1]` are clamped first, and NaN encodes to 0.
///
/// ```
/// use lighting::color::srgb_encode;
/// assert_eq!(srgb_encode(0.0), 0.0);
/// assert!((srgb_encode(1.0) - 1.0).abs() < 1e-6);
/// // Linear 18% grey is about half-way up the sRGB scale.
/// assert!((srgb_encode(0.18) - 0.4614).abs() < 1e-3);
/// ```
pub fn srgb_encode(linear: f32) -> f32 {
    let c = saturate(linear);
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// Decodes an sRGB value in `[0, 1]` back to linear; the inverse of [`srgb_encode`].
///
/// `c = s/12.92` for `s ≤ 0.04045`, else `c = ((s + 0.055)/1.055)^2.4`.
///
/// ```
/// use lighting::color::{srgb_decode, srgb_encode};
/// let c = 0.3;
/// assert!((srgb_decode(srgb_encode(c)) - c).abs() < 1e-6);
/// ```
pub fn srgb_decode(encoded: f32) -> f32 {
    let s = saturate(encoded);
    if s <= 0.040_45 {
        s / 12.92
    } else {
        ((s + 0.055) / 1.055).powf(2.4)
    }
}

/// Clamps `x` to `[0, 1]`, mapping NaN to 0 (where `f32::clamp` would keep the NaN).
///
/// A NaN from a degenerate computation then shows as a black pixel, not as
/// whatever the PNG encoder makes of it.
///
/// ```
/// use lighting::color::saturate;
/// assert_eq!(saturate(1.5), 1.0);
/// assert_eq!(saturate(-0.5), 0.0);
/// assert_eq!(saturate(f32::NAN), 0.0);
/// ```
pub fn saturate(x: f32) -> f32 {
    if x >= 0.0 { x.min(1.0) } else { 0.0 }
}
