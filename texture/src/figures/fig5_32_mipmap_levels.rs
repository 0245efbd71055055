//! Fig. 5.32: the mipmap pyramid: each level halves the sides and each of its texels is the average of 2 × 2 texels of the level below.
//!
//! The levels drawn are [`MipMap::new`]'s own, texel by texel, for a 16 × 16
//! test texture; one 2 × 2 block of each level and the texel it becomes one
//! level up are outlined, and the printed values show that the texel is the
//! block's mean (as [`MipMap::texel`] reads them). The pyramid holds about
//! 4/3 of level 0's texels ([`MipMap::texel_count`]).
//!
//! `cargo run -p texture --example fig5_32_mipmap_levels` writes
//! `out/texture/fig5_32_mipmap_levels.svg`.

use crate::mipmap::MipMap;
use crate::texture::Texture;
use glam::{Vec2, Vec3};
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "texture",
    name: "fig5_32_mipmap_levels",
    label: "Fig. 5.32",
    caption: "The mipmap pyramid of a 16 × 16 texture, drawn texel by texel from texture::mipmap: \
    each level halves the sides; the outlined 2 × 2 block of one level averages to the outlined \
    texel of the next (the numbers are the red channel, read from the pyramid).",
    render,
};

/// The test texture: coloured 4 × 4 checks with a diagonal stripe, so every level differs.
pub fn test_texture() -> Texture {
    Texture::from_fn(16, 16, |a, b| {
        let check = (a / 4 + b / 4) % 2 == 0;
        let stripe = (a + b) % 8 < 2;
        match (check, stripe) {
            (_, true) => Vec3::new(0.95, 0.85, 0.2),
            (true, false) => Vec3::new(0.8, 0.15, 0.1),
            (false, false) => Vec3::new(0.1, 0.3, 0.75),
        }
    })
}

/// The sRGB fill of a linear colour.
pub fn fill(c: Vec3) -> String {
    let s = |x: f32| lighting::output::srgb8(x);
    format!("rgb({},{},{})", s(c.x), s(c.y), s(c.z))
}

/// Draws `level` of `mipmap` with its top left corner at `at` (pixels), `side` pixels wide.
pub fn draw_level(d: &mut Diagram, mipmap: &MipMap, level: usize, at: Vec2, side: f32) -> f32 {
    let l = mipmap.level(level);
    let texel = side / l.width() as f32;
    for b in 0..l.height() {
        for a in 0..l.width() {
            let c = mipmap.texel(level, a as i64, b as i64);
            let min = at + Vec2::new(a as f32, b as f32) * texel;
            d.rect_px(min, Vec2::splat(texel), &fill(c), "#ffffff");
        }
    }
    texel
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mipmap = MipMap::new(&test_texture());
    let mut d = Diagram::new(900.0, 420.0, Vec2::ZERO, Vec2::ONE, 0.0);
    let mut x = 20.0;
    let top = 60.0;
    let mut block_means = Vec::new();
    for level in 0..mipmap.level_count() {
        let l = mipmap.level(level);
        let side = 320.0 / 2f32.powi(level as i32);
        let texel = draw_level(&mut d, &mipmap, level, Vec2::new(x, top), side);
        d.text_px(
            Vec2::new(x + side / 2.0, top + side + 24.0),
            &format!("level {level}: {} × {}", l.width(), l.height()),
            15.0,
            Anchor::Middle,
            colour::SURFACE,
            false,
        );
        // The block (2, 2)-(3, 3) of this level, and its texel (1, 1) one level up.
        if level + 1 < mipmap.level_count() && l.width() >= 4 {
            let (a0, b0) = (2, 2);
            d.rect_px(
                Vec2::new(x + a0 as f32 * texel, top + b0 as f32 * texel),
                Vec2::splat(2.0 * texel),
                "none",
                "#000000",
            );
            let mean = (0..2)
                .flat_map(|i| (0..2).map(move |j| (i, j)))
                .map(|(i, j)| mipmap.texel(level, a0 + i, b0 + j).x)
                .sum::<f32>()
                / 4.0;
            let up = mipmap.texel(level + 1, a0 / 2, b0 / 2).x;
            block_means.push((level, mean, up));
        }
        if level > 0 {
            let (a1, b1) = (1.0, 1.0);
            d.rect_px(
                Vec2::new(x + a1 * texel, top + b1 * texel),
                Vec2::splat(texel),
                "none",
                "#000000",
            );
        }
        x += side + 30.0;
    }
    for (k, (level, mean, up)) in block_means.iter().enumerate() {
        d.text_px(
            Vec2::new(500.0, 270.0 + 22.0 * k as f32),
            &format!(
                "level {level} block mean R = {mean:.4}  →  level {} texel R = {up:.4}",
                level + 1
            ),
            14.0,
            Anchor::Start,
            colour::SURFACE,
            false,
        );
    }
    let ratio = mipmap.texel_count() as f32 / 256.0;
    d.text_px(
        Vec2::new(20.0, 30.0),
        &format!("the pyramid holds {ratio:.3} × level 0's texels"),
        16.0,
        Anchor::Start,
        colour::SURFACE,
        true,
    );
    let path = out_dir.join("fig5_32_mipmap_levels.svg");
    d.write(&path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "{} levels, {:.4} × level 0's texels.",
            mipmap.level_count(),
            ratio
        ),
    })
}
