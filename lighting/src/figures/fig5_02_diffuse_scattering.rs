//! Fig. 5.2: a matte surface reflects the light it receives equally in all directions.
//!
//! One ray of light arrives at a point; the arrows leaving it point at
//! viewers all round the hemisphere, and each is as long as the intensity
//! [`lambert`] returns for that viewer. Lambert's term has no V in it, so the
//! arrows are all the same length: the drawing is a semicircle because the
//! function gives the same number for every direction, not because it is
//! drawn as one.
//!
//! `cargo run -p lighting --example fig5_02_diffuse_scattering` writes
//! `out/lighting/fig5_02_diffuse_scattering.svg`.

use crate::diagram::{Anchor, Diagram, colour};
use crate::figure::{Figure, FigureOutput};
use crate::lambert::lambert;
use crate::local::{ShadingPoint, local_illumination};
use crate::{Color, Light, LightingModel, Material, Vec3};
use glam::Vec2;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "fig5_02_diffuse_scattering",
    label: "Fig. 5.2",
    caption: "Diffuse reflection: the light arriving at a point leaves it equally in every \
    direction. Each arrow is as long as the intensity the Lambert model (5.6) gives a viewer in \
    that direction; they are all equal because the model does not depend on V.",
    render,
};

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let normal = Vec3::Y;
    let to_light = Vec3::new(-0.6, 0.8, 0.0);
    let material = Material {
        k_a: 0.0,
        k_d: 0.8,
        k_s: 0.0,
        color: Color::ONE,
        ..Material::default()
    };
    let light = Light::Directional {
        to_light,
        intensity: Color::ONE,
    };
    let mut d = Diagram::new(
        520.0,
        330.0,
        Vec2::new(-1.3, -0.3),
        Vec2::new(1.3, 1.25),
        25.0,
    );
    d.surface(-1.3, 1.3, 0.0);
    // The incoming ray, from the light to the point.
    let l = Vec2::new(to_light.x, to_light.y);
    d.arrow_styled(l * 1.2, Vec2::ZERO, colour::LIGHT, 3.0, false);
    d.text(
        l * 1.2 + Vec2::new(-0.05, 0.03),
        "light",
        16.0,
        Anchor::End,
        colour::LIGHT,
    );
    let mut lengths = Vec::new();
    for k in 1..=11 {
        let a = std::f32::consts::PI * k as f32 / 12.0;
        let to_viewer = Vec3::new(a.cos(), a.sin(), 0.0);
        let at = ShadingPoint {
            position: Vec3::ZERO,
            normal,
            to_viewer,
        };
        let i = local_illumination(
            LightingModel::Lambert,
            &material,
            material.color,
            Color::ZERO,
            &[light],
            &at,
        )
        .x;
        lengths.push(i);
        let tip = Vec2::new(to_viewer.x, to_viewer.y) * i * 1.25;
        d.arrow_styled(Vec2::ZERO, tip, colour::REFLECTED, 2.0, false);
    }
    let i_d = lambert(Color::splat(0.8), Color::ONE, normal, to_light).x;
    d.text(
        Vec2::new(0.0, -0.24),
        &format!("every arrow: I_d = {i_d:.3}, whatever the direction"),
        15.0,
        Anchor::Middle,
        colour::SURFACE,
    );
    let spread = lengths.iter().cloned().fold(f32::MIN, f32::max)
        - lengths.iter().cloned().fold(f32::MAX, f32::min);
    let path = out_dir.join("fig5_02_diffuse_scattering.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Over 11 viewing directions the Lambert intensity is {i_d:.4}, spread {spread:.1e}."
        ),
    })
}
