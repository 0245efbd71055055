//! Fig. 5.35 (section 5.4.4, Exercise 15): a texture-mapped quad drawn with
//! the chapter's OpenGL steps, through the facade [`crate::gl`].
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

use crate::WrapMode;
use crate::gl::{Capability, Gl, MagFilter, MinFilter, TexEnv, TexParameter};
use glam::{Vec2, Vec3};
use lighting::Color;
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{LinearImage, grid, write_png};
use raytrace::checker::is_even_cell;
use shading::camera::Camera;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "texture",
    name: "fig5_35_opengl_quad",
    label: "Fig. 5.35",
    caption: "A quad textured through the OpenGL steps (gen/bind, tex_image_2d, \
    tex_parameter, tex_env, begin/tex_coord/vertex/end). (a) texture coordinates 0-1: the whole \
    texture; (b) the chapter's texture coordinates 0.2-0.6: only that sub-square, magnified; \
    (c) tilted, coordinates 0-4 with repeat, LINEAR_MIPMAP_LINEAR, modulated by light blue.",
    render,
};

/// Texture size in texels per side.
const SIZE: u32 = 256;
/// Each panel's size in pixels.
const PANEL: u32 = 320;

/// The texels, row by row from the bottom (t = 0), as `glTexImage2D` takes them.
fn texels() -> Vec<Color> {
    (0..SIZE * SIZE)
        .map(|k| {
            let (a, b) = (k % SIZE, k / SIZE);
            let (s, t) = (
                (a as f32 + 0.5) / SIZE as f32,
                (b as f32 + 0.5) / SIZE as f32,
            );
            // Grid lines two texels wide, centred on the multiples of 0.1 (every 25.6 texels).
            let line = |i: u32| !(10..=SIZE - 10).contains(&((i * 10) % SIZE));
            if line(a) || line(b) {
                return Color::ONE;
            }
            // 8 × 8 checks of 32 texels.
            let check = if is_even_cell([f64::from(a) / 32.0, f64::from(b) / 32.0]) {
                1.0
            } else {
                0.55
            };
            Color::new(s, t, 0.15) * check
        })
        .collect()
}

/// One panel: the quad `corners` with texture coordinates `st`, by the steps of 5.4.4.
fn panel(
    camera: &Camera,
    corners: [Vec3; 4],
    st: [Vec2; 4],
    color: Color,
) -> Result<LinearImage, Box<dyn Error>> {
    let mut gl = Gl::new(PANEL, PANEL);
    gl.clear(Color::splat(0.02));
    gl.view_projection = camera.view_projection();
    // 1. Name and bind a texture object.
    let id = gl.gen_textures(1)[0];
    gl.bind_texture(id)?;
    // 2. Load the image (and build its mipmap).
    gl.tex_image_2d(SIZE, SIZE, &texels())?;
    // 3. Wrap and filters.
    gl.tex_parameter(TexParameter::WrapS(WrapMode::Repeat))?;
    gl.tex_parameter(TexParameter::WrapT(WrapMode::Repeat))?;
    gl.tex_parameter(TexParameter::MagFilter(MagFilter::Linear))?;
    gl.tex_parameter(TexParameter::MinFilter(MinFilter::LinearMipmapLinear))?;
    // 4. How the texture combines with the fragment's colour.
    gl.tex_env(TexEnv::Modulate);
    gl.enable(Capability::Texture2D);
    // 5. The quad, a texture coordinate before each vertex.
    gl.color(color);
    gl.begin()?;
    for (p, st) in corners.iter().zip(st) {
        gl.tex_coord(st.x, st.y);
        gl.vertex(p.x, p.y, p.z);
    }
    gl.end()?;
    Ok(gl.framebuffer().to_image())
}

/// Writes the figure into `out_dir` and returns its path.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let facing = Camera {
        look_from: Vec3::new(0.0, 0.0, 3.0),
        vfov: 45.0,
        aspect: 1.0,
        ..Camera::default()
    };
    let square = [
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::new(-1.0, 1.0, 0.0),
    ];
    let st = |lo: f32, hi: f32| {
        [
            Vec2::new(lo, lo),
            Vec2::new(hi, lo),
            Vec2::new(hi, hi),
            Vec2::new(lo, hi),
        ]
    };
    let full = panel(&facing, square, st(0.0, 1.0), Color::ONE)?;
    let chapter = panel(&facing, square, st(0.2, 0.6), Color::ONE)?;
    // A floor 8 units deep, seen from just above it.
    let floor = [
        Vec3::new(-2.0, 0.0, 2.0),
        Vec3::new(2.0, 0.0, 2.0),
        Vec3::new(2.0, 0.0, -6.0),
        Vec3::new(-2.0, 0.0, -6.0),
    ];
    let grazing = Camera {
        look_from: Vec3::new(0.0, 0.6, 3.0),
        look_at: Vec3::new(0.0, 0.0, -1.0),
        vfov: 50.0,
        aspect: 1.0,
        ..Camera::default()
    };
    let tilted = panel(&grazing, floor, st(0.0, 4.0), Color::new(0.7, 0.85, 1.0))?;
    let path = out_dir.join(format!("{}.png", FIGURE.name));
    write_png(&grid(&[full, chapter, tilted], 3, 6, [1.0; 3]), &path)?;
    Ok(FigureOutput::files(vec![path]))
}
