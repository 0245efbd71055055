//! Catmull's prefilter by subdivision (Catmull 1974; section 5.4.3, the left half of Fig. 5.31).
//!
//! Catmull's answer to texture aliasing: a pixel P should show the *average*
//! of the texture over the region A of the surface that P sees, mapped into
//! the texture as a region T. He found A by subdividing the surface: a
//! parametric surface is split in (u, v) into four pieces, and each piece
//! again, until a piece maps to one pixel; then the texels of the piece's
//! (s, t) rectangle are averaged. Here, for pixel P:
//!
//! 1. **The start.** The four corners of P, mapped back onto the surface
//!    ([`SurfaceView::surface`]), bound the region A it sees; their (u, v)
//!    bounding rectangle is the first piece.
//! 2. **Subdivide.** A piece is a (u, v) rectangle. Its projection onto the
//!    film is the quadrilateral of its four projected corners (a plane under
//!    perspective maps straight lines to straight lines). A piece whose
//!    projection misses P is dropped; one that is not yet small enough is
//!    split into four at its (u, v) centre. **Small enough** is the
//!    [`Subdivision`] rule: Catmull's, the projection fits within `limit`
//!    pixels ([`Subdivision::ProjectedSize`], `limit` = 1 is his "one
//!    pixel"); or a fixed number of splits, whatever the piece projects to
//!    ([`Subdivision::FixedDepth`], the failure below).
//! 3. **Average its texels.** A final piece *maps to* P when the projection
//!    of its (u, v) centre lies in P. Its texels are those of its (s, t)
//!    rectangle, `f(u, v) = (s, t)` being a [`LinearMap`], and their average
//!    is exact: Catmull summed them, here a summed-area table
//!    ([`crate::sat`], Crow 1984) gives the same sum in 36 reads whatever
//!    the piece's size, which matters at the horizon, where one piece
//!    covers millions of texels.
//! 4. **The pixel's value** is the average of its pieces weighted by the
//!    area of their projections (the shoelace formula on the projected
//!    quadrilateral), so that it tends to the box-filtered pixel, the
//!    benchmark's truth, as the pieces shrink.
//!
//! **What it costs.** Everything the chapter says makes it slow is here: for
//! every pixel the surface-to-screen map is evaluated at every piece's
//! corners, and the texels of every piece averaged. On the checkerboard
//! benchmark a pixel's pre-image is a thin slanted quadrilateral inside a
//! much larger (u, v) rectangle, so even at a limit of one pixel a pixel
//! takes tens of pieces (about a hundred on average, two hundred in the far
//! rows); each halving of the limit quadruples them, and the error (the
//! pieces at P's edges, assigned whole to one side) falls by about two
//! (the tests measure both).
//!
//! **The failure: stopping too early.** A piece larger than the pixel
//! ([`Subdivision::ProjectedSize`] with a limit of several pixels, or
//! [`Subdivision::FixedDepth`] with few splits) is averaged whole, so the
//! pixel takes the texels of regions it does not see: the far rows blur to
//! grey. Depth 0, the start piece alone, is the bounding rectangle of the
//! pixel's pre-image, what the summed-area filter ([`crate::sat`]) averages.
//! The remedy is Catmull's own rule: split until a piece maps to one pixel.

use crate::mapping::LinearMap;
use crate::sampler::Lookup;
use crate::sat::SummedAreaTable;
use glam::{DVec2, DVec3};

/// A surface seen by a camera: where its points land on the film, and back.
///
/// Film coordinates are pixels: `(px, py)`, x to the right, y *down*, pixel
/// `(i, j)` covering `[i, i+1] × [j, j+1]` (the benchmark's convention).
pub trait SurfaceView {
    /// The film point `(px, py)` where the surface point `(u, v)` is seen.
    fn film(&self, uv: DVec2) -> DVec2;
    /// The surface point `(u, v)` seen at the film point `(px, py)`.
    fn surface(&self, film: DVec2) -> DVec2;
}

/// When a piece of the surface is small enough to be averaged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Subdivision {
    /// Catmull's rule: split until the projection's bounding box is at most
    /// `limit` pixels wide and high (`limit` = 1: a piece maps to one pixel).
    ProjectedSize {
        /// The largest projected side of a final piece, in pixels (> 0).
        limit: f64,
    },
    /// Split every piece `depth` times, `4^depth` final pieces from the start
    /// piece, whatever they project to (the failure of the module doc).
    FixedDepth {
        /// How many times the start piece is split.
        depth: u32,
    },
}

/// The most splits any piece gets, whatever the rule: a guard against a
/// limit of zero or a view that returns NaN (2^-40 of the start piece is
/// far below anything a pixel can resolve).
pub const MAX_DEPTH: u32 = 40;

/// A piece of the surface: the (u, v) rectangle `[lo, hi]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piece {
    /// The corner with the smaller u and v.
    pub lo: DVec2,
    /// The corner with the larger u and v.
    pub hi: DVec2,
}

impl Piece {
    /// The (u, v) centre.
    pub fn centre(&self) -> DVec2 {
        0.5 * (self.lo + self.hi)
    }

    /// The four corners, counter-clockwise in (u, v) from `lo`.
    pub fn corners(&self) -> [DVec2; 4] {
        [
            self.lo,
            DVec2::new(self.hi.x, self.lo.y),
            self.hi,
            DVec2::new(self.lo.x, self.hi.y),
        ]
    }

    /// The four quarters, split at the (u, v) centre.
    ///
    /// ```
    /// use texture::catmull::Piece;
    /// use glam::DVec2;
    /// let p = Piece { lo: DVec2::ZERO, hi: DVec2::new(2.0, 4.0) };
    /// let q = p.quarters();
    /// assert_eq!(q[0], Piece { lo: DVec2::ZERO, hi: DVec2::new(1.0, 2.0) });
    /// assert_eq!(q[3].hi, p.hi);
    /// ```
    pub fn quarters(&self) -> [Piece; 4] {
        let c = self.centre();
        [
            Piece { lo: self.lo, hi: c },
            Piece {
                lo: DVec2::new(c.x, self.lo.y),
                hi: DVec2::new(self.hi.x, c.y),
            },
            Piece {
                lo: DVec2::new(self.lo.x, c.y),
                hi: DVec2::new(c.x, self.hi.y),
            },
            Piece { lo: c, hi: self.hi },
        ]
    }
}

/// The area of the quadrilateral `q` (its corners in order), by the shoelace formula.
///
/// ```
/// use texture::catmull::quad_area;
/// use glam::DVec2;
/// let unit = [DVec2::ZERO, DVec2::X, DVec2::ONE, DVec2::Y];
/// assert_eq!(quad_area(&unit), 1.0);
/// ```
pub fn quad_area(q: &[DVec2; 4]) -> f64 {
    let twice: f64 = (0..4).map(|k| q[k].perp_dot(q[(k + 1) % 4])).sum();
    0.5 * twice.abs()
}

/// What the subdivision of one pixel gathers.
struct Gather<'a, V: ?Sized> {
    view: &'a V,
    to_st: &'a LinearMap,
    sat: &'a SummedAreaTable,
    subdivision: Subdivision,
    /// The pixel `[lo, hi]` on the film.
    pixel_lo: DVec2,
    pixel_hi: DVec2,
    /// `Σ area·average`, `Σ area`, reads and pieces averaged.
    sum: DVec3,
    weight: f64,
    reads: u32,
    /// The final piece whose projected centre is nearest the pixel's centre,
    /// and that distance², for a pixel that no centre falls in (see [`catmull`]).
    nearest: Option<(f64, Piece)>,
    /// The final pieces that map to the pixel, if asked for ([`catmull_pieces`]).
    kept: Option<Vec<Piece>>,
}

impl<V: SurfaceView + ?Sized> Gather<'_, V> {
    /// The average of the texture over `piece`'s (s, t) rectangle, in texels of the table.
    fn average(&mut self, piece: &Piece) -> DVec3 {
        let (w, h) = self.sat.size();
        let texels = DVec2::new(w as f64, h as f64);
        let (scale, offset) = (self.to_st.scale.as_dvec2(), self.to_st.offset.as_dvec2());
        let a = (piece.lo * scale + offset) * texels;
        let b = (piece.hi * scale + offset) * texels;
        let lookup = self.sat.box_average(a.min(b), a.max(b));
        self.reads += lookup.texel_reads;
        lookup.value.as_dvec3()
    }

    fn visit(&mut self, piece: Piece, depth: u32) {
        let projected = piece.corners().map(|c| self.view.film(c));
        let lo = projected.iter().copied().fold(DVec2::INFINITY, DVec2::min);
        let hi = projected
            .iter()
            .copied()
            .fold(DVec2::NEG_INFINITY, DVec2::max);
        // A piece whose projection misses the pixel holds nothing that maps to it.
        if hi.x < self.pixel_lo.x
            || lo.x > self.pixel_hi.x
            || hi.y < self.pixel_lo.y
            || lo.y > self.pixel_hi.y
        {
            return;
        }
        let small_enough = match self.subdivision {
            Subdivision::ProjectedSize { limit } => {
                let size = hi - lo;
                size.x <= limit && size.y <= limit
            }
            Subdivision::FixedDepth { depth: d } => depth >= d,
        };
        if !small_enough && depth < MAX_DEPTH {
            for quarter in piece.quarters() {
                self.visit(quarter, depth + 1);
            }
            return;
        }
        let centre = self.view.film(piece.centre());
        let maps_to_pixel = centre.x >= self.pixel_lo.x
            && centre.x < self.pixel_hi.x
            && centre.y >= self.pixel_lo.y
            && centre.y < self.pixel_hi.y;
        if maps_to_pixel {
            let area = quad_area(&projected);
            let average = self.average(&piece);
            self.sum += area * average;
            self.weight += area;
            if let Some(kept) = &mut self.kept {
                kept.push(piece);
            }
        } else {
            let d2 = centre.distance_squared(0.5 * (self.pixel_lo + self.pixel_hi));
            if self.nearest.is_none_or(|(best, _)| d2 < best) {
                self.nearest = Some((d2, piece));
            }
        }
    }
}

/// Catmull's value of pixel `(i, j)`: the texture averaged over the surface it sees.
///
/// `view` maps the surface to the film, `to_st` its (u, v) to (s, t), and
/// `sat` is the summed-area table of the texture (its wrap mode applies);
/// the steps are those of the module doc. The value is
/// `Σ_pieces A_p·T̄_p / Σ_pieces A_p` over the final pieces that map into the
/// pixel, `A_p` the area of a piece's projection and `T̄_p` the average of
/// its texels; the reads are the table entries read (36 per piece).
///
/// A pixel into which no piece maps (only possible when the pieces may be
/// as large as the pixel, `limit ≥ ½`, or with a fixed depth) takes the
/// piece whose projected centre is nearest its own centre; a pixel that
/// sees no surface at all is 0.
///
/// ```
/// use texture::catmull::{catmull, Subdivision, SurfaceView};
/// use texture::{mapping::LinearMap, sat::SummedAreaTable, Texture};
/// use glam::{DVec2, Vec3};
/// // A plane seen head-on: one unit of (u, v) is one pixel, (s, t) = (u, v)/8.
/// struct HeadOn;
/// impl SurfaceView for HeadOn {
///     fn film(&self, uv: DVec2) -> DVec2 { uv }
///     fn surface(&self, film: DVec2) -> DVec2 { film }
/// }
/// let to_st = LinearMap { scale: glam::Vec2::splat(1.0 / 8.0), offset: glam::Vec2::ZERO };
/// let sat = SummedAreaTable::new(&Texture::from_fn(8, 8, |_, _| Vec3::splat(0.25)));
/// let l = catmull(&HeadOn, &to_st, &sat, Subdivision::ProjectedSize { limit: 1.0 }, 3, 5);
/// assert_eq!(l.value, Vec3::splat(0.25)); // one piece, the pixel itself
/// assert_eq!(l.texel_reads, 36);
/// ```
#[doc(alias = "subdivision")]
#[doc(alias = "prefilter")]
pub fn catmull<V: SurfaceView + ?Sized>(
    view: &V,
    to_st: &LinearMap,
    sat: &SummedAreaTable,
    subdivision: Subdivision,
    i: u32,
    j: u32,
) -> Lookup {
    subdivide(view, to_st, sat, subdivision, i, j, None).0
}

/// [`catmull`]'s value of pixel `(i, j)` and the final pieces that map into the pixel, in the
/// order they were averaged (Fig. 5.31(a) draws them).
///
/// ```
/// use texture::catmull::{catmull, catmull_pieces, Subdivision, SurfaceView};
/// use texture::{mapping::LinearMap, sat::SummedAreaTable, Texture};
/// use glam::{DVec2, Vec3};
/// struct HeadOn;
/// impl SurfaceView for HeadOn {
///     fn film(&self, uv: DVec2) -> DVec2 { uv }
///     fn surface(&self, film: DVec2) -> DVec2 { film }
/// }
/// let to_st = LinearMap { scale: glam::Vec2::splat(1.0 / 8.0), offset: glam::Vec2::ZERO };
/// let sat = SummedAreaTable::new(&Texture::from_fn(8, 8, |a, _| Vec3::splat(a as f32)));
/// let rule = Subdivision::ProjectedSize { limit: 0.5 };
/// let (lookup, pieces) = catmull_pieces(&HeadOn, &to_st, &sat, rule, 3, 5);
/// assert_eq!(pieces.len(), 4); // the pixel split once into its quarters
/// assert_eq!(lookup, catmull(&HeadOn, &to_st, &sat, rule, 3, 5));
/// ```
pub fn catmull_pieces<V: SurfaceView + ?Sized>(
    view: &V,
    to_st: &LinearMap,
    sat: &SummedAreaTable,
    subdivision: Subdivision,
    i: u32,
    j: u32,
) -> (Lookup, Vec<Piece>) {
    let (lookup, kept) = subdivide(view, to_st, sat, subdivision, i, j, Some(Vec::new()));
    (lookup, kept.unwrap_or_default())
}

/// The subdivision of pixel `(i, j)` (the module doc's steps), keeping the final pieces in
/// `kept` if it is given.
fn subdivide<V: SurfaceView + ?Sized>(
    view: &V,
    to_st: &LinearMap,
    sat: &SummedAreaTable,
    subdivision: Subdivision,
    i: u32,
    j: u32,
    kept: Option<Vec<Piece>>,
) -> (Lookup, Option<Vec<Piece>>) {
    let pixel_lo = DVec2::new(i as f64, j as f64);
    let pixel_hi = pixel_lo + DVec2::ONE;
    // The start piece: the (u, v) bounding rectangle of the pixel's corners on the surface.
    let corners = [
        pixel_lo,
        DVec2::new(pixel_hi.x, pixel_lo.y),
        DVec2::new(pixel_lo.x, pixel_hi.y),
        pixel_hi,
    ]
    .map(|c| view.surface(c));
    let start = Piece {
        lo: corners.iter().copied().fold(DVec2::INFINITY, DVec2::min),
        hi: corners
            .iter()
            .copied()
            .fold(DVec2::NEG_INFINITY, DVec2::max),
    };
    let mut gather = Gather {
        view,
        to_st,
        sat,
        subdivision,
        pixel_lo,
        pixel_hi,
        sum: DVec3::ZERO,
        weight: 0.0,
        reads: 0,
        nearest: None,
        kept,
    };
    gather.visit(start, 0);
    let value = if gather.weight > 0.0 {
        gather.sum / gather.weight
    } else if let Some((_, piece)) = gather.nearest {
        gather.average(&piece)
    } else {
        DVec3::ZERO
    };
    (
        Lookup {
            value: value.as_vec3(),
            texel_reads: gather.reads,
        },
        gather.kept,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::checkerboard::{Checkerboard, TO_ST, checker_texture};
    use crate::texture::Texture;
    use glam::{Vec2, Vec3};
    use lighting::random::SplitMix64;

    /// A plane seen head-on, `scale` units of (u, v) per pixel, shifted by `shift`.
    struct HeadOn {
        scale: f64,
        shift: DVec2,
    }

    impl SurfaceView for HeadOn {
        fn film(&self, uv: DVec2) -> DVec2 {
            (uv - self.shift) / self.scale
        }
        fn surface(&self, film: DVec2) -> DVec2 {
            film * self.scale + self.shift
        }
    }

    /// The benchmark's exact pixel (the box-filtered checkerboard, exact along x,
    /// a dense midpoint rule along y).
    fn truth(scene: &Checkerboard, i: u32, j: u32) -> f64 {
        let n = 4096;
        (0..n)
            .map(|m| scene.scanline_average(i, j as f64 + (m as f64 + 0.5) / n as f64))
            .sum::<f64>()
            / n as f64
    }

    /// Rows of the benchmark's far (0-31), middle (32-127) and near (128-255) bands.
    const ROWS: [u32; 7] = [2, 9, 20, 45, 90, 180, 250];
    /// Rows of its far band.
    const FAR: [u32; 3] = [2, 9, 20];

    /// Pixels of the benchmark in `rows` (every 37th column).
    fn pixels(rows: &[u32]) -> Vec<(u32, u32)> {
        rows.iter()
            .copied()
            .flat_map(|j| (5..512).step_by(37).map(move |i| (i, j)))
            .collect()
    }

    /// Catmull's RMSE over the [`pixels`] of `rows` and his pieces per pixel (36 reads a piece).
    fn catmull_error(subdivision: Subdivision, rows: &[u32]) -> (f64, f64) {
        let scene = Checkerboard::BENCHMARK;
        let sat = SummedAreaTable::new(&checker_texture(512));
        let px = pixels(rows);
        let (mut sq, mut reads) = (0.0, 0u64);
        for &(i, j) in &px {
            let l = catmull(&scene, &TO_ST, &sat, subdivision, i, j);
            sq += (l.value.x as f64 - truth(&scene, i, j)).powi(2);
            reads += l.texel_reads as u64;
        }
        let n = px.len() as f64;
        ((sq / n).sqrt(), reads as f64 / 36.0 / n)
    }

    #[test]
    fn a_piece_that_is_the_pixel_gives_the_exact_box_average_of_its_texels() {
        // Head-on, 2 × 2 texels per pixel and shifted off the texel grid: the start piece
        // projects to exactly one pixel, so it is the one piece, and its average is the
        // area-weighted average of the texels it covers.
        let texture = Texture::from_fn(16, 16, |a, b| {
            Vec3::splat(SplitMix64::for_pixel(a, b, 16).next_f32())
        });
        let sat = SummedAreaTable::new(&texture);
        let to_st = LinearMap {
            scale: Vec2::splat(1.0 / 16.0),
            offset: Vec2::ZERO,
        };
        let view = HeadOn {
            scale: 2.0,
            shift: DVec2::new(0.25, 0.75),
        };
        let (i, j) = (2, 3);
        let l = catmull(
            &view,
            &to_st,
            &sat,
            Subdivision::ProjectedSize { limit: 1.0 },
            i,
            j,
        );
        assert_eq!(l.texel_reads, 36, "one piece");
        let lo = view.surface(DVec2::new(i as f64, j as f64));
        let hi = lo + DVec2::splat(2.0);
        let n = 1000;
        let mut brute = 0.0;
        for a in 0..n {
            for b in 0..n {
                let p = lo
                    + (hi - lo)
                        * DVec2::new((a as f64 + 0.5) / n as f64, (b as f64 + 0.5) / n as f64);
                brute += texture.texel(p.x.floor() as i64, p.y.floor() as i64).x as f64;
            }
        }
        brute /= (n * n) as f64;
        assert!(
            (l.value.x as f64 - brute).abs() < 2e-3,
            "{} vs {brute}",
            l.value.x
        );
    }

    #[test]
    fn catmull_converges_to_the_box_filtered_pixel_as_the_pieces_shrink() {
        let errors = [1.0, 0.5, 0.25]
            .map(|limit| catmull_error(Subdivision::ProjectedSize { limit }, &ROWS).0);
        for w in errors.windows(2) {
            assert!(w[1] < 0.75 * w[0], "RMSE at limits 1, 1/2, 1/4: {errors:?}");
        }
        assert!(errors[2] < 0.005, "RMSE at limits 1, 1/2, 1/4: {errors:?}");
    }

    #[test]
    fn each_halving_of_the_limit_quadruples_the_pieces() {
        // The cost of the method: the pieces tile the pixel, so their number goes as 1/limit².
        let pieces = [1.0, 0.5, 0.25]
            .map(|limit| catmull_error(Subdivision::ProjectedSize { limit }, &ROWS).1);
        for w in pieces.windows(2) {
            let ratio = w[1] / w[0];
            assert!(
                (3.5..=4.5).contains(&ratio),
                "pieces per pixel at limits 1, 1/2, 1/4: {pieces:?}"
            );
        }
        // Even at one pixel, a pixel of the benchmark takes tens of pieces (its pre-image is
        // a thin slanted quadrilateral in a (u, v) rectangle much larger than it).
        assert!(pieces[0] > 20.0, "{pieces:?}");
    }

    #[test]
    fn stopping_before_a_piece_maps_to_one_pixel_blurs_the_horizon_and_one_pixel_cures_it() {
        // The failure: pieces up to 8 pixels across, or the start piece alone (depth 0,
        // the bounding rectangle of the pixel's pre-image: what the summed-area filter
        // averages), take the averages of regions the pixel does not see.
        let one_pixel = catmull_error(Subdivision::ProjectedSize { limit: 1.0 }, &FAR).0;
        let eight_pixels = catmull_error(Subdivision::ProjectedSize { limit: 8.0 }, &FAR).0;
        let start_piece = catmull_error(Subdivision::FixedDepth { depth: 0 }, &FAR).0;
        assert!(
            eight_pixels > 4.0 * one_pixel && start_piece > 8.0 * one_pixel,
            "far-band RMSE: start piece {start_piece}, limit 8 {eight_pixels}, limit 1 {one_pixel}"
        );
    }
}
