//! Fig. 5.26: grass and sky made of Perlin noise (section 5.4).
//!
//! Two ray-traced planes and no image at all: the ground `y = 0` carries the
//! procedural [`Grass`] (two greens mixed by fBm, with fine turbulence
//! for the blades) and a cloud layer `y = 40` the procedural [`Sky`] (blue,
//! with white where fBm of 6 octaves rises above a threshold). Each is a
//! [`TextureHook`] on a raytrace [`Plane`], whose (u, v) are its in-plane
//! coordinates (x, z); a [`LinearMap`] scales them to (s, t) (one grass unit
//! per 4 m, one cloud unit per 60 m). The sun is a point light far away,
//! below the cloud layer so that the layer does not shadow the ground; the
//! clouds are lit by the ambient term alone (Ka = 1, Kd = 0: they show their
//! texture's colour). 3 × 3 supersampling.
//!
//! What to look for: the texture shrinks with distance, as it must on a
//! plane in perspective, and both layers fade into a smooth average towards
//! the horizon, where one pixel covers many noise cells and the nine rays
//! of the supersampling average them (with one ray per pixel the horizon
//! would sparkle: the aliasing of section 5.4.3).
//!
//! `cargo run --release -p texture --example fig5_26_grass_and_sky`
//! writes `out/texture/fig5_26_grass_and_sky.png`.

use super::{View, ray_traced};
use crate::mapping::{LinearMap, Mapping, TextureHook};
use crate::procedural::{ColorTexture, Grass, Perlin, Sky};
use glam::{Vec2, Vec3};
use lighting::figure::{Figure, FigureOutput};
use lighting::output::write_png;
use lighting::{Color, Light, Material};
use raytrace::plane::Plane;
use raytrace::sampling::Sampler;
use raytrace::tracer::Object;
use shading::camera::Camera;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "texture",
    name: "fig5_26_grass_and_sky",
    label: "Fig. 5.26",
    caption: "Grass and sky from Perlin noise: fBm and turbulence as procedural \
    colour textures on a ground plane and a cloud layer, ray traced; the noise shrinks with \
    distance and averages out towards the horizon.",
    render,
};

/// The image width in pixels.
const WIDTH: u32 = 480;
/// The image height in pixels.
const HEIGHT: u32 = 270;

/// The plane through `point` with unit `normal`, of `material`, carrying the
/// procedural `texture` with one texture unit per `units` of the plane's (u, v).
fn textured_plane<T: ColorTexture + 'static>(
    point: Vec3,
    normal: Vec3,
    material: Material,
    texture: T,
    units: f32,
) -> Object {
    Object {
        shape: Box::new(Plane::new(point, normal)),
        material,
        hook: Some(Box::new(TextureHook {
            texture,
            mapping: Mapping::Parameters(LinearMap {
                scale: Vec2::splat(1.0 / units),
                offset: Vec2::ZERO,
            }),
        })),
    }
}

/// The figure's grass: two greens mixed by fBm, blades of turbulence (also Fig. 5.26's brick wall's).
pub fn grass() -> Grass {
    Grass {
        noise: Perlin::new(526),
        scale: 2.0,
    }
}

/// The figure's sky: fBm clouds over 45% of it (also Fig. 5.26's brick wall's).
pub fn sky() -> Sky {
    Sky {
        noise: Perlin::new(2026),
        scale: 3.0,
        cover: 0.45,
    }
}

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let grass = grass();
    let ground_material = Material {
        k_a: 0.35,
        k_d: 0.9,
        ..Material::default()
    };
    let ground = textured_plane(Vec3::ZERO, Vec3::Y, ground_material, grass, 4.0);
    let sky = sky();
    // The clouds show their texture's colour: ambient only.
    let cloud_material = Material {
        k_a: 1.0,
        k_d: 0.0,
        ..Material::default()
    };
    let cloud_layer = Vec3::new(0.0, 40.0, 0.0);
    let clouds = textured_plane(cloud_layer, Vec3::NEG_Y, cloud_material, sky, 60.0);
    let sun = Light::Point {
        position: Vec3::new(-300.0, 35.0, -100.0),
        intensity: Color::new(1.0, 0.97, 0.9),
    };
    let view = View {
        camera: Camera {
            look_from: Vec3::new(0.0, 1.7, 0.0),
            look_at: Vec3::new(0.0, 2.2, -10.0),
            vup: Vec3::Y,
            vfov: 50.0,
            ..Camera::default()
        },
        width: WIDTH,
        height: HEIGHT,
        sampler: Sampler::SS3,
    };
    let haze = Color::new(0.75, 0.8, 0.9);
    let image = ray_traced(vec![ground, clouds], vec![sun], haze, &view)?;
    let path = out_dir.join(format!("{}.png", FIGURE.name));
    write_png(&image, &path)?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
