//! The figures and the chart of section 5.4, in chapter order.
//!
//! Each module holds one figure's scene and rendering; its example
//! (`cargo run --release -p texture --example <name>`) and the gallery both
//! call it through [`ALL`]. Fig. 5.26 comes twice: the chapter's scene of
//! eight polygons with image textures ([`fig5_26_brick_wall`]) and its grass and sky made
//! procedurally ([`fig5_26_grass_and_sky`]). The ray-traced figures (Figs. 5.26-5.28) go through
//! [`ray_traced`]; Figs. 5.27 and 5.28 (and exercise 13) share the sphere of
//! [`fig5_27_bump_spheres::SphereStudio`].

use lighting::figure::Figure;
use lighting::output::LinearImage;
use lighting::{Color, Light};
use raytrace::camera::ViewingTransform;
use raytrace::render::{RenderConfig, render};
use raytrace::sampling::Sampler;
use raytrace::tracer::{Object, TraceSettings, Tracer, World};
use shading::camera::Camera;
use std::error::Error;

pub mod fig5_26_brick_wall;
pub mod fig5_26_grass_and_sky;
pub mod fig5_27_bump_spheres;
pub mod fig5_28_granite;
pub mod fig5_30_texture_aliasing;
pub mod fig5_31_prefilter;
pub mod fig5_32_mipmap_levels;
pub mod fig5_33_mipmap_lookup;
pub mod fig5_34_antialiasing;

pub mod chart_texture_filtering;

pub mod fig5_35_opengl_quad;

/// Every figure of the section, in chapter order.
pub const ALL: &[Figure] = &[
    fig5_26_brick_wall::FIGURE,
    fig5_26_grass_and_sky::FIGURE,
    fig5_27_bump_spheres::FIGURE,
    fig5_28_granite::FIGURE,
    fig5_30_texture_aliasing::FIGURE,
    fig5_31_prefilter::FIGURE,
    fig5_32_mipmap_levels::FIGURE,
    fig5_33_mipmap_lookup::FIGURE,
    fig5_34_antialiasing::FIGURE,
    chart_texture_filtering::FIGURE,
    fig5_35_opengl_quad::FIGURE,
];

/// The crate's examples that are tools rather than figures (none in this section).
pub const TOOLS: &[&str] = &[];

/// Where a ray-traced figure looks from, and how finely.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// The camera (the tracer takes the aspect ratio from `width` and `height`, not from it).
    pub camera: Camera,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The rays per pixel (section 5.3.4).
    pub sampler: Sampler,
}

/// A textured scene ray traced by section 5.3's tracer, on all cores.
///
/// `objects` (whose hooks carry the textures) under `lights` and a white
/// ambient light, with MAXDEPTH 1: the local colour and the shadows, no
/// reflected or transmitted rays, so what a figure shows is the texture.
pub fn ray_traced(
    objects: Vec<Object>,
    lights: Vec<Light>,
    background: Color,
    view: &View,
) -> Result<LinearImage, Box<dyn Error>> {
    let tracer = Tracer {
        world: World {
            objects: objects.into_iter().collect(),
            lights,
            ambient_light: Color::ONE,
            background,
        },
        settings: TraceSettings {
            max_depth: 1,
            ..TraceSettings::default()
        },
    };
    let transform = ViewingTransform::new(&view.camera, view.width, view.height)?;
    Ok(render(&tracer, &transform, view.sampler, &RenderConfig::default()).image)
}
