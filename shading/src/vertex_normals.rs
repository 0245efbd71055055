//! Vertex normals by averaging the normals of the faces around a vertex (Fig. 5.13a).
//!
//! Gouraud and Phong shading need a normal at each vertex, but a mesh read
//! from a file often has only positions and triangles. The chapter's answer
//! (Fig. 5.13a) is to average the normals of the faces that share the
//! vertex: `N_v = Σ_f w_f·N_f / |Σ_f w_f·N_f|`. How to weight each face is
//! a choice, [`NormalWeighting`]:
//!
//! - **plain**: every face counts the same, `w_f = 1` (the chapter's form);
//!   a sliver triangle counts as much as a large one;
//! - **area**: `w_f` = the face's area. Summing the unnormalised cross
//!   products `(b − a) × (c − a)` does this for free;
//! - **angle**: `w_f` = the face's interior angle at the vertex (Thürmer and
//!   Wüthrich), so the result does not change when a face is split in two.
//!
//! Exercise 3 measures which is closest to the true normal of a sphere.

use crate::mesh::Mesh;
use glam::Vec3;

/// How the face normals around a vertex are weighted when they are averaged (Fig. 5.13a).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
// ANCHOR: normal_weighting
pub enum NormalWeighting {
    /// Every face the same, `w_f = 1`: the chapter's plain average.
    Plain,
    /// Each face by its area, `w_f = area_f`.
    Area,
    /// Each face by its interior angle at the vertex, `w_f = α_f`.
    Angle,
}
// ANCHOR_END: normal_weighting

impl NormalWeighting {
    /// All three weightings, in the order above.
    pub const ALL: [NormalWeighting; 3] = [
        NormalWeighting::Plain,
        NormalWeighting::Area,
        NormalWeighting::Angle,
    ];

    /// The weighting's name in lowercase (`plain`, `area`, `angle`), for tables and CSV.
    pub fn name(self) -> &'static str {
        match self {
            NormalWeighting::Plain => "plain",
            NormalWeighting::Area => "area",
            NormalWeighting::Angle => "angle",
        }
    }
}

/// One normal per vertex, the weighted average `N_v = Σ_f w_f·N_f / |Σ_f w_f·N_f|` of its faces' normals (Fig. 5.13a).
///
/// - `N_f`: the unit face normal `(b − a) × (c − a)/|…|` of a face `f`
///   that has the vertex as a corner; it points out of a mesh wound
///   counter-clockwise seen from outside, and so do the results;
/// - `w_f`: 1, the face's area, or its interior angle at the vertex, by
///   `weighting`.
///
/// Faces are found by index: two vertices at the same position (a seam)
/// are averaged separately. Zero-area faces have no normal and are skipped.
/// A vertex that no face of positive area touches, or whose faces' normals
/// cancel, gets the zero vector: there is no normal to give it.
///
/// ```
/// use shading::mesh::Mesh;
/// use shading::vertex_normals::{vertex_normals, NormalWeighting};
/// use glam::Vec3;
/// // Two faces folded 90° along the edge 0-1, with face normals −y and +z.
/// let mesh = Mesh::from_triangles(
///     vec![Vec3::ZERO, Vec3::X, Vec3::Z, -Vec3::Y],
///     vec![[0, 1, 2], [1, 0, 3]],
/// );
/// assert_eq!(mesh.face_normal(0), Some(-Vec3::Y));
/// let n = vertex_normals(&mesh, NormalWeighting::Plain);
/// let expected = (mesh.face_normal(0).unwrap() + mesh.face_normal(1).unwrap()).normalize();
/// assert!((n[0] - expected).length() < 1e-6);
/// assert_eq!(n[2], mesh.face_normal(0).unwrap()); // one face only
/// ```
#[doc(alias = "averaged normals")]
#[doc(alias = "smooth normals")]
// ANCHOR: vertex_normals
pub fn vertex_normals(mesh: &Mesh, weighting: NormalWeighting) -> Vec<Vec3> {
    let mut sums = vec![Vec3::ZERO; mesh.vertex_count()];
    for (t, triangle) in mesh.triangles.iter().enumerate() {
        let cross = mesh.face_cross(t);
        let Some(n_f) = cross.try_normalize() else {
            continue;
        };
        match weighting {
            NormalWeighting::Plain => {
                for &i in triangle {
                    sums[i as usize] += n_f;
                }
            }
            // |(b − a) × (c − a)| = 2·area: the factor 2 is the same for all faces.
            NormalWeighting::Area => {
                for &i in triangle {
                    sums[i as usize] += cross;
                }
            }
            NormalWeighting::Angle => {
                let p = mesh.triangle_positions(t);
                for corner in 0..3 {
                    let here = p[corner];
                    let alpha =
                        angle_between(p[(corner + 1) % 3] - here, p[(corner + 2) % 3] - here);
                    sums[triangle[corner] as usize] += alpha * n_f;
                }
            }
        }
    }
    sums.into_iter().map(Vec3::normalize_or_zero).collect()
}
// ANCHOR_END: vertex_normals

/// The angle between two vectors, `atan2(|a × b|, a·b)`: accurate also near 0 and π (unlike `acos`).
fn angle_between(a: Vec3, b: Vec3) -> f32 {
    a.cross(b).length().atan2(a.dot(b))
}

impl Mesh {
    /// This mesh with its normals replaced by [`vertex_normals`] with `weighting`.
    ///
    /// ```
    /// use shading::vertex_normals::NormalWeighting;
    /// let sphere = shading::sphere::icosphere(1);
    /// let averaged = sphere.clone().with_vertex_normals(NormalWeighting::Area);
    /// assert_ne!(averaged.normals, sphere.normals); // close, but not exact
    /// ```
    pub fn with_vertex_normals(mut self, weighting: NormalWeighting) -> Mesh {
        self.normals = Some(vertex_normals(&self, weighting));
        self
    }
}
