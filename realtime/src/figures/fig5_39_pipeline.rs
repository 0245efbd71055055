//! Fig. 5.39: the graphics pipeline, drawn from the stage list of [`crate::pipeline`], with one
//! measured frame's counters and times under each stage.
//!
//! The frame is a 6 × 6 field of bunnies (each at the level of detail its
//! projected error allows) at 640 × 480, seen from one end: stage 1 drops
//! the bunnies outside the view and picks levels, stage 2 the back faces,
//! stage 3 writes the G-buffer, stage 4 lights it, stage 5 encodes it.
//!
//! `cargo run --release -p realtime --example fig5_39_pipeline` writes
//! `out/realtime/fig5_39_pipeline.svg`.

use crate::lod::LodChain;
use crate::pipeline;
use crate::pipeline::{Frame, Settings};
use crate::scene::{Scene, normalised};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "fig5_39_pipeline",
    label: "Fig. 5.39",
    caption: "The five stages of the graphics pipeline as the crate runs them, generated from \
    its stage list: the chapter's work per stage (black), what the code does there (green), \
    and one frame's counts and times (red). Stage 1 is the application's; stages 2-5 are \
    what a graphics API manages.",
    render,
};

/// The scene of the figure and of exercise 17: a 6 × 6 field of bunnies seen from one end.
pub fn pipeline_scene() -> Result<(Scene, shading::camera::Camera), Box<dyn Error>> {
    let bunny = super::load_mesh("bunny")?;
    let chain = LodChain::build(
        &normalised(&bunny.mesh),
        &[1.0, 0.25, 0.0625],
        &crate::collapse::QuadricCollapse::PLACED,
    );
    let scene = Scene::field("bunny", chain, 6, 6, 0.8, 5);
    let camera = shading::camera::Camera {
        look_from: glam::Vec3::new(0.0, 0.9, 1.8),
        look_at: glam::Vec3::new(0.0, 0.1, -2.0),
        vup: glam::Vec3::Y,
        vfov: 40.0,
        aspect: 4.0 / 3.0,
        near: 0.1,
        far: 20.0,
    };
    Ok((scene, camera))
}

/// Writes the SVG into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let (scene, camera) = pipeline_scene()?;
    let mut frame = Frame::new(640, 480);
    let settings = Settings::default();
    pipeline::render(&scene, &camera, &settings, &mut frame); // warm-up: first-touch of the buffers
    let report = pipeline::render(&scene, &camera, &settings, &mut frame);
    let path = out_dir.join("fig5_39_pipeline.svg");
    lighting::output::write_text(&path, &crate::diagram::pipeline_svg(Some(&report)))?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "This run: {} of {} bunnies visible, {} of {} triangles after LOD, {} drawn after \
             culling, {} depth tests passed; {:.1} ms per frame ({:.0} fps).",
            report
                .stage(crate::pipeline::Stage::SceneDescription)
                .counters
                .objects_out,
            scene.objects.len(),
            report
                .stage(crate::pipeline::Stage::SceneDescription)
                .counters
                .triangles_out,
            report
                .stage(crate::pipeline::Stage::SceneDescription)
                .counters
                .triangles_in,
            report.triangles_drawn(),
            report
                .stage(crate::pipeline::Stage::ScanSetup)
                .counters
                .depth_tests_passed,
            report.seconds() * 1e3,
            report.fps()
        ),
    })
}
