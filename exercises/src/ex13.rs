//! # Exercise 13: colour textures versus geometric textures
//!
//! **The question** (习题 13). What is texture mapping, and how does a
//! texture that changes a surface's *colour* (a colour or image texture)
//! differ from one that changes its *geometry*, or how the geometry looks
//! (bump mapping, which perturbs the normal; displacement mapping, which
//! moves the surface)? Show the difference on a sphere: [`hook`] gives it
//! each texture, [`colour_versus_bump`] renders and measures the three.
//!
//! **The answer.**
// ANSWER: ex13
//! Texture mapping gives each point of a surface a value looked up in a
//! texture through the point's surface coordinates, `(u, v) → (s, t)`
//! ([`texture::mapping::Mapping`]), at the moment the point is shaded. The
//! two kinds differ in what that value replaces: they enter the lighting
//! model at different places.
//!
//! ```text
//! I = Ka·Ia·C + Σ_i I_i·(Kd·C·(N·L_i) + Ks·(N·H_i)^n)
//!            ^               ^  ^           ^
//!            colour texture: C              bump map: N (and so N·L and N·H)
//! ```
//!
//! - A **colour texture** replaces C, the colour that filters the ambient
//!   and diffuse terms. The normal is untouched, so the shading's geometry is
//!   that of the smooth surface: the highlight (which C does not filter) has
//!   exactly the same shape and brightness, and the surface looks painted.
//! - A **bump map** (Blinn, Eqs. 5.17-5.18; [`texture::bump`]) replaces N
//!   by the normal of a displaced surface, without displacing it. Everything
//!   that depends on N changes, diffuse and highlight alike, so the surface
//!   looks rough; but the surface itself has not moved, so its silhouette,
//!   its shadow and its intersection with other objects are those of the
//!   smooth surface. Only *displacement mapping* (moving the points, then
//!   shading) changes the silhouette, at the price of real geometry.
//!
//! [`colour_versus_bump`] shows it on a sphere (ray traced at 96 × 96, one
//! ray per pixel): plain, with a checker colour texture, and with a dimple
//! bump map, each once with the full model and once with the highlight term
//! alone (Ka = Kd = 0). Measured (the tests check each fact):
//!
//! | | plain | colour texture | bump map |
//! |---|---|---|---|
//! | silhouette (pixels showing the sphere) | 5,172 | 5,172, the same pixels | 5,172, the same pixels |
//! | full model: sphere pixels changed from plain | | 100 % | 91 % |
//! | highlight alone: pixels changed from plain | | 0 (identical, bit for bit) | 91 % |
//!
//! (The 9 % that the bump leaves alone face away from the light: only the
//! ambient term `Ka·Ia·C` reaches them, and it does not depend on N. Were the
//! ambient light itself direction-dependent, an environment map, they would
//! change too.)
//!
//! Written to `out/exercises/ex13_colour_vs_bump.png`: top row the full
//! model, bottom row the highlight alone; left to right plain, colour, bump.
// ANSWER_END: ex13
//!
//! See also: [`texture::mapping::TextureHook`], [`texture::bump::BumpHook`],
//! and the figures `fig5_27_bump_spheres` and `fig5_28_granite`.

use glam::Vec3;
use lighting::output::{LinearImage, grid, write_png};
use lighting::{Color, Material};
use raytrace::sampling::Sampler;
use raytrace::tracer::HitHook;
use std::error::Error;
use std::path::{Path, PathBuf};
use texture::bump::{BumpHook, Dimples, TangentFrame};
use texture::figures::fig5_27_bump_spheres::SphereStudio;
use texture::mapping::{LinearMap, Mapping, TextureHook};
use texture::procedural::Checker;

/// The sphere of Fig. 5.27's studio, smaller and one ray per pixel: 96 × 96,
/// and a background colour that no lit pixel of the sphere has.
pub const STUDIO: SphereStudio = SphereStudio {
    light: Vec3::new(-3.0, 4.0, 6.0),
    eye_distance: 4.0,
    vfov: 34.0,
    size: 96,
    sampler: Sampler::Centre,
    background: Color::new(0.0, 0.0, 0.25),
};

/// Which texture the sphere wears.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// No texture.
    Plain,
    /// A checker colour texture (8 × 4 squares over the sphere's (u, v)).
    Colour,
    /// A bump map of dimples, `P = 0.02·sin(2π·10u)·sin(2π·5v)`.
    Bump,
}

/// What the renders measure.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    /// Pixels that show the sphere (not the background) in the plain render.
    pub sphere_pixels: usize,
    /// Whether the colour-textured sphere covers exactly the plain sphere's pixels.
    pub colour_keeps_silhouette: bool,
    /// Whether the bump-mapped sphere covers exactly the plain sphere's pixels.
    pub bump_keeps_silhouette: bool,
    /// Full model: the fraction of the sphere's pixels that the colour texture changes.
    pub colour_changed: f64,
    /// Full model: the fraction of the sphere's pixels that the bump map changes.
    pub bump_changed: f64,
    /// Highlight alone: the fraction of the sphere's pixels that the colour texture changes.
    pub colour_changed_highlight: f64,
    /// Highlight alone: the fraction of the sphere's pixels that the bump map changes.
    pub bump_changed_highlight: f64,
    /// The image written.
    pub file: PathBuf,
}

/// The sphere's hook for a variant: what the tracer calls at each hit to texture it.
pub fn hook(variant: Variant) -> Option<Box<dyn HitHook>> {
    // ANSWER: ex13
    match variant {
        Variant::Plain => None,
        Variant::Colour => Some(Box::new(TextureHook {
            texture: Checker::new(Color::new(0.9, 0.2, 0.1), Color::new(0.9, 0.85, 0.3), 8, 4),
            mapping: Mapping::Parameters(LinearMap::IDENTITY),
        })),
        Variant::Bump => Some(Box::new(BumpHook {
            bump: Dimples {
                amplitude: 0.02,
                cycles_u: 10.0,
                cycles_v: 5.0,
            },
            frame: TangentFrame::Sphere { radius: 1.0 },
        })),
    }
    // ANSWER_END: ex13
}

/// The unit sphere ray traced in [`STUDIO`], one ray per pixel; `highlight_only` sets Ka = Kd = 0.
pub fn render_sphere(variant: Variant, highlight_only: bool) -> LinearImage {
    let mut material = Material {
        color: Color::splat(0.8),
        k_a: 0.15,
        k_d: 0.75,
        k_s: 0.7,
        shininess: 30.0,
        ..Material::default()
    };
    if highlight_only {
        (material.k_a, material.k_d) = (0.0, 0.0);
    }
    STUDIO
        .render(material, hook(variant))
        .expect("the studio's camera is not degenerate")
}

/// For each pixel: does it show the sphere (is it not the background)?
pub fn silhouette(image: &LinearImage) -> Vec<bool> {
    STUDIO
        .background_mask(image)
        .into_iter()
        .map(|background| !background)
        .collect()
}

/// The fraction of the pixels in `mask` where `a` and `b` differ (any channel, at all).
fn changed_fraction(a: &LinearImage, b: &LinearImage, mask: &[bool]) -> f64 {
    let changed = a
        .pixels()
        .zip(b.pixels())
        .zip(mask)
        .filter(|((p, q), inside)| **inside && p != q)
        .count();
    changed as f64 / mask.iter().filter(|m| **m).count().max(1) as f64
}

/// Renders the six images, writes them as one grid to `out_dir/ex13_colour_vs_bump.png`, and measures them.
pub fn colour_versus_bump(out_dir: &Path) -> Result<Comparison, Box<dyn Error>> {
    // ANSWER: ex13
    let variants = [Variant::Plain, Variant::Colour, Variant::Bump];
    let full: Vec<LinearImage> = variants.iter().map(|&v| render_sphere(v, false)).collect();
    let highlight: Vec<LinearImage> = variants.iter().map(|&v| render_sphere(v, true)).collect();
    let mask = silhouette(&full[0]);
    let comparison = Comparison {
        sphere_pixels: mask.iter().filter(|m| **m).count(),
        colour_keeps_silhouette: silhouette(&full[1]) == mask,
        bump_keeps_silhouette: silhouette(&full[2]) == mask,
        colour_changed: changed_fraction(&full[0], &full[1], &mask),
        bump_changed: changed_fraction(&full[0], &full[2], &mask),
        colour_changed_highlight: changed_fraction(&highlight[0], &highlight[1], &mask),
        bump_changed_highlight: changed_fraction(&highlight[0], &highlight[2], &mask),
        file: out_dir.join("ex13_colour_vs_bump.png"),
    };
    std::fs::create_dir_all(out_dir)?;
    let panels: Vec<LinearImage> = full.into_iter().chain(highlight).collect();
    write_png(&grid(&panels, 3, 2, [1.0; 3]), &comparison.file)?;
    Ok(comparison)
    // ANSWER_END: ex13
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::OnceLock;

    /// The renders are shared by the tests (rendered once).
    fn comparison() -> &'static Comparison {
        static COMPARISON: OnceLock<Comparison> = OnceLock::new();
        COMPARISON.get_or_init(|| {
            let c = colour_versus_bump(&lighting::output::out_dir("exercises").unwrap()).unwrap();
            eprintln!("{c:?}");
            c
        })
    }

    #[test]
    fn neither_texture_changes_the_silhouette() {
        let c = comparison();
        assert!(c.sphere_pixels > 4000, "{} pixels", c.sphere_pixels);
        assert!(c.colour_keeps_silhouette);
        assert!(c.bump_keeps_silhouette);
    }

    #[test]
    fn both_textures_change_the_inside_of_the_silhouette() {
        let c = comparison();
        assert!(c.colour_changed > 0.3, "colour {}", c.colour_changed);
        assert!(c.bump_changed > 0.8, "bump {}", c.bump_changed);
    }

    #[test]
    fn a_colour_texture_leaves_the_highlight_exactly_as_it_was() {
        assert_eq!(comparison().colour_changed_highlight, 0.0);
        assert_eq!(
            render_sphere(Variant::Colour, true),
            render_sphere(Variant::Plain, true)
        );
    }

    #[test]
    fn a_bump_map_changes_the_highlight() {
        assert!(comparison().bump_changed_highlight > 0.8);
    }

    #[test]
    fn the_renders_are_written() {
        assert!(comparison().file.exists());
    }
}
