//! Whitted's ray tracer: `RayTrace(R, ratio, depth)` of section 5.3.2.
//!
//! The chapter's pseudo-code, with the scene files' conventions made exact:
//!
//! ```text
//! RayTrace(R, ratio, depth):
//!     if ratio < THRESHOLD: return black           -- exit 1: contributes too little
//!     if depth > MAXDEPTH:  return black           -- exit 2: too deep
//!     find the nearest hit P of R (t > ray_epsilon)
//!     if none: return background                   -- exit 3: R leaves the scene
//!     I = local colour at P, with a shadow ray per light   (5.13, 5.15-5.16)
//!     if ks > 0: I += ks · RayTrace(reflected ray,   ratio·ks, depth + 1)
//!     if kt > 0: I += kt · RayTrace(transmitted ray, ratio·kt, depth + 1)
//!     return I                                     -- Whitted's model (5.14)
//! ```
//!
//! - `ratio` (here `weight`) is the product of the ks / kt factors along the
//!   path from the eye, 1 for the primary ray; THRESHOLD is the scene's
//!   `min_weight` and MAXDEPTH its `max_depth` (the primary ray is depth 1).
//! - The local colour is the lighting crate's Blinn-Phong model,
//!   `I = Ka·Ia·C + Σ_i f_i·I_i·(Kd·C·(N·L_i) + Ks·(N·H_i)^n)`, where N is the
//!   unit normal turned to face the incoming ray (`N·D < 0`), V = −D, and a
//!   light adds its terms only where `N·L_i > 0` (and the highlight only where
//!   `N·H_i > 0`): [`lighting::local::local_illumination_shadowed`].
//! - Shadows (5.15-5.16): `f_i = 0` if *any* object — opaque or transparent,
//!   the shaded one included — is hit by the segment from P towards light i
//!   at `shadow_epsilon < t < |light_i − P| − shadow_epsilon`, else 1.
//! - Reflection: the mirror direction of the chapter's Eq. (5.10),
//!   `R = 2(N·L)N − L` ([`lighting::reflect`]), with `L = −D` pointing away
//!   from the surface towards where the ray came from; that is `D − 2(D·N)N`,
//!   traced from P.
//! - Refraction: the outward normal's sign tells whether the ray enters the
//!   solid (`D·N_out < 0`, relative index `r = 1/η`) or leaves it (`r = η`);
//!   Snell's law by [`lighting::refract`]. On total internal reflection
//!   (`k < 0`: impossible in exact arithmetic for a ray leaving a sphere it
//!   entered, but it happens near the critical angle in f32) the mirror ray is
//!   traced with weight 1 *in place of* the transmitted ray, and the ks
//!   reflection is not traced (POV-Ray's rule).
//! - Secondary rays start exactly at P and ignore hits at `t < ray_epsilon`.
//!
//! An area light is a grid of point lights ([`AreaLight`]): a point that sees
//! all of them is lit, one that sees none is in the umbra, and one that sees
//! some is in the penumbra (Fig. 5.21).
//!
//! Every ray finds its hits through the scene's acceleration structure
//! (section 5.3.5): the [`World`]'s [`Objects`] hold one [`Accelerator`]
//! over all the spheres and triangles of the scene, with the unbounded
//! planes beside it; a shadow ray stops at the first blocker it finds.
//!
//! [`Accelerator`]: crate::accel::Accelerator
//!
//! The tracer calls a per-hit hook ([`HitHook`]) where a surface's colour or
//! normal can be computed at the hit point (the checker of the scene files,
//! and the textures of section 5.4).

use crate::hit::Hit;
use crate::objects::{Objects, Shape};
use crate::offset::{RAY_EPSILON, SHADOW_EPSILON};
use crate::ray::Ray;
use crate::ray_tree::{RayHit, RayKind, RayNode};
use glam::Vec3;
use lighting::local::{ShadingPoint, local_illumination_shadowed};
use lighting::{Color, Light, LightingModel, Material};

/// The knobs of the recursion and of the epsilons: the scene file's `render` block.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TraceSettings {
    /// MAXDEPTH: the deepest level traced (the primary ray is level 1; 1 = ray casting).
    pub max_depth: u32,
    /// THRESHOLD: rays whose weight (the product of ks / kt along the path) is
    /// below this are not traced.
    pub min_weight: f32,
    /// Primary and secondary rays ignore hits at `t < ray_epsilon`, so that a
    /// ray leaving a surface does not hit that surface again at `t ≈ 0` from
    /// rounding of its origin (a speckled image).
    pub ray_epsilon: f32,
    /// Shadow rays count occluders only at `shadow_epsilon < t < distance − shadow_epsilon`:
    /// without it the surface shadows itself where rounding puts P just below
    /// it (shadow acne), and the light's own position would count.
    pub shadow_epsilon: f32,
}

impl Default for TraceSettings {
    /// The values of `spheres.json`: depth 8, THRESHOLD 0.004, epsilons [`RAY_EPSILON`] and [`SHADOW_EPSILON`].
    fn default() -> Self {
        TraceSettings {
            max_depth: 8,
            min_weight: 0.004,
            ray_epsilon: RAY_EPSILON,
            shadow_epsilon: SHADOW_EPSILON,
        }
    }
}

/// A surface's attributes at a hit point, which a [`HitHook`] may change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceAttributes {
    /// C: the colour filtering the ambient and diffuse terms.
    pub color: Color,
    /// The unit shading normal, pointing out of the surface.
    pub normal: Vec3,
}

/// The per-hit hook: computes a surface's attributes (colour, normal) at the hit point.
///
/// Textures (section 5.4) and the scene files' checker implement it.
pub trait HitHook: Send + Sync {
    /// The attributes at `hit`, given the material's (`base`: its colour and the geometric normal).
    fn attributes(&self, hit: &Hit, base: SurfaceAttributes) -> SurfaceAttributes;
}

/// One thing in the scene: a shape, its material and an optional per-hit hook.
pub struct Object {
    /// The geometry: a sphere, a plane, a triangle, a mesh, a sphereflake (anything that is a [`Shape`]).
    pub shape: Box<dyn Shape>,
    /// Ka, Kd, Ks, n, ks (`k_r`), kt (`k_t`), η and the colour C.
    pub material: Material,
    /// Computes the colour (or normal) at a hit point, e.g. a checker texture.
    pub hook: Option<Box<dyn HitHook>>,
}

impl std::fmt::Debug for Object {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Object")
            .field("material", &self.material)
            .field("hook", &self.hook.is_some())
            .finish_non_exhaustive()
    }
}

/// A rectangular area light, modelled as a grid of point lights (Fig. 5.21).
///
/// The rectangle is `corner + a·edge_u + b·edge_v`, `0 ≤ a, b ≤ 1`; it is
/// replaced by `samples_u × samples_v` point lights at the centres of its
/// cells, each with `intensity / (samples_u·samples_v)`, so the total is
/// `intensity` whatever the grid.
///
/// ```
/// use raytrace::tracer::AreaLight;
/// use glam::Vec3;
/// let panel = AreaLight { corner: Vec3::ZERO, edge_u: Vec3::X, edge_v: Vec3::Z, samples_u: 2, samples_v: 2, intensity: Vec3::ONE };
/// let lights = panel.point_lights();
/// assert_eq!(lights.len(), 4);
/// assert_eq!(lights[0], lighting::Light::Point { position: Vec3::new(0.25, 0.0, 0.25), intensity: Vec3::splat(0.25) });
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AreaLight {
    /// One corner of the rectangle.
    pub corner: Vec3,
    /// The first edge from `corner`.
    pub edge_u: Vec3,
    /// The second edge from `corner`.
    pub edge_v: Vec3,
    /// Point lights along `edge_u`, ≥ 1.
    pub samples_u: u32,
    /// Point lights along `edge_v`, ≥ 1.
    pub samples_v: u32,
    /// The whole light's intensity, shared equally by its point lights.
    pub intensity: Color,
}

impl AreaLight {
    // ANCHOR: point_lights
    /// The grid of point lights that stands for this light, row by row along `edge_u`.
    pub fn point_lights(&self) -> Vec<Light> {
        let (nu, nv) = (self.samples_u.max(1), self.samples_v.max(1));
        let intensity = self.intensity / (nu * nv) as f32;
        (0..nv)
            .flat_map(|b| (0..nu).map(move |a| (a, b)))
            .map(|(a, b)| Light::Point {
                position: self.corner
                    + (a as f32 + 0.5) / nu as f32 * self.edge_u
                    + (b as f32 + 0.5) / nv as f32 * self.edge_v,
                intensity,
            })
            .collect()
    }
    // ANCHOR_END: point_lights
}

/// Everything the rays can meet: the objects, the lights, the ambient light and the background.
///
/// ```
/// use raytrace::tracer::{Object, World};
/// use raytrace::{sphere::Sphere, Ray};
/// use glam::Vec3;
/// let ball = Object { shape: Box::new(Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0)), material: Default::default(), hook: None };
/// let world = World {
///     objects: vec![ball].into(), // builds the acceleration structure (bvh_sah) over the objects
///     lights: Vec::new(),
///     ambient_light: Vec3::ONE,
///     background: Vec3::ZERO,
/// };
/// assert_eq!(world.closest_hit(&Ray::new(Vec3::ZERO, -Vec3::Z), 1e-4, f32::INFINITY).unwrap().1, 0);
/// ```
#[derive(Debug, Default)]
pub struct World {
    /// The objects, in the scene file's order (a [`RayHit`] names them by index), and the
    /// acceleration structure over them: `vec![...].into()` or `Objects::with_accelerator(...)`.
    pub objects: Objects,
    /// The point (and directional) lights; area lights already expanded.
    pub lights: Vec<Light>,
    /// I_a.
    pub ambient_light: Color,
    /// The colour of a ray that hits nothing.
    pub background: Color,
}

impl World {
    /// The nearest hit with `t_min < t < t_max` over all objects, and the index of the object hit ([`Objects::closest_hit`]).
    pub fn closest_hit(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<(Hit, usize)> {
        self.objects.closest_hit(ray, t_min, t_max)
    }

    /// Whether anything is hit with `t_min < t < t_max`: what a shadow ray asks; it stops at the first blocker ([`Objects::any_hit`]).
    pub fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32) -> bool {
        self.objects.any_hit(ray, t_min, t_max)
    }
}

/// Whitted's tracer: a world and the settings of its recursion.
#[derive(Debug, Default)]
pub struct Tracer {
    /// What the rays meet.
    pub world: World,
    /// MAXDEPTH, THRESHOLD and the epsilons.
    pub settings: TraceSettings,
}

impl Tracer {
    /// `RayTrace(R, ratio, depth)`: the colour seen along `ray` (see the module doc).
    ///
    /// - `ray`: the ray R (unit direction);
    /// - `weight`: the chapter's `ratio`, the product of ks / kt along the path (1 for a primary ray);
    /// - `depth`: the ray's level (1 for a primary ray).
    ///
    /// Black when `weight < min_weight` or `depth > max_depth`, the background
    /// when the ray hits nothing.
    ///
    /// ```
    /// use raytrace::tracer::Tracer;
    /// use raytrace::Ray;
    /// use glam::Vec3;
    /// let mut tracer = Tracer::default();
    /// tracer.world.background = Vec3::new(0.1, 0.2, 0.3);
    /// let ray = Ray::new(Vec3::ZERO, Vec3::NEG_Z);
    /// assert_eq!(tracer.ray_trace(&ray, 1.0, 1), Vec3::new(0.1, 0.2, 0.3)); // exit 3: no hit
    /// assert_eq!(tracer.ray_trace(&ray, 0.001, 1), Vec3::ZERO); // exit 1: below THRESHOLD
    /// assert_eq!(tracer.ray_trace(&ray, 1.0, 9), Vec3::ZERO); // exit 2: deeper than MAXDEPTH
    /// ```
    #[doc(alias = "RayTrace")]
    pub fn ray_trace(&self, ray: &Ray, weight: f32, depth: u32) -> Color {
        self.trace::<false>(ray, weight, depth, RayKind::Primary).0
    }

    /// The ray tree of `ray` traced as a primary ray (Fig. 5.20); `None` if it is not traced at all.
    ///
    /// The same decisions as [`Tracer::ray_trace`], recorded; the root's
    /// colour is what `ray_trace(ray, 1.0, 1)` returns.
    pub fn ray_tree(&self, ray: &Ray) -> Option<RayNode> {
        self.trace::<true>(ray, 1.0, 1, RayKind::Primary).1
    }

    /// The tracer's one body, compiled with and without recording the ray tree.
    fn trace<const RECORD: bool>(
        &self,
        ray: &Ray,
        weight: f32,
        depth: u32,
        kind: RayKind,
    ) -> (Color, Option<RayNode>) {
        // ANCHOR: three_exits
        let s = &self.settings;
        // Exits 1 and 2: a ray that is not traced contributes black.
        if weight < s.min_weight || depth > s.max_depth {
            return (Color::ZERO, None);
        }
        let node = |hit: Option<RayHit>, color: Color, children: Vec<RayNode>| RayNode {
            kind,
            level: depth,
            weight,
            origin: ray.origin.to_array(),
            direction: ray.direction.to_array(),
            light: None,
            hit,
            color: color.to_array(),
            children,
        };
        // Exit 3: the ray leaves the scene.
        let Some((hit, index)) = self.world.closest_hit(ray, s.ray_epsilon, f32::INFINITY) else {
            let background = self.world.background;
            return (
                background,
                RECORD.then(|| node(None, background, Vec::new())),
            );
        };
        // ANCHOR_END: three_exits
        let object = &self.world.objects[index];
        let material = &object.material;
        let base = SurfaceAttributes {
            color: material.color,
            normal: hit.normal,
        };
        let surface = match &object.hook {
            Some(hook) => hook.attributes(&hit, base),
            None => base,
        };
        let d = ray.direction;
        let p = hit.point;
        // The outward normal's sign: does the ray enter the solid or leave it?
        let entering = d.dot(hit.normal) < 0.0;
        // N turned to face the incoming ray, N·D < 0.
        let n = if entering {
            surface.normal
        } else {
            -surface.normal
        };
        let at = ShadingPoint {
            position: p,
            normal: n,
            to_viewer: -d,
        };

        let mut children = Vec::new();
        let local = local_illumination_shadowed(
            LightingModel::BlinnPhong,
            material,
            surface.color,
            self.world.ambient_light,
            &self.world.lights,
            &at,
            |light| {
                let shadow_ray = Ray::new(p, light.to_light);
                let (t_min, t_max) = (s.shadow_epsilon, light.distance - s.shadow_epsilon);
                if !RECORD {
                    // The render's question: is anything in the way? (Stops at the first blocker.)
                    return if self.world.any_hit(&shadow_ray, t_min, t_max) {
                        0.0
                    } else {
                        1.0
                    };
                }
                // The ray tree records the nearest blocker.
                let blocker = self.world.closest_hit(&shadow_ray, t_min, t_max);
                children.push(RayNode {
                    kind: RayKind::Shadow,
                    level: depth,
                    weight,
                    origin: p.to_array(),
                    direction: light.to_light.to_array(),
                    light: self
                        .world
                        .lights
                        .iter()
                        .position(|l| l.sample(p).as_ref() == Some(light)),
                    hit: blocker.map(|(h, i)| ray_hit(&h, i, d)),
                    color: if blocker.is_some() {
                        [0.0; 3]
                    } else {
                        light.intensity.to_array()
                    },
                    children: Vec::new(),
                });
                if blocker.is_some() { 0.0 } else { 1.0 }
            },
        );

        let mut spawn = |direction: Vec3, factor: f32, kind: RayKind| -> Color {
            let (color, child) =
                self.trace::<RECORD>(&Ray::new(p, direction), weight * factor, depth + 1, kind);
            if let Some(child) = child {
                children.push(child);
            }
            color
        };
        // ANCHOR: reflect_refract
        // R = 2(N·L)N − L, Eq. (5.10), with L = −D pointing back along the incoming ray.
        let mirror = lighting::reflect(-d, n);
        let (mut k_r, mut reflected) = (material.k_r, Color::ZERO);
        let (mut k_t, mut transmitted) = (material.k_t, Color::ZERO);
        let mut total_internal_reflection = false;
        if k_t > 0.0 {
            let (eta_from, eta_to) = if entering {
                (1.0, material.eta)
            } else {
                (material.eta, 1.0)
            };
            match lighting::refract(d, n, eta_from, eta_to) {
                Some(t) => transmitted = spawn(t.normalize(), k_t, RayKind::Transmitted),
                None => {
                    // The mirror ray with weight 1 in place of the transmitted one, and no ks ray.
                    total_internal_reflection = true;
                    (k_r, k_t) = (1.0, 0.0);
                    reflected = spawn(mirror, 1.0, RayKind::TotalInternalReflection);
                }
            }
        }
        if k_r > 0.0 && !total_internal_reflection {
            reflected = spawn(mirror, k_r, RayKind::Reflected);
        }
        let color = lighting::whitted::whitted(local, k_r, reflected, k_t, transmitted);
        // ANCHOR_END: reflect_refract
        (
            color,
            RECORD.then(|| node(Some(ray_hit(&hit, index, d)), color, children)),
        )
    }
}

/// The tree's record of a hit.
fn ray_hit(hit: &Hit, object: usize, direction: Vec3) -> RayHit {
    RayHit {
        t: hit.t,
        point: hit.point.to_array(),
        normal: hit.normal.to_array(),
        object,
        entering: direction.dot(hit.normal) < 0.0,
    }
}
