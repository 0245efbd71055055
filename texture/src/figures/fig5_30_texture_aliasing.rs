//! Figs. 5.29-5.30 (section 5.4.3): the aliasing of a point-sampled texture.
//!
//! The receding checkerboard of the benchmark ([`crate::checkerboard`]):
//! a 512 × 512 checker texture (8 × 8 checks) on a plane that recedes to
//! the horizon at the top edge of a 512 × 256 image.
//!
//! - **Top:** point sampling, the nearest texel at each pixel centre. Near
//!   the bottom a check covers many pixels and the image is right; towards
//!   the horizon a pixel covers many checks, and the one texel each pixel
//!   picks is as good as random: the checks break into moiré (curved bands
//!   of false, larger checks) and then noise. That is aliasing: detail
//!   finer than the pixels masquerading as coarser detail.
//! - **Bottom:** what the pixels should show, each pixel's exact box-filtered
//!   average of the checkerboard (exact along x, 256 stratified samples along
//!   y here, 1024 in the far rows): the checks shrink and fade to a uniform
//!   grey at the horizon, where a pixel averages many of them.
//!
//! `cargo run --release -p texture --example fig5_30_texture_aliasing` writes
//! `out/texture/fig5_30_texture_aliasing.png`.

use crate::checkerboard::{Checkerboard, Frame, Method, TruthSamples, checker_texture};
use crate::sampler::FilteredTexture;
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{grid, write_png};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "texture",
    name: "fig5_30_texture_aliasing",
    label: "Fig. 5.30",
    caption: "Figs. 5.29-5.30: a checkerboard receding to the horizon, 512 x 256, texture 512^2. \
    Top: point sampling (one texel per pixel centre): moire and noise where a pixel covers \
    many checks. Bottom: the exact box-filtered pixel averages, fading to grey at the horizon.",
    render,
};

/// Samples of the truth along y: fewer than the benchmark's, invisible in an 8-bit image.
pub const SAMPLES: TruthSamples = TruthSamples {
    per_pixel: 256,
    far_rows: 32,
    far_per_pixel: 1024,
};

/// What the pixels of `scene` should show: each pixel's box-filtered average
/// of the checkerboard, with [`SAMPLES`] along y (seed 1).
pub fn truth(scene: &Checkerboard) -> Vec<f64> {
    scene.ground_truth(SAMPLES, 1)
}

/// `values` (row by row from the top) as a grey image of `scene`'s size.
pub fn grey_image(scene: &Checkerboard, values: &[f64]) -> lighting::output::LinearImage {
    Frame {
        width: scene.width,
        height: scene.height,
        values: values.iter().map(|&v| v as f32).collect(),
        texel_reads: 0,
    }
    .to_image()
}

/// Writes the figure into `out_dir` and returns its path.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let scene = Checkerboard::BENCHMARK;
    let texture = FilteredTexture::new(&checker_texture(512));
    let point = scene.render(Method::Point, &texture, 0).to_image();
    let truth = grey_image(&scene, &truth(&scene));
    let path = out_dir.join(format!("{}.png", FIGURE.name));
    write_png(&grid(&[point, truth], 1, 6, [1.0; 3]), &path)?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
