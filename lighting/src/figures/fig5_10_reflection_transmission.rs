//! Fig. 5.10: Whitted's model at a point P of glass: the mirror direction r and the transmitted direction t of the view ray.
//!
//! V points from P to the viewer. r is [`reflect`] of V about N, t is
//! [`refract`] of the view ray (−V) into glass (η = 1.5): the light I_s that
//! arrives along r and I_t that arrives along t are the two global terms of
//! (5.14). The angles θ1 and θ2 are measured from the vectors and printed
//! with Snell's ratio sin θ1 / sin θ2, which is η.
//!
//! `cargo run -p lighting --example fig5_10_reflection_transmission` writes
//! `out/lighting/fig5_10_reflection_transmission.svg`.

use crate::Vec3;
use crate::diagram::{Anchor, Diagram, colour};
use crate::figure::{Figure, FigureOutput};
use crate::optics::{reflect, refract};
use glam::Vec2;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "fig5_10_reflection_transmission",
    label: "Fig. 5.10",
    caption: "Mirror reflection and regular transmission, Eq. (5.14): at P the view direction V \
    has the mirror direction r = reflect(V, N) and the transmitted direction t = refract(−V, N, \
    1, 1.5); Whitted adds k_s·I_s arriving along r and k_t·I_t arriving along t to the local \
    colour I_c. The angles are measured from the vectors.",
    render,
};

/// The index of refraction of the glass below the surface.
pub const ETA: f32 = 1.5;

fn xy(v: Vec3) -> Vec2 {
    Vec2::new(v.x, v.y)
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let normal = Vec3::Y;
    let theta1 = 50f32.to_radians();
    let to_viewer = Vec3::new(-theta1.sin(), theta1.cos(), 0.0);
    let r = reflect(to_viewer, normal);
    let t = refract(-to_viewer, normal, 1.0, ETA).ok_or("no total internal reflection from air")?;
    let measured_theta1 = normal.dot(to_viewer).acos();
    let theta2 = (-normal).dot(t).acos();
    let snell = measured_theta1.sin() / theta2.sin();

    let mut d = Diagram::new(
        560.0,
        460.0,
        Vec2::new(-1.1, -1.1),
        Vec2::new(1.1, 1.1),
        25.0,
    );
    d.polygon(
        &[
            Vec2::new(-1.1, 0.0),
            Vec2::new(1.1, 0.0),
            Vec2::new(1.1, -1.1),
            Vec2::new(-1.1, -1.1),
        ],
        "#e4eef8",
        "none",
        0.0,
    );
    d.surface(-1.1, 1.1, 0.0);
    d.text(
        Vec2::new(-1.05, 0.05),
        "air, η = 1",
        15.0,
        Anchor::Start,
        colour::SURFACE,
    );
    d.text(
        Vec2::new(-1.05, -0.12),
        &format!("glass, η = {ETA}"),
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
    d.arrow(Vec2::ZERO, xy(normal) * 0.9, colour::NORMAL, "N");
    d.arrow(Vec2::ZERO, xy(to_viewer), colour::VIEWER, "V");
    d.arrow(Vec2::ZERO, xy(r), colour::REFLECTED, "r");
    d.arrow(Vec2::ZERO, xy(t), colour::HALF, "t");
    d.angle(
        Vec2::ZERO,
        Vec2::Y,
        xy(to_viewer),
        0.3,
        colour::VIEWER,
        "θ1",
    );
    d.angle(Vec2::ZERO, -Vec2::Y, xy(t), 0.4, colour::HALF, "θ2");
    d.dot(Vec2::ZERO, colour::SURFACE);
    d.text(
        Vec2::new(0.05, 0.04),
        "P",
        17.0,
        Anchor::Start,
        colour::SURFACE,
    );
    d.text(
        Vec2::new(0.0, -1.02),
        &format!(
            "θ1 = {:.1}°, θ2 = {:.1}°, sin θ1 / sin θ2 = {snell:.3};  I = I_c + k_s·I_s + k_t·I_t",
            measured_theta1.to_degrees(),
            theta2.to_degrees()
        ),
        12.5,
        Anchor::Middle,
        colour::SURFACE,
    );
    let path = out_dir.join("fig5_10_reflection_transmission.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "θ1 = {:.2}°, θ2 = {:.2}°, sin θ1 / sin θ2 = {snell:.4}.",
            measured_theta1.to_degrees(),
            theta2.to_degrees()
        ),
    })
}
