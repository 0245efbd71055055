//! Fig. 5.41 with our own model: three levels of detail of Newell's teapot, down to about a
//! tenth of its triangles, drawn faceted so that the triangles show.
//!
//! The chapter's aeroplane has 4629, 2002 and 483 triangles; the teapot here is tessellated
//! at 8 × 8 quads per patch (4096 triangles, welded into one surface, its degenerate pole
//! triangles dropped) and simplified by quadric collapse with optimal placement to 43 % and
//! 10 %. Even at a tenth the outline (spout, handle, lid) is kept.
//!
//! `cargo run --release -p realtime --example fig5_41_lod_levels` writes
//! `out/realtime/fig5_41_lod_levels.png`.

use super::{model_camera, render_image, side_by_side};
use crate::collapse::QuadricCollapse;
use crate::lod::{LodChain, LodLevel};
use crate::pipeline::{LodMode, Settings};
use crate::scene::{Scene, normalised};
use crate::simplify::target_triangles;
use lighting::figure::{Figure, FigureOutput};
use shading::mesh::Mesh;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "fig5_41_lod_levels",
    label: "Fig. 5.41",
    caption: "Three levels of detail of the teapot, faceted: the full tessellation, 43 % and \
    10 % of its triangles (quadric edge collapse with optimal placement). The coarsest keeps \
    the spout, handle and lid, the outline that matters when the teapot is far away.",
    render,
};

/// The mesh with every triangle's corners its own, each with the face normal: faceted shading.
pub fn faceted(mesh: &Mesh) -> Mesh {
    let mut positions = Vec::with_capacity(3 * mesh.triangle_count());
    let mut normals = Vec::with_capacity(3 * mesh.triangle_count());
    for t in 0..mesh.triangle_count() {
        let n = mesh.face_normal(t).unwrap_or(glam::Vec3::ZERO);
        for p in mesh.triangle_positions(t) {
            positions.push(p);
            normals.push(n);
        }
    }
    let triangles = (0..mesh.triangle_count() as u32)
        .map(|t| [3 * t, 3 * t + 1, 3 * t + 2])
        .collect();
    let mut out = Mesh::from_triangles(positions, triangles);
    out.normals = Some(normals);
    out
}

/// Writes the PNG into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let raw = shading::teapot::teapot(8);
    let d = raw.bounds().map_or(1.0, |b| b.diagonal());
    let teapot = normalised(&raw.welded(crate::input::WELD_TOLERANCE * d));
    let mut images = Vec::new();
    let mut counts = Vec::new();
    let mut errors = Vec::new();
    for ratio in [1.0, 0.43, 0.10] {
        let level = if ratio < 1.0 {
            crate::simplify::Simplifier::simplify(
                &QuadricCollapse::PLACED,
                &teapot,
                target_triangles(teapot.triangle_count(), ratio),
            )
            .mesh
        } else {
            teapot.clone()
        };
        let error = if ratio < 1.0 {
            crate::metric::hausdorff_distance(&teapot, &level).h
        } else {
            0.0
        };
        counts.push(level.triangle_count());
        errors.push(error);
        let mut chain = LodChain::single(&level);
        chain.levels = vec![LodLevel {
            mesh: faceted(&level),
            error: 0.0,
            face_colors: None,
        }];
        let scene = Scene::single("teapot", chain);
        let settings = Settings {
            lod: LodMode::Off,
            back_face_culling: false, // the teapot is open under its lid
            ..Settings::default()
        };
        images.push(render_image(&scene, &model_camera(2.0, 4.0 / 3.0), &settings, 400, 300).0);
    }
    let path = super::write_png(
        out_dir,
        "fig5_41_lod_levels.png",
        &side_by_side(&images, 3, 6),
    )?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Triangles: {}, {} and {} ({:.0} % and {:.0} %); Hausdorff error of the two \
             simplified levels: {:.4} and {:.4} of the bounding-box diagonal.",
            counts[0],
            counts[1],
            counts[2],
            100.0 * counts[1] as f64 / counts[0] as f64,
            100.0 * counts[2] as f64 / counts[0] as f64,
            errors[1],
            errors[2]
        ),
    })
}
