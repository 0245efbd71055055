//! The BSP tree of section 5.3.5 as a kd-tree: space cut by axis-aligned planes chosen by a cost model.
//!
//! A binary space partition cuts space in two by a plane, and each half
//! again, down to leaves that list the primitives (triangles, spheres)
//! overlapping them. In a
//! *kd-tree* the planes are perpendicular to an axis, so a node is an axis
//! and a position, 8 bytes, and the cells are boxes. A triangle that
//! straddles a plane goes into both halves.
//!
//! **Where to cut: the surface area heuristic.** A ray that meets a convex
//! cell meets a convex sub-cell with probability about `SA(sub)/SA(cell)`
//! (the ratio of their surface areas). So cutting a node of `N` triangles
//! into halves `L` and `R` costs, per ray that reaches it, about
//!
//! `C(split) = C_t + C_i·(1 − b)·(SA(L)/SA(node)·N_L + SA(R)/SA(node)·N_R)`
//!
//! against `C_i·N` for a leaf, with `C_t` the cost of a traversal step,
//! `C_i` of a triangle test, and `b` a bonus for cutting off empty space
//! (`N_L = 0` or `N_R = 0`): see [`KdTreeConfig`]. The builder tries 32
//! evenly spaced planes on each axis ([`SPLIT_BINS`]; counting each
//! triangle's clipped bounds into bins, `O(N)` per node) and keeps the
//! cheapest; it makes a leaf when no cut pays for itself
//! ([`MAX_BAD_REFINES`]), at one triangle, or at the maximum depth `8 + 1.3·log2 N`.
//!
//! **Traversal, front to back.** At an interior node the ray's interval
//! `[t0, t1]` in the node is cut at `t_split = (p − O_a)/D_a`: the child on
//! the origin's side (the *near* child) gets `[t0, t_split]`, the far child
//! `[t_split, t1]`. If `t_split` lies outside `[t0, t1]` (or behind the
//! origin) only one child is visited. The far child waits on a stack. A hit
//! found in a leaf whose interval ends at `t1` is the nearest as soon as
//! `t_hit ≤ t1`, because every node still on the stack lies beyond it.
//!
//! **Special cases.** A ray parallel to the split plane (`D_a = 0`) would
//! give `t_split = (p − O_a)·∞`, NaN when the origin lies in the plane;
//! instead it visits only the child on its side. A triangle goes left if
//! its bounds reach `≤ p` and right if they reach `≥ p`, so a triangle
//! lying in the split plane, or touching it, is in both children, and a ray
//! travelling in the plane may take either.

use crate::aabb::{Aabb, Bounded, gamma};
use crate::accel::{
    Accelerator, Nearest, PreparedRay, Primitive, PrimitiveHit, Stats, leaf_blocks,
};
use crate::ray::Ray;
use crate::triangle::Triangle;

/// The number of candidate planes per axis and node, minus one: the node is cut into `32` bins.
pub const SPLIT_BINS: usize = 32;

/// The depth of the traversal stack; the maximum depth `8 + 1.3·log2 N` stays below it for any `u32` `N`.
const STACK_DEPTH: usize = 64;

/// A node becomes a leaf when this many cuts on its path cost more than the leaves they replace: `1`, none allowed.
///
/// pbrt allows 3, hoping that a cut which does not pay makes way for one
/// that does; on the teapot that doubled the nodes and the build time and
/// did not make tracing faster.
pub const MAX_BAD_REFINES: u32 = 1;

/// The cost model of the kd-tree's surface area heuristic (see the module doc).
///
/// ```
/// use raytrace::accel::kdtree::KdTreeConfig;
/// let config = KdTreeConfig::default();
/// assert_eq!(config.traversal_cost, 1.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KdTreeConfig {
    /// `C_t`: the cost of one traversal step (an interior node).
    pub traversal_cost: f32,
    /// `C_i`: the cost of one ray-triangle test, in the same unit.
    pub intersection_cost: f32,
    /// `b`: the fraction of the cost saved when one side of a cut is empty, `0 ≤ b < 1`.
    pub empty_bonus: f32,
}

impl Default for KdTreeConfig {
    /// `C_t = 1`, `C_i = 1`, `b = 0.2`: the fastest to trace of the few tried on the teapot (`C_i` = 1 to 4).
    fn default() -> Self {
        KdTreeConfig {
            traversal_cost: 1.0,
            intersection_cost: 1.0,
            empty_bonus: 0.2,
        }
    }
}

/// One node, 8 bytes: an interior node (axis, split position, far child) or a leaf (a run of triangle ids).
#[derive(Clone, Copy, Debug)]
struct KdNode {
    /// Bits 0-1: the split axis (0, 1, 2) or 3 for a leaf. Bits 2-31: the
    /// interior node's *above* child (the *below* child is the next node),
    /// or the leaf's triangle count.
    word: u32,
    /// Interior: the split position's bits (`f32::to_bits`). Leaf: its first entry in `indices`.
    payload: u32,
}

const LEAF: u32 = 3;

/// One node seen from outside: a cut (the *below* child is the next node) or a leaf.
pub(crate) enum KdCut<'a> {
    Split {
        axis: usize,
        position: f32,
        above: u32,
    },
    Leaf(&'a [u32]),
}

impl KdNode {
    fn leaf(first: usize, count: usize) -> KdNode {
        KdNode {
            word: LEAF | ((count as u32) << 2),
            payload: first as u32,
        }
    }
}

/// The kd-tree (an axis-aligned BSP tree) built with the surface area heuristic.
///
/// ```
/// use raytrace::accel::{kdtree::KdTree, Accelerator, Stats};
/// use raytrace::{triangle::Triangle, Ray};
/// use glam::Vec3;
/// let tris = [
///     Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y),
///     Triangle::new(Vec3::new(5.0, 0.0, 0.0), Vec3::new(6.0, 0.0, 0.0), Vec3::new(5.0, 1.0, 0.0)),
/// ];
/// let tree = KdTree::new(&tris);
/// let mut stats = Stats::default();
/// let ray = Ray::new(Vec3::new(5.25, 0.25, 1.0), -Vec3::Z);
/// assert_eq!(tree.closest_hit(&ray, 0.0, f32::INFINITY, &mut stats).unwrap().primitive, 1);
/// ```
#[doc(alias = "BSP tree")]
#[doc(alias = "binary space partition")]
#[derive(Clone, Debug)]
pub struct KdTree<P = Triangle> {
    primitives: Vec<P>,
    bounds: Aabb,
    nodes: Vec<KdNode>,
    /// The primitive ids of all leaves, one leaf after the other.
    indices: Vec<u32>,
}

/// The builder's state: the cost model and the triangles' bounds.
struct Builder<'a> {
    config: KdTreeConfig,
    triangle_bounds: &'a [Aabb],
    max_depth: u32,
    nodes: Vec<KdNode>,
    indices: Vec<u32>,
}

/// The cheapest cut found for a node.
struct Split {
    axis: usize,
    position: f32,
    cost: f32,
}

impl<P: Primitive> KdTree<P> {
    /// Builds the tree with the default cost model, [`KdTreeConfig::default`].
    pub fn new(primitives: &[P]) -> KdTree<P> {
        KdTree::with_config(primitives, KdTreeConfig::default())
    }

    /// Builds the tree with the given cost model.
    pub fn with_config(primitives: &[P], config: KdTreeConfig) -> KdTree<P> {
        let triangle_bounds: Vec<Aabb> = primitives.iter().map(Bounded::bounds).collect();
        let bounds = triangle_bounds.iter().fold(Aabb::EMPTY, |b, &t| b.union(t));
        let mut builder = Builder {
            config,
            triangle_bounds: &triangle_bounds,
            max_depth: max_depth(primitives.len()),
            nodes: Vec::new(),
            indices: Vec::new(),
        };
        let all: Vec<u32> = (0..primitives.len() as u32).collect();
        builder.build(bounds, all, 0, 0);
        KdTree {
            primitives: primitives.to_vec(),
            bounds,
            nodes: builder.nodes,
            indices: builder.indices,
        }
    }

    /// The number of nodes, interior and leaves.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Node `index`: a cut, or a leaf's primitive ids (what [`BspTree::from`](super::bsp::BspTree) reads).
    pub(crate) fn cut(&self, index: usize) -> KdCut<'_> {
        let n = self.nodes[index];
        let axis = (n.word & 3) as usize;
        if axis as u32 == LEAF {
            let first = n.payload as usize;
            KdCut::Leaf(&self.indices[first..first + (n.word >> 2) as usize])
        } else {
            KdCut::Split {
                axis,
                position: f32::from_bits(n.payload),
                above: n.word >> 2,
            }
        }
    }

    /// The primitives, as the leaves' ids number them.
    pub(crate) fn primitives(&self) -> &[P] {
        &self.primitives
    }

    /// The box around every primitive: the root's cell.
    pub(crate) fn bounds(&self) -> Aabb {
        self.bounds
    }

    /// Walks the leaves the ray passes through, front to back.
    ///
    /// `visit(leaf triangles, t_far)` tests a leaf's triangles and may
    /// lower `t_far` (the nearest hit so far); the walk ends when
    /// `t_far` lies inside the leaf's interval (`t_far ≤ t1`), or before
    /// the next node when `t_far < t0`. An any-hit query ends the walk by
    /// setting `t_far = −∞`.
    fn walk(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
        mut visit: impl FnMut(&[u32], &mut f32, &mut Stats),
    ) {
        let o = ray.origin;
        let d = ray.direction;
        let inv_d = d.recip();
        let Some((mut t0, mut t1)) = self.bounds.slab_interval(o, inv_d, t_min, t_max) else {
            return;
        };
        let mut t_far = t_max;
        let mut stack = [(0u32, 0.0f32, 0.0f32); STACK_DEPTH];
        let mut depth = 0;
        let mut node = 0u32;
        // Slack for the tests that drop a child, so rounding never drops one the ray touches.
        let slack = 1.0 + 4.0 * gamma(3);
        loop {
            if t_far < t0 {
                return;
            }
            stats.node_tests += 1;
            let n = self.nodes[node as usize];
            let axis = (n.word & 3) as usize;
            if axis as u32 == LEAF {
                let first = n.payload as usize;
                let count = (n.word >> 2) as usize;
                visit(&self.indices[first..first + count], &mut t_far, stats);
                if t_far <= t1 || depth == 0 {
                    return;
                }
                depth -= 1;
                (node, t0, t1) = stack[depth];
                continue;
            }
            let p = f32::from_bits(n.payload);
            let below = node + 1;
            let above = n.word >> 2;
            if d[axis] == 0.0 {
                // Parallel to the plane: stay on the origin's side (either, in the plane).
                node = if o[axis] <= p { below } else { above };
                continue;
            }
            let t_split = (p - o[axis]) * inv_d[axis];
            let below_first = o[axis] < p || (o[axis] == p && d[axis] < 0.0);
            let (near, far) = if below_first {
                (below, above)
            } else {
                (above, below)
            };
            if t_split > t1 * slack || t_split <= 0.0 {
                node = near;
            } else if t_split * slack < t0 {
                node = far;
            } else {
                stack[depth] = (far, t_split, t1);
                depth += 1;
                node = near;
                t1 = t_split;
            }
        }
    }
}

/// The kd-tree's maximum depth, `round(8 + 1.3·log2 N)` (pbrt's rule).
///
/// ```
/// assert_eq!(raytrace::accel::kdtree::max_depth(65_536), 29);
/// ```
pub fn max_depth(triangle_count: usize) -> u32 {
    (8.0 + 1.3 * (triangle_count.max(1) as f32).log2()).round() as u32
}

impl Builder<'_> {
    /// Builds the subtree of `ids` in `bounds` at `depth`; its root is the next node pushed.
    fn build(&mut self, bounds: Aabb, ids: Vec<u32>, depth: u32, bad_refines: u32) {
        let n = ids.len();
        let leaf_cost = self.config.intersection_cost * n as f32;
        let split = if n <= 1 || depth >= self.max_depth {
            None
        } else {
            self.best_split(&bounds, &ids)
        };
        let Some(split) = split else {
            self.push_leaf(&ids);
            return;
        };
        let bad_refines = bad_refines + u32::from(split.cost >= leaf_cost);
        if (split.cost > 4.0 * leaf_cost && n < 16) || bad_refines >= MAX_BAD_REFINES {
            self.push_leaf(&ids);
            return;
        }
        let (axis, p) = (split.axis, split.position);
        let mut below = Vec::new();
        let mut above = Vec::new();
        for &id in &ids {
            let b = self.triangle_bounds[id as usize];
            // The triangle's bounds clipped to the node.
            if b.min[axis].max(bounds.min[axis]) <= p {
                below.push(id);
            }
            if b.max[axis].min(bounds.max[axis]) >= p {
                above.push(id);
            }
        }
        if below.len() == n && above.len() == n {
            self.push_leaf(&ids);
            return;
        }
        drop(ids);
        let me = self.nodes.len();
        self.nodes.push(KdNode {
            word: axis as u32,
            payload: p.to_bits(),
        });
        let (mut below_box, mut above_box) = (bounds, bounds);
        below_box.max[axis] = p;
        above_box.min[axis] = p;
        self.build(below_box, below, depth + 1, bad_refines);
        let above_index = self.nodes.len() as u32;
        self.nodes[me].word = axis as u32 | (above_index << 2);
        self.build(above_box, above, depth + 1, bad_refines);
    }

    fn push_leaf(&mut self, ids: &[u32]) {
        self.nodes.push(KdNode::leaf(self.indices.len(), ids.len()));
        self.indices.extend_from_slice(ids);
    }

    /// The cheapest of the `SPLIT_BINS − 1` evenly spaced planes on each axis, by the SAH.
    fn best_split(&self, bounds: &Aabb, ids: &[u32]) -> Option<Split> {
        let area = bounds.surface_area();
        if !(area > 0.0 && area.is_finite()) {
            return None;
        }
        let KdTreeConfig {
            traversal_cost,
            intersection_cost,
            empty_bonus,
        } = self.config;
        let extent = bounds.extent();
        let mut best: Option<Split> = None;
        for axis in 0..3 {
            if extent[axis].is_nan() || extent[axis] <= 0.0 {
                continue;
            }
            let scale = SPLIT_BINS as f32 / extent[axis];
            let bin = |x: f32| (((x - bounds.min[axis]) * scale) as usize).min(SPLIT_BINS - 1);
            let mut starts = [0u32; SPLIT_BINS];
            let mut ends = [0u32; SPLIT_BINS];
            for &id in ids {
                let b = self.triangle_bounds[id as usize];
                starts[bin(b.min[axis].max(bounds.min[axis]))] += 1;
                ends[bin(b.max[axis].min(bounds.max[axis]))] += 1;
            }
            // N_R(k) = triangles ending in bin k or above; N_L(k) = starting below k.
            let mut n_right: u32 = ends.iter().sum();
            let mut n_left = 0u32;
            let (a1, a2) = ((axis + 1) % 3, (axis + 2) % 3);
            let cap = 2.0 * extent[a1] * extent[a2];
            let ring = 2.0 * (extent[a1] + extent[a2]);
            for k in 1..SPLIT_BINS {
                n_left += starts[k - 1];
                n_right -= ends[k - 1];
                let position = bounds.min[axis] + k as f32 / scale;
                let below_len = position - bounds.min[axis];
                let above_len = bounds.max[axis] - position;
                let p_below = (cap + ring * below_len) / area;
                let p_above = (cap + ring * above_len) / area;
                let bonus = if n_left == 0 || n_right == 0 {
                    1.0 - empty_bonus
                } else {
                    1.0
                };
                let cost = traversal_cost
                    + intersection_cost
                        * bonus
                        * (p_below * n_left as f32 + p_above * n_right as f32);
                if best.as_ref().is_none_or(|b| cost < b.cost) {
                    best = Some(Split {
                        axis,
                        position,
                        cost,
                    });
                }
            }
        }
        best
    }
}

impl<P: Primitive> Accelerator<P> for KdTree<P> {
    fn name(&self) -> String {
        "kdtree".into()
    }

    fn closest_hit(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
    ) -> Option<PrimitiveHit> {
        let prepared = PreparedRay::new(ray);
        let mut nearest = Nearest::new(t_max);
        self.walk(ray, t_min, t_max, stats, |ids, t_far, stats| {
            for &id in ids {
                stats.primitive_tests += 1;
                let limit = nearest.test_limit();
                if let Some(t) = self.primitives[id as usize].intersect_t(&prepared, t_min, limit) {
                    nearest.offer(t, id);
                }
            }
            *t_far = nearest.box_limit();
        });
        nearest.hit()
    }

    fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32, stats: &mut Stats) -> bool {
        let prepared = PreparedRay::new(ray);
        let mut found = false;
        self.walk(ray, t_min, t_max, stats, |ids, t_far, stats| {
            if leaf_blocks(
                &self.primitives,
                ids.iter().copied(),
                &prepared,
                t_min,
                t_max,
                stats,
            ) {
                found = true;
                *t_far = f32::NEG_INFINITY;
            }
        });
        found
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of_val(self.nodes.as_slice())
            + std::mem::size_of_val(self.indices.as_slice())
            + std::mem::size_of_val(self.primitives.as_slice())
            + std::mem::size_of::<Self>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    fn quad_in_plane_x(x: f32, y: f32) -> [Triangle; 2] {
        let a = Vec3::new(x, y, 0.0);
        let b = Vec3::new(x, y + 1.0, 0.0);
        let c = Vec3::new(x, y + 1.0, 1.0);
        let d = Vec3::new(x, y, 1.0);
        [Triangle::new(a, b, c), Triangle::new(a, c, d)]
    }

    /// Triangles in the planes x = 0, 1, 2, ...: the cuts fall exactly in them.
    fn slices() -> Vec<Triangle> {
        (0..16)
            .flat_map(|k| quad_in_plane_x(k as f32, (k % 3) as f32))
            .collect()
    }

    #[test]
    fn the_tree_cuts_the_scene_into_more_than_one_leaf() {
        let tree = KdTree::new(&slices());
        assert!(tree.node_count() > 3);
    }

    #[test]
    fn a_ray_travelling_in_a_split_plane_finds_the_triangle_lying_in_it() {
        let tris = slices();
        let tree = KdTree::new(&tris);
        // In the plane x = 5, along +y, through that quad's edge-on triangles:
        // they are edge-on, so a miss; the brute force agrees.
        for x in [4.0f32, 5.0, 6.0] {
            let ray = Ray::new(Vec3::new(x, -1.0, 0.5), Vec3::Y);
            let mut s = Stats::default();
            let brute = crate::accel::BruteForce::new(&tris).closest_hit(&ray, 0.0, 99.0, &mut s);
            let kd = tree.closest_hit(&ray, 0.0, 99.0, &mut s);
            assert_eq!(brute.map(|h| h.t), kd.map(|h| h.t));
        }
        // Across the planes along +x, at a height every quad covers.
        let ray = Ray::new(Vec3::new(-1.0, 1.0, 0.5), Vec3::X);
        let mut s = Stats::default();
        let hit = tree.closest_hit(&ray, 0.0, 99.0, &mut s).unwrap();
        assert_eq!(hit.t, 1.0);
    }

    #[test]
    fn a_ray_parallel_to_every_split_plane_gives_no_nan_and_the_right_hit() {
        let tris = slices();
        let tree = KdTree::new(&tris);
        // Along −z, starting exactly in the plane x = 3 and on y = 1.
        let ray = Ray::new(Vec3::new(3.0, 1.0, 5.0), -Vec3::Z);
        let mut s = Stats::default();
        let brute = crate::accel::BruteForce::new(&tris).closest_hit(&ray, 0.0, 99.0, &mut s);
        let kd = tree.closest_hit(&ray, 0.0, 99.0, &mut s);
        assert_eq!(brute.map(|h| h.t), kd.map(|h| h.t));
    }
}
