//! Fig. 5.42: a triangle strip and a triangle fan, each drawn with the order in which its
//! vertices are sent, as the crate's own stripifier ([`stripify`]) sends them.
//!
//! Panel (a) is a row of four quads (eight triangles, each quad cut on the
//! same diagonal), panel (b) five triangles around one vertex, as around a
//! pole. Nothing is laid out by hand: [`stripify`] turns each mesh into
//! strips and fans, and the figure numbers every vertex `V1 V2 …` in the
//! order the object sends it, joins consecutive ones by arrows, and writes
//! in each triangle `k` the k-th triangle the object draws
//! ([`Strip::triangles`]): `V_k V_(k+1) V_(k+2)` in a strip (every other one
//! read swapped to keep the winding), `V1 V_(k+1) V_(k+2)` in a fan. Under
//! each panel: the vertices sent and the triangles drawn, `m + 2` against a
//! triangle list's `3m`.
//!
//! `cargo run --release -p realtime --example fig5_42_strips_and_fans` writes
//! `out/realtime/fig5_42_strips_and_fans.svg`.

use crate::strips::{Strip, Stripification, stripify};
use glam::{Vec2, Vec3};
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use shading::mesh::Mesh;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "fig5_42_strips_and_fans",
    label: "Fig. 5.42",
    caption: "A triangle strip (a) and a triangle fan (b) as realtime::strips::stripify sends \
    them: the vertices numbered in the order sent (arrows), each triangle numbered in the order \
    drawn. A strip's triangle k is V_k V_(k+1) V_(k+2), a fan's V1 V_(k+1) V_(k+2): m triangles \
    cost m + 2 vertices instead of a list's 3m.",
    render,
};

/// Panel (a)'s mesh: a row of `quads` unit quads in the plane z = 0, each cut on the same diagonal.
///
/// Vertex `i` is `(i, 0)` on the bottom row and `quads + 1 + i` is `(i, 1)` on the top row.
pub fn quad_row(quads: u32) -> Mesh {
    let n = quads + 1;
    let positions = (0..2)
        .flat_map(|y| (0..n).map(move |x| Vec3::new(x as f32, y as f32, 0.0)))
        .collect();
    let triangles = (0..quads)
        .flat_map(|x| {
            let (a, b, c, d) = (x, x + 1, n + x + 1, n + x);
            [[a, b, c], [a, c, d]]
        })
        .collect();
    Mesh::from_triangles(positions, triangles)
}

/// Panel (b)'s mesh: `triangles` triangles around the vertex 0 at the origin, their outer
/// vertices on a half circle of radius 2 (an open fan, counter-clockwise).
pub fn half_fan(triangles: u32) -> Mesh {
    let mut positions = vec![Vec3::ZERO];
    for k in 0..=triangles {
        let a = std::f32::consts::PI * k as f32 / triangles as f32;
        positions.push(Vec3::new(2.0 * a.cos(), 2.0 * a.sin(), 0.0));
    }
    let triangles = (1..=triangles).map(|k| [0, k, k + 1]).collect();
    Mesh::from_triangles(positions, triangles)
}

/// The fill of the object `k` of a panel (one object expected; more get other tints).
const FILLS: [&str; 3] = ["#dbe7f5", "#f5e3c8", "#dff0dc"];

/// Draws one panel: the mesh's triangles as `strips` sends them, numbered.
fn panel(mesh: &Mesh, strips: &Stripification, label: &str) -> Diagram {
    let points: Vec<Vec2> = mesh.positions.iter().map(|p| p.truncate()).collect();
    let min = points.iter().copied().fold(Vec2::INFINITY, Vec2::min);
    let max = points.iter().copied().fold(Vec2::NEG_INFINITY, Vec2::max);
    let centre = 0.5 * (min + max);
    let mut d = Diagram::new(560.0, 380.0, min, max, 80.0);
    d.panel_label(label);
    let at = |v: u32| points[v as usize];
    for (k, strip) in strips.strips.iter().enumerate() {
        for (t, tri) in strip.triangles().iter().enumerate() {
            let corners = tri.map(at);
            d.polygon(&corners, FILLS[k % FILLS.len()], colour::SURFACE, 2.0);
            let middle = (corners[0] + corners[1] + corners[2]) / 3.0;
            let px = d.to_px(middle);
            d.text_px(
                px + Vec2::new(0.0, 6.0),
                &format!("{}", t + 1),
                17.0,
                Anchor::Middle,
                colour::HALF,
                true,
            );
        }
    }
    for strip in &strips.strips {
        draw_order(&mut d, strip, &points, centre);
    }
    let m = strips.triangles().len();
    let sent = strips.vertices_sent();
    let kinds: Vec<&str> = strips.strips.iter().map(|s| s.kind.keyword()).collect();
    d.text_px(
        Vec2::new(10.0, 366.0),
        &format!(
            "{} ({}): {sent} vertices for {m} triangles, {:.2} per triangle (a list: {})",
            kinds.join(" + "),
            strips.objects(),
            strips.per_triangle(),
            3 * m
        ),
        15.0,
        Anchor::Start,
        colour::SURFACE,
        false,
    );
    d
}

/// The order `strip` sends its vertices: `V1 V2 …` at the vertices (a vertex sent twice gets
/// both numbers) and an arrow from each to the next.
fn draw_order(d: &mut Diagram, strip: &Strip, points: &[Vec2], centre: Vec2) {
    let seq = &strip.indices;
    for pair in seq.windows(2) {
        let (a, b) = (points[pair[0] as usize], points[pair[1] as usize]);
        if a == b {
            continue;
        }
        // Shorten the arrow so that its head stops short of the vertex's dot.
        let gap = 14.0 / d.scale();
        let dir = (b - a).normalize();
        d.arrow_styled(a + dir * gap, b - dir * gap, colour::LIGHT, 2.0, true);
    }
    let mut labels: Vec<(u32, Vec<usize>)> = Vec::new();
    for (k, &v) in seq.iter().enumerate() {
        match labels.iter_mut().find(|(w, _)| *w == v) {
            Some((_, ks)) => ks.push(k + 1),
            None => labels.push((v, vec![k + 1])),
        }
    }
    for (v, ks) in labels {
        let p = points[v as usize];
        d.dot(p, colour::NORMAL);
        // The label goes outwards from the mesh's centre (downwards for a vertex at the centre).
        let out = (p - centre).try_normalize().unwrap_or(Vec2::NEG_Y);
        let px = d.to_px(p) + Vec2::new(out.x, -out.y) * 26.0 + Vec2::new(0.0, 6.0);
        let names: Vec<String> = ks.iter().map(|k| format!("V{k}")).collect();
        d.text_px(
            px,
            &names.join(","),
            17.0,
            Anchor::Middle,
            colour::NORMAL,
            true,
        );
    }
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let row = quad_row(4);
    let fan = half_fan(5);
    let (row_strips, fan_strips) = (stripify(&row), stripify(&fan));
    let panels = [
        panel(&row, &row_strips, "(a) triangle strip: 4 quads"),
        panel(&fan, &fan_strips, "(b) triangle fan: 5 triangles"),
    ];
    let path = out_dir.join("fig5_42_strips_and_fans.svg");
    lighting::output::write_text(&path, &Diagram::side_by_side(&panels))?;
    let describe = |s: &Stripification| {
        let kinds: Vec<&str> = s.strips.iter().map(|o| o.kind.keyword()).collect();
        format!(
            "{} triangles as {} object(s) ({}), {} vertices sent, {:.2} per triangle",
            s.triangles().len(),
            s.objects(),
            kinds.join(", "),
            s.vertices_sent(),
            s.per_triangle()
        )
    };
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "(a) {}; (b) {}; a triangle list sends 3 per triangle.",
            describe(&row_strips),
            describe(&fan_strips)
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::strips::StripKind;

    #[test]
    fn the_row_of_quads_is_one_strip_and_the_half_fan_one_fan_each_sending_m_plus_2() {
        let row = stripify(&quad_row(4));
        assert_eq!(row.objects(), 1);
        assert_eq!(row.strips[0].kind, StripKind::Strip);
        assert_eq!((row.triangles().len(), row.vertices_sent()), (8, 10));
        let fan = stripify(&half_fan(5));
        assert_eq!(fan.objects(), 1);
        assert_eq!(fan.strips[0].kind, StripKind::Fan);
        assert_eq!(fan.strips[0].indices[0], 0, "the fan starts at its centre");
        assert_eq!((fan.triangles().len(), fan.vertices_sent()), (5, 7));
    }
}
