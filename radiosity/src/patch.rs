//! Patches: the small planar pieces a radiosity scene is cut into (Eqs. 5.19-5.22).
//!
//! Radiosity assumes every surface is a perfect diffuse reflector and cuts it
//! into patches small enough that the light leaving each one, its radiosity
//! `B_i`, can be taken as constant over it. A patch has its own reflectance
//! `ρ_i` and emission `E_i`: `B_i = E_i + ρ_i H_i` (5.19), where the light
//! it gathers is `H_i = Σ_j F_ij B_j` (5.21), so
//! `B_i = E_i + ρ_i Σ_j F_ij B_j` (5.22).
//!
//! Geometry is `f64` here: the form factors and the solvers are checked
//! against closed forms to 10⁻⁶ and better, which `f32` cannot carry.

use glam::DVec3;

/// A planar convex polygon with a reflectance and an emission.
#[derive(Clone, Debug, PartialEq)]
pub struct Patch {
    /// The corners, counter-clockwise seen from the side the patch faces (its front).
    pub vertices: Vec<DVec3>,
    /// ρ: the fraction of incoming light reflected, per RGB channel, each in `[0, 1)`.
    pub reflectance: DVec3,
    /// E: the light the patch emits by itself (radiant exitance), per channel.
    pub emission: DVec3,
}

impl Patch {
    /// A patch from its corners (counter-clockwise seen from the front), reflectance and emission.
    pub fn new(vertices: Vec<DVec3>, reflectance: DVec3, emission: DVec3) -> Patch {
        debug_assert!(vertices.len() >= 3, "a patch has at least three corners");
        Patch {
            vertices,
            reflectance,
            emission,
        }
    }

    /// The vector area `½ Σ v_i × v_{i+1}`: its direction is the normal, its length the area.
    fn vector_area(&self) -> DVec3 {
        let n = self.vertices.len();
        (0..n)
            .map(|i| self.vertices[i].cross(self.vertices[(i + 1) % n]))
            .sum::<DVec3>()
            / 2.0
    }

    /// The area A_i.
    ///
    /// ```
    /// use radiosity::patch::Patch;
    /// use glam::DVec3;
    /// let square = Patch::new(vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y], DVec3::ZERO, DVec3::ZERO);
    /// assert_eq!(square.area(), 1.0);
    /// ```
    pub fn area(&self) -> f64 {
        self.vector_area().length()
    }

    /// The unit normal of the front side (right-hand rule on the corners).
    pub fn normal(&self) -> DVec3 {
        self.vector_area().normalize()
    }

    /// The centroid of the polygon's area.
    pub fn centre(&self) -> DVec3 {
        // Area-weighted centroids of the fan triangles from vertex 0.
        let v = &self.vertices;
        let (mut sum, mut total) = (DVec3::ZERO, 0.0);
        for i in 1..v.len() - 1 {
            let a = (v[i] - v[0]).cross(v[i + 1] - v[0]).length() / 2.0;
            sum += a * (v[0] + v[i] + v[i + 1]) / 3.0;
            total += a;
        }
        sum / total
    }
}

/// Patches from a triangle mesh, each triangle cut into `k²` similar triangles no longer than `target_size`.
///
/// A triangle whose longest edge is `e` is cut with `k = ⌈e / target_size⌉`
/// into `k²` triangles by the lines parallel to its edges at `1/k` steps,
/// so every patch keeps the triangle's orientation (front = counter-
/// clockwise) and the patch areas add up to the mesh's. All patches get the
/// same `reflectance` and `emission`. Zero-area triangles give no patches.
/// (Quads can be given as two triangles; the Cornell box's quads are cut
/// into quads by [`crate::cornell`].)
///
/// ```
/// use radiosity::patch::patches_from_mesh;
/// use glam::{DVec3, Vec3};
/// let tri = shading::Mesh::from_triangles(vec![Vec3::ZERO, Vec3::X * 2.0, Vec3::Y * 2.0], vec![[0, 1, 2]]);
/// let patches = patches_from_mesh(&tri, 1.0, DVec3::splat(0.5), DVec3::ZERO);
/// // The longest edge is 2√2, so k = 3: nine patches of area 2/9 each.
/// assert_eq!(patches.len(), 9);
/// assert!((patches.iter().map(|p| p.area()).sum::<f64>() - 2.0).abs() < 1e-6);
/// ```
pub fn patches_from_mesh(
    mesh: &shading::Mesh,
    target_size: f64,
    reflectance: DVec3,
    emission: DVec3,
) -> Vec<Patch> {
    assert!(target_size > 0.0, "the target size must be positive");
    let mut patches = Vec::new();
    for t in 0..mesh.triangle_count() {
        let [a, b, c] = mesh.triangle_positions(t).map(|p| p.as_dvec3());
        if (b - a).cross(c - a).length() == 0.0 {
            continue;
        }
        let longest = (b - a).length().max((c - b).length()).max((a - c).length());
        let k = (longest / target_size).ceil().max(1.0) as usize;
        // The point with barycentric steps (i, j) from a towards b and c.
        let at = |i: usize, j: usize| {
            a + (b - a) * (i as f64 / k as f64) + (c - a) * (j as f64 / k as f64)
        };
        for i in 0..k {
            for j in 0..k - i {
                patches.push(Patch::new(
                    vec![at(i, j), at(i + 1, j), at(i, j + 1)],
                    reflectance,
                    emission,
                ));
                if i + j + 1 < k {
                    patches.push(Patch::new(
                        vec![at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)],
                        reflectance,
                        emission,
                    ));
                }
            }
        }
    }
    patches
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn patches_from_a_mesh_cover_its_area_keep_its_orientation_and_respect_the_target_size() {
        let mesh = shading::sphere::icosphere(1);
        let target = 0.2;
        let patches = patches_from_mesh(&mesh, target, DVec3::splat(0.5), DVec3::ZERO);
        let area: f64 = patches.iter().map(Patch::area).sum();
        assert!(
            (area - mesh.surface_area() as f64).abs() < 1e-5 * area,
            "{area}"
        );
        for p in &patches {
            // Outward, like the sphere's faces, and no edge longer than the target.
            assert!(p.normal().dot(p.centre()) > 0.0);
            let v = &p.vertices;
            for e in 0..3 {
                assert!((v[e] - v[(e + 1) % 3]).length() <= target + 1e-9);
            }
        }
    }

    #[test]
    fn a_zero_area_triangle_gives_no_patch() {
        let mesh = shading::Mesh::from_triangles(
            vec![Vec3::ZERO, Vec3::X, Vec3::X * 2.0],
            vec![[0, 1, 2]],
        );
        assert!(patches_from_mesh(&mesh, 0.5, DVec3::ONE, DVec3::ZERO).is_empty());
    }
}
