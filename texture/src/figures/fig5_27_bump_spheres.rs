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

use super::{View, ray_traced};
use crate::bump::{BumpFn, BumpHook, Dimples, TangentFrame, sphere_point};
use crate::procedural::Perlin;
use glam::Vec3;
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{LinearImage, grid, write_png};
use lighting::{Color, Light, Material};
use raytrace::sampling::Sampler;
use raytrace::sphere::Sphere;
use raytrace::tracer::{HitHook, Object};
use shading::camera::Camera;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "texture",
    name: "fig5_27_bump_spheres",
    label: "Fig. 5.27",
    caption: "Bump mapping (Blinn, Eq. 5.18): a plain sphere, a regular dimple \
    pattern and a Perlin-noise bump; the shading of the bumps changes, the silhouette does not \
    (bottom row: the upper-right limb of each, magnified 4x; the background pixels are identical).",
    render,
};

/// The unit sphere at the origin, seen head-on from +z and lit by one white
/// point light: the stage of Figs. 5.27 and 5.28 (and of exercise 13).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphereStudio {
    /// Where the point light is.
    pub light: Vec3,
    /// How far the eye is from the centre, on the +z axis.
    pub eye_distance: f32,
    /// The vertical field of view in degrees.
    pub vfov: f32,
    /// Width and height of the image in pixels.
    pub size: u32,
    /// The rays per pixel.
    pub sampler: Sampler,
    /// The colour where the rays miss.
    pub background: Color,
}

impl SphereStudio {
    /// The studio of Figs. 5.27 and 5.28: light at the upper left front, 240 × 240,
    /// 3 × 3 supersampling, a dark blue background so that the silhouette is plain to see.
    pub const FIGURES: SphereStudio = SphereStudio {
        light: Vec3::new(-4.0, 4.0, 6.0),
        eye_distance: 4.2,
        vfov: 32.0,
        size: 240,
        sampler: Sampler::SS3,
        background: Color::new(0.02, 0.03, 0.08),
    };

    /// The sphere of `material`, with `hook` (a texture, a bump map, both), ray traced.
    pub fn render(
        &self,
        material: Material,
        hook: Option<Box<dyn HitHook>>,
    ) -> Result<LinearImage, Box<dyn Error>> {
        let sphere = Object {
            shape: Box::new(Sphere::new(Vec3::ZERO, 1.0)),
            material,
            hook,
        };
        let light = Light::Point {
            position: self.light,
            intensity: Color::ONE,
        };
        let view = View {
            camera: Camera {
                look_from: Vec3::new(0.0, 0.0, self.eye_distance),
                look_at: Vec3::ZERO,
                vup: Vec3::Y,
                vfov: self.vfov,
                ..Camera::default()
            },
            width: self.size,
            height: self.size,
            sampler: self.sampler,
        };
        ray_traced(vec![sphere], vec![light], self.background, &view)
    }

    /// The pixels that show only the background (every ray of the pixel
    /// missed the sphere): the silhouette, which a bump map must not change.
    pub fn background_mask(&self, image: &LinearImage) -> Vec<bool> {
        image
            .pixels()
            .map(|p| Color::from_array(p.0) == self.background)
            .collect()
    }
}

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

/// The `side × side` square at `(x, y)` magnified `zoom` times, nearest neighbour.
fn magnify(image: &LinearImage, x: u32, y: u32, side: u32, zoom: u32) -> LinearImage {
    LinearImage::from_fn(side * zoom, side * zoom, |i, j| {
        *image.get_pixel(x + i / zoom, y + j / zoom)
    })
}

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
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
    let studio = SphereStudio::FIGURES;
    let plain = studio.render(plastic(), None)?;
    let regular = studio.render(plastic(), Some(Box::new(dimples)))?;
    let bumpy = studio.render(plastic(), Some(Box::new(noise_bump)))?;
    // The claim of the figure, checked: a bump map leaves the silhouette alone.
    let silhouette = studio.background_mask(&plain);
    for (name, image) in [("dimples", &regular), ("noise", &bumpy)] {
        if studio.background_mask(image) != silhouette {
            return Err(format!("the {name} bump changed the silhouette").into());
        }
    }
    // The upper-right limb: the disc has radius ≈ 0.43·size, so at 45° it passes through ≈ (0.80, 0.20)·size.
    let size = studio.size;
    let (x, y, side) = (size * 64 / 100, size * 8 / 100, size / 4);
    let zoom = |image: &LinearImage| magnify(image, x, y, side, 4);
    // The full views on top, the magnified limbs below them.
    let limbs = [zoom(&plain), zoom(&regular), zoom(&bumpy)];
    let panels: Vec<LinearImage> = [plain, regular, bumpy].into_iter().chain(limbs).collect();
    let path = out_dir.join(format!("{}.png", FIGURE.name));
    write_png(&grid(&panels, 3, 4, [1.0; 3]), &path)?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
