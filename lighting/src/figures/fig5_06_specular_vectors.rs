//! Fig. 5.6: specular reflection: (a) an ideal mirror, (b) a glossy surface whose reflection spreads about R.
//!
//! (a) The mirror direction R that [`reflect`] computes from L and N: the
//! two angles to N are measured from the vectors and printed, and are equal.
//! (b) Phong's highlight (5.7) as a polar plot: for each viewing direction V
//! in the plane, an arrow as long as [`phong_specular`] returns, for n = 10;
//! the lobe is centred on R, with θ the angle between R and V.
//!
//! `cargo run -p lighting --example fig5_06_specular_vectors` writes
//! `out/lighting/fig5_06_specular_vectors.svg`.

use crate::diagram::{Anchor, Diagram, colour};
use crate::figure::{Figure, FigureOutput};
use crate::optics::reflect;
use crate::phong::phong_specular;
use crate::{Color, Vec3};
use glam::Vec2;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "fig5_06_specular_vectors",
    label: "Fig. 5.6",
    caption: "Specular reflection. (a) An ideal mirror: R = reflect(L, N) makes the same angle \
    with N as L (both measured from the vectors). (b) A glossy surface, Phong's highlight (5.7) \
    with n = 10: each arrow's length is phong_specular for that viewing direction V; the lobe is \
    centred on R and falls off as cos^n θ.",
    render,
};

/// Phong's exponent of panel (b).
pub const SHININESS: f32 = 10.0;

fn xy(v: Vec3) -> Vec2 {
    Vec2::new(v.x, v.y)
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let normal = Vec3::Y;
    let to_light = Vec3::new(-0.7, 0.714_142_8, 0.0).normalize();
    let r = reflect(to_light, normal);
    let angle_l = normal.dot(to_light).acos().to_degrees();
    let angle_r = normal.dot(r).acos().to_degrees();

    let mut a = Diagram::new(
        420.0,
        340.0,
        Vec2::new(-1.2, -0.3),
        Vec2::new(1.2, 1.2),
        30.0,
    );
    a.panel_label("(a) ideal mirror");
    a.surface(-1.2, 1.2, 0.0);
    a.arrow(Vec2::ZERO, xy(normal), colour::NORMAL, "N");
    a.arrow(Vec2::ZERO, xy(to_light), colour::LIGHT, "L");
    a.arrow(Vec2::ZERO, xy(r), colour::REFLECTED, "R");
    a.angle(Vec2::ZERO, xy(normal), xy(to_light), 0.3, colour::LIGHT, "");
    a.angle(Vec2::ZERO, xy(normal), xy(r), 0.36, colour::REFLECTED, "");
    a.text(
        Vec2::new(0.0, -0.24),
        &format!("∠(N, L) = {angle_l:.1}°, ∠(N, R) = {angle_r:.1}°"),
        15.0,
        Anchor::Middle,
        colour::SURFACE,
    );

    let mut b = Diagram::new(
        420.0,
        340.0,
        Vec2::new(-1.2, -0.3),
        Vec2::new(1.2, 1.2),
        30.0,
    );
    b.panel_label(&format!("(b) glossy: Phong, n = {SHININESS:.0}"));
    b.surface(-1.2, 1.2, 0.0);
    b.arrow(Vec2::ZERO, xy(normal) * 0.5, colour::NORMAL, "N");
    b.arrow(Vec2::ZERO, xy(to_light), colour::LIGHT, "L");
    let mut lobe = vec![Vec2::ZERO];
    let mut peak = (0.0, Vec3::ZERO);
    for k in 0..=180 {
        let t = std::f32::consts::PI * k as f32 / 180.0;
        let v = Vec3::new(t.cos(), t.sin(), 0.0);
        let i = phong_specular(Color::ONE, SHININESS, Color::ONE, normal, to_light, v).x;
        if i > peak.0 {
            peak = (i, v);
        }
        lobe.push(xy(v) * i * 1.05);
        if k % 10 == 5 && i > 0.05 {
            b.arrow_styled(
                Vec2::ZERO,
                xy(v) * i * 1.05,
                colour::CONSTRUCTION,
                1.2,
                false,
            );
        }
    }
    lobe.push(Vec2::ZERO);
    b.polyline(&lobe, colour::REFLECTED, 2.5, false);
    b.arrow(Vec2::ZERO, xy(r) * 1.12, colour::REFLECTED, "R");
    // One viewer off the mirror direction, with its angle θ to R.
    let t = 25f32.to_radians();
    let v = Vec3::new(t.cos(), t.sin(), 0.0);
    b.arrow(Vec2::ZERO, xy(v), colour::VIEWER, "V");
    b.angle(Vec2::ZERO, xy(r), xy(v), 0.7, colour::VIEWER, "θ");
    let peak_offset = peak.1.dot(r).clamp(-1.0, 1.0).acos().to_degrees();
    b.text(
        Vec2::new(0.0, -0.24),
        &format!("the lobe peaks {peak_offset:.1}° from R (1° steps)"),
        15.0,
        Anchor::Middle,
        colour::SURFACE,
    );

    let path = out_dir.join("fig5_06_specular_vectors.svg");
    crate::output::write_text(&path, &Diagram::side_by_side(&[a, b]))?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "∠(N, L) = {angle_l:.2}° and ∠(N, R) = {angle_r:.2}°; the lobe peaks {peak_offset:.1}° from R."
        ),
    })
}
