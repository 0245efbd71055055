//! The octree: a cube cut into 8 equal cubes, and each of those again where it holds many primitives.
//!
//! The root is the smallest cube around the scene. A cube that overlaps
//! more than [`DEFAULT_MAX_LEAF`] primitives (triangles, spheres) is cut at its centre into 8
//! children (its *octants*) until the leaves hold few triangles or the
//! depth reaches [`max_depth`]. Unlike the grid, the cells are small only
//! where the geometry is; unlike the kd-tree, the cuts are always at the
//! centre, so the tree needs no cost model and no split positions: a
//! child's cube follows from its parent's and its octant number.
//!
//! **Front-to-back traversal.** Inside a node the ray is cut by the three
//! planes through the centre at `t_a = (c_a − O_a)/D_a` (Revelles, Ureña and
//! Lastra's parametric idea, 2000). The ray starts in the octant of its
//! entry point; each time it crosses one of the planes, in increasing order
//! of `t_a` within the node's interval `[t0, t1]`, it passes into the octant
//! across that plane (one bit of the octant number flips). So it visits at
//! most 4 of the 8 children, in order, each with its exact interval, and a
//! hit with `t_hit ≤` the interval's end is the nearest. A ray parallel to
//! a plane (`D_a = 0`) never crosses it and stays on its origin's side.
//!
//! Primitives go into the children they overlap ([`Primitive::overlaps_box`],
//! for a triangle [`triangle_overlaps_box`](crate::accel::grid::triangle_overlaps_box),
//! on cubes padded by [`CELL_PAD`] of their size, so a ray within rounding
//! of a plane finds the primitive on either side).

use crate::aabb::Aabb;
use crate::accel::grid::CELL_PAD;
use crate::accel::{
    Accelerator, Nearest, PreparedRay, Primitive, PrimitiveHit, Stats, leaf_blocks,
};
use crate::ray::Ray;
use crate::triangle::Triangle;
use glam::Vec3;

/// A cube is cut when it overlaps more than this many triangles, `8` (the `k` of the section).
pub const DEFAULT_MAX_LEAF: usize = 8;

/// The deepest level of the octree for `N` triangles: `⌈(8 + 1.3·log2 N)/3⌉`, at most 16.
///
/// One octree level cuts each axis once, as three levels of a kd-tree do,
/// so this is the kd-tree's depth limit ([`super::kdtree::max_depth`])
/// divided by 3.
///
/// ```
/// assert_eq!(raytrace::accel::octree::max_depth(65_536), 10);
/// ```
pub fn max_depth(triangle_count: usize) -> u32 {
    let binary = 8.0 + 1.3 * (triangle_count.max(1) as f32).log2();
    ((binary / 3.0).ceil() as u32).min(16)
}

/// One node, 8 bytes: a leaf (a run of triangle ids) or an interior node (where its 8 children start).
#[derive(Clone, Copy, Debug)]
struct OctNode {
    /// Leaf: its first entry in `indices`. Interior: the index of its first child (the 8 are consecutive).
    first: u32,
    /// Leaf: its number of triangles. Interior: [`INTERIOR`].
    count: u32,
}

const INTERIOR: u32 = u32::MAX;

/// An octree over the triangles, traversed front to back.
///
/// ```
/// use raytrace::accel::{octree::Octree, Accelerator, Stats};
/// use raytrace::{triangle::Triangle, Ray};
/// use glam::Vec3;
/// let tris = [Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y)];
/// let octree = Octree::new(&tris);
/// let mut stats = Stats::default();
/// let ray = Ray::new(Vec3::new(0.25, 0.25, 1.0), -Vec3::Z);
/// assert_eq!(octree.closest_hit(&ray, 0.0, f32::INFINITY, &mut stats).unwrap().t, 1.0);
/// ```
#[derive(Clone, Debug)]
pub struct Octree<P = Triangle> {
    primitives: Vec<P>,
    /// The root cube's centre.
    centre: Vec3,
    /// The root cube's half edge.
    half: f32,
    nodes: Vec<OctNode>,
    /// The triangle ids of all leaves, one leaf after the other.
    indices: Vec<u32>,
}

/// A node's cube while walking: its index, centre, half edge and the ray's interval in it.
#[derive(Clone, Copy)]
struct Cube {
    node: u32,
    centre: Vec3,
    half: f32,
    t0: f32,
    t1: f32,
}

impl<P: Primitive> Octree<P> {
    /// Builds the octree with leaves of at most [`DEFAULT_MAX_LEAF`] primitives (or at [`max_depth`]).
    pub fn new(primitives: &[P]) -> Octree<P> {
        Octree::with_max_leaf(primitives, DEFAULT_MAX_LEAF)
    }

    /// Builds the octree, cutting every cube that overlaps more than `max_leaf` primitives.
    pub fn with_max_leaf(primitives: &[P], max_leaf: usize) -> Octree<P> {
        let bounds = primitives
            .iter()
            .fold(Aabb::EMPTY, |b, t| b.union(t.bounds()));
        let (centre, half) = if primitives.is_empty() {
            (Vec3::ZERO, 0.0)
        } else {
            // A little larger than the box, so no triangle lies on the root's faces.
            let half = 0.5 * bounds.extent().max_element();
            (
                bounds.centre(),
                half * (1.0 + CELL_PAD)
                    + 1e-6 * bounds.min.abs().max(bounds.max.abs()).max_element(),
            )
        };
        let mut octree = Octree {
            primitives: primitives.to_vec(),
            centre,
            half,
            nodes: vec![OctNode { first: 0, count: 0 }],
            indices: Vec::new(),
        };
        let all: Vec<u32> = (0..primitives.len() as u32).collect();
        octree.build(
            0,
            centre,
            half,
            all,
            0,
            max_leaf,
            max_depth(primitives.len()),
        );
        octree
    }

    /// Fills node `node` (already allocated) with the cube `centre ± half` and its triangles `ids`.
    #[allow(clippy::too_many_arguments)]
    fn build(
        &mut self,
        node: usize,
        centre: Vec3,
        half: f32,
        ids: Vec<u32>,
        depth: u32,
        max_leaf: usize,
        max_depth: u32,
    ) {
        if ids.len() <= max_leaf || depth >= max_depth {
            self.nodes[node] = OctNode {
                first: self.indices.len() as u32,
                count: ids.len() as u32,
            };
            self.indices.extend_from_slice(&ids);
            return;
        }
        let first = self.nodes.len();
        self.nodes[node] = OctNode {
            first: first as u32,
            count: INTERIOR,
        };
        self.nodes
            .extend(std::iter::repeat_n(OctNode { first: 0, count: 0 }, 8));
        let child_half = 0.5 * half;
        let pad = child_half * (1.0 + 2.0 * CELL_PAD);
        for octant in 0..8 {
            let child_centre = child_centre(centre, child_half, octant);
            let child_ids: Vec<u32> = ids
                .iter()
                .copied()
                .filter(|&id| {
                    self.primitives[id as usize].overlaps_box(child_centre, Vec3::splat(pad))
                })
                .collect();
            self.build(
                first + octant,
                child_centre,
                child_half,
                child_ids,
                depth + 1,
                max_leaf,
                max_depth,
            );
        }
    }

    /// The number of nodes, interior and leaves.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Visits the leaves the ray passes through, front to back (see the module doc).
    ///
    /// `visit(leaf triangles, t_far)` may lower `t_far`; the walk ends when
    /// `t_far ≤ t1` of the leaf just visited, or before a node with `t0 >
    /// t_far`. An any-hit query ends it by setting `t_far = −∞`.
    fn walk(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
        visit: &mut impl FnMut(&[u32], &mut f32, &mut Stats),
    ) {
        if self.primitives.is_empty() {
            return;
        }
        let inv_d = ray.direction.recip();
        let root = Aabb::new(self.centre - self.half, self.centre + self.half);
        let Some((t0, t1)) = root.slab_interval(ray.origin, inv_d, t_min, t_max) else {
            return;
        };
        let mut t_far = t_max;
        let cube = Cube {
            node: 0,
            centre: self.centre,
            half: self.half,
            t0,
            t1,
        };
        self.visit_cube(ray, inv_d, cube, &mut t_far, stats, visit);
    }

    /// Visits one cube and its children in order; returns true when the walk is over.
    fn visit_cube(
        &self,
        ray: &Ray,
        inv_d: Vec3,
        cube: Cube,
        t_far: &mut f32,
        stats: &mut Stats,
        visit: &mut impl FnMut(&[u32], &mut f32, &mut Stats),
    ) -> bool {
        if *t_far < cube.t0 {
            return true;
        }
        stats.node_tests += 1;
        let node = self.nodes[cube.node as usize];
        if node.count != INTERIOR {
            let first = node.first as usize;
            visit(
                &self.indices[first..first + node.count as usize],
                t_far,
                stats,
            );
            return *t_far <= cube.t1;
        }
        let (o, d, c) = (ray.origin, ray.direction, cube.centre);
        // The t at which the ray crosses each mid-plane, and the octant at t0.
        let mut crossings = [(f32::INFINITY, 0usize); 3];
        let mut octant = 0usize;
        for axis in 0..3 {
            let above = if d[axis] == 0.0 {
                o[axis] >= c[axis]
            } else {
                let t = (c[axis] - o[axis]) * inv_d[axis];
                crossings[axis] = (t, axis);
                if t <= cube.t0 {
                    d[axis] > 0.0
                } else {
                    d[axis] < 0.0
                }
            };
            octant |= usize::from(above) << axis;
        }
        crossings.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        let child_half = 0.5 * cube.half;
        let mut t_start = cube.t0;
        // The crossings inside the node, in order, then the node's exit.
        let steps = crossings
            .into_iter()
            .filter(|&(t, _)| t > cube.t0 && t < cube.t1)
            .map(|(t, axis)| (t, Some(axis)))
            .chain([(cube.t1, None)]);
        for (t_end, axis) in steps {
            let child = Cube {
                node: node.first + octant as u32,
                centre: child_centre(c, child_half, octant),
                half: child_half,
                t0: t_start,
                t1: t_end,
            };
            if self.visit_cube(ray, inv_d, child, t_far, stats, visit) {
                return true;
            }
            if let Some(axis) = axis {
                octant ^= 1 << axis;
                t_start = t_end;
            }
        }
        false
    }
}

/// The centre of octant `octant` (bit `a` set: the upper half along axis `a`) of a cube centred at `centre`.
fn child_centre(centre: Vec3, child_half: f32, octant: usize) -> Vec3 {
    let sign = |bit: usize| {
        if octant & (1 << bit) != 0 {
            child_half
        } else {
            -child_half
        }
    };
    centre + Vec3::new(sign(0), sign(1), sign(2))
}

impl<P: Primitive> Accelerator<P> for Octree<P> {
    fn name(&self) -> String {
        "octree".into()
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
        self.walk(ray, t_min, t_max, stats, &mut |ids, t_far, stats| {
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
        self.walk(ray, t_min, t_max, stats, &mut |ids, t_far, stats| {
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

    #[test]
    fn a_child_centre_is_a_quarter_edge_from_the_parents_in_each_axis() {
        assert_eq!(
            child_centre(Vec3::ZERO, 0.5, 0b101),
            Vec3::new(0.5, -0.5, 0.5)
        );
    }

    #[test]
    fn many_triangles_meeting_at_a_point_stop_at_the_maximum_depth() {
        // A fan: 100 slivers around the origin, all in every cube that holds it.
        let tris: Vec<Triangle> = (0..100)
            .map(|k| {
                let a = k as f32 * 0.0628;
                let b = a + 0.0628;
                Triangle::new(
                    Vec3::ZERO,
                    Vec3::new(a.cos(), a.sin(), 0.0),
                    Vec3::new(b.cos(), b.sin(), 0.0),
                )
            })
            .collect();
        let octree = Octree::new(&tris);
        assert!(octree.node_count() > 9);
        let ray = Ray::new(Vec3::new(1e-3, 1e-3, 1.0), -Vec3::Z);
        let mut stats = Stats::default();
        let hit = octree.closest_hit(&ray, 0.0, 9.0, &mut stats).unwrap();
        assert_eq!(hit.t, 1.0);
    }
}
