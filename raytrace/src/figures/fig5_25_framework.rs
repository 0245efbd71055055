//! Fig. 5.25: the chapter's ray tracing framework scene: spheres, shadows and simple anti-aliasing (section 5.3).
//!
//! The scene file `raytrace/assets/spheres.json` exactly as written (a copy
//! of `shared/scenes/spheres.json`, the scene that POV-Ray renders for
//! `tests/povray_reference.rs`): a checkered floor, a red plastic sphere
//! (left), a mirror sphere (back) and a glass sphere (front right), two
//! point lights with hard shadows, MAXDEPTH 8, 640 × 480. The file asks for
//! one ray per pixel; this figure renders it with the framework's simple
//! anti-aliasing, 3 × 3 regular supersampling (the files' `ss3`), as the
//! `render` command's `--supersampling ss3` does.
//!
//! What to look for: everything the framework's parts add up to - local
//! Blinn-Phong colour, shadow rays, mirror reflection (the red sphere and the
//! floor in the mirror), refraction (the checker upside down in the glass),
//! and smooth edges, except at the horizon, where 3 × 3 rays per pixel are
//! still too few for the checker cells that shrink below a pixel (compare
//! `fig5_22_supersampling` and `chart_antialiasing`).
//!
//! `cargo run --release -p raytrace --example fig5_25_framework`
//! writes `out/raytrace/fig5_25_framework.png`.

use super::{load_scene, render_to_png};
use crate::sampling::Sampler;
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "fig5_25_framework",
    label: "Fig. 5.25",
    caption: "The chapter's framework scene (spheres.json, 640 x 480) with 3 x 3 \
    supersampling: a plastic, a mirror and a glass sphere on a checkered floor, two point \
    lights with hard shadows, reflection and refraction to depth 8, smooth edges except for \
    the checker at the horizon.",
    render,
};

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut scene = load_scene("spheres.json")?;
    scene.sampler = Sampler::SS3;
    let path = render_to_png(&scene, out_dir, FIGURE.name)?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
