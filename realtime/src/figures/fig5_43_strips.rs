//! Fig. 5.43 with our own models: the bunny and the low-poly teapot as strips, fans and lone
//! triangles, each object in its own colour, with the chapter's counts.
//!
//! Strips get pale random colours, fans are drawn in shades of white and lone triangles in
//! dark red, so a student can see where the stripifier found long runs (the teapot's regular
//! rows) and where it gave up (the bunny's irregular spots). The measured line gives the
//! chapter's three numbers for each mesh: triangles, vertices sent and objects, and the two
//! ratios the chapter quotes (about 2/5 of the vertices, about 1/9 of the objects).
//!
//! `cargo run --release -p realtime --example fig5_43_strips` writes
//! `out/realtime/fig5_43_strips.png`.

use super::{model_camera, render_image, side_by_side};
use crate::lod::LodChain;
use crate::pipeline::{LodMode, Settings};
use crate::scene::{Scene, normalised};
use crate::strips::{CHAPTER_EXAMPLE, StripKind, stripify};
use glam::Vec3;
use lighting::figure::{Figure, FigureOutput};
use lighting::random::SplitMix64;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "fig5_43_strips",
    label: "Fig. 5.43",
    caption: "The bunny and the low-poly teapot sent as triangle strips (pale colours, one per \
    strip), fans (white and grey) and lone triangles (dark red), from the greedy stripifier. \
    The teapot's regular rows become long strips; the bunny's irregular mesh needs many \
    short ones.",
    render,
};

/// Writes the PNG into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut images = Vec::new();
    let mut measured = Vec::new();
    for name in super::MESHES {
        let input = super::load_mesh(name)?;
        let mesh = normalised(&input.mesh);
        let strips = stripify(&mesh);
        // One colour per object, painted on its triangles.
        let mut random = SplitMix64::new(43);
        let mut face_colors = vec![Vec3::ONE; mesh.triangle_count()];
        let index: std::collections::HashMap<[u32; 3], usize> = mesh
            .triangles
            .iter()
            .enumerate()
            .map(|(t, &tri)| (crate::strips::canonical(tri), t))
            .collect();
        for s in &strips.strips {
            let color = if s.indices.len() == 3 {
                Vec3::new(0.45, 0.05, 0.05)
            } else if s.kind == StripKind::Fan {
                Vec3::splat(0.55 + 0.45 * random.next_f32())
            } else {
                crate::scene::tint(random.next_f32()) * (0.8 + 0.4 * random.next_f32())
            };
            for t in s.triangles() {
                face_colors[index[&crate::strips::canonical(t)]] = color;
            }
        }
        let mut chain = LodChain::single(&mesh);
        chain.levels[0].face_colors = Some(face_colors);
        let mut scene = Scene::single(name, chain);
        scene.objects[0].color = Vec3::ONE;
        let settings = Settings {
            lod: LodMode::Off,
            back_face_culling: false,
            ..Settings::default()
        };
        images.push(render_image(&scene, &model_camera(2.0, 1.0), &settings, 480, 480).0);
        let c = strips.as_chapter_example();
        let (long, fans, lone) = strips.kinds();
        measured.push(format!(
            "{name}: {} triangles sent as {} vertices in {} objects ({long} strips, {fans} fans, \
             {lone} lone triangles, {} swaps), {:.3} vertices per triangle, {:.2} of a list's \
             vertices, one object per {:.1} triangles",
            c.triangles,
            c.vertices_sent,
            c.objects,
            strips.swaps(),
            c.per_triangle(),
            c.vertex_ratio(),
            1.0 / c.object_ratio()
        ));
    }
    let path = super::write_png(out_dir, "fig5_43_strips.png", &side_by_side(&images, 2, 6))?;
    let chapter = CHAPTER_EXAMPLE;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "{}. The chapter's example: {} triangles, {} vertices, {} objects: {:.3} per \
             triangle, {:.2} of a list's vertices, one object per {:.1} triangles.",
            measured.join("; "),
            chapter.triangles,
            chapter.vertices_sent,
            chapter.objects,
            chapter.per_triangle(),
            chapter.vertex_ratio(),
            1.0 / chapter.object_ratio()
        ),
    })
}
