//! A triangle mesh as one shape: `shading`'s [`Mesh`], whose triangles go into the scene's acceleration structure.
//!
//! Testing a ray against every triangle of a 16,000-triangle teapot costs
//! 16,000 triangle tests per ray. In a [`World`](crate::tracer::World) the
//! mesh's triangles are primitives of the scene's one acceleration structure
//! ([`crate::objects`], section 5.3.5), beside the scene's spheres and the
//! triangles of its other meshes, so a ray tests a few dozen boxes and
//! triangles instead. On its own (as [`Intersect`]) a mesh tests every
//! triangle: the oracle that the structures are checked against.
//!
//! Every triangle is tested with the watertight test
//! ([`Triangle::intersect_watertight`]), so no ray slips between two
//! triangles of a closed mesh. The hit's normal is the vertex normals
//! interpolated with the barycentric coordinates, if the mesh has them (a
//! *shading* normal, as in Phong shading), else the face normal; its
//! (u, v) are the mesh's interpolated, if it has them, else `(b1, b2)`.
//!
//! [`tessellate_patches`] cuts bicubic Bezier patches into triangles the way
//! POV-Ray's `bicubic_patch { type 1 u_steps a v_steps b }` does, the rule of
//! the scene files' `tessellation`.

use crate::aabb::{Aabb, Bounded};
use crate::hit::{Hit, Intersect};
use crate::objects::{ScenePrimitive, Shape, ShapePrimitives};
use crate::ray::Ray;
use crate::triangle::{Triangle, TriangleHit, WatertightRay};
use glam::{Vec2, Vec3};
use shading::mesh::Mesh;
use shading::teapot::BezierPatch;

/// A triangle mesh that rays can hit.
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
    bounds: Aabb,
}

impl TriangleMesh {
    /// The mesh as a shape.
    pub fn new(mesh: Mesh) -> TriangleMesh {
        let bounds = (0..mesh.triangle_count()).fold(Aabb::EMPTY, |b, t| {
            b.union(Aabb::from_points(&mesh.triangle_positions(t)))
        });
        TriangleMesh { mesh, bounds }
    }

    /// The mesh this shape was built from.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// Triangle `t` of the mesh.
    pub fn triangle(&self, t: usize) -> Triangle {
        let [a, b, c] = self.mesh.triangle_positions(t);
        Triangle::new(a, b, c)
    }

    /// The hit record for triangle `t`: interpolated normal and (u, v) where the mesh has them.
    fn hit_record(&self, ray: &Ray, t: usize, hit: TriangleHit) -> Hit {
        self.interpolate(
            t,
            Hit {
                t: hit.t,
                point: ray.at(hit.t),
                normal: self.mesh.face_normal(t).unwrap_or(Vec3::ZERO),
                uv: Vec2::new(hit.barycentric.y, hit.barycentric.z),
            },
        )
    }

    /// `hit` on triangle `t` (with the face normal and `uv = (b1, b2)`) given the mesh's vertex normals and (u, v), where it has them.
    fn interpolate(&self, t: usize, hit: Hit) -> Hit {
        let [i0, i1, i2] = self.mesh.triangles[t].map(|i| i as usize);
        let b = Vec3::new(1.0 - hit.uv.x - hit.uv.y, hit.uv.x, hit.uv.y);
        let normal = match &self.mesh.normals {
            Some(n) => (b.x * n[i0] + b.y * n[i1] + b.z * n[i2])
                .try_normalize()
                .unwrap_or(hit.normal),
            None => hit.normal,
        };
        let uv = match &self.mesh.uvs {
            Some(uv) => b.x * uv[i0] + b.y * uv[i1] + b.z * uv[i2],
            None => hit.uv,
        };
        Hit { normal, uv, ..hit }
    }
}

impl Intersect for TriangleMesh {
    /// The nearest hit, testing every triangle (in a scene, the scene's structure finds it instead).
    fn intersect(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        let watertight = WatertightRay::new(ray);
        let mut t_max = t_max;
        let mut nearest: Option<(usize, TriangleHit)> = None;
        for t in 0..self.mesh.triangle_count() {
            if let Some(hit) = watertight.intersect(&self.triangle(t), t_min, t_max) {
                t_max = hit.t;
                nearest = Some((t, hit));
            }
        }
        nearest.map(|(t, hit)| self.hit_record(ray, t, hit))
    }
}

impl Bounded for TriangleMesh {
    /// The box of all the triangles ([`Aabb::EMPTY`] for a mesh without triangles).
    fn bounds(&self) -> Aabb {
        self.bounds
    }
}

impl Shape for TriangleMesh {
    /// Every triangle, in the mesh's order.
    fn primitives(&self) -> ShapePrimitives {
        ShapePrimitives::Bounded(
            (0..self.mesh.triangle_count())
                .map(|t| ScenePrimitive::Triangle(self.triangle(t)))
                .collect(),
        )
    }

    /// The vertex normals and (u, v) interpolated at the hit, where the mesh has them.
    fn hit_record(&self, part: u32, hit: Hit) -> Hit {
        self.interpolate(part as usize, hit)
    }
}

/// Cuts bicubic Bezier patches into triangles as POV-Ray's `bicubic_patch { type 1 u_steps a v_steps b }` does.
///
/// Each patch is cut at uniform parameters into `2^u_steps × 2^v_steps`
/// sub-patches, `u_i = i/2^u_steps` and `v_j = j/2^v_steps`; each sub-patch
/// becomes the triangles (u0v0, u0v1, u1v1) and (u0v0, u1v1, u1v0). The
/// vertices are the surface's points `S(u, v)` and carry its exact normals
/// ([`BezierPatch::normal`]), which a hit interpolates, and `(u, v)`. As in
/// [`shading::teapot::tessellate`] (which this is for `u_steps = v_steps`),
/// each patch has its own grid of `(2^u_steps + 1)·(2^v_steps + 1)`
/// vertices, and the zero-area triangles where a patch's edge collapses to a
/// point are kept.
///
/// ```
/// use raytrace::mesh::tessellate_patches;
/// let patches = shading::teapot::teapot_patches();
/// let mesh = tessellate_patches(&patches, 2, 3); // 4 × 8 sub-patches per patch
/// assert_eq!(mesh.triangle_count(), 32 * 2 * 4 * 8);
/// assert_eq!(mesh.vertex_count(), 32 * 5 * 9);
/// ```
pub fn tessellate_patches(patches: &[BezierPatch], u_steps: u32, v_steps: u32) -> Mesh {
    // shading's grid cuts each square (i, j) into [a, d, c] and [a, c, b] with a = (i, j),
    // b = (i+1, j), c = (i+1, j+1), d = (i, j+1): with u along i, exactly (u0v0, u0v1, u1v1)
    // and (u0v0, u1v1, u1v0).
    shading::teapot::tessellate_grid(patches, 1 << u_steps, 1 << v_steps)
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
        assert_eq!(empty.primitives(), ShapePrimitives::Bounded(Vec::new()));
    }

    #[test]
    fn equal_steps_in_u_and_v_are_shadings_n_by_n_tessellation() {
        let patches = shading::teapot::teapot_patches();
        for steps in [0, 1, 4] {
            assert_eq!(
                tessellate_patches(&patches, steps, steps),
                shading::teapot::tessellate(&patches, 1 << steps)
            );
        }
    }

    #[test]
    fn each_sub_patch_is_cut_along_its_u0v0_u1v1_diagonal() {
        let patches = shading::teapot::teapot_patches();
        let mesh = tessellate_patches(&patches[..1], 1, 2);
        // 3 × 5 vertices, (u, v) = (i/2, j/4); the first sub-patch's two triangles.
        let uv = mesh.uvs.as_ref().unwrap();
        let corners = |t: usize| mesh.triangles[t].map(|i| uv[i as usize]);
        let (u0v0, u0v1, u1v1, u1v0) = (
            Vec2::new(0.0, 0.0),
            Vec2::new(0.0, 0.25),
            Vec2::new(0.5, 0.25),
            Vec2::new(0.5, 0.0),
        );
        assert_eq!(corners(0), [u0v0, u0v1, u1v1]);
        assert_eq!(corners(1), [u0v0, u1v1, u1v0]);
        assert_eq!(mesh.triangle_count(), 2 * 2 * 4);
        // The vertices are on the surface, with its exact normal.
        let p = patches[0];
        let last = mesh.positions.len() - 1;
        assert_eq!(mesh.positions[last], p.point(1.0, 1.0).as_vec3());
        assert_eq!(
            mesh.normals.as_ref().unwrap()[last],
            p.normal(1.0, 1.0).unwrap().as_vec3()
        );
    }
}
