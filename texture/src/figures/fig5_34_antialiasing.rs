//! Fig. 5.34 (section 5.4.3): the receding checkerboard without and with
//! antialiasing, 512 × 324 per panel, texture 512 × 512.
//!
//! Extends `fig5_30_texture_aliasing` (the same plane and camera, a taller
//! image whose bottom row looks 52° down). Four panels, left to right and
//! top to bottom:
//!
//! 1. **none:** point sampling at the pixel centre: moiré and noise towards
//!    the horizon;
//! 2. **mipmap:** trilinear filtering, λ by OpenGL's rule: the moiré is gone,
//!    but the far checks blur to grey early, because the mipmap's level
//!    follows the footprint's longer side (the depth direction) and blurs
//!    across too;
//! 3. **9x supersampling:** 3 × 3 point samples per pixel: the near and
//!    middle checks have clean edges, the far rows still alias (finer moiré);
//! 4. **9x + mipmap:** 3 × 3 samples with a trilinear lookup each (derivatives
//!    scaled by 1/3): each sample's footprint is a third as long, so the
//!    mipmap blurs less, and the nine samples average the rest. The best of
//!    the four, measured: the figure computes each panel's RMSE against the
//!    box-filtered truth of its own image (for the caption) and fails if the
//!    fourth is not the lowest. On the benchmark (512 × 256) one run gave
//!    0.036 against 0.197 (none), 0.077 (mipmap) and 0.071 (9x);
//!    `chart_texture_filtering` prints them and a test checks the order.
//!
//! `cargo run --release -p texture --example fig5_34_antialiasing` writes
//! `out/texture/fig5_34_antialiasing.png`.

use super::fig5_30_texture_aliasing::truth;
use crate::checkerboard::{Checkerboard, Method, checker_texture};
use crate::footprint::LevelRule;
use crate::sampler::FilteredTexture;
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{grid, write_png};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "texture",
    name: "fig5_34_antialiasing",
    label: "Fig. 5.34",
    caption: "The receding checkerboard, 512 x 324 per panel. Top left: no \
    antialiasing (point sampling). Top right: mipmap (trilinear). Bottom left: 9x \
    supersampling. Bottom right: 9x supersampling with a mipmap lookup per sample, the best \
    of the four (the RMSE of each against the box-filtered truth is measured).",
    render,
};

/// The four panels, in reading order, with their names.
const PANELS: [(&str, Method); 4] = [
    ("none", Method::Point),
    ("mipmap", Method::Trilinear(LevelRule::OpenGl)),
    ("9x", Method::Supersample { k: 3 }),
    ("9x + mipmap", Method::Supersample3Trilinear),
];

/// Writes the figure into `out_dir` and returns its path.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let scene = Checkerboard {
        width: 512,
        height: 324,
    };
    let texture = FilteredTexture::new(&checker_texture(512));
    let truth = truth(&scene);
    let mut panels = Vec::new();
    let mut errors = Vec::new();
    for (name, method) in PANELS {
        let frame = scene.render(method, &texture, 0);
        errors.push((name, scene.metrics(&frame, &truth).rmse));
        panels.push(frame.to_image());
    }
    // The caption's claim, checked: the last panel is the closest to the truth.
    let best = errors[3].1;
    if errors[..3].iter().any(|&(_, e)| e <= best) {
        return Err(format!("9x + mipmap is not the closest to the truth: {errors:?}").into());
    }
    let path = out_dir.join(format!("{}.png", FIGURE.name));
    write_png(&grid(&panels, 2, 6, [1.0; 3]), &path)?;
    let listed: Vec<String> = errors.iter().map(|(n, e)| format!("{n} {e:.3}")).collect();
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Measured: the RMSE of each panel against the box-filtered truth: {}.",
            listed.join(", ")
        ),
    })
}
// ANCHOR_END: render
