//! Fig. 5.27: bump-mapped spheres, a regular bump and a noise bump (section 5.4.2).
//!
//! Three unit spheres ray traced by raytrace's Whitted tracer, one point
//! light, 3 × 3 supersampling. Left, the plain sphere; middle, a regular
//! pattern of dimples `P = A·sin(2π·20u)·sin(2π·10v)`, A = 0.01 ([`Dimples`], the
//! slopes analytic); right, a noise bump, `P = A·fBm(6·S(u, v))`, A = 0.012, Perlin's
//! fBm of 4 octaves evaluated at the sphere's point (so there is no seam),
//! its slopes by central differences ([`BumpFn`]). Each bump is a
//! [`BumpHook`] that replaces the tracer's normal by Blinn's n' of
//! Eq. (5.18). The bottom row magnifies 4 × (nearest neighbour) the upper
//! right limb of each sphere.
//!
//! What to look for:
//!
//! - the dimples and the noise catch the light and break up the highlight,
//!   as real bumps would: lit on the side facing the light, dark on the side
//!   facing away;
//! - **the silhouette stays smooth**: the magnified limbs are the same arc
//!   on all three, because a bump map changes the normal, never the surface.
//!   The example checks it: the set of pixels that show the background is
//!   identical, pixel for pixel, with and without the bumps.
//!
//! `cargo run --release -p texture --example fig5_27_bump_spheres`
//! writes `out/texture/fig5_27_bump_spheres.png`.

use glam::Vec3;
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
use texture::bump::{BumpFn, BumpHook, Dimples, TangentFrame, sphere_point};
use texture::procedural::Perlin;

/// The chapter's figure number.
pub const FIGURE: &str = "Fig. 5.27";
/// What the figure shows.
pub const CAPTION: &str = "Bump mapping (Blinn, Eq. 5.18): a plain sphere, a regular dimple \
    pattern and a Perlin-noise bump; the shading of the bumps changes, the silhouette does not \
    (bottom row: the upper-right limb of each, magnified 4x; the background pixels are identical).";

/// The background: dark blue, so that the silhouette is plain to see.
const BACKGROUND: Color = Color::new(0.02, 0.03, 0.08);
/// Each panel's size in pixels.
const SIZE: u32 = 240;

/// A pale grey plastic: diffuse, with a white highlight.
fn plastic() -> Material {
    Material {
        color: Color::new(0.75, 0.72, 0.68),
        k_a: 0.15,
        k_d: 0.75,
        k_s: 0.6,
        shininess: 40.0,
        ..Material::default()
    }
}

/// One sphere at the origin, with `hook`, rendered at `SIZE × SIZE`.
fn render_sphere(hook: Option<Box<dyn HitHook>>) -> Result<LinearImage, Box<dyn Error>> {
    let tracer = Tracer {
        world: World {
            objects: vec![Object {
                shape: Box::new(Sphere::new(Vec3::ZERO, 1.0)),
                material: plastic(),
                hook,
            }]
            .into(),
            lights: vec![Light::Point {
                position: Vec3::new(-4.0, 4.0, 6.0),
                intensity: Vec3::ONE,
            }],
            ambient_light: Vec3::ONE,
            background: BACKGROUND,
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

/// The pixels that show only the background (every ray of the pixel missed the sphere).
fn background_mask(image: &LinearImage) -> Vec<bool> {
    image
        .pixels()
        .map(|p| Color::from_array(p.0) == BACKGROUND)
        .collect()
}

/// The `side × side` square at `(x, y)` magnified `zoom` times, nearest neighbour.
fn magnify(image: &LinearImage, x: u32, y: u32, side: u32, zoom: u32) -> LinearImage {
    LinearImage::from_fn(side * zoom, side * zoom, |i, j| {
        *image.get_pixel(x + i / zoom, y + j / zoom)
    })
}

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<Vec<PathBuf>, Box<dyn Error>> {
    let dimples = BumpHook {
        bump: Dimples {
            amplitude: 0.01,
            cycles_u: 20.0,
            cycles_v: 10.0,
        },
        frame: TangentFrame::Sphere { radius: 1.0 },
    };
    let noise = Perlin::new(2027);
    let noise_bump = BumpHook {
        bump: BumpFn(move |u: f32, v: f32| {
            let p = sphere_point(f64::from(u), f64::from(v)).as_vec3();
            0.012 * noise.fbm(6.0 * p, 4)
        }),
        frame: TangentFrame::Sphere { radius: 1.0 },
    };
    let plain = render_sphere(None)?;
    let regular = render_sphere(Some(Box::new(dimples)))?;
    let bumpy = render_sphere(Some(Box::new(noise_bump)))?;
    // The claim of the figure, checked: a bump map leaves the silhouette alone.
    let silhouette = background_mask(&plain);
    for (name, image) in [("dimples", &regular), ("noise", &bumpy)] {
        if background_mask(image) != silhouette {
            return Err(format!("the {name} bump changed the silhouette").into());
        }
    }
    // The upper-right limb: the disc has radius ≈ 0.43·SIZE, so at 45° it passes through ≈ (0.80, 0.20)·SIZE.
    let (x, y, side) = (SIZE * 64 / 100, SIZE * 8 / 100, SIZE / 4);
    let zoom = |image: &LinearImage| magnify(image, x, y, side, 4);
    let panels = [
        zoom(&plain),
        zoom(&regular),
        zoom(&bumpy),
        plain,
        regular,
        bumpy,
    ];
    // The full views on top, the magnified limbs below them.
    let (limbs, views) = panels.split_at(3);
    let ordered: Vec<LinearImage> = views.iter().chain(limbs).cloned().collect();
    let path = out_dir.join("fig5_27_bump_spheres.png");
    write_png(&grid(&ordered, 3, 4, [1.0; 3]), &path)?;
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
