//! Gouraud shading (Fig. 5.14): intensities at the vertices, interpolated.
//!
//! The lighting model is evaluated at each vertex with its vertex normal
//! (Fig. 5.13a), and the intensities are interpolated across each triangle
//! exactly as the chapter describes (Fig. 5.13b): along the two edges that a
//! scan line y_s crosses,
//!
//! `I_a = I_1 + (I_2 − I_1)·(y_s − y_1)/(y_2 − y_1)`,
//! `I_b = I_1 + (I_3 − I_1)·(y_s − y_1)/(y_3 − y_1)`,
//!
//! then along the scan line between them,
//!
//! `I_p = I_a + (I_b − I_a)·(x_p − x_a)/(x_b − x_a)`.
//!
//! That is linear interpolation in *screen* space
//! ([`Interpolation::ScreenLinear`]). The intensity is continuous across
//! edges (no facets), but its slope is not, so Mach bands remain; and a
//! highlight that falls inside a triangle, away from its vertices, is lost.

use crate::camera::Camera;
use crate::clip::ClipVertex;
use crate::raster::{FrameBuffer, Interpolation, Rasterizer};
use crate::shade::Scene;
use lighting::Color;
use rayon::prelude::*;

/// Renders `scene` Gouraud shaded: lighting at the vertices, intensities interpolated on the screen.
///
/// # Panics
/// If the mesh has no vertex normals (see [`Scene::normals`]).
// ANCHOR: gouraud
pub fn gouraud(scene: &Scene, camera: &Camera, target: &mut FrameBuffer<Color>) {
    let mesh = scene.mesh;
    let normals = scene.normals();
    let eye = camera.look_from;
    let view_projection = camera.view_projection();
    let vertices: Vec<ClipVertex<Color>> = mesh
        .positions
        .par_iter()
        .zip(normals)
        .map(|(&p, &n)| ClipVertex {
            position: view_projection * p.extend(1.0),
            varying: scene.illuminate(p, n, eye),
        })
        .collect();
    let rasterizer = Rasterizer {
        interpolation: Interpolation::ScreenLinear,
        ..Rasterizer::default()
    };
    rasterizer.draw(target, &vertices, &mesh.triangles, |f| Some(f.varying));
}
// ANCHOR_END: gouraud
