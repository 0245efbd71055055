//! Table 5.1: three shading methods by three lighting models, on one coarse sphere (section 5.2, exercise 5).
//!
//! Extends `fig5_16_phong`: instead of one method on the teapot, all nine
//! combinations of the chapter's table on a coarse latitude/longitude sphere
//! (`STACKS` × `SLICES`, 224 triangles) that carries its exact normals.
//! Rows, top to bottom: the lighting models `LightingModel::Ambient`,
//! `LightingModel::Lambert`, `LightingModel::Phong`; columns, left to
//! right: `ShadingMode::Flat`, `ShadingMode::Gouraud`,
//! `ShadingMode::Phong`. One directional light from the upper left front,
//! one material, one camera for all nine.
//!
//! What to look for:
//! - **ambient row**: the three methods are the same flat disk-like polygon;
//!   with nothing that depends on the normal there is nothing to interpolate;
//! - **Lambert row**: flat shading shows the facets; Gouraud and Phong
//!   shading both look smooth and nearly alike (the diffuse term changes
//!   slowly, so interpolating it is almost as good as evaluating it);
//! - **Phong row**: flat shading turns the highlight into a few bright
//!   facets, Gouraud shading into a dim, polygonal blotch along the mesh
//!   lines; only Phong shading gives a round, sharp highlight.
//! - In every cell the silhouette is the same polygon: shading does
//!   not change the outline.
//!
//! Exercise 5 (`exercises::ex05`) measures each cell against the exact
//! rendering of the analytic sphere.
//!
//! `cargo run --release -p shading --example table5_1_shading_lighting`
//! writes `out/shading/table5_1_shading_lighting.png`.
//!
//! The scene and the rendering are library code: `shading::figures::table5_1_shading_lighting`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&shading::figures::table5_1_shading_lighting::FIGURE)
}
