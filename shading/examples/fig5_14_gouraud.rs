//! Fig. 5.14: the teapot Gouraud shaded, intensities interpolated from the vertices (section 5.2).
//!
//! Extends `fig5_12_flat`: the same teapot, camera, light and material (its
//! `TeapotFigure`), now with
//! `ShadingMode::Gouraud`. The lighting model is evaluated at each vertex
//! with the surface's normal there, and the intensities are interpolated
//! down the edges and along each scan line (Fig. 5.13b).
//!
//! What to look for: the facets are gone, the body looks round, and the
//! intensity is continuous across edges; but its slope is not, so faint
//! creases remain along the edges. The silhouette is still a polygon. The
//! highlight is where it goes wrong: it is only as bright as the vertices
//! that happen to lie in it, and spread over their triangles, so it is
//! blotchy, star- or diamond-shaped along the mesh lines, and a highlight
//! that falls between vertices (on the spout, the lid) is dimmed or lost.
//! Compare Fig. 5.16 (`fig5_16_phong`).
//!
//! `cargo run --release -p shading --example fig5_14_gouraud` writes
//! `out/shading/fig5_14_gouraud.png`.
//!
//! The scene and the rendering are library code: `shading::figures::fig5_14_gouraud`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&shading::figures::fig5_14_gouraud::FIGURE)
}
