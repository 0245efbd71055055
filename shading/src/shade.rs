//! What the three shading methods share: a lit mesh, and the choice of method.
//!
//! The chapter shades a polygon mesh in one of three ways, which differ in
//! *where* the lighting model of section 5.1 is evaluated:
//!
//! | method | lighting evaluated | interpolated across a triangle | module | figure |
//! |---|---|---|---|---|
//! | flat | once per triangle, with its face normal | nothing | [`crate::flat`] | Fig. 5.12 |
//! | Gouraud | at each vertex, with its vertex normal | the intensities, along edges then scan lines | [`crate::gouraud`] | Fig. 5.14 |
//! | Phong | at each pixel | the normals (renormalised per pixel) and positions | [`crate::phong_shading`] | Fig. 5.16 |
//!
//! Each works with any [`LightingModel`] of the `lighting` crate (table 5.1,
//! exercise 5).

use crate::camera::Camera;
use crate::mesh::Mesh;
use crate::raster::FrameBuffer;
use glam::Vec3;
use lighting::local::{ShadingPoint, local_illumination};
use lighting::{Color, Light, LightingModel, Material};

/// The chapter's three ways of shading a polygon mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ShadingMode {
    /// One intensity per triangle (Fig. 5.12).
    Flat,
    /// Intensities at the vertices, interpolated (Fig. 5.14).
    Gouraud,
    /// Normals interpolated and the lighting model evaluated per pixel (Fig. 5.16).
    Phong,
}

impl ShadingMode {
    /// The three methods, in the chapter's order.
    pub const ALL: [ShadingMode; 3] = [ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong];

    /// The method's name in lower case, for file names and charts.
    pub fn name(self) -> &'static str {
        match self {
            ShadingMode::Flat => "flat",
            ShadingMode::Gouraud => "gouraud",
            ShadingMode::Phong => "phong",
        }
    }
}

/// A mesh and everything needed to light it: the scene of a shading figure.
///
/// The mesh must carry vertex normals (`mesh.normals`) for Gouraud and
/// Phong shading: from the surface (the teapot's patch derivatives, the
/// sphere's exact normals) or averaged ([`crate::vertex_normals`]). Lighting
/// is one-sided: a triangle seen from behind is lit with the normal it has.
#[derive(Clone, Copy, Debug)]
pub struct Scene<'a> {
    /// The mesh, in world coordinates.
    pub mesh: &'a Mesh,
    /// Its material (Ka, Kd, Ks, n; the colour C).
    pub material: Material,
    /// Which terms of the lighting model to evaluate.
    pub model: LightingModel,
    /// The ambient light I_a.
    pub ambient_light: Color,
    /// The lights.
    pub lights: &'a [Light],
}

impl Scene<'_> {
    /// The lighting model at `position` with unit `normal`, seen from `eye` (Eqs. 5.12-5.13).
    ///
    /// A zero normal (a degenerate triangle or vertex) gets the ambient term only.
    pub fn illuminate(&self, position: Vec3, normal: Vec3, eye: Vec3) -> Color {
        let ambient = self.material.k_a * self.material.color * self.ambient_light;
        let (Some(normal), Some(to_viewer)) =
            (normal.try_normalize(), (eye - position).try_normalize())
        else {
            return ambient;
        };
        let at = ShadingPoint {
            position,
            normal,
            to_viewer,
        };
        local_illumination(
            self.model,
            &self.material,
            self.material.color,
            self.ambient_light,
            self.lights,
            &at,
        )
    }

    /// The vertex normals, checked.
    ///
    /// # Panics
    /// If the mesh has no normals, or not one per vertex: a programming error
    /// (compute them with [`crate::vertex_normals`] first).
    pub fn normals(&self) -> &[Vec3] {
        let normals =
            self.mesh.normals.as_deref().expect(
                "Gouraud and Phong shading need vertex normals: see shading::vertex_normals",
            );
        assert_eq!(
            normals.len(),
            self.mesh.positions.len(),
            "one normal per vertex"
        );
        normals
    }
}

/// Renders `scene` as `camera` sees it into `target` with the chosen method.
///
/// `target` is not cleared first (so several draws can share it); its size
/// is the viewport, and `camera.aspect` should be its width over height.
///
/// ```
/// use shading::shade::{render, Scene, ShadingMode};
/// use shading::{camera::Camera, raster::FrameBuffer, sphere::icosphere};
/// use lighting::{Light, LightingModel, Material, Vec3};
/// let mesh = icosphere(2);
/// let lights = [Light::Directional { to_light: Vec3::Z, intensity: Vec3::ONE }];
/// let scene = Scene { mesh: &mesh, material: Material::default(), model: LightingModel::Lambert,
///                     ambient_light: Vec3::ZERO, lights: &lights };
/// let camera = Camera { aspect: 1.0, ..Camera::default() }; // from (0, 0, 5), looking at the sphere
/// let mut image = FrameBuffer::new(32, 32, Vec3::ZERO);
/// render(&scene, &camera, ShadingMode::Phong, &mut image);
/// // The centre faces the light: Kd·cos 0 ≈ 0.8.
/// assert!((image.pixel(16, 16).x - 0.8).abs() < 0.01);
/// ```
pub fn render(scene: &Scene, camera: &Camera, mode: ShadingMode, target: &mut FrameBuffer<Color>) {
    match mode {
        ShadingMode::Flat => crate::flat::flat(scene, camera, target),
        ShadingMode::Gouraud => crate::gouraud::gouraud(scene, camera, target),
        ShadingMode::Phong => crate::phong_shading::phong_shading(scene, camera, target),
    }
}
