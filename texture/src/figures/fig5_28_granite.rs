//! Fig. 5.28: granite as a colour texture, as a bump map, and as both (section 5.4).
//!
//! Extends `fig5_27_bump_spheres`: the same sphere and light ([`SphereStudio`]), now with one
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
//! granite. The silhouette is the same smooth circle in all three (checked).
//!
//! `cargo run --release -p texture --example fig5_28_granite`
//! writes `out/texture/fig5_28_granite.png`.

use super::fig5_27_bump_spheres::SphereStudio;
use crate::bump::{BumpFn, BumpHook, TangentFrame};
use crate::mapping::{HookChain, LinearMap, Mapping, TextureHook};
use crate::procedural::{Granite, Perlin};
use glam::Vec2;
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{grid, write_png};
use lighting::{Color, Material};
use raytrace::tracer::HitHook;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "texture",
    name: "fig5_28_granite",
    label: "Fig. 5.28",
    caption: "One granite pattern (Perlin turbulence) three ways: as a colour \
    texture (painted on, smooth), as a bump map (rough grey stone), and as both (polished granite).",
    render,
};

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

/// A light grey stone, polished: a white highlight.
fn stone() -> Material {
    Material {
        color: Color::splat(0.85),
        k_a: 0.15,
        k_d: 0.75,
        k_s: 0.5,
        shininess: 60.0,
        ..Material::default()
    }
}

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let studio = SphereStudio::FIGURES;
    let colour_only = studio.render(stone(), Some(color_hook()))?;
    let bump_only = studio.render(stone(), Some(bump_hook()))?;
    let both_hooks = HookChain(vec![color_hook(), bump_hook()]);
    let both = studio.render(stone(), Some(Box::new(both_hooks)))?;
    // The silhouette is the colour texture's: the bump map does not move it.
    let silhouette = studio.background_mask(&colour_only);
    if studio.background_mask(&bump_only) != silhouette
        || studio.background_mask(&both) != silhouette
    {
        return Err("the granite's bump changed the silhouette".into());
    }
    let path = out_dir.join(format!("{}.png", FIGURE.name));
    write_png(
        &grid(&[colour_only, bump_only, both], 3, 4, [1.0; 3]),
        &path,
    )?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
