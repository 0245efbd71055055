//! A 2D texture: a grid of texels addressed by (s, t), with a wrap mode.
//!
//! **The (s, t) convention** (the same as OpenGL's, and as OBJ's (u, v)):
//! `(0, 0)` is the *bottom-left* corner of the image and `(1, 1)` its top-right
//! corner; s runs to the right along a row, t runs *up*, against the image's
//! row order (an image file's first row is the top, t near 1). Texel `(a, b)`
//! (column a from the left, row b from the *bottom*) covers
//! `[a/w, (a+1)/w] × [b/h, (b+1)/h]` and has its centre at
//! `((a + ½)/w, (b + ½)/h)`. A test (`tests/convention.rs`) pins all this.

use lighting::Color;
use std::path::Path;

/// What happens to (s, t) outside `[0, 1]`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum WrapMode {
    /// The texture repeats: only the fractional part of s and t counts (OpenGL's `GL_REPEAT`).
    #[default]
    Repeat,
    /// Coordinates are clamped to the edge texels (OpenGL's `GL_CLAMP_TO_EDGE`).
    Clamp,
}

/// A `width × height` grid of linear RGB texels, row 0 at the bottom (t = 0).
#[derive(Clone, Debug, PartialEq)]
pub struct Texture {
    width: u32,
    height: u32,
    /// Texels row by row from the bottom: texel (a, b) is `texels[b·width + a]`.
    texels: Vec<Color>,
    /// How (s, t) outside `[0, 1]` is brought back.
    pub wrap: WrapMode,
}

impl Texture {
    /// A texture whose texel `(a, b)` (column a, row b from the bottom) is `f(a, b)`.
    ///
    /// # Panics
    /// If `width` or `height` is 0.
    ///
    /// ```
    /// use texture::texture::Texture;
    /// use glam::Vec3;
    /// let t = Texture::from_fn(2, 2, |a, b| Vec3::new(a as f32, b as f32, 0.0));
    /// assert_eq!(t.texel(1, 0), Vec3::new(1.0, 0.0, 0.0));
    /// ```
    pub fn from_fn(width: u32, height: u32, f: impl Fn(u32, u32) -> Color) -> Texture {
        assert!(width > 0 && height > 0, "a texture has at least one texel");
        let texels = (0..height)
            .flat_map(|b| (0..width).map(move |a| (a, b)))
            .map(|(a, b)| f(a, b))
            .collect();
        Texture {
            width,
            height,
            texels,
            wrap: WrapMode::Repeat,
        }
    }

    /// A texture from an image: its top row becomes t ≈ 1; integer (8- or 16-bit) images are
    /// taken as sRGB and decoded to linear, float images as linear already.
    pub fn from_image(image: &image::DynamicImage) -> Texture {
        let rgb = image.to_rgb32f(); // 8-bit images are decoded as sRGB codes / 255
        let (w, h) = (rgb.width(), rgb.height());
        let linear = matches!(
            image,
            image::DynamicImage::ImageRgb32F(_) | image::DynamicImage::ImageRgba32F(_)
        );
        Texture::from_fn(w, h, |a, b| {
            let p = rgb.get_pixel(a, h - 1 - b).0;
            let c = Color::from_array(p);
            if linear {
                c
            } else {
                c.map(lighting::color::srgb_decode)
            }
        })
    }

    /// Loads a texture from an image file; the error names the file.
    pub fn load(path: impl AsRef<Path>) -> Result<Texture, String> {
        let path = path.as_ref();
        let image = image::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(Texture::from_image(&image))
    }

    /// Width in texels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in texels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// All texels, row by row from the bottom.
    pub fn texels(&self) -> &[Color] {
        &self.texels
    }

    /// Texel `(a, b)` with the wrap mode applied to any integer column and row.
    ///
    /// ```
    /// use texture::texture::{Texture, WrapMode};
    /// use glam::Vec3;
    /// let mut t = Texture::from_fn(4, 1, |a, _| Vec3::splat(a as f32));
    /// assert_eq!(t.texel(-1, 0).x, 3.0); // repeat: column -1 is column 3
    /// t.wrap = WrapMode::Clamp;
    /// assert_eq!(t.texel(-1, 0).x, 0.0); // clamp: the edge texel
    /// ```
    pub fn texel(&self, a: i64, b: i64) -> Color {
        let (w, h) = (self.width as i64, self.height as i64);
        let (a, b) = match self.wrap {
            WrapMode::Repeat => (a.rem_euclid(w), b.rem_euclid(h)),
            WrapMode::Clamp => (a.clamp(0, w - 1), b.clamp(0, h - 1)),
        };
        self.texels[(b * w + a) as usize]
    }

    /// Point sampling: the texel whose cell contains `(s, t)` (nearest texel centre).
    ///
    /// ```
    /// use texture::texture::Texture;
    /// use glam::Vec3;
    /// let t = Texture::from_fn(2, 2, |a, b| Vec3::new(a as f32, b as f32, 0.0));
    /// assert_eq!(t.nearest(0.9, 0.1), Vec3::new(1.0, 0.0, 0.0)); // right column, bottom row
    /// ```
    pub fn nearest(&self, s: f32, t: f32) -> Color {
        let a = (s * self.width as f32).floor() as i64;
        let b = (t * self.height as f32).floor() as i64;
        self.texel(a, b)
    }
}
