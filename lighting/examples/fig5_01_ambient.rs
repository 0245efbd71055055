//! Fig. 5.1: a sphere lit by ambient light only, Eq. (5.2).
//!
//! Every point reflects `K_a·I_a` whatever its normal, so the sphere is a flat
//! disk: ambient light alone gives no sense of shape. Three spheres, with
//! Ka = 0.2, 0.5 and 1.0 under the same I_a, differ only in brightness.
//!
//! `cargo run --release -p lighting --example fig5_01_ambient` writes
//! `out/lighting/fig5_01_ambient.png`.

use lighting::local::{ShadingPoint, local_illumination};
use lighting::output::{grid, out_dir, write_png};
use lighting::sphere_view::render_sphere;
use lighting::{LightingModel, Material, Vec3};
use std::error::Error;
use std::path::{Path, PathBuf};

/// The chapter's figure number.
pub const FIGURE: &str = "Fig. 5.1";
/// What the figure shows.
pub const CAPTION: &str = "Ambient light only (Eq. 5.2) with Ka = 0.2, 0.5, 1.0: \
    every point reflects Ka·Ia, so the sphere is a flat disk with no shape.";

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<Vec<PathBuf>, Box<dyn Error>> {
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
    Ok(vec![path])
}
// ANCHOR_END: render

#[allow(dead_code)]
fn main() -> Result<(), Box<dyn Error>> {
    for file in render(&out_dir("lighting"))? {
        println!("wrote {}", file.display());
    }
    Ok(())
}
