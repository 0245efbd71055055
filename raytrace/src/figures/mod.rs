//! The figures and charts of section 5.3, in chapter order.
//!
//! Each module holds one figure's scene and rendering; its example
//! (`cargo run --release -p raytrace --example <name>`) and the gallery both
//! call it through [`ALL`]. Most figures start from a scene file of
//! `raytrace/assets/`, found when the program runs ([`load_scene`]).

use crate::render::RenderConfig;
use crate::scene::Scene;
use lighting::figure::Figure;
use lighting::output::write_png;
use std::error::Error;
use std::path::{Path, PathBuf};

pub mod fig5_17_glass_and_mirror;
pub mod fig5_18_ray_casting;
pub mod fig5_19_ray_spawning;
pub mod fig5_20_ray_tree;
pub mod fig5_21_shadows;

pub mod chart_shadows;
pub mod fig5_22_supersampling;

pub mod chart_antialiasing;

pub mod fig5_23_bounding_volumes;

pub mod accel_cost_heatmap;
pub mod chart_accel;

// The scene of `shared/bench/primary-rays.md`, bit for bit: used by Chart 5.3.2, Extra 5.3.1, the accel bench and the `primary_rays` tool.
pub mod primary_rays;

pub mod fig5_24_teapot;
pub mod fig5_25_framework;

pub mod chart_scene_scale;

/// Every figure of the section, in chapter order.
pub const ALL: &[Figure] = &[
    fig5_17_glass_and_mirror::FIGURE,
    fig5_18_ray_casting::FIGURE,
    fig5_19_ray_spawning::FIGURE,
    fig5_20_ray_tree::FIGURE,
    fig5_21_shadows::FIGURE,
    chart_shadows::FIGURE,
    fig5_22_supersampling::FIGURE,
    chart_antialiasing::FIGURE,
    fig5_23_bounding_volumes::FIGURE,
    chart_accel::FIGURE,
    accel_cost_heatmap::FIGURE,
    fig5_24_teapot::FIGURE,
    fig5_25_framework::FIGURE,
    chart_scene_scale::FIGURE,
];

/// The crate's examples that are command-line tools rather than figures:
/// `primary_rays` times the acceleration structures on `shared/bench/primary-rays.md`.
pub const TOOLS: &[&str] = &["primary_rays"];

/// The scene file `file` of the crate's `assets/` folder, found at run time
/// in the workspace the program is started in.
pub fn load_scene(file: &str) -> Result<Scene, Box<dyn Error>> {
    let path = lighting::output::assets_dir("raytrace")?.join(file);
    Ok(Scene::load(path)?)
}

/// Renders `scene` as its file says (on all cores) and writes it to `out_dir/<name>.png`.
pub fn render_to_png(scene: &Scene, out_dir: &Path, name: &str) -> Result<PathBuf, Box<dyn Error>> {
    let image = scene.render(&RenderConfig::default()).image;
    let path = out_dir.join(format!("{name}.png"));
    write_png(&image, &path)?;
    Ok(path)
}
