//! Fig. 5.8: the half vector H, the normal of the mirror that would reflect L into V, and the angle γ between N and H.
//!
//! H is what [`half_vector`] returns for L and V; the dashed line is the
//! mirror H is normal to. Blinn's highlight (5.11) uses cos γ = N·H in place
//! of Phong's cos θ = R·V; both cosines are computed and printed, with
//! γ = θ/2 in the plane of incidence.
//!
//! `cargo run -p lighting --example fig5_08_half_vector` writes
//! `out/lighting/fig5_08_half_vector.svg`.

use crate::Vec3;
use crate::diagram::{Anchor, Diagram, colour};
use crate::figure::{Figure, FigureOutput};
use crate::optics::reflect;
use crate::phong::half_vector;
use glam::Vec2;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "fig5_08_half_vector",
    label: "Fig. 5.8",
    caption: "The half vector, Eq. (5.11): H = half_vector(L, V) is the normal of the (dashed) \
    mirror that would reflect L into V; Blinn's highlight uses the angle γ between N and H \
    instead of the angle θ between R and V. The measured angles are printed.",
    render,
};

fn xy(v: Vec3) -> Vec2 {
    Vec2::new(v.x, v.y)
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let normal = Vec3::Y;
    let to_light = Vec3::new(-0.766, 0.643, 0.0).normalize();
    let to_viewer = Vec3::new(0.2588, 0.9659, 0.0).normalize();
    let h = half_vector(to_light, to_viewer).ok_or("L = −V has no half vector")?;
    let r = reflect(to_light, normal);
    let gamma = normal.dot(h).acos().to_degrees();
    let theta = r.dot(to_viewer).acos().to_degrees();

    let mut d = Diagram::new(
        560.0,
        400.0,
        Vec2::new(-1.1, -0.3),
        Vec2::new(1.1, 1.25),
        30.0,
    );
    d.surface(-1.1, 1.1, 0.0);
    // The virtual mirror: perpendicular to H through the point.
    let m = Vec2::new(h.y, -h.x);
    d.line(-0.55 * m, 0.9 * m, colour::HALF, 1.5, true);
    d.arrow(Vec2::ZERO, xy(normal), colour::NORMAL, "N");
    d.arrow(Vec2::ZERO, xy(to_light), colour::LIGHT, "L");
    d.arrow(Vec2::ZERO, xy(to_viewer), colour::VIEWER, "V");
    d.arrow(Vec2::ZERO, xy(r), colour::REFLECTED, "R");
    d.arrow(Vec2::ZERO, xy(h) * 0.8, colour::HALF, "H");
    d.angle(Vec2::ZERO, xy(normal), xy(h), 0.45, colour::HALF, "γ");
    d.angle(Vec2::ZERO, xy(r), xy(to_viewer), 0.62, colour::VIEWER, "θ");
    d.text(
        Vec2::new(0.0, -0.24),
        &format!("γ = {gamma:.1}°, θ = {theta:.1}°: γ = θ/2 in the plane of incidence"),
        15.0,
        Anchor::Middle,
        colour::SURFACE,
    );
    let path = out_dir.join("fig5_08_half_vector.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!("Measured γ = {gamma:.2}° and θ = {theta:.2}°."),
    })
}
