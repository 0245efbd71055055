//! Fig. 5.53 (exercise 8): the incident ray L in medium 1 (η1) bends into medium 2 (η2) along R_t, by Snell's law.
//!
//! R_t is what exercise 8's answer, [`crate::ex08::refract`], returns for
//! glass (η2 = 1.5) under air; θ1 and θ2 are measured from the vectors, and
//! η1·sin θ1 − η2·sin θ2 is printed (it is rounding only).
//!
//! `cargo run -p exercises --example fig5_53_refraction` writes
//! `out/exercises/fig5_53_refraction.svg`.

use glam::{Vec2, Vec3};
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "exercises",
    name: "fig5_53_refraction",
    label: "Fig. 5.53",
    caption: "Exercise 8: the incident ray L in medium 1 (η1 = 1) is refracted into medium 2 \
    (η2 = 1.5) along R_t = ex08::refract(L, N, η1, η2); the angles are measured from the \
    vectors and satisfy Snell's law η1·sin θ1 = η2·sin θ2.",
    render,
};

fn xy(v: Vec3) -> Vec2 {
    Vec2::new(v.x, v.y)
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let (eta1, eta2) = (1.0, 1.5);
    let normal = Vec3::Y;
    let theta = 55f32.to_radians();
    let incident = Vec3::new(theta.sin(), -theta.cos(), 0.0);
    let t =
        crate::ex08::refract(incident, normal, eta1, eta2).ok_or("air to glass always refracts")?;
    let theta1 = (-incident).dot(normal).acos();
    let theta2 = t.dot(-normal).acos();
    let snell = eta1 * theta1.sin() - eta2 * theta2.sin();

    let mut d = Diagram::new(
        520.0,
        460.0,
        Vec2::new(-1.1, -1.1),
        Vec2::new(1.1, 1.1),
        25.0,
    );
    let glass = [
        Vec2::new(-1.1, 0.0),
        Vec2::new(1.1, 0.0),
        Vec2::new(1.1, -1.1),
        Vec2::new(-1.1, -1.1),
    ];
    d.polygon(&glass, "#e4eef8", "none", 0.0);
    d.surface(-1.1, 1.1, 0.0);
    d.text(
        Vec2::new(-1.05, 0.05),
        &format!("medium 1, η1 = {eta1}"),
        15.0,
        Anchor::Start,
        colour::SURFACE,
    );
    d.text(
        Vec2::new(-1.05, -0.12),
        &format!("medium 2, η2 = {eta2}"),
        15.0,
        Anchor::Start,
        colour::SURFACE,
    );
    d.line(
        Vec2::new(0.0, -0.9),
        Vec2::ZERO,
        colour::CONSTRUCTION,
        1.0,
        true,
    );
    d.arrow_styled(-xy(incident), Vec2::ZERO, colour::LIGHT, 2.5, false);
    d.text(
        -xy(incident) + Vec2::new(-0.05, 0.0),
        "L",
        18.0,
        Anchor::End,
        colour::LIGHT,
    );
    d.arrow(Vec2::ZERO, xy(normal) * 0.9, colour::NORMAL, "N");
    d.arrow(Vec2::ZERO, xy(t), colour::HALF, "R_t");
    d.angle(Vec2::ZERO, Vec2::Y, -xy(incident), 0.3, colour::LIGHT, "θ1");
    d.angle(Vec2::ZERO, -Vec2::Y, xy(t), 0.4, colour::HALF, "θ2");
    d.text(
        Vec2::new(0.0, -1.02),
        &format!(
            "θ1 = {:.1}°, θ2 = {:.1}°, η1·sin θ1 − η2·sin θ2 = {snell:.1e}",
            theta1.to_degrees(),
            theta2.to_degrees()
        ),
        15.0,
        Anchor::Middle,
        colour::SURFACE,
    );
    let path = out_dir.join("fig5_53_refraction.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "θ1 = {:.2}°, θ2 = {:.2}°, η1·sin θ1 − η2·sin θ2 = {snell:.1e}.",
            theta1.to_degrees(),
            theta2.to_degrees()
        ),
    })
}
