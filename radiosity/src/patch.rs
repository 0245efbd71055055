//! Patches: the small planar pieces a radiosity scene is cut into (Eq. 5.19).
//!
//! Radiosity assumes every surface is a perfect diffuse reflector and cuts it
//! into patches small enough that the light leaving each one, its radiosity
//! `B_i`, can be taken as constant over it. A patch has its own reflectance
//! `ρ_i` and emission `E_i`, and the system (5.19) says
//! `B_i = E_i + ρ_i Σ_j F_ij B_j`.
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
