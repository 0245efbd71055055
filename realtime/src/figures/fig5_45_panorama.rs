//! Fig. 5.45 in small: a cylindrical panorama of a hall, its hot spots, and perspective views
//! re-projected from it beside the true renders of the same views; then a hot spot followed.
//!
//! The chapter's figure is a panorama photograph; this one is rendered
//! ([`crate::panorama`]): at each of three nodes of the hall a ring of eight
//! perspective views is resampled onto a cylinder 2048 texels round
//! (±45° up and down). Rows, top to bottom:
//!
//! - the panorama of node 0 (azimuth 0 at the left edge, looking along −z,
//!   then turning towards +x), its hot spots outlined in yellow: where
//!   nodes 1 and 2 are seen;
//! - four views re-projected from panoramas: level, turned and tilted up,
//!   zoomed in (20°), and the view from node 1 after clicking node 0's hot
//!   spot (keeping the pan);
//! - the same four views rendered from the scene.
//!
//! `cargo run --release -p realtime --example fig5_45_panorama` writes
//! `out/realtime/fig5_45_panorama.png`.

use super::side_by_side;
use crate::image_error::psnr;
use crate::panorama::{HALL_NODES, PanoramaSettings, Tour, ViewDirection, hall};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::f32::consts::TAU;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "fig5_45_panorama",
    label: "Fig. 5.45",
    caption: "QuickTime VR in small. Top: the cylindrical panorama of a hall rendered at one \
    node, its hot spots (where the other nodes are) outlined in yellow. Middle: perspective \
    views re-projected from the panoramas (level; turned and tilted up as far as the cylinder \
    allows; zoomed in; and the view from the next node after clicking a hot spot). Bottom: \
    the same views rendered from the scene.",
    render,
};

/// A view panel's size.
const VIEW: (u32, u32) = (320, 240);

/// The panorama as an 8-bit image with its hot spots outlined in yellow.
fn panorama_image(node: &crate::panorama::Node) -> image::RgbImage {
    let p = &node.panorama;
    let mut image = lighting::output::to_srgb8(&lighting::output::LinearImage::from_fn(
        p.width,
        p.height,
        |x, y| image::Rgb(p.texels[(y * p.width + x) as usize].to_array()),
    ));
    let yellow = image::Rgb([255, 230, 0]);
    let column = |theta: f32| ((theta / TAU * p.width as f32) as u32).min(p.width - 1);
    let row = |y: f32| {
        (((1.0 - (y / p.y_max).clamp(-1.0, 1.0)) * 0.5 * p.height as f32) as u32).min(p.height - 1)
    };
    for s in &node.hot_spots {
        let (u0, u1) = (column(s.azimuth.0), column(s.azimuth.1));
        let (v0, v1) = (row(s.height.1), row(s.height.0));
        let columns: Vec<u32> = if u0 <= u1 {
            (u0..=u1).collect()
        } else {
            (u0..p.width).chain(0..=u1).collect()
        };
        for &u in &columns {
            for v in [v0, v0 + 1, v1.saturating_sub(1), v1] {
                image.put_pixel(u, v.min(p.height - 1), yellow);
            }
        }
        for u in [u0, (u0 + 1) % p.width, u1.saturating_sub(1), u1] {
            for v in v0..=v1 {
                image.put_pixel(u, v, yellow);
            }
        }
    }
    image
}

/// Writes the PNG into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let scene = hall();
    let tour = Tour::build(&scene, &HALL_NODES, &PanoramaSettings::default());
    let (w, h) = VIEW;
    let aspect = w as f32 / h as f32;
    let start = &tour.nodes[0];
    // Node 1 seen from node 0: the hot spot's centre, and the pan that looks at it.
    let spot = start
        .hot_spots
        .iter()
        .find(|s| s.target == 1)
        .ok_or("node 0 does not see node 1")?;
    let to_one = 0.5 * (spot.azimuth.0 + spot.azimuth.1);
    let level = ViewDirection {
        pan: to_one,
        tilt: 0.0,
        vfov: 60.0,
    };
    let pano = &start.panorama;
    let tilted = pano.clamp(
        ViewDirection {
            pan: to_one + 2.2,
            tilt: 1.0,
            vfov: 60.0,
        },
        aspect,
    );
    let zoomed = ViewDirection {
        pan: to_one - 1.9,
        tilt: -0.1,
        vfov: 20.0,
    };
    // Click the centre of the level view, where node 1's hot spot is.
    let clicked = tour
        .pick(0, &level, (w / 2, h / 2), (w, h))
        .ok_or("the centre of the level view is not a hot spot")?;
    let views = [
        (0usize, level),
        (0, tilted),
        (0, zoomed),
        (
            clicked,
            ViewDirection {
                vfov: 60.0,
                ..level
            },
        ),
    ];
    let mut reprojected = Vec::new();
    let mut truths = Vec::new();
    let mut psnrs = Vec::new();
    for (node, view) in views {
        let p = &tour.nodes[node].panorama;
        let image = lighting::output::to_srgb8(&p.reproject(&view, w, h));
        let truth = scene.render(&view.camera(p.centre, aspect), w, h).to_rgb8();
        psnrs.push(psnr(&image, &truth, None));
        reprojected.push(image);
        truths.push(truth);
    }
    let views_row = side_by_side(
        &reprojected.into_iter().chain(truths).collect::<Vec<_>>(),
        4,
        6,
    );
    let figure = side_by_side(&[panorama_image(start), views_row], 1, 0);
    let path = super::write_png(out_dir, "fig5_45_panorama.png", &figure)?;
    let fmt = |v: &[f64]| {
        v.iter()
            .map(|p| format!("{p:.1}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "This run: panoramas {} × {} texels; the tilted view was held at {:.1}° (the \
             cylinder's limit for 60°); PSNR of the four re-projected views against the renders: \
             {} dB; the click on node 0's hot spot went to node {clicked}.",
            pano.width,
            pano.height,
            tilted.tilt.to_degrees(),
            fmt(&psnrs)
        ),
    })
}
