//! The hierarchical z-buffer (5.6.2, Fig. 5.44): occlusion culling decided on line, per frame.
//!
//! The potentially visible set ([`crate::pvs`]) is computed ahead of time
//! for a region of space. Greene, Kass and Miller's hierarchical z-buffer
//! decides for the current view instead:
//!
//! 1. draw the big occluders (a housing's walls) into a depth buffer;
//! 2. build a *depth pyramid* over it ([`DepthPyramid`]): level 0 is the
//!    depth buffer, and each texel of level `l + 1` holds the **largest**
//!    depth of the 2 × 2 texels under it, so a texel of level `l` bounds
//!    from behind everything drawn in its `2^l × 2^l` pixels;
//! 3. for each other object, an *occlusion query*: the screen rectangle and
//!    the nearest depth of its bounding box ([`screen_bounds`]); at the
//!    level where the rectangle covers at most 4 × 4 texels, if the box's
//!    nearest depth is behind the largest depth of those texels, every
//!    pixel the object could cover already holds something nearer, and the
//!    object is dropped without transforming a vertex of it.
//!
//! The test is conservative: the box contains the object, its rectangle
//! (widened by a pixel for the rasterizer's snapping) contains every pixel
//! centre the object covers, the depth of any point of the box is at least
//! the smallest depth of its corners (depth grows with the distance along
//! the view axis, which is linear over the box, so its minimum is at a
//! corner), and the final z-buffer holds depths no larger than the
//! occluders' (it holds the occluders too). A box that reaches behind the
//! eye is never dropped. So a dropped object would have lost every depth
//! test, and the image is the same bit for bit.

use crate::pipeline::{Frame, Part};
use crate::scene::{Scene, world_bounds};
use glam::{Mat4, Vec3};
use rayon::prelude::*;
use shading::mesh::Bounds;
use shading::raster::{Culling, Rasterizer};
use std::collections::HashMap;

/// How far behind the pyramid's depth a box's nearest depth must be to be called hidden.
///
/// The rasterizer interpolates depth in f32, so a fragment's depth can come
/// out a few units in the last place below its triangle's smallest corner
/// depth; 10⁻⁵ (about 170 ulps near depth 1) covers that many times over.
pub const DEPTH_GUARD: f32 = 1e-5;

/// Texels a query reads along each axis, at most.
///
/// Greene's test reads 2 × 2 texels of the level where the box spans two;
/// those texels can cover four times the box's area, so near a silhouette
/// they reach the background and the box is kept. Reading 4 × 4 of the
/// next finer level costs 16 reads instead of 4 and bounds the box more
/// tightly: on the housing's outside view of Fig. 5.44 it drops more of the
/// hidden parts (measured in the chart, `chart_culling`).
pub const QUERY_TEXELS: u32 = 4;

/// A depth pyramid: level 0 the depth buffer, each level above the largest depth of 2 × 2 texels below.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DepthPyramid {
    /// `(width, height, depths)` per level, finest first; level `l` is `⌈W/2^l⌉ × ⌈H/2^l⌉`.
    levels: Vec<(u32, u32, Vec<f32>)>,
}

/// A box seen on the screen: the pixels it can cover and its nearest depth.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScreenBounds {
    /// The first and last column it can cover (inclusive).
    pub x: (u32, u32),
    /// The first and last row it can cover (inclusive).
    pub y: (u32, u32),
    /// The smallest depth (in `[0, 1]`, 0 at the near plane) of its corners.
    pub z_min: f32,
}

/// What an occlusion query can say about a box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Footprint {
    /// It covers no pixel of the image.
    OffScreen,
    /// It reaches behind the near plane: it cannot be bounded on the screen, so it is kept.
    CrossesNearPlane,
    /// Its rectangle and nearest depth.
    On(ScreenBounds),
}

/// Where the box `bounds` (world space) can fall on a `width × height` image, seen through `view_projection`.
///
/// ```
/// use realtime::hierarchical_z::{screen_bounds, Footprint};
/// use shading::camera::Camera;
/// use shading::mesh::Bounds;
/// use glam::Vec3;
/// let camera = Camera { aspect: 1.0, ..Camera::default() }; // at (0, 0, 5) looking at the origin
/// let b = Bounds { min: Vec3::splat(-0.1), max: Vec3::splat(0.1) };
/// let Footprint::On(s) = screen_bounds(&b, &camera.view_projection(), 100, 100) else { panic!() };
/// assert!(s.x.0 < 50 && s.x.1 >= 50 && s.y.0 < 50 && s.y.1 >= 50); // round the image centre
/// let behind = Bounds { min: Vec3::new(-0.1, -0.1, 6.0), max: Vec3::new(0.1, 0.1, 7.0) };
/// assert_eq!(screen_bounds(&behind, &camera.view_projection(), 100, 100), Footprint::CrossesNearPlane);
/// ```
pub fn screen_bounds(
    bounds: &Bounds,
    view_projection: &Mat4,
    width: u32,
    height: u32,
) -> Footprint {
    let viewport = shading::camera::Viewport::new(width, height);
    let (mut lo, mut hi) = (Vec3::INFINITY, Vec3::NEG_INFINITY);
    for k in 0..8 {
        let corner = Vec3::select(
            glam::BVec3::new(k & 1 != 0, k & 2 != 0, k & 4 != 0),
            bounds.max,
            bounds.min,
        );
        let clip = *view_projection * corner.extend(1.0);
        if shading::clip::near_distance(clip) <= 0.0 {
            return Footprint::CrossesNearPlane;
        }
        let s = viewport.to_screen(clip.truncate() / clip.w);
        lo = lo.min(s);
        hi = hi.max(s);
    }
    // Pixel i is covered when its centre i + 0.5 is inside; a pixel of margin on each side
    // for the rasterizer's snapping of vertices to 1/256 of a pixel.
    let (x0, x1) = ((lo.x - 1.5).floor(), (hi.x + 0.5).ceil());
    let (y0, y1) = ((lo.y - 1.5).floor(), (hi.y + 0.5).ceil());
    if x1 < 0.0 || y1 < 0.0 || x0 > (width - 1) as f32 || y0 > (height - 1) as f32 {
        return Footprint::OffScreen;
    }
    let clamp = |v: f32, n: u32| v.clamp(0.0, (n - 1) as f32) as u32;
    Footprint::On(ScreenBounds {
        x: (clamp(x0, width), clamp(x1, width)),
        y: (clamp(y0, height), clamp(y1, height)),
        z_min: lo.z,
    })
}

impl DepthPyramid {
    /// The pyramid of a `width × height` depth buffer (row by row from the top).
    ///
    /// ```
    /// use realtime::hierarchical_z::DepthPyramid;
    /// let p = DepthPyramid::build(&[0.1, 0.2, 0.3, 0.4, 0.5, 0.6], 3, 2);
    /// assert_eq!(p.level_count(), 3); // 3×2, 2×1, 1×1
    /// assert_eq!(p.level(1), (2, 1, &[0.5, 0.6][..])); // the largest of each 2×2 (or fewer at the edge)
    /// assert_eq!(p.level(2).2, &[0.6]);
    /// ```
    pub fn build(depths: &[f32], width: u32, height: u32) -> DepthPyramid {
        let mut pyramid = DepthPyramid::default();
        pyramid.rebuild(depths, width, height);
        pyramid
    }

    /// Rebuilds the pyramid in place from a new depth buffer (keeping its memory).
    pub fn rebuild(&mut self, depths: &[f32], width: u32, height: u32) {
        debug_assert_eq!(depths.len(), (width * height) as usize);
        let mut levels = std::mem::take(&mut self.levels);
        levels.truncate(1);
        if levels.is_empty() {
            levels.push((0, 0, Vec::new()));
        }
        levels[0].0 = width;
        levels[0].1 = height;
        levels[0].2.clear();
        levels[0].2.extend_from_slice(depths);
        let mut l = 0;
        while levels[l].0 > 1 || levels[l].1 > 1 {
            let (w, h) = (levels[l].0, levels[l].1);
            let (nw, nh) = (w.div_ceil(2), h.div_ceil(2));
            let below = &levels[l].2;
            let mut next = Vec::with_capacity((nw * nh) as usize);
            for j in 0..nh {
                for i in 0..nw {
                    let mut m = f32::NEG_INFINITY;
                    for (di, dj) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                        let (x, y) = (2 * i + di, 2 * j + dj);
                        if x < w && y < h {
                            m = m.max(below[(y * w + x) as usize]);
                        }
                    }
                    next.push(m);
                }
            }
            levels.push((nw, nh, next));
            l += 1;
        }
        self.levels = levels;
    }

    /// The number of levels (1 for a 1 × 1 buffer).
    pub fn level_count(&self) -> usize {
        self.levels.len()
    }

    /// Level `l`: its width, height and depths.
    pub fn level(&self, l: usize) -> (u32, u32, &[f32]) {
        let (w, h, d) = &self.levels[l];
        (*w, *h, d)
    }

    /// The largest depth over the pixels `x.0..=x.1 × y.0..=y.1`, read from at most
    /// [`QUERY_TEXELS`]² texels of the finest level where the rectangle spans that few each way
    /// (an upper bound: each texel bounds more pixels than the rectangle's).
    pub fn max_depth_over(&self, x: (u32, u32), y: (u32, u32)) -> f32 {
        let span = QUERY_TEXELS - 1;
        let mut l = 0;
        while l + 1 < self.levels.len()
            && ((x.1 >> l) - (x.0 >> l) > span || (y.1 >> l) - (y.0 >> l) > span)
        {
            l += 1;
        }
        let (w, _, d) = self.level(l);
        let mut m = f32::NEG_INFINITY;
        for j in (y.0 >> l)..=(y.1 >> l) {
            for i in (x.0 >> l)..=(x.1 >> l) {
                m = m.max(d[(j * w + i) as usize]);
            }
        }
        m
    }

    /// The occlusion query: whether a box with these screen bounds is hidden behind what the pyramid holds.
    pub fn is_occluded(&self, s: &ScreenBounds) -> bool {
        s.z_min - DEPTH_GUARD > self.max_depth_over(s.x, s.y)
    }
}

/// Stage 1's hierarchical z-buffer culling: draws the occluders among `draws` into the frame's
/// depth pass, builds the pyramid, and keeps the occluders and the objects that the queries
/// cannot prove hidden (in their order).
///
/// `transform` is stage 2's work for one `(object, level)`: the depth pass
/// uses exactly the clip-space triangles the frame will draw.
pub(crate) fn cull(
    scene: &Scene,
    draws: &[(usize, usize)],
    occluders: &[usize],
    view_projection: &Mat4,
    transform: impl Fn((usize, usize)) -> Part + Sync,
    frame: &mut Frame,
) -> Vec<(usize, usize)> {
    let mut is_occluder = vec![false; scene.objects.len()];
    for &k in occluders {
        if let Some(flag) = is_occluder.get_mut(k) {
            *flag = true;
        }
    }
    // (1) The occluders' depths.
    let parts: Vec<Part> = draws
        .par_iter()
        .filter(|d| is_occluder[d.0])
        .map(|&d| transform(d))
        .collect();
    let mut vertices = Vec::new();
    let mut triangles = Vec::new();
    for (v, t, _) in parts {
        let offset = vertices.len() as u32;
        vertices.extend_from_slice(&v);
        triangles.extend(t.iter().map(|t| t.map(|i| i + offset)));
    }
    frame.depth_pass.clear(());
    Rasterizer {
        culling: Culling::Off,
        ..Rasterizer::default()
    }
    .draw(&mut frame.depth_pass, &vertices, &triangles, |_| Some(()));
    // (2) The pyramid.
    let (width, height) = (frame.depth_pass.width(), frame.depth_pass.height());
    frame
        .pyramid
        .rebuild(frame.depth_pass.depths(), width, height);
    // (3) One query per other object, against the box of the level it would draw.
    let mut level_bounds: HashMap<(usize, usize), Option<Bounds>> = HashMap::new();
    let pyramid = &frame.pyramid;
    draws
        .iter()
        .copied()
        .filter(|&(k, level)| {
            if is_occluder[k] {
                return true;
            }
            let object = &scene.objects[k];
            let model_box = *level_bounds
                .entry((object.model, level))
                .or_insert_with(|| scene.models[object.model].lod.levels[level].mesh.bounds());
            let Some(model_box) = model_box else {
                return false; // an empty mesh draws nothing
            };
            match screen_bounds(
                &world_bounds(&model_box, &object.transform),
                view_projection,
                width,
                height,
            ) {
                Footprint::OffScreen => false,
                Footprint::CrossesNearPlane => true,
                Footprint::On(s) => !pyramid.is_occluded(&s),
            }
        })
        .collect()
}
