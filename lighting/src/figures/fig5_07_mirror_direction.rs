//! Fig. 5.7: computing the mirror direction: L + R = 2S (5.8), S = (N·L)N (5.9), R = 2(N·L)N − L (5.10).
//!
//! The projection S of L on N is drawn from `N·L`; R is what [`reflect`]
//! returns; the dashed parallelogram shows that L + R lands on 2S. The
//! residual |L + R − 2S| is measured and printed (it is rounding only).
//!
//! `cargo run -p lighting --example fig5_07_mirror_direction` writes
//! `out/lighting/fig5_07_mirror_direction.svg`.

use crate::Vec3;
use crate::diagram::{Anchor, Diagram, colour};
use crate::figure::{Figure, FigureOutput};
use crate::optics::reflect;
use glam::Vec2;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "fig5_07_mirror_direction",
    label: "Fig. 5.7",
    caption: "The mirror direction, Eqs. (5.8)-(5.10): S = (N·L)N is the projection of L on N, \
    at the angle of incidence β; R = reflect(L, N) = 2(N·L)N − L, and the dashed parallelogram \
    shows L + R = 2S.",
    render,
};

fn xy(v: Vec3) -> Vec2 {
    Vec2::new(v.x, v.y)
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let normal = Vec3::Y;
    let beta = 50f32.to_radians();
    let to_light = Vec3::new(-beta.sin(), beta.cos(), 0.0);
    let s = normal.dot(to_light) * normal; // (5.9)
    let r = reflect(to_light, normal); // (5.10)
    let residual = (to_light + r - 2.0 * s).length(); // (5.8)

    let mut d = Diagram::new(
        560.0,
        420.0,
        Vec2::new(-1.1, -0.3),
        Vec2::new(1.1, 1.35),
        30.0,
    );
    d.surface(-1.1, 1.1, 0.0);
    let (l, r2, s2) = (xy(to_light), xy(r), xy(s));
    // The parallelogram L, R, 2S.
    d.line(l, 2.0 * s2, colour::CONSTRUCTION, 1.5, true);
    d.line(r2, 2.0 * s2, colour::CONSTRUCTION, 1.5, true);
    // The foot of L on N: L − S is perpendicular to N.
    d.line(l, s2, colour::CONSTRUCTION, 1.0, true);
    d.arrow(Vec2::ZERO, 2.0 * s2, colour::NORMAL, "2S");
    d.arrow_styled(Vec2::ZERO, s2, colour::HALF, 4.0, false);
    d.text(
        s2 + Vec2::new(0.05, -0.02),
        "S = (N·L)N",
        16.0,
        Anchor::Start,
        colour::HALF,
    );
    d.arrow(Vec2::ZERO, l, colour::LIGHT, "L");
    d.arrow(Vec2::ZERO, r2, colour::REFLECTED, "R");
    d.angle(Vec2::ZERO, Vec2::Y, l, 0.22, colour::LIGHT, "β");
    d.angle(Vec2::ZERO, Vec2::Y, r2, 0.22, colour::REFLECTED, "β");
    d.text(
        Vec2::new(0.0, -0.24),
        &format!("R = 2(N·L)N − L;  |L + R − 2S| = {residual:.1e}"),
        15.0,
        Anchor::Middle,
        colour::SURFACE,
    );
    let path = out_dir.join("fig5_07_mirror_direction.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!("With β = 50°, |L + R − 2S| = {residual:.1e}."),
    })
}
