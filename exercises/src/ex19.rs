//! # Exercise 19: the main traits of non-photorealistic graphics
//!
//! **The question** (习题 19). What are the main traits of
//! non-photorealistic graphics (section 5.7)? Name them, and show each on a
//! render of the `npr` crate with a number: [`distinct_colors`],
//! [`shadow_side_spread`] and [`paint_twice`] are the measurements.
//!
//! **The answer.**
// ANSWER: ex19
//! The section names three, and each can be *seen* in one of the
//! renders of the `npr` crate; the tests below measure each on a small
//! render.
//!
//! 1. **It has artistic qualities**, in two ways.
//!    - *It abstracts*: what does not need showing is left out. A cartoon
//!      (Fig. 5.50, [`npr::toon`]) draws each object in three flat tones, a
//!      white highlight and a black outline: the still life's toon render
//!      has a few dozen distinct colours where its Phong render has
//!      thousands ([`distinct_colors`]), and the shape still reads.
//!    - *It shows the world as an artist would, not only as a program
//!      computes it*. An illustrator does not let the side away from the
//!      light go black; Gooch's technical illustration (Fig. 5.47,
//!      [`npr::gooch`]) turns it from warm to cool instead. On the part's
//!      faces turned away from the light, Phong shading is one flat ambient
//!      grey (no shape at all), while Gooch's tone still changes from face to
//!      face ([`shadow_side_spread`]).
//! 2. **Like human art it has styles, tastes, and flaws.** The same scene
//!    comes out as a cartoon, a hatching, an illustration or a painting
//!    (the closing figure, `all_styles`), and within one painterly style
//!    (Fig. 5.51, [`npr::painterly`]) every seed gives another painting:
//!    strokes fall differently, colours are jittered, edges are
//!    approximate, as two paintings of one still life by one painter differ,
//!    while each stays about as close to the scene ([`paint_twice`]).
//! 3. **It complements realistic graphics**: it is neither their opposite
//!    nor limited to the few styles named today. That is exercise 20
//!    ([`crate::ex20`]): the same G-buffers and the same tracer serve both,
//!    and a new style can be composed from the parts.
// ANSWER_END: ex19
//!
//! See also: [`npr::figures`] (every figure of the section).

use lighting::output::LinearImage;
use npr::gbuffer::GBuffer;
use npr::gooch::Gooch;
use npr::painterly::{Hertzmann, Painter, Picture, Style, rmse_ratio};
use npr::scene::{Scene, phong_shaded};
use std::collections::HashSet;

/// How many distinct colours (8-bit sRGB) an image holds.
pub fn distinct_colors(image: &LinearImage) -> usize {
    // ANSWER: ex19
    lighting::output::to_srgb8(image)
        .pixels()
        .map(|p| p.0)
        .collect::<HashSet<_>>()
        .len()
    // ANSWER_END: ex19
}

/// Over the pixels of `scene` whose surface faces away from the light (`N·L < −0.2`): the spread
/// (largest minus smallest) of the Phong render's luminance and of the Gooch tone's blue minus red.
pub fn shadow_side_spread(scene: &Scene) -> (f32, f32) {
    // ANSWER: ex19
    let gbuffer = GBuffer::render(scene);
    let phong = phong_shaded(scene);
    let gooch = Gooch::default().render(scene, &gbuffer);
    let (mut phong_range, mut gooch_range) = ((f32::MAX, f32::MIN), (f32::MAX, f32::MIN));
    for y in 0..gbuffer.height() {
        for x in 0..gbuffer.width() {
            let Some(s) = gbuffer.surfel(x, y) else {
                continue;
            };
            if s.normal.dot(scene.to_light) > -0.2 {
                continue;
            }
            let p = phong.get_pixel(x, y).0;
            let luminance = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            let g = gooch.get_pixel(x, y).0;
            let cool = g[2] - g[0];
            phong_range = (phong_range.0.min(luminance), phong_range.1.max(luminance));
            gooch_range = (gooch_range.0.min(cool), gooch_range.1.max(cool));
        }
    }
    (phong_range.1 - phong_range.0, gooch_range.1 - gooch_range.0)
    // ANSWER_END: ex19
}

/// Paints `source` twice in the Impressionist style with seeds 1 and 2: the fraction of pixels that
/// differ, and the two paintings' RMSE ratios against the source.
pub fn paint_twice(source: &Picture) -> (f64, f64, f64) {
    // ANSWER: ex19
    let painter = Hertzmann {
        style: Style::impressionist(),
    };
    let (a, b) = (
        painter.paint(source, 1).picture,
        painter.paint(source, 2).picture,
    );
    let differ = a
        .pixels()
        .iter()
        .zip(b.pixels())
        .filter(|(p, q)| p != q)
        .count() as f64
        / a.pixels().len() as f64;
    (differ, rmse_ratio(&a, source), rmse_ratio(&b, source))
    // ANSWER_END: ex19
}

#[cfg(test)]
mod tests {
    use super::*;
    use npr::scene::{mechanical_part, still_life};
    use npr::toon::Toon;

    #[test]
    fn a_cartoon_abstracts_the_scene_into_a_few_flat_colours() {
        let scene = still_life(160, 120);
        let toon = distinct_colors(&Toon::default().render(&scene));
        let phong = distinct_colors(&phong_shaded(&scene));
        // Four objects in three bands, a highlight, the outline and the background.
        assert!(toon <= 4 * 3 + 3, "toon: {toon} colours");
        assert!(phong > 50 * toon, "Phong: {phong} colours, toon {toon}");
    }

    #[test]
    fn gooch_shading_keeps_the_shape_where_phong_shading_goes_flat() {
        let (phong, gooch) = shadow_side_spread(&mechanical_part(160, 130));
        // Away from the light Phong's model leaves the ambient term only: one grey.
        assert!(phong < 0.01, "Phong spread {phong}");
        // Gooch's tone still runs from warm to cool across those faces.
        assert!(gooch > 0.1, "Gooch spread {gooch}");
    }

    #[test]
    fn two_paintings_of_one_scene_differ_like_a_painters_hand_and_both_stay_close() {
        // A small ray-traced still life as the source.
        let rgb = lighting::output::to_srgb8(&npr::photoreal::photoreal(&still_life(192, 144), 1));
        let source = Picture::from_rgb8(&rgb);
        let (differ, one, two) = paint_twice(&source);
        assert!(differ > 0.1, "only {differ} of the pixels differ");
        // Measured: 59% of the pixels differ, ratios 0.624 and 0.619.
        assert!(one < 0.76 && two < 0.76, "ratios {one}, {two}");
        assert!((one - two).abs() < 0.05, "ratios {one}, {two}");
    }
}
