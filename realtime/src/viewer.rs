//! The viewer: a window to move in (section 5.6), and the same frames rendered headless.
//!
//! The chapter's 6 and 15 frames per second are thresholds of *feeling*
//! interactive, which only a window can show. `examples/viewer.rs` opens one
//! (with `minifb`), draws every frame through [`crate::pipeline`] (so through
//! shading's rasterizer), and puts the frame rate, the level of detail and
//! the triangles drawn in the title bar. This module is everything but the
//! window: the orbiting camera, the title, the scripted camera path and the
//! headless run that the tests use:
//!
//! ```text
//! cargo run --release -p realtime --example viewer -- MESH.obj
//! cargo run --release -p realtime --example viewer -- MESH.obj --frames 24 --output DIR
//! ```
//!
//! Controls: drag with the left mouse button or the arrow keys to orbit, the
//! wheel or `+`/`-` to zoom, `L` toggles level of detail (automatic, by a
//! 1-pixel budget, or always full), `C` toggles back-face culling, `Esc`
//! quits.

use crate::lod::LodChain;
use crate::pipeline::{Frame, FrameReport, LodMode, Settings, render};
use crate::scene::{Scene, normalised};
use clap::Parser;
use glam::Vec3;
use shading::camera::Camera;
use std::fmt::Write as _;
use std::path::PathBuf;

/// The viewer's command line.
#[derive(Debug, Parser)]
#[command(
    name = "viewer",
    about = "Orbit a mesh through the pipeline of section 5.6"
)]
pub struct Args {
    /// The mesh (OBJ), loaded by the bench's rules.
    pub mesh: PathBuf,
    /// Render this many frames of a scripted camera path headless, instead of opening a window.
    #[arg(long, requires = "output", value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub frames: Option<u32>,
    /// The folder for the headless frames (`frame_0000.png` ... and `frames.csv`).
    #[arg(long, requires = "frames")]
    pub output: Option<PathBuf>,
    /// Image width in pixels.
    #[arg(long, default_value_t = 800, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub width: u32,
    /// Image height in pixels.
    #[arg(long, default_value_t = 600, value_parser = clap::value_parser!(u32).range(16..=8192))]
    pub height: u32,
}

/// A camera orbiting a target: yaw about y, pitch above the horizon, distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// The point looked at.
    pub target: Vec3,
    /// Angle about the y axis, radians.
    pub yaw: f32,
    /// Angle above the horizontal plane, radians, within ±[`MAX_PITCH`].
    pub pitch: f32,
    /// Distance from the target.
    pub distance: f32,
}

/// The highest the orbit climbs (short of the pole, where `vup` would be parallel to the view).
pub const MAX_PITCH: f32 = 1.45;

/// The nearest and farthest the orbit goes, in units of the model's bounding-box diagonal (1).
pub const DISTANCE_RANGE: (f32, f32) = (0.6, 60.0);

impl Default for Orbit {
    fn default() -> Self {
        Orbit {
            target: Vec3::new(0.0, 0.3, 0.0),
            yaw: 0.35,
            pitch: 0.3,
            distance: 2.0,
        }
    }
}

impl Orbit {
    /// Turns by `yaw` and `pitch` radians (pitch clamped short of the poles).
    pub fn rotate(&mut self, yaw: f32, pitch: f32) {
        self.yaw += yaw;
        self.pitch = (self.pitch + pitch).clamp(-MAX_PITCH, MAX_PITCH);
    }

    /// Multiplies the distance by `factor` (kept in [`DISTANCE_RANGE`]).
    pub fn zoom(&mut self, factor: f32) {
        self.distance = (self.distance * factor).clamp(DISTANCE_RANGE.0, DISTANCE_RANGE.1);
    }

    /// The camera on the orbit for an image of `aspect` (width / height).
    pub fn camera(&self, aspect: f32) -> Camera {
        let direction = Vec3::new(
            self.pitch.cos() * self.yaw.sin(),
            self.pitch.sin(),
            self.pitch.cos() * self.yaw.cos(),
        );
        Camera {
            look_from: self.target + direction * self.distance,
            look_at: self.target,
            vup: Vec3::Y,
            vfov: 40.0,
            aspect,
            near: (self.distance - 1.0).max(0.02 * self.distance),
            far: self.distance + 1.0,
        }
    }
}

/// The viewer's state besides the camera: what the toggles say.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Toggles {
    /// Level of detail by a 1-pixel budget (on) or always full detail (off).
    pub lod: bool,
    /// Back-face culling.
    pub culling: bool,
}

impl Default for Toggles {
    fn default() -> Self {
        Toggles {
            lod: true,
            culling: true,
        }
    }
}

impl Toggles {
    /// The pipeline's settings for these toggles.
    pub fn settings(&self) -> Settings {
        Settings {
            lod: if self.lod {
                LodMode::PixelBudget(crate::lod::PIXEL_BUDGET)
            } else {
                LodMode::Off
            },
            back_face_culling: self.culling,
            frustum_culling: true,
        }
    }
}

/// The title bar: frame rate (and the chapter's threshold reached), LOD level, triangles, culling.
pub fn title(report: &FrameReport, fps: f64, toggles: &Toggles, levels: usize) -> String {
    let level = report.draws.first().map_or(0, |d| d.1);
    let threshold = crate::pipeline::highest_threshold(fps)
        .map_or("below 1".to_owned(), |t| format!("≥ {}", t.fps));
    format!(
        "realtime viewer | {fps:.1} fps ({threshold}) | LOD {level} of {} ({}) | {} triangles | culling {}",
        levels - 1,
        if toggles.lod { "auto, 1 px" } else { "off" },
        report.triangles_drawn(),
        if toggles.culling { "on" } else { "off" }
    )
}

/// Loads the mesh, normalises it (bounding-box diagonal 1) and builds its standard LOD chain.
pub fn load_scene(path: &std::path::Path) -> Result<Scene, String> {
    let input = crate::input::load(path).map_err(|e| e.to_string())?;
    let chain = LodChain::standard(&normalised(&input.mesh));
    Ok(Scene::single(&input.name, chain))
}

/// Where the scripted path is at frame `k` of `frames`: once around, from near to far.
///
/// The distance grows geometrically from 1.2 to 24 diagonals, so the level
/// of detail steps down the chain as the model shrinks on the screen.
pub fn scripted_orbit(k: u32, frames: u32) -> Orbit {
    let t = if frames > 1 {
        k as f32 / (frames - 1) as f32
    } else {
        0.0
    };
    Orbit {
        yaw: std::f32::consts::TAU * t,
        distance: 1.2 * 20f32.powf(t),
        ..Orbit::default()
    }
}

/// One headless frame: where the camera was and what the pipeline did.
#[derive(Clone, Debug)]
pub struct HeadlessFrame {
    /// The PNG written.
    pub file: PathBuf,
    /// The orbit's distance.
    pub distance: f32,
    /// The frame's report.
    pub report: FrameReport,
}

/// Renders the scripted path headless: `frames` PNGs and `frames.csv` into `output`.
pub fn run_headless(
    scene: &Scene,
    frames: u32,
    output: &std::path::Path,
    width: u32,
    height: u32,
) -> Result<Vec<HeadlessFrame>, String> {
    let toggles = Toggles::default();
    let mut frame = Frame::new(width, height);
    let mut done = Vec::new();
    let mut csv = String::from("frame,distance,lod_level,triangles,depth_tests_passed,seconds\n");
    for k in 0..frames {
        let orbit = scripted_orbit(k, frames);
        let camera = orbit.camera(width as f32 / height as f32);
        let report = render(scene, &camera, &toggles.settings(), &mut frame);
        let file = output.join(format!("frame_{k:04}.png"));
        lighting::output::write_srgb8_png(&frame.to_rgb8(), &file).map_err(|e| e.to_string())?;
        let _ = writeln!(
            csv,
            "{k},{},{},{},{},{}",
            orbit.distance,
            report.draws.first().map_or(0, |d| d.1),
            report.triangles_drawn(),
            report
                .stage(crate::pipeline::Stage::ScanSetup)
                .counters
                .depth_tests_passed,
            report.seconds()
        );
        done.push(HeadlessFrame {
            file,
            distance: orbit.distance,
            report,
        });
    }
    lighting::output::write_text(&output.join("frames.csv"), &csv).map_err(|e| e.to_string())?;
    Ok(done)
}
