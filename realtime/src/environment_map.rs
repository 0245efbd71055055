//! Environment maps (5.6.2): the scene around a point recorded once, reflections looked up from it.
//!
//! The chapter calls the environment map the forerunner of image-based
//! rendering: a complete record of what is seen from one point in every
//! direction, kept on a cube, a sphere or a cylinder around the point. A
//! shiny object then reflects its surroundings by one look-up per pixel,
//! in the direction of the reflected ray `r = d − 2(d·n)n` (`d` from the eye
//! to the surface, `n` the unit normal), instead of tracing that ray through
//! the scene.
//!
//! - [`CubeMap`]: six 90° views rendered from the centre with the rasterizer
//!   ([`CubeMap::render`]); a direction is looked up on the face of its
//!   largest component, bilinearly.
//! - [`SphereMap`]: the image of a perfect mirror ball seen from far away
//!   along one axis, resampled here from the cube map: every direction in
//!   one disc, but the directions behind the ball squeezed into its rim.
//! - [`LocalCubeMap`]: the remedy below, the cube map looked up with
//!   parallax correction.
//! - [`TracedReflection`]: the truth, the reflected ray cast through the box
//!   scene exactly ([`BoxScene::trace`]): a per-pixel reflection-ray
//!   intersection with the same analytic scene the maps were rendered from,
//!   shaded by the same view-independent radiance.
//!
//! All four answer one question, [`Environment::radiance`]: the light
//! arriving at `point` from `direction`.
//!
//! **The method's failure.** A map records the light arriving at its
//! *centre*. Looking it up at another point of the object assumes that the
//! environment is infinitely far away, so that the light arriving from a
//! direction is the same everywhere on the object. For an environment `D`
//! away and an object of radius `ρ`, a reflected ray's true hit is off by
//! up to about `ρ/D` radians: the reflection is right for a far environment
//! and wrong (walls and pillars in the wrong place) for a near one
//! (`chart_environment_map` measures it). The remedy, when the
//! environment is a room, is to intersect the reflected ray with a box
//! standing for the room (a *proxy*) and look up the direction from the
//! map's centre to that hit ([`LocalCubeMap`], Bjorke's parallax-corrected
//! cube map): exact for the walls, still wrong for what stands inside.

use crate::boxes::{BoxScene, SolidBox, ray_box};
use glam::Vec3;
use lighting::output::LinearImage;
use shading::camera::Camera;
use shading::mesh::Bounds;

/// The light arriving at a point from a direction: what a reflection looks up.
pub trait Environment: Sync {
    /// The radiance arriving at `point` from the unit `direction` (travelling along `direction` away from the point).
    fn radiance(&self, point: Vec3, direction: Vec3) -> Vec3;
}

/// The six faces of a cube map: `(forward, vup)` of each face's camera, in the order +x, −x, +y, −y, +z, −z.
pub const FACES: [(Vec3, Vec3); 6] = [
    (Vec3::X, Vec3::Y),
    (Vec3::NEG_X, Vec3::Y),
    (Vec3::Y, Vec3::Z),
    (Vec3::NEG_Y, Vec3::NEG_Z),
    (Vec3::Z, Vec3::Y),
    (Vec3::NEG_Z, Vec3::Y),
];

/// A cube map: six square images, `size × size` each, seen from `centre` through 90° each.
#[derive(Clone, Debug, PartialEq)]
pub struct CubeMap {
    /// The point the faces were rendered from.
    pub centre: Vec3,
    /// The side of a face in texels.
    pub size: u32,
    /// The faces in the order of [`FACES`], row by row from the top, linear RGB.
    pub faces: Vec<Vec<Vec3>>,
}

/// The image axes of face `f`: forward, right and up, as the rasterizer's camera builds them.
fn face_axes(f: usize) -> (Vec3, Vec3, Vec3) {
    let (forward, vup) = FACES[f];
    let right = forward.cross(vup).normalize();
    let up = right.cross(forward);
    (forward, right, up)
}

/// The face of a direction and its continuous texel coordinates (texel centres at `i + 0.5`).
fn cube_coordinates(direction: Vec3, size: u32) -> (usize, f32, f32) {
    let a = direction.abs();
    let f = if a.x >= a.y && a.x >= a.z {
        if direction.x >= 0.0 { 0 } else { 1 }
    } else if a.y >= a.z {
        if direction.y >= 0.0 { 2 } else { 3 }
    } else if direction.z >= 0.0 {
        4
    } else {
        5
    };
    let (forward, right, up) = face_axes(f);
    let depth = direction.dot(forward);
    let (x, y) = (direction.dot(right) / depth, direction.dot(up) / depth);
    let n = size as f32;
    (f, (x + 1.0) * 0.5 * n, (1.0 - y) * 0.5 * n)
}

/// Bilinear interpolation of a `width × height` image at continuous coordinates `(u, v)` (texel centres at `i + 0.5`), clamped at the edges.
pub(crate) fn bilinear(texels: &[Vec3], width: u32, height: u32, u: f32, v: f32) -> Vec3 {
    let (x, y) = (u - 0.5, v - 0.5);
    let (x0, y0) = (x.floor(), y.floor());
    let (fx, fy) = (x - x0, y - y0);
    let at = |i: f32, j: f32| {
        let i = i.clamp(0.0, (width - 1) as f32) as u32;
        let j = j.clamp(0.0, (height - 1) as f32) as u32;
        texels[(j * width + i) as usize]
    };
    let top = at(x0, y0).lerp(at(x0 + 1.0, y0), fx);
    let bottom = at(x0, y0 + 1.0).lerp(at(x0 + 1.0, y0 + 1.0), fx);
    top.lerp(bottom, fy)
}

impl CubeMap {
    /// The camera of face `f` at `centre`: 90°, square, depth from `near` to `far`.
    pub fn face_camera(centre: Vec3, f: usize, near: f32, far: f32) -> Camera {
        let (forward, vup) = FACES[f];
        Camera {
            look_from: centre,
            look_at: centre + forward,
            vup,
            vfov: 90.0,
            aspect: 1.0,
            near,
            far,
        }
    }

    /// Renders the six faces of `scene` around `centre` with the rasterizer ([`BoxScene::render`]).
    ///
    /// `far` must reach past everything to be recorded; `near` should be
    /// closer than anything.
    pub fn render(scene: &BoxScene, centre: Vec3, size: u32, near: f32, far: f32) -> CubeMap {
        let faces = (0..6)
            .map(|f| {
                scene
                    .render(&CubeMap::face_camera(centre, f, near, far), size, size)
                    .color
            })
            .collect();
        CubeMap {
            centre,
            size,
            faces,
        }
    }

    /// The map's value in `direction`: bilinear on the face the direction points into.
    ///
    /// ```
    /// use realtime::environment_map::CubeMap;
    /// use glam::Vec3;
    /// // A map whose +x face is white and the rest black.
    /// let faces = (0..6).map(|f| vec![if f == 0 { Vec3::ONE } else { Vec3::ZERO }; 4]).collect();
    /// let map = CubeMap { centre: Vec3::ZERO, size: 2, faces };
    /// assert_eq!(map.look_up(Vec3::X), Vec3::ONE);
    /// assert_eq!(map.look_up(Vec3::NEG_Z), Vec3::ZERO);
    /// ```
    pub fn look_up(&self, direction: Vec3) -> Vec3 {
        let (f, u, v) = cube_coordinates(direction, self.size);
        bilinear(&self.faces[f], self.size, self.size, u, v)
    }

    /// The memory the texels take, in bytes (three f32 per texel).
    pub fn memory_bytes(&self) -> usize {
        6 * (self.size * self.size) as usize * std::mem::size_of::<Vec3>()
    }
}

impl Environment for CubeMap {
    /// The map's value in `direction`, wherever `point` is (the environment assumed infinitely far).
    fn radiance(&self, _point: Vec3, direction: Vec3) -> Vec3 {
        self.look_up(direction)
    }
}

/// A sphere map: the picture of a perfect mirror ball seen from far away, looking along `−axis_z`.
///
/// Texel `(s, t)` of the disc sees, in the map's axes, the ball's normal
/// `n = (x, y, √(1 − x² − y²))` with `x = 2s − 1`, `y = 2t − 1` (t up), and
/// so the direction `r = (2n_z n_x, 2n_z n_y, 2n_z² − 1)` (the view ray
/// `(0, 0, −1)` reflected). The inverse, the look-up, is
/// `(x, y) = (r_x, r_y)/√(r_x² + r_y² + (r_z + 1)²)`. The direction straight
/// away from the viewer (`r = −axis_z`) is the whole rim.
#[derive(Clone, Debug, PartialEq)]
pub struct SphereMap {
    /// The side of the square image in texels.
    pub size: u32,
    /// The map's x axis (image right), y axis (image up) and z axis (towards the viewer it was made for).
    pub axes: [Vec3; 3],
    /// The texels, row by row from the top (outside the disc: the colour of `−axis_z`).
    pub texels: Vec<Vec3>,
}

impl SphereMap {
    /// The sphere map for a viewer looking along `view` (from far away), resampled from `cube`
    /// with 2 × 2 samples per texel.
    pub fn from_cube_map(cube: &CubeMap, view: Vec3, size: u32) -> SphereMap {
        let z = -view.normalize();
        let x = Vec3::Y.cross(z).try_normalize().unwrap_or(Vec3::X);
        let y = z.cross(x);
        let behind = cube.look_up(-z);
        let mut texels = Vec::with_capacity((size * size) as usize);
        for j in 0..size {
            for i in 0..size {
                let mut sum = Vec3::ZERO;
                let mut inside = 0;
                for (di, dj) in [(0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)] {
                    let sx = 2.0 * (i as f32 + di) / size as f32 - 1.0;
                    let sy = 1.0 - 2.0 * (j as f32 + dj) / size as f32;
                    let rr = sx * sx + sy * sy;
                    if rr >= 1.0 {
                        continue;
                    }
                    let nz = (1.0 - rr).sqrt();
                    let r = Vec3::new(2.0 * nz * sx, 2.0 * nz * sy, 2.0 * nz * nz - 1.0);
                    sum += cube.look_up(r.x * x + r.y * y + r.z * z);
                    inside += 1;
                }
                texels.push(if inside == 0 {
                    behind
                } else {
                    sum / inside as f32
                });
            }
        }
        SphereMap {
            size,
            axes: [x, y, z],
            texels,
        }
    }

    /// The map's value in `direction` (bilinear).
    pub fn look_up(&self, direction: Vec3) -> Vec3 {
        let [ax, ay, az] = self.axes;
        let r = Vec3::new(direction.dot(ax), direction.dot(ay), direction.dot(az));
        let m = (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
        if m < 1e-6 {
            return self.texels[0]; // straight behind: the rim, stored outside the disc
        }
        let (x, y) = (r.x / m, r.y / m);
        let n = self.size as f32;
        bilinear(
            &self.texels,
            self.size,
            self.size,
            (x + 1.0) * 0.5 * n,
            (1.0 - y) * 0.5 * n,
        )
    }
}

impl Environment for SphereMap {
    fn radiance(&self, _point: Vec3, direction: Vec3) -> Vec3 {
        self.look_up(direction)
    }
}

/// A cube map looked up with parallax correction against a proxy box (the remedy for a near environment).
///
/// The reflected ray from `point` is intersected with the inside of
/// `proxy` (the room's walls), and the map is looked up in the direction
/// from its centre to that hit: exactly what the map recorded there, if
/// the wall is where the proxy says.
#[derive(Clone, Debug, PartialEq)]
pub struct LocalCubeMap<'a> {
    /// The map.
    pub map: &'a CubeMap,
    /// The box standing for the environment; the map's centre and every looked-up point inside it.
    pub proxy: Bounds,
}

impl Environment for LocalCubeMap<'_> {
    fn radiance(&self, point: Vec3, direction: Vec3) -> Vec3 {
        match ray_box(&self.proxy, point, direction.recip(), 0.0, f32::INFINITY) {
            Some((_, t_exit)) if t_exit.is_finite() => self
                .map
                .look_up(point + t_exit * direction - self.map.centre),
            _ => self.map.look_up(direction),
        }
    }
}

/// The truth: the reflected ray cast through the box scene, exactly ([`BoxScene::trace`]).
#[derive(Clone, Debug, PartialEq)]
pub struct TracedReflection<'a> {
    /// The scene the maps were rendered from.
    pub scene: &'a BoxScene,
}

impl Environment for TracedReflection<'_> {
    fn radiance(&self, point: Vec3, direction: Vec3) -> Vec3 {
        self.scene.trace(point, direction, 1e-4)
    }
}

/// The room of the environment-map figures: a cube of half-side `distance` round the origin,
/// each wall its own colour with a checker of `distance / 3`, and four pillars and a block,
/// all scaled with `distance` (so that, seen from the centre, the room looks the same at every
/// distance and only the parallax changes).
pub fn room(distance: f32) -> BoxScene {
    let d = distance;
    let slab = 0.1 * d;
    let checker = d / 3.0;
    let wall = |axis: usize, sign: f32, color: Vec3| {
        let mut min = Vec3::splat(-d - slab);
        let mut max = Vec3::splat(d + slab);
        if sign > 0.0 {
            min[axis] = d;
        } else {
            max[axis] = -d;
        }
        SolidBox {
            bounds: Bounds { min, max },
            color,
            checker,
        }
    };
    let mut boxes = vec![
        wall(0, 1.0, Vec3::new(0.75, 0.25, 0.2)),
        wall(0, -1.0, Vec3::new(0.25, 0.6, 0.3)),
        wall(1, 1.0, Vec3::new(0.85, 0.85, 0.8)),
        wall(1, -1.0, Vec3::new(0.55, 0.5, 0.45)),
        wall(2, 1.0, Vec3::new(0.8, 0.7, 0.25)),
        wall(2, -1.0, Vec3::new(0.25, 0.35, 0.75)),
    ];
    for (x, z) in [(-0.55, -0.55), (0.55, -0.55), (0.55, 0.55), (-0.55, 0.55)] {
        let c = Vec3::new(x * d, 0.0, z * d);
        let h = Vec3::new(0.08 * d, d, 0.08 * d);
        boxes.push(SolidBox::plain(c - h, c + h, Vec3::new(0.9, 0.9, 0.9)));
    }
    boxes.push(SolidBox::plain(
        Vec3::new(-0.3 * d, -d, -0.9 * d),
        Vec3::new(0.3 * d, -0.6 * d, -0.6 * d),
        Vec3::new(0.8, 0.3, 0.6),
    ));
    BoxScene {
        boxes,
        to_light: Vec3::new(0.4, 1.0, 0.3).normalize(),
        background: Vec3::ZERO,
    }
}

/// The shiny object: a mirror ball, drawn as a tessellated sphere whose per-pixel normal is
/// the exact one, `n = (p − centre)/|p − centre|`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MirrorBall {
    /// Its centre (where the maps are rendered from).
    pub centre: Vec3,
    /// Its radius.
    pub radius: f32,
    /// The mirror's reflectance `k_r` (the share of the reflected light it returns).
    pub k_r: f32,
}

impl Default for MirrorBall {
    /// A ball of radius 1 at the origin reflecting 90 %.
    fn default() -> Self {
        MirrorBall {
            centre: Vec3::ZERO,
            radius: 1.0,
            k_r: 0.9,
        }
    }
}

/// One view of a room with a mirror ball, rasterized once and shaded by any [`Environment`].
///
/// Every shading shares the rasterized pixels, surface points and
/// reflected directions, so two shadings differ only where their
/// environments answer differently: on the ball.
#[derive(Clone, Debug)]
pub struct MirrorView {
    /// The camera.
    pub camera: Camera,
    /// The G-buffer: the room's boxes, then the ball (object `room.boxes.len()`).
    pub gbuffer: shading::raster::FrameBuffer<crate::boxes::SurfacePoint>,
    /// The ball.
    pub ball: MirrorBall,
}

/// Subdivisions of the icosphere that stands for the ball (level 4: 5120 triangles).
pub const BALL_TESSELLATION: u32 = 4;

impl MirrorView {
    /// Rasterizes `room` and `ball` from `camera` at `width × height`.
    pub fn new(
        room: &BoxScene,
        ball: MirrorBall,
        camera: &Camera,
        width: u32,
        height: u32,
    ) -> MirrorView {
        let mesh = shading::sphere::icosphere(BALL_TESSELLATION).transform(
            glam::Mat4::from_translation(ball.centre)
                * glam::Mat4::from_scale(Vec3::splat(ball.radius)),
        );
        MirrorView {
            camera: *camera,
            gbuffer: room.gbuffer(camera, width, height, &[&mesh]),
            ball,
        }
    }

    /// Whether each pixel shows the ball (the pixels a reflection's error is measured over).
    pub fn ball_mask(&self, room: &BoxScene) -> Vec<bool> {
        let ball = room.boxes.len() as u32;
        self.gbuffer
            .pixels()
            .iter()
            .map(|s| s.object == ball)
            .collect()
    }

    /// The image: the room's own radiance, and on the ball `k_r` times what `environment`
    /// says arrives along the reflected ray `r = d − 2(d·n)n`.
    pub fn shade(&self, room: &BoxScene, environment: &dyn Environment) -> LinearImage {
        let ball = room.boxes.len() as u32;
        let eye = self.camera.look_from;
        let (w, h) = (self.gbuffer.width(), self.gbuffer.height());
        let pixels = self.gbuffer.pixels();
        let colors: Vec<Vec3> = {
            use rayon::prelude::*;
            pixels
                .par_iter()
                .map(|s| {
                    if s.object != ball {
                        return room.radiance(s);
                    }
                    let n = (s.position - self.ball.centre).normalize();
                    let d = (s.position - eye).normalize();
                    let r = d - 2.0 * d.dot(n) * n;
                    // Start the reflected ray on the true sphere, not on the facet below it.
                    let p = self.ball.centre + n * self.ball.radius;
                    self.ball.k_r * environment.radiance(p, r)
                })
                .collect()
        };
        LinearImage::from_fn(w, h, |x, y| {
            image::Rgb(colors[(y * w + x) as usize].to_array())
        })
    }
}

/// Which environment a [`compare`] looks reflections up in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapKind {
    /// The cube map, as if the environment were infinitely far.
    Cube,
    /// The sphere map made for the viewer's direction.
    Sphere,
    /// The cube map with parallax correction against the room's walls ([`LocalCubeMap`]).
    LocalCube,
}

/// The camera of the environment-map figures: 2.4 from the ball's centre, a little above it,
/// 55° (inside the room for every distance of at least 2.5).
pub fn mirror_camera(distance: f32, aspect: f32) -> Camera {
    Camera {
        look_from: Vec3::new(0.0, 0.4, 2.4),
        look_at: Vec3::ZERO,
        vup: Vec3::Y,
        vfov: 55.0,
        aspect,
        near: 0.05,
        far: 5.0 * distance,
    }
}

/// The smallest room [`compare`] accepts: the camera must be inside it.
pub const NEAREST_ROOM: f32 = 2.5;

/// A reflection by an environment map beside the traced one, for one room distance.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// The view with the ball's reflection looked up in the map (8-bit sRGB).
    pub map_image: image::RgbImage,
    /// The same view with the reflection traced (8-bit sRGB).
    pub traced_image: image::RgbImage,
    /// PSNR (dB) of the map's image against the traced one over the ball's pixels.
    pub psnr: f64,
    /// Seconds to render the cube map (and resample the sphere map, if used).
    pub seconds_build: f64,
    /// Seconds to shade the view with the map.
    pub seconds_map: f64,
    /// Seconds to shade the view with traced reflections.
    pub seconds_traced: f64,
    /// The ball's pixels.
    pub ball_pixels: usize,
}

/// The ball of radius 1 in the [`room`] of half-side `distance`, seen by [`mirror_camera`] at
/// `width × height`, its reflection looked up in a map of `kind` (cube faces `size` texels,
/// the sphere map twice that) and traced.
pub fn compare(distance: f32, kind: MapKind, size: u32, width: u32, height: u32) -> Comparison {
    use std::time::Instant;
    let scene = room(distance);
    let ball = MirrorBall::default();
    let camera = mirror_camera(distance, width as f32 / height as f32);
    let start = Instant::now();
    // Nothing of the room is nearer the centre than 0.6·distance (the pillars, the block), and
    // its far corners are within 1.9·distance: a tight depth range keeps the z-buffer exact.
    let cube = CubeMap::render(&scene, ball.centre, size, 0.25 * distance, 4.0 * distance);
    let sphere = (kind == MapKind::Sphere)
        .then(|| SphereMap::from_cube_map(&cube, camera.look_at - camera.look_from, 2 * size));
    let seconds_build = start.elapsed().as_secs_f64();
    let view = MirrorView::new(&scene, ball, &camera, width, height);
    let local = LocalCubeMap {
        map: &cube,
        proxy: Bounds {
            min: Vec3::splat(-distance),
            max: Vec3::splat(distance),
        },
    };
    let environment: &dyn Environment = match (&sphere, kind) {
        (Some(s), _) => s,
        (None, MapKind::LocalCube) => &local,
        (None, _) => &cube,
    };
    let start = Instant::now();
    let mapped = view.shade(&scene, environment);
    let seconds_map = start.elapsed().as_secs_f64();
    let start = Instant::now();
    let traced = view.shade(&scene, &TracedReflection { scene: &scene });
    let seconds_traced = start.elapsed().as_secs_f64();
    let mask = view.ball_mask(&scene);
    let (map_image, traced_image) = (
        lighting::output::to_srgb8(&mapped),
        lighting::output::to_srgb8(&traced),
    );
    Comparison {
        psnr: crate::image_error::psnr(&map_image, &traced_image, Some(&mask)),
        map_image,
        traced_image,
        seconds_build,
        seconds_map,
        seconds_traced,
        ball_pixels: mask.iter().filter(|&&m| m).count(),
    }
}
