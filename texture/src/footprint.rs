//! A pixel's footprint in the texture: where the pixel centre lands in (s, t),
//! and how (s, t) changes from one pixel to the next (5.4.3).
//!
//! To first order a pixel maps to a *parallelogram* in texture space: its
//! centre at `(s, t)`, its sides the derivatives `d(s,t)/dpx` (one pixel to
//! the right) and `d(s,t)/dpy` (one pixel down). Every prefilter of the
//! section reads the footprint differently:
//!
//! - a mipmap turns it into one number, the *level of detail* λ
//!   ([`Footprint::lambda`], two rules in [`LevelRule`]);
//! - the summed-area table averages over its axis-aligned bounding rectangle
//!   ([`Footprint::bounding_half_extent`]);
//! - EWA weights the texels under the ellipse its two sides span
//!   ([`crate::ewa`]).
//!
//! Derivatives are in texture coordinates (a whole texture is 1 wide) per
//! pixel; [`Footprint::in_texels`] converts them to texels of a level.

use glam::Vec2;

/// The footprint of one pixel (or one sample) in texture space.
///
/// ```
/// use texture::footprint::{Footprint, LevelRule};
/// use glam::Vec2;
/// // Each pixel step moves 4 texels of a 256-texel texture along s: λ = log2 4 = 2.
/// let fp = Footprint { st: Vec2::splat(0.5), dst_dx: Vec2::new(4.0 / 256.0, 0.0), dst_dy: Vec2::new(0.0, 1.0 / 256.0) };
/// assert_eq!(fp.lambda(LevelRule::OpenGl, 256, 256), 2.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Footprint {
    /// The texture coordinates `(s, t)` of the pixel (or sample) centre.
    pub st: Vec2,
    /// `d(s, t)/dpx`: how (s, t) changes one pixel to the right.
    pub dst_dx: Vec2,
    /// `d(s, t)/dpy`: how (s, t) changes one pixel down.
    pub dst_dy: Vec2,
}

/// How a mipmap's level of detail λ is computed from a footprint.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LevelRule {
    /// OpenGL's rule (the GL 4.6 specification, Eq. 8.4, without the optional
    /// approximations): `λ = log2 ρ`, `ρ = max(|d(a,b)/dpx|, |d(a,b)/dpy|)`, the
    /// longer side of the footprint, measured in texels `(a, b) = (s·w, t·h)`
    /// of level 0. A pixel whose longer side covers one texel reads level 0.
    #[default]
    #[doc(alias = "GL")]
    OpenGl,
    /// pbrt's rule (pbrt-v3 and v4, `MIPMap::Lookup`): the filter *width* is
    /// twice the largest *component* of the two derivatives,
    /// `width = 2·max(|ds/dx|, |dt/dx|, |ds/dy|, |dt/dy|)`, and
    /// `λ = (levels − 1) + log2 width`; for a square `n × n` texture that is
    /// `1 + log2(max component in texels)`, about one level blurrier than
    /// OpenGL's (pbrt treats the derivative as a half-width).
    Pbrt,
}

impl LevelRule {
    /// The rule's name in the chart's CSV: `"gl"` or `"pbrt"`.
    pub fn name(self) -> &'static str {
        match self {
            LevelRule::OpenGl => "gl",
            LevelRule::Pbrt => "pbrt",
        }
    }
}

impl Footprint {
    /// The footprint with both derivatives multiplied by `factor` (e.g. 1/3 for
    /// one sample of a 3 × 3 supersampled pixel).
    pub fn scaled(self, factor: f32) -> Footprint {
        Footprint {
            dst_dx: self.dst_dx * factor,
            dst_dy: self.dst_dy * factor,
            ..self
        }
    }

    /// The two derivatives in texels of a `width × height` level: `(d(a,b)/dpx, d(a,b)/dpy)`.
    pub fn in_texels(&self, width: u32, height: u32) -> (Vec2, Vec2) {
        let size = Vec2::new(width as f32, height as f32);
        (self.dst_dx * size, self.dst_dy * size)
    }

    /// The level of detail λ for a `width × height` level 0 by `rule` (see
    /// [`LevelRule`]); `−∞` for a footprint of no size, negative where a texel
    /// covers more than a pixel (magnification).
    ///
    /// ```
    /// use texture::footprint::{Footprint, LevelRule};
    /// use glam::Vec2;
    /// let fp = Footprint { st: Vec2::ZERO, dst_dx: Vec2::new(3.0, 4.0) / 512.0, dst_dy: Vec2::ZERO };
    /// assert!((fp.lambda(LevelRule::OpenGl, 512, 512) - 5f32.log2()).abs() < 1e-6); // |(3, 4)| = 5
    /// assert!((fp.lambda(LevelRule::Pbrt, 512, 512) - 8f32.log2()).abs() < 1e-6); // 2·max(3, 4) = 8
    /// ```
    #[doc(alias = "level of detail")]
    #[doc(alias = "LOD")]
    // ANCHOR: lambda
    pub fn lambda(&self, rule: LevelRule, width: u32, height: u32) -> f32 {
        match rule {
            LevelRule::OpenGl => {
                let (dx, dy) = self.in_texels(width, height);
                dx.length().max(dy.length()).log2()
            }
            LevelRule::Pbrt => {
                let d = self.dst_dx.abs().max(self.dst_dy.abs()).max_element();
                let levels = width.max(height).ilog2() as f32 + 1.0;
                let width = 2.0 * d;
                levels - 1.0 + width.max(1e-8).log2()
            }
        }
    }
    // ANCHOR_END: lambda

    /// Half the sides of the axis-aligned rectangle around the footprint
    /// parallelogram `st ± ½·dst_dx ± ½·dst_dy`:
    /// `(½(|ds/dx| + |ds/dy|), ½(|dt/dx| + |dt/dy|))`, in texture coordinates.
    ///
    /// ```
    /// use texture::footprint::Footprint;
    /// use glam::Vec2;
    /// let fp = Footprint { st: Vec2::ZERO, dst_dx: Vec2::new(1.0, 1.0), dst_dy: Vec2::new(-1.0, 1.0) };
    /// assert_eq!(fp.bounding_half_extent(), Vec2::new(1.0, 1.0)); // a diamond in a 2 × 2 square
    /// ```
    pub fn bounding_half_extent(&self) -> Vec2 {
        0.5 * (self.dst_dx.abs() + self.dst_dy.abs())
    }

    /// The ratio of the footprint parallelogram's longer side to its shorter
    /// (∞ for a footprint of no width), in texels of a `width × height` level.
    pub fn anisotropy(&self, width: u32, height: u32) -> f32 {
        let (dx, dy) = self.in_texels(width, height);
        let (a, b) = (dx.length(), dy.length());
        a.max(b) / a.min(b)
    }
}
