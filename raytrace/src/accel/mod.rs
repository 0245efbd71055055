//! Section 5.3.5: acceleration structures, every one behind one trait.
//!
//! The chapter's estimate of the cost of ray tracing without help is
//! 1280 × 1024 pixels × 5 rays per pixel × 4 levels × 100,000 objects
//! intersection tests for one image. Each structure here removes most of
//! those tests by testing a ray first against cheap bounding volumes or
//! cells, and only then against the primitives inside. They all answer the
//! same two questions, so they share one trait, [`Accelerator`], and one
//! conformance suite (`tests/accel_conformance.rs`) that checks each of them
//! against brute force.
//!
//! The primitives are triangles: that is what the benchmark meshes (the
//! teapot, the bunny) and the chapter's estimate are made of.
//!
//! | module | structure | `name()` |
//! |---|---|---|
//! | (this module) | [`BruteForce`]: every triangle, the oracle | `brute_force` |
//! | [`bvh`] | bounding volume hierarchy of boxes, median split or surface area heuristic, 32-byte nodes | `bvh_median`, `bvh_sah` |
//! | [`kdop`] | the chapter's "parallel 2n-hedra": Kay-Kajiya slabs (k-DOPs) with 3, 7 or 13 directions on the SAH tree | `kdop3`, `kdop7`, `kdop13` |
//! | [`grid`] | uniform grid, about 4 cells per triangle, walked by 3D-DDA (Amanatides-Woo) with a per-ray mailbox | `grid` |
//! | [`kdtree`] | the BSP tree as a kd-tree: axis-aligned cuts by the surface area heuristic, front-to-back with a stack | `kdtree` |
//! | [`octree`] | octree: cubes cut at their centres down to 8 triangles, children visited in ray order | `octree` |
//! | [`primary_rays`] | the benchmark of `shared/bench/primary-rays.md`: its teapot, camera, rays and checksums | |

use crate::ray::Ray;
use crate::triangle::Triangle;
use glam::Vec3;

pub mod bvh;
pub mod grid;
pub mod kdop;
pub mod kdtree;
pub mod octree;
pub mod primary_rays;

/// What a structure counts while it traces one ray: the two costs of section 5.3.5.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Tests of a ray against a node's bounding volume, or steps into a cell.
    pub node_tests: u64,
    /// Tests of a ray against a primitive (a triangle).
    pub primitive_tests: u64,
}

impl std::ops::AddAssign for Stats {
    fn add_assign(&mut self, other: Stats) {
        self.node_tests += other.node_tests;
        self.primitive_tests += other.primitive_tests;
    }
}

/// The nearest triangle a ray hits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrimitiveHit {
    /// Distance along the ray.
    pub t: f32,
    /// Index of the triangle in the slice the structure was built from.
    pub triangle: u32,
    /// Barycentric coordinates (b0, b1, b2) of the hit point in that triangle.
    pub barycentric: Vec3,
}

/// An acceleration structure over a fixed list of triangles.
///
/// Every implementation must give the same answers as [`BruteForce`]: the
/// nearest *primitive* along the ray (not the nearest box), with `t_min < t
/// < t_max`, using the watertight triangle test
/// ([`Triangle::intersect_watertight`]), so that all structures agree on
/// shared edges too. Ties in `t` between triangles may go either way.
pub trait Accelerator: Sync {
    /// A short name for charts and tables, e.g. `"bvh_sah"`.
    fn name(&self) -> String;

    /// The nearest triangle hit with `t_min < t < t_max`, counting the tests into `stats`.
    fn closest_hit(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
    ) -> Option<PrimitiveHit>;

    /// Whether any triangle is hit with `t_min < t < t_max`: the shadow-ray
    /// query, which may stop at the first occluder it finds.
    fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32, stats: &mut Stats) -> bool;

    /// The memory the structure holds, in bytes, not counting the triangles themselves.
    fn memory_bytes(&self) -> usize;
}

/// No structure at all: every ray is tested against every triangle. The oracle.
#[derive(Clone, Debug)]
pub struct BruteForce {
    triangles: Vec<Triangle>,
}

impl BruteForce {
    /// "Builds" brute force: keeps a copy of the triangles.
    pub fn new(triangles: &[Triangle]) -> BruteForce {
        BruteForce {
            triangles: triangles.to_vec(),
        }
    }
}

impl Accelerator for BruteForce {
    fn name(&self) -> String {
        "brute_force".into()
    }

    fn closest_hit(
        &self,
        ray: &Ray,
        t_min: f32,
        mut t_max: f32,
        stats: &mut Stats,
    ) -> Option<PrimitiveHit> {
        let mut nearest = None;
        for (k, triangle) in self.triangles.iter().enumerate() {
            stats.primitive_tests += 1;
            if let Some(hit) = triangle.intersect_watertight(ray, t_min, t_max) {
                t_max = hit.t;
                nearest = Some(PrimitiveHit {
                    t: hit.t,
                    triangle: k as u32,
                    barycentric: hit.barycentric,
                });
            }
        }
        nearest
    }

    fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32, stats: &mut Stats) -> bool {
        self.triangles.iter().any(|triangle| {
            stats.primitive_tests += 1;
            triangle.intersect_watertight(ray, t_min, t_max).is_some()
        })
    }

    fn memory_bytes(&self) -> usize {
        0
    }
}
