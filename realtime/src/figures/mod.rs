//! The figures and charts of section 5.6, in chapter order.
//!
//! Each module holds one figure's scene and rendering; its example
//! (`cargo run --release -p realtime --example <name>`) and the gallery both
//! call it through [`ALL`]. The tools (`simplify`, `strips`, `vertex_cache`,
//! `viewer`, `occlusion_culling`, `environment_map`, `view_interpolation`) are listed in
//! [`TOOLS`].

use crate::input::InputMesh;
use crate::pipeline::{Frame, FrameReport, LodMode, Occlusion, Settings, render, render_with};
use crate::scene::Scene;
use lighting::figure::Figure;
use shading::camera::Camera;
use std::error::Error;
use std::path::Path;

pub mod chart_culling;
pub mod chart_environment_map;
pub mod chart_image_based;
pub mod chart_lod_error;
pub mod chart_lod_frame_rate;
pub mod chart_panorama;
pub mod chart_strips_cache;
pub mod chart_view_interpolation;
pub mod environment_maps;
pub mod fig5_39_pipeline;
pub mod fig5_40_lod;
pub mod fig5_41_lod_levels;
pub mod fig5_42_strips_and_fans;
pub mod fig5_43_strips;
pub mod fig5_44_occlusion_culling;
pub mod fig5_45_panorama;
pub mod lines;

/// Every figure of the section, in chapter order.
pub const ALL: &[Figure] = &[
    fig5_39_pipeline::FIGURE,
    fig5_40_lod::FIGURE,
    fig5_41_lod_levels::FIGURE,
    chart_lod_error::FIGURE,
    chart_lod_frame_rate::FIGURE,
    fig5_42_strips_and_fans::FIGURE,
    fig5_43_strips::FIGURE,
    chart_strips_cache::FIGURE,
    fig5_44_occlusion_culling::FIGURE,
    chart_culling::FIGURE,
    environment_maps::FIGURE,
    chart_environment_map::FIGURE,
    fig5_45_panorama::FIGURE,
    chart_panorama::FIGURE,
    chart_view_interpolation::FIGURE,
    chart_image_based::FIGURE,
];

/// The crate's examples that are tools rather than figures.
pub const TOOLS: &[&str] = &[
    "simplify",
    "strips",
    "vertex_cache",
    "viewer",
    "occlusion_culling",
    "environment_map",
    "view_interpolation",
];

/// The meshes the section ships (in shading's `assets/`, found at run time), by the bench's rules.
pub const MESHES: [&str; 2] = ["bunny", "teapot-lowpoly"];

/// Loads `name.obj` from shading's assets by the bench's rules ([`crate::input`]).
pub fn load_mesh(name: &str) -> Result<InputMesh, Box<dyn Error>> {
    let dir = lighting::output::assets_dir("shading")?;
    Ok(crate::input::load(dir.join(format!("{name}.obj")))?)
}

/// Renders `scene` once at `width × height` and returns the image and the frame's report.
pub fn render_image(
    scene: &Scene,
    camera: &Camera,
    settings: &Settings,
    width: u32,
    height: u32,
) -> (image::RgbImage, FrameReport) {
    let mut frame = Frame::new(width, height);
    let report = render(scene, camera, settings, &mut frame);
    (frame.to_rgb8(), report)
}

/// The housing of Fig. 5.44 with bunnies and teapots for parts (the meshes from shading's assets).
pub fn housing() -> Result<crate::housing::Housing, Box<dyn Error>> {
    let parts = [load_mesh("bunny")?.mesh, load_mesh("teapot-lowpoly")?.mesh];
    Ok(crate::housing::Housing::new(&parts))
}

/// The pipeline's settings for the culling figures: full detail (no LOD, so that only culling
/// changes what is drawn), back faces and the frustum culled.
pub fn culling_settings() -> Settings {
    Settings {
        lod: LodMode::Off,
        ..Settings::default()
    }
}

/// Renders `scene` with `occlusion` at `width × height`: one warm-up frame and the median of
/// `frames` timed ones (just one frame, untimed, if `frames` is 1); the report and the image.
pub fn median_frame(
    scene: &Scene,
    camera: &Camera,
    settings: &Settings,
    occlusion: Occlusion,
    frames: usize,
    width: u32,
    height: u32,
) -> (FrameReport, image::RgbImage) {
    let mut frame = Frame::new(width, height);
    if frames > 1 {
        render_with(scene, camera, settings, occlusion, &mut frame);
    }
    let mut reports: Vec<FrameReport> = (0..frames.max(1))
        .map(|_| render_with(scene, camera, settings, occlusion, &mut frame))
        .collect();
    reports.sort_by(|a, b| a.seconds().total_cmp(&b.seconds()));
    let median = reports.swap_remove(reports.len() / 2);
    (median, frame.to_rgb8())
}

/// Images side by side, `gap` pixels apart on white, rows of `columns`.
pub fn side_by_side(images: &[image::RgbImage], columns: usize, gap: u32) -> image::RgbImage {
    let columns = columns.max(1);
    let rows = images.len().div_ceil(columns) as u32;
    let cw = images.iter().map(|i| i.width()).max().unwrap_or(0);
    let ch = images.iter().map(|i| i.height()).max().unwrap_or(0);
    let cols = columns.min(images.len()).max(1) as u32;
    let mut out = image::RgbImage::from_pixel(
        cols * cw + (cols + 1) * gap,
        rows * ch + (rows + 1) * gap,
        image::Rgb([255, 255, 255]),
    );
    for (k, img) in images.iter().enumerate() {
        let (c, r) = ((k % columns) as u32, (k / columns) as u32);
        image::imageops::overlay(
            &mut out,
            img,
            (gap + c * (cw + gap)) as i64,
            (gap + r * (ch + gap)) as i64,
        );
    }
    out
}

/// The RMS difference of two 8-bit images of one size, in [0, 1], and the fraction of pixels
/// where some channel differs by more than 8/255.
pub fn image_difference(a: &image::RgbImage, b: &image::RgbImage) -> (f64, f64) {
    let mut sum = 0.0f64;
    let mut visible = 0usize;
    for (p, q) in a.pixels().zip(b.pixels()) {
        let mut far = false;
        for c in 0..3 {
            let d = (p.0[c] as f64 - q.0[c] as f64) / 255.0;
            sum += d * d;
            far |= d.abs() > 8.0 / 255.0;
        }
        visible += far as usize;
    }
    let n = (a.width() * a.height()) as f64;
    ((sum / (3.0 * n)).sqrt(), visible as f64 / n)
}

/// Writes `image` as a PNG into `dir` and returns the path.
pub fn write_png(
    dir: &Path,
    name: &str,
    image: &image::RgbImage,
) -> Result<std::path::PathBuf, Box<dyn Error>> {
    let path = dir.join(name);
    lighting::output::write_srgb8_png(image, &path)?;
    Ok(path)
}

/// A camera looking at the unit model (bounding box diagonal 1, standing on y = 0) from `distance`
/// along a direction a little above and to the right, 30° field of view.
pub fn model_camera(distance: f32, aspect: f32) -> Camera {
    let target = glam::Vec3::new(0.0, 0.3, 0.0);
    let direction = glam::Vec3::new(0.35, 0.3, 1.0).normalize();
    Camera {
        look_from: target + direction * distance,
        look_at: target,
        vup: glam::Vec3::Y,
        vfov: 30.0,
        aspect,
        near: (0.5 * distance - 1.0).max(0.01 * distance),
        far: distance + 2.0,
    }
}
