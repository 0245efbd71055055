//! # Section 5.2: shading polygon meshes
//!
//! The section's subject is how a polygon mesh that approximates a curved
//! surface is made to look curved. Read the modules in this order: the
//! meshes and their vertex normals; the camera and the z-buffered scan-line
//! rasterizer (the chapter's steps (2) and (3)); then the three shading
//! methods. It covers indexed triangle meshes (OBJ files, Newell's Bezier
//! teapot, tessellated spheres), vertex normals by averaging the face normals around a vertex
//! (Fig. 5.13a), a camera with perspective projection, back-face culling and
//! near-plane clipping, a z-buffered scan-line rasterizer that walks the edges
//! as Fig. 5.13b does and calls a per-fragment function, and the three ways of
//! shading a mesh: flat (Fig. 5.12), Gouraud (Fig. 5.14) and Phong shading
//! (Fig. 5.16), with the Mach bands they show or hide.
//!
//! | module | what it holds | equations | figures (examples) |
//! |---|---|---|---|
//! | [`mesh`] | the indexed triangle mesh: positions, normals, `(u, v)`, triangles; face normals, area, bounds, transforms; which axis is up in a file; load errors naming file and line | | |
//! | [`obj`] | reading OBJ files (the bunny, the low-poly teapot) with `tobj` | | |
//! | [`teapot`] | Newell's teapot: bicubic Bezier patches, their derivatives and normals, tessellated N x N per patch | | |
//! | [`sphere`] | latitude/longitude spheres and icospheres with their exact normals | | exercises 3, 5 |
//! | [`vertex_normals`] | vertex normals by averaging face normals: plain, area-, angle-weighted | | Fig. 5.13a, exercise 3 |
//! | [`camera`] | step (2): look-at, perspective projection, viewport; transforming points, vectors and normals | | |
//! | [`varying`] | the values a triangle interpolates (`Varying`) | | |
//! | [`clip`] | clipping against the near plane, in clip space | | |
//! | [`raster`] | step (3): the z-buffered scan-line rasterizer, its fill rule, perspective-correct or screen-linear interpolation, a per-fragment function | | Fig. 5.13b |
//! | [`polygon`] | the chapter's scan-line interpolation over a polygon with more than three vertices; barycentric coordinates | | Fig. 5.13b, exercise 4 |
//! | [`shade`] | what the three methods share: the lit [`Scene`], [`ShadingMode`], `render` | | table 5.1 |
//! | [`flat`] | flat shading: one intensity per triangle | | Fig. 5.12 |
//! | [`gouraud`] | Gouraud shading: intensities at the vertices, interpolated along edges and scan lines | | Fig. 5.14 |
//! | [`phong_shading`] | Phong shading: normals interpolated and renormalised, lighting per pixel | | Fig. 5.16 |
//! | [`shadow`] | section 5.3.3 on the rasterizer: the z-buffer method (shadow maps: bias, slope-scaled bias, PCF) and the shadow-polygon method (shadow volumes: z-pass, z-fail, caps, open silhouettes) | (5.15)-(5.16) | Chart 5.3.4 (in `raytrace`) |
//! | [`figures`] | this section's figures, table and chart, in chapter order | | every example but `frame_rate` |
//!
//! The rasterizer's benchmark scene (`shared/bench/raster.md`: its camera in
//! `f64`, Blinn-Phong per fragment into RGBA8) is a harness, not a concept of
//! the section: it lives with the `frame_rate` example
//! (`examples/frame_rate/bench_scene.rs`), whose bench and test include it.

pub mod mesh;
pub mod obj;
pub mod sphere;
pub mod teapot;
pub mod vertex_normals;

pub mod camera;
pub mod clip;
pub mod polygon;
pub mod raster;
pub mod varying;

pub mod flat;
pub mod gouraud;
pub mod phong_shading;
pub mod shade;

pub mod shadow;

pub use mesh::Mesh;
pub use shade::{Scene, ShadingMode};

pub mod figures;
