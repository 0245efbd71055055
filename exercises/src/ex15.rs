//! # Exercise 15: the steps of texturing in OpenGL
//!
//! **The question** (习题 15). Work through a small program that maps a 2D
//! texture with OpenGL and name the main steps it takes, from the texture
//! object to the textured polygon on the screen (section 5.4.4, Fig. 5.35).
//! Here the program is [`draw_chapter_quad`], written against
//! [`texture::gl`], the workspace's small stand-in for OpenGL.
//!
//! **The answer**, as code:
// ANSWER: ex15
//! [`texture::gl`] mirrors the OpenGL calls on the
//! software sampler and rasterizer, and [`draw_chapter_quad`] is the
//! chapter's program, step by step (Fig. 5.35(b),
//! `texture/examples/fig5_35_opengl_quad.rs`):
//!
//! 1. **Name and bind a texture object**: `glGenTextures(1, &id)`,
//!    `glBindTexture(GL_TEXTURE_2D, id)` ([`Gl::gen_textures`],
//!    [`Gl::bind_texture`]). Every later texture call applies to the bound object.
//! 2. **Load the image**: `glTexImage2D(GL_TEXTURE_2D, level, …, width,
//!    height, …, data)`, rows from the bottom (t = 0); with
//!    `gluBuild2DMipmaps` (or `glGenerateMipmap`) also every level of the
//!    pyramid ([`Gl::tex_image_2d`] builds it; Exercise 14).
//! 3. **Set the parameters**: `glTexParameteri` for `GL_TEXTURE_WRAP_S/T`
//!    (`GL_REPEAT`, `GL_CLAMP_TO_EDGE`) and `GL_TEXTURE_MIN/MAG_FILTER`
//!    (`GL_NEAREST`, `GL_LINEAR`, and for minification the mipmapped
//!    `GL_LINEAR_MIPMAP_LINEAR`, trilinear) ([`Gl::tex_parameter`]).
//! 4. **Say how the texture combines with the surface's colour**:
//!    `glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)` (`C =
//!    C_f·C_t`: the lit colour is kept) or `GL_DECAL` (`C = C_t`)
//!    ([`Gl::tex_env`]).
//! 5. **Enable texturing and draw with texture coordinates**:
//!    `glEnable(GL_TEXTURE_2D)`, then `glBegin(GL_QUADS)`, before each
//!    `glVertex3f` a `glTexCoord2f(s, t)`, `glEnd()`. The chapter's quad
//!    has the texture coordinates 0.2 and 0.6 at its corners, so it shows
//!    only the sub-square `[0.2, 0.6]²` of the image, stretched over the
//!    whole quad.
//!
//! Between the steps and the pixels the rasterizer interpolates (s, t)
//! perspective-correctly, and the derivatives of (s, t) from pixel to pixel
//! choose the mipmap level. Unlike OpenGL, a missing step is an error here,
//! not a silent untextured quad: drawing with texturing enabled and no
//! texture bound returns [`GlError::NoTextureBound`], and a texture without
//! an image [`GlError::NoImage`].
// ANSWER_END: ex15
//!
//! ## Activity
//!
//! - Swap `TexEnv::Modulate` for `TexEnv::Decal` in
//!   [`draw_chapter_quad`] and give the quad a red colour: what changes?
//! - Set the texture coordinates to 0 and 3 with `WrapMode::Clamp`: what
//!   do the edge texels do?
//!
//! ## See also
//!
//! [`texture::gl`], [`texture::mipmap`], Exercise 14 ([`crate::ex14`]).

use glam::{Vec2, Vec3};
use lighting::Color;
use texture::WrapMode;
use texture::gl::{Capability, Gl, GlError, MagFilter, MinFilter, TexEnv, TexParameter};

/// Draws the chapter's quad (the whole `size × size` viewport, texture
/// coordinates 0.2 to 0.6) with a `texels_n × texels_n` texture, by the five
/// steps, and returns the context to read the pixels from.
///
/// `texels` are row by row from the bottom; `env` and the fragment colour
/// `color` combine with them.
pub fn draw_chapter_quad(
    size: u32,
    texels_n: u32,
    texels: &[Color],
    env: TexEnv,
    color: Color,
) -> Result<Gl, GlError> {
    // ANSWER: ex15
    // ANCHOR: steps
    let mut gl = Gl::new(size, size);
    // 1. A texture object, bound.
    let id = gl.gen_textures(1)[0];
    gl.bind_texture(id)?;
    // 2. The image (and its mipmap).
    gl.tex_image_2d(texels_n, texels_n, texels)?;
    // 3. Wrap and filters.
    gl.tex_parameter(TexParameter::WrapS(WrapMode::Repeat))?;
    gl.tex_parameter(TexParameter::WrapT(WrapMode::Repeat))?;
    gl.tex_parameter(TexParameter::MagFilter(MagFilter::Linear))?;
    gl.tex_parameter(TexParameter::MinFilter(MinFilter::LinearMipmapLinear))?;
    // 4. The environment mode.
    gl.tex_env(env);
    // 5. Texturing on, and the quad with its texture coordinates (vertices in NDC).
    gl.enable(Capability::Texture2D);
    gl.color(color);
    gl.begin()?;
    for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        let st = Vec2::new(0.4, 0.4) + 0.2 * Vec2::new(x, y);
        gl.tex_coord(st.x, st.y);
        gl.vertex(x, y, 0.0);
    }
    gl.end()?;
    // ANCHOR_END: steps
    Ok(gl)
    // ANSWER_END: ex15
}

/// A `n × n` texture whose every texel holds its own centre's `(s, t)` in red and green.
pub fn coordinate_texture(n: u32) -> Vec<Color> {
    (0..n * n)
        .map(|k| {
            Vec3::new(
                ((k % n) as f32 + 0.5) / n as f32,
                ((k / n) as f32 + 0.5) / n as f32,
                0.0,
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_chapter_quad_shows_the_sub_square_from_0_2_to_0_6() {
        let gl = draw_chapter_quad(40, 128, &coordinate_texture(128), TexEnv::Decal, Color::ONE)
            .unwrap();
        let fb = gl.framebuffer();
        // Pixel centres lie half a pixel (0.4/80 in s and t) inside the corners.
        let inset = 0.4 / 80.0;
        let corners = [
            ((0, 39), Vec2::new(0.2 + inset, 0.2 + inset)),
            ((39, 39), Vec2::new(0.6 - inset, 0.2 + inset)),
            ((39, 0), Vec2::new(0.6 - inset, 0.6 - inset)),
            ((0, 0), Vec2::new(0.2 + inset, 0.6 - inset)),
        ];
        for ((x, y), st) in corners {
            let c = fb.pixel(x, y).truncate();
            assert!(
                (c - st).abs().max_element() < 2e-3,
                "({x}, {y}): {c} vs {st}"
            );
        }
    }

    #[test]
    fn modulate_keeps_the_surface_colour_and_decal_does_not() {
        let red = Color::new(1.0, 0.0, 0.0);
        let texels = coordinate_texture(64);
        let modulate = draw_chapter_quad(16, 64, &texels, TexEnv::Modulate, red).unwrap();
        let decal = draw_chapter_quad(16, 64, &texels, TexEnv::Decal, red).unwrap();
        let (m, d) = (
            modulate.framebuffer().pixel(8, 8),
            decal.framebuffer().pixel(8, 8),
        );
        assert_eq!(m, red * d);
        assert_eq!(m.y, 0.0); // the green of the texture is filtered out by the red surface
        assert!(d.y > 0.35);
    }

    #[test]
    fn skipping_the_image_step_is_an_error_not_an_untextured_quad() {
        let mut gl = Gl::new(4, 4);
        let id = gl.gen_textures(1)[0];
        gl.bind_texture(id).unwrap();
        gl.enable(Capability::Texture2D);
        let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
            .map(|(x, y)| (Vec3::new(x, y, 0.0), Vec2::new(x, y)));
        assert_eq!(gl.draw_quad(corners), Err(GlError::NoImage(id)));
    }
}
