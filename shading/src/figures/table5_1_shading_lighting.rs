//! Table 5.1: three shading methods by three lighting models, on one coarse sphere (section 5.2, exercise 5).
//!
//! Extends `fig5_16_phong`: instead of one method on the teapot, all nine
//! combinations of the chapter's table on a coarse latitude/longitude sphere
//! ([`STACKS`] × [`SLICES`], 224 triangles) that carries its exact normals.
//! Rows, top to bottom: the lighting models [`LightingModel::Ambient`],
//! [`LightingModel::Lambert`], [`LightingModel::Phong`]; columns, left to
//! right: [`ShadingMode::Flat`], [`ShadingMode::Gouraud`],
//! [`ShadingMode::Phong`]. One directional light from the upper left front,
//! one material, one camera for all nine.
//!
//! What to look for:
//! - **ambient row**: the three methods are the same flat disk-like polygon;
//!   with nothing that depends on the normal there is nothing to interpolate;
//! - **Lambert row**: flat shading shows the facets; Gouraud and Phong
//!   shading both look smooth and nearly alike (the diffuse term changes
//!   slowly, so interpolating it is almost as good as evaluating it);
//! - **Phong row**: flat shading turns the highlight into a few bright
//!   facets, Gouraud shading into a dim, polygonal blotch along the mesh
//!   lines; only Phong shading gives a round, sharp highlight.
//! - In every cell the silhouette is the same polygon: shading does
//!   not change the outline.
//!
//! Exercise 5 (`exercises::ex05`) measures each cell against the exact
//! rendering of the analytic sphere.
//!
//! `cargo run --release -p shading --example table5_1_shading_lighting`
//! writes `out/shading/table5_1_shading_lighting.png`.

use super::fig5_12_flat::red_plastic;
use crate::Mesh;
use crate::camera::Camera;
use crate::raster::FrameBuffer;
use crate::shade::{self, Scene, ShadingMode};
use crate::sphere::lat_long_sphere;
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{grid, write_png};
use lighting::{Color, Light, LightingModel, Material, Vec3};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "shading",
    name: "table5_1_shading_lighting",
    label: "Table 5.1",
    caption: "Table 5.1 on a coarse sphere (8 × 16, 224 triangles): rows the \
    lighting models ambient, Lambert, Phong (top to bottom), columns flat, Gouraud and Phong \
    shading (left to right). Ambient is the same for all three; with Lambert, Gouraud and \
    Phong shading nearly agree; only Phong shading keeps the highlight round and sharp.",
    render,
};

/// Bands of latitude of the sphere.
pub const STACKS: u32 = 8;
/// Bands of longitude of the sphere.
pub const SLICES: u32 = 16;
/// Width and height of each of the nine cells, in pixels.
pub const CELL: u32 = 200;
/// The background of each cell, dark grey (linear RGB).
pub const BACKGROUND: Color = Color::splat(0.01);
/// The rows of the table, top to bottom.
pub const MODELS: [LightingModel; 3] = [
    LightingModel::Ambient,
    LightingModel::Lambert,
    LightingModel::Phong,
];

/// The scene every cell shares: the sphere, its material, the light and the camera.
pub struct Table51 {
    /// The unit sphere, [`STACKS`] × [`SLICES`], with its exact normals.
    pub mesh: Mesh,
    /// Its material: a red plastic with a white highlight.
    pub material: Material,
    /// One directional light from the upper left front.
    pub lights: [Light; 1],
    /// The ambient light I_a.
    pub ambient_light: Color,
    /// The camera, framing the unit sphere in a [`CELL`] × [`CELL`] image.
    pub camera: Camera,
}

impl Default for Table51 {
    fn default() -> Self {
        let mesh = lat_long_sphere(STACKS, SLICES);
        let bounds = mesh.bounds().expect("the sphere has vertices");
        Table51 {
            material: red_plastic(0.3, 30.0),
            lights: [Light::Directional {
                to_light: Vec3::new(-1.0, 1.0, 1.0).normalize(),
                intensity: Color::ONE,
            }],
            ambient_light: Color::ONE,
            camera: Camera::framing(bounds, Vec3::new(0.0, 0.0, 1.0), 30.0, 1.0),
            mesh,
        }
    }
}

impl Table51 {
    /// The scene with lighting model `model`.
    pub fn scene(&self, model: LightingModel) -> Scene<'_> {
        Scene {
            mesh: &self.mesh,
            material: self.material,
            model,
            ambient_light: self.ambient_light,
            lights: &self.lights,
        }
    }

    /// One cell of the table: the sphere lit with `model`, shaded with `mode`.
    pub fn cell(&self, model: LightingModel, mode: ShadingMode) -> FrameBuffer<Color> {
        let mut image = FrameBuffer::new(CELL, CELL, BACKGROUND);
        shade::render(&self.scene(model), &self.camera, mode, &mut image);
        image
    }
}

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let table = Table51::default();
    let mut cells = Vec::new();
    for model in MODELS {
        for mode in ShadingMode::ALL {
            cells.push(table.cell(model, mode).to_image());
        }
    }
    let path = out_dir.join(format!("{}.png", FIGURE.name));
    write_png(&grid(&cells, 3, 4, [0.0; 3]), &path)?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
