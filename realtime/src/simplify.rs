//! Mesh simplification: the family of algorithms that make the levels of detail (5.6.2, Figs. 5.40, 5.41).
//!
//! The chapter describes simplification as removing, by simple operations
//! (vertex, edge or triangle removal, edge collapse, merging vertices), the
//! parts of a mesh that matter least to its look, judged by an error measure
//! (point-to-plane distance, angles between faces, curvature). Two members
//! of that family are here, behind one trait, [`Simplifier`]:
//!
//! - [`crate::collapse::QuadricCollapse`], edge collapse ordered by
//!   Garland and Heckbert's quadric error: slow (a heap of candidate
//!   collapses, each checked) and accurate, with two placements of the
//!   merged vertex ([`Placement`]);
//! - [`crate::cluster::VertexClustering`], vertex clustering on a grid
//!   (Rossignac and Borrel): one pass, fast and crude, and it does not keep
//!   the topology (thin parts close up or vanish).
//!
//! Both aim at a triangle count; how far each ends from it, and at what
//! error (measured by [`crate::metric`]), is what `chart_lod_error` shows.

use shading::mesh::Mesh;

/// Where a collapsed edge's merged vertex goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Placement {
    /// At one of the edge's two ends, whichever has the smaller quadric
    /// error: the simplified mesh keeps a subset of the original positions
    /// (meshoptimizer's `simplify`).
    Endpoints,
    /// At the point that minimises the quadric error, `A p = −b`
    /// ([`crate::quadric::Quadric::minimiser`]); where that is singular or far
    /// off the edge, the best of the ends and the midpoint (the fallback).
    Optimal,
}

/// What a simplifier did besides the mesh: its bookkeeping, for tests and tables.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SimplifyStats {
    /// Collapses (or, for clustering, vertices merged away) done.
    pub collapses: usize,
    /// Candidate collapses refused because a face would flip (turn by 90° or more) or become degenerate.
    pub rejected_flip: usize,
    /// Candidate collapses refused because they break the link condition (would pinch the surface).
    pub rejected_link: usize,
    /// Collapses done that turned some face by more than 90°: the folds the flip check prevents
    /// (always 0 with the check on; counted when it is off, to show the failure).
    pub folding_collapses: usize,
}

/// A simplified mesh and how it was made.
#[derive(Clone, Debug, PartialEq)]
pub struct Simplified {
    /// The simplified mesh: positions and triangles, counter-clockwise as the input.
    pub mesh: Mesh,
    /// For each vertex of `mesh`, the input vertex it descends from (the one it was kept as).
    pub origin: Vec<u32>,
    /// For each triangle of `mesh`, the input triangle it descends from, if it is one of the
    /// input's triangles with moved corners (edge collapse); empty for clustering.
    pub kept_triangles: Vec<u32>,
    /// The bookkeeping.
    pub stats: SimplifyStats,
}

/// One way of simplifying a mesh towards a number of triangles.
pub trait Simplifier {
    /// The method's name on the command line and in the charts: `quadric`, `quadric_placed`, `cluster`.
    fn name(&self) -> &'static str;

    /// Simplifies `mesh` (welded: see [`crate::input`]) towards `target_triangles`.
    ///
    /// The result has at most about `target_triangles` triangles: edge
    /// collapse stops within 1 of it unless no collapse is allowed any more;
    /// clustering lands where its grid allows.
    fn simplify(&self, mesh: &Mesh, target_triangles: usize) -> Simplified;
}

/// The triangles of `simplified` that face the other way from the input triangle they descend
/// from (their normals more than 90° apart): folds, what the flip check prevents.
///
/// Only for simplifiers that keep triangles' identities ([`Simplified::kept_triangles`]).
pub fn turned_over(input: &Mesh, simplified: &Simplified) -> usize {
    simplified
        .kept_triangles
        .iter()
        .enumerate()
        .filter(|&(t, &k)| {
            simplified
                .mesh
                .face_cross(t)
                .dot(input.face_cross(k as usize))
                < 0.0
        })
        .count()
}

/// The benchmark's target count for a ratio `f` of `triangles`: `round(f × T)`.
///
/// ```
/// assert_eq!(realtime::simplify::target_triangles(3674, 0.1), 367);
/// assert_eq!(realtime::simplify::target_triangles(992, 0.05), 50);
/// ```
pub fn target_triangles(triangles: usize, ratio: f64) -> usize {
    (ratio * triangles as f64).round() as usize
}

/// Every edge of `mesh` and how many triangles share it: the key is `(min, max)` of its two vertices.
pub(crate) fn edge_counts(mesh: &Mesh) -> std::collections::HashMap<(u32, u32), u32> {
    let mut counts = std::collections::HashMap::with_capacity(mesh.triangles.len() * 2);
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *counts.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    counts
}

/// The edges of `mesh` that only one triangle has, as `(a, b)` in that triangle's winding.
///
/// ```
/// use shading::mesh::Mesh;
/// use glam::Vec3;
/// let square = Mesh::from_triangles(vec![Vec3::ZERO, Vec3::X, Vec3::ONE, Vec3::Y], vec![[0, 1, 2], [0, 2, 3]]);
/// assert_eq!(realtime::simplify::boundary_edges(&square), vec![(0, 1), (1, 2), (2, 3), (3, 0)]);
/// ```
pub fn boundary_edges(mesh: &Mesh) -> Vec<(u32, u32)> {
    let counts = edge_counts(mesh);
    mesh.triangles
        .iter()
        .flat_map(|t| (0..3).map(move |k| (t[k], t[(k + 1) % 3])))
        .filter(|&(a, b)| counts[&(a.min(b), a.max(b))] == 1)
        .collect()
}
