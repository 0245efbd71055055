//! What the pipeline draws: models (each a level-of-detail chain) placed as objects.
//!
//! Stage 1 of the pipeline (5.6.1) is the scene description: the geometry of
//! the objects, where they are, and which of them can be seen. A [`Scene`]
//! holds each model once ([`Model`], with its [`LodChain`]) and places it any
//! number of times ([`Object`]: a model matrix and a colour), so a field of
//! four hundred bunnies stores one bunny.

use crate::lod::LodChain;
use glam::{Mat4, Vec3};
use lighting::random::SplitMix64;
use shading::mesh::{Bounds, Mesh};

/// A model: its name and its levels of detail.
#[derive(Clone, Debug)]
pub struct Model {
    /// The model's name (the mesh file's stem).
    pub name: String,
    /// Its levels, finest first.
    pub lod: LodChain,
}

/// One placed copy of a model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Object {
    /// Index into [`Scene::models`].
    pub model: usize,
    /// Model to world: rotation, uniform scale and translation.
    pub transform: Mat4,
    /// The diffuse colour (linear RGB).
    pub color: Vec3,
}

/// Models, the objects that place them, and the background.
#[derive(Clone, Debug)]
pub struct Scene {
    /// The models, each stored once.
    pub models: Vec<Model>,
    /// The objects, drawn in this order.
    pub objects: Vec<Object>,
    /// The background colour (linear RGB).
    pub background: Vec3,
}

/// The background of the section's images: the rasterizer benchmark's (0.10, 0.10, 0.12).
pub const BACKGROUND: Vec3 = Vec3::new(0.10, 0.10, 0.12);

/// The benchmark's diffuse colour (0.80, 0.50, 0.25), the colour of one object alone.
pub const ORANGE: Vec3 = Vec3::new(0.80, 0.50, 0.25);

/// `mesh` moved and scaled so that its bounding box is centred at the origin with diagonal 1,
/// standing on y = 0 (y up): the unit every scene of the section places.
pub fn normalised(mesh: &Mesh) -> Mesh {
    let Some(b) = mesh.bounds() else {
        return mesh.clone();
    };
    let s = 1.0 / b.diagonal().max(f32::MIN_POSITIVE);
    let c = b.centre();
    let lift = 0.5 * (b.max.y - b.min.y) * s;
    mesh.transform(
        Mat4::from_translation(Vec3::new(0.0, lift, 0.0))
            * Mat4::from_scale(Vec3::splat(s))
            * Mat4::from_translation(-c),
    )
}

impl Scene {
    /// One model at the origin, orange: the viewer's scene.
    pub fn single(name: &str, lod: LodChain) -> Scene {
        Scene {
            models: vec![Model {
                name: name.to_owned(),
                lod,
            }],
            objects: vec![Object {
                model: 0,
                transform: Mat4::IDENTITY,
                color: ORANGE,
            }],
            background: BACKGROUND,
        }
    }

    /// A field of `rows × columns` copies of one model on the ground plane, `spacing` apart,
    /// each turned about y and tinted at random (seeded): the LOD scene of Chart 5.6.2.
    ///
    /// The field spans x in `[−(columns−1)/2, (columns−1)/2]·spacing` and z from 0 to
    /// `−(rows−1)·spacing` (away from a camera on +z).
    pub fn field(
        name: &str,
        lod: LodChain,
        rows: usize,
        columns: usize,
        spacing: f32,
        seed: u64,
    ) -> Scene {
        let mut random = SplitMix64::new(seed);
        let mut objects = Vec::with_capacity(rows * columns);
        for r in 0..rows {
            for c in 0..columns {
                let x = (c as f32 - 0.5 * (columns as f32 - 1.0)) * spacing;
                let z = -(r as f32) * spacing;
                let angle = random.next_f32() * std::f32::consts::TAU;
                let hue = random.next_f32();
                objects.push(Object {
                    model: 0,
                    transform: Mat4::from_translation(Vec3::new(x, 0.0, z))
                        * Mat4::from_rotation_y(angle),
                    color: tint(hue),
                });
            }
        }
        Scene {
            models: vec![Model {
                name: name.to_owned(),
                lod,
            }],
            objects,
            background: BACKGROUND,
        }
    }
}

/// The axis-aligned box around `bounds` moved by `transform`: the box of its eight corners moved.
///
/// ```
/// use realtime::scene::world_bounds;
/// use shading::mesh::Bounds;
/// use glam::{Mat4, Vec3};
/// let unit = Bounds { min: Vec3::ZERO, max: Vec3::ONE };
/// let b = world_bounds(&unit, &(Mat4::from_translation(Vec3::X) * Mat4::from_scale(Vec3::new(2.0, 1.0, 1.0))));
/// assert_eq!((b.min, b.max), (Vec3::X, Vec3::new(3.0, 1.0, 1.0)));
/// ```
pub fn world_bounds(bounds: &Bounds, transform: &Mat4) -> Bounds {
    let mut min = Vec3::INFINITY;
    let mut max = Vec3::NEG_INFINITY;
    for k in 0..8 {
        let corner = Vec3::select(
            glam::BVec3::new(k & 1 != 0, k & 2 != 0, k & 4 != 0),
            bounds.max,
            bounds.min,
        );
        let p = transform.transform_point3(corner);
        min = min.min(p);
        max = max.max(p);
    }
    Bounds { min, max }
}

impl Scene {
    /// The world box around object `k`, every level of detail of it included.
    pub fn object_bounds(&self, k: usize) -> Bounds {
        let object = &self.objects[k];
        self.models[object.model]
            .lod
            .levels
            .iter()
            .filter_map(|l| l.mesh.bounds())
            .map(|b| world_bounds(&b, &object.transform))
            .reduce(|a, b| Bounds {
                min: a.min.min(b.min),
                max: a.max.max(b.max),
            })
            .unwrap_or(Bounds {
                min: Vec3::ZERO,
                max: Vec3::ZERO,
            })
    }
}

/// A soft colour of hue `h` in [0, 1): the field's objects are told apart by colour.
pub fn tint(h: f32) -> Vec3 {
    // A cosine colour wheel: red, green and blue a third of a turn apart, kept pale.
    let wheel = Vec3::new(h, h + 1.0 / 3.0, h + 2.0 / 3.0)
        .map(|x| 0.5 + 0.5 * (std::f32::consts::TAU * x).cos());
    Vec3::splat(0.3) + 0.55 * wheel
}
