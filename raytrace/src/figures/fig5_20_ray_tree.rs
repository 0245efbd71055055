//! Fig. 5.20: the ray tree of Fig. 5.19's pixel: every ray an edge, every hit a node.
//!
//! The same [`RayNode`] tree as Fig. 5.19 (the same pixel, chosen the same
//! way), laid out as a tree: the root is the eye E, each hit Pk a node (with
//! the same numbers as Fig. 5.19), each edge a ray labelled S (shadow), R
//! (reflected) or T (transmitted) and its weight, the product of the ks and
//! kt factors from the eye that the tracer compares with its threshold.
//! Leaves are the lights a shadow ray reaches (L1, L2), a blocked shadow ray
//! (×) and rays that leave the scene (sky). Whitted's model (5.14) sums the
//! tree bottom-up.
//!
//! `cargo run --release -p raytrace --example fig5_20_ray_tree` writes
//! `out/raytrace/fig5_20_ray_tree.svg`.

use super::fig5_19_ray_spawning::{chosen_pixel, letter, ray_colour};
use crate::ray_tree::{RayKind, RayNode};
use glam::Vec2;
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "fig5_20_ray_tree",
    label: "Fig. 5.20",
    caption: "The ray tree of Fig. 5.19's pixel, from the tracer's own record: nodes are the eye E \
    and the hits Pk (numbered as in Fig. 5.19); edges are rays, S shadow, R reflected, T \
    transmitted, with the weight the tracer gives them; leaves are lights reached (L1, L2), \
    blocked shadow rays (×) and rays into the sky.",
    render,
};

/// A node of the drawing: its label, its depth and the horizontal slot it is centred on.
struct Laid {
    label: String,
    depth: usize,
    x: f32,
    /// The ray that led here (kind, weight), for the edge from the parent.
    edge: Option<(RayKind, f32, &'static str)>,
    parent: Option<usize>,
}

/// Lays out `node`'s result below `parent`: leaves get consecutive slots, inner nodes the mean of their children's.
fn lay_out(
    node: &RayNode,
    parent: Option<usize>,
    depth: usize,
    hits: &mut usize,
    next_leaf: &mut f32,
    out: &mut Vec<Laid>,
) -> f32 {
    let label = match (node.kind, node.hit) {
        (RayKind::Shadow, None) => format!("L{}", node.light.map_or(0, |l| l + 1)),
        (RayKind::Shadow, Some(_)) => "×".to_string(),
        (_, Some(_)) => {
            *hits += 1;
            format!("P{hits}")
        }
        (_, None) => "sky".to_string(),
    };
    let index = out.len();
    out.push(Laid {
        label,
        depth,
        x: 0.0,
        edge: Some((node.kind, node.weight, ray_colour(node))),
        parent,
    });
    let x = if node.children.is_empty() {
        *next_leaf += 1.0;
        *next_leaf - 1.0
    } else {
        let xs: Vec<f32> = node
            .children
            .iter()
            .map(|c| lay_out(c, Some(index), depth + 1, hits, next_leaf, out))
            .collect();
        xs.iter().sum::<f32>() / xs.len() as f32
    };
    out[index].x = x;
    x
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let ((i, j), tree) = chosen_pixel(8)?;
    let mut nodes = vec![Laid {
        label: "E".to_string(),
        depth: 0,
        x: 0.0,
        edge: None,
        parent: None,
    }];
    let mut leaves = 0.0;
    let x = lay_out(&tree, Some(0), 1, &mut 0, &mut leaves, &mut nodes);
    nodes[0].x = x;
    let depth = nodes.iter().map(|n| n.depth).max().unwrap_or(1) as f32;
    let width = (leaves * 70.0).max(500.0);
    let mut d = Diagram::new(
        width,
        120.0 + depth * 90.0,
        Vec2::new(-0.5, -depth),
        Vec2::new(leaves - 0.5, 0.0),
        40.0,
    );
    let at = |n: &Laid| Vec2::new(n.x, -(n.depth as f32));
    for n in &nodes {
        if let (Some(p), Some((kind, weight, stroke))) = (n.parent, n.edge) {
            let (a, b) = (at(&nodes[p]), at(n));
            d.line(a, b, stroke, 2.0, kind == RayKind::Shadow);
            // Near the child's end, so two edges leaving one node keep their labels apart.
            let mid = d.to_px(a.lerp(b, 0.72));
            // Transmitted rays are labelled on their left, the others on their right,
            // so the two rays leaving one hit keep their labels apart.
            let side = if kind == RayKind::Transmitted || b.x < a.x {
                -6.0
            } else {
                6.0
            };
            let anchor = if side > 0.0 {
                Anchor::Start
            } else {
                Anchor::End
            };
            let text = if kind == RayKind::Shadow {
                letter(kind).to_string()
            } else if kind == RayKind::Primary {
                "primary".to_string()
            } else {
                format!("{} {weight:.2}", letter(kind))
            };
            d.text_px(
                mid + Vec2::new(side, 0.0),
                &text,
                14.0,
                anchor,
                stroke,
                true,
            );
        }
    }
    for n in &nodes {
        let p = at(n);
        let inner = !n.label.starts_with('L') && n.label != "×" && n.label != "sky";
        let fill = if inner { "#ffffff" } else { "#f0f0f0" };
        d.circle(p, 0.22, fill, colour::SURFACE, 1.5);
        let c = d.to_px(p) + Vec2::new(0.0, 5.0);
        d.text_px(c, &n.label, 14.0, Anchor::Middle, "#000000", inner);
    }
    d.text_px(
        Vec2::new(10.0, 24.0),
        &format!(
            "pixel ({i}, {j}): {} rays, depth {}",
            tree.count(),
            tree.max_level()
        ),
        15.0,
        Anchor::Start,
        colour::SURFACE,
        false,
    );
    let path = out_dir.join("fig5_20_ray_tree.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Pixel ({i}, {j}): {} rays, the smallest weight {:.3}.",
            tree.count(),
            tree.min_weight()
        ),
    })
}
