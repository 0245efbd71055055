//! The indexed triangle mesh: what every later section draws, traces or subdivides.
//!
//! A polygon mesh (section 5.2) is a list of vertex *positions* and a list of
//! *triangles*, each naming three vertices by index, so a vertex shared by
//! six triangles is stored once. Each vertex may also carry a *normal* (the
//! surface's normal there, for Gouraud and Phong shading) and texture
//! coordinates `(u, v)` (section 5.4). Attributes are per vertex, one index
//! stream for all of them (what a GPU index buffer holds): a vertex where the
//! normal or `(u, v)` jumps (a crease, a texture seam) is stored twice.
//!
//! Conventions: right-handed world, y up. A triangle `[a, b, c]` is a *front
//! face* when `a, b, c` run counter-clockwise seen from outside, so its face
//! normal `(b − a) × (c − a)` points out of the surface.
//!
//! Reading a mesh from a file can fail; [`MeshError`] says which file, which
//! line and what is wrong (the loaders are in [`crate::obj`] and
//! [`crate::teapot`]).

use glam::{Mat3, Mat4, Vec2, Vec3};
use std::fmt;

/// An indexed triangle mesh: positions, optional per-vertex normals and `(u, v)`, and triangles.
///
/// `normals` and `uvs`, when present, have one entry per position. Every
/// index in `triangles` is less than `positions.len()`; the loaders and
/// generators of this crate guarantee both, and the helpers below index
/// with them (a mesh built by hand that breaks them makes them panic).
///
/// ```
/// use shading::mesh::Mesh;
/// use glam::Vec3;
/// // One triangle in the z = 0 plane, counter-clockwise seen from +z.
/// let mesh = Mesh::from_triangles(vec![Vec3::ZERO, Vec3::X, Vec3::Y], vec![[0, 1, 2]]);
/// assert_eq!(mesh.face_normal(0), Some(Vec3::Z));
/// assert_eq!(mesh.triangle_area(0), 0.5);
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// The vertex positions, in world (or model) coordinates.
    pub positions: Vec<Vec3>,
    /// One unit normal per vertex, pointing out of the surface, if the mesh has them.
    pub normals: Option<Vec<Vec3>>,
    /// One texture coordinate `(u, v)` per vertex, if the mesh has them.
    pub uvs: Option<Vec<Vec2>>,
    /// The triangles, three vertex indices each, counter-clockwise seen from outside.
    pub triangles: Vec<[u32; 3]>,
}

/// Which world axis is up in a mesh file.
///
/// The workspace is y up (the bunny and the low-poly teapot OBJ are too);
/// Newell's `teapot.bpt` and the benchmarks built on it (`shared/bench/raster.md`,
/// `primary-rays.md`) are z up, and those benchmarks place their camera by
/// this axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Up {
    /// y up: the workspace's convention, the bunny, the low-poly teapot.
    Y,
    /// z up: the Bezier teapot as in `teapot.bpt`.
    Z,
}

/// The axis-aligned bounding box of a mesh: the componentwise minimum and maximum of its positions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// The smallest x, y and z of any vertex.
    pub min: Vec3,
    /// The largest x, y and z of any vertex.
    pub max: Vec3,
}

impl Bounds {
    /// The centre of the box, `(min + max)/2`.
    ///
    /// ```
    /// use shading::mesh::Bounds;
    /// use glam::Vec3;
    /// let b = Bounds { min: Vec3::ZERO, max: Vec3::new(2.0, 4.0, 6.0) };
    /// assert_eq!(b.centre(), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    pub fn centre(&self) -> Vec3 {
        (self.min + self.max) * 0.5
    }

    /// The length of the box's diagonal, `|max − min|`.
    ///
    /// ```
    /// use shading::mesh::Bounds;
    /// use glam::Vec3;
    /// let b = Bounds { min: Vec3::ZERO, max: Vec3::new(3.0, 4.0, 0.0) };
    /// assert_eq!(b.diagonal(), 5.0);
    /// ```
    pub fn diagonal(&self) -> f32 {
        (self.max - self.min).length()
    }
}

impl Mesh {
    /// The closed box from `min` to `max`: 8 shared corners, 12 triangles facing out.
    ///
    /// ```
    /// use shading::mesh::Mesh;
    /// use glam::Vec3;
    /// let b = Mesh::axis_box(Vec3::ZERO, Vec3::ONE);
    /// assert_eq!((b.vertex_count(), b.triangle_count()), (8, 12));
    /// assert!((b.signed_volume() - 1.0).abs() < 1e-6);
    /// ```
    pub fn axis_box(min: Vec3, max: Vec3) -> Mesh {
        let corners = (0..8)
            .map(|k| {
                Vec3::select(
                    glam::BVec3::new(k & 1 != 0, k & 2 != 0, k & 4 != 0),
                    max,
                    min,
                )
            })
            .collect();
        // Corner k has bit 0 for x, bit 1 for y, bit 2 for z; each face counter-clockwise from outside.
        let faces = [
            [0, 4, 6, 2],
            [1, 3, 7, 5],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 2, 3, 1],
            [4, 5, 7, 6],
        ];
        let triangles = faces
            .iter()
            .flat_map(|&[a, b, c, d]| [[a, b, c], [a, c, d]])
            .collect();
        Mesh::from_triangles(corners, triangles)
    }

    /// A mesh of positions and triangles only, with no normals and no `(u, v)`.
    pub fn from_triangles(positions: Vec<Vec3>, triangles: Vec<[u32; 3]>) -> Mesh {
        Mesh {
            positions,
            normals: None,
            uvs: None,
            triangles,
        }
    }

    /// The number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len()
    }

    /// The number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    /// The three corner positions `[a, b, c]` of triangle `t`, in winding order.
    pub fn triangle_positions(&self, t: usize) -> [Vec3; 3] {
        self.triangles[t].map(|i| self.positions[i as usize])
    }

    /// The *unnormalised* face normal `(b − a) × (c − a)` of triangle `t`: its length is twice the area.
    ///
    /// It points out of the surface when the triangle is wound
    /// counter-clockwise seen from outside. It is the building block of
    /// [`face_normal`](Self::face_normal), [`triangle_area`](Self::triangle_area)
    /// and the area-weighted vertex normals.
    ///
    /// ```
    /// use shading::mesh::Mesh;
    /// use glam::Vec3;
    /// let mesh = Mesh::from_triangles(vec![Vec3::ZERO, 2.0 * Vec3::X, 2.0 * Vec3::Y], vec![[0, 1, 2]]);
    /// assert_eq!(mesh.face_cross(0), Vec3::new(0.0, 0.0, 4.0)); // 2 × area 2
    /// ```
    pub fn face_cross(&self, t: usize) -> Vec3 {
        let [a, b, c] = self.triangle_positions(t);
        (b - a).cross(c - a)
    }

    /// The unit face normal `N = (b − a) × (c − a) / |(b − a) × (c − a)|` of triangle `t`.
    ///
    /// `None` for a degenerate (zero-area) triangle, which has no normal; the
    /// teapot's collapsed patch edges make such triangles.
    ///
    /// ```
    /// use shading::mesh::Mesh;
    /// use glam::Vec3;
    /// let mesh = Mesh::from_triangles(vec![Vec3::ZERO, Vec3::X, Vec3::Y, 2.0 * Vec3::X],
    ///                                 vec![[0, 1, 2], [0, 1, 3]]);
    /// assert_eq!(mesh.face_normal(0), Some(Vec3::Z));
    /// assert_eq!(mesh.face_normal(1), None); // three points on a line
    /// ```
    #[doc(alias = "facet normal")]
    pub fn face_normal(&self, t: usize) -> Option<Vec3> {
        self.face_cross(t).try_normalize()
    }

    /// The area `|(b − a) × (c − a)| / 2` of triangle `t`.
    pub fn triangle_area(&self, t: usize) -> f32 {
        0.5 * self.face_cross(t).length()
    }

    /// The total surface area, the sum of the triangles' areas.
    ///
    /// ```
    /// let sphere = shading::sphere::icosphere(4);
    /// // The inscribed polyhedron's area approaches the sphere's 4π from below.
    /// let area = sphere.surface_area();
    /// assert!(area < 4.0 * std::f32::consts::PI && area > 0.99 * 4.0 * std::f32::consts::PI);
    /// ```
    pub fn surface_area(&self) -> f32 {
        (0..self.triangle_count())
            .map(|t| self.triangle_area(t))
            .sum()
    }

    /// The signed volume `V = Σ a·(b × c) / 6` enclosed by the triangles (divergence theorem).
    ///
    /// For a closed mesh wound counter-clockwise seen from outside it is the
    /// enclosed volume, positive; a mesh wound the other way gives a negative
    /// volume. That makes it a test of consistent, outward winding, also for
    /// meshes that are nearly closed (the teapot).
    ///
    /// ```
    /// let sphere = shading::sphere::icosphere(3);
    /// let v = sphere.signed_volume();
    /// assert!(v > 0.98 * 4.0 / 3.0 * std::f32::consts::PI && v < 4.0 / 3.0 * std::f32::consts::PI);
    /// ```
    pub fn signed_volume(&self) -> f32 {
        (0..self.triangle_count())
            .map(|t| {
                let [a, b, c] = self.triangle_positions(t);
                f64::from(a.dot(b.cross(c)))
            })
            .sum::<f64>() as f32
            / 6.0
    }

    /// The axis-aligned bounding box of the positions, or `None` for a mesh with no vertices.
    ///
    /// ```
    /// use shading::mesh::{Bounds, Mesh};
    /// use glam::Vec3;
    /// let mesh = Mesh::from_triangles(vec![Vec3::X, -Vec3::Y, Vec3::Z], vec![[0, 1, 2]]);
    /// assert_eq!(mesh.bounds(), Some(Bounds { min: Vec3::new(0.0, -1.0, 0.0), max: Vec3::new(1.0, 0.0, 1.0) }));
    /// assert_eq!(Mesh::default().bounds(), None);
    /// ```
    #[doc(alias = "bounding box")]
    #[doc(alias = "AABB")]
    pub fn bounds(&self) -> Option<Bounds> {
        let first = *self.positions.first()?;
        Some(self.positions.iter().fold(
            Bounds {
                min: first,
                max: first,
            },
            |b, &p| Bounds {
                min: b.min.min(p),
                max: b.max.max(p),
            },
        ))
    }

    /// The mesh moved by the affine transform `matrix` (a model matrix).
    ///
    /// - positions are *points*: `p' = M·(p, 1)` (glam's `transform_point3`);
    /// - normals are not: a normal must stay perpendicular to the surface,
    ///   which takes the *inverse transpose* of M's linear part,
    ///   `n' = normalize((M₃⁻¹)ᵀ·n)`. With a non-uniform scale, transforming
    ///   a normal like a direction tilts it off the surface;
    /// - a transform that mirrors the mesh (`det M₃ < 0`) would turn every
    ///   counter-clockwise triangle clockwise, so the triangles' winding is
    ///   reversed to keep front faces counter-clockwise.
    ///
    /// `(u, v)` are unchanged. The linear part must be invertible
    /// (`det M₃ ≠ 0`), checked with `debug_assert!`.
    ///
    /// ```
    /// use shading::mesh::Mesh;
    /// use glam::{Mat4, Vec3};
    /// let mut mesh = Mesh::from_triangles(vec![Vec3::ZERO, Vec3::X, Vec3::Y], vec![[0, 1, 2]]);
    /// mesh.normals = Some(vec![Vec3::Z; 3]);
    /// // Squash z and stretch x: the normal stays +z, perpendicular to the plane.
    /// let moved = mesh.transform(Mat4::from_scale(Vec3::new(3.0, 1.0, 0.5)));
    /// assert_eq!(moved.positions[1], Vec3::new(3.0, 0.0, 0.0));
    /// assert_eq!(moved.normals.unwrap()[0], Vec3::Z);
    /// // A mirror keeps the face normal pointing out: the winding is reversed.
    /// let mirrored = mesh.transform(Mat4::from_scale(Vec3::new(-1.0, 1.0, 1.0)));
    /// assert_eq!(mirrored.face_normal(0), Some(Vec3::Z));
    /// ```
    pub fn transform(&self, matrix: Mat4) -> Mesh {
        let linear = Mat3::from_mat4(matrix);
        let det = linear.determinant();
        debug_assert!(det != 0.0, "the transform must be invertible");
        let normal_matrix = linear.inverse().transpose();
        let triangles = if det < 0.0 {
            self.triangles.iter().map(|&[a, b, c]| [a, c, b]).collect()
        } else {
            self.triangles.clone()
        };
        Mesh {
            positions: self
                .positions
                .iter()
                .map(|&p| matrix.transform_point3(p))
                .collect(),
            normals: self.normals.as_ref().map(|normals| {
                normals
                    .iter()
                    .map(|&n| (normal_matrix * n).normalize_or_zero())
                    .collect()
            }),
            uvs: self.uvs.clone(),
            triangles,
        }
    }

    /// Appends `other`'s vertices and triangles to this mesh (its indices shifted past ours).
    ///
    /// A normal or `(u, v)` list survives only if both meshes have one (an
    /// empty mesh takes `other`'s as they are).
    pub fn append(&mut self, other: &Mesh) {
        if self.positions.is_empty() && self.triangles.is_empty() {
            *self = other.clone();
            return;
        }
        let offset = self.positions.len() as u32;
        self.normals = concat(self.normals.take(), other.normals.as_deref());
        self.uvs = concat(self.uvs.take(), other.uvs.as_deref());
        self.positions.extend_from_slice(&other.positions);
        self.triangles
            .extend(other.triangles.iter().map(|t| t.map(|i| i + offset)));
    }

    /// The mesh with coincident vertices merged and degenerate and repeated triangles dropped.
    ///
    /// A mesh read from a file often stores one point several times (the
    /// low-poly teapot repeats the vertices along its seams), which leaves
    /// the surface cut open there: the triangles on either side of a seam
    /// share no edge. Mesh operations that follow edges (simplification,
    /// strips, the vertex cache) need the surface in one piece, so:
    ///
    /// - two vertices closer than `tolerance` (a distance in the mesh's units,
    ///   e.g. 1e-6 × [`Bounds::diagonal`]) become one: each vertex, in order,
    ///   joins the first kept vertex within `tolerance` of it, or is kept. The
    ///   kept vertices stay in their order and keep their positions;
    /// - a triangle that then names one vertex twice (zero area by its
    ///   indices) is dropped, and so is a triangle with the same three
    ///   vertices as an earlier one, in either winding (the first is kept);
    /// - the other triangles keep their order and their winding.
    ///
    /// Normals and `(u, v)` are not kept: welding merges vertices whose
    /// attributes differ (that is why they were stored twice).
    ///
    /// ```
    /// use shading::mesh::Mesh;
    /// use glam::Vec3;
    /// // A square stored as two triangles that do not share their diagonal's vertices.
    /// let split = Mesh::from_triangles(
    ///     vec![Vec3::ZERO, Vec3::X, Vec3::ONE.with_z(0.0), Vec3::ZERO, Vec3::ONE.with_z(0.0), Vec3::Y],
    ///     vec![[0, 1, 2], [3, 4, 5], [5, 4, 3], [0, 0, 1]],
    /// );
    /// let welded = split.welded(1e-6);
    /// assert_eq!(welded.vertex_count(), 4);
    /// assert_eq!(welded.triangles, vec![[0, 1, 2], [0, 2, 3]]); // the repeat and the degenerate one are gone
    /// ```
    pub fn welded(&self, tolerance: f32) -> Mesh {
        // Kept vertices are found through a hash grid of cells `tolerance` wide: a vertex
        // within `tolerance` of another is in the same or a neighbouring cell.
        let cell_size = if tolerance > 0.0 { tolerance } else { 1.0 };
        let cell = |p: Vec3| (p / cell_size).floor().as_ivec3();
        let mut grid: std::collections::HashMap<glam::IVec3, Vec<u32>> =
            std::collections::HashMap::new();
        let mut positions: Vec<Vec3> = Vec::new();
        let mut new_index = Vec::with_capacity(self.positions.len());
        for &p in &self.positions {
            let home = cell(p);
            let mut found = None;
            'search: for dz in -1..=1 {
                for dy in -1..=1 {
                    for dx in -1..=1 {
                        let key = home + glam::IVec3::new(dx, dy, dz);
                        for &k in grid.get(&key).map_or(&[][..], |v| v.as_slice()) {
                            let q = positions[k as usize];
                            if q == p || q.distance(p) < tolerance {
                                found = Some(k);
                                break 'search;
                            }
                        }
                    }
                }
            }
            let k = found.unwrap_or_else(|| {
                let k = positions.len() as u32;
                positions.push(p);
                grid.entry(home).or_default().push(k);
                k
            });
            new_index.push(k);
        }
        let mut seen = std::collections::HashSet::new();
        let triangles = self
            .triangles
            .iter()
            .map(|t| t.map(|i| new_index[i as usize]))
            .filter(|&[a, b, c]| {
                let mut key = [a, b, c];
                key.sort_unstable();
                a != b && b != c && c != a && seen.insert(key)
            })
            .collect();
        Mesh::from_triangles(positions, triangles)
    }
}

/// Concatenates two per-vertex attribute lists; `None` if either mesh lacks the attribute.
fn concat<T: Clone>(ours: Option<Vec<T>>, theirs: Option<&[T]>) -> Option<Vec<T>> {
    let mut ours = ours?;
    ours.extend_from_slice(theirs?);
    Some(ours)
}

/// An error reading a mesh from a file: which file, which line, and what is wrong.
///
/// Displayed as `file:line: problem` (or `file: problem` when no line is to
/// blame, e.g. a file that cannot be opened), the form editors and
/// compilers use, so a click jumps to the line.
///
/// ```
/// use shading::mesh::{MeshError, Problem};
/// let e = MeshError { file: "cube.obj".into(), line: Some(7), problem: Problem::NotFinite };
/// assert_eq!(e.to_string(), "cube.obj:7: a coordinate is not a finite number (NaN or infinite)");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MeshError {
    /// The file's path, or the name given to a loader that reads from a string.
    pub file: String,
    /// The 1-based line number that is wrong, if a line is to blame.
    pub line: Option<usize>,
    /// What is wrong.
    pub problem: Problem,
}

/// What is wrong with a mesh file (the `problem` of a [`MeshError`]).
#[derive(Clone, Debug, PartialEq)]
pub enum Problem {
    /// The file could not be read (missing, unreadable); the operating system's message.
    Unreadable(String),
    /// A line does not have the expected form; says what was expected.
    Malformed(String),
    /// A coordinate is NaN or infinite.
    NotFinite,
    /// A face refers to an element (vertex, normal, texture coordinate) that does not exist.
    IndexOutOfRange {
        /// What kind of element: "vertex", "normal" or "texture coordinate".
        element: &'static str,
        /// The index as written in the file (OBJ indices start at 1; negative ones count back).
        index: i64,
        /// How many such elements the file had defined at that line.
        count: usize,
    },
    /// A count in the file disagrees with what follows it.
    WrongCount {
        /// What was counted, e.g. "patches".
        what: &'static str,
        /// The count the file announces (or the format requires).
        expected: usize,
        /// The count actually found.
        found: usize,
    },
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Problem::Unreadable(why) => write!(f, "cannot read the file: {why}"),
            Problem::Malformed(what) => write!(f, "{what}"),
            Problem::NotFinite => {
                write!(f, "a coordinate is not a finite number (NaN or infinite)")
            }
            Problem::IndexOutOfRange {
                element,
                index,
                count,
            } => write!(
                f,
                "{element} index {index} is out of range (OBJ counts from 1; {count} defined before this line)"
            ),
            Problem::WrongCount {
                what,
                expected,
                found,
            } => write!(f, "expected {expected} {what}, found {found}"),
        }
    }
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{}: {}", self.file, line, self.problem),
            None => write!(f, "{}: {}", self.file, self.problem),
        }
    }
}

impl std::error::Error for MeshError {}

impl MeshError {
    /// An error at a 1-based line of `file`.
    pub(crate) fn at(file: &str, line: usize, problem: Problem) -> MeshError {
        MeshError {
            file: file.to_owned(),
            line: Some(line),
            problem,
        }
    }

    /// An error about `file` as a whole.
    pub(crate) fn whole(file: &str, problem: Problem) -> MeshError {
        MeshError {
            file: file.to_owned(),
            line: None,
            problem,
        }
    }
}

/// Reads a text file, turning an I/O error into a [`MeshError`] that names the file.
pub(crate) fn read_text(path: &std::path::Path) -> Result<String, MeshError> {
    std::fs::read_to_string(path).map_err(|e| {
        MeshError::whole(
            &path.display().to_string(),
            Problem::Unreadable(e.to_string()),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_square() -> Mesh {
        Mesh::from_triangles(
            vec![Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y],
            vec![[0, 1, 2], [0, 2, 3]],
        )
    }

    #[test]
    fn a_counter_clockwise_triangle_faces_the_viewer() {
        let mesh = unit_square();
        assert_eq!(mesh.face_normal(0), Some(Vec3::Z));
        assert_eq!(mesh.face_normal(1), Some(Vec3::Z));
        assert_eq!(mesh.surface_area(), 1.0);
    }

    #[test]
    fn a_rotation_moves_normals_with_the_surface() {
        let mut mesh = unit_square();
        mesh.normals = Some(vec![Vec3::Z; 4]);
        let m = Mat4::from_rotation_x(std::f32::consts::FRAC_PI_2);
        let moved = mesh.transform(m);
        for (t, n) in moved.normals.as_ref().unwrap().iter().enumerate() {
            assert!((*n - -Vec3::Y).length() < 1e-6, "vertex {t}: {n}");
        }
        assert!((moved.face_normal(0).unwrap() - -Vec3::Y).length() < 1e-6);
    }

    #[test]
    fn welding_joins_the_two_copies_of_a_seam_vertex_and_keeps_the_winding() {
        // Two triangles that meet along an edge stored twice, 1e-7 apart.
        let e = 1e-7;
        let mesh = Mesh::from_triangles(
            vec![
                Vec3::ZERO,
                Vec3::X,
                Vec3::Y,
                Vec3::new(e, 0.0, 0.0),
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(0.0, 1.0 + e, 0.0),
            ],
            vec![[0, 1, 2], [3, 4, 5]],
        );
        let welded = mesh.welded(1e-6);
        assert_eq!(welded.vertex_count(), 4);
        assert_eq!(welded.triangles, vec![[0, 1, 2], [0, 3, 2]]);
        assert_eq!(welded.face_normal(1), mesh.face_normal(1));
        // With no tolerance only exact copies join.
        assert_eq!(mesh.welded(0.0).vertex_count(), 6);
    }

    #[test]
    fn appending_shifts_the_indices_of_the_second_mesh() {
        let mut a = unit_square();
        a.append(&unit_square());
        assert_eq!(a.vertex_count(), 8);
        assert_eq!(a.triangles[2], [4, 5, 6]);
        assert_eq!(a.normals, None);
        let mut empty = Mesh::default();
        let mut with_normals = unit_square();
        with_normals.normals = Some(vec![Vec3::Z; 4]);
        empty.append(&with_normals);
        assert_eq!(empty, with_normals);
    }
}
