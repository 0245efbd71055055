//! Quadric edge collapse (Garland and Heckbert 1997): the accurate way to the levels of Figs. 5.40, 5.41.
//!
//! An *edge collapse* merges the two ends `u`, `v` of an edge into one
//! vertex: the two triangles on the edge disappear (one on a boundary) and
//! the others around `v` now use `u`. Which edge to collapse next, and where
//! to put the merged vertex, is decided by *error quadrics*
//! ([`crate::quadric`]): every vertex starts with the sum of the quadrics of
//! the planes of its triangles (weighted by area), a merged vertex gets the
//! sum of its two quadrics, and the cost of collapsing `(u, v)` to `p` is
//! `(Q_u + Q_v)(p)`, the area-weighted squared distance from `p` to all the
//! original planes it stands for. The cheapest collapse is done first: the
//! candidates wait in a binary heap, and an entry that an earlier collapse
//! made stale (an end moved) is skipped when it comes up (each vertex has a
//! version number that a collapse bumps).
//!
//! A collapse that the quadric likes can still ruin the surface, so each is
//! checked when it comes off the heap:
//!
//! - **link condition.** The two ends may only share the neighbours that
//!   the edge's own triangles give them (two, or one on a boundary), and
//!   two boundary vertices joined by an inner edge may not merge. Otherwise
//!   the collapse pinches the surface into a non-manifold one (a tetrahedron
//!   would flatten into two triangles back to back).
//! - **flips.** Every triangle that survives around `u` and `v` must keep
//!   facing the way it faced: its normal may not turn by 90° or more, from
//!   where it was or from where it was in the input, nor shrink to nothing. Without this check a collapse near a sharp fold
//!   drags a vertex across its neighbours and the triangles fold over
//!   (tests/simplify.rs shows it).
//! - **boundary planes.** A boundary edge has triangles on one side only,
//!   so nothing in the face quadrics keeps its vertices from sliding
//!   inwards: an open rim (the low-poly teapot's lid and body) erodes. Each
//!   boundary edge adds, to both its ends, the quadric of the plane through
//!   the edge perpendicular to its triangle, weighted by
//!   [`BOUNDARY_WEIGHT`] × the edge's length squared; then moving off the
//!   rim costs as much as moving off the surface.
//!
//! The result keeps the input's winding and triangle order (the surviving
//! triangles, in order) and its vertex order (the surviving vertices).

use crate::quadric::Quadric;
use crate::simplify::{Placement, Simplified, Simplifier, SimplifyStats, edge_counts};
use glam::DVec3;
use shading::mesh::Mesh;
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// The weight of a boundary edge's constraint plane, per squared edge length.
///
/// A triangle's own quadric is weighted by its area, about `l²/2` for edges
/// of length `l`; 10 l² makes leaving the rim about 20 times as costly as
/// leaving the surface, enough to hold the teapot's rim (tests/simplify.rs
/// measures it with and without).
pub const BOUNDARY_WEIGHT: f64 = 10.0;

/// A collapse is refused when a surviving triangle's normal would turn so
/// far that `cos θ` falls below this: 0 is a flip, 90°.
pub const MIN_NORMAL_COS: f64 = 0.0;

/// An optimal placement farther than this many edge lengths from the edge's
/// midpoint is not trusted (a nearly singular quadric); the fallback is used.
pub const MAX_PLACEMENT_DISTANCE: f64 = 1.0;

/// Garland-Heckbert edge collapse with its checks, each of which can be
/// turned off to show what it prevents.
///
/// ```
/// use realtime::collapse::QuadricCollapse;
/// use realtime::simplify::Simplifier;
/// let sphere = shading::sphere::icosphere(3); // 1280 triangles
/// let coarse = QuadricCollapse::PLACED.simplify(&sphere, 128);
/// assert!((126..=128).contains(&coarse.mesh.triangle_count()));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuadricCollapse {
    /// Where the merged vertex goes.
    pub placement: Placement,
    /// Refuse collapses that flip or degenerate a triangle (on by default).
    pub check_flips: bool,
    /// Hold boundary edges by constraint planes (on by default).
    pub boundary_planes: bool,
}

impl QuadricCollapse {
    /// Optimal placement with every check: the most accurate (`quadric_placed`).
    pub const PLACED: QuadricCollapse = QuadricCollapse {
        placement: Placement::Optimal,
        check_flips: true,
        boundary_planes: true,
    };

    /// The merged vertex at one of the edge's ends, every check on (`quadric`).
    pub const ENDPOINTS: QuadricCollapse = QuadricCollapse {
        placement: Placement::Endpoints,
        check_flips: true,
        boundary_planes: true,
    };
}

impl Simplifier for QuadricCollapse {
    fn name(&self) -> &'static str {
        match self.placement {
            Placement::Endpoints => "quadric",
            Placement::Optimal => "quadric_placed",
        }
    }

    fn simplify(&self, mesh: &Mesh, target_triangles: usize) -> Simplified {
        let mut state = State::new(mesh, self);
        state.run(self, target_triangles);
        state.finish()
    }
}

/// A candidate collapse in the heap: cheapest first.
#[derive(Clone, Copy, Debug)]
struct Candidate {
    cost: f64,
    u: u32,
    v: u32,
    /// The versions of `u` and `v` when the candidate was made: stale if either changed.
    versions: (u32, u32),
    position: DVec3,
}

impl PartialEq for Candidate {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Candidate {}
impl PartialOrd for Candidate {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Candidate {
    /// Reversed, so that `BinaryHeap` (a max-heap) pops the smallest cost; ties by vertex ids.
    fn cmp(&self, o: &Self) -> Ordering {
        o.cost
            .total_cmp(&self.cost)
            .then_with(|| (o.u, o.v).cmp(&(self.u, self.v)))
    }
}

/// The mesh being simplified: positions and quadrics per vertex, triangles with alive flags.
struct State {
    positions: Vec<DVec3>,
    quadrics: Vec<Quadric>,
    triangles: Vec<[u32; 3]>,
    triangle_alive: Vec<bool>,
    /// Each triangle's normal in the input: a collapse may not turn it 90° or more from this
    /// either, or many small turns could add up to a fold.
    original_normals: Vec<DVec3>,
    /// The live triangles around each vertex.
    vertex_triangles: Vec<Vec<u32>>,
    vertex_alive: Vec<bool>,
    /// On the boundary (an edge with one triangle), or on a non-manifold edge (then also `locked`).
    boundary: Vec<bool>,
    /// Never collapsed: on an edge shared by more than two triangles, where the checks do not hold.
    locked: Vec<bool>,
    version: Vec<u32>,
    live_triangles: usize,
    heap: BinaryHeap<Candidate>,
    stats: SimplifyStats,
}

impl State {
    fn new(mesh: &Mesh, settings: &QuadricCollapse) -> State {
        let n = mesh.vertex_count();
        let positions: Vec<DVec3> = mesh.positions.iter().map(|p| p.as_dvec3()).collect();
        let mut quadrics = vec![Quadric::default(); n];
        let mut vertex_triangles = vec![Vec::new(); n];
        for (t, tri) in mesh.triangles.iter().enumerate() {
            let [a, b, c] = tri.map(|i| positions[i as usize]);
            let q = Quadric::from_triangle(a, b, c);
            for &i in tri {
                quadrics[i as usize] += q;
                vertex_triangles[i as usize].push(t as u32);
            }
        }
        let counts = edge_counts(mesh);
        let mut boundary = vec![false; n];
        let mut locked = vec![false; n];
        for tri in &mesh.triangles {
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                match counts[&(a.min(b), a.max(b))] {
                    1 => {
                        boundary[a as usize] = true;
                        boundary[b as usize] = true;
                        if settings.boundary_planes {
                            let (pa, pb) = (positions[a as usize], positions[b as usize]);
                            let [p0, p1, p2] = tri.map(|i| positions[i as usize]);
                            let face = (p1 - p0).cross(p2 - p0);
                            if let Some(m) = (pb - pa).cross(face).try_normalize() {
                                let weight = BOUNDARY_WEIGHT * pa.distance_squared(pb);
                                let q = Quadric::from_plane(m, -m.dot(pa), weight);
                                quadrics[a as usize] += q;
                                quadrics[b as usize] += q;
                            }
                        }
                    }
                    2 => {}
                    _ => {
                        locked[a as usize] = true;
                        locked[b as usize] = true;
                    }
                }
            }
        }
        let original_normals = mesh
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| positions[i as usize]);
                (b - a).cross(c - a)
            })
            .collect();
        let mut state = State {
            positions,
            quadrics,
            triangles: mesh.triangles.clone(),
            triangle_alive: vec![true; mesh.triangle_count()],
            original_normals,
            vertex_triangles,
            vertex_alive: vec![true; n],
            boundary,
            locked,
            version: vec![0; n],
            live_triangles: mesh.triangle_count(),
            heap: BinaryHeap::new(),
            stats: SimplifyStats::default(),
        };
        let mut edges: Vec<(u32, u32)> = counts.into_keys().collect();
        edges.sort_unstable();
        for (u, v) in edges {
            state.push_candidate(u, v, settings.placement);
        }
        state
    }

    /// Where the merged vertex of `(u, v)` goes and what it costs.
    fn placement(&self, u: u32, v: u32, placement: Placement) -> (DVec3, f64) {
        let q = self.quadrics[u as usize] + self.quadrics[v as usize];
        let (pu, pv) = (self.positions[u as usize], self.positions[v as usize]);
        let best_of = |points: &[DVec3]| {
            points
                .iter()
                .map(|&p| (p, q.error(p)))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .expect("at least one point")
        };
        match placement {
            Placement::Endpoints => best_of(&[pu, pv]),
            Placement::Optimal => {
                let mid = 0.5 * (pu + pv);
                let trusted = q
                    .minimiser()
                    .filter(|p| p.distance(mid) <= MAX_PLACEMENT_DISTANCE * pu.distance(pv));
                match trusted {
                    Some(p) => (p, q.error(p)),
                    None => best_of(&[pu, pv, mid]),
                }
            }
        }
    }

    fn push_candidate(&mut self, u: u32, v: u32, placement: Placement) {
        if self.locked[u as usize] || self.locked[v as usize] {
            return;
        }
        let (position, cost) = self.placement(u, v, placement);
        self.heap.push(Candidate {
            cost,
            u,
            v,
            versions: (self.version[u as usize], self.version[v as usize]),
            position,
        });
    }

    fn is_stale(&self, c: &Candidate) -> bool {
        !self.vertex_alive[c.u as usize]
            || !self.vertex_alive[c.v as usize]
            || (self.version[c.u as usize], self.version[c.v as usize]) != c.versions
    }

    /// The vertices that share a live triangle with `u`, without `u`.
    fn neighbours(&self, u: u32) -> Vec<u32> {
        let mut n: Vec<u32> = self.vertex_triangles[u as usize]
            .iter()
            .flat_map(|&t| self.triangles[t as usize])
            .filter(|&w| w != u)
            .collect();
        n.sort_unstable();
        n.dedup();
        n
    }

    /// The link condition for collapsing `(u, v)` (see the module doc).
    fn link_condition_holds(&self, u: u32, v: u32) -> bool {
        let on_edge: Vec<u32> = self.vertex_triangles[u as usize]
            .iter()
            .copied()
            .filter(|&t| self.triangles[t as usize].contains(&v))
            .collect();
        if on_edge.is_empty() {
            return false; // no longer an edge
        }
        let is_boundary_edge = on_edge.len() == 1;
        if self.boundary[u as usize] && self.boundary[v as usize] && !is_boundary_edge {
            return false; // would pinch the surface where two boundary vertices touch
        }
        let opposite: Vec<u32> = on_edge
            .iter()
            .map(|&t| {
                self.triangles[t as usize]
                    .into_iter()
                    .find(|&w| w != u && w != v)
                    .expect("a live triangle has three distinct vertices")
            })
            .collect();
        let nu = self.neighbours(u);
        let nv = self.neighbours(v);
        let common = nu.iter().filter(|w| nv.binary_search(w).is_ok()).count();
        if common != opposite.len() {
            return false;
        }
        // The two opposite vertices w, x: triangles (u, w, x) and (v, w, x) both present
        // means the edge's neighbourhood is a tetrahedron, which would flatten.
        if let [w, x] = opposite[..] {
            let has = |a: u32| {
                self.vertex_triangles[a as usize].iter().any(|&t| {
                    let tri = self.triangles[t as usize];
                    tri.contains(&w) && tri.contains(&x)
                })
            };
            if has(u) && has(v) {
                return false;
            }
        }
        true
    }

    /// Whether moving `u` and `v` to `p` flips or degenerates a surviving triangle,
    /// and whether it turns one by more than 90° (a fold), returned as (refused, folds).
    fn flips(&self, u: u32, v: u32, p: DVec3) -> (bool, bool) {
        let mut refused = false;
        let mut folds = false;
        for w in [u, v] {
            for &t in &self.vertex_triangles[w as usize] {
                let tri = self.triangles[t as usize];
                if tri.contains(&u) && tri.contains(&v) {
                    continue; // removed by the collapse
                }
                let old = tri.map(|i| self.positions[i as usize]);
                let new = tri.map(|i| {
                    if i == u || i == v {
                        p
                    } else {
                        self.positions[i as usize]
                    }
                });
                let n_old = (old[1] - old[0]).cross(old[2] - old[0]);
                let n_new = (new[1] - new[0]).cross(new[2] - new[0]);
                let dot = n_old.dot(n_new);
                let lengths = n_old.length() * n_new.length();
                let from_original = self.original_normals[t as usize].dot(n_new);
                if dot < 0.0 || from_original < 0.0 {
                    folds = true;
                }
                // `lengths` is 0 (or NaN) for a degenerate triangle: refused too.
                let degenerate = lengths.is_nan() || lengths <= 0.0;
                if degenerate || dot <= MIN_NORMAL_COS * lengths || from_original <= 0.0 {
                    refused = true;
                }
            }
        }
        (refused, folds)
    }

    fn run(&mut self, settings: &QuadricCollapse, target: usize) {
        while self.live_triangles > target {
            let Some(c) = self.heap.pop() else {
                break; // nothing left that may collapse
            };
            if self.is_stale(&c) {
                continue;
            }
            if !self.link_condition_holds(c.u, c.v) {
                self.stats.rejected_link += 1;
                continue;
            }
            let (refused, folds) = self.flips(c.u, c.v, c.position);
            if settings.check_flips && refused {
                self.stats.rejected_flip += 1;
                continue;
            }
            if folds {
                self.stats.folding_collapses += 1;
            }
            // The merged vertex keeps the identity of a boundary end, so that the boundary's
            // vertices always descend from the input's boundary vertices.
            let (keep, remove) = if self.boundary[c.v as usize] && !self.boundary[c.u as usize] {
                (c.v, c.u)
            } else {
                (c.u, c.v)
            };
            self.collapse(keep, remove, c.position);
            for w in self.neighbours(keep) {
                self.push_candidate(keep.min(w), keep.max(w), settings.placement);
            }
        }
    }

    /// Merges `v` into `u` at `p`.
    fn collapse(&mut self, u: u32, v: u32, p: DVec3) {
        let around_v = std::mem::take(&mut self.vertex_triangles[v as usize]);
        for t in around_v {
            let tri = &mut self.triangles[t as usize];
            if tri.contains(&u) {
                self.triangle_alive[t as usize] = false;
                self.live_triangles -= 1;
                let third = tri
                    .iter()
                    .copied()
                    .find(|&w| w != u && w != v)
                    .expect("three distinct vertices");
                self.vertex_triangles[third as usize].retain(|&s| s != t);
                self.vertex_triangles[u as usize].retain(|&s| s != t);
            } else {
                for i in tri.iter_mut() {
                    if *i == v {
                        *i = u;
                    }
                }
                self.vertex_triangles[u as usize].push(t);
            }
        }
        self.vertex_alive[v as usize] = false;
        self.positions[u as usize] = p;
        let qv = self.quadrics[v as usize];
        self.quadrics[u as usize] += qv;
        self.boundary[u as usize] |= self.boundary[v as usize];
        self.version[u as usize] += 1;
        self.stats.collapses += 1;
    }

    fn finish(self) -> Simplified {
        let mut new_index = vec![u32::MAX; self.positions.len()];
        let mut positions = Vec::new();
        let mut origin = Vec::new();
        for (i, &alive) in self.vertex_alive.iter().enumerate() {
            if alive && !self.vertex_triangles[i].is_empty() {
                new_index[i] = positions.len() as u32;
                positions.push(self.positions[i].as_vec3());
                origin.push(i as u32);
            }
        }
        let kept_triangles: Vec<u32> = (0..self.triangles.len() as u32)
            .filter(|&t| self.triangle_alive[t as usize])
            .collect();
        let triangles = kept_triangles
            .iter()
            .map(|&t| self.triangles[t as usize].map(|i| new_index[i as usize]))
            .collect();
        Simplified {
            mesh: Mesh::from_triangles(positions, triangles),
            origin,
            kept_triangles,
            stats: self.stats,
        }
    }
}
