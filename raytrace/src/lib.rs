//! # Section 5.3: ray tracing
//!
//! Ray casting sends one ray from the eye through each pixel and shades the
//! nearest surface it hits; Whitted's ray tracing follows the rays on from
//! there, to the lights (shadows), along the mirror direction (reflection)
//! and through the surface (refraction), recursively. The modules follow the
//! section in order.
//!
//! | module | what it holds | equations | figures (examples) |
//! |---|---|---|---|
//! | [`ray`] | rays P(t) = O + t·D | | |
//! | [`hit`] | the hit record and the `Intersect` trait every shape implements | | |
//! | [`aabb`] | axis-aligned boxes, the NaN-safe slab test, the `Bounded` trait every shape implements | | |
//! | [`sphere`] | the sphere: naive quadratic, the chapter's geometric method (exercise 10), the precise default | | |
//! | [`plane`] | the infinite plane, with in-plane (u, v) for the checker | | |
//! | [`triangle`] | the triangle: the chapter's two steps (exercise 9), Möller-Trumbore, watertight | | |
//! | [`mesh`] | a triangle mesh from `shading` as one shape; Bezier patches cut as POV-Ray's `bicubic_patch` | | |
//! | [`sphereflake`] | Haines' sphereflake: 9 children a third the size, recursively (7,381 spheres at level 4) | | `render assets/sphereflake.json` |
//! | [`offset`] | self-intersection: `SHADOW_EPSILON` and the origin offset scaled to the point's magnitude | | |
//! | [`accel`] | 5.3.5: acceleration structures behind one trait, over any bounded primitive, checked against brute force | | Chart 5.3.2, Chart 5.3.3 |
//! | [`objects`] | the scene's objects as primitives of one acceleration structure, planes beside it | | |
//! | [`camera`] | the viewing transform: eye, look-at, up, vertical field of view; the primary ray through a pixel | | |
//! | [`tracer`] | Whitted's `RayTrace(R, ratio, depth)`: three exits, shadow rays, reflection, refraction, total internal reflection, area lights | (5.13)-(5.16) | |
//! | [`ray_tree`] | the ray tree of one pixel as data, written as JSON | | Fig. 5.20 |
//! | [`sampling`] | anti-aliasing: one ray, regular (ss3), adaptive and jittered supersampling; the SplitMix64 generator | | |
//! | [`render`] | the whole image on all cores, with a progress bar | | |
//! | [`checker`] | the checkerboard (the one of the whole workspace) and the scene files' checker | | |
//! | [`scene`] | the JSON scene files of `shared/scenes` | | `render` command |
//! | [`povray`] | the external judge: a scene file exported to POV-Ray's language, and POV-Ray run on it | | exercise 11 |
//! | [`figures`] | this section's figures and charts, in chapter order; their scene files in `assets/`, found at run time | | every example but `primary_rays` |

pub mod hit;
pub mod ray;

pub mod aabb;
pub mod mesh;
pub mod offset;
pub mod plane;
pub mod sphere;
pub mod sphereflake;
pub mod triangle;

pub mod accel;
pub mod objects;

pub mod camera;
pub mod checker;
pub mod povray;
pub mod ray_tree;
pub mod render;
pub mod sampling;
pub mod scene;
pub mod tracer;

pub use hit::{Hit, Intersect};
pub use ray::Ray;

pub mod figures;
