//! The rasterizer benchmark's scene, exactly as `shared/bench/raster.md` defines it.
//!
//! A harness, not a part of section 5.2: the scan-line rasterizer
//! (`shading::raster`) is timed against other CPU rasterizers (Mesa's
//! llvmpipe, the `euc` crate) on one scene that every program renders the
//! same way. This file is that scene. It is a module of the `frame_rate`
//! example, and the criterion bench (`benches/raster.rs`) and the test
//! `tests/bench_scene.rs` include the same file (`#[path]`, inside this
//! crate), so all three time and check one scene while the library's API
//! keeps only the chapter's concepts:
//!
//! - the meshes: the z-up Bezier teapot at 16×16 quads per patch
//!   ([`benchmark_teapot`]), or an OBJ file, whose missing vertex normals
//!   are averaged over every face touching the same *position*
//!   ([`position_averaged_normals`]);
//! - the camera ([`BenchCamera`]): every step in `f64`, rounded to `f32`
//!   once at the end, the mesh framed in the central 90 % of the image;
//! - the shading ([`blinn_phong_rgba8`]): one white point light plus
//!   ambient, Blinn-Phong per fragment, RGBA8 with no sRGB;
//! - one frame ([`BenchScene::frame`]): clear to [`BACKGROUND`] and depth 1,
//!   the vertex stage, one draw call, no culling;
//! - the mesh written back as OBJ ([`write_obj`]) in the benchmark's format,
//!   so other renderers can read the same file.
//!
//! Its worked examples are the tests of `tests/bench_scene.rs`.

use glam::{DMat4, DVec3, DVec4, Mat4, Vec3};
use rayon::prelude::*;
use shading::clip::ClipVertex;
use shading::mesh::{Mesh, Up};
use shading::raster::{Fragment, FrameBuffer, Rasterizer};
use shading::teapot::{teapot, y_up_to_z_up};
use std::collections::HashMap;
use std::io::{self, Write};

/// The background colour `(0.10, 0.10, 0.12)` as RGBA8: `(26, 26, 31, 255)`.
pub const BACKGROUND: [u8; 4] = [26, 26, 31, 255];

/// The diffuse reflectance `KD` (linear RGB).
pub const KD: Vec3 = Vec3::new(0.80, 0.50, 0.25);

/// The specular reflectance `KS` (linear RGB).
pub const KS: Vec3 = Vec3::new(0.50, 0.50, 0.50);

/// The ambient term added to `n·l` before multiplying by `KD`.
pub const AMBIENT: f32 = 0.15;

/// The Blinn-Phong exponent of `(n·h)`.
pub const SHININESS: i32 = 64;

/// `tan 20°`, half the 40° vertical field of view, as the literal raster.md gives.
#[allow(clippy::excessive_precision)]
pub const TAN_HALF_FOV: f64 = 0.363_970_234_266_202_361_35;

/// The share of the image (in x and in y) the mesh's vertices must fit in.
pub const FRAME_FILL: f64 = 0.9;

/// The benchmark teapot's tessellation: 16×16 quads per patch, 16,384 triangles.
pub const TEAPOT_QUADS: u32 = 16;

/// raster.md's camera rule for each up axis: the world up vector and the
/// unit direction `o` from the look-at point towards the eye.
///
/// - y up (the bunny, the low-poly teapot): `up = (0, 1, 0)`, `o = normalize(1, 1, 2)`;
/// - z up (the Bezier teapot as in `teapot.bpt`): `up = (0, 0, 1)`, `o = normalize(1, −2, 1)`.
///
/// The z-up rule is the y-up one with the mesh turned so that +y becomes
/// +z and +z becomes −y: the same view of the same object.
pub fn up_and_eye_direction(up: Up) -> (DVec3, DVec3) {
    match up {
        Up::Y => (DVec3::Y, normalize(DVec3::new(1.0, 1.0, 2.0))),
        Up::Z => (DVec3::Z, normalize(DVec3::new(1.0, -2.0, 1.0))),
    }
}

/// raster.md's `normalize(v) = v / sqrt(v·v)`: a division, where glam multiplies by `1/|v|`
/// (which can differ in the last bit).
fn normalize(v: DVec3) -> DVec3 {
    v / v.dot(v).sqrt()
}

/// The benchmark camera of a mesh, computed in `f64` as raster.md's steps 1-8 say.
///
/// - `c`, the look-at point: the centre of the `f32` bounding box (in `f64`);
/// - `o` (towards the eye), `up` from [`up_and_eye_direction`]; `f = −o`, `R = normalize(f × up)`,
///   `V = R × f`;
/// - `D = max(0, max_p max(q·o + |q·R|/(T_f·aspect), q·o + |q·V|/T_f))`,
///   `q = p − c`, `T_f = 0.9·tan 20°`: the nearest distance at which every
///   vertex lies in the central 90 % of the image;
/// - `eye = c + o·D`; `r = |hi − lo|/2`, `near = max(D − r, 0.01·D)`, `far = D + r`;
/// - `light = eye + D·(−0.5·R + 0.5·V)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BenchCamera {
    /// The eye position `c + o·D`.
    pub eye: DVec3,
    /// The look-at point `c`, the centre of the bounding box.
    pub look_at: DVec3,
    /// The distance `D` from the look-at point to the eye.
    pub distance: f64,
    /// The near plane distance.
    pub near: f64,
    /// The far plane distance.
    pub far: f64,
    /// The image-right direction `R`.
    pub right: DVec3,
    /// The image-up direction `V`.
    pub image_up: DVec3,
    /// The point light's position, above and to the left of the camera.
    pub light: DVec3,
    /// `projection · view` in `f64`, each entry rounded to `f32` once.
    pub view_projection: Mat4,
}

impl BenchCamera {
    /// The camera for `mesh` (positions only) in a `width × height` image; `None` without vertices.
    pub fn new(mesh: &Mesh, up: Up, width: u32, height: u32) -> Option<BenchCamera> {
        let first = *mesh.positions.first()?;
        let (lo, hi) = mesh
            .positions
            .iter()
            .fold((first, first), |(lo, hi), &p| (lo.min(p), hi.max(p)));
        let (lo, hi) = (lo.as_dvec3(), hi.as_dvec3());
        let c = (lo + hi) * 0.5;
        let (up, o) = up_and_eye_direction(up);
        let f = -o;
        let r = normalize(f.cross(up));
        let v = r.cross(f);
        let aspect = f64::from(width) / f64::from(height);
        let tf = FRAME_FILL * TAN_HALF_FOV;
        let distance = mesh.positions.iter().fold(0.0f64, |d, &p| {
            let q = p.as_dvec3() - c;
            let x = q.dot(o) + q.dot(r).abs() / (tf * aspect);
            let y = q.dot(o) + q.dot(v).abs() / tf;
            d.max(x).max(y)
        });
        let eye = c + o * distance;
        let radius = 0.5 * (hi - lo).length();
        let near = (distance - radius).max(0.01 * distance);
        let far = distance + radius;
        // Rows (R, −R·eye), (V, −V·eye), (−f, f·eye), (0, 0, 0, 1); glam takes columns.
        let view = DMat4::from_cols(
            DVec4::new(r.x, v.x, -f.x, 0.0),
            DVec4::new(r.y, v.y, -f.y, 0.0),
            DVec4::new(r.z, v.z, -f.z, 0.0),
            DVec4::new(-r.dot(eye), -v.dot(eye), f.dot(eye), 1.0),
        );
        let t = TAN_HALF_FOV;
        let projection = DMat4::from_cols(
            DVec4::new(1.0 / (t * aspect), 0.0, 0.0, 0.0),
            DVec4::new(0.0, 1.0 / t, 0.0, 0.0),
            DVec4::new(0.0, 0.0, (far + near) / (near - far), -1.0),
            DVec4::new(0.0, 0.0, 2.0 * far * near / (near - far), 0.0),
        );
        Some(BenchCamera {
            eye,
            look_at: c,
            distance,
            near,
            far,
            right: r,
            image_up: v,
            light: eye + (r * -0.5 + v * 0.5) * distance,
            view_projection: (projection * view).as_mat4(),
        })
    }
}

/// Vertex normals as raster.md makes them for OBJ meshes: over *positions*, not indices.
///
/// `N_v = normalize(Σ_f (b − a) × (c − a))`, summed over every face `f`
/// that has a corner at exactly the position of vertex `v` (so duplicated
/// seam vertices get one common normal). The unnormalised cross product
/// weights each face by its area. Summed in `f64`, rounded to `f32` once.
/// A vertex whose sum is zero gets the zero vector.
#[doc(alias = "area-weighted normals")]
pub fn position_averaged_normals(mesh: &Mesh) -> Vec<Vec3> {
    // `+ 0.0` turns −0 into +0, so the two zeros are the same position.
    let key = |p: Vec3| (p + Vec3::ZERO).to_array().map(f32::to_bits);
    let mut group_of_position: HashMap<[u32; 3], usize> = HashMap::new();
    let group: Vec<usize> = mesh
        .positions
        .iter()
        .map(|&p| {
            let next = group_of_position.len();
            *group_of_position.entry(key(p)).or_insert(next)
        })
        .collect();
    let mut sums = vec![DVec3::ZERO; group_of_position.len()];
    for triangle in &mesh.triangles {
        let [a, b, c] = triangle.map(|i| mesh.positions[i as usize].as_dvec3());
        let cross = (b - a).cross(c - a);
        for &i in triangle {
            sums[group[i as usize]] += cross;
        }
    }
    group
        .iter()
        .map(|&g| sums[g].normalize_or_zero().as_vec3())
        .collect()
}

/// The benchmark's `teapot-bpt16`: [`teapot_z_up`] at [`TEAPOT_QUADS`] = 16.
///
/// 9,248 vertices, 16,384 triangles.
pub fn benchmark_teapot() -> Mesh {
    teapot_z_up(TEAPOT_QUADS)
}

/// `shading::teapot::teapot` at `n × n` quads per patch, turned back to the file's (and raster.md's) z up.
///
/// That teapot is y up; `(x, y, z) → (x, −z, y)` ([`y_up_to_z_up`]) is exact in
/// floating point, so positions and normals are those raster.md's generator
/// computes (its vertex order may differ).
pub fn teapot_z_up(n: u32) -> Mesh {
    let to_z_up = |p: Vec3| y_up_to_z_up(p.as_dvec3()).as_vec3();
    let mut mesh = teapot(n);
    mesh.positions.iter_mut().for_each(|p| *p = to_z_up(*p));
    if let Some(normals) = &mut mesh.normals {
        normals.iter_mut().for_each(|n| *n = to_z_up(*n));
    }
    mesh
}

/// raster.md's fragment shader: Blinn-Phong with one white point light and ambient, to RGBA8.
///
/// ```text
/// n = normalize(normal)      l = normalize(light − p)
/// v = normalize(eye − p)     h = normalize(l + v)
/// ndl  = max(n·l, 0)
/// spec = ndl > 0 ? max(n·h, 0)^64 : 0
/// c    = KD·(0.15 + ndl) + KS·spec
/// pixel = round(255·clamp(c, 0, 1)), alpha 255     (linear, no sRGB)
/// ```
///
/// `p` is the world position the pixel sees, `normal` the interpolated
/// vertex normal (any length), `eye` and `light` world positions. Lighting
/// is one-sided: a normal facing away is not flipped. `x^64` is evaluated as
/// six squarings (`powi`), within a few ulps of `pow`.
#[doc(alias = "Blinn-Phong")]
#[inline]
pub fn blinn_phong_rgba8(p: Vec3, normal: Vec3, eye: Vec3, light: Vec3) -> [u8; 4] {
    let n = normal.normalize();
    let l = (light - p).normalize();
    let v = (eye - p).normalize();
    let h = (l + v).normalize();
    let ndl = n.dot(l).max(0.0);
    let spec = if ndl > 0.0 {
        n.dot(h).max(0.0).powi(SHININESS)
    } else {
        0.0
    };
    let c = KD * (AMBIENT + ndl) + KS * spec;
    let c = c.clamp(Vec3::ZERO, Vec3::ONE) * 255.0;
    [round_to_u8(c.x), round_to_u8(c.y), round_to_u8(c.z), 255]
}

/// `x.round() as u8` for `x` in `[0, 255]`, without a call to `roundf`.
///
/// The x86-64 baseline (SSE2) has no rounding instruction, so `f32::round`
/// is a library call, which was 15 % of a 1920×1080 frame. The integer part
/// `t = trunc(x)` is exact, and so is the fraction `x − t`; rounding half
/// away from zero adds 1 when the fraction is at least ½. (The shortcut
/// `(x + 0.5) as u8` is wrong for 0.49999997, where `x + 0.5` rounds to 1.)
#[inline]
fn round_to_u8(x: f32) -> u8 {
    debug_assert!((0.0..=255.0).contains(&x));
    let t = x as u8;
    t + u8::from(x - f32::from(t) >= 0.5)
}

/// What a vertex carries to the fragments: its world position and its normal.
pub type BenchVarying = (Vec3, Vec3);

/// A benchmark mesh with its camera and light, ready to draw frames of one size.
#[derive(Clone, Debug)]
pub struct BenchScene {
    /// The mesh; its `normals` are always present (from the file, or [`position_averaged_normals`]).
    pub mesh: Mesh,
    /// The camera and light, in `f64`.
    pub camera: BenchCamera,
    /// The eye, rounded to `f32` for the shader.
    pub eye: Vec3,
    /// The light, rounded to `f32` for the shader.
    pub light: Vec3,
    /// The image width the camera was made for.
    pub width: u32,
    /// The image height the camera was made for.
    pub height: u32,
}

impl BenchScene {
    /// The scene of `mesh` seen by raster.md's camera in a `width × height` image.
    ///
    /// A mesh without normals gets [`position_averaged_normals`]. `None` for
    /// a mesh without vertices.
    pub fn new(mut mesh: Mesh, up: Up, width: u32, height: u32) -> Option<BenchScene> {
        let camera = BenchCamera::new(&mesh, up, width, height)?;
        if mesh.normals.is_none() {
            mesh.normals = Some(position_averaged_normals(&mesh));
        }
        Some(BenchScene {
            mesh,
            eye: camera.eye.as_vec3(),
            light: camera.light.as_vec3(),
            camera,
            width,
            height,
        })
    }

    /// The vertex stage: `MVP·(p, 1)` in `f32`, carrying `(p, n)` to the fragments.
    pub fn vertex_stage(&self, vertices: &mut Vec<ClipVertex<BenchVarying>>) {
        let m = self.camera.view_projection;
        let normals = self.mesh.normals.as_deref().unwrap_or(&[]);
        self.mesh
            .positions
            .par_iter()
            .zip(normals)
            .map(|(&p, &n)| ClipVertex {
                position: m * p.extend(1.0),
                varying: (p, n),
            })
            .collect_into_vec(vertices);
    }

    /// One benchmark frame: clear, vertex stage, one draw with [`blinn_phong_rgba8`].
    ///
    /// `image` must be `width × height` (checked with `debug_assert!`);
    /// `vertices` is scratch space kept between frames.
    pub fn frame(
        &self,
        image: &mut FrameBuffer<[u8; 4]>,
        vertices: &mut Vec<ClipVertex<BenchVarying>>,
    ) {
        let (eye, light) = (self.eye, self.light);
        // Inlined into the span loop: called through a pointer, the fragment reads back
        // its (p, n) from memory just written and is twice as slow (measured).
        self.frame_with(
            image,
            vertices,
            #[inline(always)]
            |f| {
                let (p, n) = f.varying;
                Some(blinn_phong_rgba8(p, n, eye, light))
            },
        );
    }

    /// A frame like [`BenchScene::frame`] with another fragment function (e.g. a
    /// constant colour, to measure what the shading costs).
    pub fn frame_with<F>(
        &self,
        image: &mut FrameBuffer<[u8; 4]>,
        vertices: &mut Vec<ClipVertex<BenchVarying>>,
        fragment: F,
    ) where
        F: Fn(&Fragment<BenchVarying>) -> Option<[u8; 4]> + Sync,
    {
        debug_assert_eq!((image.width(), image.height()), (self.width, self.height));
        image.clear(BACKGROUND);
        self.vertex_stage(vertices);
        Rasterizer::default().draw(image, vertices, &self.mesh.triangles, fragment);
    }
}

/// `x` as C's `printf("%.9g", x)`: 9 significant digits, trailing zeros removed.
///
/// Exponent form (`1.5e-05`, `1e+20`) when the decimal exponent is below
/// −4 or at least 9, fixed form otherwise. Nine digits are enough to read
/// any `f32` back exactly.
pub fn format_g9(x: f64) -> String {
    const PRECISION: i32 = 9;
    if x == 0.0 {
        return if x.is_sign_negative() { "-0" } else { "0" }.to_owned();
    }
    let e_form = format!("{:.*e}", (PRECISION - 1) as usize, x);
    let (mantissa, exponent) = e_form.split_once('e').expect("`{:e}` writes an exponent");
    let exponent: i32 = exponent.parse().expect("the exponent is an integer");
    let strip = |s: &str| {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s.to_owned()
        }
    };
    if !(-4..PRECISION).contains(&exponent) {
        let sign = if exponent < 0 { '-' } else { '+' };
        format!("{}e{sign}{:02}", strip(mantissa), exponent.abs())
    } else {
        strip(&format!("{:.*}", (PRECISION - 1 - exponent) as usize, x))
    }
}

/// Writes `mesh` as the benchmark's OBJ: `v x y z`, `vn x y z` (`%.9g`), `f a//a b//b c//c`.
///
/// Vertex k and normal k belong together (one index stream), and the
/// triangles keep their order. A mesh without normals is written with
/// [`position_averaged_normals`].
pub fn write_obj(mesh: &Mesh, out: &mut dyn Write) -> io::Result<()> {
    let averaged;
    let normals = match &mesh.normals {
        Some(normals) => normals,
        None => {
            averaged = position_averaged_normals(mesh);
            &averaged
        }
    };
    let g = |x: f32| format_g9(f64::from(x));
    for p in &mesh.positions {
        writeln!(out, "v {} {} {}", g(p.x), g(p.y), g(p.z))?;
    }
    for n in normals {
        writeln!(out, "vn {} {} {}", g(n.x), g(n.y), g(n.z))?;
    }
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| i + 1);
        writeln!(out, "f {a}//{a} {b}//{b} {c}//{c}")?;
    }
    Ok(())
}
