//! Fig. 5.5: a specular highlight: the bright spot a shiny sphere shows near the mirror direction of the light.
//!
//! One sphere under one light with Phong's model (5.12), Ks = 0.6 and
//! n = 40: the highlight is white (the light's colour, not the surface's)
//! and sits where R·V is largest. Fig. 5.6 draws the vectors behind it.
//!
//! `cargo run --release -p lighting --example fig5_05_highlight` writes
//! `out/lighting/fig5_05_highlight.png`.

use crate::figure::{Figure, FigureOutput};
use crate::local::{ShadingPoint, local_illumination};
use crate::output::write_png;
use crate::sphere_view::render_sphere;
use crate::{Light, LightingModel, Material, Vec3};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "fig5_05_highlight",
    label: "Fig. 5.5",
    caption: "A specular highlight: a red sphere with Phong's model (Ks = 0.6, n = 40) under one \
    light; the highlight has the light's colour and sits near the mirror direction of the light.",
    render,
};

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let material = Material {
        color: Vec3::new(0.8, 0.15, 0.1),
        k_a: 0.1,
        k_d: 0.6,
        k_s: 0.6,
        shininess: 40.0,
        ..Material::default()
    };
    let light = Light::Directional {
        to_light: Vec3::new(-1.0, 1.0, 1.0).normalize(),
        intensity: Vec3::ONE,
    };
    let image = render_sphere(240, Vec3::ZERO, |p: &ShadingPoint| {
        local_illumination(
            LightingModel::Phong,
            &material,
            material.color,
            Vec3::ONE,
            &[light],
            p,
        )
    });
    let path = out_dir.join("fig5_05_highlight.png");
    write_png(&image, &path)?;
    Ok(FigureOutput::files(vec![path]))
}
