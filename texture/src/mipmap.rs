//! Mipmaps (Williams 1983; Figs. 5.32-5.33): a pyramid of ever smaller,
//! prefiltered copies of a texture, and the lookups that choose from it.
//!
//! **The pyramid.** Level 0 is the texture. Each next level halves both
//! sizes, `n → max(1, ⌊n/2⌋)` (OpenGL's rule), until the level is 1 × 1, and
//! each of its texels is the average of the texels of the level below that
//! it covers: for even sizes the 2 × 2 box of Fig. 5.32. **Odd sizes:** a
//! side of `n` texels becomes `n' = ⌊n/2⌋`, so each new texel covers
//! `n/n'` (a little over 2) old ones; it is their exact box average, the
//! texels cut by its edges counted by the fraction it covers (three texels,
//! weights `(n'−i)/n, n'/n, (i+1)/n`, for the `i`-th of the `n'`). The new
//! texels partition the old level exactly, so **the mean is kept for every
//! size**, exactly for power-of-two sizes of binary fractions (up to float
//! rounding otherwise). A side of 1 stays 1. The whole pyramid holds about
//! 1/3 more texels than level 0 (`1 + 1/4 + 1/16 + … → 4/3`).
//!
//! **The level.** A pixel's [`Footprint`] gives λ ([`Footprint::lambda`]):
//! `2^λ` texels of level 0 per pixel. Level `L` has `2^L`-texel-wide texels,
//! so in level λ the pixel covers about one texel and needs no further
//! filtering. [`MipFilter::Nearest`] reads the level `round(λ)`
//! (bilinearly: OpenGL's `GL_LINEAR_MIPMAP_NEAREST`), [`MipFilter::Trilinear`]
//! the two levels `⌊λ⌋` and `⌊λ⌋ + 1` bilinearly and blends them by the
//! fraction of λ (`GL_LINEAR_MIPMAP_LINEAR`, Fig. 5.33). λ is clamped to the
//! pyramid: at `λ ≤ 0` (magnification) both read level 0 bilinearly (OpenGL's
//! `GL_LINEAR` magnification filter), beyond the last level its one texel.
//!
//! A mipmap is isotropic: λ follows the footprint's *longer* side, so where
//! the footprint is long and thin (a plane at a grazing angle) it blurs
//! along the shorter one too. That is what [`crate::ewa`] and
//! supersampling fix.

use crate::footprint::{Footprint, LevelRule};
use crate::sampler::{Lookup, bilinear_with};
use crate::texture::{Texture, WrapMode};
use glam::Vec2;
use lighting::Color;

/// How a mipmap lookup reads its levels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MipFilter {
    /// Bilinear in the one level `round(λ)` ("mip-nearest", `GL_LINEAR_MIPMAP_NEAREST`).
    Nearest,
    /// Bilinear in levels `⌊λ⌋` and `⌊λ⌋ + 1`, blended by `λ − ⌊λ⌋` (`GL_LINEAR_MIPMAP_LINEAR`).
    #[default]
    Trilinear,
}

/// A mipmap: level 0 (the texture) and its ever halved box-filtered copies down to 1 × 1.
///
/// ```
/// use texture::{mipmap::MipMap, Texture};
/// use glam::Vec3;
/// let m = MipMap::new(&Texture::from_fn(8, 8, |a, b| Vec3::splat(((a + b) % 2) as f32)));
/// assert_eq!(m.level_count(), 4); // 8, 4, 2, 1
/// assert_eq!(m.level(3).texel(0, 0), Vec3::splat(0.5)); // the mean
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MipMap {
    levels: Vec<Texture>,
    /// The wrap mode along s (OpenGL's `GL_TEXTURE_WRAP_S`), for every level.
    pub wrap_s: WrapMode,
    /// The wrap mode along t (`GL_TEXTURE_WRAP_T`), for every level.
    pub wrap_t: WrapMode,
}

/// One level of the pyramid from the one below: `max(1, ⌊n/2⌋)` per side, exact box averages.
///
/// ```
/// use texture::{mipmap::downsample, Texture};
/// use glam::Vec3;
/// let t = Texture::from_fn(3, 1, |a, _| Vec3::splat(a as f32)); // 0, 1, 2
/// let half = downsample(&t);
/// assert_eq!((half.width(), half.height()), (1, 1));
/// assert_eq!(half.texel(0, 0), Vec3::splat(1.0)); // the mean of all three
/// ```
pub fn downsample(texture: &Texture) -> Texture {
    let (w, h) = (texture.width(), texture.height());
    let (w2, h2) = ((w / 2).max(1), (h / 2).max(1));
    let wx = box_weights(w, w2);
    let wy = box_weights(h, h2);
    // Separable: first along each row, then along each column.
    let rows: Vec<Color> = (0..h)
        .flat_map(|b| {
            let wx = &wx;
            (0..w2).map(move |i| {
                wx[i as usize]
                    .iter()
                    .map(|&(a, f)| f * texture.texel(a as i64, b as i64))
                    .sum::<Color>()
            })
        })
        .collect();
    Texture::from_fn(w2, h2, |i, j| {
        wy[j as usize]
            .iter()
            .map(|&(b, f)| f * rows[(b * w2 + i) as usize])
            .sum()
    })
}

/// For each of the `m` new texels of a side of `n`, the old texels it covers and their weights.
///
/// New texel `i` covers `[i·n/m, (i+1)·n/m]` in old texels; old texel `k`
/// gets the length of its overlap with that, over `n/m`. For `n = 2m`:
/// `(2i, ½), (2i+1, ½)`, the 2 × 2 box.
fn box_weights(n: u32, m: u32) -> Vec<Vec<(u32, f32)>> {
    (0..m)
        .map(|i| {
            // In units of 1/m of an old texel, so that the ends are integers: [i·n, (i+1)·n].
            let (lo, hi) = (i as u64 * n as u64, (i as u64 + 1) * n as u64);
            let m64 = m as u64;
            (lo / m64..hi.div_ceil(m64))
                .map(|k| {
                    let overlap = hi.min((k + 1) * m64) - lo.max(k * m64);
                    (k as u32, overlap as f32 / n as f32)
                })
                .filter(|&(_, f)| f > 0.0)
                .collect()
        })
        .collect()
}

impl MipMap {
    /// The pyramid of `texture`, down to 1 × 1; the wrap modes are the texture's.
    pub fn new(texture: &Texture) -> MipMap {
        let mut levels = vec![texture.clone()];
        loop {
            let last = levels.last().expect("level 0 is there");
            if last.width() == 1 && last.height() == 1 {
                break;
            }
            let next = downsample(last);
            levels.push(next);
        }
        MipMap {
            levels,
            wrap_s: texture.wrap,
            wrap_t: texture.wrap,
        }
    }

    /// How many levels: `1 + ⌊log2 max(w, h)⌋`.
    pub fn level_count(&self) -> usize {
        self.levels.len()
    }

    /// Level `level` (0 is the texture). Panics beyond the last level.
    pub fn level(&self, level: usize) -> &Texture {
        &self.levels[level]
    }

    /// All levels, from level 0.
    pub fn levels(&self) -> &[Texture] {
        &self.levels
    }

    /// Texels in all levels together (about 4/3 of level 0's): the memory a mipmap costs.
    pub fn texel_count(&self) -> usize {
        self.levels.iter().map(|l| l.texels().len()).sum()
    }

    /// Texel `(a, b)` of `level`, [`MipMap::wrap_s`] applied to `a` and [`MipMap::wrap_t`] to `b`.
    pub fn texel(&self, level: usize, a: i64, b: i64) -> Color {
        let l = &self.levels[level];
        let (w, h) = (l.width() as i64, l.height() as i64);
        let wrap = |x: i64, n: i64, mode| match mode {
            WrapMode::Repeat => x.rem_euclid(n),
            WrapMode::Clamp => x.clamp(0, n - 1),
        };
        let (a, b) = (wrap(a, w, self.wrap_s), wrap(b, h, self.wrap_t));
        l.texels()[(b * w + a) as usize]
    }

    /// The nearest texel of `level` to `st` (one read).
    pub fn nearest(&self, level: usize, st: Vec2) -> Lookup {
        let l = &self.levels[level];
        let a = (st.x * l.width() as f32).floor() as i64;
        let b = (st.y * l.height() as f32).floor() as i64;
        Lookup {
            value: self.texel(level, a, b),
            texel_reads: 1,
        }
    }

    /// Bilinear interpolation in `level` at `st` (four reads).
    ///
    /// With `(a, b) = (s·w − ½, t·h − ½)` in the level's texels, `a₀ = ⌊a⌋`, `f_a = a − a₀`:
    /// `T = (1−f_b)·((1−f_a)·T(a₀,b₀) + f_a·T(a₀+1,b₀)) + f_b·((1−f_a)·T(a₀,b₀+1) + f_a·T(a₀+1,b₀+1))`.
    /// At a texel centre it is that texel.
    ///
    /// ```
    /// use texture::{mipmap::MipMap, Texture};
    /// use glam::{Vec2, Vec3};
    /// let m = MipMap::new(&Texture::from_fn(4, 4, |a, b| Vec3::new(a as f32, b as f32, 0.0)));
    /// // The centre of texel (2, 1) is ((2 + ½)/4, (1 + ½)/4).
    /// assert_eq!(m.bilinear(0, Vec2::new(2.5 / 4.0, 1.5 / 4.0)).value, Vec3::new(2.0, 1.0, 0.0));
    /// ```
    pub fn bilinear(&self, level: usize, st: Vec2) -> Lookup {
        let l = &self.levels[level];
        bilinear_with(l.width(), l.height(), st, |a, b| self.texel(level, a, b))
    }

    /// λ of `footprint` by `rule`, for this pyramid's level 0.
    pub fn lambda(&self, footprint: &Footprint, rule: LevelRule) -> f32 {
        let l = &self.levels[0];
        footprint.lambda(rule, l.width(), l.height())
    }

    /// λ clamped to the pyramid, `[0, levels − 1]` (0 also for a NaN λ).
    fn clamp_lambda(&self, lambda: f32) -> f32 {
        let top = (self.levels.len() - 1) as f32;
        if lambda.is_nan() {
            0.0
        } else {
            lambda.clamp(0.0, top)
        }
    }

    /// Bilinear in the level `round(λ)` (mip-nearest, `GL_LINEAR_MIPMAP_NEAREST`).
    // ANCHOR: mip_nearest
    pub fn mip_nearest(&self, footprint: &Footprint, rule: LevelRule) -> Lookup {
        let level = self.clamp_lambda(self.lambda(footprint, rule)).round() as usize;
        self.bilinear(level, footprint.st)
    }
    // ANCHOR_END: mip_nearest

    /// Trilinear filtering (Fig. 5.33): `T = (1 − f)·T_L + f·T_(L+1)`, `L = ⌊λ⌋`, `f = λ − L`,
    /// each `T_L` bilinear in level L (eight reads; four where λ is clamped to an end).
    ///
    /// At an integer λ it is bilinear in that level.
    pub fn trilinear(&self, footprint: &Footprint, rule: LevelRule) -> Lookup {
        self.trilinear_at(self.lambda(footprint, rule), footprint.st)
    }

    /// Trilinear filtering at a given λ (clamped to the pyramid), at `st`.
    // ANCHOR: trilinear_at
    pub fn trilinear_at(&self, lambda: f32, st: Vec2) -> Lookup {
        let lambda = self.clamp_lambda(lambda);
        let level = lambda.floor() as usize;
        let f = lambda - level as f32;
        let lower = self.bilinear(level, st);
        if f == 0.0 || level + 1 >= self.levels.len() {
            lower
        } else {
            lower.lerp(self.bilinear(level + 1, st), f)
        }
    }
    // ANCHOR_END: trilinear_at

    /// A mipmap lookup with `filter`, λ by `rule`.
    pub fn lookup(&self, footprint: &Footprint, filter: MipFilter, rule: LevelRule) -> Lookup {
        match filter {
            MipFilter::Nearest => self.mip_nearest(footprint, rule),
            MipFilter::Trilinear => self.trilinear(footprint, rule),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;
    use proptest::prelude::*;

    fn noise(w: u32, h: u32) -> Texture {
        // A fixed, irregular pattern of binary fractions (exact in f32).
        Texture::from_fn(w, h, |a, b| {
            let x = (a.wrapping_mul(2_654_435_761) ^ b.wrapping_mul(40_503)) % 256;
            Vec3::new(x as f32 / 256.0, ((a + 3 * b) % 7) as f32 / 8.0, 0.25)
        })
    }

    fn mean(t: &Texture) -> Vec3 {
        let sum: Vec3 = t
            .texels()
            .iter()
            .map(|c| c.as_dvec3())
            .sum::<glam::DVec3>()
            .as_vec3();
        sum / t.texels().len() as f32
    }

    #[test]
    fn level_zero_is_the_source_texture() {
        let t = noise(16, 8);
        assert_eq!(MipMap::new(&t).level(0), &t);
    }

    #[test]
    fn each_level_halves_the_size_down_to_one_texel() {
        let m = MipMap::new(&noise(64, 16));
        let sizes: Vec<_> = m.levels().iter().map(|l| (l.width(), l.height())).collect();
        assert_eq!(
            sizes,
            [(64, 16), (32, 8), (16, 4), (8, 2), (4, 1), (2, 1), (1, 1)]
        );
    }

    #[test]
    fn odd_sizes_halve_downwards_as_opengl_does() {
        let m = MipMap::new(&noise(13, 7));
        let sizes: Vec<_> = m.levels().iter().map(|l| (l.width(), l.height())).collect();
        assert_eq!(sizes, [(13, 7), (6, 3), (3, 1), (1, 1)]);
    }

    #[test]
    fn the_box_filter_keeps_the_mean_exactly_for_power_of_two_sizes() {
        let m = MipMap::new(&noise(32, 32));
        for level in m.levels() {
            assert_eq!(mean(level), mean(m.level(0)), "level {}", level.width());
        }
    }

    #[test]
    fn a_two_by_two_box_is_the_plain_average_of_four_texels() {
        let t = noise(2, 2);
        let sum: Vec3 = t.texels().iter().sum();
        assert_eq!(downsample(&t).texel(0, 0), sum / 4.0);
    }

    #[test]
    fn the_pyramid_costs_a_third_more_memory() {
        let m = MipMap::new(&noise(512, 512));
        let ratio = m.texel_count() as f64 / (512.0 * 512.0);
        assert!((ratio - 4.0 / 3.0).abs() < 1e-5, "{ratio}");
    }

    proptest! {
        #[test]
        fn the_box_filter_keeps_the_mean_for_any_size(w in 1u32..40, h in 1u32..40) {
            let m = MipMap::new(&noise(w, h));
            let m0 = mean(m.level(0));
            for level in m.levels() {
                prop_assert!((mean(level) - m0).abs().max_element() < 1e-5);
            }
            let last = m.levels().last().unwrap();
            prop_assert_eq!((last.width(), last.height()), (1, 1));
        }

        #[test]
        fn bilinear_reproduces_the_texel_at_texel_centres(a in 0u32..16, b in 0u32..8, level in 0usize..3) {
            let m = MipMap::new(&noise(16, 8));
            let l = m.level(level);
            let (a, b) = (a % l.width(), b % l.height());
            let st = Vec2::new((a as f32 + 0.5) / l.width() as f32, (b as f32 + 0.5) / l.height() as f32);
            let v = m.bilinear(level, st).value;
            prop_assert!((v - l.texel(a as i64, b as i64)).abs().max_element() < 1e-6);
        }

        #[test]
        fn trilinear_at_an_integer_lambda_is_bilinear_in_that_level(level in 0usize..6, s in 0f32..1.0, t in 0f32..1.0) {
            let m = MipMap::new(&noise(32, 32));
            let st = Vec2::new(s, t);
            prop_assert_eq!(m.trilinear_at(level as f32, st).value, m.bilinear(level, st).value);
        }
    }

    #[test]
    fn trilinear_blends_the_two_levels_by_the_fraction_of_lambda() {
        let m = MipMap::new(&noise(32, 32));
        let st = Vec2::new(0.3, 0.7);
        let (b1, b2) = (m.bilinear(1, st).value, m.bilinear(2, st).value);
        let t = m.trilinear_at(1.25, st);
        assert!((t.value - (0.75 * b1 + 0.25 * b2)).abs().max_element() < 1e-6);
        assert_eq!(t.texel_reads, 8);
    }

    #[test]
    fn a_footprint_of_one_texel_reads_level_zero_and_of_four_level_two() {
        let m = MipMap::new(&noise(64, 64));
        let fp = |texels: f32| Footprint {
            st: Vec2::splat(0.5),
            dst_dx: Vec2::new(texels / 64.0, 0.0),
            dst_dy: Vec2::new(0.0, 1.0 / 64.0),
        };
        assert_eq!(m.lambda(&fp(1.0), LevelRule::OpenGl), 0.0);
        assert_eq!(m.lambda(&fp(4.0), LevelRule::OpenGl), 2.0);
        // pbrt's rule is one level blurrier for the same footprint.
        assert_eq!(m.lambda(&fp(4.0), LevelRule::Pbrt), 3.0);
    }

    #[test]
    fn wrap_s_and_wrap_t_apply_to_their_own_axis() {
        let mut m = MipMap::new(&noise(4, 4));
        m.wrap_s = WrapMode::Repeat;
        m.wrap_t = WrapMode::Clamp;
        assert_eq!(m.texel(0, -1, -1), m.level(0).texel(3, 0));
        assert_eq!(m.texel(0, 5, 9), m.level(0).texel(1, 3));
    }
}
