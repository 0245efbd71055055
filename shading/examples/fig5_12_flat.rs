//! Fig. 5.12: the teapot flat shaded, one intensity per triangle (section 5.2).
//!
//! Newell's teapot, tessellated coarsely (`N` × `N` quads per Bezier
//! patch, 2,304 triangles), lit by one directional light from the upper left
//! front and an ambient light, and drawn with `ShadingMode::Flat`: the
//! lighting model (Phong's, Eqs. 5.7 and 5.12) is evaluated once per triangle, at its
//! centroid with its face normal, and the whole triangle gets that colour.
//!
//! What to look for: every facet shows, and the intensity *jumps* at each
//! edge, which the eye exaggerates into light and dark stripes along the
//! edges (Mach bands). The highlight is not a spot but a few bright facets:
//! a facet is bright only if its one normal happens to point near the mirror
//! direction. The silhouette is a polygon.
//!
//! Figures 5.14 (`fig5_14_gouraud`) and 5.16 (`fig5_16_phong`) shade the
//! same mesh with the same camera, light and material: they reuse this
//! module's `TeapotFigure` and `write_teapot`, so the three images
//! compare pixel for pixel.
//!
//! `cargo run --release -p shading --example fig5_12_flat` writes
//! `out/shading/fig5_12_flat.png`.
//!
//! The scene and the rendering are library code: `shading::figures::fig5_12_flat`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&shading::figures::fig5_12_flat::FIGURE)
}
