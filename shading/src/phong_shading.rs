//! Phong shading (Fig. 5.16): normals interpolated, the lighting model per pixel.
//!
//! Not to be confused with Phong's *lighting* model (5.7), (5.13): Phong shading
//! interpolates the vertex normals (and the surface positions) across each
//! triangle, renormalises the normal at every pixel, and evaluates the
//! lighting model there. The normal varies smoothly, so there are no facets
//! and no Mach bands from the interpolation, and a highlight inside a
//! triangle is kept; the cost is one lighting evaluation per pixel instead of
//! per vertex. The interpolation is perspective-correct, so each pixel gets
//! the normal of the surface point it sees.

use crate::camera::Camera;
use crate::clip::ClipVertex;
use crate::raster::{FrameBuffer, Rasterizer};
use crate::shade::Scene;
use glam::Vec3;
use lighting::Color;

/// Renders `scene` Phong shaded: position and normal interpolated, renormalised, lit per pixel.
///
/// # Panics
/// If the mesh has no vertex normals (see [`Scene::normals`]).
#[doc(alias = "normal interpolation")]
// ANCHOR: phong_shading
pub fn phong_shading(scene: &Scene, camera: &Camera, target: &mut FrameBuffer<Color>) {
    let mesh = scene.mesh;
    let normals = scene.normals();
    let eye = camera.look_from;
    let view_projection = camera.view_projection();
    let vertices: Vec<ClipVertex<(Vec3, Vec3)>> = mesh
        .positions
        .iter()
        .zip(normals)
        .map(|(&p, &n)| ClipVertex {
            position: view_projection * p.extend(1.0),
            varying: (p, n),
        })
        .collect();
    Rasterizer::default().draw(target, &vertices, &mesh.triangles, |f| {
        let (position, normal) = f.varying;
        // `illuminate` renormalises the interpolated normal.
        Some(scene.illuminate(position, normal, eye))
    });
}
// ANCHOR_END: phong_shading
