//! Fig. 5.1: a sphere lit by ambient light only, Eqs. (5.1)-(5.2).
//!
//! Every point reflects `K_a·I_a` whatever its normal, so the sphere is a flat
//! disk: ambient light alone gives no sense of shape. Three spheres, with
//! Ka = 0.2, 0.5 and 1.0 under the same I_a, differ only in brightness.
//!
//! `cargo run --release -p lighting --example fig5_01_ambient` writes
//! `out/lighting/fig5_01_ambient.png`.

use crate::figure::{Figure, FigureOutput};
use crate::local::{ShadingPoint, local_illumination};
use crate::output::{grid, write_png};
use crate::sphere_view::render_sphere;
use crate::{LightingModel, Material, Vec3};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "fig5_01_ambient",
    label: "Fig. 5.1",
    caption: "Ambient light only (Eqs. 5.1-5.2) with Ka = 0.2, 0.5, 1.0: \
    every point reflects Ka·Ia, so the sphere is a flat disk with no shape.",
    render,
};

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let ambient_light = Vec3::ONE;
    let spheres: Vec<_> = [0.2, 0.5, 1.0]
        .into_iter()
        .map(|k_a| {
            let material = Material {
                color: Vec3::new(0.8, 0.15, 0.1),
                k_a,
                ..Material::default()
            };
            render_sphere(200, Vec3::ZERO, |p: &ShadingPoint| {
                local_illumination(
                    LightingModel::Ambient,
                    &material,
                    material.color,
                    ambient_light,
                    &[],
                    p,
                )
            })
        })
        .collect();
    let path = out_dir.join("fig5_01_ambient.png");
    write_png(&grid(&spheres, 3, 8, [0.0; 3]), &path)?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
