//! Fig. 5.52 (exercise 7): the incident ray L meets the surface at P and leaves along the mirror direction R_r, with θ_i = θ_r.
//!
//! R_r is what exercise 7's answer, [`crate::ex07::reflect`], returns for
//! the incident direction; both angles to N are measured from the vectors
//! and printed.
//!
//! `cargo run -p exercises --example fig5_52_reflection` writes
//! `out/exercises/fig5_52_reflection.svg`.

use glam::{Vec2, Vec3};
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "exercises",
    name: "fig5_52_reflection",
    label: "Fig. 5.52",
    caption: "Exercise 7: the incident ray L meets the surface at P; R_r = ex07::reflect(L, N) \
    leaves on the other side of N at the same angle (θ_i and θ_r measured from the vectors).",
    render,
};

fn xy(v: Vec3) -> Vec2 {
    Vec2::new(v.x, v.y)
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let normal = Vec3::Y;
    let theta = 55f32.to_radians();
    let incident = Vec3::new(theta.sin(), -theta.cos(), 0.0);
    let r = crate::ex07::reflect(incident, normal);
    let theta_i = (-incident).dot(normal).acos().to_degrees();
    let theta_r = r.dot(normal).acos().to_degrees();

    let mut d = Diagram::new(
        520.0,
        340.0,
        Vec2::new(-1.1, -0.3),
        Vec2::new(1.1, 1.15),
        25.0,
    );
    d.surface(-1.1, 1.1, 0.0);
    d.arrow_styled(-xy(incident), Vec2::ZERO, colour::LIGHT, 2.5, false);
    d.text(
        -xy(incident) + Vec2::new(-0.05, 0.0),
        "L",
        18.0,
        Anchor::End,
        colour::LIGHT,
    );
    d.arrow(Vec2::ZERO, xy(normal), colour::NORMAL, "N");
    d.arrow(Vec2::ZERO, xy(r), colour::REFLECTED, "R_r");
    d.angle(
        Vec2::ZERO,
        Vec2::Y,
        -xy(incident),
        0.3,
        colour::LIGHT,
        "θ_i",
    );
    d.angle(Vec2::ZERO, Vec2::Y, xy(r), 0.3, colour::REFLECTED, "θ_r");
    d.dot(Vec2::ZERO, colour::SURFACE);
    d.text(
        Vec2::new(0.04, -0.2),
        "P",
        17.0,
        Anchor::Start,
        colour::SURFACE,
    );
    d.text(
        Vec2::new(0.55, -0.24),
        &format!("θ_i = {theta_i:.1}°, θ_r = {theta_r:.1}°"),
        15.0,
        Anchor::Middle,
        colour::SURFACE,
    );
    let path = out_dir.join("fig5_52_reflection.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!("θ_i = {theta_i:.3}°, θ_r = {theta_r:.3}°."),
    })
}
