//! Fig. 5.15: Phong shading interpolates normals: between the vertices P_A and P_B, the points P1, P2, P3 get normals interpolated from theirs.
//!
//! The same cross-section as Fig. 5.13(a): P_A and P_B are two vertices of
//! the profile, with the vertex normals [`vertex_normals`] gives them. At
//! P1, P2, P3 (a quarter, half and three quarters of the way) the normal is
//! the linear interpolation of the two, renormalised, as the fragment
//! function of Phong shading does; the face normal (grey) that flat shading
//! would use everywhere on the segment is drawn beside them, and the angles
//! between neighbouring normals are printed.
//!
//! `cargo run -p shading --example fig5_15_normal_interpolation` writes
//! `out/shading/fig5_15_normal_interpolation.svg`.

use super::fig5_13_gouraud_diagram::{PROFILE, profile_normals};
use glam::{Vec2, Vec3};
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "shading",
    name: "fig5_15_normal_interpolation",
    label: "Fig. 5.15",
    caption: "Phong shading interpolates normals: the vertex normals at P_A and P_B (blue, from \
    shading::vertex_normals) are interpolated linearly and renormalised at P1, P2, P3 (red); the \
    grey arrow is the face normal flat shading would use on the whole segment.",
    render,
};

fn xy(v: Vec3) -> Vec2 {
    Vec2::new(v.x, v.y)
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let normals = profile_normals();
    let pts: Vec<Vec2> = PROFILE.iter().map(|&(x, y)| Vec2::new(x, y)).collect();
    let (k_a, k_b) = (1, 2);
    let (pa, pb) = (pts[k_a], pts[k_b]);
    let (na, nb) = (normals[k_a], normals[k_b]);
    let mut d = Diagram::new(
        620.0,
        400.0,
        Vec2::new(-1.9, 0.3),
        Vec2::new(0.6, 1.95),
        30.0,
    );
    d.polyline(&pts, colour::CONSTRUCTION, 1.5, false);
    d.line(pa, pb, colour::SURFACE, 3.0, false);
    let edge = pb - pa;
    let face = Vec2::new(-edge.y, edge.x).normalize();
    let mid = 0.5 * (pa + pb);
    d.arrow_styled(mid, mid + 0.7 * face, colour::CONSTRUCTION, 2.0, true);
    d.arrow(pa, pa + 0.8 * xy(na), colour::NORMAL, "N_A");
    d.arrow(pb, pb + 0.8 * xy(nb), colour::NORMAL, "N_B");
    let mut previous = na;
    let mut steps = Vec::new();
    for (k, f) in [0.25f32, 0.5, 0.75].into_iter().enumerate() {
        let p = pa.lerp(pb, f);
        let n = na.lerp(nb, f).normalize();
        steps.push(previous.angle_between(n).to_degrees());
        previous = n;
        d.arrow(p, p + 0.8 * xy(n), colour::REFLECTED, "");
        d.dot(p, colour::REFLECTED);
        let below = p - 0.14 * face;
        d.text(
            below,
            &format!("P{}", k + 1),
            16.0,
            Anchor::Middle,
            colour::REFLECTED,
        );
    }
    steps.push(previous.angle_between(nb).to_degrees());
    for (p, name) in [(pa, "P_A"), (pb, "P_B")] {
        d.dot(p, colour::SURFACE);
        d.text(p - 0.16 * face, name, 16.0, Anchor::Middle, colour::SURFACE);
    }
    let text = format!(
        "angles between neighbouring normals: {}",
        steps
            .iter()
            .map(|a| format!("{a:.1}°"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    d.text_px(
        Vec2::new(310.0, 390.0),
        &text,
        15.0,
        Anchor::Middle,
        colour::SURFACE,
        false,
    );
    let path = out_dir.join("fig5_15_normal_interpolation.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "From N_A to N_B in four steps of {}.",
            steps
                .iter()
                .map(|a| format!("{a:.2}°"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    })
}
