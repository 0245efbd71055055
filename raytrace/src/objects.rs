//! The scene's objects in one acceleration structure (section 5.3.5 put to work).
//!
//! A scene is a list of [`Object`]s: a shape, a material, a hook. For the
//! tracer the shapes are cut into *primitives*, the pieces an acceleration
//! structure can hold: a sphere is one primitive, a triangle mesh is its
//! triangles, a sphereflake its spheres ([`Shape::primitives`]). All the
//! primitives of all the objects go into **one** [`Accelerator`] over
//! [`ScenePrimitive`]s, the structure of the scene's choice
//! ([`AcceleratorKind`], the scene file's `render.accelerator`); each
//! primitive remembers which object it belongs to and which part of it it
//! is. Shapes without bounds (a plane) cannot go into a structure: they stay
//! a short list beside it that every ray tests on its own.
//!
//! A ray's nearest hit is then: the nearest of the unbounded shapes (tested
//! first, so that a floor in front of everything shortens the search), then
//! the structure's nearest primitive before that, if any. Only for the one
//! hit that wins is the full hit record computed (the point, the normal,
//! (u, v)): by the primitive ([`ScenePrimitive::hit_record`]), then by its
//! shape ([`Shape::hit_record`]: a mesh interpolates its vertex normals
//! there). A shadow ray asks only whether anything is in the way, and stops
//! at the first primitive it finds ([`Objects::any_hit`]).
//!
//! ```
//! use raytrace::objects::Objects;
//! use raytrace::accel::AcceleratorKind;
//! use raytrace::sphere::Sphere;
//! use raytrace::tracer::Object;
//! use raytrace::Ray;
//! use glam::Vec3;
//! let ball = |z: f32| Object { shape: Box::new(Sphere::new(Vec3::new(0.0, 0.0, z), 1.0)), material: Default::default(), hook: None };
//! let objects = Objects::with_accelerator(vec![ball(-5.0), ball(-10.0)], AcceleratorKind::Grid);
//! let (hit, index) = objects.closest_hit(&Ray::new(Vec3::ZERO, -Vec3::Z), 0.0, f32::INFINITY).unwrap();
//! assert_eq!((hit.t, index), (4.0, 0));
//! assert_eq!(objects.primitive_count(), 2);
//! ```

use crate::aabb::{Aabb, Bounded};
use crate::accel::{Accelerator, AcceleratorKind, PreparedRay, Primitive, Slab, Stats};
use crate::hit::{Hit, Intersect};
use crate::plane::Plane;
use crate::ray::Ray;
use crate::sphere::Sphere;
use crate::tracer::Object;
use crate::triangle::{Triangle, TriangleHit, WatertightRay};
use glam::Vec3;

/// A shape of the scene: a ray can hit it ([`Intersect`]), and the scene's acceleration structure can hold its pieces.
///
/// The two methods have defaults that keep a shape out of the structure: a
/// shape that implements only [`Intersect`] is tested on its own by every
/// ray (right for a plane, correct but slow for a bounded shape).
pub trait Shape: Intersect + Send + Sync {
    /// The shape as primitives for the scene's structure, or [`ShapePrimitives::Unbounded`].
    fn primitives(&self) -> ShapePrimitives {
        ShapePrimitives::Unbounded
    }

    /// The hit record of the ray's hit with the shape's primitive number `part` (in the order of [`Shape::primitives`]).
    ///
    /// `hit` is the primitive's own record ([`ScenePrimitive::hit_record`]:
    /// its geometric normal, its own (u, v)); a shape may refine it, as a mesh
    /// interpolates its vertex normals and texture coordinates. The default
    /// keeps it.
    fn hit_record(&self, part: u32, hit: Hit) -> Hit {
        let _ = part;
        hit
    }
}

/// How a shape enters the scene: as bounded primitives, or beside the structure.
#[derive(Clone, Debug, PartialEq)]
pub enum ShapePrimitives {
    /// No bounds (a plane): every ray tests the shape itself.
    Unbounded,
    /// The shape's pieces, each with its bounds, for the structure.
    Bounded(Vec<ScenePrimitive>),
}

/// One bounded piece of a scene: what the scene's acceleration structure holds.
///
/// A closed set, so an `enum`: the structure's inner loop dispatches with a
/// `match` (a predictable branch, inlined), not with a call through a trait
/// object per primitive test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ScenePrimitive {
    /// A sphere (a sphere object, or one sphere of a sphereflake).
    Sphere(Sphere),
    /// A triangle (of a mesh, of tessellated Bezier patches, or on its own).
    Triangle(Triangle),
}

impl ScenePrimitive {
    /// The primitive's hit record for a ray that hits it at `t`: the point, the geometric (outward) normal, the primitive's (u, v).
    ///
    /// A sphere: [`Sphere::hit_at`]. A triangle: the watertight test again,
    /// for its barycentric coordinates, then [`Triangle::hit_record`].
    pub fn hit_record(&self, ray: &Ray, t: f32) -> Hit {
        match self {
            ScenePrimitive::Sphere(sphere) => sphere.hit_at(ray, t),
            ScenePrimitive::Triangle(triangle) => {
                let hit = WatertightRay::new(ray)
                    .intersect(triangle, f32::NEG_INFINITY, f32::INFINITY)
                    .unwrap_or(TriangleHit {
                        t,
                        barycentric: Vec3::splat(1.0 / 3.0),
                    });
                triangle.hit_record(ray, TriangleHit { t, ..hit })
            }
        }
    }
}

impl Bounded for ScenePrimitive {
    fn bounds(&self) -> Aabb {
        match self {
            ScenePrimitive::Sphere(sphere) => sphere.bounds(),
            ScenePrimitive::Triangle(triangle) => triangle.bounds(),
        }
    }
}

impl Primitive for ScenePrimitive {
    #[inline(always)]
    fn intersect_t(&self, ray: &PreparedRay, t_min: f32, t_max: f32) -> Option<f32> {
        match self {
            ScenePrimitive::Sphere(sphere) => sphere.intersect_t(ray, t_min, t_max),
            ScenePrimitive::Triangle(triangle) => triangle.intersect_t(ray, t_min, t_max),
        }
    }

    fn overlaps_box(&self, centre: Vec3, half: Vec3) -> bool {
        match self {
            ScenePrimitive::Sphere(sphere) => sphere.overlaps_box(centre, half),
            ScenePrimitive::Triangle(triangle) => triangle.overlaps_box(centre, half),
        }
    }

    fn slab(&self, n: Vec3) -> Slab {
        match self {
            ScenePrimitive::Sphere(sphere) => sphere.slab(n),
            ScenePrimitive::Triangle(triangle) => triangle.slab(n),
        }
    }

    fn supporting_normal(&self) -> Option<Vec3> {
        match self {
            ScenePrimitive::Sphere(_) => None,
            ScenePrimitive::Triangle(triangle) => triangle.supporting_normal(),
        }
    }
}

impl Shape for Sphere {
    /// The sphere itself.
    fn primitives(&self) -> ShapePrimitives {
        ShapePrimitives::Bounded(vec![ScenePrimitive::Sphere(*self)])
    }
}

impl Shape for Triangle {
    /// The triangle itself.
    fn primitives(&self) -> ShapePrimitives {
        ShapePrimitives::Bounded(vec![ScenePrimitive::Triangle(*self)])
    }
}

/// A plane is unbounded: it stays beside the structure (the default).
impl Shape for Plane {}

/// Which object a primitive of the structure belongs to, and which of its primitives it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Part {
    object: u32,
    part: u32,
}

/// The scene's objects and the acceleration structure built over their primitives.
///
/// Built once from a list of objects (`Objects::new(list)`, `list.into()`,
/// or by collecting an iterator of objects) and not changed afterwards, so
/// the structure always matches the objects. It reads like the list it was
/// built from (`objects[k]`, `objects.len()`, `for object in &objects`).
pub struct Objects {
    /// The objects, in the scene file's order (a hit names its object by this index).
    objects: Vec<Object>,
    /// The indices of the unbounded objects, tested by every ray beside the structure.
    unbounded: Vec<u32>,
    /// Every bounded object's primitives, object after object.
    primitives: Vec<ScenePrimitive>,
    /// For each primitive, its object and its number in that object.
    parts: Vec<Part>,
    /// Which structure `structure` is.
    kind: AcceleratorKind,
    /// The acceleration structure over `primitives`.
    structure: Box<dyn Accelerator<ScenePrimitive>>,
}

impl Objects {
    /// The objects, with the default structure ([`AcceleratorKind::default`]) over their primitives.
    pub fn new(objects: Vec<Object>) -> Objects {
        Objects::with_accelerator(objects, AcceleratorKind::default())
    }

    /// The objects, with the structure `kind` over their primitives.
    pub fn with_accelerator(objects: Vec<Object>, kind: AcceleratorKind) -> Objects {
        let mut unbounded = Vec::new();
        let mut primitives = Vec::new();
        let mut parts = Vec::new();
        for (k, object) in objects.iter().enumerate() {
            match object.shape.primitives() {
                ShapePrimitives::Unbounded => unbounded.push(k as u32),
                ShapePrimitives::Bounded(pieces) => {
                    parts.extend((0..pieces.len() as u32).map(|part| Part {
                        object: k as u32,
                        part,
                    }));
                    primitives.extend(pieces);
                }
            }
        }
        let structure = kind.build(&primitives);
        Objects {
            objects,
            unbounded,
            primitives,
            parts,
            kind,
            structure,
        }
    }

    /// The same objects over another structure.
    pub fn rebuilt(self, kind: AcceleratorKind) -> Objects {
        Objects::with_accelerator(self.objects, kind)
    }

    /// Adds an object and builds the structure again (all of it: collect many objects first, then build once).
    pub fn push(&mut self, object: Object) {
        let mut objects = std::mem::take(&mut self.objects);
        objects.push(object);
        *self = Objects::with_accelerator(objects, self.kind);
    }

    /// The objects, giving up the structure.
    pub fn into_vec(self) -> Vec<Object> {
        self.objects
    }

    /// Which structure the primitives are in.
    pub fn accelerator(&self) -> AcceleratorKind {
        self.kind
    }

    /// How many primitives the structure holds (the unbounded objects not counted).
    pub fn primitive_count(&self) -> usize {
        self.primitives.len()
    }

    /// The nearest hit with `t_min < t < t_max` over all objects, and the index of the object hit.
    pub fn closest_hit(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<(Hit, usize)> {
        let mut t_max = t_max;
        let mut nearest = None;
        // The unbounded shapes first: a floor hit in front shortens the search in the structure.
        for &k in &self.unbounded {
            if let Some(hit) = self.objects[k as usize].shape.intersect(ray, t_min, t_max) {
                t_max = hit.t;
                nearest = Some((hit, k as usize));
            }
        }
        let mut stats = Stats::default();
        if let Some(found) = self.structure.closest_hit(ray, t_min, t_max, &mut stats) {
            let Part { object, part } = self.parts[found.primitive as usize];
            let hit = self.primitives[found.primitive as usize].hit_record(ray, found.t);
            let shape = &self.objects[object as usize].shape;
            nearest = Some((shape.hit_record(part, hit), object as usize));
        }
        nearest
    }

    /// Whether anything is hit with `t_min < t < t_max`: the shadow ray's question, answered at the first blocker found.
    pub fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32) -> bool {
        self.unbounded.iter().any(|&k| {
            self.objects[k as usize]
                .shape
                .intersect(ray, t_min, t_max)
                .is_some()
        }) || self
            .structure
            .any_hit(ray, t_min, t_max, &mut Stats::default())
    }
}

impl Default for Objects {
    /// No objects.
    fn default() -> Self {
        Objects::new(Vec::new())
    }
}

impl std::fmt::Debug for Objects {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Objects")
            .field("objects", &self.objects)
            .field("primitives", &self.primitives.len())
            .field("unbounded", &self.unbounded)
            .field("accelerator", &self.kind)
            .finish()
    }
}

impl std::ops::Deref for Objects {
    type Target = [Object];

    fn deref(&self) -> &[Object] {
        &self.objects
    }
}

impl From<Vec<Object>> for Objects {
    /// [`Objects::new`].
    fn from(objects: Vec<Object>) -> Objects {
        Objects::new(objects)
    }
}

impl FromIterator<Object> for Objects {
    fn from_iter<I: IntoIterator<Item = Object>>(objects: I) -> Objects {
        Objects::new(objects.into_iter().collect())
    }
}

impl<'a> IntoIterator for &'a Objects {
    type Item = &'a Object;
    type IntoIter = std::slice::Iter<'a, Object>;

    fn into_iter(self) -> Self::IntoIter {
        self.objects.iter()
    }
}
