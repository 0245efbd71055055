//! Scenes of solid boxes, drawn two ways that agree: rasterized and ray cast (5.6.2).
//!
//! The rest of section 5.6.2 needs scenes whose truth can be computed
//! exactly: the housing of Fig. 5.44 is walls, and the rooms of the
//! environment maps, the panoramas (Fig. 5.45) and view interpolation are
//! walls and blocks. A solid box is its [`Bounds`]; a [`BoxScene`] is drawn
//!
//! - **rasterized** ([`BoxScene::gbuffer`]) by shading's z-buffered
//!   rasterizer, as the real-time methods draw it (the maps, the panoramas,
//!   the reference views), and
//! - **ray cast** ([`BoxScene::cast`]) by the slab test, exactly: the truth
//!   of a reflection, and the rays of a potentially visible set.
//!
//! The light leaving a surface point is the same towards every viewer
//! ([`BoxScene::radiance`]: an ambient term plus Lambert's `n·l` under one
//! directional light, with an optional checker on the faces), so an
//! image-based method, which moves the colour seen from one point to
//! another, is exact wherever its geometry is right: its error measures
//! only what the method gets wrong.
//!
//! **The one place that calls `raytrace`.** The slab test
//! (`raytrace::aabb::Aabb::slab_interval`, Kay and Kajiya's, NaN-safe) and the
//! workspace's checker (`raytrace::checker::is_even_cell`) are used here and
//! nowhere else in this crate: [`ray_box`] and [`SolidBox::albedo`].

use glam::{Vec3, Vec4};
use lighting::output::LinearImage;
use shading::camera::Camera;
use shading::clip::ClipVertex;
use shading::mesh::{Bounds, Mesh};
use shading::raster::{Culling, FrameBuffer, Rasterizer};

/// The ambient share of [`BoxScene::radiance`]: `k_a` of `k_d·(k_a + (1 − k_a)·max(n·l, 0))`.
pub const K_A: f32 = 0.3;

/// The interval `[t_enter, t_exit]` of `(t_min, t_max)` in which the ray `origin + t·D` is inside `bounds`.
///
/// `inv_direction` is `1/D` componentwise. This is raytrace's slab test
/// ([`raytrace::aabb::Aabb::slab_interval`]): robust for rays parallel to a
/// face and for rays through edges. A ray that starts inside the box enters
/// it at `t_min`.
///
/// ```
/// use realtime::boxes::ray_box;
/// use shading::mesh::Bounds;
/// use glam::Vec3;
/// let unit = Bounds { min: Vec3::ZERO, max: Vec3::ONE };
/// let d = Vec3::X;
/// assert_eq!(ray_box(&unit, Vec3::new(-1.0, 0.5, 0.5), d.recip(), 0.0, 10.0).map(|t| t.0), Some(1.0));
/// assert_eq!(ray_box(&unit, Vec3::new(-1.0, 2.0, 0.5), d.recip(), 0.0, 10.0), None);
/// ```
pub fn ray_box(
    bounds: &Bounds,
    origin: Vec3,
    inv_direction: Vec3,
    t_min: f32,
    t_max: f32,
) -> Option<(f32, f32)> {
    raytrace::aabb::Aabb {
        min: bounds.min,
        max: bounds.max,
    }
    .slab_interval(origin, inv_direction, t_min, t_max)
}

/// The outward unit normal of the face of `bounds` nearest to `point` (a point on its surface).
///
/// ```
/// use realtime::boxes::face_normal;
/// use shading::mesh::Bounds;
/// use glam::Vec3;
/// let unit = Bounds { min: Vec3::ZERO, max: Vec3::ONE };
/// assert_eq!(face_normal(&unit, Vec3::new(0.5, 1.0, 0.3)), Vec3::Y);
/// assert_eq!(face_normal(&unit, Vec3::new(0.0, 0.2, 0.3)), -Vec3::X);
/// ```
pub fn face_normal(bounds: &Bounds, point: Vec3) -> Vec3 {
    let mut best = (f32::INFINITY, Vec3::X);
    for axis in 0..3 {
        let unit = Vec3::AXES[axis];
        for (plane, sign) in [(bounds.min[axis], -1.0), (bounds.max[axis], 1.0)] {
            let d = (point[axis] - plane).abs();
            if d < best.0 {
                best = (d, sign * unit);
            }
        }
    }
    best.1
}

/// The mesh of a box: 24 vertices (four per face, so each face has its own flat normal) and 12 triangles, counter-clockwise seen from outside.
///
/// ```
/// let b = shading::mesh::Bounds { min: glam::Vec3::ZERO, max: glam::Vec3::new(1.0, 2.0, 3.0) };
/// let mesh = realtime::boxes::box_mesh(&b);
/// assert_eq!((mesh.vertex_count(), mesh.triangle_count()), (24, 12));
/// assert!((mesh.signed_volume() - 6.0).abs() < 1e-5); // closed, facing out
/// ```
pub fn box_mesh(bounds: &Bounds) -> Mesh {
    let mut positions = Vec::with_capacity(24);
    let mut normals = Vec::with_capacity(24);
    let mut triangles = Vec::with_capacity(12);
    for axis in 0..3 {
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        for side in [0usize, 1] {
            let n = if side == 1 {
                Vec3::AXES[axis]
            } else {
                -Vec3::AXES[axis]
            };
            let corner = |a: usize, b: usize| {
                let mut p = bounds.min;
                p[axis] = if side == 1 {
                    bounds.max[axis]
                } else {
                    bounds.min[axis]
                };
                p[u] = if a == 1 { bounds.max[u] } else { bounds.min[u] };
                p[v] = if b == 1 { bounds.max[v] } else { bounds.min[v] };
                p
            };
            let base = positions.len() as u32;
            positions.extend([corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)]);
            normals.extend([n; 4]);
            // (u, v, axis) is right-handed: the square (0,0) (1,0) (1,1) runs counter-clockwise seen from +axis.
            if side == 1 {
                triangles.extend([[base, base + 1, base + 2], [base, base + 2, base + 3]]);
            } else {
                triangles.extend([[base, base + 2, base + 1], [base, base + 3, base + 2]]);
            }
        }
    }
    Mesh {
        positions,
        normals: Some(normals),
        uvs: None,
        triangles,
    }
}

/// One solid box of a scene and its surface's colour.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolidBox {
    /// Where it is.
    pub bounds: Bounds,
    /// `k_d`, the diffuse colour (linear RGB).
    pub color: Vec3,
    /// The side of a checker square on its faces (0: plain); odd squares are darker.
    pub checker: f32,
}

/// How much darker the odd squares of a checker are.
pub const CHECKER_DARK: f32 = 0.45;

impl SolidBox {
    /// A plain box.
    pub fn plain(min: Vec3, max: Vec3, color: Vec3) -> SolidBox {
        SolidBox {
            bounds: Bounds { min, max },
            color,
            checker: 0.0,
        }
    }

    /// The diffuse colour at `point` on the face with outward `normal`: the checker, if any,
    /// in the face's two axes (the coordinate across the face is not used, so rounding of the
    /// point off the face cannot flip a square).
    pub fn albedo(&self, point: Vec3, normal: Vec3) -> Vec3 {
        if self.checker <= 0.0 {
            return self.color;
        }
        let axis = normal.abs().max_position();
        let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
        let s = 1.0 / self.checker as f64;
        if raytrace::checker::is_even_cell([point[u] as f64 * s, point[v] as f64 * s]) {
            self.color
        } else {
            self.color * CHECKER_DARK
        }
    }
}

/// What a pixel or a ray sees: a point of a surface, its outward unit normal and the object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    /// World position.
    pub position: Vec3,
    /// Outward unit normal (for an extra mesh, its interpolated vertex normal, not normalised).
    pub normal: Vec3,
    /// The object: a box's index, then the extra meshes' (`boxes.len() + k`); [`NOTHING`] for none.
    pub object: u32,
}

/// The object of a pixel that sees nothing.
pub const NOTHING: u32 = u32::MAX;

/// The G-buffer's background: nothing seen.
pub const EMPTY: SurfacePoint = SurfacePoint {
    position: Vec3::ZERO,
    normal: Vec3::ZERO,
    object: NOTHING,
};

/// Boxes under one directional light, with a background.
#[derive(Clone, Debug, PartialEq)]
pub struct BoxScene {
    /// The boxes.
    pub boxes: Vec<SolidBox>,
    /// The unit direction towards the light.
    pub to_light: Vec3,
    /// The colour where nothing is seen (linear RGB).
    pub background: Vec3,
}

/// A rendered view: the camera, its colours (linear RGB, row by row from the top) and depths.
#[derive(Clone, Debug)]
pub struct RenderedView {
    /// The camera it was rendered with (`aspect` = width / height).
    pub camera: Camera,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The colour of each pixel.
    pub color: Vec<Vec3>,
    /// The z-buffer's depth of each pixel, in `[0, 1]` from the near to the far plane (1: nothing).
    pub depth: Vec<f32>,
}

impl RenderedView {
    /// The colours as a linear image.
    pub fn image(&self) -> LinearImage {
        LinearImage::from_fn(self.width, self.height, |x, y| {
            let c = self.color[(y * self.width + x) as usize];
            image::Rgb(c.to_array())
        })
    }

    /// The colours as 8-bit sRGB.
    pub fn to_rgb8(&self) -> image::RgbImage {
        lighting::output::to_srgb8(&self.image())
    }
}

impl BoxScene {
    /// The light leaving `point` on `object` towards any viewer:
    /// `k_d·(K_A + (1 − K_A)·max(n·l, 0))` with `k_d` the box's [`SolidBox::albedo`].
    pub fn radiance(&self, point: &SurfacePoint) -> Vec3 {
        let Some(b) = self.boxes.get(point.object as usize) else {
            return self.background;
        };
        let n = point.normal;
        b.albedo(point.position, n) * (K_A + (1.0 - K_A) * n.dot(self.to_light).max(0.0))
    }

    /// The nearest box the ray `origin + t·direction` enters at `t_min < t < t_max`, exactly (slab tests).
    pub fn cast(
        &self,
        origin: Vec3,
        direction: Vec3,
        t_min: f32,
        t_max: f32,
    ) -> Option<SurfacePoint> {
        let inv = direction.recip();
        let mut nearest: Option<(f32, usize)> = None;
        let mut t_far = t_max;
        for (k, b) in self.boxes.iter().enumerate() {
            if let Some((t, _)) = ray_box(&b.bounds, origin, inv, t_min, t_far)
                && t > t_min
            {
                t_far = t;
                nearest = Some((t, k));
            }
        }
        nearest.map(|(t, k)| {
            let position = origin + t * direction;
            SurfacePoint {
                position,
                normal: face_normal(&self.boxes[k].bounds, position),
                object: k as u32,
            }
        })
    }

    /// The colour seen along a ray: [`BoxScene::radiance`] at [`BoxScene::cast`]'s hit, or the background.
    pub fn trace(&self, origin: Vec3, direction: Vec3, t_min: f32) -> Vec3 {
        self.cast(origin, direction, t_min, f32::INFINITY)
            .map_or(self.background, |s| self.radiance(&s))
    }

    /// The boxes (and `extra` meshes, whose objects are numbered after the boxes) rasterized into a G-buffer of surface points.
    ///
    /// Shading's rasterizer, perspective-correct, back faces culled (every box
    /// and extra mesh must be closed and seen from outside). Each pixel keeps the
    /// nearest surface's world position, normal and object.
    pub fn gbuffer(
        &self,
        camera: &Camera,
        width: u32,
        height: u32,
        extra: &[&Mesh],
    ) -> FrameBuffer<SurfacePoint> {
        let view_projection = camera.view_projection();
        let mut vertices: Vec<ClipVertex<(Vec3, Vec3)>> = Vec::new();
        let mut triangles: Vec<[u32; 3]> = Vec::new();
        let mut objects: Vec<u32> = Vec::new();
        let mut add = |mesh: &Mesh, object: u32| {
            let offset = vertices.len() as u32;
            let normals = mesh.normals.as_deref().unwrap_or(&[]);
            for (i, &p) in mesh.positions.iter().enumerate() {
                vertices.push(ClipVertex {
                    position: view_projection * Vec4::from((p, 1.0)),
                    varying: (p, normals.get(i).copied().unwrap_or(Vec3::ZERO)),
                });
            }
            triangles.extend(mesh.triangles.iter().map(|t| t.map(|i| i + offset)));
            objects.extend(std::iter::repeat_n(object, mesh.triangle_count()));
        };
        for (k, b) in self.boxes.iter().enumerate() {
            add(&box_mesh(&b.bounds), k as u32);
        }
        for (k, mesh) in extra.iter().enumerate() {
            add(mesh, (self.boxes.len() + k) as u32);
        }
        let mut target = FrameBuffer::new(width, height, EMPTY);
        Rasterizer {
            culling: Culling::BackFaces,
            ..Rasterizer::default()
        }
        .draw(&mut target, &vertices, &triangles, |f| {
            Some(SurfacePoint {
                position: f.varying.0,
                normal: f.varying.1,
                object: objects[f.triangle],
            })
        });
        target
    }

    /// The boxes rasterized from `camera` and shaded: colours and depths.
    pub fn render(&self, camera: &Camera, width: u32, height: u32) -> RenderedView {
        let g = self.gbuffer(camera, width, height, &[]);
        let color = g.pixels().iter().map(|s| self.radiance(s)).collect();
        RenderedView {
            camera: *camera,
            width,
            height,
            color,
            depth: g.depths().to_vec(),
        }
    }

    /// The same view by ray casting, one ray through each pixel centre: what [`BoxScene::render`] should show.
    pub fn render_by_rays(&self, camera: &Camera, width: u32, height: u32) -> LinearImage {
        let viewport = shading::camera::Viewport::new(width, height);
        LinearImage::from_fn(width, height, |x, y| {
            let d =
                camera.direction_through(viewport, shading::camera::Viewport::pixel_centre(x, y));
            image::Rgb(self.trace(camera.look_from, d, 0.0).to_array())
        })
    }
}
