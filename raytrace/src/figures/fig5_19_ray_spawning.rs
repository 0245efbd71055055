//! Fig. 5.19: the rays one pixel spawns: the primary ray, and at each hit a shadow ray per light, a reflected and a transmitted ray.
//!
//! Not a drawing of the idea but the tracer's own record of a real pixel of
//! Fig. 5.17's scene (`raytrace/assets/glass_and_mirror.json`): the pixel is
//! chosen on a coarse grid as the one whose [`RayNode`] tree, recorded by
//! [`Scene::pixel_ray_tree`](crate::scene::Scene::pixel_ray_tree) with the
//! very decisions the renderer makes, has the most rays (at most
//! [`MAX_RAYS`], so the drawing stays legible) and both a reflected and a
//! transmitted ray. The rays are drawn projected on the vertical plane of
//! the primary ray, the spheres as their outlines in that projection. Each
//! hit is numbered P1, P2, ... in the order the tracer visits them; Fig. 5.20
//! draws the same tree as a tree.
//!
//! `cargo run --release -p raytrace --example fig5_19_ray_spawning` writes
//! `out/raytrace/fig5_19_ray_spawning.svg` and the tree as JSON,
//! `out/raytrace/fig5_19_ray_tree.json`.

use crate::ray_tree::{RayKind, RayNode};
use crate::scene::{ObjectSpec, SceneFile};
use glam::{Vec2, Vec3};
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use lighting::output::write_text;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "fig5_19_ray_spawning",
    label: "Fig. 5.19",
    caption: "The rays one pixel spawns, from the tracer's ray tree of a real pixel of Fig. 5.17's \
    scene, projected on the vertical plane of the primary ray: the primary ray from the eye E, \
    and at each hit Pk the shadow rays S (dashed; grey where blocked), the reflected ray R and \
    the transmitted ray T. Fig. 5.20 is the same tree.",
    render,
};

/// The most rays a chosen pixel's tree may have.
pub const MAX_RAYS: usize = 16;

/// The scene the figure traces.
pub const SCENE: &str = "glass_and_mirror.json";

/// The chosen pixel and its tree: the richest tree (at most [`MAX_RAYS`] rays,
/// with a reflected and a transmitted ray) over every `step`-th pixel.
pub fn chosen_pixel(step: u32) -> Result<((u32, u32), RayNode), Box<dyn Error>> {
    let scene = super::load_scene(SCENE)?;
    let mut best: Option<((u32, u32), RayNode)> = None;
    for j in (step / 2..scene.height).step_by(step as usize) {
        for i in (step / 2..scene.width).step_by(step as usize) {
            let Some(tree) = scene.pixel_ray_tree(i, j) else {
                continue;
            };
            let n = tree.count();
            let both = tree.count_kind(RayKind::Reflected) > 0
                && tree.count_kind(RayKind::Transmitted) > 0;
            if n <= MAX_RAYS && both && best.as_ref().is_none_or(|(_, b)| n > b.count()) {
                best = Some(((i, j), tree));
            }
        }
    }
    best.ok_or_else(|| "no pixel of the scene spawns both a reflected and a transmitted ray".into())
}

/// A label for each hit, P1, P2, ..., in the order the tracer visits the rays (depth first).
pub fn number_hits(node: &RayNode, next: &mut usize, out: &mut Vec<(Vec3, usize)>) {
    if node.kind != RayKind::Shadow
        && let Some(hit) = node.hit
    {
        *next += 1;
        out.push((Vec3::from(hit.point), *next));
    }
    for child in &node.children {
        number_hits(child, next, out);
    }
}

/// The letter the chapter's figure gives a ray of this kind.
pub fn letter(kind: RayKind) -> &'static str {
    match kind {
        RayKind::Primary => "E",
        RayKind::Reflected | RayKind::TotalInternalReflection => "R",
        RayKind::Transmitted => "T",
        RayKind::Shadow => "S",
    }
}

/// The colour a ray of this kind is drawn in.
pub fn ray_colour(node: &RayNode) -> &'static str {
    match node.kind {
        RayKind::Primary => colour::SURFACE,
        RayKind::Reflected | RayKind::TotalInternalReflection => colour::REFLECTED,
        RayKind::Transmitted => colour::HALF,
        RayKind::Shadow if node.hit.is_some() => colour::CONSTRUCTION,
        RayKind::Shadow => colour::LIGHT,
    }
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let ((i, j), tree) = chosen_pixel(8)?;
    let file = SceneFile::parse(
        &std::fs::read_to_string(lighting::output::assets_dir("raytrace")?.join(SCENE))?,
        SCENE,
    )?;
    let eye = Vec3::from(tree.origin);
    let d = Vec3::from(tree.direction);
    let u = Vec3::new(d.x, 0.0, d.z).normalize_or(Vec3::NEG_Z);
    let project = |p: Vec3| Vec2::new((p - eye).dot(u), p.y);
    // The box the drawing shows: every ray's end points.
    let mut ends = vec![project(eye)];
    collect_ends(&tree, &project, &mut ends);
    let (mut min, mut max) = (Vec2::splat(f32::MAX), Vec2::splat(f32::MIN));
    for p in &ends {
        min = min.min(*p);
        max = max.max(*p);
    }
    min.y = min.y.min(-0.2);
    let mut dia = Diagram::new(760.0, 440.0, min - 0.3, max + 0.3, 30.0);
    // The floor (y = 0) and the spheres.
    dia.line(
        Vec2::new(min.x - 0.3, 0.0),
        Vec2::new(max.x + 0.3, 0.0),
        colour::SURFACE,
        2.0,
        false,
    );
    dia.text(
        Vec2::new(min.x, -0.15),
        "floor",
        14.0,
        Anchor::Start,
        colour::SURFACE,
    );
    for object in &file.objects {
        if let ObjectSpec::Sphere {
            center,
            radius,
            material,
        } = object
        {
            let c = project(Vec3::from(*center));
            dia.circle(c, *radius, "#f3f3f3", colour::SURFACE, 1.5);
            let above = c + Vec2::new(0.0, radius + 0.08);
            dia.text(above, material, 14.0, Anchor::Middle, colour::CONSTRUCTION);
        }
    }
    draw_rays(&mut dia, &tree, &project);
    let mut hits = Vec::new();
    number_hits(&tree, &mut 0, &mut hits);
    for (p, k) in &hits {
        dia.dot(project(*p), colour::SURFACE);
        let at = dia.to_px(project(*p)) + Vec2::new(8.0, -8.0);
        dia.text_px(at, &format!("P{k}"), 16.0, Anchor::Start, "#000000", true);
    }
    dia.dot(project(eye), colour::SURFACE);
    let at = dia.to_px(project(eye)) + Vec2::new(-8.0, -8.0);
    dia.text_px(at, "E", 16.0, Anchor::End, "#000000", true);
    dia.text_px(
        Vec2::new(10.0, 430.0),
        &format!(
            "pixel ({i}, {j}): {} rays, {} shadow rays, depth {}",
            tree.count(),
            tree.count_kind(RayKind::Shadow),
            tree.max_level()
        ),
        14.0,
        Anchor::Start,
        colour::SURFACE,
        false,
    );
    let path = out_dir.join("fig5_19_ray_spawning.svg");
    dia.write(&path)?;
    let json = out_dir.join("fig5_19_ray_tree.json");
    write_text(&json, &tree.to_json())?;
    Ok(FigureOutput {
        files: vec![path, json],
        measured: format!(
            "Pixel ({i}, {j}) of {SCENE}: {} rays ({} shadow rays), depth {}.",
            tree.count(),
            tree.count_kind(RayKind::Shadow),
            tree.max_level()
        ),
    })
}

/// Where a ray ends in the drawing: its hit, or a fixed length along it on a miss.
fn ray_end(node: &RayNode) -> Vec3 {
    match node.hit {
        Some(hit) => Vec3::from(hit.point),
        None => {
            let length = if node.kind == RayKind::Shadow {
                1.2
            } else {
                2.5
            };
            Vec3::from(node.origin) + Vec3::from(node.direction) * length
        }
    }
}

/// The projected end points of every ray of the tree.
fn collect_ends(node: &RayNode, project: &dyn Fn(Vec3) -> Vec2, out: &mut Vec<Vec2>) {
    out.push(project(ray_end(node)));
    for child in &node.children {
        collect_ends(child, project, out);
    }
}

/// Draws a ray and, recursively, the rays it spawned.
fn draw_rays(dia: &mut Diagram, node: &RayNode, project: &dyn Fn(Vec3) -> Vec2) {
    let from = project(Vec3::from(node.origin));
    let to = project(ray_end(node));
    let dashed = node.kind == RayKind::Shadow;
    dia.arrow_styled(
        from,
        to,
        ray_colour(node),
        if dashed { 1.5 } else { 2.5 },
        dashed,
    );
    if node.kind != RayKind::Primary {
        let mid = dia.to_px(from.lerp(to, 0.6)) + Vec2::new(6.0, -6.0);
        dia.text_px(
            mid,
            letter(node.kind),
            15.0,
            Anchor::Start,
            ray_colour(node),
            true,
        );
    }
    for child in &node.children {
        draw_rays(dia, child, project);
    }
}
