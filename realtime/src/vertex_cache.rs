//! The post-transform vertex cache: reordering triangles so that each vertex is transformed about once.
//!
//! Strips (5.6.2) save *sending* vertices; graphics hardware since then
//! saves *transforming* them: the viewing-transform stage keeps the last K
//! transformed vertices in a small cache, and an index found there costs
//! nothing. How much that saves depends on the order of the triangles, so a
//! mesh is reordered once, offline, for the cache:
//!
//! - [`FifoCache`] simulates the cache as the bench defines it: a miss
//!   transforms the vertex, appends it and evicts the oldest once there are
//!   more than K; a hit changes nothing (first in, first out, not least
//!   recently used).
//! - **ACMR**, the average cache miss ratio ([`acmr`]), is misses per
//!   triangle: about 3 in a random order, never below `V/T` (each vertex
//!   once, about 0.5 for a closed mesh).
//! - [`tipsify`] (Sander, Nehab and Barczak 2007) reorders in linear time:
//!   it fans out around one vertex at a time, emitting all its remaining
//!   triangles, and moves to the neighbour that will still be in the cache
//!   after its own fan (or, at a dead end, to the most recent vertex with
//!   triangles left).
//! - [`optimise`] keeps Tipsify's order or the input's, whichever misses
//!   less in the simulated cache: a file already in a good order (the
//!   low-poly teapot's) is not made worse.

use shading::mesh::Mesh;

/// A FIFO cache of `size` vertex ids, counting misses.
///
/// ```
/// use realtime::vertex_cache::FifoCache;
/// let mut cache = FifoCache::new(2, 4);
/// for v in [0, 1, 0, 2, 0] { cache.look_up(v); }
/// // 0 miss, 1 miss, 0 hit, 2 miss (evicts 0), 0 miss.
/// assert_eq!(cache.misses(), 4);
/// ```
#[derive(Clone, Debug)]
pub struct FifoCache {
    size: usize,
    /// The miss count when each vertex last entered the cache (`usize::MAX`: never).
    entered: Vec<usize>,
    misses: usize,
}

impl FifoCache {
    /// An empty cache of `size` entries for vertex ids below `vertex_count`.
    pub fn new(size: usize, vertex_count: usize) -> FifoCache {
        FifoCache {
            size,
            entered: vec![usize::MAX; vertex_count],
            misses: 0,
        }
    }

    /// Looks `v` up; returns whether it was a hit.
    ///
    /// A vertex is in the cache while it is among the last `size` vertices
    /// that entered: in a FIFO, each miss pushes every entry one place on, so
    /// the vertex that entered at miss `m` is still there at miss count `M`
    /// when `M − m ≤ size`.
    pub fn look_up(&mut self, v: u32) -> bool {
        let entered = self.entered[v as usize];
        if entered != usize::MAX && self.misses - entered <= self.size {
            return true;
        }
        self.entered[v as usize] = self.misses;
        self.misses += 1;
        false
    }

    /// Misses so far: the vertices transformed.
    pub fn misses(&self) -> usize {
        self.misses
    }
}

/// Misses of a FIFO cache of `size` over the index stream `indices`.
pub fn misses(indices: impl IntoIterator<Item = u32>, size: usize, vertex_count: usize) -> usize {
    let mut cache = FifoCache::new(size, vertex_count);
    for i in indices {
        cache.look_up(i);
    }
    cache.misses()
}

/// The average cache miss ratio of drawing `triangles` in order with a FIFO cache of `size`.
///
/// ```
/// use realtime::vertex_cache::acmr;
/// // Two triangles sharing an edge: 4 vertices, each missed once, with any cache of 3 or more.
/// assert_eq!(acmr(&[[0, 1, 2], [2, 1, 3]], 3, 4), 2.0);
/// ```
pub fn acmr(triangles: &[[u32; 3]], size: usize, vertex_count: usize) -> f64 {
    misses(triangles.iter().flatten().copied(), size, vertex_count) as f64
        / triangles.len().max(1) as f64
}

/// Tipsify: the triangles of `mesh` in an order for a FIFO cache of `cache_size` (Sander et al. 2007).
///
/// With `L(v)` the number of `v`'s triangles not yet emitted and `C(v)` the
/// time stamp (miss count) when `v` last entered the cache: emit all
/// remaining triangles of the fanning vertex `f`; then choose as the next
/// `f` the candidate (a vertex of the triangles just emitted) with
/// triangles left that is still in the cache after its own fan adds up to
/// `2·L(v)` vertices, `s − C(v) + 2·L(v) ≤ K`, the one that entered the
/// longest ago; if none fits, the most recent vertex on the dead-end stack
/// with triangles left, else the next vertex in input order with some.
///
/// ```
/// use realtime::vertex_cache::{acmr, tipsify};
/// let sphere = shading::sphere::icosphere(3);
/// let order = tipsify(&sphere, 16);
/// assert_eq!(order.len(), sphere.triangle_count());
/// assert!(acmr(&order, 16, sphere.vertex_count()) < 0.8);
/// ```
pub fn tipsify(mesh: &Mesh, cache_size: usize) -> Vec<[u32; 3]> {
    let n = mesh.vertex_count();
    let k = cache_size as i64;
    // Vertex -> triangles (compressed rows).
    let mut start = vec![0usize; n + 1];
    for t in &mesh.triangles {
        for &v in t {
            start[v as usize + 1] += 1;
        }
    }
    for v in 0..n {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut adjacency = vec![0u32; start[n]];
    for (ti, t) in mesh.triangles.iter().enumerate() {
        for &v in t {
            adjacency[fill[v as usize]] = ti as u32;
            fill[v as usize] += 1;
        }
    }
    let mut live: Vec<i64> = (0..n).map(|v| (start[v + 1] - start[v]) as i64).collect();
    let mut stamp = vec![0i64; n];
    let mut emitted = vec![false; mesh.triangle_count()];
    let mut dead_end: Vec<u32> = Vec::new();
    let mut order = Vec::with_capacity(mesh.triangle_count());
    let mut time = k + 1;
    let mut cursor = 0usize;
    let mut fanning = if n > 0 { Some(0u32) } else { None };
    while let Some(f) = fanning {
        let mut candidates: Vec<u32> = Vec::new();
        for &t in &adjacency[start[f as usize]..start[f as usize + 1]] {
            if emitted[t as usize] {
                continue;
            }
            let tri = mesh.triangles[t as usize];
            order.push(tri);
            emitted[t as usize] = true;
            for v in tri {
                dead_end.push(v);
                candidates.push(v);
                live[v as usize] -= 1;
                if time - stamp[v as usize] > k {
                    stamp[v as usize] = time;
                    time += 1;
                }
            }
        }
        // The next fanning vertex.
        let mut best: Option<(i64, u32)> = None;
        for &v in &candidates {
            if live[v as usize] > 0 {
                let mut priority = 0;
                if time - stamp[v as usize] + 2 * live[v as usize] <= k {
                    priority = time - stamp[v as usize];
                }
                if best.is_none_or(|(p, _)| priority > p) {
                    best = Some((priority, v));
                }
            }
        }
        fanning = match best {
            Some((_, v)) => Some(v),
            None => {
                // Skip the dead end: the latest vertex with triangles left, else the next in order.
                let mut next = None;
                while let Some(d) = dead_end.pop() {
                    if live[d as usize] > 0 {
                        next = Some(d);
                        break;
                    }
                }
                if next.is_none() {
                    while cursor < n {
                        if live[cursor] > 0 {
                            next = Some(cursor as u32);
                            break;
                        }
                        cursor += 1;
                    }
                }
                next
            }
        };
    }
    order
}

/// Which order [`optimise`] kept.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CacheOrder {
    /// Tipsify's reordering.
    Tipsify,
    /// The input order, which already missed less.
    Input,
}

/// The triangles of `mesh` in the order with fewer misses in a FIFO cache of `cache_size`:
/// Tipsify's, or the input's if that is already better.
pub fn optimise(mesh: &Mesh, cache_size: usize) -> (Vec<[u32; 3]>, CacheOrder) {
    let tipsified = tipsify(mesh, cache_size);
    let v = mesh.vertex_count();
    if acmr(&tipsified, cache_size, v) <= acmr(&mesh.triangles, cache_size, v) {
        (tipsified, CacheOrder::Tipsify)
    } else {
        (mesh.triangles.clone(), CacheOrder::Input)
    }
}
