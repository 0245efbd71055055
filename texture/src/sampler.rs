//! Texture antialiasing (5.4.3): every filter of the section behind one call.
//!
//! A texture looked up once per pixel, at the pixel centre, *aliases*: where
//! a pixel covers many texels (a plane receding to the horizon, Figs.
//! 5.29-5.30) the one texel it picks is as good as random, and a regular
//! pattern turns into moiré. The remedies the chapter lists, all here:
//!
//! | [`Filter`] | what it averages | texel reads per lookup |
//! |---|---|---|
//! | [`Filter::Point`] | nothing: the texel under the pixel centre | 1 |
//! | [`Filter::Bilinear`] | the 4 texels around the centre, by distance | 4 |
//! | [`Filter::Mip`] nearest | bilinear in the mipmap level `round(λ)` | 4 |
//! | [`Filter::Mip`] trilinear | bilinear in the two levels around λ, blended (Figs. 5.32-5.33) | 8 |
//! | [`Filter::SummedArea`] | the exact box average over the footprint's bounding rectangle (Catmull's prefilter, by Crow's summed-area table) | 36 table entries |
//! | [`Filter::Ewa`] | a Gaussian over the footprint ellipse (Heckbert), beyond the chapter | about 10-60 |
//!
//! and, at the level of the pixel rather than of one lookup, [`crow`] (the
//! four pixel corners mapped into the texture and averaged) and the
//! supersampling of [`crate::checkerboard::Method`].
//!
//! Every filter returns a [`Lookup`]: the linear value and the number of
//! texels (or table entries) it read, a cost that does not depend on the
//! machine.

use crate::ewa::Ewa;
use crate::footprint::{Footprint, LevelRule};
use crate::mipmap::{MipFilter, MipMap};
use crate::sat::SummedAreaTable;
use crate::texture::Texture;
use glam::Vec2;
use lighting::Color;

/// The result of one texture lookup: its value and what it cost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lookup {
    /// The filtered texture value, linear RGB.
    pub value: Color,
    /// How many texels (or summed-area table entries) the lookup read.
    pub texel_reads: u32,
}

impl Lookup {
    /// `(1 − f)·self + f·other`, the reads added.
    pub fn lerp(self, other: Lookup, f: f32) -> Lookup {
        Lookup {
            value: self.value.lerp(other.value, f),
            texel_reads: self.texel_reads + other.texel_reads,
        }
    }
}

/// Point sampling: the texel of `texture` whose cell holds `st` (one read).
///
/// ```
/// use texture::{sampler, Texture};
/// use glam::{Vec2, Vec3};
/// let t = Texture::from_fn(2, 2, |a, b| Vec3::new(a as f32, b as f32, 0.0));
/// assert_eq!(sampler::point(&t, Vec2::new(0.9, 0.1)).value, Vec3::X);
/// ```
#[doc(alias = "nearest")]
pub fn point(texture: &Texture, st: Vec2) -> Lookup {
    Lookup {
        value: texture.nearest(st.x, st.y),
        texel_reads: 1,
    }
}

/// Bilinear interpolation between the four texel centres around `(a, b) = (s·w − ½, t·h − ½)`.
///
/// `T = (1−f_a)(1−f_b)·T(a₀,b₀) + f_a(1−f_b)·T(a₀+1,b₀) + (1−f_a)f_b·T(a₀,b₀+1) + f_a f_b·T(a₀+1,b₀+1)`
/// with `a₀ = ⌊a⌋`, `f_a = a − a₀` (likewise b). `texel` reads texel `(a, b)`
/// of a `width × height` grid with its wrap applied. At a texel centre
/// `f_a = f_b = 0`: the texel itself.
pub(crate) fn bilinear_with(
    width: u32,
    height: u32,
    st: Vec2,
    texel: impl Fn(i64, i64) -> Color,
) -> Lookup {
    let a = st.x * width as f32 - 0.5;
    let b = st.y * height as f32 - 0.5;
    let (a0, b0) = (a.floor(), b.floor());
    let (fa, fb) = (a - a0, b - b0);
    let (a0, b0) = (a0 as i64, b0 as i64);
    let bottom = texel(a0, b0).lerp(texel(a0 + 1, b0), fa);
    let top = texel(a0, b0 + 1).lerp(texel(a0 + 1, b0 + 1), fa);
    Lookup {
        value: bottom.lerp(top, fb),
        texel_reads: 4,
    }
}

/// Bilinear filtering of `texture` at `st` (four reads); see [`MipMap::bilinear`] for the formula.
///
/// ```
/// use texture::{sampler, Texture};
/// use glam::{Vec2, Vec3};
/// let t = Texture::from_fn(2, 1, |a, _| Vec3::splat(a as f32));
/// // Half-way between the two texel centres (s = 0.25 and 0.75): the mean.
/// assert_eq!(sampler::bilinear(&t, Vec2::new(0.5, 0.5)).value, Vec3::splat(0.5));
/// ```
pub fn bilinear(texture: &Texture, st: Vec2) -> Lookup {
    bilinear_with(texture.width(), texture.height(), st, |a, b| {
        texture.texel(a, b)
    })
}

/// Crow's four-corner average: the pixel's four corners mapped into the
/// texture (`corners`, in (s, t)), point-sampled and averaged (four reads).
///
/// This is the cheapest supersampling: it catches detail at the scale of the
/// pixel, not finer, so it still aliases where a pixel covers many texels.
// ANCHOR: crow
pub fn crow(texture: &Texture, corners: [Vec2; 4]) -> Lookup {
    let sum: Color = corners.iter().map(|c| texture.nearest(c.x, c.y)).sum();
    Lookup {
        value: sum / 4.0,
        texel_reads: 4,
    }
}
// ANCHOR_END: crow

/// The filters that look a texture up once per pixel from its [`Footprint`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Filter {
    /// The nearest texel of level 0 (aliases when minified).
    Point,
    /// Bilinear in level 0 (smooth when magnified, aliases when minified).
    Bilinear,
    /// A mipmap lookup: nearest level or trilinear, λ by `rule`.
    Mip {
        /// Which levels are read and how they are blended.
        filter: MipFilter,
        /// How λ is computed from the footprint.
        rule: LevelRule,
    },
    /// The box average over the footprint's bounding rectangle by a summed-area table.
    #[doc(alias = "SAT")]
    #[doc(alias = "Catmull")]
    SummedArea,
    /// Elliptically weighted average over the mipmap (Heckbert 1989; pbrt's `MIPMap::EWA`).
    #[doc(alias = "anisotropic")]
    Ewa(Ewa),
}

/// A texture with what its filters need: its mipmap and its summed-area table.
#[derive(Clone, Debug)]
pub struct FilteredTexture {
    /// The mipmap; level 0 is the texture itself.
    pub mipmap: MipMap,
    /// The summed-area table of level 0.
    pub sat: SummedAreaTable,
}

impl FilteredTexture {
    /// Builds the mipmap and the summed-area table of `texture` (with its wrap mode).
    pub fn new(texture: &Texture) -> FilteredTexture {
        FilteredTexture {
            mipmap: MipMap::new(texture),
            sat: SummedAreaTable::new(texture),
        }
    }

    /// Level 0, the texture itself.
    pub fn texture(&self) -> &Texture {
        self.mipmap.level(0)
    }

    /// Looks the texture up over `footprint` with `filter`.
    ///
    /// ```
    /// use texture::sampler::{Filter, FilteredTexture};
    /// use texture::footprint::Footprint;
    /// use texture::Texture;
    /// use glam::{Vec2, Vec3};
    /// let checks = Texture::from_fn(8, 8, |a, b| Vec3::splat(((a + b) % 2) as f32));
    /// let t = FilteredTexture::new(&checks);
    /// // A footprint covering the whole texture averages it to grey.
    /// let fp = Footprint { st: Vec2::splat(0.5), dst_dx: Vec2::X, dst_dy: Vec2::Y };
    /// assert!((t.sample(Filter::SummedArea, &fp).value.x - 0.5).abs() < 1e-6);
    /// assert_eq!(t.sample(Filter::Point, &fp).texel_reads, 1);
    /// ```
    pub fn sample(&self, filter: Filter, footprint: &Footprint) -> Lookup {
        match filter {
            Filter::Point => self.mipmap.nearest(0, footprint.st),
            Filter::Bilinear => self.mipmap.bilinear(0, footprint.st),
            Filter::Mip { filter, rule } => self.mipmap.lookup(footprint, filter, rule),
            Filter::SummedArea => self.sat.footprint_average(footprint),
            Filter::Ewa(ewa) => ewa.lookup(&self.mipmap, footprint),
        }
    }
}
