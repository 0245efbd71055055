//! Fig. 5.16: the teapot Phong shaded, normals interpolated and lit per pixel (section 5.2).
//!
//! Extends `fig5_14_gouraud`: the same teapot, camera, light and material
//! (`fig5_12_flat`'s `TeapotFigure`), now with
//! `ShadingMode::Phong`. The vertex normals and positions are interpolated
//! across each triangle (perspective-correctly), the normal is renormalised
//! at every pixel, and the lighting model is evaluated there.
//!
//! What to look for: the highlight is a round, sharp spot with its full
//! brightness wherever the surface's normal passes the mirror direction,
//! also inside a triangle, and the creases along the edges are gone. Only
//! the silhouette still shows the coarse mesh: shading cannot change the
//! outline. A second image, `fig5_16_phong_reference.png`, is the same
//! scene with the teapot tessellated at `FINE` × `FINE` quads per patch:
//! away from the silhouette the coarse Phong-shaded teapot looks almost the
//! same.
//!
//! `cargo run --release -p shading --example fig5_16_phong` writes
//! `out/shading/fig5_16_phong.png` and `out/shading/fig5_16_phong_reference.png`.
//!
//! The scene and the rendering are library code: `shading::figures::fig5_16_phong`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&shading::figures::fig5_16_phong::FIGURE)
}
