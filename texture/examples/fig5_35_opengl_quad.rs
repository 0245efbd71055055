//! Fig. 5.35 (section 5.4.4, Exercise 15): a texture-mapped quad drawn with
//! the chapter's OpenGL steps, through the facade `texture::gl`.
//!
//! The texture is 256 × 256: 8 × 8 checks whose colour runs from black at
//! (s, t) = (0, 0) through red along s and green along t, with a white
//! grid line every 0.1 in s and t, so that any part of it can be read off.
//!
//! - **(a)** the quad with texture coordinates 0 to 1 at its corners: the whole texture;
//! - **(b)** the chapter's quad, texture coordinates 0.2 to 0.6: only the
//!   sub-square `[0.2, 0.6]²` of the texture, magnified (four grid lines
//!   across, the colour starting at a fifth of its range); `GL_MODULATE`
//!   with a white colour, so the texture shows as it is;
//! - **(c)** the same quad tilted back and seen at a grazing angle, texture
//!   coordinates 0 to 4 (`GL_REPEAT`), `GL_LINEAR_MIPMAP_LINEAR`, and
//!   `GL_MODULATE` with a light blue: the far half is minified, and the
//!   mipmap greys it out instead of aliasing.
//!
//! The steps, as the program below calls them: `gen_textures`,
//! `bind_texture`, `tex_image_2d`, `tex_parameter` (wrap, filters),
//! `tex_env`, `enable(Texture2D)`, then `begin`, `tex_coord`, `vertex`, `end`.
//!
//! `cargo run --release -p texture --example fig5_35_opengl_quad` writes
//! `out/texture/fig5_35_opengl_quad.png`.
//!
//! The scene and the rendering are library code: `texture::figures::fig5_35_opengl_quad`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&texture::figures::fig5_35_opengl_quad::FIGURE)
}
