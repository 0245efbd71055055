//! Hidden surfaces: the chapter's step (3), a z-buffered scan-line rasterizer (Fig. 5.13b).
//!
//! [`Rasterizer::draw`] takes triangles whose vertices are already in clip
//! space ([`ClipVertex`]: the caller's vertex stage multiplied them by a
//! [`Camera`](crate::camera::Camera)'s `view_projection` and attached the
//! values to interpolate), and for each one
//!
//! 1. clips it against the near plane ([`clip_near`]), divides by `w` and
//!    maps it to the screen with the [`Viewport`];
//! 2. culls it if it faces away and [`Culling`] says so: seen on the screen
//!    (y down), a front face's vertices run clockwise, which is
//!    counter-clockwise in NDC (y up), OpenGL's default;
//! 3. *sets it up once*: sorts its vertices top to bottom, the slope
//!    `dx/dy` of its three edges, and how each interpolated value changes
//!    down the long edge and along a scan line;
//! 4. walks it as Fig. 5.13b draws: for each scan line `y_s` between its top
//!    and bottom, the two edge crossings `x_a`, `x_b` and the values there,
//!    then along the span from `x_a` to `x_b`, adding the constant step of
//!    each value per pixel;
//! 5. at each pixel keeps the nearest surface (the z-buffer): a fragment
//!    whose depth is *less* than the stored one is shaded by the caller's
//!    fragment function (after the depth test: early z), and if that
//!    returns a value, the pixel and its depth are written.
//!
//! **Fill rule.** Pixels are sampled at their centres `(i + 0.5, j + 0.5)`,
//! and a pixel belongs to a triangle when its centre is inside, or on a top
//! or left edge. In scan-line form: the rows `j` from `ceil(y_top − 0.5)` to
//! `ceil(y_bottom − 0.5) − 1`, and on each row the pixels `i` from
//! `ceil(x_a − 0.5)` to `ceil(x_b − 0.5) − 1`. The screen positions are
//! first snapped to 1/[`SUBPIXEL`] of a pixel, as GPUs do, so that these
//! ceilings are computed exactly, in integers, down each edge (a DDA: one
//! division per edge, then additions). Two triangles that share an edge then
//! find the same crossing for it on every row, so one of them ends its span
//! where the other begins it: every pixel along a shared edge is filled
//! exactly once, with no holes and no double writes, also where many edges
//! meet at a vertex on a pixel centre (floating-point crossings get those
//! wrong by one pixel: a test found it). Ties in depth go
//! to the triangle drawn first (the test is "less", not "less or equal").
//!
//! **Interpolation.** [`Interpolation::PerspectiveCorrect`] interpolates
//! `a/w` and `1/w`, which are linear on the screen, and divides per pixel:
//! `a = (a/w)/(1/w)`, the value at the surface point the pixel sees.
//! [`Interpolation::ScreenLinear`] interpolates `a` itself linearly on the
//! screen, which is what the chapter's Gouraud formulas (Fig. 5.13b) do:
//! `I_a = I_1 + (I_2 − I_1)(y_s − y_1)/(y_2 − y_1)` down one edge, `I_b`
//! likewise down the other, `I = I_a + (I_b − I_a)(x − x_a)/(x_b − x_a)`
//! along the scan line. The two agree for a triangle facing the eye and
//! differ on one seen at an angle; depth is always screen-linear (`z/w` is
//! linear on the screen). For polygons with more than three vertices the
//! chapter's interpolation is [`crate::polygon::scan_line_interpolate`].
//!
//! **Threads.** The image is cut into bands of [`BAND_HEIGHT`] rows. Every
//! triangle is set up once (in parallel), and listed in each band it
//! overlaps, in drawing order; then the bands are rasterized in parallel,
//! each drawing its triangles in order. Every value at a pixel is computed
//! from that pixel's row and column alone, never from where a band starts,
//! so the image is the same, bit for bit, for any number of threads.
//!
//! **Speed.** The work per triangle (projection, snapping, culling,
//! gradients) is done once, the work per row is two integer steps and one
//! evaluation of the values at the edge, and the work per pixel is one
//! depth compare and, only if it passes, the division by `1/w` and the
//! fragment function. Nothing is allocated per pixel or per triangle; a
//! draw call allocates its set-up list and bins once. On the benchmark
//! scene (`shared/bench/raster.md`) most of the time is spent in the
//! fragment function and the span loop; the bench is `benches/raster.rs`.

use crate::camera::Viewport;
use crate::clip::{ClipVertex, clip_near, near_distance};
use crate::varying::Varying;
use glam::{Vec2, Vec4};
use rayon::prelude::*;

/// Rows per band of the image; the bands are rasterized in parallel.
///
/// Small enough for several bands per thread even on a small image (a
/// 64-row hemicube face has 8), large enough that a small triangle usually
/// lies in one or two bands. The image does not depend on it.
pub const BAND_HEIGHT: u32 = 8;

/// How the values at the vertices are interpolated across a triangle.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Interpolation {
    /// Interpolate `a/w` and `1/w` on the screen and divide per pixel: the
    /// value at the surface point each pixel sees (what GPUs do).
    #[default]
    #[doc(alias = "hyperbolic")]
    PerspectiveCorrect,
    /// Interpolate `a` linearly on the screen, as the chapter's Gouraud
    /// formulas (Fig. 5.13b) do; the value drifts on a surface seen at an angle.
    #[doc(alias = "Gouraud")]
    #[doc(alias = "affine")]
    ScreenLinear,
}

/// Which triangles back-face culling removes before they are rasterized.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Culling {
    /// Draw every triangle, front or back facing.
    #[default]
    Off,
    /// Remove triangles that face away from the eye (their vertices run
    /// clockwise in NDC): right for a closed mesh seen from outside.
    BackFaces,
    /// Remove triangles that face the eye, keeping the back faces.
    FrontFaces,
}

/// What the fragment function learns about one pixel covered by one triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment<V> {
    /// The pixel's column, 0 at the left.
    pub x: u32,
    /// The pixel's row, 0 at the top.
    pub y: u32,
    /// Depth at the pixel centre, in `[0, 1]` from the near to the far plane.
    pub depth: f32,
    /// The vertex values interpolated to the pixel centre (see [`Interpolation`]).
    pub varying: V,
    /// The index of the triangle in the `triangles` slice given to [`Rasterizer::draw`].
    pub triangle: usize,
    /// Whether the triangle faces the eye (counter-clockwise in NDC).
    pub front_facing: bool,
}

/// A colour buffer of pixels `P` and its z-buffer, `width × height`, row 0 at the top.
///
/// `P` is whatever the fragment function returns: a linear [`Color`](lighting::Color),
/// packed RGBA8 `[u8; 4]`, or a patch id `u32` for the hemicube.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameBuffer<P> {
    width: u32,
    height: u32,
    color: Vec<P>,
    depth: Vec<f32>,
}

impl<P: Copy> FrameBuffer<P> {
    /// A `width × height` buffer filled with `background`, depth 1 (the far plane) everywhere.
    pub fn new(width: u32, height: u32, background: P) -> Self {
        let n = width as usize * height as usize;
        Self {
            width,
            height,
            color: vec![background; n],
            depth: vec![1.0; n],
        }
    }

    /// Fills the colours with `background` and the depths with 1, keeping the memory.
    pub fn clear(&mut self, background: P) {
        self.color.fill(background);
        self.depth.fill(1.0);
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The viewport covering the whole buffer.
    pub fn viewport(&self) -> Viewport {
        Viewport::new(self.width, self.height)
    }

    /// The pixel in column `x`, row `y`. Panics outside the buffer.
    pub fn pixel(&self, x: u32, y: u32) -> P {
        self.color[self.index(x, y)]
    }

    /// The depth stored for column `x`, row `y`. Panics outside the buffer.
    pub fn depth_at(&self, x: u32, y: u32) -> f32 {
        self.depth[self.index(x, y)]
    }

    /// All pixels, row by row from the top.
    pub fn pixels(&self) -> &[P] {
        &self.color
    }

    /// All depths, row by row from the top.
    pub fn depths(&self) -> &[f32] {
        &self.depth
    }

    fn index(&self, x: u32, y: u32) -> usize {
        assert!(
            x < self.width && y < self.height,
            "pixel ({x}, {y}) outside the buffer"
        );
        y as usize * self.width as usize + x as usize
    }
}

impl FrameBuffer<lighting::Color> {
    /// The colours as a linear image, to write with [`lighting::output::write_png`].
    pub fn to_image(&self) -> lighting::output::LinearImage {
        let data = self.color.iter().flat_map(|c| c.to_array()).collect();
        lighting::output::LinearImage::from_raw(self.width, self.height, data)
            .expect("the buffer holds width × height pixels")
    }
}

/// The rasterizer's settings; [`Rasterizer::draw`] does the work.
///
/// ```
/// use shading::clip::ClipVertex;
/// use shading::raster::{FrameBuffer, Rasterizer};
/// use glam::Vec4;
/// // A triangle given directly in clip space (w = 1: NDC), covering the
/// // lower-left half of a 4×4 image: x + y ≤ 0 in NDC.
/// let v = |x: f32, y: f32| ClipVertex { position: Vec4::new(x, y, 0.0, 1.0), varying: () };
/// let mut image = FrameBuffer::new(4, 4, 0u8);
/// Rasterizer::default().draw(&mut image, &[v(-1.0, -1.0), v(1.0, -1.0), v(-1.0, 1.0)], &[[0, 1, 2]], |_| Some(1u8));
/// // The 6 pixel centres strictly below the diagonal are filled; the 4 on it lie on the
/// // triangle's right edge, which the fill rule leaves to the neighbour across it.
/// assert_eq!(image.pixels().iter().filter(|&&p| p == 1).count(), 6);
/// assert_eq!(image.pixel(0, 3), 1); // bottom-left
/// assert_eq!(image.pixel(3, 0), 0); // top-right
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Rasterizer {
    /// Which faces back-face culling removes; [`Culling::Off`] by default.
    pub culling: Culling,
    /// How vertex values are interpolated; perspective-correct by default.
    pub interpolation: Interpolation,
}

/// Screen coordinates are snapped to `1/SUBPIXEL` of a pixel, so that the
/// fill rule can be decided exactly, in integers.
///
/// With 8 bits of subpixel precision (as most GPUs), a vertex moves by at most
/// 1/512 of a pixel.
pub const SUBPIXEL: i64 = 256;

/// Triangles reaching further than this many pixels from the image are not
/// drawn: beyond it the exact integer arithmetic of the edges could overflow.
///
/// Only a triangle almost touching the eye plane (after near clipping, with
/// a tiny `near`) projects that far; a guard band of ±2²¹ pixels is about a
/// thousand screens wide.
pub const GUARD_BAND: f32 = (1u32 << 21) as f32;

/// A straight edge from its upper end `(x_0, y_0)` to its lower end, in subpixel units.
///
/// Row `j` (centre `y_s = j + 0.5`) crosses it at `x = x_0 + (y_s − y_0)·Δx/Δy`,
/// and the first pixel whose centre is at or right of the crossing is
/// `ceil(x − 0.5)`. In subpixel units that is `ceil(N/D)` with
/// `N = x_0·Δy + (y_s − y_0)·Δx − Δy·S/2` and `D = S·Δy`: integers, so the
/// answer is exact, the same for both triangles that share the edge and for
/// whichever row the walk starts at.
#[derive(Clone, Copy, Debug)]
struct Edge {
    x0: i64,
    y0: i64,
    dx: i64,
    dy: i64,
}

/// An [`Edge`] being walked down row by row (a DDA): `first = ceil(N/D)` and
/// the remainder `e = first·D − N ∈ [0, D)`, stepped without division.
#[derive(Clone, Copy, Debug)]
struct EdgeWalk {
    first: i64,
    e: i64,
    d: i64,
    step_q: i64,
    step_r: i64,
}

impl Edge {
    fn new(top: [i64; 2], bottom: [i64; 2]) -> Self {
        Self {
            x0: top[0],
            y0: top[1],
            dx: bottom[0] - top[0],
            dy: bottom[1] - top[1],
        }
    }

    /// Starts walking at row `j` (once per edge and band).
    fn walk_from(self, j: u32) -> EdgeWalk {
        let y_s = j as i64 * SUBPIXEL + SUBPIXEL / 2;
        let n = self.x0 * self.dy + (y_s - self.y0) * self.dx - self.dy * (SUBPIXEL / 2);
        let d = SUBPIXEL * self.dy;
        let (first, e) = ceil_div(n, d);
        let (step_q, step_r) = ceil_div(SUBPIXEL * self.dx, d);
        // ceil_div gives step = q·d − r; the walk wants step = q'·d + r' with 0 ≤ r' < d.
        let (step_q, step_r) = if step_r == 0 {
            (step_q, 0)
        } else {
            (step_q - 1, d - step_r)
        };
        EdgeWalk {
            first,
            e,
            d,
            step_q,
            step_r,
        }
    }
}

/// `(c, e)` with `c = ceil(n/d)` and `e = c·d − n ∈ [0, d)`, exactly, for `d > 0`.
///
/// A 64-bit integer division is slow on many CPUs; the quotient is estimated
/// in `f64` (off by at most one for our magnitudes) and corrected in integers.
#[inline]
fn ceil_div(n: i64, d: i64) -> (i64, i64) {
    let mut c = (n as f64 / d as f64).ceil() as i64;
    let mut e = c * d - n;
    while e < 0 {
        c += 1;
        e += d;
    }
    while e >= d {
        c -= 1;
        e -= d;
    }
    (c, e)
}

impl EdgeWalk {
    /// Moves to the next row: `N += S·Δx`.
    #[inline]
    fn step(&mut self) {
        self.first += self.step_q;
        let t = self.step_r - self.e;
        if t > 0 {
            self.first += 1;
            self.e = self.d - t;
        } else {
            self.e = -t;
        }
    }
}

/// The values interpolated across a triangle: depth, `q = 1/w` (1 when
/// screen-linear) and the caller's values times `q`.
#[derive(Clone, Copy, Debug)]
struct Interpolants<V> {
    z: f32,
    q: f32,
    a: V,
}

impl<V: Varying> Interpolants<V> {
    #[inline]
    fn add(self, o: Self) -> Self {
        Self {
            z: self.z + o.z,
            q: self.q + o.q,
            a: self.a.add(o.a),
        }
    }
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self {
            z: self.z - o.z,
            q: self.q - o.q,
            a: self.a.sub(o.a),
        }
    }
    #[inline]
    fn scale(self, s: f32) -> Self {
        Self {
            z: self.z * s,
            q: self.q * s,
            a: self.a.scale(s),
        }
    }
}

/// A triangle set up for scan conversion: everything that is the same on every row.
#[derive(Clone, Copy, Debug)]
struct Setup<V> {
    triangle: usize,
    front_facing: bool,
    /// First row and one past the last row, already clamped to the image.
    rows: (u32, u32),
    /// y of the middle vertex in subpixels: rows above it use `upper`, from it on `lower`.
    y_mid: i64,
    long: Edge,
    upper: Edge,
    lower: Edge,
    /// Whether the long edge (top to bottom vertex) is the left one.
    long_is_left: bool,
    /// The long edge in pixels, for the values at its crossing: `x(y) = x_top + (y − y_top)·dx/dy`.
    top_x: f32,
    top_y: f32,
    long_dxdy: f32,
    /// The interpolants at the top vertex, their change per unit y down the
    /// long edge, and per unit x along a scan line.
    top: Interpolants<V>,
    down_long: Interpolants<V>,
    along_x: Interpolants<V>,
}

/// Clamps a pixel index computed in subpixel arithmetic to `[0, limit]`.
#[inline]
fn clamp_index(i: i64, limit: u32) -> u32 {
    i.clamp(0, limit as i64) as u32
}

/// The first row `ceil((y − S/2)/S)` whose centre is at or below `y` (in subpixels).
#[inline]
fn first_row_at_or_below(y: i64) -> i64 {
    -((SUBPIXEL / 2 - y).div_euclid(SUBPIXEL))
}

impl Rasterizer {
    /// Rasterizes `triangles` (indices into `vertices`) into `target`, calling `fragment` per pixel.
    ///
    /// - `vertices`: clip-space positions and values to interpolate, the
    ///   output of the caller's vertex stage;
    /// - `triangles`: three indices per triangle, drawn in this order;
    ///   a triangle with an index out of range, no area on the screen, or
    ///   a vertex beyond the [`GUARD_BAND`] is skipped;
    /// - `fragment`: called for each pixel a triangle covers that passes the
    ///   depth test (`depth < stored depth`); `Some(p)` writes `p` and the
    ///   depth, `None` discards the fragment (e.g. a transparent texel).
    ///
    /// Fragments of one pixel are shaded in triangle order; fragments of
    /// different pixels may be shaded on different threads at the same time.
    /// See the module doc for the fill rule and the interpolation.
    pub fn draw<V, P, F>(
        &self,
        target: &mut FrameBuffer<P>,
        vertices: &[ClipVertex<V>],
        triangles: &[[u32; 3]],
        fragment: F,
    ) where
        V: Varying,
        P: Copy + Send + Sync,
        F: Fn(&Fragment<V>) -> Option<P> + Sync,
    {
        let viewport = target.viewport();
        if viewport.width == 0 || viewport.height == 0 {
            return;
        }
        let perspective = self.interpolation == Interpolation::PerspectiveCorrect;

        // Set-up, once per triangle, in parallel, into one slot per triangle (an
        // indexed collect: no reallocation, no copying). The rare second triangle
        // that near clipping makes goes to a short list of its own.
        let set_up_clipped = |index: usize, which: usize| {
            let corners = triangles[index].map(|i| vertices.get(i as usize).copied());
            let [Some(a), Some(b), Some(c)] = corners else {
                return None;
            };
            let clipped = clip_near([a, b, c]);
            let t = clipped.triangles().get(which)?;
            self.set_up(index, t, viewport, perspective)
        };
        let mut firsts: Vec<Option<Setup<V>>> = Vec::new();
        (0..triangles.len())
            .into_par_iter()
            .map(|index| set_up_clipped(index, 0))
            .collect_into_vec(&mut firsts);
        let seconds: Vec<Setup<V>> = (0..triangles.len())
            .into_par_iter()
            .filter(|&index| {
                let near = |i: u32| {
                    vertices
                        .get(i as usize)
                        .map(|v| near_distance(v.position) >= 0.0)
                };
                let inside = triangles[index].map(near);
                inside.iter().filter(|&&k| k == Some(true)).count() == 2 && !inside.contains(&None)
            })
            .filter_map(|index| set_up_clipped(index, 1))
            .collect();

        // Binning: each band lists the set-ups that overlap it, in drawing order.
        // Set-up `s` is `firsts[s]` for s < n, else `seconds[s − n]`.
        let n = triangles.len();
        let setup = |s: u32| match firsts.get(s as usize) {
            Some(first) => first.as_ref(),
            None => seconds.get(s as usize - n),
        };
        let bands = viewport.height.div_ceil(BAND_HEIGHT) as usize;
        let mut bins: Vec<Vec<u32>> = vec![Vec::new(); bands];
        let mut next_second = 0;
        for (index, first) in firsts.iter().enumerate() {
            let mut bin = |s: u32, rows: (u32, u32)| {
                let (first, end) = rows;
                for bin in
                    &mut bins[(first / BAND_HEIGHT) as usize..=((end - 1) / BAND_HEIGHT) as usize]
                {
                    bin.push(s);
                }
            };
            if let Some(first) = first {
                bin(index as u32, first.rows);
            }
            while let Some(second) = seconds.get(next_second).filter(|s| s.triangle == index) {
                bin((n + next_second) as u32, second.rows);
                next_second += 1;
            }
        }

        let width = viewport.width as usize;
        let band_pixels = BAND_HEIGHT as usize * width;
        target
            .color
            .par_chunks_mut(band_pixels)
            .zip(target.depth.par_chunks_mut(band_pixels))
            .zip(bins.par_iter())
            .enumerate()
            .for_each(|(band, ((color, depth), bin))| {
                let band_rows = (
                    band as u32 * BAND_HEIGHT,
                    band as u32 * BAND_HEIGHT + (color.len() / width) as u32,
                );
                for setup in bin.iter().filter_map(|&s| setup(s)) {
                    if perspective {
                        scan_convert::<V, P, F, true>(
                            setup, band_rows, width, color, depth, &fragment,
                        );
                    } else {
                        scan_convert::<V, P, F, false>(
                            setup, band_rows, width, color, depth, &fragment,
                        );
                    }
                }
            });
    }

    /// Projects, culls and sets up one triangle (already clipped to the near plane).
    fn set_up<V: Varying>(
        &self,
        triangle: usize,
        corners: &[ClipVertex<V>; 3],
        viewport: Viewport,
        perspective: bool,
    ) -> Option<Setup<V>> {
        if corners.iter().any(|v| v.position.w <= 0.0) {
            return None; // not a perspective (or affine) projection: nothing sensible to draw
        }
        let limit = GUARD_BAND + viewport.width.max(viewport.height) as f32;
        let mut screen = [(
            [0i64; 2],
            Interpolants {
                z: 0.0,
                q: 0.0,
                a: corners[0].varying,
            },
        ); 3];
        for (out, v) in screen.iter_mut().zip(corners) {
            let p: Vec4 = v.position;
            let q = 1.0 / p.w;
            let s = viewport.to_screen(p.truncate() * q);
            // `!(a < b)` is also true for NaN.
            if !(s.x.abs() < limit && s.y.abs() < limit) {
                return None;
            }
            let q = if perspective { q } else { 1.0 };
            let snap = |c: f32| (c * SUBPIXEL as f32).round() as i64;
            *out = (
                [snap(s.x), snap(s.y)],
                Interpolants {
                    z: s.z,
                    q,
                    a: v.varying.scale(q),
                },
            );
        }

        // Twice the signed area on the screen (y down), exact: negative for a front face.
        let cross = |o: [i64; 2], a: [i64; 2], b: [i64; 2]| {
            (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
        };
        let area2 = cross(screen[0].0, screen[1].0, screen[2].0);
        if area2 == 0 {
            return None; // degenerate: covers no pixel centre
        }
        let front_facing = area2 < 0;
        match self.culling {
            Culling::BackFaces if !front_facing => return None,
            Culling::FrontFaces if front_facing => return None,
            _ => {}
        }

        // Rows covered: centres with y_top ≤ y_s < y_bottom.
        let mut sorted = screen;
        sorted.sort_by_key(|v| v.0[1]);
        let [(top, i_top), (mid, _), (bottom, i_bottom)] = sorted;
        let first = clamp_index(first_row_at_or_below(top[1]), viewport.height);
        let end = clamp_index(first_row_at_or_below(bottom[1]), viewport.height);
        if first >= end {
            return None;
        }

        // The values change linearly on the snapped triangle; per unit x along a scan line:
        // ∂f/∂x = ((f1 − f0)·e2.y − (f2 − f0)·e1.y) / area2.
        let to_pixels = |p: [i64; 2]| Vec2::new(p[0] as f32, p[1] as f32) / SUBPIXEL as f32;
        let e1 = to_pixels(screen[1].0) - to_pixels(screen[0].0);
        let e2 = to_pixels(screen[2].0) - to_pixels(screen[0].0);
        let area2 = e1.perp_dot(e2);
        let d1 = screen[1].1.sub(screen[0].1);
        let d2 = screen[2].1.sub(screen[0].1);
        let along_x = d1.scale(e2.y / area2).sub(d2.scale(e1.y / area2));
        // And per unit y down the long edge, as the chapter's I_a: (f_bottom − f_top)/(y_bottom − y_top).
        let (top_f, bottom_f) = (to_pixels(top), to_pixels(bottom));
        let down_long = i_bottom.sub(i_top).scale(1.0 / (bottom_f.y - top_f.y));

        Some(Setup {
            triangle,
            front_facing,
            rows: (first, end),
            y_mid: mid[1],
            long: Edge::new(top, bottom),
            upper: Edge::new(top, mid),
            lower: Edge::new(mid, bottom),
            // With y down, (bottom − top) × (mid − top) < 0 when the middle vertex is right of the long edge.
            long_is_left: cross(top, bottom, mid) < 0,
            top_x: top_f.x,
            top_y: top_f.y,
            long_dxdy: (bottom_f.x - top_f.x) / (bottom_f.y - top_f.y),
            top: i_top,
            down_long,
            along_x,
        })
    }
}

/// Scan-converts the rows of one set-up triangle that lie in one band (Fig. 5.13b).
fn scan_convert<V, P, F, const PERSPECTIVE: bool>(
    setup: &Setup<V>,
    band_rows: (u32, u32),
    width: usize,
    color: &mut [P],
    depth: &mut [f32],
    fragment: &F,
) where
    V: Varying,
    P: Copy,
    F: Fn(&Fragment<V>) -> Option<P>,
{
    let first = setup.rows.0.max(band_rows.0);
    let end = setup.rows.1.min(band_rows.1);
    if first >= end {
        return;
    }
    let row_centre = |j: u32| j as i64 * SUBPIXEL + SUBPIXEL / 2;
    let mut long = setup.long.walk_from(first);
    let mut on_upper = row_centre(first) < setup.y_mid;
    let mut short = if on_upper {
        setup.upper.walk_from(first)
    } else {
        setup.lower.walk_from(first)
    };
    for j in first..end {
        if on_upper && row_centre(j) >= setup.y_mid {
            on_upper = false;
            short = setup.lower.walk_from(j);
        }
        // The two edge crossings of this scan line, x_a on the left and x_b on the right,
        // as the first pixel centres at or right of them.
        let (a, b) = if setup.long_is_left {
            (long.first, short.first)
        } else {
            (short.first, long.first)
        };
        long.step();
        short.step();
        let i_first = clamp_index(a, width as u32);
        let i_end = clamp_index(b, width as u32);
        if i_first >= i_end {
            continue;
        }
        // The values at the long edge's crossing x_long, then at the first pixel centre of the span.
        let y_s = j as f32 + 0.5;
        let x_long = setup.top_x + (y_s - setup.top_y) * setup.long_dxdy;
        let at_edge = setup.top.add(setup.down_long.scale(y_s - setup.top_y));
        let mut value = at_edge.add(setup.along_x.scale(i_first as f32 + 0.5 - x_long));

        let row = (j - band_rows.0) as usize * width;
        let span = row + i_first as usize..row + i_end as usize;
        for (i, (c, d)) in
            (i_first..i_end).zip(color[span.clone()].iter_mut().zip(&mut depth[span]))
        {
            if value.z < *d {
                let varying = if PERSPECTIVE {
                    value.a.scale(1.0 / value.q)
                } else {
                    value.a
                };
                let f = Fragment {
                    x: i,
                    y: j,
                    depth: value.z,
                    varying,
                    triangle: setup.triangle,
                    front_facing: setup.front_facing,
                };
                if let Some(p) = fragment(&f) {
                    *c = p;
                    *d = value.z;
                }
            }
            value = value.add(setup.along_x);
        }
    }
}
