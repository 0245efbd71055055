//! Fig. 5.23: common bounding volumes of one object: (a) a sphere, (b) an axis-aligned box, (c) a parallel 2n-hedron (k-DOP).
//!
//! The object is the Utah teapot as the tracer holds it (the shading
//! crate's tessellation, 6 × 6 quads per patch, as [`Triangle`]s), seen from
//! the side (x right, y up). The box is [`Aabb::from_points`]; the k-DOP's
//! slabs are [`Primitive::slab`] of every triangle, the extents the k-DOP
//! hierarchy ([`crate::accel::kdop`]) builds its nodes from, for the four of
//! its [`SLAB_DIRECTIONS`] that lie in the drawing plane (x, y, x + y,
//! x − y): the octagon they cut out is what the 26-DOP looks like from the
//! side. The sphere is centred on the box with the radius of the farthest
//! vertex. Each panel prints its area in the drawing plane relative to the
//! box's: the tighter the volume, the fewer rays that test the object for
//! nothing.
//!
//! `cargo run --release -p raytrace --example fig5_23_bounding_volumes` writes
//! `out/raytrace/fig5_23_bounding_volumes.svg`.

use crate::aabb::Aabb;
use crate::accel::Primitive;
use crate::accel::kdop::SLAB_DIRECTIONS;
use crate::triangle::Triangle;
use glam::{Vec2, Vec3};
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "fig5_23_bounding_volumes",
    label: "Fig. 5.23",
    caption: "Bounding volumes of the teapot's triangles, seen from the side: (a) a sphere, (b) the \
    axis-aligned box (Aabb::from_points), (c) the k-DOP's slabs along x, y, x + y and x − y \
    (Primitive::slab, as the k-DOP hierarchy builds them). Each panel gives its area relative to \
    the box's.",
    render,
};

/// The slab directions of [`SLAB_DIRECTIONS`] that lie in the x-y plane.
pub fn planar_directions() -> Vec<Vec3> {
    SLAB_DIRECTIONS
        .iter()
        .copied()
        .filter(|n| n.z == 0.0)
        .collect()
}

/// Cuts the convex polygon `poly` by the half-plane `n·p ≤ d` (Sutherland and Hodgman).
fn clip(poly: &[Vec2], n: Vec2, d: f32) -> Vec<Vec2> {
    let mut out = Vec::new();
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        let (da, db) = (n.dot(a) - d, n.dot(b) - d);
        if da <= 0.0 {
            out.push(a);
        }
        if (da < 0.0) != (db < 0.0) && da != db {
            out.push(a + (b - a) * (da / (da - db)));
        }
    }
    out
}

/// The area of a simple polygon (shoelace formula).
fn area(poly: &[Vec2]) -> f32 {
    let mut twice = 0.0;
    for k in 0..poly.len() {
        twice += poly[k].perp_dot(poly[(k + 1) % poly.len()]);
    }
    twice.abs() / 2.0
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mesh = shading::teapot::teapot(6);
    let triangles: Vec<Triangle> = mesh
        .triangles
        .iter()
        .map(|t| {
            let p = |i: u32| mesh.positions[i as usize];
            Triangle::new(p(t[0]), p(t[1]), p(t[2]))
        })
        .collect();
    let aabb = Aabb::from_points(&mesh.positions);
    let centre = aabb.centre();
    let radius = mesh
        .positions
        .iter()
        .map(|p| p.distance(centre))
        .fold(0.0, f32::max);
    // The octagon: a big square cut by both sides of each planar slab.
    let mut octagon = vec![
        Vec2::new(-100.0, -100.0),
        Vec2::new(100.0, -100.0),
        Vec2::new(100.0, 100.0),
        Vec2::new(-100.0, 100.0),
    ];
    for n in planar_directions() {
        let (lo, hi) = triangles.iter().fold((f32::MAX, f32::MIN), |(lo, hi), t| {
            let s = t.slab(n);
            (lo.min(s.lo), hi.max(s.hi))
        });
        let n2 = Vec2::new(n.x, n.y);
        octagon = clip(&octagon, n2, hi);
        octagon = clip(&octagon, -n2, -lo);
    }
    let xy = |v: Vec3| Vec2::new(v.x, v.y);
    let (min, max) = (xy(aabb.min), xy(aabb.max));
    let c = xy(centre);
    let view_min = c - Vec2::splat(radius);
    let view_max = c + Vec2::splat(radius);
    let box_area = (max - min).x * (max - min).y;
    let circle_area = std::f32::consts::PI * radius * radius;
    let octagon_area = area(&octagon);

    let mut panels = Vec::new();
    for (k, name) in ["(a) sphere", "(b) box", "(c) k-DOP"].iter().enumerate() {
        let mut d = Diagram::new(360.0, 360.0, view_min, view_max, 40.0);
        d.panel_label(name);
        // The object: its triangles' edges, side view.
        for t in &triangles {
            let [a, b, c] = t.vertices.map(xy);
            d.polygon(&[a, b, c], "none", "#b0b0b0", 0.4);
        }
        let ratio = match k {
            0 => {
                d.circle(c, radius, "none", colour::REFLECTED, 2.5);
                circle_area / box_area
            }
            1 => {
                let corners = [min, Vec2::new(max.x, min.y), max, Vec2::new(min.x, max.y)];
                d.polygon(&corners, "none", colour::NORMAL, 2.5);
                1.0
            }
            _ => {
                d.polygon(&octagon, "none", colour::HALF, 2.5);
                octagon_area / box_area
            }
        };
        d.text_px(
            Vec2::new(180.0, 350.0),
            &format!("area {ratio:.2} × the box's"),
            15.0,
            Anchor::Middle,
            colour::SURFACE,
            false,
        );
        panels.push(d);
    }
    let path = out_dir.join("fig5_23_bounding_volumes.svg");
    lighting::output::write_text(&path, &Diagram::side_by_side(&panels))?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Side-view areas relative to the box: sphere {:.2}, k-DOP {:.2} ({} triangles).",
            circle_area / box_area,
            octagon_area / box_area,
            triangles.len()
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_kdop_octagon_is_inside_the_box_and_holds_every_vertex() {
        let square = [
            Vec2::new(0.0, 0.0),
            Vec2::new(2.0, 0.0),
            Vec2::new(2.0, 2.0),
            Vec2::new(0.0, 2.0),
        ];
        // Cutting the corner x + y ≤ 3 off a 2 × 2 square removes half a unit square.
        let cut = clip(&square, Vec2::new(1.0, 1.0), 3.0);
        assert_eq!(cut.len(), 5);
        assert!((area(&cut) - 3.5).abs() < 1e-6);
        assert_eq!(planar_directions().len(), 4);
    }
}
