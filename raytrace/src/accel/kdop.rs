//! The chapter's "parallel 2n-hedra": Kay and Kajiya's slabs (k-DOPs) as the bounding volume of a hierarchy.
//!
//! A *slab* is the region between two parallel planes, `lo ≤ n·p ≤ hi`, for
//! a direction `n`. A box is the intersection of 3 slabs (n = x, y, z); Kay
//! and Kajiya (1986) bound objects more tightly with more slab directions,
//! a convex polyhedron of `2n` faces in `n` parallel pairs (a *discrete
//! oriented polytope*, k-DOP with `k = 2n`). The ray `O + t·D` is inside
//! slab `i` for `t` between
//!
//! `t₀ = (lo_i − n_i·O)/(n_i·D)` and `t₁ = (hi_i − n_i·O)/(n_i·D)`,
//!
//! and inside the polytope where it is inside every slab: the same
//! intersection of intervals as the box's slab test, with `n_i·O` and
//! `1/(n_i·D)` computed once per ray.
//!
//! [`KDopBvh<N>`] uses the first `N` of the 13 directions of
//! [`SLAB_DIRECTIONS`]: `N = 3` is the axis-aligned box, `N = 7` adds the 4
//! cube diagonals (a 14-DOP), `N = 13` adds the 6 edge directions (a
//! 26-DOP). The tree is the surface area heuristic's tree of boxes
//! ([`super::bvh::Split::SurfaceAreaHeuristic`]); only the bounding volume
//! of each node changes, so the counted node tests show what the tighter
//! volumes save, and what each test costs (`2N` planes instead of 6).
//!
//! A leaf's slabs come from its primitives' own extents along each direction
//! ([`Primitive::slab`]): a triangle's three vertices, a sphere's centre ± its
//! radius, or, for a primitive that says nothing more, the corners of its box.
//!
//! **Rounding.** For a diagonal direction `n·p` is a rounded sum, so a
//! triangle's vertex could fall just outside its own node's slab, and a ray
//! through that vertex miss the node. Every slab is therefore widened by a
//! bound on the rounding error of `n·v` at build time (`γ₃·Σ|n_k·v_k|`,
//! [`project`]) and of `n·O` per ray; the axis directions are exact and are
//! not widened.

use super::bvh::{Hierarchy, STACK_SIZE, Split, build_hierarchy};
use super::{Accelerator, Nearest, PreparedRay, Primitive, PrimitiveHit, Stats, project};
use crate::aabb::{Bounded, gamma};
use crate::ray::Ray;
use crate::triangle::Triangle;
use glam::Vec3;

/// The 13 slab directions: the 3 axes, the 4 cube diagonals, the 6 edge (face-diagonal) directions.
///
/// Not unit length: `t` does not depend on the scale of `n`, and with
/// components 0 and ±1 the products `n_k·p_k` are exact.
pub const SLAB_DIRECTIONS: [Vec3; 13] = [
    Vec3::new(1.0, 0.0, 0.0),
    Vec3::new(0.0, 1.0, 0.0),
    Vec3::new(0.0, 0.0, 1.0),
    Vec3::new(1.0, 1.0, 1.0),
    Vec3::new(1.0, 1.0, -1.0),
    Vec3::new(1.0, -1.0, 1.0),
    Vec3::new(1.0, -1.0, -1.0),
    Vec3::new(1.0, 1.0, 0.0),
    Vec3::new(1.0, -1.0, 0.0),
    Vec3::new(1.0, 0.0, 1.0),
    Vec3::new(1.0, 0.0, -1.0),
    Vec3::new(0.0, 1.0, 1.0),
    Vec3::new(0.0, 1.0, -1.0),
];

/// The box as 3 slabs (a 6-DOP): [`KDopBvh`] with the axis directions only.
pub type Kdop3 = KDopBvh<3>;
/// 7 slabs (a 14-DOP): the axes and the 4 cube diagonals.
pub type Kdop7 = KDopBvh<7>;
/// 13 slabs (a 26-DOP): the axes, the cube diagonals and the 6 edge directions.
pub type Kdop13 = KDopBvh<13>;

/// One node: the interval `[lo_i, hi_i]` of each slab, and two children or a run of primitives.
#[derive(Clone, Copy, Debug)]
struct DopNode<const N: usize> {
    lo: [f32; N],
    hi: [f32; N],
    /// First child (interior, `count == 0`) or first primitive in leaf order (leaf).
    first: u32,
    /// Number of primitives; 0 for an interior node.
    count: u32,
}

/// A bounding volume hierarchy whose volumes are `N`-slab polytopes (k-DOPs, `k = 2N`), `1 ≤ N ≤ 13`, over primitives (triangles by default).
///
/// ```
/// use raytrace::accel::{Accelerator, Stats, kdop::Kdop7};
/// use raytrace::{triangle::Triangle, Ray};
/// use glam::Vec3;
/// let tri = Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y);
/// let tree = Kdop7::new(&[tri]);
/// let mut stats = Stats::default();
/// // Inside the triangle's box but beyond its diagonal edge: the diagonal slab rejects it.
/// let ray = Ray::new(Vec3::new(0.9, 0.9, 1.0), -Vec3::Z);
/// assert!(tree.closest_hit(&ray, 0.0, 10.0, &mut stats).is_none());
/// assert_eq!((stats.node_tests, stats.primitive_tests), (1, 0));
/// ```
#[doc(alias = "k-DOP")]
#[doc(alias = "Kay-Kajiya")]
#[doc(alias = "parallel 2n-hedra")]
#[derive(Clone, Debug)]
pub struct KDopBvh<const N: usize, P = Triangle> {
    nodes: Vec<DopNode<N>>,
    /// The primitives, in leaf order.
    primitives: Vec<P>,
    /// Index in the input slice of each primitive in leaf order.
    indices: Vec<u32>,
}

impl<const N: usize, P: Primitive> KDopBvh<N, P> {
    /// The SAH tree over `primitives`, each node bounded by `N` slabs.
    pub fn new(primitives: &[P]) -> KDopBvh<N, P> {
        const { assert!(N >= 1 && N <= 13, "1 to 13 slab directions") };
        let bounds: Vec<_> = primitives.iter().map(Bounded::bounds).collect();
        let Hierarchy { nodes, order } = build_hierarchy(&bounds, Split::SurfaceAreaHeuristic);
        let leaf_primitives: Vec<P> = order
            .iter()
            .map(|&k| primitives[k as usize].clone())
            .collect();
        let empty = DopNode {
            lo: [f32::INFINITY; N],
            hi: [f32::NEG_INFINITY; N],
            first: 0,
            count: 0,
        };
        let mut dops = vec![empty; nodes.len()];
        // Children come after their parent: fill from the back.
        for (k, node) in nodes.iter().enumerate().rev() {
            if k == 1 {
                continue; // the unused slot after the root
            }
            let mut dop = DopNode {
                first: node.first,
                count: node.count,
                ..empty
            };
            if node.count > 0 {
                let run = node.first as usize..(node.first + node.count) as usize;
                for primitive in &leaf_primitives[run] {
                    for (i, &n) in SLAB_DIRECTIONS[..N].iter().enumerate() {
                        let slab = primitive.slab(n);
                        dop.lo[i] = dop.lo[i].min(slab.lo);
                        dop.hi[i] = dop.hi[i].max(slab.hi);
                    }
                }
            } else {
                let (a, b) = (&dops[node.first as usize], &dops[node.first as usize + 1]);
                for i in 0..N {
                    dop.lo[i] = a.lo[i].min(b.lo[i]);
                    dop.hi[i] = a.hi[i].max(b.hi[i]);
                }
            }
            dops[k] = dop;
        }
        KDopBvh {
            nodes: dops,
            primitives: leaf_primitives,
            indices: order,
        }
    }

    /// The number of nodes (interior and leaves).
    pub fn node_count(&self) -> usize {
        self.nodes.len().saturating_sub(1)
    }

    fn traverse<const ANY: bool>(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
    ) -> Option<PrimitiveHit> {
        if self.nodes.is_empty() {
            return None;
        }
        let slabs = DopRay::<N>::new(ray);
        let prepared = PreparedRay::new(ray);
        stats.node_tests += 1;
        slabs.enter(&self.nodes[0], t_min, t_max)?;
        let mut nearest = Nearest::new(t_max);
        let mut found = false;
        // A fixed array, not a `Vec`: no allocation per ray (the tree is never deeper than
        // `STACK_SIZE`). A `malloc` and a `free` cost about 80 instructions per ray here
        // (callgrind, the bunny's 16,384 primary rays through kdop7: malloc and free ran
        // 6.7 M instructions with the `Vec`, 5.4 M without, the rest being the example's own).
        let mut stack = [(0u32, 0.0f32); STACK_SIZE];
        let mut top = 0;
        let mut current = Some(0usize);
        while let Some(index) = current.take() {
            let node = &self.nodes[index];
            if node.count == 0 {
                let left = node.first as usize;
                stats.node_tests += 2;
                let ta = slabs.enter(&self.nodes[left], t_min, nearest.box_limit());
                let tb = slabs.enter(&self.nodes[left + 1], t_min, nearest.box_limit());
                match (ta, tb) {
                    (Some(ta), Some(tb)) => {
                        let (near, far) = if ta <= tb {
                            (left, left + 1)
                        } else {
                            (left + 1, left)
                        };
                        stack[top] = (far as u32, ta.max(tb));
                        top += 1;
                        current = Some(near);
                        continue;
                    }
                    (Some(_), None) => {
                        current = Some(left);
                        continue;
                    }
                    (None, Some(_)) => {
                        current = Some(left + 1);
                        continue;
                    }
                    (None, None) => {}
                }
            } else {
                let start = node.first as usize;
                for k in start..start + node.count as usize {
                    stats.primitive_tests += 1;
                    let limit = nearest.test_limit();
                    if let Some(t) = self.primitives[k].intersect_t(&prepared, t_min, limit) {
                        nearest.offer(t, self.indices[k]);
                        found = true;
                        if ANY {
                            break;
                        }
                    }
                }
                if ANY && found {
                    break;
                }
            }
            while top > 0 {
                top -= 1;
                let (candidate, t_enter) = stack[top];
                if t_enter <= nearest.box_limit() {
                    current = Some(candidate as usize);
                    break;
                }
            }
        }
        nearest.hit()
    }
}

impl<const N: usize, P: Primitive> Accelerator<P> for KDopBvh<N, P> {
    fn name(&self) -> String {
        format!("kdop{N}")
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
        self.nodes.len() * size_of::<DopNode<N>>()
            + std::mem::size_of_val(self.primitives.as_slice())
            + self.indices.len() * size_of::<u32>()
    }
}

/// The ray as the slab test needs it: `n_i·O`, its rounding error, and `1/(n_i·D)` per direction.
struct DopRay<const N: usize> {
    n_dot_o: [f32; N],
    error: [f32; N],
    inv_n_dot_d: [f32; N],
}

impl<const N: usize> DopRay<N> {
    fn new(ray: &Ray) -> DopRay<N> {
        let mut r = DopRay {
            n_dot_o: [0.0; N],
            error: [0.0; N],
            inv_n_dot_d: [0.0; N],
        };
        for (i, &n) in SLAB_DIRECTIONS[..N].iter().enumerate() {
            (r.n_dot_o[i], r.error[i]) = project(n, ray.origin);
            r.inv_n_dot_d[i] = 1.0 / n.dot(ray.direction);
        }
        r
    }

    /// The `t` at which the ray enters the polytope within `(t_min, t_max)`, or `None`.
    ///
    /// A direction with `n·D = 0` (`1/(n·D) = ±∞`) is not computed: the ray is
    /// in that slab for every `t` or for none, so no `0·∞` NaN arises.
    fn enter(&self, node: &DopNode<N>, t_min: f32, t_max: f32) -> Option<f32> {
        let grow = 1.0 + 2.0 * gamma(3);
        let mut t_enter = t_min;
        let mut t_exit = t_max;
        for i in 0..N {
            let lo = node.lo[i] - self.error[i];
            let hi = node.hi[i] + self.error[i];
            let inv = self.inv_n_dot_d[i];
            if inv.is_infinite() {
                if self.n_dot_o[i] < lo || self.n_dot_o[i] > hi {
                    return None;
                }
                continue;
            }
            let t0 = (lo - self.n_dot_o[i]) * inv;
            let t1 = (hi - self.n_dot_o[i]) * inv;
            let (near, far) = if inv >= 0.0 { (t0, t1) } else { (t1, t0) };
            t_enter = t_enter.max(near);
            t_exit = t_exit.min(far * grow);
            if t_enter > t_exit {
                return None;
            }
        }
        Some(t_enter)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_slabs_are_exactly_the_box() {
        let tri = Triangle::new(
            Vec3::new(0.1, 0.2, 0.3),
            Vec3::new(1.7, -0.4, 0.9),
            Vec3::new(-0.6, 1.1, 2.0),
        );
        let tree = Kdop3::new(&[tri]);
        let b = tri.bounds();
        assert_eq!(tree.nodes[0].lo, b.min.to_array());
        assert_eq!(tree.nodes[0].hi, b.max.to_array());
    }

    #[test]
    fn more_slabs_never_test_more_triangles() {
        let teapot = shading::teapot::teapot(4);
        let triangles: Vec<Triangle> = (0..teapot.triangle_count())
            .map(|t| {
                let [a, b, c] = teapot.triangle_positions(t);
                Triangle::new(a, b, c)
            })
            .collect();
        let trees = (
            Kdop3::new(&triangles),
            Kdop7::new(&triangles),
            Kdop13::new(&triangles),
        );
        let mut counts = [Stats::default(); 3];
        for k in 0..400 {
            let angle = k as f32 * 0.05;
            let origin = Vec3::new(
                6.0 * angle.cos(),
                1.0 + (k % 7) as f32 * 0.3,
                6.0 * angle.sin(),
            );
            let ray = Ray::new(origin, (Vec3::new(0.0, 1.2, 0.0) - origin).normalize());
            trees
                .0
                .closest_hit(&ray, 0.0, f32::INFINITY, &mut counts[0]);
            trees
                .1
                .closest_hit(&ray, 0.0, f32::INFINITY, &mut counts[1]);
            trees
                .2
                .closest_hit(&ray, 0.0, f32::INFINITY, &mut counts[2]);
        }
        assert!(counts[1].primitive_tests <= counts[0].primitive_tests);
        assert!(counts[2].primitive_tests <= counts[1].primitive_tests);
    }
}
