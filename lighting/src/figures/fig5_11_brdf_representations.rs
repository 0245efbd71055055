//! Fig. 5.11 in its spirit: one BRDF stored three ways, each beside the model.
//!
//! The chapter's Fig. 5.11 is Matusik et al.'s teapot rendered from a
//! measured, tabulated BRDF. Here the "measurement" is an analytic
//! Cook-Torrance BRDF (GGX, α = 0.15, over a diffuse base), so each
//! representation of 5.1.5 can be compared with the exact answer. Every row
//! is one representation at one small budget: the model (left), the
//! representation as it fails (middle), and the same budget with the remedy
//! (right). Each sphere is lit by one light from the upper left.
//!
//! - Row 1, the data-driven BRDF (`brdf_table`), tables of 16³ = 4096
//!   values over Rusinkiewicz's angles: `θ_h` indexed uniformly, which
//!   blurs the small highlight, then by `√θ_h` as Matusik et al. do.
//! - Row 2, Kautz and McCool's separable approximation (`separable`), one
//!   term of the SVD of a 32³ table (1056 values): in the chapter's angles
//!   `(θ_i | θ_o, Δφ)`, where one product cannot hold the highlight, then in
//!   the half and difference angles `(√θ_h | θ_d, φ_d)`.
//! - Row 3, spherical harmonics of the lobe (`sh_lobe`), the GGX `D` to
//!   order 16 (17 coefficients): truncated, which rings into bright and
//!   dark circles all over the sphere, then with Hann's window: no rings, a
//!   blurrier highlight.
//!
//! The caption gives each panel's relative RMS error against the model's
//! sphere, measured by the run.
//!
//! `cargo run --release -p lighting --example fig5_11_brdf_representations`
//! writes `out/lighting/fig5_11_brdf_representations.png`.

use crate::Vec3;
use crate::brdf::CookTorrance;
use crate::brdf_table::{BrdfTable, Parameterization};
use crate::figure::{Figure, FigureOutput};
use crate::output::{grid, write_png};
use crate::separable::SeparableBrdf;
use crate::sh_lobe::{ShCookTorrance, Window};
use crate::sphere_view::{relative_rms_difference, render_brdf};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "fig5_11_brdf_representations",
    label: "Fig. 5.11",
    caption: "One Cook-Torrance BRDF (GGX, α = 0.15) stored three ways. Each row: \
    the analytic model, a representation at a small budget as it fails, the same budget \
    with the remedy. Row 1: tables of 16³ values over uniform θ_h, then √θ_h. Row 2: one \
    separable term in (θ_i | θ_o, Δφ), then in (√θ_h | θ_d, φ_d). Row 3: spherical \
    harmonics of D to order 16, truncated (rings), then Hann-windowed (blurred).",
    render,
};

/// The model every panel represents.
pub const MODEL: CookTorrance = CookTorrance {
    k_d: 0.3,
    k_s: 0.7,
    roughness: 0.15,
    f0: 0.9,
};

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let size = 180;
    let to_light = Vec3::new(-1.0, 1.0, 1.0).normalize();
    let irradiance = 1.0;
    let sphere = |brdf: &dyn crate::brdf::Brdf| render_brdf(size, brdf, to_light, irradiance);
    let model = sphere(&MODEL);

    let table = |p| BrdfTable::from_brdf(&MODEL, p, [16, 16, 16]);
    let separable = |p| SeparableBrdf::factorize(&BrdfTable::from_brdf(&MODEL, p, [32; 3]), 1);
    let rows = [
        (
            "tables of 16³ values: uniform θ_h",
            "√θ_h",
            sphere(&table(Parameterization::HalfDifference)),
            sphere(&table(Parameterization::HalfDifferenceSqrt)),
        ),
        (
            "one separable term: (θ_i | θ_o, Δφ)",
            "(√θ_h | θ_d, φ_d)",
            sphere(&separable(Parameterization::IncidentOutgoing)),
            sphere(&separable(Parameterization::HalfDifferenceSqrt)),
        ),
        (
            "spherical harmonics of D to order 16: truncated",
            "Hann-windowed",
            sphere(&ShCookTorrance::new(MODEL, 16, Window::None)),
            sphere(&ShCookTorrance::new(MODEL, 16, Window::Hann)),
        ),
    ];

    let mut panels = Vec::new();
    let mut measured = Vec::new();
    for (failing, remedy, failing_image, remedy_image) in rows {
        measured.push(format!(
            "{failing} {:.1} %, {remedy} {:.1} %",
            100.0 * relative_rms_difference(&failing_image, &model),
            100.0 * relative_rms_difference(&remedy_image, &model),
        ));
        panels.extend([model.clone(), failing_image, remedy_image]);
    }
    let path = out_dir.join("fig5_11_brdf_representations.png");
    write_png(&grid(&panels, 3, 8, [0.0; 3]), &path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Relative RMS error of each sphere against the model's: {}.",
            measured.join("; ")
        ),
    })
}
// ANCHOR_END: render
