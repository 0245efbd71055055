//! The registry of every figure and chart the workspace renders.
//!
//! Each figure is an example program of its section's crate
//! (`lighting/examples/fig5_01_ambient.rs`, ...), readable and runnable on
//! its own with `cargo run -p lighting --example fig5_01_ambient`. Each of
//! those files follows one small contract:
//!
//! ```text
//! pub const FIGURE: &str;   // "Fig. 5.1", or "Chart" / "Extra" for what the chapter has no number for
//! pub const CAPTION: &str;  // what the figure shows and what to look for
//! pub fn render(out_dir: &Path) -> Result<Vec<PathBuf>, Box<dyn Error>>;  // the files it wrote
//! fn main()                 // render(out_dir(<section>)) when run as an example
//! ```
//!
//! The gallery includes the same files here as modules (`#[path]`), so the
//! program a student reads is exactly the one the gallery runs, and
//! `tests/gallery.rs` checks that no example is missing from [`FIGURES`].

use std::error::Error;
use std::path::{Path, PathBuf};

/// How a figure is rendered: into a folder, returning the files it wrote.
pub type RenderFn = fn(&Path) -> Result<Vec<PathBuf>, Box<dyn Error>>;

/// One entry of the gallery.
#[derive(Clone, Copy)]
pub struct Figure {
    /// The crate (and `out/` folder) it belongs to, e.g. `"lighting"`.
    pub section: &'static str,
    /// The example's name, e.g. `"fig5_01_ambient"`.
    pub name: &'static str,
    /// The chapter's figure number, e.g. `"Fig. 5.1"`.
    pub figure: &'static str,
    /// What it shows.
    pub caption: &'static str,
    /// Renders it into the given folder and returns the files written.
    pub render: RenderFn,
}

/// Declares an example file as a module of this crate and makes its [`Figure`] entry.
///
/// `section / name = "path"` includes the example file at `path` (relative to
/// this file; `#[path]` takes only a literal, so it is spelled out). The
/// example's own `main` is unused here, hence the `allow(dead_code)`.
macro_rules! figures {
    ($($section:ident / $name:ident = $path:literal),* $(,)?) => {
        $(
            #[allow(dead_code)]
            #[path = $path]
            mod $name;
        )*
        /// Every figure and chart, in chapter order.
        pub const FIGURES: &[Figure] = &[
            $(Figure {
                section: stringify!($section),
                name: stringify!($name),
                figure: $name::FIGURE,
                caption: $name::CAPTION,
                render: $name::render,
            },)*
        ];
    };
}

figures! {
    lighting / fig5_01_ambient = "../../lighting/examples/fig5_01_ambient.rs",
    lighting / fig5_04_lambert = "../../lighting/examples/fig5_04_lambert.rs",
    lighting / fig5_09_phong = "../../lighting/examples/fig5_09_phong.rs",
    lighting / phong_terms = "../../lighting/examples/phong_terms.rs",
    lighting / phong_vs_blinn = "../../lighting/examples/phong_vs_blinn.rs",
    lighting / chart_sqrt = "../../lighting/examples/chart_sqrt.rs",
    shading / fig5_12_flat = "../../shading/examples/fig5_12_flat.rs",
    shading / fig5_14_gouraud = "../../shading/examples/fig5_14_gouraud.rs",
    shading / fig5_16_phong = "../../shading/examples/fig5_16_phong.rs",
    shading / table5_1_shading_lighting = "../../shading/examples/table5_1_shading_lighting.rs",
    shading / chart_shading = "../../shading/examples/chart_shading.rs",
    raytrace / fig5_17_glass_and_mirror = "../../raytrace/examples/fig5_17_glass_and_mirror.rs",
    raytrace / fig5_18_ray_casting = "../../raytrace/examples/fig5_18_ray_casting.rs",
    raytrace / fig5_21_shadows = "../../raytrace/examples/fig5_21_shadows.rs",
    raytrace / fig5_22_supersampling = "../../raytrace/examples/fig5_22_supersampling.rs",
    raytrace / fig5_24_teapot = "../../raytrace/examples/fig5_24_teapot.rs",
    raytrace / fig5_25_framework = "../../raytrace/examples/fig5_25_framework.rs",
    raytrace / chart_antialiasing = "../../raytrace/examples/chart_antialiasing.rs",
    texture / fig5_30_texture_aliasing = "../../texture/examples/fig5_30_texture_aliasing.rs",
    texture / fig5_34_antialiasing = "../../texture/examples/fig5_34_antialiasing.rs",
    texture / chart_texture_filtering = "../../texture/examples/chart_texture_filtering.rs",
    texture / fig5_35_opengl_quad = "../../texture/examples/fig5_35_opengl_quad.rs",
    raytrace / chart_accel = "../../raytrace/examples/chart_accel.rs",
    raytrace / accel_cost_heatmap = "../../raytrace/examples/accel_cost_heatmap.rs",
    texture / fig5_26_grass_and_sky = "../../texture/examples/fig5_26_grass_and_sky.rs",
    texture / fig5_27_bump_spheres = "../../texture/examples/fig5_27_bump_spheres.rs",
    texture / fig5_28_granite = "../../texture/examples/fig5_28_granite.rs",
    radiosity / form_factors = "../../radiosity/examples/form_factors.rs",
    radiosity / chart_solvers = "../../radiosity/examples/chart_solvers.rs",
    radiosity / fig5_36_cornell_box = "../../radiosity/examples/fig5_36_cornell_box.rs",
    radiosity / fig5_38_colour_bleeding = "../../radiosity/examples/fig5_38_colour_bleeding.rs",
    radiosity / cornell_with_tracer = "../../radiosity/examples/cornell_with_tracer.rs",
}
