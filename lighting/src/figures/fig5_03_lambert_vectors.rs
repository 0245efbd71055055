//! Fig. 5.3: Lambert's diffuse reflection at a point A: the normal N, the direction L to the light and the angle α.
//!
//! The vectors are those [`lambert`] is given, and the printed `cos α` and
//! `I_d` are what it returns for them, Eqs. (5.3)-(5.5): the diagram is the
//! method's input and output, not a drawing of it. Beside it, `I_d` against
//! α over 0°..180° from the same function: the cosine law and the clamp at
//! 90° (a light behind the surface adds nothing).
//!
//! `cargo run -p lighting --example fig5_03_lambert_vectors` writes
//! `out/lighting/fig5_03_lambert_vectors.svg`.

use crate::diagram::{Anchor, Diagram, colour};
use crate::figure::{Figure, FigureOutput};
use crate::lambert::lambert;
use crate::{Color, Vec3};
use glam::Vec2;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "fig5_03_lambert_vectors",
    label: "Fig. 5.3",
    caption: "Lambert's diffuse reflection, Eqs. (5.3)-(5.5): (a) at the point A the normal N and \
    the direction L to the light make the angle α; the numbers are what lighting::lambert returns \
    for these vectors. (b) The diffuse intensity I_d = K_d·I_e·max(0, cos α) against α, from the \
    same function: it falls as cos α and is 0 past 90°.",
    render,
};

/// The angle of the light from the normal, in degrees.
pub const ALPHA_DEGREES: f32 = 40.0;

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let normal = Vec3::Y;
    let alpha = ALPHA_DEGREES.to_radians();
    let to_light = Vec3::new(-alpha.sin(), alpha.cos(), 0.0);
    let k_d = Color::splat(0.8);
    let i_e = Color::ONE;
    let i_d = lambert(k_d, i_e, normal, to_light).x;
    let cos_alpha = i_d / (k_d.x * i_e.x);

    // (a) the vectors at A.
    let mut a = Diagram::new(
        420.0,
        360.0,
        Vec2::new(-1.2, -0.3),
        Vec2::new(1.2, 1.25),
        30.0,
    );
    a.panel_label("(a) the vectors at A");
    a.surface(-1.2, 1.2, 0.0);
    let n = Vec2::new(normal.x, normal.y);
    let l = Vec2::new(to_light.x, to_light.y);
    a.arrow(Vec2::ZERO, n, colour::NORMAL, "N");
    a.arrow(Vec2::ZERO, l, colour::LIGHT, "L");
    a.angle(Vec2::ZERO, n, l, 0.35, colour::SURFACE, "α");
    a.dot(Vec2::ZERO, colour::SURFACE);
    a.text(
        Vec2::new(0.05, -0.2),
        "A",
        18.0,
        Anchor::Start,
        colour::SURFACE,
    );
    a.text(
        Vec2::new(-1.15, 1.2),
        &format!("α = {ALPHA_DEGREES:.0}°, cos α = N·L = {cos_alpha:.3}"),
        15.0,
        Anchor::Start,
        colour::SURFACE,
    );
    a.text(
        Vec2::new(-1.15, 1.06),
        &format!("I_d = K_d·I_e·cos α = {i_d:.3}"),
        15.0,
        Anchor::Start,
        colour::SURFACE,
    );

    // (b) I_d against α, from the same function.
    let mut b = Diagram::new(
        420.0,
        360.0,
        Vec2::new(0.0, 0.0),
        Vec2::new(180.0, 100.0),
        50.0,
    );
    b.panel_label("(b) I_d against α");
    let curve: Vec<Vec2> = (0..=180)
        .map(|deg| {
            let t = (deg as f32).to_radians();
            let l = Vec3::new(-t.sin(), t.cos(), 0.0);
            Vec2::new(deg as f32, 100.0 * lambert(k_d, i_e, normal, l).x / k_d.x)
        })
        .collect();
    b.line(
        Vec2::ZERO,
        Vec2::new(180.0, 0.0),
        colour::SURFACE,
        1.5,
        false,
    );
    b.line(
        Vec2::ZERO,
        Vec2::new(0.0, 100.0),
        colour::SURFACE,
        1.5,
        false,
    );
    for deg in [0, 45, 90, 135, 180] {
        let x = deg as f32;
        b.line(
            Vec2::new(x, 0.0),
            Vec2::new(x, -2.0),
            colour::SURFACE,
            1.0,
            false,
        );
        b.text(
            Vec2::new(x, -9.0),
            &format!("{deg}°"),
            14.0,
            Anchor::Middle,
            colour::SURFACE,
        );
    }
    for (v, label) in [(0.0, "0"), (50.0, "0.5"), (100.0, "1")] {
        b.text(
            Vec2::new(-4.0, v - 1.5),
            label,
            14.0,
            Anchor::End,
            colour::SURFACE,
        );
    }
    b.polyline(&curve, colour::LIGHT, 2.5, false);
    b.text(
        Vec2::new(95.0, 75.0),
        "I_d / (K_d·I_e)",
        15.0,
        Anchor::Start,
        colour::LIGHT,
    );
    b.dot(Vec2::new(ALPHA_DEGREES, 100.0 * cos_alpha), colour::LIGHT);
    b.text(
        Vec2::new(90.0, -16.0),
        "α",
        16.0,
        Anchor::Middle,
        colour::SURFACE,
    );

    let path = out_dir.join("fig5_03_lambert_vectors.svg");
    crate::output::write_text(&path, &Diagram::side_by_side(&[a, b]))?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!("At α = {ALPHA_DEGREES:.0}° lambert returns cos α = {cos_alpha:.4}."),
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_diagram_writes_one_svg_with_both_panel_labels() {
        let dir = std::env::temp_dir().join(format!("fig5_03_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let out = super::render(&dir).unwrap();
        let svg = std::fs::read_to_string(&out.files[0]).unwrap();
        assert!(svg.contains("(a) the vectors at A") && svg.contains("(b) I_d against α"));
        assert!(
            out.measured.contains("0.7660"),
            "cos 40° = 0.7660: {}",
            out.measured
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
