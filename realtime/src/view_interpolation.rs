//! View interpolation (5.6.2): a new view made from two rendered views with depth.
//!
//! The chapter names view interpolation among the image-based methods: the
//! input is images, not geometry, and the cost of a new view depends on its
//! pixels, not on the scene. With a depth per pixel, each pixel of a
//! rendered view is a point of the scene; moved to the new camera it lands
//! where that point is seen from there.
//!
//! 1. **Forward warping** ([`forward_warp`]): each pixel of a reference
//!    view is unprojected by its depth to the world point it shows, projected
//!    by the new camera and written to the pixel it falls in, the nearest
//!    point winning (a z-buffer in the new view).
//! 2. **Holes filled from the other view** ([`merge`]): what one reference
//!    view did not see (the background it had behind an object, which the
//!    new view uncovers) the other may have; where both have a point the
//!    nearer wins, and two points of the same surface are blended by how
//!    close the new camera is to each reference.
//! 3. **A simple fill** ([`fill_holes`]) for what neither saw: each hole
//!    takes the farther of its nearest filled neighbours on its row (a hole
//!    left by parallax is background uncovered beside a nearer object).
//!
//! The method needs a diffuse scene (the colour of a point must not depend
//! on where it is seen from: [`BoxScene::radiance`]) and views close enough
//! together. **The failure**: as the baseline between the two views grows,
//! more of the new view was seen by neither (and the fill guesses), and the
//! warped pixels spread apart; the error against the true render grows
//! (`chart_view_interpolation`). The remedy, the chapter's remark that the
//! images must sample the scene densely enough, is more reference views:
//! interpolate between the two nearest of a denser row.

use crate::boxes::{BoxScene, RenderedView};
use glam::Vec3;
use lighting::output::LinearImage;
use shading::camera::{Camera, Viewport};

/// A view being built from warped pixels: colours, depths in the new view, and which pixels are filled.
#[derive(Clone, Debug, PartialEq)]
pub struct Warped {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Colours (linear RGB), row by row from the top.
    pub color: Vec<Vec3>,
    /// Depth along the new view's axis of the point each pixel got (∞ for a hole).
    pub distance: Vec<f32>,
}

impl Warped {
    /// An empty view: every pixel a hole.
    pub fn empty(width: u32, height: u32) -> Warped {
        let n = (width * height) as usize;
        Warped {
            width,
            height,
            color: vec![Vec3::ZERO; n],
            distance: vec![f32::INFINITY; n],
        }
    }

    /// Whether pixel `k` is a hole.
    pub fn is_hole(&self, k: usize) -> bool {
        !self.distance[k].is_finite()
    }

    /// The number of holes.
    pub fn holes(&self) -> usize {
        (0..self.distance.len())
            .filter(|&k| self.is_hole(k))
            .count()
    }

    /// The colours as a linear image (holes black).
    pub fn image(&self) -> LinearImage {
        LinearImage::from_fn(self.width, self.height, |x, y| {
            image::Rgb(self.color[(y * self.width + x) as usize].to_array())
        })
    }
}

/// The world point that pixel `(x, y)` of `view` shows, from its depth; `None` where it shows nothing.
///
/// The inverse of the projection: the pixel centre and depth are normalised
/// device coordinates `(x, y, 2·depth − 1)`, taken back through the inverse
/// of `projection · view`.
pub fn unproject(view: &RenderedView, x: u32, y: u32) -> Option<Vec3> {
    let depth = view.depth[(y * view.width + x) as usize];
    if depth >= 1.0 {
        return None;
    }
    let ndc = Viewport::new(view.width, view.height).to_ndc(Viewport::pixel_centre(x, y));
    let inverse = view.camera.view_projection().inverse();
    Some(shading::camera::transform_point(
        &inverse,
        Vec3::new(ndc.x, ndc.y, 2.0 * depth - 1.0),
    ))
}

/// Forward warping: every pixel of `source` moved to where `target` (a `width × height` view) sees its point.
///
/// One matrix does it, `M = VP_target · VP_source⁻¹` (McMillan's 3D warp):
/// it takes a source pixel's normalised device coordinates and depth
/// `(x, y, 2·depth − 1, 1)` straight to the target's clip space, whose `w`
/// is the point's depth along the target's view axis; the pixel the point
/// falls in keeps it if it is the nearest so far.
pub fn forward_warp(source: &RenderedView, target: &Camera, width: u32, height: u32) -> Warped {
    let mut out = Warped::empty(width, height);
    let warp = target.view_projection() * source.camera.view_projection().inverse();
    let (from, to) = (
        Viewport::new(source.width, source.height),
        Viewport::new(width, height),
    );
    for y in 0..source.height {
        for x in 0..source.width {
            let k_source = (y * source.width + x) as usize;
            let depth = source.depth[k_source];
            if depth >= 1.0 {
                continue; // nothing seen there
            }
            let ndc = from.to_ndc(Viewport::pixel_centre(x, y));
            let clip = warp * Vec3::new(ndc.x, ndc.y, 2.0 * depth - 1.0).extend(1.0);
            if shading::clip::near_distance(clip) <= 0.0 {
                continue; // in front of the new near plane, or behind the new eye
            }
            let s = to.to_screen(clip.truncate() / clip.w);
            let (i, j) = (s.x.floor(), s.y.floor());
            if i < 0.0 || j < 0.0 || i >= width as f32 || j >= height as f32 {
                continue;
            }
            let k = (j as u32 * width + i as u32) as usize;
            if clip.w < out.distance[k] {
                out.distance[k] = clip.w;
                out.color[k] = source.color[k_source];
            }
        }
    }
    out
}

/// Two points closer than this fraction of their distance are taken for one surface and blended.
pub const SAME_SURFACE: f32 = 0.02;

/// Merges two warped views: the nearer point wins; points of one surface are blended with weights `1 − t` and `t`.
///
/// `t` is where the new view lies between the first (0) and the second (1) reference.
pub fn merge(a: &Warped, b: &Warped, t: f32) -> Warped {
    let mut out = Warped::empty(a.width, a.height);
    for k in 0..a.distance.len() {
        let (da, db) = (a.distance[k], b.distance[k]);
        (out.color[k], out.distance[k]) = match (a.is_hole(k), b.is_hole(k)) {
            (true, true) => continue,
            (false, true) => (a.color[k], da),
            (true, false) => (b.color[k], db),
            (false, false) => {
                if (da - db).abs() <= SAME_SURFACE * da.min(db) {
                    (a.color[k].lerp(b.color[k], t), da.min(db))
                } else if da < db {
                    (a.color[k], da)
                } else {
                    (b.color[k], db)
                }
            }
        };
    }
    out
}

/// The simple fill: each hole takes the colour of the farther of the nearest filled pixels to its left and right.
///
/// Returns the number of holes filled; a row with no filled pixel stays black.
pub fn fill_holes(view: &mut Warped) -> usize {
    let w = view.width as usize;
    let mut filled = 0;
    let source = view.clone();
    for row in 0..view.height as usize {
        let base = row * w;
        for x in 0..w {
            let k = base + x;
            if !source.is_hole(k) {
                continue;
            }
            let left = (0..x).rev().map(|i| base + i).find(|&i| !source.is_hole(i));
            let right = (x + 1..w).map(|i| base + i).find(|&i| !source.is_hole(i));
            let pick = match (left, right) {
                (Some(l), Some(r)) => Some(if source.distance[l] >= source.distance[r] {
                    l
                } else {
                    r
                }),
                (l, r) => l.or(r),
            };
            if let Some(p) = pick {
                view.color[k] = source.color[p];
                view.distance[k] = source.distance[p];
                filled += 1;
            }
        }
    }
    filled
}

/// A view interpolated from two references, with what each step left.
#[derive(Clone, Debug)]
pub struct Interpolated {
    /// The final image.
    pub image: LinearImage,
    /// Holes of the first reference's warp alone.
    pub holes_first: usize,
    /// Holes left after merging both warps (filled by the simple fill).
    pub holes_after_merge: usize,
}

/// The view `target` (`width × height`) interpolated from `a` and `b`, `t` of the way from `a` to `b`.
pub fn interpolate(
    a: &RenderedView,
    b: &RenderedView,
    target: &Camera,
    t: f32,
    width: u32,
    height: u32,
) -> Interpolated {
    let wa = forward_warp(a, target, width, height);
    let wb = forward_warp(b, target, width, height);
    let mut merged = merge(&wa, &wb, t);
    let holes_after_merge = fill_holes(&mut merged);
    Interpolated {
        image: merged.image(),
        holes_first: wa.holes(),
        holes_after_merge,
    }
}

/// The view-interpolation scene: a room (checkered back wall and floor) with blocks at several depths.
pub fn blocks_room() -> BoxScene {
    use crate::boxes::SolidBox;
    let t = 0.2;
    let mut boxes = vec![
        SolidBox {
            checker: 0.8,
            ..SolidBox::plain(
                Vec3::new(-8.0, -t, -10.0),
                Vec3::new(8.0, 0.0, 4.0),
                Vec3::new(0.7, 0.65, 0.55),
            )
        },
        SolidBox {
            checker: 1.0,
            ..SolidBox::plain(
                Vec3::new(-8.0, 0.0, -10.0 - t),
                Vec3::new(8.0, 5.0, -10.0),
                Vec3::new(0.3, 0.45, 0.75),
            )
        },
        SolidBox::plain(
            Vec3::new(-8.0 - t, 0.0, -10.0),
            Vec3::new(-8.0, 5.0, 4.0),
            Vec3::new(0.7, 0.35, 0.3),
        ),
        SolidBox::plain(
            Vec3::new(8.0, 0.0, -10.0),
            Vec3::new(8.0 + t, 5.0, 4.0),
            Vec3::new(0.35, 0.65, 0.35),
        ),
        SolidBox::plain(
            Vec3::new(-8.0, 5.0, -10.0),
            Vec3::new(8.0, 5.0 + t, 4.0),
            Vec3::splat(0.8),
        ),
    ];
    for (min, max, color) in [
        (
            Vec3::new(-2.6, 0.0, -3.5),
            Vec3::new(-1.4, 1.6, -2.5),
            Vec3::new(0.85, 0.3, 0.3),
        ),
        (
            Vec3::new(0.4, 0.0, -5.5),
            Vec3::new(1.6, 2.4, -4.5),
            Vec3::new(0.9, 0.8, 0.3),
        ),
        (
            Vec3::new(-0.5, 0.0, -8.0),
            Vec3::new(0.5, 3.2, -7.0),
            Vec3::new(0.3, 0.75, 0.6),
        ),
        (
            Vec3::new(2.4, 0.0, -2.2),
            Vec3::new(3.0, 1.0, -1.6),
            Vec3::new(0.7, 0.4, 0.85),
        ),
        (
            Vec3::new(-4.5, 0.0, -6.5),
            Vec3::new(-3.3, 2.0, -5.5),
            Vec3::new(0.95, 0.95, 0.9),
        ),
    ] {
        boxes.push(SolidBox::plain(min, max, color));
    }
    BoxScene {
        boxes,
        to_light: Vec3::new(-0.4, 1.0, 0.6).normalize(),
        background: Vec3::ZERO,
    }
}

/// The camera of the interpolation figures `offset` to the right of the middle view (x = 0),
/// looking straight ahead (−z, a little down): moving it changes only where things appear, not which way it looks.
pub fn camera_at(offset: f32, aspect: f32) -> Camera {
    let eye = Vec3::new(offset, 1.6, 2.5);
    Camera {
        look_from: eye,
        look_at: eye + Vec3::new(0.0, -0.25, -1.0),
        vup: Vec3::Y,
        vfov: 55.0,
        aspect,
        near: 0.1,
        far: 40.0,
    }
}

/// The reference views at `−baseline/2` and `+baseline/2`, the interpolated middle view and its truth.
pub fn interpolate_middle(
    scene: &BoxScene,
    baseline: f32,
    width: u32,
    height: u32,
) -> (Interpolated, RenderedView) {
    let aspect = width as f32 / height as f32;
    let a = scene.render(&camera_at(-0.5 * baseline, aspect), width, height);
    let b = scene.render(&camera_at(0.5 * baseline, aspect), width, height);
    let target = camera_at(0.0, aspect);
    (
        interpolate(&a, &b, &target, 0.5, width, height),
        scene.render(&target, width, height),
    )
}

/// The remedy for a wide baseline: `count` reference views evenly spread over it (`count ≥ 2`),
/// and the middle view interpolated from the nearest one on each side of it.
pub fn interpolate_from_row(
    scene: &BoxScene,
    baseline: f32,
    count: usize,
    width: u32,
    height: u32,
) -> Interpolated {
    let count = count.max(2);
    let aspect = width as f32 / height as f32;
    let offsets: Vec<f32> = (0..count)
        .map(|k| baseline * (k as f32 / (count - 1) as f32 - 0.5))
        .collect();
    // The two nearest the middle (x = 0) strictly left and right of it (a view at 0 itself,
    // for an odd count, would be the answer, not an interpolation).
    let oa = offsets
        .iter()
        .copied()
        .filter(|&o| o < 0.0)
        .fold(f32::MIN, f32::max);
    let ob = offsets
        .iter()
        .copied()
        .filter(|&o| o > 0.0)
        .fold(f32::MAX, f32::min);
    let a = scene.render(&camera_at(oa, aspect), width, height);
    let b = scene.render(&camera_at(ob, aspect), width, height);
    let t = -oa / (ob - oa);
    interpolate(&a, &b, &camera_at(0.0, aspect), t, width, height)
}
