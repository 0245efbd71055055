//! Fig. 5.16: the teapot Phong shaded, normals interpolated and lit per pixel (section 5.2).
//!
//! Extends `fig5_14_gouraud`: the same teapot, camera, light and material
//! (`fig5_12_flat`'s [`TeapotFigure`]), now with
//! [`ShadingMode::Phong`]. The vertex normals and positions are interpolated
//! across each triangle (perspective-correctly), the normal is renormalised
//! at every pixel, and the lighting model is evaluated there.
//!
//! What to look for: the highlight is a round, sharp spot with its full
//! brightness wherever the surface's normal passes the mirror direction,
//! also inside a triangle, and the creases along the edges are gone. Only
//! the silhouette still shows the coarse mesh: shading cannot change the
//! outline. A second image, `fig5_16_phong_reference.png`, is the same
//! scene with the teapot tessellated at [`FINE`] × [`FINE`] quads per patch:
//! away from the silhouette the coarse Phong-shaded teapot looks almost the
//! same.
//!
//! `cargo run --release -p shading --example fig5_16_phong` writes
//! `out/shading/fig5_16_phong.png` and `out/shading/fig5_16_phong_reference.png`.

use super::fig5_12_flat::{N, TeapotFigure, write_teapot};
use crate::ShadingMode;
use crate::teapot::teapot;
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "shading",
    name: "fig5_16_phong",
    label: "Fig. 5.16",
    caption: "The teapot of Fig. 5.12 Phong shaded: normals interpolated and \
    renormalised, lighting at every pixel. The highlight is a sharp round spot and the edges \
    vanish; only the silhouette shows the facets. With it, the same scene finely tessellated \
    as a reference.",
    render,
};

/// Quads per patch side of the reference teapot (16,384 triangles).
pub const FINE: u32 = 16;

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let coarse = TeapotFigure::new(N);
    let path = write_teapot(&coarse, ShadingMode::Phong, out_dir, FIGURE.name)?;
    // The same camera (framing the coarse mesh) on the fine mesh, so the two compare pixel for pixel.
    let fine = TeapotFigure {
        mesh: teapot(FINE),
        ..coarse
    };
    let reference = write_teapot(
        &fine,
        ShadingMode::Phong,
        out_dir,
        "fig5_16_phong_reference",
    )?;
    Ok(FigureOutput::files(vec![path, reference]))
}
// ANCHOR_END: render
