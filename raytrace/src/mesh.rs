//! A triangle mesh as one shape: `shading`'s [`Mesh`] with a simple bounding volume hierarchy inside.
//!
//! Testing a ray against every triangle of a 16,000-triangle teapot costs
//! 16,000 triangle tests per ray. A *bounding volume hierarchy* (BVH) puts
//! the triangles in a binary tree of boxes: the root's box holds them all,
//! each node's two children hold the two halves, and a ray skips every
//! subtree whose box it misses, so it tests a few dozen boxes and
//! triangles instead.
//!
//! This is the simple hierarchy: each node splits its triangles at the
//! median of their centroids along the axis where the centroids spread
//! widest, down to leaves of at most [`MAX_LEAF_TRIANGLES`]. Section 5.3.5
//! (issue #5) compares all the structures (the surface area heuristic,
//! grids, kd-trees, octrees) on one trait.
//!
//! Every triangle is tested with the watertight test
//! ([`Triangle::intersect_watertight`]), so no ray slips between two
//! triangles of a closed mesh. The hit's normal is the vertex normals
//! interpolated with the barycentric coordinates, if the mesh has them (a
//! *shading* normal, as in Phong shading), else the face normal; its
//! (u, v) are the mesh's interpolated, if it has them, else `(b1, b2)`.

use crate::aabb::{Aabb, Bounded};
use crate::hit::{Hit, Intersect};
use crate::ray::Ray;
use crate::triangle::{Triangle, TriangleHit};
use glam::{Vec2, Vec3};
use shading::mesh::Mesh;

/// The most triangles a leaf of the hierarchy holds, `4`.
pub const MAX_LEAF_TRIANGLES: usize = 4;

/// One node of the hierarchy: its box, and either two children or a run of triangles.
#[derive(Clone, Copy, Debug)]
struct Node {
    /// The box around all the node's triangles.
    bounds: Aabb,
    /// Interior node: the index of the first child (the second follows it).
    /// Leaf: the index of its first triangle in `order`.
    first: u32,
    /// Leaf: how many triangles; 0 for an interior node.
    count: u32,
}

/// A triangle mesh that rays can hit, with a median-split BVH over its triangles.
///
/// ```
/// use raytrace::{mesh::TriangleMesh, Intersect, Ray};
/// use glam::Vec3;
/// let sphere = TriangleMesh::new(shading::sphere::icosphere(3));
/// let hit = sphere.intersect(&Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z), 0.0, f32::INFINITY).unwrap();
/// assert!((hit.t - 4.0).abs() < 0.01); // the inscribed polyhedron is a little inside r = 1
/// assert!(hit.normal.z > 0.99); // outward, towards the eye
/// ```
#[derive(Clone, Debug)]
pub struct TriangleMesh {
    mesh: Mesh,
    nodes: Vec<Node>,
    /// The triangle indices, in leaf order.
    order: Vec<u32>,
}

impl TriangleMesh {
    /// The mesh with its hierarchy built (median split, `O(n log n)`).
    pub fn new(mesh: Mesh) -> TriangleMesh {
        let bounds: Vec<Aabb> = (0..mesh.triangle_count())
            .map(|t| Aabb::from_points(&mesh.triangle_positions(t)))
            .collect();
        let centroids: Vec<Vec3> = bounds.iter().map(Aabb::centre).collect();
        let mut order: Vec<u32> = (0..mesh.triangle_count() as u32).collect();
        let mut nodes = Vec::with_capacity(2 * order.len().max(1));
        nodes.push(Node {
            bounds: Aabb::EMPTY,
            first: 0,
            count: 0,
        });
        build(&mut nodes, 0, &mut order, 0, &bounds, &centroids);
        TriangleMesh { mesh, nodes, order }
    }

    /// The mesh this shape was built from.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The number of nodes of the hierarchy (interior and leaves).
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Triangle `t` of the mesh.
    pub fn triangle(&self, t: usize) -> Triangle {
        let [a, b, c] = self.mesh.triangle_positions(t);
        Triangle::new(a, b, c)
    }

    /// The nearest hit by testing every triangle, without the hierarchy: the oracle the hierarchy is tested against.
    pub fn intersect_brute_force(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        let mut nearest: Option<(usize, TriangleHit)> = None;
        let mut t_max = t_max;
        for t in 0..self.mesh.triangle_count() {
            if let Some(hit) = self.triangle(t).intersect_watertight(ray, t_min, t_max) {
                t_max = hit.t;
                nearest = Some((t, hit));
            }
        }
        nearest.map(|(t, hit)| self.hit_record(ray, t, hit))
    }

    /// The hit record for triangle `t`: interpolated normal and (u, v) where the mesh has them.
    fn hit_record(&self, ray: &Ray, t: usize, hit: TriangleHit) -> Hit {
        let [i0, i1, i2] = self.mesh.triangles[t].map(|i| i as usize);
        let b = hit.barycentric;
        let face = self.mesh.face_normal(t).unwrap_or(Vec3::ZERO);
        let normal = match &self.mesh.normals {
            Some(n) => (b.x * n[i0] + b.y * n[i1] + b.z * n[i2])
                .try_normalize()
                .unwrap_or(face),
            None => face,
        };
        let uv = match &self.mesh.uvs {
            Some(uv) => b.x * uv[i0] + b.y * uv[i1] + b.z * uv[i2],
            None => Vec2::new(b.y, b.z),
        };
        Hit {
            t: hit.t,
            point: ray.at(hit.t),
            normal,
            uv,
        }
    }
}

/// Fills node `index` with the triangles `order[first..]` (all of `order`'s slice), recursively.
fn build(
    nodes: &mut Vec<Node>,
    index: usize,
    order: &mut [u32],
    first: u32,
    bounds: &[Aabb],
    centroids: &[Vec3],
) {
    let node_bounds = order
        .iter()
        .fold(Aabb::EMPTY, |b, &t| b.union(bounds[t as usize]));
    nodes[index].bounds = node_bounds;
    if order.len() <= MAX_LEAF_TRIANGLES {
        nodes[index].first = first;
        nodes[index].count = order.len() as u32;
        return;
    }
    let spread = order
        .iter()
        .fold(Aabb::EMPTY, |b, &t| b.grow(centroids[t as usize]))
        .extent();
    let axis = if spread.x >= spread.y && spread.x >= spread.z {
        0
    } else if spread.y >= spread.z {
        1
    } else {
        2
    };
    let mid = order.len() / 2;
    order.select_nth_unstable_by(mid, |&a, &b| {
        centroids[a as usize][axis].total_cmp(&centroids[b as usize][axis])
    });
    let left = nodes.len();
    nodes[index].first = left as u32;
    nodes[index].count = 0;
    let empty = Node {
        bounds: Aabb::EMPTY,
        first: 0,
        count: 0,
    };
    nodes.push(empty);
    nodes.push(empty);
    let (low, high) = order.split_at_mut(mid);
    build(nodes, left, low, first, bounds, centroids);
    build(nodes, left + 1, high, first + mid as u32, bounds, centroids);
}

impl Intersect for TriangleMesh {
    /// The nearest hit, through the hierarchy: nearer child first, subtrees beyond the nearest hit skipped.
    fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        let inv = ray.direction.recip();
        let mut t_max = t_max;
        let mut nearest: Option<(usize, TriangleHit)> = None;
        self.nodes[0]
            .bounds
            .slab_test(ray.origin, inv, t_min, t_max)?;
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = self.nodes[stack[top] as usize];
            if node.count > 0 {
                let run = node.first as usize..(node.first + node.count) as usize;
                for &t in &self.order[run] {
                    let t = t as usize;
                    if let Some(hit) = self.triangle(t).intersect_watertight(ray, t_min, t_max) {
                        t_max = hit.t;
                        nearest = Some((t, hit));
                    }
                }
                continue;
            }
            let (a, b) = (node.first, node.first + 1);
            let hit_a = self.nodes[a as usize]
                .bounds
                .slab_test(ray.origin, inv, t_min, t_max);
            let hit_b = self.nodes[b as usize]
                .bounds
                .slab_test(ray.origin, inv, t_min, t_max);
            // Push the farther child first, so the nearer one is popped first.
            match (hit_a, hit_b) {
                (Some(ta), Some(tb)) => {
                    let (near, far) = if ta <= tb { (a, b) } else { (b, a) };
                    stack[top] = far;
                    stack[top + 1] = near;
                    top += 2;
                }
                (Some(_), None) => {
                    stack[top] = a;
                    top += 1;
                }
                (None, Some(_)) => {
                    stack[top] = b;
                    top += 1;
                }
                (None, None) => {}
            }
        }
        nearest.map(|(t, hit)| self.hit_record(ray, t, hit))
    }
}

impl Bounded for TriangleMesh {
    /// The root box of the hierarchy ([`Aabb::EMPTY`] for a mesh without triangles).
    fn bounds(&self) -> Aabb {
        self.nodes[0].bounds
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_mesh_is_never_hit() {
        let empty = TriangleMesh::new(Mesh::default());
        let ray = Ray::new(Vec3::ZERO, Vec3::X);
        assert_eq!(empty.intersect(&ray, 0.0, f32::INFINITY), None);
        assert!(empty.bounds().is_empty());
    }

    #[test]
    fn every_triangle_sits_in_exactly_one_leaf() {
        let mesh = TriangleMesh::new(shading::sphere::icosphere(3));
        let mut seen = mesh.order.clone();
        seen.sort_unstable();
        assert_eq!(
            seen,
            (0..mesh.mesh.triangle_count() as u32).collect::<Vec<_>>()
        );
        let in_leaves: u32 = mesh.nodes.iter().map(|n| n.count).sum();
        assert_eq!(in_leaves as usize, mesh.mesh.triangle_count());
    }
}
