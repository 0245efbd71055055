//! Flat shading (Fig. 5.12): one intensity per triangle.
//!
//! The lighting model is evaluated once for each triangle, at its centroid
//! with its face normal, and every pixel of the triangle gets that value. It
//! is exact for a faceted object lit by a distant light and seen from far
//! away; on a curved surface approximated by facets it shows the facets, and
//! the intensity jumps at every edge, which the eye exaggerates (Mach bands).

use crate::camera::Camera;
use crate::clip::ClipVertex;
use crate::raster::{FrameBuffer, Rasterizer};
use crate::shade::Scene;
use lighting::Color;
use rayon::prelude::*;

/// Renders `scene` flat shaded: the lighting model at each triangle's centroid with its face normal.
///
/// Zero-area triangles (which cover no pixel) get black.
// ANCHOR: flat
pub fn flat(scene: &Scene, camera: &Camera, target: &mut FrameBuffer<Color>) {
    let mesh = scene.mesh;
    let eye = camera.look_from;
    // One intensity per triangle, computed before rasterizing.
    let intensities: Vec<Color> = (0..mesh.triangle_count())
        .into_par_iter()
        .map(|t| match mesh.face_normal(t) {
            Some(normal) => {
                let [a, b, c] = mesh.triangle_positions(t);
                scene.illuminate((a + b + c) / 3.0, normal, eye)
            }
            None => Color::ZERO,
        })
        .collect();
    let view_projection = camera.view_projection();
    let vertices: Vec<ClipVertex<()>> = mesh
        .positions
        .iter()
        .map(|p| ClipVertex {
            position: view_projection * p.extend(1.0),
            varying: (),
        })
        .collect();
    Rasterizer::default().draw(target, &vertices, &mesh.triangles, |f| {
        Some(intensities[f.triangle])
    });
}
// ANCHOR_END: flat
