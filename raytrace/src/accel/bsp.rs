//! The BSP tree of section 5.3.5 with arbitrary splitting planes: an auto-partition of the triangles.
//!
//! A binary space partition cuts space in two by a plane `n·x = d`, and
//! each half again, down to leaves that list the primitives overlapping
//! them. The [`kdtree`](super::kdtree) restricts the planes to the three
//! axes; here a plane may face any way. The planes are taken from the
//! scene itself, as in the classic BSP trees of hidden-surface removal: an
//! *auto-partition* cuts each node by the plane of one of its own
//! triangles.
//!
//! **Which triangle's plane.** Up to [`BspConfig::candidates`] of the
//! node's triangles, evenly spaced through its list, are tried. Each one's
//! plane sends every primitive of the node *behind* it (`n·x ≤ d`), *in
//! front* (`n·x ≥ d`), or both (it straddles the plane, or lies in it: the
//! candidate triangle itself is in both). The builder keeps the plane whose
//! larger side holds the fewest primitives (`max(N_back, N_front)`, which
//! counts a straddler on both sides and so penalises cutting many), and
//! accepts it only if both sides are smaller than the node.
//!
//! **Where an auto-partition cannot cut.** Every face of a convex piece
//! (a sphere, a box) has all the others behind its plane: no triangle's
//! plane separates anything, and a pure auto-partition ends in one leaf of
//! every triangle, brute force. Where that happens the node is cut by the
//! axis-aligned plane through the median of its primitives' box centres
//! (on the axis where that separates best): the kd-tree's kind of cut,
//! unless [`BspConfig::axis_fallback`] is off (the test
//! `an_auto_partition_of_a_convex_mesh_cannot_cut_it_and_axis_planes_can`
//! shows both). Spheres have no plane of their own, so a scene of spheres
//! is cut by axis planes only.
//!
//! **The kd-tree is the special case.** A kd-tree's node is a BSP node
//! whose normal is an axis: [`BspTree::from`] a [`KdTree`] keeps its cuts
//! and leaves and answers every ray the same.
//!
//! **Traversal, front to back.** The ray's interval `[t0, t1]` in a node
//! is compared with the plane through the signed distances
//! `s(t) = n·(O + tD) − d` at its two ends (linear in `t`). If both ends
//! are on one side, only that child is visited; otherwise the child the
//! ray leaves (behind if `n·D > 0`, in front if `n·D < 0`) gets `[t0, t_c]`
//! and the other `[t_c, t1]`, where the ray crosses the plane at
//! `t_c = t0 − s(t0)/(n·D)`. Both distances are
//! computed in `f32` with a bound on their rounding error, and each
//! decision is taken so that rounding can only add a child, never drop one
//! the ray reaches; the interval ends at the crossing are moved outward by
//! the same bound. A node whose interval begins beyond the nearest hit so
//! far is skipped, so the walk ends soon after the first hit.

use crate::aabb::{Aabb, gamma};
use crate::accel::kdtree::{KdCut, KdTree, max_depth};
use crate::accel::{
    Accelerator, Nearest, PreparedRay, Primitive, PrimitiveHit, Stats, leaf_blocks,
};
use crate::ray::Ray;
use crate::triangle::Triangle;
use glam::Vec3;

/// The depth of the traversal stack: above the largest [`max_depth`] (50 for `u32::MAX` primitives).
const STACK_DEPTH: usize = 64;

/// How the tree is built.
///
/// ```
/// use raytrace::accel::bsp::BspConfig;
/// assert_eq!(BspConfig::default().candidates, 16);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BspConfig {
    /// How many of a node's triangles offer their plane as the cut.
    pub candidates: usize,
    /// A node of at most this many primitives is a leaf.
    pub max_leaf: usize,
    /// Whether a node that no triangle's plane separates is cut by an axis-aligned plane.
    pub axis_fallback: bool,
}

impl Default for BspConfig {
    /// 16 candidates, leaves of up to 4 primitives, axis planes where the auto-partition cannot cut.
    fn default() -> Self {
        BspConfig {
            candidates: 16,
            max_leaf: 4,
            axis_fallback: true,
        }
    }
}

/// One node: a cut by the plane `n·x = d` (the *back* child is the next node), or a leaf.
#[derive(Clone, Copy, Debug, PartialEq)]
enum BspNode {
    Cut {
        normal: Vec3,
        offset: f32,
        /// The index of the front child (`n·x ≥ d`).
        front: u32,
    },
    Leaf {
        /// The leaf's first entry in `indices`.
        first: u32,
        count: u32,
    },
}

/// The BSP tree with arbitrary planes (an auto-partition), over any bounded primitive.
///
/// ```
/// use raytrace::accel::{bsp::BspTree, Accelerator, Stats};
/// use raytrace::{triangle::Triangle, Ray};
/// use glam::Vec3;
/// // Two triangles in planes tilted against every axis.
/// let tilt = |x: f32| Triangle::new(Vec3::new(x, 0.0, 0.0), Vec3::new(x + 1.0, 1.0, 0.0), Vec3::new(x, 1.0, 1.0));
/// let tree = BspTree::new(&[tilt(0.0), tilt(3.0)]);
/// let ray = Ray::new(Vec3::new(3.3, 0.5, 5.0), -Vec3::Z);
/// assert_eq!(tree.closest_hit(&ray, 0.0, f32::INFINITY, &mut Stats::default()).unwrap().primitive, 1);
/// ```
#[doc(alias = "binary space partition")]
#[doc(alias = "auto-partition")]
#[derive(Clone, Debug)]
pub struct BspTree<P = Triangle> {
    primitives: Vec<P>,
    bounds: Aabb,
    nodes: Vec<BspNode>,
    /// The primitive ids of all leaves, one leaf after the other.
    indices: Vec<u32>,
}

/// A plane `n·x = d` offered as a node's cut, and how it divides the node.
#[derive(Clone, Copy, Debug)]
struct Cut {
    normal: Vec3,
    offset: f32,
    /// `max(N_back, N_front)`: the larger side, straddlers counted on both.
    larger_side: usize,
}

/// The builder's state.
struct Builder<'a, P> {
    config: BspConfig,
    primitives: &'a [P],
    centres: Vec<Vec3>,
    max_depth: u32,
    nodes: Vec<BspNode>,
    indices: Vec<u32>,
}

impl<P: Primitive> BspTree<P> {
    /// Builds the auto-partition with the default settings, [`BspConfig::default`].
    pub fn new(primitives: &[P]) -> BspTree<P> {
        BspTree::with_config(primitives, BspConfig::default())
    }

    /// Builds the tree with the given settings.
    pub fn with_config(primitives: &[P], config: BspConfig) -> BspTree<P> {
        let bounds = primitives
            .iter()
            .fold(Aabb::EMPTY, |b, p| b.union(p.bounds()));
        let mut builder = Builder {
            config,
            primitives,
            centres: primitives.iter().map(|p| p.bounds().centre()).collect(),
            max_depth: max_depth(primitives.len()),
            nodes: Vec::new(),
            indices: Vec::new(),
        };
        builder.build((0..primitives.len() as u32).collect(), 0);
        BspTree {
            primitives: primitives.to_vec(),
            bounds,
            nodes: builder.nodes,
            indices: builder.indices,
        }
    }

    /// The number of nodes, cuts and leaves.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The normals of the cutting planes, in node order.
    pub fn normals(&self) -> impl Iterator<Item = Vec3> + '_ {
        self.nodes.iter().filter_map(|node| match node {
            BspNode::Cut { normal, .. } => Some(*normal),
            BspNode::Leaf { .. } => None,
        })
    }

    /// Walks the leaves the ray passes through, front to back.
    ///
    /// `visit(leaf primitives)` tests a leaf's primitives and returns the
    /// `t` beyond which no node can hold a better answer (the nearest hit's
    /// box limit, or −∞ to stop an any-hit query).
    fn walk(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
        mut visit: impl FnMut(&[u32], &mut Stats) -> f32,
    ) {
        let (o, d) = (ray.origin, ray.direction);
        let Some((t0, t1)) = self.bounds.slab_interval(o, d.recip(), t_min, t_max) else {
            return;
        };
        let mut limit = t_max;
        let mut stack = [(0u32, 0.0f32, 0.0f32); STACK_DEPTH];
        stack[0] = (0, t0, t1);
        let mut depth = 1;
        while depth > 0 {
            depth -= 1;
            let (node, t0, t1) = stack[depth];
            if t0 > limit {
                continue;
            }
            stats.node_tests += 1;
            match self.nodes[node as usize] {
                BspNode::Leaf { first, count } => {
                    let ids = &self.indices[first as usize..(first + count) as usize];
                    limit = visit(ids, stats);
                }
                BspNode::Cut {
                    normal,
                    offset,
                    front,
                } => {
                    let back = node + 1;
                    // s(t) and a bound on its rounding: p = O + tD (2 roundings per
                    // component), n·p (3), − d (1); doubled for safety.
                    let side = |t: f32| {
                        let p = o + t * d;
                        let magnitude = normal.abs().dot(o.abs() + (t * d).abs()) + offset.abs();
                        (normal.dot(p) - offset, 2.0 * gamma(6) * magnitude)
                    };
                    let (s0, e0) = side(t0);
                    let (s1, e1) = side(t1);
                    let reaches_back = s0 - e0 <= 0.0 || s1 - e1 <= 0.0;
                    let reaches_front = s0 + e0 >= 0.0 || s1 + e1 >= 0.0;
                    let mut push = |child: u32, t0: f32, t1: f32| {
                        stack[depth] = (child, t0, t1);
                        depth += 1;
                    };
                    match (reaches_back, reaches_front) {
                        (true, false) => push(back, t0, t1),
                        (false, true) => push(front, t0, t1),
                        (false, false) => {} // NaN: a degenerate ray reaches nothing
                        (true, true) => {
                            // The ray passes from the near side to the far one as s(t) falls
                            // or rises: by the slope, not by s(t0), which is 0 for a ray
                            // starting in the plane (the conformance suite found it).
                            let slope = normal.dot(d);
                            let (near, far) = if slope < 0.0 {
                                (front, back)
                            } else {
                                (back, front)
                            };
                            // The crossing, moved outward by the distances' error over the slope.
                            let t_c = t0 - s0 / slope;
                            let margin = 2.0 * e0.max(e1) / slope.abs() + gamma(3) * t_c.abs();
                            let (near_end, far_start) = if t_c.is_finite() && margin.is_finite() {
                                ((t_c + margin).min(t1), (t_c - margin).max(t0))
                            } else {
                                (t1, t0) // parallel to the plane, or nearly: both whole
                            };
                            push(far, far_start, t1);
                            push(near, t0, near_end);
                        }
                    }
                }
            }
        }
    }
}

/// Converts a kd-tree into the BSP tree with the same cuts: each axis `a` and position `p` becomes the plane `e_a·x = p`.
impl<P: Primitive> From<&KdTree<P>> for BspTree<P> {
    fn from(kd: &KdTree<P>) -> BspTree<P> {
        let mut nodes = Vec::with_capacity(kd.node_count());
        let mut indices = Vec::new();
        for index in 0..kd.node_count() {
            nodes.push(match kd.cut(index) {
                KdCut::Split {
                    axis,
                    position,
                    above,
                } => {
                    let mut normal = Vec3::ZERO;
                    normal[axis] = 1.0;
                    BspNode::Cut {
                        normal,
                        offset: position,
                        front: above,
                    }
                }
                KdCut::Leaf(ids) => {
                    let first = indices.len() as u32;
                    indices.extend_from_slice(ids);
                    BspNode::Leaf {
                        first,
                        count: ids.len() as u32,
                    }
                }
            });
        }
        BspTree {
            primitives: kd.primitives().to_vec(),
            bounds: kd.bounds(),
            nodes,
            indices,
        }
    }
}

impl<P: Primitive> Builder<'_, P> {
    /// Builds the subtree of `ids` at `depth`; its root is the next node pushed.
    fn build(&mut self, ids: Vec<u32>, depth: u32) {
        let n = ids.len();
        let cut = if n <= self.config.max_leaf || depth >= self.max_depth {
            None
        } else {
            self.best_triangle_plane(&ids).or_else(|| {
                self.config
                    .axis_fallback
                    .then(|| self.best_axis_plane(&ids))
                    .flatten()
            })
        };
        let Some(cut) = cut else {
            self.nodes.push(BspNode::Leaf {
                first: self.indices.len() as u32,
                count: n as u32,
            });
            self.indices.extend_from_slice(&ids);
            return;
        };
        let (mut behind, mut in_front) = (Vec::new(), Vec::new());
        for &id in &ids {
            let (back, front) = self.sides(id, cut.normal, cut.offset);
            if back {
                behind.push(id);
            }
            if front {
                in_front.push(id);
            }
        }
        drop(ids);
        let me = self.nodes.len();
        self.nodes.push(BspNode::Cut {
            normal: cut.normal,
            offset: cut.offset,
            front: 0,
        });
        self.build(behind, depth + 1);
        let front_index = self.nodes.len() as u32;
        if let BspNode::Cut { front, .. } = &mut self.nodes[me] {
            *front = front_index;
        }
        self.build(in_front, depth + 1);
    }

    /// Whether primitive `id` reaches behind the plane (`n·x ≤ d`) and in front of it (`n·x ≥ d`).
    fn sides(&self, id: u32, normal: Vec3, offset: f32) -> (bool, bool) {
        let slab = self.primitives[id as usize].slab(normal);
        (slab.lo <= offset, slab.hi >= offset)
    }

    /// How a plane divides the node, if it separates it: both sides smaller than the node.
    fn evaluate(&self, ids: &[u32], normal: Vec3, offset: f32) -> Option<Cut> {
        let (mut back, mut front) = (0, 0);
        for &id in ids {
            let (b, f) = self.sides(id, normal, offset);
            back += usize::from(b);
            front += usize::from(f);
        }
        (back < ids.len() && front < ids.len()).then_some(Cut {
            normal,
            offset,
            larger_side: back.max(front),
        })
    }

    /// The auto-partition's cut: the best plane of up to `candidates` of the node's triangles.
    fn best_triangle_plane(&self, ids: &[u32]) -> Option<Cut> {
        let tries = self.config.candidates.min(ids.len());
        (0..tries)
            .filter_map(|k| {
                let primitive = &self.primitives[ids[k * ids.len() / tries] as usize];
                let normal = primitive.supporting_normal()?;
                let slab = primitive.slab(normal);
                self.evaluate(ids, normal, 0.5 * (slab.lo + slab.hi))
            })
            .min_by_key(|cut| cut.larger_side)
    }

    /// The fallback: the axis-aligned plane through the median box centre, on the axis that separates best.
    fn best_axis_plane(&self, ids: &[u32]) -> Option<Cut> {
        (0..3)
            .filter_map(|axis| {
                let mut along: Vec<f32> = ids
                    .iter()
                    .map(|&id| self.centres[id as usize][axis])
                    .collect();
                let middle = along.len() / 2;
                let (_, median, _) = along.select_nth_unstable_by(middle, f32::total_cmp);
                let mut normal = Vec3::ZERO;
                normal[axis] = 1.0;
                self.evaluate(ids, normal, *median)
            })
            .min_by_key(|cut| cut.larger_side)
    }
}

impl<P: Primitive> Accelerator<P> for BspTree<P> {
    fn name(&self) -> String {
        "bsp".into()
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
        self.walk(ray, t_min, t_max, stats, |ids, stats| {
            for &id in ids {
                stats.primitive_tests += 1;
                let limit = nearest.test_limit();
                if let Some(t) = self.primitives[id as usize].intersect_t(&prepared, t_min, limit) {
                    nearest.offer(t, id);
                }
            }
            nearest.box_limit()
        });
        nearest.hit()
    }

    fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32, stats: &mut Stats) -> bool {
        let prepared = PreparedRay::new(ray);
        let mut found = false;
        self.walk(ray, t_min, t_max, stats, |ids, stats| {
            if leaf_blocks(
                &self.primitives,
                ids.iter().copied(),
                &prepared,
                t_min,
                t_max,
                stats,
            ) {
                found = true;
                return f32::NEG_INFINITY;
            }
            t_max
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
    use crate::accel::BruteForce;
    use lighting::random::SplitMix64;

    /// An icosphere's triangles: a convex mesh.
    fn convex_sphere() -> Vec<Triangle> {
        let mesh = shading::sphere::icosphere(3);
        (0..mesh.triangle_count())
            .map(|t| {
                let [a, b, c] = mesh.triangle_positions(t);
                Triangle::new(a, b, c)
            })
            .collect()
    }

    fn rays_at_origin(n: usize) -> Vec<Ray> {
        let mut rng = SplitMix64::new(7);
        (0..n)
            .map(|_| {
                let mut r = || rng.next_f32() * 2.0 - 1.0;
                let from = Vec3::new(r(), r(), r()).normalize() * 3.0;
                let to = Vec3::new(r(), r(), r()) * 0.8;
                Ray::new(from, (to - from).normalize())
            })
            .collect()
    }

    #[test]
    fn an_auto_partition_of_a_convex_mesh_cannot_cut_it_and_axis_planes_can() {
        let triangles = convex_sphere();
        let pure = BspTree::with_config(
            &triangles,
            BspConfig {
                axis_fallback: false,
                ..BspConfig::default()
            },
        );
        let fallback = BspTree::new(&triangles);
        // Failure: every face's plane has all the others behind it, so one leaf holds them all.
        assert_eq!(pure.node_count(), 1);
        // Remedy: axis-aligned cuts where no face's plane separates.
        assert!(fallback.node_count() > 50, "{}", fallback.node_count());
        let (mut pure_stats, mut fallback_stats) = (Stats::default(), Stats::default());
        let brute = BruteForce::new(&triangles);
        for ray in rays_at_origin(200) {
            let expected = brute.closest_hit(&ray, 0.0, 10.0, &mut Stats::default());
            assert_eq!(pure.closest_hit(&ray, 0.0, 10.0, &mut pure_stats), expected);
            assert_eq!(
                fallback.closest_hit(&ray, 0.0, 10.0, &mut fallback_stats),
                expected
            );
        }
        assert_eq!(pure_stats.primitive_tests, 200 * triangles.len() as u64);
        assert!(
            fallback_stats.primitive_tests * 10 < pure_stats.primitive_tests,
            "{fallback_stats:?} against {pure_stats:?}"
        );
    }

    #[test]
    fn a_non_convex_scene_is_cut_by_planes_of_its_own_triangles() {
        // The teapot at 4 quads per patch: a fifth of the cuts are tilted triangle planes
        // (1,134 of 5,698); its patches are locally convex, so the rest are axis fallbacks.
        let triangles = crate::figures::primary_rays::mesh_triangles(
            &crate::figures::primary_rays::benchmark_teapot(4),
        );
        let tree = BspTree::new(&triangles);
        let normals: Vec<Vec3> = tree.normals().collect();
        let tilted = normals
            .iter()
            .filter(|n| n.abs().max_element() < 1.0 - 1e-6)
            .count();
        assert!(normals.len() > 100, "{} cuts", normals.len());
        assert!(tilted >= 1000, "{tilted} of {} tilted", normals.len());
    }

    #[test]
    fn the_kd_tree_is_the_bsp_tree_whose_normals_are_axes() {
        let triangles = convex_sphere();
        let kd = KdTree::new(&triangles);
        let bsp = BspTree::from(&kd);
        assert_eq!(bsp.node_count(), kd.node_count());
        assert!(bsp.normals().count() > 10);
        for normal in bsp.normals() {
            assert_eq!(normal.abs().max_element(), 1.0);
            assert_eq!(normal.abs().element_sum(), 1.0);
        }
        for ray in rays_at_origin(300) {
            let (mut a, mut b) = (Stats::default(), Stats::default());
            assert_eq!(
                bsp.closest_hit(&ray, 0.0, 10.0, &mut a),
                kd.closest_hit(&ray, 0.0, 10.0, &mut b)
            );
            assert_eq!(
                bsp.any_hit(&ray, 0.0, 10.0, &mut a),
                kd.any_hit(&ray, 0.0, 10.0, &mut b)
            );
        }
    }
}
