//! Fig. 5.14: the teapot Gouraud shaded, intensities interpolated from the vertices (section 5.2).
//!
//! Extends `fig5_12_flat`: the same teapot, camera, light and material (its
//! [`TeapotFigure`]), now with
//! [`ShadingMode::Gouraud`]. The lighting model is evaluated at each vertex
//! with the surface's normal there, and the intensities are interpolated
//! down the edges and along each scan line (Fig. 5.13b).
//!
//! What to look for: the facets are gone, the body looks round, and the
//! intensity is continuous across edges; but its slope is not, so faint
//! creases remain along the edges. The silhouette is still a polygon. The
//! highlight is where it goes wrong: it is only as bright as the vertices
//! that happen to lie in it, and spread over their triangles, so it is
//! blotchy, star- or diamond-shaped along the mesh lines, and a highlight
//! that falls between vertices (on the spout, the lid) is dimmed or lost.
//! Compare Fig. 5.16 (`fig5_16_phong`).
//!
//! `cargo run --release -p shading --example fig5_14_gouraud` writes
//! `out/shading/fig5_14_gouraud.png`.

use super::fig5_12_flat::{N, TeapotFigure, write_teapot};
use crate::ShadingMode;
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "shading",
    name: "fig5_14_gouraud",
    label: "Fig. 5.14",
    caption: "The teapot of Fig. 5.12 Gouraud shaded: lighting at the vertices, \
    intensities interpolated along edges and scan lines. The facets are gone, but the \
    highlight is blotchy and follows the mesh lines, and faint creases remain at the edges.",
    render,
};

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let teapot = TeapotFigure::new(N);
    let path = write_teapot(&teapot, ShadingMode::Gouraud, out_dir, FIGURE.name)?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
