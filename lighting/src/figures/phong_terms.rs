//! The three terms of the Phong model of one sphere, side by side and summed (Eqs. 5.1, 5.3, 5.7, 5.12).
//!
//! Left to right: the ambient term `K_a·I_a·C`, the diffuse term
//! `I_l·K_d·C·max(0, N·L)`, the specular term `I_l·K_s·max(0, R·V)^n`, and
//! their sum, which is what `fig5_09_phong` shows. The sum is computed by
//! `local_illumination` and the terms by the term functions, so the image
//! also shows that Eq. (5.12) is exactly the sum of its parts.
//!
//! `cargo run --release -p lighting --example phong_terms` writes
//! `out/lighting/phong_terms.png`.

use crate::figure::{Figure, FigureOutput};
use crate::local::{ShadingPoint, local_illumination};
use crate::output::{grid, write_png};
use crate::sphere_view::render_sphere;
use crate::{Light, LightingModel, Material, Vec3, ambient, lambert, phong};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "phong_terms",
    label: "Extra 5.1.1",
    caption: "The Phong model of one sphere term by term: ambient Ka·Ia·C, \
    diffuse Il·Kd·C·max(0, N·L), specular Il·Ks·max(0, R·V)^n, and their sum (Eq. 5.12).",
    render,
};

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let i_a = Vec3::ONE;
    let to_light = Vec3::new(-1.0, 1.0, 1.0).normalize();
    let i_l = Vec3::ONE;
    let light = Light::Directional {
        to_light,
        intensity: i_l,
    };
    let m = Material {
        color: Vec3::new(0.8, 0.15, 0.1),
        k_a: 0.15,
        k_d: 0.6,
        k_s: 0.6,
        shininess: 20.0,
        ..Material::default()
    };
    let size = 220;
    let background = Vec3::ZERO;
    let terms = [
        render_sphere(size, background, |_| ambient::ambient(m.k_a * m.color, i_a)),
        render_sphere(size, background, |p| {
            lambert::lambert(m.k_d * m.color, i_l, p.normal, to_light)
        }),
        render_sphere(size, background, |p| {
            phong::phong_specular(
                Vec3::splat(m.k_s),
                m.shininess,
                i_l,
                p.normal,
                to_light,
                p.to_viewer,
            )
        }),
        render_sphere(size, background, |p: &ShadingPoint| {
            local_illumination(LightingModel::Phong, &m, m.color, i_a, &[light], p)
        }),
    ];
    let path = out_dir.join("phong_terms.png");
    write_png(&grid(&terms, 4, 8, [0.0; 3]), &path)?;
    Ok(FigureOutput::files(vec![path]))
}
