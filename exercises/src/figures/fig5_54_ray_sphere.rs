//! Fig. 5.54 (exercise 10): the geometric ray-sphere test: the ray R from P along D, the foot E of the perpendicular from O, and the hit P_i.
//!
//! The lengths are those exercise 10's method computes: a = |PE| = PO·D,
//! b = |OE|, c = |PO|, d = |EP_i| = √d_sqr with d_sqr = r² − (c² − a²); the
//! hit P_i is what [`crate::ex10::ray_sphere`] returns, drawn where the
//! function puts it (and checked to be P + (a − d)·D in the caption's
//! numbers).
//!
//! `cargo run -p exercises --example fig5_54_ray_sphere` writes
//! `out/exercises/fig5_54_ray_sphere.svg`.

use glam::{Vec2, Vec3};
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "exercises",
    name: "fig5_54_ray_sphere",
    label: "Fig. 5.54",
    caption: "Exercise 10, the geometric ray-sphere test: the ray from P along the unit D, the \
    sphere's centre O and radius r; E is the foot of the perpendicular from O, a = |PE|, \
    b = |OE|, c = |PO|, d = |EP_i| = √(r² − (c² − a²)); P_i = ex10::ray_sphere(P, D, O, r).",
    render,
};

fn xy(v: Vec3) -> Vec2 {
    Vec2::new(v.x, v.y)
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let p = Vec3::new(-3.0, -0.6, 0.0);
    let dir = Vec3::new(1.0, 0.12, 0.0).normalize();
    let o = Vec3::new(1.0, 0.5, 0.0);
    let r = 1.4;
    let hit = crate::ex10::ray_sphere(p, dir, o, r).ok_or("the drawn ray meets the sphere")?;
    let po = o - p;
    let a = po.dot(dir);
    let c = po.length();
    let e = p + a * dir;
    let b = (o - e).length();
    let d_len = (r * r - (c * c - a * a)).sqrt();
    let check = (hit - (p + (a - d_len) * dir)).length();

    let mut d = Diagram::new(
        640.0,
        380.0,
        Vec2::new(-3.3, -1.0),
        Vec2::new(2.6, 2.0),
        25.0,
    );
    d.circle(xy(o), r, "#f3f3f3", colour::SURFACE, 2.0);
    d.line(
        xy(p),
        xy(p + (a + d_len + 0.8) * dir),
        colour::CONSTRUCTION,
        1.0,
        true,
    );
    d.arrow(xy(p), xy(p + 0.9 * dir), colour::LIGHT, "D");
    d.line(xy(p), xy(o), colour::CONSTRUCTION, 1.5, false);
    d.line(xy(o), xy(e), colour::NORMAL, 1.5, false);
    d.line(xy(o), xy(hit), colour::CONSTRUCTION, 1.5, false);
    d.line(xy(e), xy(hit), colour::REFLECTED, 3.0, false);
    for (at, name, offset) in [
        (p, "P", Vec2::new(-10.0, 18.0)),
        (o, "O", Vec2::new(8.0, -8.0)),
        (e, "E", Vec2::new(6.0, 20.0)),
        (hit, "P_i", Vec2::new(-8.0, 22.0)),
    ] {
        d.dot(xy(at), colour::SURFACE);
        let q = d.to_px(xy(at)) + offset;
        d.text_px(q, name, 17.0, Anchor::Middle, "#000000", true);
    }
    let mid = |u: Vec3, v: Vec3| xy(u.lerp(v, 0.5));
    d.text(
        mid(p, o) + Vec2::new(0.0, 0.12),
        "c",
        17.0,
        Anchor::Middle,
        colour::CONSTRUCTION,
    );
    d.text(
        mid(o, e) + Vec2::new(0.12, 0.0),
        "b",
        17.0,
        Anchor::Start,
        colour::NORMAL,
    );
    d.text(
        mid(e, hit) + Vec2::new(0.0, -0.22),
        "d",
        17.0,
        Anchor::Middle,
        colour::REFLECTED,
    );
    d.text(
        mid(p, e) + Vec2::new(0.0, -0.22),
        "a",
        17.0,
        Anchor::Middle,
        colour::LIGHT,
    );
    d.text(
        mid(o, hit) + Vec2::new(-0.1, 0.1),
        "r",
        17.0,
        Anchor::End,
        colour::CONSTRUCTION,
    );
    d.text_px(
        Vec2::new(320.0, 370.0),
        &format!("a = {a:.3}, b = {b:.3}, c = {c:.3}, d = {d_len:.3}, r = {r}; |P_i − (P + (a − d)D)| = {check:.1e}"),
        14.0,
        Anchor::Middle,
        colour::SURFACE,
        false,
    );
    let path = out_dir.join("fig5_54_ray_sphere.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "a = {a:.4}, b = {b:.4}, c = {c:.4}, d = {d_len:.4}; the hit is P + (a − d)D to {check:.1e}."
        ),
    })
}
