//! Fig. 5.24: the Utah teapot, ray traced (section 5.3).
//!
//! Extends `fig5_17_glass_and_mirror` from spheres to a triangle mesh: the
//! stage comes from the scene file `raytrace/assets/teapot_floor.json` (a
//! checkered floor, two point lights, 3 × 3 supersampling, MAXDEPTH 6), and
//! the teapot is added here: Newell's 32 Bezier patches, tessellated by the
//! shading crate ([`shading::teapot::teapot`]) at 12 × 12 quads per patch
//! (9 216 triangles, with the patches' exact normals at the vertices), scaled
//! by one half, turned and set on the floor, and wrapped in a
//! [`TriangleMesh`], whose triangles join the scene's bounding volume
//! hierarchy, which lets each ray test a few dozen boxes and triangles
//! instead of 9 216. The material is a glazed
//! red ceramic: a sharp Blinn-Phong highlight and a mirror ray of weight
//! ks = 0.2.
//!
//! What to look for: the checker reflected in the body, bent by its curves;
//! the lid, the handle and the spout reflected in the body (inter-reflection
//! needs MAXDEPTH > 2); the teapot's hard shadows on the floor and the
//! spout's and handle's shadows on the body; smooth shading from the
//! interpolated normals inside the outline, and an outline that is a
//! polygon only if you look very closely.
//!
//! `cargo run --release -p raytrace --example fig5_24_teapot`
//! writes `out/raytrace/fig5_24_teapot.png`.

use super::{load_scene, render_to_png};
use crate::mesh::TriangleMesh;
use crate::tracer::Object;
use glam::{Mat4, Vec3};
use lighting::figure::{Figure, FigureOutput};
use lighting::{Color, Material};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "fig5_24_teapot",
    label: "Fig. 5.24",
    caption: "The Utah teapot ray traced: the 32 Bezier patches tessellated into \
    9 216 triangles in a bounding volume hierarchy, glazed red ceramic (highlight and \
    ks = 0.2 mirror rays) on a checkered floor; the floor reflected in the body, hard shadows from two \
    point lights, 3 x 3 supersampling.",
    render,
};

/// Quads per side of each Bezier patch: 2·12² = 288 triangles per patch.
const TESSELLATION: u32 = 12;

/// Glazed red ceramic: a red diffuse term, a sharp white highlight and a weak mirror ray.
fn glazed_ceramic() -> Material {
    Material {
        color: Color::new(0.7, 0.08, 0.05),
        k_a: 0.1,
        k_d: 0.7,
        k_s: 0.8,
        shininess: 200.0,
        k_r: 0.2,
        ..Material::default()
    }
}

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut scene = load_scene("teapot_floor.json")?;
    // The tessellated teapot is y up, its base on y = 0, 6.4 units from the
    // spout's tip to the handle and 3.15 high: half that size, centred and turned.
    let to_world = Mat4::from_rotation_y(-0.5)
        * Mat4::from_scale(Vec3::splat(0.5))
        * Mat4::from_translation(Vec3::new(-0.2, 0.0, 0.0));
    let teapot = shading::teapot::teapot(TESSELLATION).transform(to_world);
    scene.tracer.world.objects.push(Object {
        shape: Box::new(TriangleMesh::new(teapot)),
        material: glazed_ceramic(),
        hook: None,
    });
    let path = render_to_png(&scene, out_dir, FIGURE.name)?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
