//! The primary-ray benchmark of `shared/bench/primary-rays.md`: its teapot, camera, rays and checksums, bit for bit.
//!
//! The acceleration structures are timed on the primary rays of one camera
//! through one mesh, defined so exactly that two programs generate
//! bit-identical rays and can check that with a hash ([`PrimaryRays::ray_hash`]):
//!
//! - the mesh: an OBJ file (coordinates parsed straight to `f32`), or the
//!   teapot tessellated at `N × N` quads per patch by the benchmark's own
//!   rule ([`benchmark_teapot`], z up, which differs from
//!   [`shading::teapot::teapot`] in evaluation order and triangle winding);
//! - the camera ([`PrimaryRays::new`]): every step in `f64`, no FMA, the 8
//!   corners of the bounding box just inside a 40° vertical field of view;
//! - one ray per pixel centre, rounded to `f32` (origin and direction).
//!
//! `examples/primary_rays.rs` traces them with every structure and prints
//! the checksums `hits` and `tsum` next to the timing; `benches/accel.rs`
//! uses the same rays.

use crate::ray::Ray;
use crate::triangle::Triangle;
use glam::{DVec3, Vec3};
use shading::mesh::Mesh;
use shading::mesh::Up;
use shading::teapot::{bernstein, teapot_patches, y_up_to_z_up};

/// `tan 20°`, half the 40° vertical field of view, as the literal primary-rays.md gives.
#[allow(clippy::excessive_precision)]
pub const TAN_HALF_FOV: f64 = 0.363_970_234_266_202_361_35;

/// The default image size, 1024 (width and height).
pub const DEFAULT_SIZE: u32 = 1024;

/// The teapot at `n × n` quads per patch exactly as primary-rays.md defines it: z up, `64n²` triangles.
///
/// - `S(u, v) = Σ_r Σ_c (B_r(u)·B_c(v))·P[r][c]`, accumulated from 0 with
///   `r` outer and `c` inner, in `f64`, then rounded to `f32`; `u = i/n`,
///   `v = j/n`; the control points as in `teapot.bpt` (z up).
/// - Patch `p`, grid point `(i, j)` is vertex `p·(n+1)² + i·(n+1) + j`.
/// - Quad `(i, j)` with `a = (i, j)`, `b = (i+1, j)`, `c = (i+1, j+1)`,
///   `d = (i, j+1)` gives the triangles `(a, b, c)` and `(a, c, d)`, in the
///   order `p, i, j`; zero-area triangles are kept.
///
/// ```
/// let teapot = raytrace::figures::primary_rays::benchmark_teapot(8);
/// assert_eq!(teapot.triangle_count(), 4096);
/// assert_eq!(teapot.positions[0], glam::Vec3::new(1.4, 0.0, 2.4)); // the rim's first control point
/// ```
pub fn benchmark_teapot(n: u32) -> Mesh {
    let patches = teapot_patches();
    let side = n + 1;
    let mut positions = Vec::with_capacity(patches.len() * (side * side) as usize);
    let mut triangles = Vec::with_capacity(patches.len() * 2 * (n * n) as usize);
    for (p, patch) in patches.iter().enumerate() {
        // Back to the file's z up: (x, y, z) → (x, −z, y) undoes the y-up turn exactly.
        let control = patch.control_points.map(|row| row.map(y_up_to_z_up));
        for i in 0..side {
            let b_u = bernstein(f64::from(i) / f64::from(n));
            for j in 0..side {
                let b_v = bernstein(f64::from(j) / f64::from(n));
                let mut acc = DVec3::ZERO;
                for r in 0..4 {
                    for c in 0..4 {
                        let w = b_u[r] * b_v[c];
                        acc = DVec3::new(
                            acc.x + w * control[r][c].x,
                            acc.y + w * control[r][c].y,
                            acc.z + w * control[r][c].z,
                        );
                    }
                }
                positions.push(acc.as_vec3());
            }
        }
        let base = p as u32 * side * side;
        let index = |i: u32, j: u32| base + i * side + j;
        for i in 0..n {
            for j in 0..n {
                let (a, b, c, d) = (
                    index(i, j),
                    index(i + 1, j),
                    index(i + 1, j + 1),
                    index(i, j + 1),
                );
                triangles.push([a, b, c]);
                triangles.push([a, c, d]);
            }
        }
    }
    Mesh::from_triangles(positions, triangles)
}

/// The mesh's triangles in order, as the structures take them.
pub fn mesh_triangles(mesh: &Mesh) -> Vec<Triangle> {
    (0..mesh.triangle_count())
        .map(|t| {
            let [a, b, c] = mesh.triangle_positions(t);
            Triangle::new(a, b, c)
        })
        .collect()
}

/// `v / |v|` per component with `|v| = sqrt(v.x·v.x + v.y·v.y + v.z·v.z)`: primary-rays.md's normalize.
fn normalize(v: DVec3) -> DVec3 {
    let l = (v.x * v.x + v.y * v.y + v.z * v.z).sqrt();
    DVec3::new(v.x / l, v.y / l, v.z / l)
}

/// `a.x·b.x + a.y·b.y + a.z·b.z`, left to right.
fn dot(a: DVec3, b: DVec3) -> f64 {
    a.x * b.x + a.y * b.y + a.z * b.z
}

/// `(a.y·b.z − a.z·b.y, a.z·b.x − a.x·b.z, a.x·b.y − a.y·b.x)`.
fn cross(a: DVec3, b: DVec3) -> DVec3 {
    DVec3::new(
        a.y * b.z - a.z * b.y,
        a.z * b.x - a.x * b.z,
        a.x * b.y - a.y * b.x,
    )
}

/// The benchmark's camera and its `width × height` primary rays (one per pixel centre).
///
/// ```
/// use raytrace::figures::primary_rays::{benchmark_teapot, mesh_triangles, PrimaryRays};
/// use shading::mesh::Up;
/// let rays = PrimaryRays::new(&mesh_triangles(&benchmark_teapot(8)), Up::Z, 1024, 1024).unwrap();
/// assert_eq!(rays.eye.x, 4.8398734873796325); // primary-rays.md's table
/// assert_eq!(format!("{:016x}", rays.ray_hash()), "0c615f59ff81ddd4");
/// ```
#[derive(Clone, Debug)]
pub struct PrimaryRays {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
    /// The eye `c + o·D`, in `f64`.
    pub eye: DVec3,
    /// The look-at point `c`, the centre of the bounding box.
    pub look_at: DVec3,
    /// Every ray's origin: the eye rounded to `f32`.
    pub origin: Vec3,
    /// The rounded unit direction of ray `j·width + i` (pixel column `i`, row `j` from the top).
    pub directions: Vec<Vec3>,
}

impl PrimaryRays {
    /// The camera framing `triangles` (mesh up axis `up`) and its rays; `None` for no triangles or an empty image.
    ///
    /// Steps 2 to 6 of primary-rays.md: `c` the centre of the `f32`
    /// bounding box; `o` towards the eye, `f = −o`, `R = normalize(f × up)`,
    /// `V = R × f`; `D = max(0, max_k (q·o + |q·R|/(T·aspect)), (q·o + |q·V|/T))`
    /// over the 8 corners `q = p_k − c`; `eye = c + o·D`; the ray through pixel
    /// `(i, j)` along `normalize((f + R·px) + V·py)` with
    /// `px = (2(i + ½)/W − 1)·T·aspect`, `py = (1 − 2(j + ½)/H)·T`.
    pub fn new(triangles: &[Triangle], up: Up, width: u32, height: u32) -> Option<PrimaryRays> {
        if triangles.is_empty() || width == 0 || height == 0 {
            return None;
        }
        let (lo, hi) = triangles
            .iter()
            .flat_map(|t| t.vertices)
            .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p), hi.max(p))
            });
        let (lo, hi) = (lo.as_dvec3(), hi.as_dvec3());
        let c = DVec3::new(
            (lo.x + hi.x) * 0.5,
            (lo.y + hi.y) * 0.5,
            (lo.z + hi.z) * 0.5,
        );
        let (up, offset) = match up {
            Up::Y => (DVec3::Y, DVec3::new(1.0, 1.0, 2.0)),
            Up::Z => (DVec3::Z, DVec3::new(1.0, -2.0, 1.0)),
        };
        let o = normalize(offset);
        let f = o * -1.0;
        let r = normalize(cross(f, up));
        let v = cross(r, f);
        let t = TAN_HALF_FOV;
        let aspect = f64::from(width) / f64::from(height);
        let mut distance = 0.0f64;
        for k in 0..8 {
            let pick = |bit: usize, axis: usize| if k & bit != 0 { hi[axis] } else { lo[axis] };
            let p = DVec3::new(pick(1, 0), pick(2, 1), pick(4, 2));
            let q = DVec3::new(p.x - c.x, p.y - c.y, p.z - c.z);
            let dq = dot(q, o);
            let xq = dot(q, r).abs();
            let yq = dot(q, v).abs();
            distance = distance.max(dq + xq / (t * aspect));
            distance = distance.max(dq + yq / t);
        }
        let eye = DVec3::new(
            c.x + o.x * distance,
            c.y + o.y * distance,
            c.z + o.z * distance,
        );
        let mut directions = Vec::with_capacity((width * height) as usize);
        for j in 0..height {
            let py = (1.0 - 2.0 * ((f64::from(j) + 0.5) / f64::from(height))) * t;
            for i in 0..width {
                let px = (2.0 * ((f64::from(i) + 0.5) / f64::from(width)) - 1.0) * t * aspect;
                let d = DVec3::new(
                    (f.x + r.x * px) + v.x * py,
                    (f.y + r.y * px) + v.y * py,
                    (f.z + r.z * px) + v.z * py,
                );
                directions.push(normalize(d).as_vec3());
            }
        }
        Some(PrimaryRays {
            width,
            height,
            eye,
            look_at: c,
            origin: eye.as_vec3(),
            directions,
        })
    }

    /// The number of rays, `width × height`.
    pub fn len(&self) -> usize {
        self.directions.len()
    }

    /// True for no rays (never, for a camera [`PrimaryRays::new`] made).
    pub fn is_empty(&self) -> bool {
        self.directions.is_empty()
    }

    /// Ray `index = j·width + i`.
    pub fn ray(&self, index: usize) -> Ray {
        Ray {
            origin: self.origin,
            direction: self.directions[index],
        }
    }

    /// FNV-1a 64 over every ray in index order: the 12 little-endian bytes of the `f32` origin, then those of the direction.
    #[doc(alias = "FNV-1a")]
    pub fn ray_hash(&self) -> u64 {
        const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
        const PRIME: u64 = 0x0000_0100_0000_01b3;
        let mut hash = OFFSET;
        let mut eat = |v: Vec3| {
            for x in v.to_array() {
                for byte in x.to_le_bytes() {
                    hash ^= u64::from(byte);
                    hash = hash.wrapping_mul(PRIME);
                }
            }
        };
        for &d in &self.directions {
            eat(self.origin);
            eat(d);
        }
        hash
    }
}

/// The checksums of one trace: `hits` (rays that hit) and `tsum` (their `f32` t summed in `f64`, in ray order).
///
/// ```
/// use raytrace::figures::primary_rays::Checksums;
/// let c = Checksums::of(&[1.5, f32::INFINITY, 2.0]);
/// assert_eq!((c.hits, c.tsum), (2, 3.5));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Checksums {
    /// The number of rays with a hit.
    pub hits: u64,
    /// The sum of the hit `t`s, in ray index order.
    pub tsum: f64,
}

impl Checksums {
    /// The checksums of the nearest-hit `t` of every ray, in ray index order (`+∞` for a miss).
    pub fn of(t: &[f32]) -> Checksums {
        let mut c = Checksums { hits: 0, tsum: 0.0 };
        for &t in t.iter().filter(|t| t.is_finite()) {
            c.hits += 1;
            c.tsum += f64::from(t);
        }
        c
    }
}
