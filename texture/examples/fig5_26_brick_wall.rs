//! Fig. 5.26: a brick wall, grass and sky, eight polygons and three images (section 5.4).
//!
//! The wall is a box of six quadrilaterals carrying the image `texture/assets/bricks.png`
//! (loaded at run time); the ground and the sky are one quadrilateral each, with images
//! baked from the procedural grass and sky. What to look for: the courses converge under
//! perspective, the grass repeats without a seam, the wall's shadow lies on the grass.
//!
//! `cargo run --release -p texture --example fig5_26_brick_wall`
//! writes `out/texture/fig5_26_brick_wall.png`.
//!
//! The scene and the rendering are library code: `texture::figures::fig5_26_brick_wall`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&texture::figures::fig5_26_brick_wall::FIGURE)
}
