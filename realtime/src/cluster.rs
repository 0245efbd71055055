//! Vertex clustering (Rossignac and Borrel 1993): the fast, crude way to a level of detail.
//!
//! Lay a grid of equal cubic cells over the mesh's bounding box and merge
//! all vertices in one cell into one: a triangle whose three corners fall
//! in three different cells survives (with the merged vertices), every
//! other triangle collapses to an edge or a point and is dropped, and so are
//! repeated triangles. One pass over the vertices and one over the
//! triangles, no heap and no checks, so it is an order of magnitude faster
//! than edge collapse; but the cells ignore the surface (a thin part inside
//! one cell vanishes, two sheets in one cell are glued, the topology
//! changes) and the error is about a cell's size wherever the surface is.
//!
//! The merged vertex is placed where the sum of the quadrics of its cell's
//! triangles is smallest (Lindstrom 2000), kept inside the cell; where that
//! is singular (a flat patch), at the mean of the cell's vertices. The grid
//! resolution is searched (bisection on the number of cells along the box's
//! longest side) for the finest grid whose result is within the target.

use crate::quadric::Quadric;
use crate::simplify::{Simplified, Simplifier, SimplifyStats};
use glam::{DVec3, IVec3};
use shading::mesh::Mesh;
use std::collections::{HashMap, HashSet};

/// How many resolutions past the bisection's answer [`VertexClustering`] also tries.
pub const SEARCH_BEYOND: u32 = 4;

/// Vertex clustering on a uniform grid, its resolution chosen for the target count (`cluster`).
///
/// ```
/// use realtime::cluster::VertexClustering;
/// use realtime::simplify::Simplifier;
/// let sphere = shading::sphere::icosphere(3); // 1280 triangles
/// let coarse = VertexClustering.simplify(&sphere, 300);
/// assert!(coarse.mesh.triangle_count() <= 300 && coarse.mesh.triangle_count() > 150);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct VertexClustering;

impl Simplifier for VertexClustering {
    fn name(&self) -> &'static str {
        "cluster"
    }

    fn simplify(&self, mesh: &Mesh, target_triangles: usize) -> Simplified {
        // The triangle count grows (roughly) with the resolution: bisect for the finest grid
        // within the target. 1 cell keeps nothing. A surface of T triangles on a grid of n
        // cells a side keeps about n² of them, so 4·√T cells keep nearly all: the upper end
        // of the bracket (doubled until it is above the target, for odd shapes).
        let (mut lo, mut hi) = (
            1u32,
            4 * (mesh.triangle_count() as f64).sqrt().ceil() as u32 + 2,
        );
        while cluster(mesh, hi).mesh.triangle_count() <= target_triangles && hi < 1 << 16 {
            hi *= 2;
        }
        let mut best = cluster(mesh, lo);
        if best.mesh.triangle_count() > target_triangles {
            return best;
        }
        while hi - lo > 1 {
            let mid = lo + (hi - lo) / 2;
            let trial = cluster(mesh, mid);
            if trial.mesh.triangle_count() <= target_triangles {
                lo = mid;
                best = trial;
            } else {
                hi = mid;
            }
        }
        // The count is not quite monotone in the resolution (a cell boundary can cut a
        // thin part either way): look at a few finer grids for a count nearer the target.
        for cells in lo + 1..=lo + SEARCH_BEYOND {
            let trial = cluster(mesh, cells);
            let n = trial.mesh.triangle_count();
            if n <= target_triangles && n > best.mesh.triangle_count() {
                best = trial;
            }
        }
        best
    }
}

/// Clusters `mesh` on a grid of `cells` cubic cells along its bounding box's longest side.
///
/// ```
/// let sphere = shading::sphere::icosphere(2);
/// let coarse = realtime::cluster::cluster(&sphere, 4);
/// assert!(coarse.mesh.triangle_count() < sphere.triangle_count() / 2);
/// ```
pub fn cluster(mesh: &Mesh, cells: u32) -> Simplified {
    let Some(bounds) = mesh.bounds() else {
        return Simplified {
            mesh: Mesh::default(),
            origin: Vec::new(),
            kept_triangles: Vec::new(),
            stats: SimplifyStats::default(),
        };
    };
    let min = bounds.min.as_dvec3();
    let extent = (bounds.max - bounds.min).max_element() as f64;
    let size = if extent > 0.0 {
        extent / cells.max(1) as f64
    } else {
        1.0
    };
    let cell_of = |p: DVec3| {
        ((p - min) / size)
            .floor()
            .as_ivec3()
            .min(IVec3::splat(cells as i32 - 1))
    };

    // The cells, numbered in the order of their first vertex.
    let mut cell_index: HashMap<IVec3, u32> = HashMap::new();
    let mut vertex_cell = Vec::with_capacity(mesh.vertex_count());
    let mut origin = Vec::new();
    for (i, p) in mesh.positions.iter().enumerate() {
        let c = cell_of(p.as_dvec3());
        let next = cell_index.len() as u32;
        let k = *cell_index.entry(c).or_insert_with(|| {
            origin.push(i as u32);
            next
        });
        vertex_cell.push(k);
    }
    let n = cell_index.len();

    let mut quadrics = vec![Quadric::default(); n];
    let mut sums = vec![DVec3::ZERO; n];
    let mut counts = vec![0u32; n];
    for (i, p) in mesh.positions.iter().enumerate() {
        sums[vertex_cell[i] as usize] += p.as_dvec3();
        counts[vertex_cell[i] as usize] += 1;
    }
    let mut seen = HashSet::new();
    let mut triangles = Vec::new();
    for tri in &mesh.triangles {
        let [a, b, c] = tri.map(|i| mesh.positions[i as usize].as_dvec3());
        let q = Quadric::from_triangle(a, b, c);
        for &i in tri {
            quadrics[vertex_cell[i as usize] as usize] += q;
        }
        let t = tri.map(|i| vertex_cell[i as usize]);
        let mut key = t;
        key.sort_unstable();
        if t[0] != t[1] && t[1] != t[2] && t[2] != t[0] && seen.insert(key) {
            triangles.push(t);
        }
    }

    // Place each merged vertex; drop the cells no surviving triangle uses.
    let mut cells_by_index: Vec<IVec3> = vec![IVec3::ZERO; n];
    for (&c, &k) in &cell_index {
        cells_by_index[k as usize] = c;
    }
    let placed: Vec<DVec3> = (0..n)
        .map(|k| {
            let mean = sums[k] / counts[k] as f64;
            let lo = min + cells_by_index[k].as_dvec3() * size;
            let hi = lo + DVec3::splat(size);
            match quadrics[k].minimiser() {
                Some(p) => p.clamp(lo, hi),
                None => mean,
            }
        })
        .collect();
    let mut used = vec![u32::MAX; n];
    let mut positions = Vec::new();
    let mut kept_origin = Vec::new();
    for t in &mut triangles {
        for i in t.iter_mut() {
            if used[*i as usize] == u32::MAX {
                used[*i as usize] = positions.len() as u32;
                positions.push(placed[*i as usize].as_vec3());
                kept_origin.push(origin[*i as usize]);
            }
            *i = used[*i as usize];
        }
    }
    Simplified {
        mesh: Mesh::from_triangles(positions, triangles),
        origin: kept_origin,
        kept_triangles: Vec::new(),
        stats: SimplifyStats {
            collapses: mesh.vertex_count() - n,
            ..SimplifyStats::default()
        },
    }
}
