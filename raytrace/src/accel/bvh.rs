//! Bounding volume hierarchies of axis-aligned boxes: the median split and the surface area heuristic.
//!
//! A *bounding volume hierarchy* (BVH) is a binary tree of boxes over the
//! primitives (triangles, spheres, ...): the root's box holds them all, each
//! interior node's two children hold a partition of its primitives, and a
//! leaf holds a short run of primitives. A ray that misses a node's box
//! skips its whole subtree. How the primitives are split decides how good
//! the tree is:
//!
//! - [`Split::Median`]: split at the median centroid along the axis where the
//!   centroids spread widest. Balanced, fast to build, blind to the
//!   geometry: one huge triangle and many small ones are halved alike.
//! - [`Split::SurfaceAreaHeuristic`] (Goldsmith and Salmon 1987, MacDonald
//!   and Booth 1990): a ray that meets a box meets a child box `B` inside it
//!   with probability `A(B)/A(parent)` (for uniformly distributed rays; `A`
//!   is the surface area), so the expected cost of a split into `L` and `R`
//!   is
//!
//!   `C = C_trav + (A(L)·N_L + A(R)·N_R)/A(parent)·C_isect`,
//!
//!   against `N·C_isect` for a leaf. The build sorts the centroids into
//!   [`SAH_BINS`] bins per axis (binned SAH, Wald 2007), evaluates `C` at
//!   every bin boundary, takes the cheapest, and makes a leaf when no split
//!   beats it.
//!
//! Both trees are *flattened* into one array of 32-byte nodes (a box and two
//! integers) in which the two children of a node are adjacent and start at
//! an even index, so a node's two children share one 64-byte cache line and
//! one fetch. For the traversal each pair of siblings is then stored
//! transposed, as one 64-byte `Pair`: per axis, one SIMD register holds
//! both children's faces, so both boxes are slab-tested in a handful of
//! vector instructions. Primitives are copied into leaf order, so a leaf's
//! primitives are contiguous too.
//!
//! Traversal ([`Bvh::closest_hit`]) is ordered: at an interior node both
//! children's boxes are slab-tested, the nearer child is visited next and the
//! farther one is pushed on a stack, and a box whose entry `t` lies beyond
//! the nearest hit so far is skipped. The ray's inverse direction and the
//! ray-dependent part of the watertight triangle test (the axis permutation
//! and the shear) are computed once per ray. The triangle test is
//! bit-for-bit [`Triangle::intersect_watertight`] (a unit test checks it),
//! so the hierarchy finds exactly the triangles brute force finds.

use super::{Accelerator, Nearest, PreparedRay, Primitive, PrimitiveHit, Stats};
use crate::aabb::{Aabb, Bounded, gamma};
use crate::ray::Ray;
use crate::triangle::Triangle;
use glam::{Vec3, Vec3A, Vec4, Vec4Swizzles};

/// How a node's triangles are split between its two children.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Split {
    /// At the median centroid along the axis of widest centroid spread; leaves of at most [`MEDIAN_LEAF_TRIANGLES`].
    Median,
    /// At the cheapest of [`SAH_BINS`] bin boundaries per axis by the surface area heuristic.
    #[doc(alias = "SAH")]
    SurfaceAreaHeuristic,
}

/// The largest leaf of a median-split tree, `4`.
pub const MEDIAN_LEAF_TRIANGLES: usize = 4;

/// The largest leaf the surface area heuristic may choose, `8`: above it a node is always split.
pub const SAH_MAX_LEAF_TRIANGLES: usize = 8;

/// The number of bins per axis of the binned SAH build, `16`.
pub const SAH_BINS: usize = 16;

/// `C_trav / C_isect`: what a box test costs in triangle tests, in the SAH cost model.
///
/// `1/2`: two children's slab tests cost about one watertight triangle test
/// here (measured with `examples/primary_rays.rs`).
pub const SAH_TRAVERSAL_COST: f32 = 0.5;

/// Below this depth the SAH build may split unevenly; deeper nodes are split at the median.
///
/// A limit on the tree's depth (so the traversal stack has a fixed size)
/// that pathological inputs (triangles of exponentially shrinking size)
/// could otherwise exceed. Median splits halve the count, so the depth is at
/// most `MAX_SAH_DEPTH + log2(n)`.
pub const MAX_SAH_DEPTH: usize = 64;

/// The traversal stack's size: deeper than any tree the build makes (`MAX_SAH_DEPTH + 32`).
pub(crate) const STACK_SIZE: usize = MAX_SAH_DEPTH + 40;

/// The stack size used for trees at most this deep (nearly all): clearing 256 bytes per ray instead of 832 is measurably cheaper.
const SHORT_STACK_SIZE: usize = 32;

/// One node of a flattened hierarchy: its box and either two children or a run of triangles. 32 bytes.
///
/// `count == 0`: an interior node whose children are `first` and `first + 1`.
/// `count > 0`: a leaf of the triangles `first .. first + count` (in leaf order).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct Node {
    /// The box's smallest x, y, z.
    pub(crate) min: [f32; 3],
    /// First child (interior) or first triangle (leaf).
    pub(crate) first: u32,
    /// The box's largest x, y, z.
    pub(crate) max: [f32; 3],
    /// Number of triangles; 0 for an interior node.
    pub(crate) count: u32,
}

impl Node {
    const UNUSED: Node = Node {
        min: [0.0; 3],
        first: 0,
        max: [0.0; 3],
        count: 0,
    };

    fn set_bounds(&mut self, b: Aabb) {
        self.min = b.min.to_array();
        self.max = b.max.to_array();
    }

    fn bounds(&self) -> Aabb {
        Aabb {
            min: Vec3::from_array(self.min),
            max: Vec3::from_array(self.max),
        }
    }
}

/// Two sibling nodes (`2p` and `2p + 1`) as the traversal reads them: both boxes in SIMD lanes, and both nodes' `first` and `count`. 64 bytes.
///
/// Per axis, the lanes are `[min of 2p, min of 2p + 1, max of 2p, max of 2p + 1]`,
/// so one `subps`/`mulps` pair gives all four slab `t`s of an axis.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
pub(crate) struct Pair {
    x: Vec4,
    y: Vec4,
    z: Vec4,
    first: [u32; 2],
    count: [u32; 2],
}

impl Pair {
    fn new(a: &Node, b: &Node) -> Pair {
        let lanes = |k: usize| Vec4::new(a.min[k], b.min[k], a.max[k], b.max[k]);
        Pair {
            x: lanes(0),
            y: lanes(1),
            z: lanes(2),
            first: [a.first, b.first],
            count: [a.count, b.count],
        }
    }

    /// The box of node `2p + lane`.
    fn bounds(&self, lane: usize) -> Aabb {
        Aabb {
            min: Vec3::new(self.x[lane], self.y[lane], self.z[lane]),
            max: Vec3::new(self.x[lane + 2], self.y[lane + 2], self.z[lane + 2]),
        }
    }
}

/// A hierarchy's topology: the flattened nodes and the triangle indices in leaf order.
///
/// Node 0 is the root; node 1 is unused, so that every pair of siblings
/// starts at an even index (one cache line). Children follow their parent.
#[derive(Clone, Debug, Default)]
pub(crate) struct Hierarchy {
    pub(crate) nodes: Vec<Node>,
    pub(crate) order: Vec<u32>,
}

/// Builds the hierarchy over the triangles' boxes (empty for no triangles).
pub(crate) fn build_hierarchy(bounds: &[Aabb], split: Split) -> Hierarchy {
    if bounds.is_empty() {
        return Hierarchy::default();
    }
    let centroids: Vec<Vec3> = bounds.iter().map(Aabb::centre).collect();
    let mut order: Vec<u32> = (0..bounds.len() as u32).collect();
    let mut nodes = Vec::with_capacity(2 * bounds.len() + 2);
    nodes.push(Node::UNUSED);
    nodes.push(Node::UNUSED);
    let mut builder = Builder {
        bounds,
        centroids: &centroids,
        nodes: &mut nodes,
        split,
    };
    builder.build(0, &mut order, 0, 0);
    nodes.shrink_to_fit();
    Hierarchy { nodes, order }
}

struct Builder<'a> {
    bounds: &'a [Aabb],
    centroids: &'a [Vec3],
    nodes: &'a mut Vec<Node>,
    split: Split,
}

/// One SAH bin: the triangles whose centroids fall in it.
#[derive(Clone, Copy)]
struct Bin {
    bounds: Aabb,
    count: u32,
}

impl Builder<'_> {
    /// Fills node `index` with the triangles `order` (which start at `first` in leaf order).
    fn build(&mut self, index: usize, order: &mut [u32], first: u32, depth: usize) {
        let node_bounds = order
            .iter()
            .fold(Aabb::EMPTY, |b, &t| b.union(self.bounds[t as usize]));
        self.nodes[index].set_bounds(node_bounds);
        let n = order.len();
        let make_leaf = |nodes: &mut Vec<Node>| {
            nodes[index].first = first;
            nodes[index].count = n as u32;
        };
        let centroid_bounds = order
            .iter()
            .fold(Aabb::EMPTY, |b, &t| b.grow(self.centroids[t as usize]));
        let mid = match self.split {
            Split::Median if n <= MEDIAN_LEAF_TRIANGLES => return make_leaf(self.nodes),
            Split::SurfaceAreaHeuristic if n == 1 => return make_leaf(self.nodes),
            Split::Median => self.median_split(order, centroid_bounds),
            Split::SurfaceAreaHeuristic if depth >= MAX_SAH_DEPTH => {
                self.median_split(order, centroid_bounds)
            }
            Split::SurfaceAreaHeuristic => {
                match self.sah_split(order, node_bounds, centroid_bounds) {
                    Some(mid) => mid,
                    None if n <= SAH_MAX_LEAF_TRIANGLES => return make_leaf(self.nodes),
                    None => self.median_split(order, centroid_bounds),
                }
            }
        };
        let left = self.nodes.len();
        self.nodes[index].first = left as u32;
        self.nodes[index].count = 0;
        self.nodes.push(Node::UNUSED);
        self.nodes.push(Node::UNUSED);
        let (low, high) = order.split_at_mut(mid);
        self.build(left, low, first, depth + 1);
        self.build(left + 1, high, first + mid as u32, depth + 1);
    }

    /// Puts the lower half of the centroids (along the widest axis) first; returns `n/2`.
    fn median_split(&self, order: &mut [u32], centroid_bounds: Aabb) -> usize {
        let axis = widest_axis(centroid_bounds.extent());
        let mid = order.len() / 2;
        let c = self.centroids;
        order.select_nth_unstable_by(mid, |&a, &b| {
            c[a as usize][axis].total_cmp(&c[b as usize][axis])
        });
        mid
    }

    /// The cheapest SAH split, partitioning `order` there; `None` if a leaf is cheaper (or no split separates anything).
    fn sah_split(
        &self,
        order: &mut [u32],
        node_bounds: Aabb,
        centroid_bounds: Aabb,
    ) -> Option<usize> {
        let n = order.len();
        let extent = centroid_bounds.extent();
        // (cost, axis, last bin of the left side)
        let mut best: Option<(f32, usize, usize)> = None;
        for axis in 0..3 {
            if extent[axis] <= 0.0 {
                continue;
            }
            let lo = centroid_bounds.min[axis];
            let scale = SAH_BINS as f32 / extent[axis];
            let mut bins = [Bin {
                bounds: Aabb::EMPTY,
                count: 0,
            }; SAH_BINS];
            for &t in order.iter() {
                let b = bin_index(self.centroids[t as usize][axis], lo, scale);
                bins[b].bounds = bins[b].bounds.union(self.bounds[t as usize]);
                bins[b].count += 1;
            }
            // Sweep from the right: area and count of bins k.. .
            let mut right_area = [0.0f32; SAH_BINS];
            let mut right_count = [0u32; SAH_BINS];
            let mut acc = Aabb::EMPTY;
            let mut count = 0;
            for k in (1..SAH_BINS).rev() {
                acc = acc.union(bins[k].bounds);
                count += bins[k].count;
                right_area[k] = acc.surface_area();
                right_count[k] = count;
            }
            let mut acc = Aabb::EMPTY;
            let mut count = 0;
            for k in 0..SAH_BINS - 1 {
                acc = acc.union(bins[k].bounds);
                count += bins[k].count;
                if count == 0 || right_count[k + 1] == 0 {
                    continue;
                }
                let cost = acc.surface_area() * count as f32
                    + right_area[k + 1] * right_count[k + 1] as f32;
                if best.is_none_or(|(c, _, _)| cost < c) {
                    best = Some((cost, axis, k));
                }
            }
        }
        let (cost, axis, last) = best?;
        let area = node_bounds.surface_area();
        let split_cost = SAH_TRAVERSAL_COST + cost / area;
        if n <= SAH_MAX_LEAF_TRIANGLES && split_cost >= n as f32 {
            return None;
        }
        let lo = centroid_bounds.min[axis];
        let scale = SAH_BINS as f32 / extent[axis];
        let c = self.centroids;
        let mid = partition(order, |t| bin_index(c[t as usize][axis], lo, scale) <= last);
        (mid > 0 && mid < n).then_some(mid)
    }
}

/// The bin of a centroid coordinate `x`: `⌊(x − lo)·scale⌋`, clamped to the last bin.
fn bin_index(x: f32, lo: f32, scale: f32) -> usize {
    (((x - lo) * scale) as usize).min(SAH_BINS - 1)
}

/// Moves the elements for which `left` holds to the front; returns how many there are.
fn partition(order: &mut [u32], left: impl Fn(u32) -> bool) -> usize {
    let mut mid = 0;
    for k in 0..order.len() {
        if left(order[k]) {
            order.swap(mid, k);
            mid += 1;
        }
    }
    mid
}

/// The axis (0, 1, 2) of the largest component.
fn widest_axis(e: Vec3) -> usize {
    if e.x >= e.y && e.x >= e.z {
        0
    } else if e.y >= e.z {
        1
    } else {
        2
    }
}

/// A bounding volume hierarchy of axis-aligned boxes over primitives (triangles by default), flattened into 32-byte nodes.
///
/// ```
/// use raytrace::accel::{Accelerator, Stats, bvh::{Bvh, Split}};
/// use raytrace::{triangle::Triangle, Ray};
/// use glam::Vec3;
/// let triangles: Vec<Triangle> = (0..100)
///     .map(|k| {
///         let z = -(k as f32);
///         Triangle::new(Vec3::new(-1.0, -1.0, z), Vec3::new(1.0, -1.0, z), Vec3::new(0.0, 1.0, z))
///     })
///     .collect();
/// let bvh = Bvh::new(&triangles, Split::SurfaceAreaHeuristic);
/// let mut stats = Stats::default();
/// let hit = bvh.closest_hit(&Ray::new(Vec3::new(0.0, 0.0, 5.5), -Vec3::Z), 0.0, f32::INFINITY, &mut stats).unwrap();
/// assert_eq!((hit.t, hit.primitive), (5.5, 0));
/// assert!(stats.primitive_tests < 20); // not 100
/// ```
#[doc(alias = "BVH")]
#[doc(alias = "bounding volume hierarchy")]
#[derive(Clone, Debug)]
pub struct Bvh<P = Triangle> {
    /// `pairs[p]`: the nodes `2p` and `2p + 1` (of the flattened hierarchy), as the traversal reads them.
    pairs: Vec<Pair>,
    /// The primitives, in leaf order.
    primitives: Vec<P>,
    /// `indices[k]`: the index (in the slice the tree was built from) of the `k`-th primitive in leaf order.
    indices: Vec<u32>,
    split: Split,
    /// The most edges from the root to a leaf: the traversal stack never holds more entries.
    depth: usize,
}

impl<P: Primitive> Bvh<P> {
    /// Builds the hierarchy over `primitives` with the given split rule.
    pub fn new(primitives: &[P], split: Split) -> Bvh<P> {
        let bounds: Vec<Aabb> = primitives.iter().map(Bounded::bounds).collect();
        let Hierarchy { nodes, order } = build_hierarchy(&bounds, split);
        let depth = tree_depth(&nodes);
        Bvh {
            pairs: nodes
                .chunks_exact(2)
                .map(|p| Pair::new(&p[0], &p[1]))
                .collect(),
            primitives: order
                .iter()
                .map(|&k| primitives[k as usize].clone())
                .collect(),
            indices: order,
            split,
            depth,
        }
    }

    /// The median-split tree ([`Split::Median`]).
    pub fn median(primitives: &[P]) -> Bvh<P> {
        Bvh::new(primitives, Split::Median)
    }

    /// The surface area heuristic's tree ([`Split::SurfaceAreaHeuristic`]).
    #[doc(alias = "SAH")]
    pub fn sah(primitives: &[P]) -> Bvh<P> {
        Bvh::new(primitives, Split::SurfaceAreaHeuristic)
    }

    /// The number of nodes (interior and leaves; the unused slot after the root not counted).
    pub fn node_count(&self) -> usize {
        (2 * self.pairs.len()).saturating_sub(1)
    }

    /// The number of leaves.
    pub fn leaf_count(&self) -> usize {
        self.nodes().filter(|n| n.count > 0).count()
    }

    /// The box of all the primitives ([`Aabb::EMPTY`] for none).
    pub fn bounds(&self) -> Aabb {
        self.pairs.first().map_or(Aabb::EMPTY, |p| p.bounds(0))
    }

    /// Node `k`, unpacked from its pair.
    fn node(&self, k: usize) -> Node {
        let (pair, lane) = (&self.pairs[k / 2], k % 2);
        let b = pair.bounds(lane);
        Node {
            min: b.min.to_array(),
            first: pair.first[lane],
            max: b.max.to_array(),
            count: pair.count[lane],
        }
    }

    /// All the nodes, in the flattened order (the unused slot 1 included).
    fn nodes(&self) -> impl Iterator<Item = Node> + '_ {
        (0..2 * self.pairs.len()).map(|k| self.node(k))
    }

    /// The traversal shared by [`Accelerator::closest_hit`] and [`Accelerator::any_hit`] (`ANY`: stop at the first hit).
    fn traverse<const ANY: bool>(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
    ) -> Option<PrimitiveHit> {
        if self.pairs.is_empty() {
            return None;
        }
        let slabs = SlabRay::new(ray);
        // One compiled loop per case: the common finite-`1/D` ray never checks for the rare axis-parallel one.
        // A short stack for the usual shallow tree: less to clear per ray.
        let short = self.depth <= SHORT_STACK_SIZE;
        match (slabs.finite, short) {
            (true, true) => {
                self.walk::<ANY, true, SHORT_STACK_SIZE>(ray, &slabs, t_min, t_max, stats)
            }
            (true, false) => self.walk::<ANY, true, STACK_SIZE>(ray, &slabs, t_min, t_max, stats),
            (false, _) => self.walk::<ANY, false, STACK_SIZE>(ray, &slabs, t_min, t_max, stats),
        }
    }

    /// [`Bvh::traverse`]'s loop, for rays whose `1/D` is finite (`FINITE`) or not.
    fn walk<const ANY: bool, const FINITE: bool, const STACK: usize>(
        &self,
        ray: &Ray,
        slabs: &SlabRay,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
    ) -> Option<PrimitiveHit> {
        let prepared = PreparedRay::new(ray);
        let mut node_tests = 1;
        let mut primitive_tests = 0;
        let mut nearest = Nearest::new(t_max);
        // Farther children still to visit, with the t at which the ray enters their box.
        let mut stack = [(0u32, 0.0f32); STACK];
        let mut top = 0;
        let mut current = 0usize;
        if slabs.enter::<FINITE>(&self.node(0), t_min, t_max).is_none() {
            stats.node_tests += node_tests;
            return None;
        }
        loop {
            let (first, count) = {
                let pair = &self.pairs[current / 2];
                (pair.first[current % 2], pair.count[current % 2])
            };
            if count == 0 {
                let left = first as usize;
                let [enter_a, enter_b] =
                    slabs.enter_pair::<FINITE>(&self.pairs[left / 2], t_min, nearest.box_limit());
                node_tests += 2;
                match (enter_a, enter_b) {
                    (Some(ta), Some(tb)) => {
                        let (near, far) = if ta <= tb {
                            (left, left + 1)
                        } else {
                            (left + 1, left)
                        };
                        // `max_fast`: neither t is NaN, so skip `f32::max`'s NaN handling.
                        stack[top] = (far as u32, max_fast(ta, tb));
                        top += 1;
                        current = near;
                        continue;
                    }
                    (Some(_), None) => {
                        current = left;
                        continue;
                    }
                    (None, Some(_)) => {
                        current = left + 1;
                        continue;
                    }
                    (None, None) => {}
                }
            } else {
                let run = first as usize..(first + count) as usize;
                primitive_tests += u64::from(count);
                for (k, primitive) in self.primitives[run.clone()].iter().enumerate() {
                    if let Some(t) = primitive.intersect_t(&prepared, t_min, nearest.test_limit()) {
                        nearest.offer(t, self.indices[run.start + k]);
                        if ANY {
                            // An occluder: count only the tests made so far.
                            primitive_tests -= (run.len() - k - 1) as u64;
                            break;
                        }
                    }
                }
                if ANY && nearest.hit().is_some() {
                    break;
                }
            }
            // Pop the next subtree whose box is still nearer than the nearest hit.
            let mut next = None;
            while top > 0 {
                top -= 1;
                let (candidate, t_enter) = stack[top];
                // Pushed before the nearest hit moved closer: skip the boxes now behind it.
                if t_enter <= nearest.box_limit() {
                    next = Some(candidate as usize);
                    break;
                }
            }
            match next {
                Some(n) => current = n,
                None => break,
            }
        }
        stats.node_tests += node_tests;
        stats.primitive_tests += primitive_tests;
        nearest.hit()
    }
}

impl<P: Primitive> Accelerator<P> for Bvh<P> {
    fn name(&self) -> String {
        match self.split {
            Split::Median => "bvh_median".into(),
            Split::SurfaceAreaHeuristic => "bvh_sah".into(),
        }
    }

    fn closest_hit(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
    ) -> Option<PrimitiveHit> {
        self.traverse::<false>(ray, t_min, t_max, stats)
    }

    fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32, stats: &mut Stats) -> bool {
        self.traverse::<true>(ray, t_min, t_max, stats).is_some()
    }

    fn memory_bytes(&self) -> usize {
        self.pairs.len() * size_of::<Pair>()
            + std::mem::size_of_val(self.primitives.as_slice())
            + self.indices.len() * size_of::<u32>()
    }
}

/// The most edges on a path from the root to a leaf (0 for a lone leaf or no tree).
fn tree_depth(nodes: &[Node]) -> usize {
    let mut deepest = 0;
    let mut pending = vec![(0usize, 0usize)];
    while let Some((index, depth)) = pending.pop() {
        let Some(node) = nodes.get(index) else { break };
        deepest = deepest.max(depth);
        if node.count == 0 {
            let first = node.first as usize;
            pending.push((first, depth + 1));
            pending.push((first + 1, depth + 1));
        }
    }
    deepest
}

/// `a < b ? a : b`: one `minss`; not NaN-safe (the slab test below avoids NaN).
#[inline(always)]
fn min_fast(a: f32, b: f32) -> f32 {
    if a < b { a } else { b }
}

/// `a > b ? a : b`: one `maxss`.
#[inline(always)]
fn max_fast(a: f32, b: f32) -> f32 {
    if a > b { a } else { b }
}

/// The ray as the slab test needs it: origin and `1/D`, as SIMD vectors.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SlabRay {
    origin: Vec3A,
    inv: Vec3A,
    /// Each origin and `1/D` component in all four lanes, for [`SlabRay::enter_pair`].
    origin4: [Vec4; 3],
    inv4: [Vec4; 3],
    /// True when every `1/D` component is finite: no `0·∞` can occur.
    finite: bool,
}

/// `1 + 2γ₃`: how much the slab test enlarges a box's exit `t`, so rounding never loses a ray through an edge (pbrt §6.8.2).
fn exit_enlargement() -> f32 {
    1.0 + 2.0 * gamma(3)
}

impl SlabRay {
    pub(crate) fn new(ray: &Ray) -> SlabRay {
        let inv = ray.direction.recip();
        SlabRay {
            origin: ray.origin.into(),
            inv: inv.into(),
            origin4: ray.origin.to_array().map(Vec4::splat),
            inv4: inv.to_array().map(Vec4::splat),
            finite: inv.is_finite(),
        }
    }

    /// The `t` at which the ray enters the node's box within `(t_min, t_max)`, or `None`.
    ///
    /// Exactly [`Aabb::slab_test`]'s answer. `FINITE` (every `1/D` finite,
    /// checked once per ray) means no NaN can arise, and all three axes are
    /// done at once in SIMD lanes. A ray parallel to an axis (`1/D = ±∞`)
    /// takes [`Aabb::slab_test`]'s careful path.
    #[inline(always)]
    fn enter<const FINITE: bool>(&self, node: &Node, t_min: f32, t_max: f32) -> Option<f32> {
        if !FINITE {
            return node.bounds().slab_test(
                Vec3::from(self.origin),
                Vec3::from(self.inv),
                t_min,
                t_max,
            );
        }
        // The three axes in one SIMD register each: a few `subps`/`mulps` instead of scalar code per axis.
        let t0 = (Vec3A::from_array(node.min) - self.origin) * self.inv;
        let t1 = (Vec3A::from_array(node.max) - self.origin) * self.inv;
        // Ordering by value equals ordering by the direction's sign (a node's
        // box is never empty, `(x − o)·inv` is monotone in `x`), and costs no select.
        let near = t0.min(t1);
        let far = t0.max(t1) * exit_enlargement();
        let t_enter = max_fast(near.max_element(), t_min);
        let t_exit = min_fast(far.min_element(), t_max);
        (t_enter <= t_exit).then_some(t_enter)
    }

    /// [`SlabRay::enter`] for both nodes of a pair at once.
    #[inline(always)]
    fn enter_pair<const FINITE: bool>(
        &self,
        pair: &Pair,
        t_min: f32,
        t_max: f32,
    ) -> [Option<f32>; 2] {
        if !FINITE {
            return [0, 1].map(|lane| {
                pair.bounds(lane).slab_test(
                    Vec3::from(self.origin),
                    Vec3::from(self.inv),
                    t_min,
                    t_max,
                )
            });
        }
        // One axis per SIMD register, both children side by side: 3 `subps` + 3 `mulps` give all 12 slab `t`s.
        let [x, y, z] = [pair.x, pair.y, pair.z];
        let tx = (x - self.origin4[0]) * self.inv4[0];
        let ty = (y - self.origin4[1]) * self.inv4[1];
        let tz = (z - self.origin4[2]) * self.inv4[2];
        // Swapping the halves (`zwxy`) puts each child's min-face `t` beside its max-face `t`;
        // ordering by value is ordering by sign, as in `enter`. Lanes 0 and 1 are the two children.
        let near = tx
            .min(tx.zwxy())
            .max(ty.min(ty.zwxy()))
            .max(tz.min(tz.zwxy()));
        let far = tx
            .max(tx.zwxy())
            .min(ty.max(ty.zwxy()))
            .min(tz.max(tz.zwxy()));
        let t_enter = near.max(Vec4::splat(t_min));
        // `min(a·g, b·g) = min(a, b)·g` exactly (rounding is monotone), so one `mulps` enlarges all exits.
        let t_exit = (far * exit_enlargement()).min(Vec4::splat(t_max));
        let inside = t_enter.cmple(t_exit).bitmask();
        let t = t_enter.to_array();
        [
            (inside & 1 != 0).then_some(t[0]),
            (inside & 2 != 0).then_some(t[1]),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lighting::random::SplitMix64;

    fn random_point(rng: &mut SplitMix64, scale: f32) -> Vec3 {
        Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 2.0 * scale - scale
    }

    #[test]
    fn the_fast_slab_test_agrees_with_the_careful_one() {
        let mut rng = SplitMix64::new(11);
        for _ in 0..20_000 {
            let b = Aabb::EMPTY
                .grow(random_point(&mut rng, 1.0))
                .grow(random_point(&mut rng, 1.0));
            let mut node = Node::UNUSED;
            node.set_bounds(b);
            let origin = random_point(&mut rng, 3.0);
            let ray = Ray::new(origin, random_point(&mut rng, 1.0).normalize());
            let slabs = SlabRay::new(&ray);
            assert!(slabs.finite);
            assert_eq!(
                slabs.enter::<true>(&node, 0.0, 10.0),
                b.slab_test(ray.origin, ray.direction.recip(), 0.0, 10.0)
            );
        }
    }

    #[test]
    fn the_pair_slab_test_agrees_with_the_single_one() {
        let mut rng = SplitMix64::new(13);
        for _ in 0..20_000 {
            let mut nodes = [Node::UNUSED; 2];
            for node in &mut nodes {
                node.set_bounds(
                    Aabb::EMPTY
                        .grow(random_point(&mut rng, 1.0))
                        .grow(random_point(&mut rng, 1.0)),
                );
            }
            let pair = Pair::new(&nodes[0], &nodes[1]);
            let origin = random_point(&mut rng, 3.0);
            let ray = Ray::new(origin, random_point(&mut rng, 1.0).normalize());
            let slabs = SlabRay::new(&ray);
            let t_max = 10.0 * rng.next_f32();
            let single = nodes.map(|n| slabs.enter::<true>(&n, 0.0, t_max));
            assert_eq!(slabs.enter_pair::<true>(&pair, 0.0, t_max), single);
            assert_eq!(slabs.enter_pair::<false>(&pair, 0.0, t_max), single);
        }
    }

    #[test]
    fn nodes_are_32_bytes_and_siblings_share_a_cache_line() {
        assert_eq!(size_of::<Node>(), 32);
        let mut rng = SplitMix64::new(3);
        let triangles: Vec<Triangle> = (0..500)
            .map(|_| {
                let p = random_point(&mut rng, 10.0);
                Triangle::new(p, p + Vec3::X, p + Vec3::Y)
            })
            .collect();
        for split in [Split::Median, Split::SurfaceAreaHeuristic] {
            let bvh = Bvh::new(&triangles, split);
            for node in bvh.nodes().filter(|n| n.count == 0) {
                assert_eq!(node.first % 2, 0);
            }
            let mut leaves: Vec<u32> = bvh.indices.clone();
            leaves.sort_unstable();
            assert_eq!(leaves, (0..500).collect::<Vec<u32>>());
        }
    }

    #[test]
    fn every_node_box_contains_its_childrens_boxes() {
        let mut rng = SplitMix64::new(5);
        let triangles: Vec<Triangle> = (0..300)
            .map(|_| {
                Triangle::new(
                    random_point(&mut rng, 5.0),
                    random_point(&mut rng, 5.0),
                    random_point(&mut rng, 5.0),
                )
            })
            .collect();
        let bvh = Bvh::sah(&triangles);
        for node in bvh.nodes().filter(|n| n.count == 0 && n.first > 0) {
            let b = node.bounds();
            for child in [
                bvh.node(node.first as usize),
                bvh.node(node.first as usize + 1),
            ] {
                assert_eq!(b.union(child.bounds()), b);
            }
        }
        for node in bvh.nodes().filter(|n| n.count > 0) {
            for tri in &bvh.primitives[node.first as usize..(node.first + node.count) as usize] {
                assert_eq!(node.bounds().union(tri.bounds()), node.bounds());
            }
        }
    }
}
