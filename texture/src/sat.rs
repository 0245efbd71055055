//! Catmull's prefilter, made exact and fast by Crow's summed-area table (1984).
//!
//! Catmull (1974) shaded a pixel with the *average* of the texture over the
//! pixel's pre-image in the texture. Crow's summed-area table makes the
//! average over any axis-aligned rectangle cost four reads, whatever its
//! size: entry `S(x, y)` holds the sum of all texels left of `x` and below
//! `y`, and
//!
//! `∫∫_[x0,x1]×[y0,y1] T = S(x1, y1) − S(x0, y1) − S(x1, y0) + S(x0, y0)`.
//!
//! **Exact for the nearest-texel texture.** `S` is kept at the texel
//! corners (a `(w+1) × (h+1)` table, `S(0, ·) = S(·, 0) = 0`). Inside one
//! texel the texture is constant, so `S` is *bilinear* between the four
//! corner entries, and interpolating them gives the integral to any real
//! `(x, y)` exactly: the rectangle need not end on texel edges.
//! **Repeat wrap** is exact too: with `x = q_x·w + r_x` (`0 ≤ r_x < w`),
//! likewise y, the integral over `[0, x] × [0, y]` of the repeated texture
//! is `q_x q_y·S(w, h) + q_x·S(w, r_y) + q_y·S(r_x, h) + S(r_x, r_y)`, so a
//! rectangle may be larger than the texture or cross its edges. With
//! [`WrapMode::Clamp`] the rectangle is clipped to the texture instead (the
//! edge texels are *not* extended: an approximation, documented).
//!
//! The table is kept in `f64`: sums over a 512 × 512 texture reach 2.6·10⁵,
//! where an `f32` has lost the texture's 8 bits.
//!
//! The footprint lookup ([`SummedAreaTable::footprint_average`]) averages
//! over the axis-aligned bounding rectangle of the pixel's footprint
//! parallelogram: exact for a footprint aligned with the texture's axes,
//! too large (blurrier) for one turned at 45°.

use crate::footprint::Footprint;
use crate::sampler::Lookup;
use crate::texture::{Texture, WrapMode};
use glam::{DVec2, DVec3};

/// A summed-area table of a texture: `S(a, b)` = the sum of the texels left of column `a` and below row `b`.
///
/// ```
/// use texture::{sat::SummedAreaTable, Texture};
/// use glam::{DVec2, Vec3};
/// let t = Texture::from_fn(4, 4, |a, b| Vec3::splat((a + 4 * b) as f32));
/// let sat = SummedAreaTable::new(&t);
/// // Texels (1, 1), (2, 1), (1, 2), (2, 2): 5 + 6 + 9 + 10 = 30, average 7.5.
/// let avg = sat.box_average(DVec2::new(1.0, 1.0), DVec2::new(3.0, 3.0));
/// assert!((avg.value.x - 7.5).abs() < 1e-6);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SummedAreaTable {
    width: u32,
    height: u32,
    /// `(width + 1) × (height + 1)` entries, row by row from the bottom.
    sums: Vec<DVec3>,
    /// The texture's wrap mode.
    pub wrap: WrapMode,
}

impl SummedAreaTable {
    /// The table of `texture`, with its wrap mode.
    pub fn new(texture: &Texture) -> SummedAreaTable {
        let (w, h) = (texture.width() as usize, texture.height() as usize);
        let mut sums = vec![DVec3::ZERO; (w + 1) * (h + 1)];
        for b in 0..h {
            let mut row = DVec3::ZERO;
            for a in 0..w {
                row += texture.texels()[b * w + a].as_dvec3();
                sums[(b + 1) * (w + 1) + a + 1] = sums[b * (w + 1) + a + 1] + row;
            }
        }
        SummedAreaTable {
            width: w as u32,
            height: h as u32,
            sums,
            wrap: texture.wrap,
        }
    }

    /// The texture's size in texels, `(width, height)`.
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// Table entry at corner `(a, b)`, `0 ≤ a ≤ w`, `0 ≤ b ≤ h`.
    fn entry(&self, a: usize, b: usize) -> DVec3 {
        self.sums[b * (self.width as usize + 1) + a]
    }

    /// `S(x, y)` for real `0 ≤ x ≤ w`, `0 ≤ y ≤ h`: bilinear between the corner entries (4 reads).
    fn within(&self, x: f64, y: f64) -> DVec3 {
        let (w, h) = (self.width as usize, self.height as usize);
        let a = (x.floor() as usize).min(w.saturating_sub(1));
        let b = (y.floor() as usize).min(h.saturating_sub(1));
        let (fa, fb) = (x - a as f64, y - b as f64);
        let bottom = self.entry(a, b).lerp(self.entry(a + 1, b), fa);
        let top = self.entry(a, b + 1).lerp(self.entry(a + 1, b + 1), fa);
        bottom.lerp(top, fb)
    }

    /// The integral of the (repeated) nearest-texel texture over `[0, x] × [0, y]`, in texels,
    /// and the table entries read (9).
    ///
    /// Negative `x` or `y` work too: the integral is then signed, as `∫_0^x = −∫_x^0`.
    // ANCHOR: integral
    pub fn integral(&self, x: f64, y: f64) -> (DVec3, u32) {
        let (w, h) = (self.width as f64, self.height as f64);
        let (qx, qy) = ((x / w).floor(), (y / h).floor());
        let (rx, ry) = (x - qx * w, y - qy * h);
        let (rx, ry) = (rx.clamp(0.0, w), ry.clamp(0.0, h));
        let total = self.entry(self.width as usize, self.height as usize);
        let sum = qx * qy * total
            + qx * self.within(w, ry)
            + qy * self.within(rx, h)
            + self.within(rx, ry);
        (sum, 1 + 2 + 2 + 4)
    }
    // ANCHOR_END: integral

    /// The average of the texture over the rectangle `[lo, hi]` in *texels* of level 0
    /// (36 table entries read).
    ///
    /// An empty rectangle (no area) gives the texel at `lo`.
    // ANCHOR: box_average
    pub fn box_average(&self, lo: DVec2, hi: DVec2) -> Lookup {
        let (w, h) = (self.width as f64, self.height as f64);
        let (lo, hi) = match self.wrap {
            WrapMode::Repeat => (lo, hi),
            WrapMode::Clamp => {
                let size = DVec2::new(w, h);
                (lo.clamp(DVec2::ZERO, size), hi.clamp(DVec2::ZERO, size))
            }
        };
        let area = (hi.x - lo.x) * (hi.y - lo.y);
        if area.is_nan() || area <= 0.0 {
            // A footprint of no area: the one texel under it.
            let p = match self.wrap {
                WrapMode::Repeat => DVec2::new(lo.x.rem_euclid(w), lo.y.rem_euclid(h)),
                WrapMode::Clamp => lo,
            };
            let p = p.clamp(DVec2::ZERO, DVec2::new(w, h) - 0.5).floor();
            let cell = self.within(p.x + 1.0, p.y + 1.0)
                - self.within(p.x, p.y + 1.0)
                - self.within(p.x + 1.0, p.y)
                + self.within(p.x, p.y);
            return Lookup {
                value: cell.as_vec3(),
                texel_reads: 16,
            };
        }
        let (s11, r1) = self.integral(hi.x, hi.y);
        let (s01, r2) = self.integral(lo.x, hi.y);
        let (s10, r3) = self.integral(hi.x, lo.y);
        let (s00, r4) = self.integral(lo.x, lo.y);
        Lookup {
            value: ((s11 - s01 - s10 + s00) / area).as_vec3(),
            texel_reads: r1 + r2 + r3 + r4,
        }
    }
    // ANCHOR_END: box_average

    /// The average over the axis-aligned bounding rectangle of `footprint`'s parallelogram.
    ///
    /// The rectangle is `st ± (½(|ds/dx| + |ds/dy|), ½(|dt/dx| + |dt/dy|))`
    /// ([`Footprint::bounding_half_extent`]), in texels of level 0.
    pub fn footprint_average(&self, footprint: &Footprint) -> Lookup {
        let size = DVec2::new(self.width as f64, self.height as f64);
        let centre = footprint.st.as_dvec2() * size;
        let half = footprint.bounding_half_extent().as_dvec2() * size;
        self.box_average(centre - half, centre + half)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;
    use proptest::prelude::*;

    fn texture() -> Texture {
        Texture::from_fn(7, 5, |a, b| {
            Vec3::new(
                ((a * 5 + b * 3) % 11) as f32 / 10.0,
                (a % 2) as f32,
                b as f32,
            )
        })
    }

    /// The brute-force average over `[x0, x1] × [y0, y1]` (texels, repeat wrap):
    /// every texel the rectangle touches, weighted by the area it covers.
    fn brute_force(t: &Texture, lo: DVec2, hi: DVec2) -> DVec3 {
        let mut sum = DVec3::ZERO;
        for b in lo.y.floor() as i64..hi.y.ceil() as i64 {
            for a in lo.x.floor() as i64..hi.x.ceil() as i64 {
                let cover_x = (hi.x.min(a as f64 + 1.0) - lo.x.max(a as f64)).max(0.0);
                let cover_y = (hi.y.min(b as f64 + 1.0) - lo.y.max(b as f64)).max(0.0);
                sum += cover_x * cover_y * t.texel(a, b).as_dvec3();
            }
        }
        sum / ((hi.x - lo.x) * (hi.y - lo.y))
    }

    proptest! {
        #[test]
        fn the_box_average_equals_the_brute_force_average(
            x0 in -20.0f64..20.0, y0 in -20.0f64..20.0, dx in 0.01f64..25.0, dy in 0.01f64..25.0
        ) {
            let t = texture();
            let sat = SummedAreaTable::new(&t);
            let (lo, hi) = (DVec2::new(x0, y0), DVec2::new(x0 + dx, y0 + dy));
            let fast = sat.box_average(lo, hi).value.as_dvec3();
            let slow = brute_force(&t, lo, hi);
            prop_assert!((fast - slow).abs().max_element() < 1e-4, "{fast} vs {slow}");
        }
    }

    #[test]
    fn a_box_of_one_whole_texel_is_that_texel() {
        let t = texture();
        let sat = SummedAreaTable::new(&t);
        let v = sat
            .box_average(DVec2::new(3.0, 2.0), DVec2::new(4.0, 3.0))
            .value;
        assert!((v - t.texel(3, 2)).abs().max_element() < 1e-6);
    }

    #[test]
    fn a_box_of_whole_periods_is_the_mean_of_the_texture() {
        let t = texture();
        let sat = SummedAreaTable::new(&t);
        let mean = t.texels().iter().sum::<Vec3>() / 35.0;
        let v = sat
            .box_average(DVec2::new(-7.0, 5.0), DVec2::new(14.0, 20.0))
            .value;
        assert!((v - mean).abs().max_element() < 1e-5);
    }

    #[test]
    fn a_box_average_reads_36_entries_whatever_its_size() {
        // Crow's law: four corner integrals of 9 reads each, from one texel to a box
        // of 4·10⁶ texels (over 10⁵ periods of the texture), and still exact.
        let t = texture();
        let sat = SummedAreaTable::new(&t);
        for side in [1.0, 3.5, 40.0, 2000.0] {
            let lo = DVec2::new(0.25, -0.5);
            let hi = lo + DVec2::splat(side);
            let lookup = sat.box_average(lo, hi);
            assert_eq!(lookup.texel_reads, 36, "side {side}");
            let slow = brute_force(&t, lo, hi);
            assert!(
                (lookup.value.as_dvec3() - slow).abs().max_element() < 1e-4,
                "side {side}: {} vs {slow}",
                lookup.value
            );
        }
    }

    /// A plane seen head-on, turned 45° on the film, `SCALE` texels per pixel.
    struct Turned;

    /// Texels per pixel of [`Turned`]: the pixel's pre-image spans 4 texels of `a + b`.
    const SCALE: f64 = 2.0 * std::f64::consts::SQRT_2;

    impl crate::catmull::SurfaceView for Turned {
        fn film(&self, uv: DVec2) -> DVec2 {
            DVec2::from_angle(-std::f64::consts::FRAC_PI_4).rotate(uv) / SCALE
        }
        fn surface(&self, film: DVec2) -> DVec2 {
            DVec2::from_angle(std::f64::consts::FRAC_PI_4).rotate(film * SCALE)
        }
    }

    #[test]
    fn a_footprint_turned_45_degrees_is_blurred_by_its_bounding_rectangle_and_subdividing_it_cures_it()
     {
        use crate::catmull::{Subdivision, SurfaceView, catmull};
        use crate::mapping::LinearMap;
        // Diagonal stripes 4 texels wide in a + b; the pixel's pre-image is a square turned
        // 45°, as wide as one stripe, and its bounding rectangle twice its area.
        let t = Texture::from_fn(32, 32, |a, b| Vec3::splat((((a + b) / 4) % 2) as f32));
        let sat = SummedAreaTable::new(&t);
        let (i, j) = (5, 3);
        let corners = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
            .map(|(x, y)| Turned.surface(DVec2::new(i as f64 + x, j as f64 + y)));
        let lo = corners.iter().copied().fold(DVec2::INFINITY, DVec2::min);
        let hi = corners
            .iter()
            .copied()
            .fold(DVec2::NEG_INFINITY, DVec2::max);
        let n = 1000;
        let mut exact = 0.0;
        for a in 0..n {
            for b in 0..n {
                let film = DVec2::new(
                    i as f64 + (a as f64 + 0.5) / n as f64,
                    j as f64 + (b as f64 + 0.5) / n as f64,
                );
                let p = Turned.surface(film);
                exact += t.texel(p.x.floor() as i64, p.y.floor() as i64).x as f64;
            }
        }
        exact /= (n * n) as f64;
        let bounding = sat.box_average(lo, hi).value.x as f64;
        let to_st = LinearMap {
            scale: glam::Vec2::splat(1.0 / 32.0),
            offset: glam::Vec2::ZERO,
        };
        let subdivision = Subdivision::ProjectedSize { limit: 1.0 / 16.0 };
        let subdivided = catmull(&Turned, &to_st, &sat, subdivision, i, j).value.x as f64;
        assert!(
            (bounding - exact).abs() > 0.1 && (subdivided - exact).abs() < 0.02,
            "exact {exact}, bounding rectangle {bounding}, subdivided {subdivided}"
        );
    }
}
