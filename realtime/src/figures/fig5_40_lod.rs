//! Fig. 5.40 with our own model: four levels of detail of the bunny, (a) side by side at one
//! size, where the differences are plain, and (b) each at the distance where the selector
//! first picks it, where they are hard to see.
//!
//! The levels are the standard chain's first four (full, 1/2, 1/4, 1/8 of the triangles, by
//! quadric collapse with optimal placement), as the chapter's football has 4348, 2425, 1326
//! and 705 triangles. In (b) level `i` stands at the distance where its Hausdorff error
//! projects to 1 pixel (so the selector switches to it there); the figure checks that the
//! selector picks that level there, and measures each panel's difference to the full model
//! drawn at the same distance.
//!
//! `cargo run --release -p realtime --example fig5_40_lod` writes
//! `out/realtime/fig5_40_lod.png` (top row (a), bottom row (b)).

use super::{image_difference, model_camera, render_image, side_by_side};
use crate::lod::{LodChain, PIXEL_BUDGET, pixels_per_unit};
use crate::pipeline::{LodMode, Settings};
use crate::scene::{Scene, normalised};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "fig5_40_lod",
    label: "Fig. 5.40",
    caption: "Four levels of detail of the bunny (full, 1/2, 1/4, 1/8 of its triangles). Top: \
    side by side at one size, where the coarse silhouettes are plain. Bottom: each at the \
    distance where its error projects to one pixel, which is where the selector switches to \
    it: the differences are hard to see.",
    render,
};

/// Panel size in pixels.
const PANEL: u32 = 300;

/// Writes the PNG into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let bunny = super::load_mesh("bunny")?;
    let chain = LodChain::build(
        &normalised(&bunny.mesh),
        &crate::lod::CHAIN_RATIOS[..4],
        &crate::collapse::QuadricCollapse::PLACED,
    );
    let scene = Scene::single("bunny", chain.clone());
    let settings = |level| Settings {
        lod: LodMode::Level(level),
        ..Settings::default()
    };
    let vfov = model_camera(1.0, 1.0).vfov;
    // (a) One size: the unit bunny at a distance where it fills the panel.
    let near = 2.2;
    let top: Vec<image::RgbImage> = (0..4)
        .map(|l| render_image(&scene, &model_camera(near, 1.0), &settings(l), PANEL, PANEL).0)
        .collect();
    // (b) Level i at the distance where its error projects to the budget.
    let switch_distance = |l: usize| {
        let error = chain.levels[l].error;
        // ε·ppu(d − r) = budget  ⇔  d − r = ε·H / (2·tan(θ/2)·budget).
        error * pixels_per_unit(1.0, vfov, PANEL) / PIXEL_BUDGET + chain.radius
    };
    let mut distances: Vec<f32> = (1..4).map(switch_distance).collect();
    distances.insert(0, 0.75 * distances[0]); // full detail: nearer than level 1's switch
    let mut bottom = Vec::new();
    let mut differences = Vec::new();
    for (l, &d) in distances.iter().enumerate() {
        let camera = model_camera(d, 1.0);
        // The selector's choice at that distance (1.001: just past the switch).
        let centre_distance = camera.look_from.distance(chain.centre) * 1.001;
        let ppu = pixels_per_unit(centre_distance - chain.radius, vfov, PANEL);
        let picked = chain.select(ppu, PIXEL_BUDGET);
        if picked != l {
            return Err(
                format!("at distance {d:.2} the selector picks level {picked}, not {l}").into(),
            );
        }
        let (image, _) = render_image(&scene, &camera, &settings(l), PANEL, PANEL);
        let (full, _) = render_image(&scene, &camera, &settings(0), PANEL, PANEL);
        differences.push(image_difference(&image, &full));
        bottom.push(image);
    }
    let all: Vec<image::RgbImage> = top.into_iter().chain(bottom).collect();
    let path = super::write_png(out_dir, "fig5_40_lod.png", &side_by_side(&all, 4, 6))?;
    let counts: Vec<String> = chain
        .levels
        .iter()
        .map(|l| l.mesh.triangle_count().to_string())
        .collect();
    let errors: Vec<String> = chain
        .levels
        .iter()
        .map(|l| format!("{:.4}", l.error))
        .collect();
    let rmse: Vec<String> = differences
        .iter()
        .map(|(r, f)| format!("{:.4} ({:.2}% of pixels)", r, 100.0 * f))
        .collect();
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Triangles per level: {}; Hausdorff errors {} (of the bounding-box diagonal 1); \
             distances in (b) {}; RMS difference of each (b) panel to the full model at the \
             same distance (pixels more than 8/255 off): {}.",
            counts.join(", "),
            errors.join(", "),
            distances
                .iter()
                .map(|d| format!("{d:.2}"))
                .collect::<Vec<_>>()
                .join(", "),
            rmse.join(", ")
        ),
    })
}
