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

use glam::{Vec2, Vec3};
use lighting::output::{out_dir, write_png};
use lighting::{Color, Light, Material};
use raytrace::camera::ViewingTransform;
use raytrace::plane::Plane;
use raytrace::render::{RenderConfig, render as trace_image};
use raytrace::sampling::Sampler;
use raytrace::tracer::{Object, TraceSettings, Tracer, World};
use shading::camera::Camera;
use std::error::Error;
use std::path::{Path, PathBuf};
use texture::mapping::{LinearMap, Mapping, TextureHook};
use texture::procedural::{Grass, Perlin, Sky};

/// The chapter's figure number.
pub const FIGURE: &str = "Fig. 5.26";
/// What the figure shows.
pub const CAPTION: &str = "Grass and sky from Perlin noise: fBm and turbulence as procedural \
    colour textures on a ground plane and a cloud layer, ray traced; the noise shrinks with \
    distance and averages out towards the horizon.";

/// The image size in pixels.
const WIDTH: u32 = 480;
/// The image height in pixels.
const HEIGHT: u32 = 270;

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<Vec<PathBuf>, Box<dyn Error>> {
    let ground = Object {
        shape: Box::new(Plane::new(Vec3::ZERO, Vec3::Y)),
        material: Material {
            k_a: 0.35,
            k_d: 0.9,
            ..Material::default()
        },
        hook: Some(Box::new(TextureHook {
            texture: Grass {
                noise: Perlin::new(526),
                scale: 2.0,
            },
            mapping: Mapping::Parameters(LinearMap {
                scale: Vec2::splat(0.25),
                offset: Vec2::ZERO,
            }),
        })),
    };
    let clouds = Object {
        shape: Box::new(Plane::new(Vec3::new(0.0, 40.0, 0.0), Vec3::NEG_Y)),
        material: Material {
            k_a: 1.0,
            k_d: 0.0,
            ..Material::default()
        },
        hook: Some(Box::new(TextureHook {
            texture: Sky {
                noise: Perlin::new(2026),
                scale: 3.0,
                cover: 0.45,
            },
            mapping: Mapping::Parameters(LinearMap {
                scale: Vec2::splat(1.0 / 60.0),
                offset: Vec2::ZERO,
            }),
        })),
    };
    let tracer = Tracer {
        world: World {
            objects: vec![ground, clouds].into(),
            lights: vec![Light::Point {
                position: Vec3::new(-300.0, 35.0, -100.0),
                intensity: Color::new(1.0, 0.97, 0.9),
            }],
            ambient_light: Vec3::ONE,
            background: Color::new(0.75, 0.8, 0.9),
        },
        settings: TraceSettings {
            max_depth: 1,
            ..TraceSettings::default()
        },
    };
    let camera = Camera {
        look_from: Vec3::new(0.0, 1.7, 0.0),
        look_at: Vec3::new(0.0, 2.2, -10.0),
        vup: Vec3::Y,
        vfov: 50.0,
        ..Camera::default()
    };
    let view = ViewingTransform::new(&camera, WIDTH, HEIGHT)?;
    let image = trace_image(&tracer, &view, Sampler::SS3, &RenderConfig::default()).image;
    let path = out_dir.join("fig5_26_grass_and_sky.png");
    write_png(&image, &path)?;
    Ok(vec![path])
}
// ANCHOR_END: render

#[allow(dead_code)]
fn main() -> Result<(), Box<dyn Error>> {
    for file in render(&out_dir("texture")?)? {
        println!("wrote {}", file.display());
    }
    Ok(())
}
