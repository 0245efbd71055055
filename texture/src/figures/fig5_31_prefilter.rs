//! Fig. 5.31: two prefilters of one pixel of the receding checkerboard: (a) Catmull's
//! subdivision of its pre-image, (b) Crow's summed-area table over its bounding box.
//!
//! The pixel is one of the far rows of the benchmark's checkerboard
//! ([`Checkerboard::BENCHMARK`]), on a 32 × 32 texture of 4 texels per check,
//! so that its pre-image in the texture is a thin slanted quadrilateral over
//! a few checks. Both panels draw the texel grid there (white and grey
//! texels, the texture's own values) and, thick, the pre-image: the pixel's
//! four corners mapped onto the plane ([`SurfaceView::surface`]) and into
//! texels.
//!
//! - (a) the final [`Piece`]s of [`catmull_pieces`] with Catmull's rule (a
//!   piece is split until it projects within one pixel): the (s, t)
//!   rectangles whose texels are averaged, weighted by the area they project
//!   to, small near the pre-image's edges where the subdivision is finest.
//! - (b) the pre-image's bounding box `[x0, x1] × [y0, y1]` (Catmull's start
//!   piece, what the summed-area filter averages) and the four table entries
//!   [`SummedAreaTable::box_average`] combines, with their signs:
//!   `S(x1, y1) − S(x0, y1) − S(x1, y0) + S(x0, y0)`, divided by the area.
//!
//! The measured line gives the number of pieces, both averages, the box's
//! average summed texel by texel (the table is exact: the two agree), and
//! the pixel's true average (a 64 × 64 grid of film samples of the analytic
//! checkerboard): Catmull's pieces follow the pre-image, the box takes in
//! texels the pixel does not see.
//!
//! `cargo run --release -p texture --example fig5_31_prefilter` writes
//! `out/texture/fig5_31_prefilter.svg`.

use crate::catmull::{Piece, Subdivision, SurfaceView, catmull_pieces};
use crate::checkerboard::{Checkerboard, TO_ST, checker, checker_texture};
use crate::sat::SummedAreaTable;
use crate::texture::Texture;
use glam::{DVec2, Vec2};
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "texture",
    name: "fig5_31_prefilter",
    label: "Fig. 5.31",
    caption: "Prefiltering one far pixel of the receding checkerboard, over the texel grid, with \
    the pixel's pre-image outlined: (a) Catmull subdivides the surface until each piece maps \
    within the pixel (texture::catmull) and averages each piece's texels; (b) Crow's \
    summed-area table averages the pre-image's bounding box from four table entries \
    (texture::sat), with the signs drawn at the corners.",
    render,
};

/// The texture's size in texels (4 texels per check).
pub const TEXTURE_SIZE: u32 = 32;

/// The pixel drawn: column and row of the benchmark's 512 × 256 image (a far row, right of centre).
pub const PIXEL: (u32, u32) = (400, 20);

/// A film point's position in texels of the texture: `(s, t)·n`.
fn texels_of_uv(uv: DVec2) -> Vec2 {
    let n = TEXTURE_SIZE as f64;
    let st = uv * TO_ST.scale.as_dvec2() + TO_ST.offset.as_dvec2();
    (st * n).as_vec2()
}

/// The pixel's pre-image in texels: its four corners mapped onto the plane, in order round it.
pub fn pre_image(view: &Checkerboard, (i, j): (u32, u32)) -> [Vec2; 4] {
    let (x, y) = (i as f64, j as f64);
    [(x, y), (x + 1.0, y), (x + 1.0, y + 1.0), (x, y + 1.0)]
        .map(|(px, py)| texels_of_uv(view.surface(DVec2::new(px, py))))
}

/// The box average summed texel by texel: every texel weighted by its overlap with `[lo, hi]`.
pub fn box_average_by_texels(texture: &Texture, lo: DVec2, hi: DVec2) -> f64 {
    let mut sum = 0.0;
    for b in lo.y.floor() as i64..hi.y.ceil() as i64 {
        for a in lo.x.floor() as i64..hi.x.ceil() as i64 {
            let w = (hi.x.min(a as f64 + 1.0) - lo.x.max(a as f64)).max(0.0)
                * (hi.y.min(b as f64 + 1.0) - lo.y.max(b as f64)).max(0.0);
            sum += w * texture.texel(a, b).x as f64;
        }
    }
    sum / ((hi.x - lo.x) * (hi.y - lo.y))
}

/// The pixel's true value: the analytic checkerboard averaged over `samples²` film points.
pub fn pixel_average(view: &Checkerboard, (i, j): (u32, u32), samples: u32) -> f64 {
    let mut sum = 0.0;
    for b in 0..samples {
        for a in 0..samples {
            let film = DVec2::new(
                i as f64 + (a as f64 + 0.5) / samples as f64,
                j as f64 + (b as f64 + 0.5) / samples as f64,
            );
            let uv = view.surface(film);
            sum += checker(uv.x, uv.y);
        }
    }
    sum / (samples * samples) as f64
}

/// A panel over the texels `min..max`: the texel grid and the pre-image outlined.
fn texel_panel(texture: &Texture, min: Vec2, max: Vec2, quad: &[Vec2; 4], label: &str) -> Diagram {
    let mut d = Diagram::new(560.0, 620.0, min, max, 70.0);
    d.panel_label(label);
    for b in min.y as i64..max.y as i64 {
        for a in min.x as i64..max.x as i64 {
            let fill = if texture.texel(a, b).x > 0.5 {
                "#ffffff"
            } else {
                "#c8c8c8"
            };
            let (x, y) = (a as f32, b as f32);
            d.polygon(
                &[
                    Vec2::new(x, y),
                    Vec2::new(x + 1.0, y),
                    Vec2::new(x + 1.0, y + 1.0),
                    Vec2::new(x, y + 1.0),
                ],
                fill,
                "#9a9a9a",
                0.7,
            );
        }
    }
    d.polygon(quad, "none", "#000000", 3.0);
    d
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let view = Checkerboard::BENCHMARK;
    let texture = checker_texture(TEXTURE_SIZE);
    let sat = SummedAreaTable::new(&texture);
    let rule = Subdivision::ProjectedSize { limit: 1.0 };
    let (catmull, pieces) = catmull_pieces(&view, &TO_ST, &sat, rule, PIXEL.0, PIXEL.1);
    let quad = pre_image(&view, PIXEL);
    let lo = quad.iter().copied().fold(Vec2::INFINITY, Vec2::min);
    let hi = quad.iter().copied().fold(Vec2::NEG_INFINITY, Vec2::max);
    let (min, max) = ((lo - 1.0).floor(), (hi + 1.0).ceil());
    let (box_lo, box_hi) = (lo.as_dvec2(), hi.as_dvec2());
    let crow = sat.box_average(box_lo, box_hi);
    let by_texels = box_average_by_texels(&texture, box_lo, box_hi);
    let truth = pixel_average(&view, PIXEL, 64);

    // (a) Catmull's pieces.
    let mut a = texel_panel(&texture, min, max, &quad, "(a) Catmull: subdivision");
    let to_texels = |p: DVec2| texels_of_uv(p);
    for piece in &pieces {
        let Piece { lo, hi } = *piece;
        let corners = Piece { lo, hi }.corners().map(to_texels);
        a.polygon(&corners, "#1f4e9e30", colour::NORMAL, 1.2);
    }
    a.polygon(&quad, "none", "#000000", 3.0);
    a.text_px(
        Vec2::new(10.0, 584.0),
        &format!(
            "{} pieces, each projecting within the pixel: average {:.3}",
            pieces.len(),
            catmull.value.x
        ),
        15.0,
        Anchor::Start,
        colour::SURFACE,
        false,
    );
    a.text_px(
        Vec2::new(10.0, 606.0),
        &format!("the pixel's true average: {truth:.3}"),
        15.0,
        Anchor::Start,
        colour::SURFACE,
        false,
    );

    // (b) Crow's summed-area table.
    let mut b = texel_panel(&texture, min, max, &quad, "(b) Crow: summed-area table");
    let (x0, y0, x1, y1) = (lo.x, lo.y, hi.x, hi.y);
    let corners = [
        Vec2::new(x0, y0),
        Vec2::new(x1, y0),
        Vec2::new(x1, y1),
        Vec2::new(x0, y1),
    ];
    b.polygon(&corners, "#c7780030", colour::LIGHT, 2.5);
    // Each entry sums everything left of and below its corner: dashed lines towards the origin.
    for c in corners {
        b.line(c, Vec2::new(min.x, c.y), colour::CONSTRUCTION, 1.2, true);
        b.line(c, Vec2::new(c.x, min.y), colour::CONSTRUCTION, 1.2, true);
    }
    let entry = |x: f32, y: f32| sat.integral(x as f64, y as f64).0.x;
    let signed = [
        (corners[2], "+", "S(x1, y1)", Vec2::new(1.0, 1.0)),
        (corners[3], "−", "S(x0, y1)", Vec2::new(-1.0, 1.0)),
        (corners[1], "−", "S(x1, y0)", Vec2::new(1.0, -1.0)),
        (corners[0], "+", "S(x0, y0)", Vec2::new(-1.0, -1.0)),
    ];
    for (c, sign, name, out) in signed {
        b.dot(c, colour::REFLECTED);
        let px = b.to_px(c) + Vec2::new(out.x * 8.0, -out.y * 12.0 + 6.0);
        let anchor = if out.x > 0.0 {
            Anchor::Start
        } else {
            Anchor::End
        };
        b.text_px(
            px,
            &format!("{sign}{name}"),
            16.0,
            anchor,
            colour::REFLECTED,
            true,
        );
    }
    let values: Vec<String> = signed
        .iter()
        .map(|&(c, sign, _, _)| format!("{sign} {:.1}", entry(c.x, c.y)))
        .collect();
    b.text_px(
        Vec2::new(10.0, 584.0),
        &format!(
            "({}) / {:.2} = {:.3}",
            values.join(" ").trim_start_matches("+ "),
            (x1 - x0) * (y1 - y0),
            crow.value.x
        ),
        15.0,
        Anchor::Start,
        colour::SURFACE,
        false,
    );
    b.text_px(
        Vec2::new(10.0, 606.0),
        &format!(
            "{} table reads; the box summed texel by texel: {by_texels:.3}",
            crow.texel_reads
        ),
        15.0,
        Anchor::Start,
        colour::SURFACE,
        false,
    );

    let path = out_dir.join("fig5_31_prefilter.svg");
    lighting::output::write_text(&path, &Diagram::side_by_side(&[a, b]))?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Pixel ({}, {}) of the 512 × 256 checkerboard, texture {n} × {n}: (a) {} pieces, \
             average {:.4}; (b) box {:.2} × {:.2} texels, summed-area average {:.4} in {} reads \
             (texel by texel {by_texels:.4}); the pixel's true average {truth:.4}.",
            PIXEL.0,
            PIXEL.1,
            pieces.len(),
            catmull.value.x,
            x1 - x0,
            y1 - y0,
            crow.value.x,
            crow.texel_reads,
            n = TEXTURE_SIZE,
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_summed_area_box_equals_the_box_summed_texel_by_texel_and_catmull_is_nearer_the_truth() {
        let view = Checkerboard::BENCHMARK;
        let texture = checker_texture(TEXTURE_SIZE);
        let sat = SummedAreaTable::new(&texture);
        let rule = Subdivision::ProjectedSize { limit: 1.0 };
        let (catmull, pieces) = catmull_pieces(&view, &TO_ST, &sat, rule, PIXEL.0, PIXEL.1);
        assert!(pieces.len() > 4, "the pre-image is subdivided");
        let quad = pre_image(&view, PIXEL);
        let lo = quad
            .iter()
            .copied()
            .fold(Vec2::INFINITY, Vec2::min)
            .as_dvec2();
        let hi = quad
            .iter()
            .copied()
            .fold(Vec2::NEG_INFINITY, Vec2::max)
            .as_dvec2();
        let crow = sat.box_average(lo, hi).value.x as f64;
        assert!((crow - box_average_by_texels(&texture, lo, hi)).abs() < 1e-5);
        let truth = pixel_average(&view, PIXEL, 64);
        assert!((catmull.value.x as f64 - truth).abs() < (crow - truth).abs());
    }
}
