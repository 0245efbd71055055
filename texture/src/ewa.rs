//! An anisotropic filter, beyond the chapter: the elliptically weighted
//! average (EWA) of Greene and Heckbert (1986), as pbrt computes it
//! (pbrt-v3 `MIPMap::EWA`, Heckbert 1989).
//!
//! A mipmap is isotropic: it picks its level by the footprint's *longer*
//! side and so blurs along the shorter one, which at a grazing angle is
//! hundreds of times shorter. EWA instead weights the texels under the
//! *ellipse* spanned by the footprint's two derivative vectors `d(s,t)/dpx`
//! and `d(s,t)/dpy`, with a Gaussian:
//!
//! - the ellipse `A·Δa² + B·Δa·Δb + C·Δb² < 1`, with (in texels of the level)
//!   `A = (db/dx)² + (db/dy)² + 1`, `B = −2(da/dx·db/dx + da/dy·db/dy)`,
//!   `C = (da/dx)² + (da/dy)² + 1`, all divided by `F = AC − B²/4` (the `+1`
//!   keeps the ellipse at least one texel wide, a reconstruction filter);
//! - weight `w(r²) = e^(−α r²) − e^(−α)` for `r² < 1`, α = 2 ([`Ewa::alpha`]):
//!   a Gaussian of standard deviation half a pixel, cut off at one;
//! - the result `Σ w·T / Σ w`.
//!
//! So that the ellipse holds a bounded number of texels, its eccentricity is
//! limited to [`Ewa::max_anisotropy`] (8): a longer ellipse has its minor
//! axis lengthened until `major/minor = 8` (blurrier across, never aliased).
//! The level is chosen from the *minor* axis, `λ = log2(minor in texels of
//! level 0)` (clamped at 0), so the minor axis is about one texel there and
//! the major about eight; the two levels around λ are filtered and blended,
//! as trilinear filtering does.

use crate::footprint::Footprint;
use crate::mipmap::MipMap;
use crate::sampler::Lookup;
use glam::Vec2;
use lighting::Color;

/// The EWA filter's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ewa {
    /// The Gaussian's falloff α in `e^(−α r²)`; pbrt's 2.
    pub alpha: f32,
    /// The largest ratio of the ellipse's axes; pbrt's 8.
    pub max_anisotropy: f32,
}

impl Default for Ewa {
    /// α = 2, maximum anisotropy 8 (pbrt's defaults and the benchmark's).
    fn default() -> Ewa {
        Ewa {
            alpha: 2.0,
            max_anisotropy: 8.0,
        }
    }
}

impl Ewa {
    /// The EWA lookup of `mipmap` over `footprint`: the two levels around the minor axis' λ, blended.
    ///
    /// ```
    /// use texture::{ewa::Ewa, footprint::Footprint, mipmap::MipMap, Texture};
    /// use glam::{Vec2, Vec3};
    /// let m = MipMap::new(&Texture::from_fn(64, 64, |_, _| Vec3::splat(0.25)));
    /// let fp = Footprint { st: Vec2::splat(0.5), dst_dx: Vec2::new(0.2, 0.0), dst_dy: Vec2::new(0.0, 0.01) };
    /// // A constant texture comes back unchanged, whatever the footprint.
    /// assert!((Ewa::default().lookup(&m, &fp).value - Vec3::splat(0.25)).abs().max_element() < 1e-6);
    /// ```
    pub fn lookup(&self, mipmap: &MipMap, footprint: &Footprint) -> Lookup {
        let base = mipmap.level(0);
        let (mut major, mut minor) = footprint.in_texels(base.width(), base.height());
        if minor.length_squared() > major.length_squared() {
            std::mem::swap(&mut major, &mut minor);
        }
        let (major_len, mut minor_len) = (major.length(), minor.length());
        // Clamp the eccentricity: lengthen the minor axis.
        if minor_len * self.max_anisotropy < major_len && minor_len > 0.0 {
            let scale = major_len / (minor_len * self.max_anisotropy);
            minor *= scale;
            minor_len *= scale;
        }
        if minor_len.is_nan() || minor_len <= 0.0 {
            return mipmap.bilinear(0, footprint.st);
        }
        let top = mipmap.level_count() - 1;
        let lod = minor_len.log2().max(0.0);
        if lod >= top as f32 {
            return Lookup {
                value: mipmap.texel(top, 0, 0),
                texel_reads: 1,
            };
        }
        let level = lod.floor() as usize;
        let f = lod - level as f32;
        let lower = self.in_level(mipmap, level, footprint.st, major, minor);
        if f == 0.0 {
            lower
        } else {
            lower.lerp(
                self.in_level(mipmap, level + 1, footprint.st, major, minor),
                f,
            )
        }
    }

    /// The Gaussian-weighted average over the ellipse of axes `d0`, `d1` (texels of level 0) in `level`.
    fn in_level(&self, mipmap: &MipMap, level: usize, st: Vec2, d0: Vec2, d1: Vec2) -> Lookup {
        let (l0, l) = (mipmap.level(0), mipmap.level(level));
        let ratio = Vec2::new(
            l.width() as f32 / l0.width() as f32,
            l.height() as f32 / l0.height() as f32,
        );
        let (d0, d1) = (d0 * ratio, d1 * ratio);
        // The ellipse's centre in the level's texels (texel centres at integers).
        let s = st.x * l.width() as f32 - 0.5;
        let t = st.y * l.height() as f32 - 0.5;
        let mut a = d0.y * d0.y + d1.y * d1.y + 1.0;
        let mut b = -2.0 * (d0.x * d0.y + d1.x * d1.y);
        let mut c = d0.x * d0.x + d1.x * d1.x + 1.0;
        let inv_f = 1.0 / (a * c - b * b * 0.25);
        a *= inv_f;
        b *= inv_f;
        c *= inv_f;
        // The ellipse's bounding box.
        let det = -b * b + 4.0 * a * c;
        let inv_det = 1.0 / det;
        let u_sqrt = (det * c).sqrt();
        let v_sqrt = (a * det).sqrt();
        let s0 = (s - 2.0 * inv_det * u_sqrt).ceil() as i64;
        let s1 = (s + 2.0 * inv_det * u_sqrt).floor() as i64;
        let t0 = (t - 2.0 * inv_det * v_sqrt).ceil() as i64;
        let t1 = (t + 2.0 * inv_det * v_sqrt).floor() as i64;
        let cutoff = (-self.alpha).exp();
        let (mut sum, mut weights, mut reads) = (Color::ZERO, 0.0f32, 0u32);
        for it in t0..=t1 {
            let tt = it as f32 - t;
            for is in s0..=s1 {
                let ss = is as f32 - s;
                let r2 = a * ss * ss + b * ss * tt + c * tt * tt;
                if r2 < 1.0 {
                    let w = (-self.alpha * r2).exp() - cutoff;
                    sum += w * mipmap.texel(level, is, it);
                    weights += w;
                    reads += 1;
                }
            }
        }
        if weights > 0.0 {
            Lookup {
                value: sum / weights,
                texel_reads: reads,
            }
        } else {
            mipmap.bilinear(level, st)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::Texture;
    use glam::Vec3;

    #[test]
    fn a_small_round_footprint_reads_a_few_texels_of_level_zero() {
        let m = MipMap::new(&Texture::from_fn(64, 64, |a, _| Vec3::splat(a as f32)));
        let fp = Footprint {
            st: Vec2::new(20.5 / 64.0, 0.5),
            dst_dx: Vec2::new(0.5 / 64.0, 0.0),
            dst_dy: Vec2::new(0.0, 0.5 / 64.0),
        };
        let l = Ewa::default().lookup(&m, &fp);
        // A symmetric ellipse around the centre of column 20 of a ramp: 20.
        assert!((l.value.x - 20.0).abs() < 1e-4, "{}", l.value);
        assert!(l.texel_reads <= 9, "{}", l.texel_reads);
    }

    #[test]
    fn a_long_thin_footprint_averages_along_its_length_only() {
        // Stripes 16 texels wide along s; the footprint sits 3.5 texels inside stripe 0 (value 0),
        // one texel wide across the stripes and twelve long along them.
        let m = MipMap::new(&Texture::from_fn(256, 256, |a, _| {
            Vec3::splat(((a / 16) % 2) as f32)
        }));
        let fp = Footprint {
            st: Vec2::new(12.5 / 256.0, 0.5),
            dst_dx: Vec2::new(1.0 / 256.0, 0.0),
            dst_dy: Vec2::new(0.0, 12.0 / 256.0),
        };
        // EWA stays inside the stripe...
        let ewa = Ewa::default().lookup(&m, &fp).value.x;
        assert!(ewa < 0.01, "{ewa}");
        // ... where an isotropic mipmap (λ = log2 12: texels 8 and 16 wide) blurs across it.
        let tri = m
            .trilinear(&fp, crate::footprint::LevelRule::OpenGl)
            .value
            .x;
        assert!(tri > 0.1, "{tri}");
    }
}
