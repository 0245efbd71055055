//! Fig. 5.22: one ray per pixel, 3 × 3 supersampling and adaptive supersampling, side by side (section 5.3.4).
//!
//! Extends `fig5_25_framework`'s scene (`raytrace/assets/spheres.json`,
//! the chapter's framework scene), rendered small (240 × 180) so that every
//! pixel's worth of aliasing is visible. Top row, left to right:
//!
//! - **one ray** through each pixel centre: the sphere outlines and the
//!   checker's edges are staircases (jaggies), and near the horizon, where a
//!   pixel covers several checker cells, the pattern breaks up into moiré;
//! - **3 × 3 regular supersampling** (the scene files' `ss3`): nine rays on
//!   a grid in each pixel, averaged: the edges are smoothed with 10 levels
//!   of grey, at 9 rays per pixel everywhere;
//! - **adaptive supersampling**: three rays on the pixel's diagonal first,
//!   and only where their colours differ by more than 0.05 in a channel the
//!   whole 3 × 3 grid (one level: `max_level: 1`). As smooth as 3 × 3 at the
//!   edges it detects, for far fewer rays: flat regions cost three. Where
//!   the three rays happen to agree across an edge it is not detected, and
//!   the pixel keeps its steps: see the checker's edges in the enlargement,
//!   smooth on the sphere's outline, stepped here and there. (Two
//!   levels would cost 27 to 81 rays in each pixel that divides, since each
//!   of the nine cells starts again with three rays: on this scene more than
//!   3 × 3's nine on average, see `chart_antialiasing`.)
//!
//! The bottom row is the boxed region of each image (the edge of the red
//! sphere against the checker), cut out and enlarged 6 times with
//! nearest-neighbour pixels. The figure prints the primary rays per pixel
//! of each image (summed over its pixels from each `PixelSample.rays`), and
//! fails if the adaptive image did not take fewer than 3 × 3's nine.
//! `chart_antialiasing` measures how close each comes to a 256-ray reference,
//! and says where adaptive sampling misses what regular sampling sees.
//!
//! `cargo run --release -p raytrace --example fig5_22_supersampling`
//! writes `out/raytrace/fig5_22_supersampling.png`.

use super::load_scene;
use crate::render::RenderConfig;
use crate::sampling::Sampler;
use image::Rgb;
use image::imageops::{FilterType, crop_imm, resize};
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{LinearImage, grid, write_png};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "fig5_22_supersampling",
    label: "Fig. 5.22",
    caption: "Anti-aliasing the framework scene at 240 x 180: one ray per pixel \
    (jagged edges, moire at the horizon), 3 x 3 regular supersampling (9 rays per pixel), \
    adaptive supersampling (3 rays per pixel, more only where they differ; the rays per pixel \
    of each are measured). Below: the boxed edge region of each, enlarged 6 times.",
    render,
};

/// Image width and height in pixels.
const SIZE: (u32, u32) = (240, 180);
/// The enlarged region: left, top, width, height in pixels (the red sphere's edge over the checker).
const CROP: (u32, u32, u32, u32) = (8, 100, 40, 30);
/// The enlargement factor of the cut-out.
const ZOOM: u32 = 6;

/// `image`'s region `CROP`, enlarged `ZOOM` times, each pixel a `ZOOM × ZOOM` square.
fn zoomed_crop(image: &LinearImage) -> LinearImage {
    let (x, y, w, h) = CROP;
    let region = crop_imm(image, x, y, w, h).to_image();
    resize(&region, w * ZOOM, h * ZOOM, FilterType::Nearest)
}

/// `image` with a one-pixel yellow frame just outside the region `CROP`.
fn with_crop_frame(image: &LinearImage) -> LinearImage {
    let mut framed = image.clone();
    let (x, y, w, h) = CROP;
    let yellow = Rgb([1.0, 0.85, 0.0]);
    let (left, top, right, bottom) = (x - 1, y - 1, x + w, y + h);
    for i in left..=right {
        framed.put_pixel(i, top, yellow);
        framed.put_pixel(i, bottom, yellow);
    }
    for j in top..=bottom {
        framed.put_pixel(left, j, yellow);
        framed.put_pixel(right, j, yellow);
    }
    framed
}

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut scene = load_scene("spheres.json")?;
    (scene.width, scene.height) = SIZE;
    let samplers = [
        ("one ray", Sampler::Centre),
        ("3x3", Sampler::SS3),
        (
            "adaptive",
            Sampler::Adaptive {
                threshold: 0.05,
                max_level: 1,
            },
        ),
    ];
    let mut panels = Vec::new();
    let mut zooms = Vec::new();
    let mut rays_per_pixel = Vec::new();
    for (name, sampler) in samplers {
        scene.sampler = sampler;
        let rendered = scene.render(&RenderConfig::default());
        let rays = rendered.primary_rays as f64 / f64::from(SIZE.0 * SIZE.1);
        rays_per_pixel.push((name, rays));
        zooms.push(zoomed_crop(&rendered.image));
        panels.push(with_crop_frame(&rendered.image));
    }
    let adaptive = rays_per_pixel[2].1;
    if adaptive >= 9.0 {
        return Err(
            format!("adaptive sampling took {adaptive} rays per pixel, not fewer than 9").into(),
        );
    }
    panels.extend(zooms);
    let path = out_dir.join(format!("{}.png", FIGURE.name));
    write_png(&grid(&panels, 3, 4, [1.0; 3]), &path)?;
    let counts: Vec<String> = rays_per_pixel
        .iter()
        .map(|(name, rays)| format!("{name} {rays:.2}"))
        .collect();
    Ok(FigureOutput {
        files: vec![path],
        measured: format!("Measured primary rays per pixel: {}.", counts.join(", ")),
    })
}
// ANCHOR_END: render
