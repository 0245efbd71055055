//! Texture mapping: from a surface's parameters (u, v) to texture coordinates (s, t), and on to an attribute.
//!
//! The chapter writes a texture map as the composition of two maps: the
//! surface's own parametrisation, which gives each surface point its (u, v),
//! and a map `f(u, v) → (s, t)` into the texture `T(s, t)`. The colour (or
//! another attribute) at the point is `T(f(u, v))`.
//!
//! - [`LinearMap`] is the general f of this crate: `s = a·u + b`, `t = c·v + d`
//!   (a scale that repeats the texture, an offset that moves it).
//! - **The sphere** ([`sphere_st`]): (u, v) = (longitude, latitude) of
//!   [`raytrace::sphere::Sphere::uv`], `u = ½ + atan2(N_x, N_z)/2π`,
//!   `v = ½ + asin(N_y)/π`, used as (s, t) directly: t runs up, from the south
//!   pole (t = 0) to the north pole (t = 1), as a texture's t runs up its
//!   image, and s runs east (towards +x from the +z side) with the seam at −z.
//! - **The teapot** ([`teapot_patch_st`]): each of Newell's 32 Bezier
//!   patches has its own (u, v) in `[0, 1]²` ([`shading::teapot::tessellate`]
//!   stores it as the mesh's uvs). On the body, u runs *down*, from the rim
//!   (u = 0) towards the base (u = 1), and v runs a quarter turn around the
//!   axis, from the +x side (v = 0) to the +z side (v = 1) on patch 4 (a
//!   test pins both). So `(s, t) = (v, 1 − u)`: t up the body, s around it;
//!   each patch shows the whole texture once, so it repeats four times around
//!   the body and once on each of its two rows of patches.
//!
//! **Which attribute.** A colour texture changes C, the colour that filters
//! the ambient and diffuse terms (`Ka·Ia·C + Kd·C·(N·L)`), and leaves the
//! highlight white: [`TextureHook`] does it in the ray tracer through its
//! per-hit hook. The same look-up can drive any other coefficient. The
//! tracer's hook carries only the colour and the normal (so there the
//! "other attribute" is the normal: [`crate::bump::BumpHook`]), and the
//! rasterizer's fragment function can change anything: [`phong_shading_mapped`]
//! looks up a *specular map* that scales Ks per pixel, next to the colour
//! map. [`HookChain`] applies several hooks in turn (a colour texture and a
//! bump map on one surface, Fig. 5.28).

use crate::procedural::ColorTexture;
use glam::{Vec2, Vec3};
use lighting::Color;
use raytrace::Hit;
use raytrace::tracer::{HitHook, SurfaceAttributes};
use shading::Scene;
use shading::camera::Camera;
use shading::clip::ClipVertex;
use shading::raster::{FrameBuffer, Rasterizer};

/// The linear map `f(u, v) = (scale.x·u + offset.x, scale.y·v + offset.y)` from (u, v) to (s, t).
///
/// ```
/// use texture::mapping::LinearMap;
/// use glam::Vec2;
/// let four_times = LinearMap { scale: Vec2::splat(4.0), offset: Vec2::ZERO };
/// assert_eq!(four_times.apply(Vec2::new(0.5, 0.25)), Vec2::new(2.0, 1.0));
/// assert_eq!(LinearMap::IDENTITY.apply(Vec2::new(0.3, 0.7)), Vec2::new(0.3, 0.7));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearMap {
    /// How many times the texture repeats per unit of u and of v.
    pub scale: Vec2,
    /// Where (u, v) = (0, 0) lands in the texture.
    pub offset: Vec2,
}

impl LinearMap {
    /// `(s, t) = (u, v)`.
    pub const IDENTITY: LinearMap = LinearMap {
        scale: Vec2::ONE,
        offset: Vec2::ZERO,
    };

    /// `(s, t) = scale·(u, v) + offset`, componentwise.
    pub fn apply(&self, uv: Vec2) -> Vec2 {
        self.scale * uv + self.offset
    }
}

impl Default for LinearMap {
    /// The identity.
    fn default() -> Self {
        LinearMap::IDENTITY
    }
}

/// The sphere's (s, t) at a point with outward unit `normal`: raytrace's (longitude, latitude).
///
/// ```
/// use texture::mapping::sphere_st;
/// use glam::{Vec2, Vec3};
/// assert_eq!(sphere_st(Vec3::Z), Vec2::new(0.5, 0.5)); // facing the default camera: the texture's centre
/// assert_eq!(sphere_st(Vec3::Y).y, 1.0);               // the north pole: the top of the image
/// ```
pub fn sphere_st(normal: Vec3) -> Vec2 {
    raytrace::sphere::Sphere::uv(normal)
}

/// The teapot patch's (s, t) from its (u, v): `(v, 1 − u)`, so that t runs up the body and s around it.
///
/// ```
/// use texture::mapping::teapot_patch_st;
/// use glam::Vec2;
/// assert_eq!(teapot_patch_st(Vec2::new(0.0, 0.25)), Vec2::new(0.25, 1.0)); // u = 0: the patch's top edge
/// ```
pub fn teapot_patch_st(uv: Vec2) -> Vec2 {
    Vec2::new(uv.y, 1.0 - uv.x)
}

/// How a hook finds (s, t) at a hit: the chapter's f(u, v), from the hit's (u, v) or its normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mapping {
    /// `f(hit.uv)`: a sphere's (longitude, latitude), a plane's in-plane coordinates, a mesh's uvs.
    Parameters(LinearMap),
    /// `f(sphere_st(hit.normal))`: the sphere's (u, v) computed from the normal, for a tessellated sphere.
    SphereFromNormal(LinearMap),
    /// `f(teapot_patch_st(hit.uv))`: a teapot mesh whose uvs are its patches' (u, v).
    TeapotPatch(LinearMap),
}

impl Mapping {
    /// The texture coordinates (s, t) at `hit`.
    ///
    /// ```
    /// use texture::mapping::{LinearMap, Mapping};
    /// use raytrace::{sphere::Sphere, Intersect, Ray};
    /// use glam::{Vec2, Vec3};
    /// let ball = Sphere::new(Vec3::ZERO, 1.0);
    /// let hit = ball.intersect(&Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::NEG_Z), 0.0, f32::INFINITY).unwrap();
    /// let twice = LinearMap { scale: Vec2::splat(2.0), offset: Vec2::ZERO };
    /// assert_eq!(Mapping::Parameters(twice).st(&hit), Vec2::new(1.0, 1.0));
    /// ```
    pub fn st(&self, hit: &Hit) -> Vec2 {
        match self {
            Mapping::Parameters(f) => f.apply(hit.uv),
            Mapping::SphereFromNormal(f) => f.apply(sphere_st(hit.normal)),
            Mapping::TeapotPatch(f) => f.apply(teapot_patch_st(hit.uv)),
        }
    }
}

/// The tracer's per-hit hook of a colour texture: C becomes `C·T(f(u, v))` (OpenGL's "modulate").
///
/// The texture's colour multiplies the material's colour C componentwise
/// (with a white C it replaces it), so it filters the ambient and diffuse
/// terms `Ka·Ia·C + Kd·C·(N·L)` and leaves the highlight `Ks·(N·H)^n`
/// alone; the normal is unchanged, so the shading's geometry, the
/// highlight's shape and the silhouette are those of the plain surface.
pub struct TextureHook<T> {
    /// T(s, t).
    pub texture: T,
    /// f(u, v).
    pub mapping: Mapping,
}

impl<T: ColorTexture> HitHook for TextureHook<T> {
    fn attributes(&self, hit: &Hit, base: SurfaceAttributes) -> SurfaceAttributes {
        let st = self.mapping.st(hit);
        SurfaceAttributes {
            color: base.color * self.texture.color(st.x, st.y),
            ..base
        }
    }
}

/// Several hooks applied in order, each given the attributes the previous one returned.
///
/// A colour texture followed by a bump map changes both C and the normal (Fig. 5.28).
pub struct HookChain(pub Vec<Box<dyn HitHook>>);

impl HitHook for HookChain {
    fn attributes(&self, hit: &Hit, base: SurfaceAttributes) -> SurfaceAttributes {
        self.0
            .iter()
            .fold(base, |attributes, hook| hook.attributes(hit, attributes))
    }
}

/// The attribute maps of [`phong_shading_mapped`]: textures for C and for Ks, and the map from (u, v) to (s, t).
pub struct AttributeMaps<'a> {
    /// Multiplies the material's colour C (ambient and diffuse), if any.
    pub color: Option<&'a dyn ColorTexture>,
    /// A specular map: its red channel multiplies Ks (0 = matte there, 1 = the material's Ks), if any.
    pub specular: Option<&'a dyn ColorTexture>,
    /// f(u, v) → (s, t), applied to the mesh's interpolated uvs.
    pub st: &'a (dyn Fn(Vec2) -> Vec2 + Sync),
}

/// Phong shading with texture maps: position, normal and (u, v) interpolated, C and Ks looked up per pixel.
///
/// The rasterizer's fragment function is the place where *any* attribute
/// can come from a texture: here the colour `C·T_color(s, t)` and the
/// specular coefficient `Ks·T_specular(s, t).r`, then the lighting model of
/// [`Scene::illuminate`] with that material. Without maps it draws what
/// [`shading::phong_shading::phong_shading`] draws.
///
/// # Panics
/// If the mesh has no vertex normals or no uvs.
pub fn phong_shading_mapped(
    scene: &Scene,
    camera: &Camera,
    maps: &AttributeMaps,
    target: &mut FrameBuffer<Color>,
) {
    let mesh = scene.mesh;
    let normals = scene.normals();
    let uvs = mesh
        .uvs
        .as_deref()
        .expect("texture mapping needs the mesh's (u, v)");
    let eye = camera.look_from;
    let view_projection = camera.view_projection();
    let vertices: Vec<ClipVertex<(Vec3, Vec3, Vec2)>> = mesh
        .positions
        .iter()
        .zip(normals)
        .zip(uvs)
        .map(|((&p, &n), &uv)| ClipVertex {
            position: view_projection * p.extend(1.0),
            varying: (p, n, uv),
        })
        .collect();
    Rasterizer::default().draw(target, &vertices, &mesh.triangles, |f| {
        let (position, normal, uv) = f.varying;
        let st = (maps.st)(uv);
        let mut material = scene.material;
        if let Some(color) = maps.color {
            material.color *= color.color(st.x, st.y);
        }
        if let Some(specular) = maps.specular {
            material.k_s *= specular.color(st.x, st.y).x;
        }
        let textured = Scene { material, ..*scene };
        Some(textured.illuminate(position, normal, eye))
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::procedural::Checker;
    use lighting::{Light, LightingModel, Material};
    use raytrace::sphere::Sphere;
    use raytrace::{Intersect, Ray};
    use shading::teapot::teapot_patches;

    #[test]
    fn on_the_teapot_body_u_runs_down_and_v_runs_around_from_x_to_z() {
        let body = teapot_patches()[4];
        let (top, bottom) = (body.point(0.0, 0.5), body.point(1.0, 0.5));
        assert!(
            top.y > bottom.y + 1.0,
            "u = 0 is the rim: {top} above {bottom}"
        );
        let (start, end) = (body.point(0.5, 0.0), body.point(0.5, 1.0));
        assert!(
            start.z.abs() < 1e-9 && start.x > 1.0,
            "v = 0 on the +x side: {start}"
        );
        assert!(
            end.x.abs() < 1e-9 && end.z > 1.0,
            "v = 1 on the +z side: {end}"
        );
        // So t = 1 − u runs up the body and s = v around it.
        let st_top = teapot_patch_st(Vec2::new(0.0, 0.5));
        let st_bottom = teapot_patch_st(Vec2::new(1.0, 0.5));
        assert!(st_top.y > st_bottom.y);
    }

    #[test]
    fn the_teapot_mesh_carries_each_patchs_u_v_as_its_texture_coordinates() {
        let mesh = shading::teapot::teapot(2);
        let uvs = mesh.uvs.as_ref().unwrap();
        // Patch 4's vertex (i, j) = (0, 2): u = 0, v = 1, at the rim on the +z side.
        let k = 4 * 9 + 2;
        assert_eq!(uvs[k], Vec2::new(0.0, 1.0));
        assert!((mesh.positions[k] - Vec3::new(0.0, 2.4, 1.5)).length() < 1e-5);
    }

    #[test]
    fn the_sphere_maps_the_north_pole_to_the_top_of_the_texture_and_east_to_the_right() {
        let st_north = sphere_st(Vec3::new(0.0, 0.99, 0.141).normalize());
        assert!(st_north.y > 0.9);
        let (front, east) = (sphere_st(Vec3::Z), sphere_st(Vec3::X));
        assert!(east.x > front.x);
    }

    fn hit_on_unit_sphere(direction: Vec3) -> Hit {
        Sphere::new(Vec3::ZERO, 1.0)
            .intersect(&Ray::new(-4.0 * direction, direction), 0.0, f32::INFINITY)
            .unwrap()
    }

    #[test]
    fn a_colour_texture_hook_changes_the_colour_and_not_the_normal() {
        let hook = TextureHook {
            texture: Checker::new(Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 1.0), 8, 4),
            mapping: Mapping::Parameters(LinearMap::IDENTITY),
        };
        let hit = hit_on_unit_sphere(Vec3::new(0.1, -0.2, -1.0).normalize());
        let base = SurfaceAttributes {
            color: Vec3::splat(0.5),
            normal: hit.normal,
        };
        let out = hook.attributes(&hit, base);
        assert_eq!(out.normal, base.normal);
        assert!(out.color == Vec3::new(0.5, 0.0, 0.0) || out.color == Vec3::new(0.0, 0.0, 0.5));
    }

    #[test]
    fn mapping_from_the_normal_agrees_with_the_spheres_own_parameters() {
        for d in [Vec3::new(0.3, 0.2, -1.0), Vec3::new(-0.5, 0.6, 0.2)] {
            let hit = hit_on_unit_sphere(d.normalize());
            let f = LinearMap::IDENTITY;
            let a = Mapping::Parameters(f).st(&hit);
            let b = Mapping::SphereFromNormal(f).st(&hit);
            assert!((a - b).length() < 1e-6);
        }
    }

    #[test]
    fn a_specular_map_switches_the_highlight_on_and_off_by_its_texels() {
        // The teapot, Phong shaded three times: Ks everywhere, Ks nowhere, and
        // a checker specular map. Every mapped pixel is one of the other two.
        let mesh = shading::teapot::teapot(4);
        let lights = [Light::Point {
            position: Vec3::new(3.0, 5.0, 6.0),
            intensity: Vec3::ONE,
        }];
        let shiny = Material {
            k_s: 0.8,
            shininess: 30.0,
            ..Material::default()
        };
        let scene = Scene {
            mesh: &mesh,
            material: shiny,
            model: LightingModel::BlinnPhong,
            ambient_light: Vec3::splat(0.2),
            lights: &lights,
        };
        let camera = Camera {
            look_from: Vec3::new(0.0, 3.0, 9.0),
            look_at: Vec3::new(0.0, 1.2, 0.0),
            ..Camera::default()
        };
        let render = |scene: &Scene, maps: &AttributeMaps| {
            let mut target = FrameBuffer::new(64, 48, Vec3::ZERO);
            phong_shading_mapped(scene, &camera, maps, &mut target);
            target
        };
        let st = |uv: Vec2| teapot_patch_st(uv);
        let no_maps = AttributeMaps {
            color: None,
            specular: None,
            st: &st,
        };
        let with_ks = render(&scene, &no_maps);
        let matte = Scene {
            material: Material { k_s: 0.0, ..shiny },
            ..scene
        };
        let without_ks = render(&matte, &no_maps);
        let checker = Checker::new(Vec3::ONE, Vec3::ZERO, 4, 4);
        let mapped = render(
            &scene,
            &AttributeMaps {
                color: None,
                specular: Some(&checker),
                st: &st,
            },
        );
        let (mut lit, mut dull) = (0, 0);
        for ((&m, &a), &b) in mapped
            .pixels()
            .iter()
            .zip(with_ks.pixels())
            .zip(without_ks.pixels())
        {
            let is_a = (m - a).abs().max_element() < 1e-6;
            let is_b = (m - b).abs().max_element() < 1e-6;
            assert!(is_a || is_b, "{m} is neither {a} nor {b}");
            if a != b {
                if is_a {
                    lit += 1;
                } else {
                    dull += 1;
                }
            }
        }
        // The highlight is seen both where the map is white and where it is black.
        assert!(lit > 5 && dull > 5, "lit {lit}, dull {dull}");
        // And without maps the function draws exactly what Phong shading draws.
        let mut phong = FrameBuffer::new(64, 48, Vec3::ZERO);
        shading::phong_shading::phong_shading(&scene, &camera, &mut phong);
        assert_eq!(phong.pixels(), with_ks.pixels());
    }
}
