//! Fig. 5.28: granite as a colour texture, as a bump map, and as both (section 5.4).
//!
//! Extends `fig5_27_bump_spheres`: the same sphere and light, now with one
//! procedural pattern, Perlin noise ([`Granite`]: thresholded fBm for the grains, turbulence for the relief), used
//! three ways. Left, as a **colour texture** only ([`TextureHook`]: C
//! becomes the granite's colour, dark, grey and pink crystals); middle, as a
//! **bump map** only ([`BumpHook`] with `P = A·turbulence`, A = 0.01, on a
//! grey sphere); right, **both**, one after the other ([`HookChain`]), so that
//! the crystals' colour and their relief line up. The pattern is looked up
//! at `(s, t) = (2u, v)` of the sphere's (longitude, latitude), so that a
//! noise cell is about as wide as it is tall.
//!
//! What to look for: the colour texture alone looks painted on, smooth
//! under the highlight; the bump alone looks like rough stone but of one
//! colour, its highlight broken into glints; together they read as polished
//! granite. The silhouette is the same smooth circle in all three.
//!
//! `cargo run --release -p texture --example fig5_28_granite`
//! writes `out/texture/fig5_28_granite.png`.

use glam::{Vec2, Vec3};
use lighting::output::{LinearImage, grid, out_dir, write_png};
use lighting::{Color, Light, Material};
use raytrace::camera::ViewingTransform;
use raytrace::render::{RenderConfig, render as trace_image};
use raytrace::sampling::Sampler;
use raytrace::sphere::Sphere;
use raytrace::tracer::{HitHook, Object, TraceSettings, Tracer, World};
use shading::camera::Camera;
use std::error::Error;
use std::path::{Path, PathBuf};
use texture::bump::{BumpFn, BumpHook, TangentFrame};
use texture::mapping::{HookChain, LinearMap, Mapping, TextureHook};
use texture::procedural::{Granite, Perlin};

/// The chapter's figure number.
pub const FIGURE: &str = "Fig. 5.28";
/// What the figure shows.
pub const CAPTION: &str = "One granite pattern (Perlin turbulence) three ways: as a colour \
    texture (painted on, smooth), as a bump map (rough grey stone), and as both (polished granite).";

/// Each panel's size in pixels.
const SIZE: u32 = 240;
/// The bump's height for a turbulence of 1, in units of the sphere's radius.
const BUMP_AMPLITUDE: f32 = 0.01;

/// The granite pattern: 24 noise cells per unit of s and t.
fn granite() -> Granite {
    Granite {
        noise: Perlin::new(528),
        scale: 24.0,
    }
}

/// The sphere's (u, v) to the granite's (s, t): twice around in s, so the cells are square.
const TO_ST: LinearMap = LinearMap {
    scale: Vec2::new(2.0, 1.0),
    offset: Vec2::ZERO,
};

/// The granite's colour as a hook.
fn color_hook() -> Box<dyn HitHook> {
    Box::new(TextureHook {
        texture: granite(),
        mapping: Mapping::Parameters(TO_ST),
    })
}

/// The granite's relief as a hook: P(u, v) = A·turbulence at (s, t) = (2u, v).
fn bump_hook() -> Box<dyn HitHook> {
    let pattern = granite();
    Box::new(BumpHook {
        bump: BumpFn(move |u: f32, v: f32| {
            let st = TO_ST.apply(Vec2::new(u, v));
            BUMP_AMPLITUDE * pattern.height(st.x, st.y)
        }),
        frame: TangentFrame::Sphere { radius: 1.0 },
    })
}

/// The unit sphere with `hook`, lit by one point light, at `SIZE × SIZE`.
fn render_sphere(hook: Box<dyn HitHook>) -> Result<LinearImage, Box<dyn Error>> {
    let tracer = Tracer {
        world: World {
            objects: vec![Object {
                shape: Box::new(Sphere::new(Vec3::ZERO, 1.0)),
                material: Material {
                    color: Color::splat(0.85),
                    k_a: 0.15,
                    k_d: 0.75,
                    k_s: 0.5,
                    shininess: 60.0,
                    ..Material::default()
                },
                hook: Some(hook),
            }]
            .into(),
            lights: vec![Light::Point {
                position: Vec3::new(-4.0, 4.0, 6.0),
                intensity: Vec3::ONE,
            }],
            ambient_light: Vec3::ONE,
            background: Color::new(0.02, 0.03, 0.08),
        },
        settings: TraceSettings {
            max_depth: 1,
            ..TraceSettings::default()
        },
    };
    let camera = Camera {
        look_from: Vec3::new(0.0, 0.0, 4.2),
        look_at: Vec3::ZERO,
        vup: Vec3::Y,
        vfov: 32.0,
        ..Camera::default()
    };
    let view = ViewingTransform::new(&camera, SIZE, SIZE)?;
    Ok(trace_image(&tracer, &view, Sampler::SS3, &RenderConfig::default()).image)
}

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<Vec<PathBuf>, Box<dyn Error>> {
    let colour_only = render_sphere(color_hook())?;
    let bump_only = render_sphere(bump_hook())?;
    let both = render_sphere(Box::new(HookChain(vec![color_hook(), bump_hook()])))?;
    let path = out_dir.join("fig5_28_granite.png");
    write_png(
        &grid(&[colour_only, bump_only, both], 3, 4, [1.0; 3]),
        &path,
    )?;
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
