//! Newell's teapot: 32 bicubic Bezier patches, read from `teapot.bpt` and tessellated.
//!
//! A bicubic Bezier patch is the surface
//!
//! `S(u, v) = Σ_i Σ_j B_i(u)·B_j(v)·P[i][j]`, `0 ≤ u, v ≤ 1`,
//!
//! with its 16 control points `P[i][j]` (`i, j = 0..3`) and the cubic
//! Bernstein polynomials `B_0 = (1−t)³, B_1 = 3t(1−t)², B_2 = 3t²(1−t), B_3 = t³`.
//! Its tangents are the partial derivatives `S_u = ∂S/∂u` and `S_v = ∂S/∂v`,
//! and the normal is their cross product. Newell's data set is the Utah
//! teapot as 32 such patches: rim (patches 0-3), body (4-11), handle
//! (12-15), spout (16-19), lid (20-27) and bottom (28-31).
//!
//! The file `teapot.bpt` holds the number of patches, then per patch a line
//! `3 3` (the degrees in u and v) and 16 lines `x y z`, `P[i][j]` being the
//! `(4i + j)`-th. Its coordinates are z up; [`parse_bpt`] turns them y up
//! with `(x, y, z) → (x, z, −y)`, a rotation (a quarter turn about x), so
//! the handedness and the winding are kept.
//!
//! [`tessellate`] makes each patch an `(N+1) × (N+1)` grid of vertices at
//! `u, v = 0, 1/N, ..., 1`, two triangles per grid square: `2N²` triangles per
//! patch, 16,384 for the whole teapot at N = 16, exactly as the rasterizer
//! benchmark (`shared/bench/raster.md`) builds its `teapot-bpt16` mesh.
//!
//! **Where the normal fails.** Along the lid's tip and the bottom's centre a
//! whole edge of the patch collapses to one point: there `S_v = 0`, so
//! `S_v × S_u = 0` and normalising it gives NaN. [`BezierPatch::normal`]
//! detects this and takes the normal 10⁻⁴ further into the patch instead
//! (close to the limit of the normal as the point approaches the tip),
//! which gives +y at the lid's tip and −y at the bottom's centre, to 10⁻⁴.

use crate::mesh::{Mesh, MeshError, Problem, read_text};
use glam::{DVec3, Vec2};
use std::path::Path;

/// The teapot data set as it ships with this crate (`assets/teapot.bpt`, z up).
pub const TEAPOT_BPT: &str = include_str!("../assets/teapot.bpt");

/// How far into the patch (in u and v) the normal is taken where `S_u × S_v` vanishes.
///
/// The benchmark's choice (`shared/bench/raster.md`). The normal found there
/// is tilted from the exact limit by about the offset itself, 10⁻⁴ radians
/// (0.006°): at the lid's tip `(7.5·10⁻⁵, 1, 0)` instead of `(0, 1, 0)`.
/// Much smaller offsets bring `S_v` near rounding noise.
pub const DEGENERATE_NORMAL_OFFSET: f64 = 1e-4;

/// One bicubic Bezier patch: its 16 control points `P[i][j]`, y up, in double precision.
///
/// `i` runs along u, `j` along v. Double precision because the benchmark
/// evaluates in double and rounds to `f32` once, at the end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BezierPatch {
    /// `control_points[i][j]` is `P[i][j]`, the `(4i + j)`-th point of the patch in the file.
    pub control_points: [[DVec3; 4]; 4],
}

/// The cubic Bernstein polynomials `[B_0(t), B_1(t), B_2(t), B_3(t)]`.
///
/// `B_0 = (1−t)³, B_1 = 3t(1−t)², B_2 = 3t²(1−t), B_3 = t³`; they sum to 1.
///
/// ```
/// assert_eq!(shading::teapot::bernstein(0.5), [0.125, 0.375, 0.375, 0.125]);
/// ```
pub fn bernstein(t: f64) -> [f64; 4] {
    let s = 1.0 - t;
    [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t]
}

/// The quadratic Bernstein polynomials `[(1−t)², 2t(1−t), t²]`, for the derivative.
fn bernstein2(t: f64) -> [f64; 3] {
    let s = 1.0 - t;
    [s * s, 2.0 * t * s, t * t]
}

/// The derivative of a cubic Bezier curve: `C'(t) = 3·Σ_k B²_k(t)·(Q_{k+1} − Q_k)`.
///
/// Written with differences of control points so that a collapsed edge
/// (all `Q_k` equal) gives a derivative of exactly zero, not rounding noise.
fn curve_derivative(q: [DVec3; 4], t: f64) -> DVec3 {
    let b = bernstein2(t);
    3.0 * (b[0] * (q[1] - q[0]) + b[1] * (q[2] - q[1]) + b[2] * (q[3] - q[2]))
}

/// A cubic Bezier curve `C(t) = Σ_k B_k(t)·Q_k`.
fn curve_point(q: [DVec3; 4], t: f64) -> DVec3 {
    let b = bernstein(t);
    b[0] * q[0] + b[1] * q[1] + b[2] * q[2] + b[3] * q[3]
}

impl BezierPatch {
    /// The control points of row `i` (fixed `i`, `j = 0..3`): a curve in v.
    fn row(&self, i: usize) -> [DVec3; 4] {
        self.control_points[i]
    }

    /// The control points of column `j` (fixed `j`, `i = 0..3`): a curve in u.
    fn column(&self, j: usize) -> [DVec3; 4] {
        self.control_points.map(|row| row[j])
    }

    /// The point `S(u, v) = Σ_i Σ_j B_i(u)·B_j(v)·P[i][j]` of the patch.
    ///
    /// ```
    /// use shading::teapot::teapot_patches;
    /// let rim = teapot_patches()[0];
    /// // The corner S(0, 0) is the first control point: (1.4, 0, 2.4) z-up, (1.4, 2.4, 0) y-up.
    /// assert_eq!(rim.point(0.0, 0.0), glam::DVec3::new(1.4, 2.4, 0.0));
    /// ```
    pub fn point(&self, u: f64, v: f64) -> DVec3 {
        let q = [0, 1, 2, 3].map(|i| curve_point(self.row(i), v));
        curve_point(q, u)
    }

    /// The tangent `S_u = ∂S/∂u = Σ_i Σ_j B_i'(u)·B_j(v)·P[i][j]`.
    pub fn s_u(&self, u: f64, v: f64) -> DVec3 {
        let q = [0, 1, 2, 3].map(|i| curve_point(self.row(i), v));
        curve_derivative(q, u)
    }

    /// The tangent `S_v = ∂S/∂v = Σ_i Σ_j B_i(u)·B_j'(v)·P[i][j]`.
    pub fn s_v(&self, u: f64, v: f64) -> DVec3 {
        let q = [0, 1, 2, 3].map(|j| curve_point(self.column(j), u));
        curve_derivative(q, v)
    }

    /// The unit normal `N = (S_v × S_u)/|S_v × S_u|`, with the limit at collapsed edges.
    ///
    /// For Newell's data (i along u, j along v) `S_v × S_u` points out of the
    /// teapot on all 32 patches. Where it vanishes (an edge of the patch
    /// collapsed to a point: the lid's tip, the bottom's centre), the normal
    /// is taken [`DEGENERATE_NORMAL_OFFSET`] further into the patch in u and
    /// v (`u, v` clamped to `[10⁻⁴, 1 − 10⁻⁴]`), which is the limit of the
    /// normal at that point to about 10⁻⁴, as the benchmark does it.
    ///
    /// `None` only if the patch is degenerate inside too (collapsed to a
    /// curve or a point); never for the teapot.
    ///
    /// ```
    /// use shading::teapot::teapot_patches;
    /// let lid_top = teapot_patches()[20];
    /// // At u = 0 the whole edge is the lid's tip: S_v = 0 there, yet the normal is up.
    /// assert_eq!(lid_top.s_v(0.0, 0.3), glam::DVec3::ZERO);
    /// let n = lid_top.normal(0.0, 0.3).unwrap();
    /// assert!((n - glam::DVec3::Y).length() < 1e-3);
    /// ```
    #[doc(alias = "Su x Sv")]
    // ANCHOR: patch_normal
    pub fn normal(&self, u: f64, v: f64) -> Option<DVec3> {
        self.normal_if_regular(u, v).or_else(|| {
            let inside = |t: f64| t.clamp(DEGENERATE_NORMAL_OFFSET, 1.0 - DEGENERATE_NORMAL_OFFSET);
            self.normal_if_regular(inside(u), inside(v))
        })
    }
    // ANCHOR_END: patch_normal

    /// `normalize(S_v × S_u)`, or `None` where the cross product vanishes.
    fn normal_if_regular(&self, u: f64, v: f64) -> Option<DVec3> {
        let cross = self.s_v(u, v).cross(self.s_u(u, v));
        // Relative to the patch's size squared: a cross product 1e-10 times
        // smaller than the patch's own scale is a collapsed edge, not a surface.
        let size = self.size();
        (cross.length() > 1e-10 * size * size).then(|| cross.normalize())
    }

    /// The diagonal of the control points' bounding box: the patch's scale.
    fn size(&self) -> f64 {
        let points = self.control_points.as_flattened();
        let (lo, hi) = points.iter().fold((points[0], points[0]), |(lo, hi), &p| {
            (lo.min(p), hi.max(p))
        });
        (hi - lo).length()
    }
}

/// The teapot file's z-up point `(x, y, z)` turned y up: `(x, z, −y)`, a quarter turn about x.
///
/// ```
/// use glam::DVec3;
/// use shading::teapot::{y_up_to_z_up, z_up_to_y_up};
/// assert_eq!(z_up_to_y_up(DVec3::Z), DVec3::Y); // the lid's up is +y
/// let p = DVec3::new(1.0, 2.0, 3.0);
/// assert_eq!(y_up_to_z_up(z_up_to_y_up(p)), p);
/// ```
pub fn z_up_to_y_up(p: DVec3) -> DVec3 {
    DVec3::new(p.x, p.z, -p.y)
}

/// The inverse of [`z_up_to_y_up`]: `(x, y, z) → (x, −z, y)`, back to the file's (and the benchmark's) z up.
pub fn y_up_to_z_up(p: DVec3) -> DVec3 {
    DVec3::new(p.x, -p.z, p.y)
}

/// Parses `.bpt` text (a patch count, then per patch `3 3` and 16 lines `x y z`), turning it y up.
///
/// `name` stands for the file in error messages. Blank lines are skipped.
/// Errors name the line: a count or coordinate that is not a number, a
/// degree line other than `3 3`, a NaN or infinite coordinate, a file that
/// ends before its last patch, text after it.
///
/// ```
/// use shading::teapot::parse_bpt;
/// assert_eq!(parse_bpt(shading::teapot::TEAPOT_BPT, "teapot.bpt").unwrap().len(), 32);
/// let e = parse_bpt("1\n3 3\n0 0 0\n", "short.bpt").unwrap_err();
/// assert_eq!(e.to_string(), "short.bpt:4: expected 16 control points, found 1");
/// ```
pub fn parse_bpt(text: &str, name: &str) -> Result<Vec<BezierPatch>, MeshError> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(k, line)| (k + 1, line))
        .filter(|(_, line)| !line.trim().is_empty());
    let end_line = text.lines().count() + 1;
    let err = |line, problem| MeshError::at(name, line, problem);

    let Some((count_line, count_text)) = lines.next() else {
        return Err(MeshError::whole(
            name,
            Problem::Malformed("the file is empty: expected a patch count".into()),
        ));
    };
    let count: usize = count_text.trim().parse().map_err(|_| {
        err(
            count_line,
            Problem::Malformed(format!(
                "expected the number of patches, found `{}`",
                count_text.trim()
            )),
        )
    })?;

    let mut patches = Vec::with_capacity(count.min(1024));
    for _ in 0..count {
        let Some((degree_line, degrees)) = lines.next() else {
            return Err(err(
                end_line,
                Problem::WrongCount {
                    what: "patches",
                    expected: count,
                    found: patches.len(),
                },
            ));
        };
        let words: Vec<&str> = degrees.split_whitespace().collect();
        if words != ["3", "3"] {
            return Err(err(
                degree_line,
                Problem::Malformed(format!(
                    "expected the degrees `3 3` of a bicubic patch, found `{}`",
                    degrees.trim()
                )),
            ));
        }
        let mut points = [DVec3::ZERO; 16];
        for (k, point) in points.iter_mut().enumerate() {
            let Some((number, line)) = lines.next() else {
                return Err(err(
                    end_line,
                    Problem::WrongCount {
                        what: "control points",
                        expected: 16,
                        found: k,
                    },
                ));
            };
            *point = z_up_to_y_up(parse_point(line).map_err(|p| err(number, p))?);
        }
        patches.push(BezierPatch {
            control_points: [0, 1, 2, 3].map(|i| [0, 1, 2, 3].map(|j| points[4 * i + j])),
        });
    }
    if let Some((number, line)) = lines.next() {
        return Err(err(
            number,
            Problem::Malformed(format!(
                "text after the last of the {count} patches the file announces: `{}`",
                line.trim()
            )),
        ));
    }
    Ok(patches)
}

/// Parses a control point line `x y z` (finite numbers).
fn parse_point(line: &str) -> Result<DVec3, Problem> {
    let words: Vec<&str> = line.split_whitespace().collect();
    if words.len() != 3 {
        return Err(Problem::Malformed(format!(
            "expected a control point `x y z`, found `{}`",
            line.trim()
        )));
    }
    let mut xyz = [0.0f64; 3];
    for (x, w) in xyz.iter_mut().zip(&words) {
        *x = w
            .parse()
            .map_err(|_| Problem::Malformed(format!("`{w}` in a control point is not a number")))?;
        if !x.is_finite() {
            return Err(Problem::NotFinite);
        }
        // The patches are read in f64 but tessellated into an f32 mesh: a point beyond
        // f32's range would turn into an infinite vertex there.
        if (*x as f32).is_infinite() {
            return Err(Problem::Malformed(format!(
                "`{w}` in a control point is beyond the range of a 32-bit float (±3.4e38)"
            )));
        }
    }
    Ok(DVec3::from_array(xyz))
}

/// Reads a `.bpt` file; see [`parse_bpt`].
pub fn load_bpt(path: impl AsRef<Path>) -> Result<Vec<BezierPatch>, MeshError> {
    let path = path.as_ref();
    parse_bpt(&read_text(path)?, &path.display().to_string())
}

/// The 32 patches of the teapot that ships with the crate ([`TEAPOT_BPT`]), y up.
pub fn teapot_patches() -> Vec<BezierPatch> {
    parse_bpt(TEAPOT_BPT, "assets/teapot.bpt").expect("the bundled teapot.bpt parses (tested)")
}

/// The teapot tessellated at `n × n` quads per patch: `2n²` triangles per patch, `64n²` in all.
///
/// `n = 16` gives the rasterizer benchmark's 16,384-triangle, 9,248-vertex mesh.
///
/// ```
/// let teapot = shading::teapot::teapot(4);
/// assert_eq!(teapot.triangle_count(), 32 * 2 * 4 * 4);
/// assert_eq!(teapot.vertex_count(), 32 * 5 * 5);
/// ```
pub fn teapot(n: u32) -> Mesh {
    tessellate(&teapot_patches(), n)
}

/// Tessellates each patch as an `(n+1) × (n+1)` grid at `u, v = 0, 1/n, ..., 1`, two triangles per square.
///
/// - Each patch has its own grid: vertices on a seam between two patches
///   are not shared (so the mesh has `32·(n+1)²` vertices), and the
///   zero-area triangles along collapsed edges are kept (exactly `2n²`
///   triangles per patch). Both as in `shared/bench/raster.md`.
/// - Vertex `(i, j)` of patch `k` (at `u = i/n`, `v = j/n`) has index
///   `k·(n+1)² + i·(n+1) + j`, position `S(u, v)` and normal
///   [`BezierPatch::normal`] computed in double and rounded to `f32`, and
///   `(u, v)` as its texture coordinate.
/// - The square with corners `a = (i, j)`, `b = (i+1, j)`, `c = (i+1, j+1)`,
///   `d = (i, j+1)` becomes `[a, d, c]` and `[a, c, b]`: counter-clockwise
///   seen from the side `S_v × S_u` points to, the outside.
///
/// A vertex of a patch that is degenerate inside too (no normal) gets a
/// zero normal; never for the teapot. `n = 0` gives an empty mesh.
pub fn tessellate(patches: &[BezierPatch], n: u32) -> Mesh {
    tessellate_grid(patches, n, n)
}

/// [`tessellate`] with `n_u` squares along u and `n_v` along v: an `(n_u+1) × (n_v+1)` grid per patch.
///
/// Vertex `(i, j)` of patch `k` is at `u = i/n_u`, `v = j/n_v`, with index
/// `k·(n_u+1)(n_v+1) + i·(n_v+1) + j`; the squares are cut as in
/// [`tessellate`]. (The ray tracer's scene files cut patches this way,
/// `2^u_steps × 2^v_steps`, as POV-Ray's `bicubic_patch` does.) `n_u = 0`
/// or `n_v = 0` gives an empty mesh.
///
/// ```
/// let patches = shading::teapot::teapot_patches();
/// let mesh = shading::teapot::tessellate_grid(&patches, 2, 4);
/// assert_eq!(mesh.triangle_count(), 32 * 2 * 2 * 4);
/// assert_eq!(mesh.vertex_count(), 32 * 3 * 5);
/// ```
pub fn tessellate_grid(patches: &[BezierPatch], n_u: u32, n_v: u32) -> Mesh {
    if n_u == 0 || n_v == 0 {
        return Mesh::default();
    }
    let (side_u, side_v) = (n_u + 1, n_v + 1);
    let per_patch = (side_u * side_v) as usize;
    let mut positions = Vec::with_capacity(per_patch * patches.len());
    let mut normals = Vec::with_capacity(per_patch * patches.len());
    let mut uvs = Vec::with_capacity(per_patch * patches.len());
    let mut triangles = Vec::with_capacity(2 * (n_u * n_v) as usize * patches.len());
    for (k, patch) in patches.iter().enumerate() {
        let base = (k * per_patch) as u32;
        for i in 0..side_u {
            for j in 0..side_v {
                let u = f64::from(i) / f64::from(n_u);
                let v = f64::from(j) / f64::from(n_v);
                positions.push(patch.point(u, v).as_vec3());
                normals.push(patch.normal(u, v).unwrap_or(DVec3::ZERO).as_vec3());
                uvs.push(Vec2::new(u as f32, v as f32));
            }
        }
        let index = |i: u32, j: u32| base + i * side_v + j;
        for i in 0..n_u {
            for j in 0..n_v {
                let (a, b, c, d) = (
                    index(i, j),
                    index(i + 1, j),
                    index(i + 1, j + 1),
                    index(i, j + 1),
                );
                triangles.push([a, d, c]);
                triangles.push([a, c, b]);
            }
        }
    }
    Mesh {
        positions,
        normals: Some(normals),
        uvs: Some(uvs),
        triangles,
    }
}

impl Mesh {
    /// Reads a `.bpt` file and tessellates it at `n × n` quads per patch ([`load_bpt`], [`tessellate`]).
    pub fn load_bpt(path: impl AsRef<Path>, n: u32) -> Result<Mesh, MeshError> {
        Ok(tessellate(&load_bpt(path)?, n))
    }

    /// Parses `.bpt` text and tessellates it; `name` stands for the file in error messages.
    ///
    /// ```
    /// use shading::mesh::Mesh;
    /// let e = Mesh::from_bpt_str("2\n3 3\n", "half.bpt", 4).unwrap_err();
    /// assert_eq!(e.line, Some(3));
    /// ```
    pub fn from_bpt_str(text: &str, name: &str, n: u32) -> Result<Mesh, MeshError> {
        Ok(tessellate(&parse_bpt(text, name)?, n))
    }
}
