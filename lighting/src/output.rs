//! Images out: a linear image, encoded to sRGB and written as PNG.
//!
//! Every crate of the workspace renders into a [`LinearImage`] (32-bit float
//! linear RGB, the `image` crate's `Rgb32FImage`) and writes it here. The
//! values are encoded to sRGB only at this last step ([`crate::color`]). For
//! comparisons with other renderers, [`write_png_linear16`] writes 16-bit
//! linear values instead.

use crate::color::{saturate, srgb_encode};
use std::fmt;
use std::path::{Path, PathBuf};

/// A linear RGB image with `f32` channels.
pub type LinearImage = image::Rgb32FImage;

/// An image could not be written; names the file.
#[derive(Debug)]
pub struct OutputError {
    /// The file that could not be written.
    pub path: PathBuf,
    /// Why.
    pub source: image::ImageError,
}

impl fmt::Display for OutputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "cannot write {}: {}", self.path.display(), self.source)
    }
}

impl std::error::Error for OutputError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.source)
    }
}

/// The folder `out/<section>` at the top of the workspace, created if it is missing.
///
/// Examples and the gallery write there whatever folder they are started
/// from. Panics only if the folder cannot be created (a read-only checkout),
/// with a message naming it.
pub fn out_dir(section: &str) -> PathBuf {
    // This crate sits at the top of the workspace: its parent is the workspace root.
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the lighting crate is a folder of the workspace");
    let dir = workspace.join("out").join(section);
    std::fs::create_dir_all(&dir)
        .unwrap_or_else(|e| panic!("cannot create {}: {e}", dir.display()));
    dir
}

/// Encodes a linear image to 8-bit sRGB: each channel clamped to `[0, 1]`, encoded, rounded.
///
/// ```
/// use lighting::output::{to_srgb8, LinearImage};
/// let img = LinearImage::from_pixel(1, 1, image::Rgb([0.0, 0.18, 1.0]));
/// assert_eq!(to_srgb8(&img).get_pixel(0, 0).0, [0, 118, 255]);
/// ```
pub fn to_srgb8(image: &LinearImage) -> image::RgbImage {
    image::RgbImage::from_fn(image.width(), image.height(), |x, y| {
        let p = image.get_pixel(x, y).0;
        image::Rgb(p.map(|c| (srgb_encode(c) * 255.0).round() as u8))
    })
}

/// Writes `image` as an 8-bit sRGB PNG, the format for looking at.
pub fn write_png(image: &LinearImage, path: &Path) -> Result<(), OutputError> {
    to_srgb8(image).save(path).map_err(|source| OutputError {
        path: path.to_owned(),
        source,
    })
}

/// Writes `image` as a 16-bit PNG of linear values (no gamma), clamped to `[0, 1]`.
///
/// This is the format of the POV-Ray reference images: compare linear values
/// with linear values. The file carries a `gAMA` chunk of 1.0, so a viewer
/// that honours it shows the values as linear light rather than as sRGB.
pub fn write_png_linear16(image: &LinearImage, path: &Path) -> Result<(), OutputError> {
    let error = |source: image::ImageError| OutputError {
        path: path.to_owned(),
        source,
    };
    let file = std::fs::File::create(path).map_err(|e| error(image::ImageError::IoError(e)))?;
    let mut encoder =
        png::Encoder::new(std::io::BufWriter::new(file), image.width(), image.height());
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Sixteen);
    encoder.set_source_gamma(png::ScaledFloat::new(1.0));
    // PNG stores 16-bit samples big-endian.
    let data: Vec<u8> = image
        .as_raw()
        .iter()
        .flat_map(|&c| ((saturate(c) * 65535.0).round() as u16).to_be_bytes())
        .collect();
    let encode = |e: png::EncodingError| {
        error(image::ImageError::IoError(std::io::Error::other(
            e.to_string(),
        )))
    };
    let mut writer = encoder.write_header().map_err(encode)?;
    writer.write_image_data(&data).map_err(encode)?;
    writer.finish().map_err(encode)
}

/// Places images side by side in a grid of `columns`, `gap` pixels apart on a `background`.
///
/// Used by figures that compare variants (the terms of one model, several
/// exponents). Cells are as large as the largest image.
///
/// ```
/// use lighting::output::{grid, LinearImage};
/// let a = LinearImage::new(4, 4);
/// let g = grid(&[a.clone(), a.clone(), a], 2, 1, [1.0; 3]);
/// assert_eq!((g.width(), g.height()), (9, 9));
/// ```
pub fn grid(images: &[LinearImage], columns: usize, gap: u32, background: [f32; 3]) -> LinearImage {
    let columns = columns.max(1);
    let rows = images.len().div_ceil(columns);
    let cell_w = images.iter().map(|i| i.width()).max().unwrap_or(0);
    let cell_h = images.iter().map(|i| i.height()).max().unwrap_or(0);
    let width = columns as u32 * cell_w + (columns as u32).saturating_sub(1) * gap;
    let height = rows as u32 * cell_h + (rows as u32).saturating_sub(1) * gap;
    let mut out = LinearImage::from_pixel(width, height, image::Rgb(background));
    for (k, img) in images.iter().enumerate() {
        let x0 = (k % columns) as u32 * (cell_w + gap);
        let y0 = (k / columns) as u32 * (cell_h + gap);
        for (x, y, p) in img.enumerate_pixels() {
            out.put_pixel(x0 + x, y0 + y, *p);
        }
    }
    out
}
