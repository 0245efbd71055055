//! Fig. 5.37: the geometry of a form factor: two patches, a small piece dA of each, their normals, the line r between them and its angles θ_i, θ_j to the normals.
//!
//! The patches are [`Patch`]es of a room's corner, a floor (patch i) and a
//! wall (patch j) that meet along an edge, seen along that edge, with dA_i
//! and dA_j chosen in the plane of the drawing so the angles are true. The
//! normals are [`Patch::normal`]; the printed numbers are the integrand
//! `cos θ_i cos θ_j / (π r²)` of the form factor at these two points,
//! computed from the drawn vectors, and the whole F_ij from the closed form
//! [`rectangles`], with F_ji = F_ij·A_i/A_j by reciprocity.
//!
//! `cargo run -p radiosity --example fig5_37_form_factor_geometry` writes
//! `out/radiosity/fig5_37_form_factor_geometry.svg`.

use crate::form_factor::analytic::rectangles;
use crate::patch::Patch;
use glam::{DVec3, Vec2};
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "radiosity",
    name: "fig5_37_form_factor_geometry",
    label: "Fig. 5.37",
    caption: "The geometry of a form factor: a floor patch i and a wall patch j seen along their \
    common edge; dA_i and dA_j with their normals N_i, N_j (Patch::normal), the line r between \
    them and its angles θ_i, θ_j. The integrand cos θ_i cos θ_j / (π r²) at these points and \
    the whole F_ij (closed form) are printed.",
    render,
};

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let quad = |v: [DVec3; 4]| Patch::new(v.to_vec(), DVec3::ZERO, DVec3::ZERO);
    // Floor z = 0 (faces +z) and wall x = 0 (faces +x), both 1 × 1.
    let floor = quad([DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y]);
    let wall = quad([DVec3::ZERO, DVec3::Y, DVec3::new(0.0, 1.0, 1.0), DVec3::Z]);
    let (n_i, n_j) = (floor.normal(), wall.normal());
    let da_i = DVec3::new(0.65, 0.5, 0.0);
    let da_j = DVec3::new(0.0, 0.5, 0.6);
    let r = da_j - da_i;
    let dist = r.length();
    let cos_i = n_i.dot(r) / dist;
    let cos_j = -n_j.dot(r) / dist;
    let kernel = cos_i * cos_j / (std::f64::consts::PI * dist * dist);
    let f_ij = rectangles(&floor, &wall);
    let f_ji = f_ij * floor.area() / wall.area();

    // The drawing plane is x (right) and z (up).
    let p = |v: DVec3| Vec2::new(v.x as f32, v.z as f32);
    let mut d = Diagram::new(
        560.0,
        470.0,
        Vec2::new(-0.25, -0.2),
        Vec2::new(1.25, 1.2),
        30.0,
    );
    d.line(p(DVec3::ZERO), p(DVec3::X), colour::SURFACE, 5.0, false);
    d.line(p(DVec3::ZERO), p(DVec3::Z), colour::SURFACE, 5.0, false);
    d.text(
        p(DVec3::new(0.3, 0.0, -0.09)),
        "patch i (A_i)",
        15.0,
        Anchor::Middle,
        colour::SURFACE,
    );
    d.text(
        p(DVec3::new(-0.04, 0.0, 0.95)),
        "patch j",
        15.0,
        Anchor::End,
        colour::SURFACE,
    );
    d.text(
        p(DVec3::new(-0.04, 0.0, 0.87)),
        "(A_j)",
        15.0,
        Anchor::End,
        colour::SURFACE,
    );
    let (a, b) = (p(da_i), p(da_j));
    d.line(a, b, colour::LIGHT, 2.0, false);
    d.text(
        a.lerp(b, 0.5) + Vec2::new(0.04, 0.05),
        "r",
        18.0,
        Anchor::Start,
        colour::LIGHT,
    );
    let (ni, nj) = (p(n_i) * 0.45, p(n_j) * 0.45);
    d.arrow(a, a + ni, colour::NORMAL, "N_i");
    d.arrow(b, b + nj, colour::NORMAL, "N_j");
    d.angle(a, ni, b - a, 0.16, colour::HALF, "θ_i");
    d.angle(b, nj, a - b, 0.16, colour::HALF, "θ_j");
    for (at, name, dx) in [(a, "dA_i", 0.0), (b, "dA_j", -0.04)] {
        let across = if dx == 0.0 {
            Vec2::new(0.05, 0.0)
        } else {
            Vec2::new(0.0, 0.05)
        };
        d.line(at - across, at + across, colour::REFLECTED, 7.0, false);
        let anchor = if dx == 0.0 {
            Anchor::Middle
        } else {
            Anchor::End
        };
        let off = if dx == 0.0 {
            Vec2::new(0.0, -0.09)
        } else {
            Vec2::new(-0.05, -0.02)
        };
        d.text(at + off, name, 16.0, anchor, colour::REFLECTED);
    }
    d.text_px(
        Vec2::new(280.0, 440.0),
        &format!(
            "θ_i = {:.1}°, θ_j = {:.1}°, r = {dist:.3}: cos θ_i cos θ_j / (π r²) = {kernel:.4}",
            cos_i.acos().to_degrees(),
            cos_j.acos().to_degrees()
        ),
        14.0,
        Anchor::Middle,
        colour::SURFACE,
        false,
    );
    d.text_px(
        Vec2::new(280.0, 462.0),
        &format!("F_ij = {f_ij:.4} (closed form), F_ji = F_ij·A_i/A_j = {f_ji:.4}"),
        14.0,
        Anchor::Middle,
        colour::SURFACE,
        false,
    );
    let path = out_dir.join("fig5_37_form_factor_geometry.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!("The integrand at dA_i, dA_j is {kernel:.5}; F_ij = {f_ij:.6}."),
    })
}
