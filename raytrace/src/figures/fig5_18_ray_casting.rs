//! Fig. 5.18: ray casting only, to compare with Whitted's ray tracing (sections 5.3.1-5.3.2).
//!
//! Extends `fig5_17_glass_and_mirror`: the same scene file, with MAXDEPTH
//! set to 1, so that only the primary ray of each pixel is traced. It still
//! sends a **shadow ray** to each light from the point it hits (shadows are
//! part of the local colour, Eqs. 5.15-5.16), but no reflected and no
//! transmitted ray. What to look for, against Fig. 5.17:
//!
//! - the mirror sphere is its dull local colour (Kd = 0.08) and its two
//!   highlights: nothing is reflected in it;
//! - the glass sphere is nearly black (Kd = 0.05) with highlights: nothing is
//!   seen through it, and it still casts a full shadow;
//! - the floor, whose material has neither ks nor kt, is the same in both.
//!
//! `cargo run --release -p raytrace --example fig5_18_ray_casting`
//! writes `out/raytrace/fig5_18_ray_casting.png`.

use super::{load_scene, render_to_png};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "fig5_18_ray_casting",
    label: "Fig. 5.18",
    caption: "Ray casting only: the scene of Fig. 5.17 with MAXDEPTH 1 - one \
    primary ray per sample and its shadow rays, no reflected or transmitted rays. The mirror \
    and the glass show only their dull local colour and highlights, and still cast shadows; \
    the floor is unchanged.",
    render,
};

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut scene = load_scene("glass_and_mirror.json")?;
    // MAXDEPTH 1: the primary ray is level 1, so no reflected or transmitted ray is traced.
    scene.tracer.settings.max_depth = 1;
    let path = render_to_png(&scene, out_dir, FIGURE.name)?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
