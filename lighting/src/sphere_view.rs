//! The analytic sphere that every lighting figure shades.
//!
//! A lighting figure needs no mesh and no ray tracer: the unit sphere seen
//! along −z by a distant (orthographic) viewer has, at image point `(x, y)`
//! inside the unit disk, the surface point and normal `N = (x, y, √(1 − x² − y²))`
//! and the view direction `V = (0, 0, 1)`, exactly. So a figure shows the
//! lighting model and nothing else: no tessellation, no interpolation.
//!
//! Each pixel averages a 3×3 grid of such points, so the silhouette is
//! smooth; inside the disk that average only blurs the shading by a third of
//! a pixel.

use crate::Color;
use crate::local::ShadingPoint;
use crate::output::LinearImage;
use glam::Vec3;

/// Sub-samples per pixel along each axis (3×3 = 9 per pixel) to smooth the silhouette.
pub const SAMPLES_PER_AXIS: u32 = 3;

/// The fraction of the image's half-width the sphere's radius takes (a small margin around it).
pub const SPHERE_FILL: f32 = 0.9;

/// Renders the unit sphere at the centre of a `size` × `size` image, shading each point with `shade`.
///
/// `shade` gets the [`ShadingPoint`] (position = normal on the unit sphere,
/// `to_viewer` = +z) and returns its linear colour; points off the sphere get
/// `background`. Pixel `(i, j)` (column, row from the top) covers
/// `[i, i+1) × [j, j+1)`, and y in the scene grows upwards.
///
/// ```
/// use lighting::{sphere_view::render_sphere, Vec3};
/// let img = render_sphere(16, Vec3::ZERO, |p| p.normal.z * Vec3::ONE);
/// let centre = img.get_pixel(8, 8);
/// assert!(centre[0] > 0.9); // facing the viewer
/// assert_eq!(img.get_pixel(0, 0)[0], 0.0); // background
/// ```
pub fn render_sphere(
    size: u32,
    background: Color,
    shade: impl Fn(&ShadingPoint) -> Color,
) -> LinearImage {
    let n = SAMPLES_PER_AXIS;
    let mut image = LinearImage::new(size, size);
    for (i, j, pixel) in image.enumerate_pixels_mut() {
        let mut sum = Color::ZERO;
        for a in 0..n {
            for b in 0..n {
                // Sub-sample centre in pixel units, then in [-1/FILL, 1/FILL] with y up.
                let px = i as f32 + (a as f32 + 0.5) / n as f32;
                let py = j as f32 + (b as f32 + 0.5) / n as f32;
                let x = (2.0 * px / size as f32 - 1.0) / SPHERE_FILL;
                let y = (1.0 - 2.0 * py / size as f32) / SPHERE_FILL;
                let z_sqr = 1.0 - x * x - y * y;
                sum += if z_sqr >= 0.0 {
                    let normal = Vec3::new(x, y, z_sqr.sqrt()).normalize();
                    shade(&ShadingPoint {
                        position: normal,
                        normal,
                        to_viewer: Vec3::Z,
                    })
                } else {
                    background
                };
            }
        }
        let c = sum / (n * n) as f32;
        *pixel = image::Rgb([c.x, c.y, c.z]);
    }
    image
}

/// Renders the unit sphere lit by one directional light through a BRDF (5.1.5).
///
/// Each point gets the radiance `L = E · f(l, v) · max(0, n·l)` (grey) for
/// the irradiance `E` = `irradiance` of a light in direction `to_light`
/// (unit length, pointing *towards* the light), with `v` = +z, on a black
/// background. The reflection integral of [`crate::brdf`] with a single
/// distant light.
///
/// ```
/// use lighting::brdf::Lambertian;
/// use lighting::sphere_view::render_brdf;
/// use lighting::Vec3;
/// let img = render_brdf(16, &Lambertian { k_d: 1.0 }, Vec3::Z, std::f32::consts::PI);
/// assert!((img.get_pixel(8, 8)[0] - 1.0).abs() < 0.05); // E·(1/π)·cos 0 with E = π
/// ```
pub fn render_brdf<B: crate::brdf::Brdf + ?Sized>(
    size: u32,
    brdf: &B,
    to_light: Vec3,
    irradiance: f32,
) -> LinearImage {
    render_sphere(size, Color::ZERO, |p| {
        let cos_l = p.normal.dot(to_light).max(0.0);
        Color::splat(irradiance * brdf.eval(p.normal, to_light, p.to_viewer) * cos_l)
    })
}

/// The relative RMS difference of two images of the same size, all channels:
/// `√(Σ (a − b)² / Σ b²)`, with `b` the reference (0 if `b` is black).
///
/// ```
/// use lighting::sphere_view::{relative_rms_difference, render_sphere};
/// use lighting::Vec3;
/// let a = render_sphere(8, Vec3::ZERO, |_| Vec3::splat(0.5));
/// let b = render_sphere(8, Vec3::ZERO, |_| Vec3::splat(0.4));
/// assert!((relative_rms_difference(&a, &b) - 0.25).abs() < 1e-6);
/// ```
pub fn relative_rms_difference(image: &LinearImage, reference: &LinearImage) -> f64 {
    let (mut difference, mut norm) = (0.0f64, 0.0f64);
    for (a, b) in image.pixels().zip(reference.pixels()) {
        for c in 0..3 {
            let (a, b) = (f64::from(a[c]), f64::from(b[c]));
            difference += (a - b) * (a - b);
            norm += b * b;
        }
    }
    if norm == 0.0 {
        0.0
    } else {
        (difference / norm).sqrt()
    }
}
