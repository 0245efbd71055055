//! How far a simplified surface is from the original: the benchmark's metric, exactly.
//!
//! `shared/bench/mesh-optimisation.md` defines it; with `A` the original
//! surface, `B` the simplified one and `D` the diagonal of `A`'s bounding box:
//!
//! - `d(p, X)` is the exact distance from `p` to the nearest point of the
//!   triangles of `X`: the closest point on each triangle by its Voronoi
//!   regions ([`closest_point_on_triangle`]), the nearest triangle found
//!   through a bounding volume hierarchy ([`SurfaceDistance`]);
//! - **RMS** ([`rms_error`]) = `sqrt((Σ_{S_A} d(p, B)² + Σ_{S_B} d(q, A)²)
//!   / (|S_A| + |S_B|)) / D` over [`RMS_SAMPLES`] points on each surface,
//!   uniform by area ([`sample_surface`]);
//! - **Hausdorff** ([`hausdorff_distance`]) `H = max(h(A→B), h(B→A)) / D`,
//!   with `h(X→Y)` the largest `d(·, Y)` over the *whole* of `X`, found by
//!   branch and bound (samples underestimate it).
//!
//! All in `f64`: the distances are small differences of large coordinates.

use glam::DVec3;
use lighting::random::SplitMix64;
use shading::mesh::Mesh;
use std::collections::BinaryHeap;

/// Points sampled on each surface for the RMS error (the bench's 100,000).
pub const RMS_SAMPLES: usize = 100_000;

/// The branch and bound stops when no piece can beat the best distance found by more than this fraction.
pub const HAUSDORFF_TOLERANCE: f64 = 0.01;

/// The closest point to `p` on the triangle `(a, b, c)`, by the Voronoi regions of its corners, edges and face.
///
/// Ericson, *Real-Time Collision Detection*, 5.1.5: test the three corner
/// regions, then the three edge regions, else project on the plane; each
/// test is a sign of a few dot products, so degenerate triangles are
/// handled (they fall in a corner or edge region).
///
/// ```
/// use realtime::metric::closest_point_on_triangle;
/// use glam::DVec3;
/// let (a, b, c) = (DVec3::ZERO, DVec3::X, DVec3::Y);
/// let q = closest_point_on_triangle(DVec3::new(0.2, 0.2, 5.0), a, b, c);
/// assert!(q.distance(DVec3::new(0.2, 0.2, 0.0)) < 1e-15); // face
/// assert_eq!(closest_point_on_triangle(DVec3::new(-1.0, -1.0, 0.0), a, b, c), a); // corner
/// assert_eq!(closest_point_on_triangle(DVec3::new(0.5, -2.0, 0.0), a, b, c), DVec3::new(0.5, 0.0, 0.0)); // edge
/// ```
pub fn closest_point_on_triangle(p: DVec3, a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    let ab = b - a;
    let ac = c - a;
    let ap = p - a;
    let d1 = ab.dot(ap);
    let d2 = ac.dot(ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let d3 = ab.dot(bp);
    let d4 = ac.dot(bp);
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        return a + ab * v;
    }
    let cp = p - c;
    let d5 = ab.dot(cp);
    let d6 = ac.dot(cp);
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        return a + ac * w;
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return b + (c - b) * w;
    }
    let denom = 1.0 / (va + vb + vc);
    let v = vb * denom;
    let w = vc * denom;
    a + ab * v + ac * w
}

/// A node of the hierarchy: a box and either two children or a run of triangles.
#[derive(Clone, Copy, Debug)]
struct Node {
    min: DVec3,
    max: DVec3,
    /// Leaf: first triangle (in `order`) and count; inner: the left child (the right is `left + 1`) and 0.
    first: u32,
    count: u32,
}

/// Triangles per leaf of the hierarchy.
const LEAF_SIZE: usize = 4;

/// Distances from points to one surface: its triangles in a bounding volume hierarchy.
///
/// Built by median splits on the longest axis of the centroids; a query
/// visits the nearer child first and skips every box farther than the
/// nearest triangle found so far.
///
/// ```
/// use realtime::metric::SurfaceDistance;
/// use glam::DVec3;
/// let sphere = shading::sphere::icosphere(3);
/// let surface = SurfaceDistance::new(&sphere);
/// let (d, _) = surface.nearest(DVec3::new(0.0, 0.0, 3.0));
/// assert!((d - 2.0).abs() < 0.01); // the unit sphere, 3 from the centre
/// ```
#[derive(Clone, Debug)]
pub struct SurfaceDistance {
    triangles: Vec<[DVec3; 3]>,
    order: Vec<u32>,
    nodes: Vec<Node>,
}

impl SurfaceDistance {
    /// The hierarchy over `mesh`'s triangles.
    pub fn new(mesh: &Mesh) -> SurfaceDistance {
        let triangles: Vec<[DVec3; 3]> = (0..mesh.triangle_count())
            .map(|t| mesh.triangle_positions(t).map(|p| p.as_dvec3()))
            .collect();
        let mut order: Vec<u32> = (0..triangles.len() as u32).collect();
        let centroids: Vec<DVec3> = triangles
            .iter()
            .map(|t| (t[0] + t[1] + t[2]) / 3.0)
            .collect();
        let mut nodes = vec![Node {
            min: DVec3::ZERO,
            max: DVec3::ZERO,
            first: 0,
            count: 0,
        }];
        let mut stack = vec![(0usize, 0usize, triangles.len())];
        while let Some((node, start, end)) = stack.pop() {
            let (mut min, mut max) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
            for &t in &order[start..end] {
                for p in triangles[t as usize] {
                    min = min.min(p);
                    max = max.max(p);
                }
            }
            nodes[node].min = min;
            nodes[node].max = max;
            if end - start <= LEAF_SIZE {
                nodes[node].first = start as u32;
                nodes[node].count = (end - start) as u32;
                continue;
            }
            let (mut cmin, mut cmax) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
            for &t in &order[start..end] {
                cmin = cmin.min(centroids[t as usize]);
                cmax = cmax.max(centroids[t as usize]);
            }
            let extent = cmax - cmin;
            let axis = if extent.x >= extent.y && extent.x >= extent.z {
                0
            } else if extent.y >= extent.z {
                1
            } else {
                2
            };
            let mid = start + (end - start) / 2;
            order[start..end].select_nth_unstable_by(mid - start, |&a, &b| {
                centroids[a as usize][axis].total_cmp(&centroids[b as usize][axis])
            });
            let left = nodes.len();
            nodes[node].first = left as u32;
            nodes[node].count = 0;
            let empty = nodes[node];
            nodes.push(empty);
            nodes.push(empty);
            stack.push((left, start, mid));
            stack.push((left + 1, mid, end));
        }
        SurfaceDistance {
            triangles,
            order,
            nodes,
        }
    }

    /// The number of triangles.
    pub fn len(&self) -> usize {
        self.triangles.len()
    }

    /// Whether there are no triangles.
    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// The corners of triangle `t`.
    pub fn triangle(&self, t: u32) -> [DVec3; 3] {
        self.triangles[t as usize]
    }

    /// `d(p, X)` and the triangle of `X` where it is reached; `(∞, u32::MAX)` for an empty surface.
    pub fn nearest(&self, p: DVec3) -> (f64, u32) {
        let mut best = (f64::INFINITY, u32::MAX);
        if self.triangles.is_empty() {
            return best;
        }
        let box_distance2 = |n: &Node| {
            let d = (n.min - p).max(p - n.max).max(DVec3::ZERO);
            d.length_squared()
        };
        let mut best2 = f64::INFINITY;
        let mut stack: Vec<(u32, f64)> = vec![(0, box_distance2(&self.nodes[0]))];
        while let Some((n, d2)) = stack.pop() {
            if d2 >= best2 {
                continue;
            }
            let node = self.nodes[n as usize];
            if node.count > 0 {
                for &t in &self.order[node.first as usize..(node.first + node.count) as usize] {
                    let [a, b, c] = self.triangles[t as usize];
                    let q = closest_point_on_triangle(p, a, b, c);
                    let e2 = q.distance_squared(p);
                    if e2 < best2 {
                        best2 = e2;
                        best = (e2, t);
                    }
                }
            } else {
                let (l, r) = (node.first, node.first + 1);
                let dl = box_distance2(&self.nodes[l as usize]);
                let dr = box_distance2(&self.nodes[r as usize]);
                // Push the farther child first so that the nearer one is visited first.
                if dl < dr {
                    stack.push((r, dr));
                    stack.push((l, dl));
                } else {
                    stack.push((l, dl));
                    stack.push((r, dr));
                }
            }
        }
        (best.0.sqrt(), best.1)
    }

    /// The distance from `p` to triangle `t` alone.
    pub fn distance_to_triangle(&self, p: DVec3, t: u32) -> f64 {
        let [a, b, c] = self.triangles[t as usize];
        closest_point_on_triangle(p, a, b, c).distance(p)
    }
}

/// `count` points on `mesh`, uniform by area, drawn from `random` (the bench's recipe).
///
/// A triangle is picked with probability proportional to its area (a binary
/// search in the running sum of areas), then with `s = √r₁` the point
/// `(1 − s)·a + s(1 − r₂)·b + s·r₂·c`, which is uniform over the triangle.
pub fn sample_surface(mesh: &Mesh, count: usize, random: &mut SplitMix64) -> Vec<DVec3> {
    let mut running = Vec::with_capacity(mesh.triangle_count());
    let mut total = 0.0f64;
    for t in 0..mesh.triangle_count() {
        let [a, b, c] = mesh.triangle_positions(t).map(|p| p.as_dvec3());
        total += 0.5 * (b - a).cross(c - a).length();
        running.push(total);
    }
    if total.is_nan() || total <= 0.0 {
        return Vec::new();
    }
    (0..count)
        .map(|_| {
            let r = random.next_f64() * total;
            let t = running.partition_point(|&x| x <= r).min(running.len() - 1);
            let [a, b, c] = mesh.triangle_positions(t).map(|p| p.as_dvec3());
            let s = random.next_f64().sqrt();
            let r2 = random.next_f64();
            (1.0 - s) * a + s * (1.0 - r2) * b + s * r2 * c
        })
        .collect()
}

/// The bounding-box diagonal `D` of `mesh`, the unit of both errors.
pub fn diagonal(mesh: &Mesh) -> f64 {
    mesh.bounds()
        .map_or(0.0, |b| (b.max.as_dvec3() - b.min.as_dvec3()).length())
}

/// The RMS error of `simplified` against `original` with `samples` points on each, as a fraction of `D`.
///
/// Seeded: the same meshes give the same number. The bench uses [`RMS_SAMPLES`].
pub fn rms_error(original: &Mesh, simplified: &Mesh, samples: usize, seed: u64) -> f64 {
    use rayon::prelude::*;
    let mut random = SplitMix64::new(seed);
    let on_a = sample_surface(original, samples, &mut random);
    let on_b = sample_surface(simplified, samples, &mut random);
    let to_a = SurfaceDistance::new(original);
    let to_b = SurfaceDistance::new(simplified);
    let sum_ab: f64 = on_a.par_iter().map(|&p| to_b.nearest(p).0.powi(2)).sum();
    let sum_ba: f64 = on_b.par_iter().map(|&q| to_a.nearest(q).0.powi(2)).sum();
    let n = (on_a.len() + on_b.len()) as f64;
    ((sum_ab + sum_ba) / n).sqrt() / diagonal(original)
}

/// A piece of a triangle of `X` in the branch and bound: its corners, their distances to `Y`, its bound.
#[derive(Clone, Copy, Debug)]
struct Piece {
    upper: f64,
    /// 0: a piece of A measured against B; 1: of B against A.
    direction: u8,
    corners: [DVec3; 3],
    /// `d(corner, Y)` and the nearest triangle of `Y`, per corner.
    nearest: [(f64, u32); 3],
}

impl PartialEq for Piece {
    fn eq(&self, o: &Self) -> bool {
        self.upper == o.upper
    }
}
impl Eq for Piece {}
impl PartialOrd for Piece {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Piece {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.upper.total_cmp(&o.upper)
    }
}

/// The bench's upper bound of `d(·, Y)` over a piece with corners `v_i`, `f(v_i) = d(v_i, Y)`:
///
/// `min( min_i f(v_i) + (longest edge from v_i),  min_j max_i d(v_i, s_j) )`
///
/// The first because `d(·, Y)` is 1-Lipschitz and every point of the piece is
/// within its longest edge from `v_i`; the second because the distance to one
/// triangle `s_j` (the one nearest corner `j`) is convex, so over the piece
/// it is largest at a corner, and `d(·, Y)` is at most that.
fn upper_bound(corners: &[DVec3; 3], nearest: &[(f64, u32); 3], y: &SurfaceDistance) -> f64 {
    let mut bound = f64::INFINITY;
    for i in 0..3 {
        let longest = corners[i]
            .distance(corners[(i + 1) % 3])
            .max(corners[i].distance(corners[(i + 2) % 3]));
        bound = bound.min(nearest[i].0 + longest);
    }
    for &(_, s) in nearest {
        let worst = corners
            .iter()
            .map(|&v| y.distance_to_triangle(v, s))
            .fold(0.0, f64::max);
        bound = bound.min(worst);
    }
    bound
}

/// The result of [`hausdorff_distance`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hausdorff {
    /// The largest distance reached, as a fraction of `D`: `H`, within [`HAUSDORFF_TOLERANCE`] of the true value (below it).
    pub h: f64,
    /// A proven upper bound of the true value, as a fraction of `D`.
    pub upper: f64,
    /// Pieces evaluated (the work done).
    pub pieces: usize,
}

/// The Hausdorff distance `max(h(A→B), h(B→A)) / D` by the bench's branch and bound.
///
/// Every triangle of both surfaces starts as a piece with its corners'
/// distances to the other surface; the largest of those is the best
/// distance so far. The piece with the largest [`upper_bound`] is split into
/// 4 at its edge midpoints (three new distances) until no piece's bound
/// exceeds the best by more than [`HAUSDORFF_TOLERANCE`]. The two directions
/// share one best and one queue: a piece that cannot beat the larger of the
/// two is never split.
///
/// ```
/// use realtime::metric::hausdorff_distance;
/// let a = shading::sphere::icosphere(2);
/// let b = a.transform(glam::Mat4::from_scale(glam::Vec3::splat(1.1)));
/// // Every point of the bigger sphere is 0.1 or more off the smaller one: about 0.1 / D.
/// let h = hausdorff_distance(&a, &b);
/// let d = realtime::metric::diagonal(&a);
/// assert!(h.h * d > 0.099 && h.h * d < 0.12);
/// assert!(h.upper >= h.h);
/// ```
pub fn hausdorff_distance(a: &Mesh, b: &Mesh) -> Hausdorff {
    use rayon::prelude::*;
    let d = diagonal(a);
    let surfaces = [SurfaceDistance::new(b), SurfaceDistance::new(a)];
    let meshes = [a, b];
    let mut heap = BinaryHeap::new();
    let mut best = 0.0f64;
    let mut pieces = 0usize;
    for (direction, (x, y)) in meshes.iter().zip(&surfaces).enumerate() {
        let at_vertex: Vec<(f64, u32)> = x
            .positions
            .par_iter()
            .map(|p| y.nearest(p.as_dvec3()))
            .collect();
        for tri in &x.triangles {
            let corners = tri.map(|i| x.positions[i as usize].as_dvec3());
            let nearest = tri.map(|i| at_vertex[i as usize]);
            best = best.max(nearest.iter().map(|n| n.0).fold(0.0, f64::max));
            heap.push(Piece {
                upper: upper_bound(&corners, &nearest, y),
                direction: direction as u8,
                corners,
                nearest,
            });
            pieces += 1;
        }
    }
    // Pieces that shrink below this size cannot be split any further in f64.
    let floor = 1e-12 * d.max(f64::MIN_POSITIVE);
    while let Some(piece) = heap.peek().copied() {
        if piece.upper <= best * (1.0 + HAUSDORFF_TOLERANCE) + floor {
            break;
        }
        heap.pop();
        let y = &surfaces[piece.direction as usize];
        let [p0, p1, p2] = piece.corners;
        let (m01, m12, m20) = ((p0 + p1) * 0.5, (p1 + p2) * 0.5, (p2 + p0) * 0.5);
        let [n0, n1, n2] = piece.nearest;
        let (f01, f12, f20) = (y.nearest(m01), y.nearest(m12), y.nearest(m20));
        best = best.max(f01.0).max(f12.0).max(f20.0);
        for (corners, nearest) in [
            ([p0, m01, m20], [n0, f01, f20]),
            ([m01, p1, m12], [f01, n1, f12]),
            ([m20, m12, p2], [f20, f12, n2]),
            ([m01, m12, m20], [f01, f12, f20]),
        ] {
            let upper = upper_bound(&corners, &nearest, y);
            pieces += 1;
            if upper > best * (1.0 + HAUSDORFF_TOLERANCE) + floor {
                heap.push(Piece {
                    upper,
                    direction: piece.direction,
                    corners,
                    nearest,
                });
            }
        }
    }
    let upper = heap.peek().map_or(best, |p| p.upper.max(best));
    Hausdorff {
        h: best / d,
        upper: upper / d,
        pieces,
    }
}

/// Triangles of `simplified` that face against the original surface: their
/// normal and the normal of the original triangle nearest their centroid
/// point in opposite directions (a fold, what the flip check prevents).
pub fn folded_triangles(original: &Mesh, simplified: &Mesh) -> usize {
    let to_a = SurfaceDistance::new(original);
    (0..simplified.triangle_count())
        .filter(|&t| {
            let [a, b, c] = simplified.triangle_positions(t).map(|p| p.as_dvec3());
            let n = (b - a).cross(c - a);
            let (_, s) = to_a.nearest((a + b + c) / 3.0);
            let [p, q, r] = to_a.triangle(s);
            n.dot((q - p).cross(r - p)) < 0.0
        })
        .count()
}
