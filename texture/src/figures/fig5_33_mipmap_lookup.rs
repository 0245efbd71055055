//! Fig. 5.33: the colour of a pixel from a mipmap: its footprint gives λ, and trilinear filtering blends bilinear lookups in levels ⌊λ⌋ and ⌊λ⌋ + 1.
//!
//! One pixel's [`Footprint`] (its (s, t) and derivatives) over Fig. 5.32's
//! texture. λ is [`MipMap::lambda`] (OpenGL's rule); the footprint is drawn
//! on level 0 and on the two levels the lookup reads, each with the 2 × 2
//! texels its bilinear lookup ([`MipMap::bilinear`]) blends; the swatches
//! are T_L, T_(L+1) and their blend T = (1 − f)·T_L + f·T_(L+1), which is
//! what [`MipMap::trilinear`] returns (the difference is printed).
//!
//! `cargo run -p texture --example fig5_33_mipmap_lookup` writes
//! `out/texture/fig5_33_mipmap_lookup.svg`.

use super::fig5_32_mipmap_levels::{draw_level, fill, test_texture};
use crate::footprint::{Footprint, LevelRule};
use crate::mipmap::MipMap;
use glam::Vec2;
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "texture",
    name: "fig5_33_mipmap_lookup",
    label: "Fig. 5.33",
    caption: "A mipmap lookup, from texture::mipmap: one pixel's footprint (outlined) gives λ; \
    trilinear filtering reads 2 × 2 texels (dotted) bilinearly in levels ⌊λ⌋ and ⌊λ⌋ + 1 and \
    blends them by f = λ − ⌊λ⌋. The swatches are the two bilinear values and the blend, which \
    equals MipMap::trilinear.",
    render,
};

/// The pixel's footprint: about 2.6 texels of level 0 wide, a little sheared.
pub fn footprint() -> Footprint {
    Footprint {
        st: Vec2::new(0.40, 0.55),
        dst_dx: Vec2::new(2.6 / 16.0, 0.4 / 16.0),
        dst_dy: Vec2::new(-0.3 / 16.0, 2.2 / 16.0),
    }
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mipmap = MipMap::new(&test_texture());
    let fp = footprint();
    let lambda = mipmap.lambda(&fp, LevelRule::OpenGl);
    let level = lambda.floor() as usize;
    let f = lambda - level as f32;
    let lower = mipmap.bilinear(level, fp.st).value;
    let upper = mipmap.bilinear(level + 1, fp.st).value;
    let blend = lower.lerp(upper, f);
    let trilinear = mipmap.trilinear(&fp, LevelRule::OpenGl).value;

    let mut d = Diagram::new(960.0, 420.0, Vec2::ZERO, Vec2::ONE, 0.0);
    let side = 260.0;
    let top = 70.0;
    let mut x = 20.0;
    for (k, l) in [0, level, level + 1].into_iter().enumerate() {
        let at = Vec2::new(x, top);
        let texel = draw_level(&mut d, &mipmap, l, at, side);
        // The footprint parallelogram st ± ½ dst_dx ± ½ dst_dy.
        let corner =
            |i: f32, j: f32| at + (fp.st + 0.5 * i * fp.dst_dx + 0.5 * j * fp.dst_dy) * side;
        let quad = [
            corner(-1.0, -1.0),
            corner(1.0, -1.0),
            corner(1.0, 1.0),
            corner(-1.0, 1.0),
        ];
        let pts: Vec<String> = quad
            .iter()
            .map(|p| format!("{:.1},{:.1}", p.x, p.y))
            .collect();
        d.raw(&format!(
            "<polygon points=\"{}\" fill=\"none\" stroke=\"#000000\" stroke-width=\"3\"/>",
            pts.join(" ")
        ));
        let centre = at + fp.st * side;
        d.raw(&format!(
            "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"4\" fill=\"#000000\"/>",
            centre.x, centre.y
        ));
        if k > 0 {
            // The 2 × 2 texels the bilinear lookup reads: around (s·w − ½, t·h − ½).
            let n = mipmap.level(l).width() as f32;
            let a0 = (fp.st.x * n - 0.5).floor();
            let b0 = (fp.st.y * n - 0.5).floor();
            d.raw(&format!(
                "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"none\" stroke=\"#ffffff\" stroke-width=\"3\" stroke-dasharray=\"5 4\"/>",
                at.x + a0 * texel,
                at.y + b0 * texel,
                2.0 * texel,
                2.0 * texel
            ));
        }
        let title = match k {
            0 => "(a) footprint on level 0".to_string(),
            1 => format!("(b) level ⌊λ⌋ = {l}: T_L"),
            _ => format!("(c) level ⌊λ⌋ + 1 = {l}: T_(L+1)"),
        };
        d.text_px(
            Vec2::new(x, top - 14.0),
            &title,
            16.0,
            Anchor::Start,
            "#000000",
            true,
        );
        x += side + 40.0;
    }
    let y = top + side + 30.0;
    for (k, (name, c)) in [
        ("T_L", lower),
        ("T_(L+1)", upper),
        ("T = (1 − f)·T_L + f·T_(L+1)", blend),
    ]
    .into_iter()
    .enumerate()
    {
        let at = Vec2::new(20.0 + 300.0 * k as f32, y);
        d.rect_px(at, Vec2::new(40.0, 40.0), &fill(c), colour::SURFACE);
        d.text_px(
            at + Vec2::new(50.0, 26.0),
            name,
            15.0,
            Anchor::Start,
            colour::SURFACE,
            false,
        );
    }
    d.text_px(
        Vec2::new(20.0, 30.0),
        &format!(
            "λ = {lambda:.3}, f = {f:.3}; |T − MipMap::trilinear| = {:.1e}",
            (blend - trilinear).abs().max_element()
        ),
        16.0,
        Anchor::Start,
        colour::SURFACE,
        true,
    );
    let path = out_dir.join("fig5_33_mipmap_lookup.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!("λ = {lambda:.4}, f = {f:.4}."),
    })
}
