//! # Exercise 20: non-photorealistic graphics is neither realism's opposite nor a fixed set of styles
//!
//! **The question** (习题 20). Section 5.7 holds that non-photorealistic
//! graphics is not the opposite of photorealistic graphics, and that it need
//! not stay within the handful of styles drawn today. What do you make of
//! that claim? Argue from this workspace's code, with the measurements
//! [`same_pixels`], [`shadow_evidence`] and [`composed_from_parts`].
//!
//! **The answer.**
// ANSWER: ex20
//! Both halves of the claim can be checked in this workspace,
//! because the section's styles are built from the same parts as the
//! realistic renderers of sections 5.1-5.3, and those parts combine into
//! styles nobody named.
//!
//! *Not the opposite.* A realistic renderer decides what each pixel sees and
//! how much light it reflects; a non-photorealistic one decides the same
//! things and then *says them differently*.
//!
//! - The G-buffer every style reads ([`npr::gbuffer`]) is drawn by the
//!   rasterizer of section 5.2: it covers exactly the pixels that shading's
//!   Phong render colours, no more, no fewer ([`same_pixels`]).
//! - The styles' tones are the lighting model of section 5.1 reworded: a
//!   cartoon band is Lambert's `N·L` rounded down to a texel of the tone
//!   texture ([`npr::toon`]), Gooch's tone is `N·L` mapped from −1..1 to cool..warm,
//!   a hatching tone is one minus Lambert's light.
//! - The ray tracer of section 5.3 serves both: the painterly panels paint
//!   *from* its image (Fig. 5.51), and the style below draws *its* shadow
//!   rays: the hatching falls exactly where the traced image is in shadow
//!   ([`shadow_evidence`]).
//!
//! *Not limited to today's styles.* Once lines, tones, hatching textures and
//! strokes are parts, a new style is a few lines that put them together.
//! [`npr::compose::shadow_hatched_illustration`] is one of ours: Gooch's
//! cool-to-warm tone, the tracer's cast shadows cross-hatched from the tonal
//! art map, and object-space ink lines. It is the last panel of the closing
//! figure (`all_styles`). Outside the shadows it *is* the technical
//! illustration, pixel for pixel; inside them it adds the hatching: a style
//! composed, not invented from nothing ([`composed_from_parts`]).
//!
//! So the two are one continuum of choices (what to compute exactly, what to
//! abstract, how to mark it), and the set of styles is open. The chapter's
//! own figures show it: technical illustration (Fig. 5.47) exists *because*
//! realism's shading hides shape on the dark side.
// ANSWER_END: ex20

use glam::Vec3;
use lighting::Color;
use npr::compose::{cast_shadows, shadow_hatched_illustration, shadow_hatching};
use npr::gbuffer::GBuffer;
use npr::gooch::{Gooch, technical_illustration};
use npr::lines::ObjectSpaceLines;
use npr::scene::Scene;
use npr::tam::{TamSettings, TonalArtMap};
use shading::raster::FrameBuffer;

/// Pixels of `scene` that the G-buffer covers and that shading's Phong render does not colour, and the reverse.
pub fn same_pixels(scene: &Scene) -> (usize, usize) {
    // ANSWER: ex20
    let gbuffer = GBuffer::render(scene);
    // A background no shading can produce, to tell covered pixels apart.
    let sentinel = Color::splat(-1.0);
    let mut target = FrameBuffer::new(scene.width, scene.height, sentinel);
    npr::scene::phong_shade_into(scene, &mut target);
    let (mut only_g, mut only_phong) = (0, 0);
    for y in 0..scene.height {
        for x in 0..scene.width {
            match (
                gbuffer.surfel(x, y).is_some(),
                target.pixel(x, y) != sentinel,
            ) {
                (true, false) => only_g += 1,
                (false, true) => only_phong += 1,
                _ => {}
            }
        }
    }
    (only_g, only_phong)
    // ANSWER_END: ex20
}

/// On the ground of `scene` (object 3 of the still life): the traced image's mean luminance in the
/// cast shadows and out of them, and the own style's mean hatching ink in and out of them.
pub fn shadow_evidence(scene: &Scene, tam: &TonalArtMap) -> [f32; 4] {
    // ANSWER: ex20
    let gbuffer = GBuffer::render(scene);
    let shadows = cast_shadows(scene, &gbuffer);
    let traced = npr::photoreal::photoreal(scene, 1);
    let ink = shadow_hatching(scene, &gbuffer, tam);
    let mut sums = [0.0f32; 4];
    let mut counts = [0usize; 2];
    for y in 0..scene.height {
        for x in 0..scene.width {
            if gbuffer.object(x, y) != Some(3) {
                continue;
            }
            let k = if shadows[(y * scene.width + x) as usize] {
                0
            } else {
                1
            };
            let p = traced.get_pixel(x, y).0;
            sums[k] += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
            sums[2 + k] += ink.get(x, y);
            counts[k] += 1;
        }
    }
    [
        sums[0] / counts[0].max(1) as f32,
        sums[1] / counts[1].max(1) as f32,
        sums[2] / counts[0].max(1) as f32,
        sums[3] / counts[1].max(1) as f32,
    ]
    // ANSWER_END: ex20
}

/// The own style against the technical illustration: pixels that differ outside the cast shadows, and
/// the mean darkening (luminance lost) inside them.
pub fn composed_from_parts(scene: &Scene, tam: &TonalArtMap) -> (usize, f32) {
    // ANSWER: ex20
    let gbuffer = GBuffer::render(scene);
    let lines = ObjectSpaceLines::default();
    let own = shadow_hatched_illustration(scene, &gbuffer, tam, &lines);
    let technical = technical_illustration(scene, &gbuffer, &Gooch::default(), &lines);
    let shadows = cast_shadows(scene, &gbuffer);
    let luminance = |p: [f32; 3]| Vec3::from(p).dot(Vec3::new(0.2126, 0.7152, 0.0722));
    let (mut differ_outside, mut darkening, mut inside) = (0, 0.0, 0);
    for (i, (a, b)) in own.pixels().zip(technical.pixels()).enumerate() {
        if shadows[i] {
            darkening += luminance(b.0) - luminance(a.0);
            inside += 1;
        } else if a != b {
            differ_outside += 1;
        }
    }
    (differ_outside, darkening / inside.max(1) as f32)
    // ANSWER_END: ex20
}

/// The small tonal art map of the tests (levels 16 to 64).
pub fn small_tam() -> TonalArtMap {
    TonalArtMap::generate(&TamSettings {
        sizes: vec![16, 32, 64],
        ..TamSettings::default()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use npr::scene::still_life;
    use npr::toon::Toon;

    #[test]
    fn every_style_reads_the_pixels_the_realistic_rasterizer_shades() {
        assert_eq!(same_pixels(&still_life(160, 120)), (0, 0));
    }

    #[test]
    fn a_cartoon_band_is_lamberts_n_dot_l_rounded_to_a_texel_of_the_tone_texture() {
        let toon = Toon::default();
        let bands = [0.35, 0.65, 1.0];
        let l = Vec3::Y;
        // A half vector far from every normal tried: no highlight.
        let h = -Vec3::Y;
        for k in 0..=100 {
            let a = std::f32::consts::PI * k as f32 / 100.0;
            let n = Vec3::new(a.sin(), a.cos(), 0.0);
            let lambert = n.dot(l).max(0.0);
            let band = bands[((3.0 * lambert) as usize).min(2)];
            assert_eq!(
                toon.shade(Color::ONE, n, l, h),
                Color::splat(band),
                "N·L = {lambert}"
            );
        }
    }

    #[test]
    fn the_hatching_of_our_own_style_falls_where_the_traced_image_is_in_shadow() {
        let [dark, light, ink_in, ink_out] = shadow_evidence(&still_life(160, 120), &small_tam());
        assert!(dark < 0.6 * light, "traced: {dark} in shadow, {light} lit");
        assert!(ink_in > 0.3, "ink in the shadows {ink_in}");
        assert_eq!(ink_out, 0.0);
    }

    #[test]
    fn our_own_style_is_the_technical_illustration_plus_the_tracers_shadows_hatched() {
        let (differ_outside, darkening) = composed_from_parts(&still_life(160, 120), &small_tam());
        assert_eq!(differ_outside, 0);
        assert!(darkening > 0.05, "{darkening}");
    }
}
