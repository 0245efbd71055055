//! Fig. 5.12: the teapot flat shaded, one intensity per triangle (section 5.2).
//!
//! Newell's teapot, tessellated coarsely ([`N`] × [`N`] quads per Bezier
//! patch, 2,304 triangles), lit by one directional light from the upper left
//! front and an ambient light, and drawn with [`ShadingMode::Flat`]: the
//! lighting model (Phong's, Eqs. 5.7 and 5.12) is evaluated once per triangle, at its
//! centroid with its face normal, and the whole triangle gets that colour.
//!
//! What to look for: every facet shows, and the intensity *jumps* at each
//! edge, which the eye exaggerates into light and dark stripes along the
//! edges (Mach bands). The highlight is not a spot but a few bright facets:
//! a facet is bright only if its one normal happens to point near the mirror
//! direction. The silhouette is a polygon.
//!
//! Figures 5.14 (`fig5_14_gouraud`) and 5.16 (`fig5_16_phong`) shade the
//! same mesh with the same camera, light and material: they reuse this
//! module's [`TeapotFigure`] and [`write_teapot`], so the three images
//! compare pixel for pixel.
//!
//! `cargo run --release -p shading --example fig5_12_flat` writes
//! `out/shading/fig5_12_flat.png`.

use crate::Mesh;
use crate::camera::Camera;
use crate::raster::FrameBuffer;
use crate::shade::{self, Scene, ShadingMode};
use crate::teapot::teapot;
use lighting::figure::{Figure, FigureOutput};
use lighting::output::write_png;
use lighting::{Color, Light, LightingModel, Material, Vec3};
use std::error::Error;
use std::path::{Path, PathBuf};

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "shading",
    name: "fig5_12_flat",
    label: "Fig. 5.12",
    caption: "The teapot (6 × 6 quads per patch, 2,304 triangles) flat shaded: \
    one intensity per triangle from its face normal. Every facet shows, the intensity jumps \
    at each edge (Mach bands), and the highlight is a handful of bright facets.",
    render,
};

/// Quads per side of each of the teapot's 32 Bezier patches: coarse, so the facets show.
pub const N: u32 = 6;
/// Image width in pixels.
pub const WIDTH: u32 = 640;
/// Image height in pixels.
pub const HEIGHT: u32 = 480;
/// The dark grey background, linear RGB.
pub const BACKGROUND: Color = Color::splat(0.01);

/// The red plastic of Figs. 5.12-5.16 and Table 5.1: `K_d = 0.6` and a white
/// highlight `K_s = 0.8`, with the ambient `k_a` and the exponent `shininess` given.
pub fn red_plastic(k_a: f32, shininess: f32) -> Material {
    Material {
        color: Color::new(0.7, 0.12, 0.04),
        k_a,
        k_d: 0.6,
        k_s: 0.8,
        shininess,
        ..Material::default()
    }
}

/// The scene that Figs. 5.12, 5.14 and 5.16 share: the mesh, its material, the lights, the camera.
///
/// A red plastic (a white highlight, Ks = 0.8, n = 50) under a white directional
/// light from the upper left front and a white ambient light; the camera
/// looks at the teapot a little from above and frames its bounding box
/// ([`Camera::framing`]). The later figures shade the same scene another way.
pub struct TeapotFigure {
    /// The tessellated teapot, with the patches' exact normals at its vertices.
    pub mesh: Mesh,
    /// Its material.
    pub material: Material,
    /// The one directional light.
    pub lights: [Light; 1],
    /// The ambient light I_a.
    pub ambient_light: Color,
    /// The camera, framing the mesh in a [`WIDTH`] × [`HEIGHT`] image.
    pub camera: Camera,
}

impl TeapotFigure {
    /// The teapot at `n × n` quads per patch, lit and framed.
    pub fn new(n: u32) -> TeapotFigure {
        let mesh = teapot(n);
        let bounds = mesh.bounds().expect("the teapot has vertices");
        TeapotFigure {
            material: red_plastic(0.15, 50.0),
            lights: [Light::Directional {
                to_light: Vec3::new(-1.0, 0.8, 1.2).normalize(),
                intensity: Color::ONE,
            }],
            ambient_light: Color::ONE,
            camera: Camera::framing(
                bounds,
                Vec3::new(0.0, 0.35, 1.0),
                28.0,
                WIDTH as f32 / HEIGHT as f32,
            ),
            mesh,
        }
    }

    /// The teapot shaded with `mode` (and Phong's lighting model) on the dark grey background.
    pub fn render(&self, mode: ShadingMode) -> FrameBuffer<Color> {
        let scene = Scene {
            mesh: &self.mesh,
            material: self.material,
            model: LightingModel::Phong,
            ambient_light: self.ambient_light,
            lights: &self.lights,
        };
        let mut image = FrameBuffer::new(WIDTH, HEIGHT, BACKGROUND);
        shade::render(&scene, &self.camera, mode, &mut image);
        image
    }
}

/// Writes `teapot` shaded with `mode` to `out_dir/<name>.png` and returns the path.
pub fn write_teapot(
    teapot: &TeapotFigure,
    mode: ShadingMode,
    out_dir: &Path,
    name: &str,
) -> Result<PathBuf, Box<dyn Error>> {
    let path = out_dir.join(format!("{name}.png"));
    write_png(&teapot.render(mode).to_image(), &path)?;
    Ok(path)
}

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let teapot = TeapotFigure::new(N);
    let path = write_teapot(&teapot, ShadingMode::Flat, out_dir, FIGURE.name)?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
