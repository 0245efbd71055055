//! # Exercise 17: draw the structure of the graphics pipeline
//!
//! **The question** (习题 17). Draw, as a diagram, how the graphics rendering
//! pipeline of section 5.6.1 is built: its stages, in order, and what each
//! one does. [`answer`] returns the diagram with one frame's counts under
//! the stages, [`one_frame`] renders that frame of [`scene`].
//!
//! **The answer.**
// ANSWER: ex17
//! The pipeline is five stages in a row, each feeding the
//! next (Fig. 5.39 of this workspace, generated from the code):
//!
//! ```text
//!  application (CPU)      managed by the graphics API (OpenGL, Direct3D) and the hardware
//! ┌──────────────┐   ┌────────────────┐   ┌─────────────┐   ┌───────────────┐   ┌─────────┐
//! │ (1) scene    │──▶│ (2) viewing    │──▶│ (3) scan    │──▶│ (4) raster-   │──▶│ (5)     │
//! │ description  │   │ transform      │   │ set-up      │   │ ization       │   │ display │
//! └──────────────┘   └────────────────┘   └─────────────┘   └───────────────┘   └─────────┘
//!  geometry,          model/view/          back faces,       lighting, texture   frame buffer
//!  motion,            perspective,         slopes (Δ),       look-up, depth and  to the
//!  visibility         culling, lights,     scan conversion   alpha tests,        monitor
//!                     clipping                               anti-aliasing
//! ```
//!
//! 1. *Scene description*: what is in the scene (its modelling), how objects
//!    and the camera move, and which objects can be seen at all. This is the
//!    application's work on the CPU.
//! 2. *Viewing transform*: object to world to eye coordinates, the
//!    perspective projection, back-face culling (here or in stage 3), light
//!    set-up and clipping to the view volume, leaving primitives in screen
//!    space.
//! 3. *Scan set-up*: back-face culling if not done before, the slopes (the
//!    Δ increments) of every edge, and the conversion of each triangle to
//!    spans of scan lines.
//! 4. *Rasterization*: per-pixel work into the frame buffer: lighting,
//!    texture look-ups, the depth test, alpha tests, anti-aliasing.
//! 5. *Display*: the frame buffer shown on the monitor.
//!
//! Stages 2-5 are what a graphics API drives; the application calls the API
//! and runs on every machine that supports it.
//!
//! **The evidence, as code.** [`realtime::pipeline`] runs exactly these
//! stages, over shading's scan-line rasterizer, each with its counters and
//! its time, and [`realtime::diagram::pipeline_svg`] draws the diagram from
//! the stage list [`realtime::pipeline::Stage::ALL`]. [`answer`] renders one
//! frame of a small scene and returns the diagram with that frame's counts
//! and times under the stages; [`one_frame`] is the frame alone. The tests
//! check the counts (never the times, which depend on the machine).
// ANSWER_END: ex17
//!
//! ## Activity
//!
//! - Turn back-face culling off in [`one_frame`]'s settings: stage 2 passes
//!   twice the triangles, stage 3 tests more depths, and the image is the
//!   same.
//! - Move the camera back: stage 1 starts picking coarser levels of detail.

use glam::{Mat4, Vec3};
use realtime::lod::LodChain;
use realtime::pipeline::{Frame, FrameReport, Settings, render};
use realtime::scene::{Object, Scene};
use shading::camera::Camera;

/// The scene of the answer: three icospheres in a row, one of them behind the camera.
pub fn scene() -> (Scene, Camera) {
    let sphere = shading::sphere::icosphere(2); // 320 triangles, 162 vertices
    let mut scene = Scene::single("sphere", LodChain::single(&sphere));
    scene.objects.clear();
    for (k, x) in [-1.2f32, 1.2].into_iter().enumerate() {
        scene.objects.push(Object {
            model: 0,
            transform: Mat4::from_translation(Vec3::new(x, 0.0, 0.0)),
            color: realtime::scene::tint(k as f32 * 0.5),
        });
    }
    scene.objects.push(Object {
        model: 0,
        transform: Mat4::from_translation(Vec3::new(0.0, 0.0, 12.0)), // behind the eye
        color: Vec3::ONE,
    });
    let camera = Camera {
        look_from: Vec3::new(0.0, 0.0, 6.0),
        aspect: 4.0 / 3.0,
        ..Camera::default()
    };
    (scene, camera)
}

/// One frame of [`scene`] at 160 × 120, with the default settings (LOD by a 1 px budget,
/// back-face and frustum culling).
pub fn one_frame() -> FrameReport {
    // ANSWER: ex17
    let (scene, camera) = scene();
    render(
        &scene,
        &camera,
        &Settings::default(),
        &mut Frame::new(160, 120),
    )
    // ANSWER_END: ex17
}

/// The answer: the diagram (SVG text) with one frame's counts and times, and that frame.
pub fn answer() -> (String, FrameReport) {
    // ANSWER: ex17
    let frame = one_frame();
    (realtime::diagram::pipeline_svg(Some(&frame)), frame)
    // ANSWER_END: ex17
}

#[cfg(test)]
mod tests {
    use super::*;
    use realtime::pipeline::Stage;

    #[test]
    fn the_diagram_shows_the_five_stages_in_the_chapters_order() {
        let (svg, _) = answer();
        let positions: Vec<usize> = Stage::ALL
            .iter()
            .map(|s| {
                svg.find(&format!("({}) {}", s.number(), s.name()))
                    .expect("every stage is drawn")
            })
            .collect();
        assert!(positions.windows(2).all(|w| w[0] < w[1]));
        assert!(svg.contains("managed by the graphics API"));
    }

    #[test]
    fn stage_1_drops_the_sphere_behind_the_eye() {
        let frame = one_frame();
        let c = frame.stage(Stage::SceneDescription).counters;
        assert_eq!((c.objects_in, c.objects_out), (3, 2));
        assert_eq!((c.triangles_in, c.triangles_out), (960, 640));
    }

    #[test]
    fn stage_2_transforms_every_vertex_and_keeps_the_front_faces() {
        let frame = one_frame();
        let c = frame.stage(Stage::ViewingTransform).counters;
        assert_eq!(c.vertices, 2 * 162);
        assert_eq!(c.triangles_in, 640);
        // A sphere seen from outside shows a bit less than half its faces.
        assert!(
            c.triangles_out > 250 && c.triangles_out < 320,
            "{}",
            c.triangles_out
        );
        let (scene, camera) = scene();
        let all = render(
            &scene,
            &camera,
            &Settings {
                back_face_culling: false,
                ..Settings::default()
            },
            &mut Frame::new(160, 120),
        );
        assert_eq!(
            all.stage(Stage::ViewingTransform).counters.triangles_out,
            640
        );
    }

    #[test]
    fn stages_3_to_5_count_the_pixels() {
        let frame = one_frame();
        let depth = frame.stage(Stage::ScanSetup).counters.depth_tests_passed;
        let lit = frame.stage(Stage::Rasterization).counters.pixels_written;
        // Two disjoint convex spheres with their back faces culled: no pixel is written twice.
        assert_eq!(depth, lit);
        assert!(lit > 1000 && lit < 160 * 120 / 2, "{lit}");
        assert_eq!(
            frame.stage(Stage::Display).counters.pixels_written,
            160 * 120
        );
    }
}
