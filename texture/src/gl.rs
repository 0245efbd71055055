//! The OpenGL texturing steps (5.4.4, Exercise 15) as a small facade over
//! this crate's sampler and `shading`'s rasterizer.
//!
//! The chapter's program texture-maps a quad in five steps; each is one call here,
//! named as in OpenGL (without the `gl` prefix):
//!
//! | OpenGL | here |
//! |---|---|
//! | `glGenTextures(1, &id)`, `glBindTexture(GL_TEXTURE_2D, id)` | [`Gl::gen_textures`], [`Gl::bind_texture`] |
//! | `glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, w, h, 0, GL_RGB, GL_FLOAT, data)` (`gluBuild2DMipmaps`) | [`Gl::tex_image_2d`]: loads the texels and builds the whole mipmap |
//! | `glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)`, `..._MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR` | [`Gl::tex_parameter`] with a [`TexParameter`] |
//! | `glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)` | [`Gl::tex_env`] with a [`TexEnv`] |
//! | `glEnable(GL_TEXTURE_2D)` | [`Gl::enable`] with [`Capability::Texture2D`] |
//! | `glBegin(GL_QUADS); glTexCoord2f(s, t); glVertex3f(x, y, z); … glEnd()` | [`Gl::begin`], [`Gl::tex_coord`], [`Gl::vertex`], [`Gl::end`] (or [`Gl::draw_quad`]) |
//!
//! **What happens at `end`.** The quad's four vertices are transformed by
//! the [`Gl::view_projection`] matrix (OpenGL's projection × modelview),
//! split into two triangles and handed to [`Rasterizer::draw`], which
//! interpolates `(s, t)` and the colour perspective-correctly. At each
//! fragment the *derivatives* of (s, t) across the pixel are computed
//! analytically from the triangle: `s/w`, `t/w` and `1/w` are linear on the
//! screen, so with `S = s/w`, `Q = 1/w`, `∂s/∂x = (∂S/∂x·Q − S·∂Q/∂x)/Q²`
//! (the planes are found in homogeneous form, Olano and Greer 1997, so a
//! vertex behind the eye is no problem). They give OpenGL's λ
//! ([`LevelRule::OpenGl`]), which picks the magnification filter at `λ ≤ c`
//! and the minification filter above (`c = ½` when the magnification
//! filter is `Linear` and the minification filter `NearestMipmap*`, else
//! 0, as the specification says). The texture's value `C_t` and the
//! fragment's colour `C_f` are combined by the [`TexEnv`].
//!
//! Unlike OpenGL, mistakes are errors, not silent fallbacks: drawing with
//! texturing enabled but no texture bound, or a texture without an image, is
//! a [`GlError`]; nothing here panics on a wrong call order.

use crate::footprint::{Footprint, LevelRule};
use crate::mipmap::MipMap;
use crate::sampler::Lookup;
use crate::texture::{Texture, WrapMode};
use glam::{Mat3, Mat4, Vec2, Vec3};
use lighting::Color;
use shading::clip::ClipVertex;
use shading::raster::{FrameBuffer, Rasterizer};
use std::fmt;

/// A texture object's name, as `glGenTextures` hands them out (never 0).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct TextureId(pub u32);

/// What went wrong in a call to the facade.
#[derive(Clone, Debug, PartialEq)]
pub enum GlError {
    /// Texturing is enabled but no texture is bound (OpenGL would draw untextured).
    NoTextureBound,
    /// The name was never made by [`Gl::gen_textures`] (`GL_INVALID_VALUE`).
    UnknownTexture(TextureId),
    /// The bound texture has no image yet: [`Gl::tex_image_2d`] was not called.
    NoImage(TextureId),
    /// The texel data does not hold `width × height` texels, or a size is 0.
    BadImageSize {
        /// The width given.
        width: u32,
        /// The height given.
        height: u32,
        /// The texels given.
        texels: usize,
    },
    /// A call that needs a bound texture (`tex_image_2d`, `tex_parameter`) without one.
    NothingBound,
    /// `begin` inside `begin … end`, or `end` without `begin` (`GL_INVALID_OPERATION`).
    WrongOrder(&'static str),
    /// `end` of a quad with other than four vertices.
    NotAQuad(usize),
}

impl fmt::Display for GlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GlError::NoTextureBound => write!(f, "texturing is enabled but no texture is bound"),
            GlError::UnknownTexture(id) => write!(f, "texture {} was never generated", id.0),
            GlError::NoImage(id) => write!(f, "texture {} has no image (call tex_image_2d)", id.0),
            GlError::BadImageSize {
                width,
                height,
                texels,
            } => write!(f, "{texels} texels for a {width} x {height} image"),
            GlError::NothingBound => write!(f, "no texture is bound"),
            GlError::WrongOrder(what) => write!(f, "{what}"),
            GlError::NotAQuad(n) => write!(f, "a quad needs 4 vertices, not {n}"),
        }
    }
}

impl std::error::Error for GlError {}

/// The minification filters of `GL_TEXTURE_MIN_FILTER`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MinFilter {
    /// `GL_NEAREST`: the nearest texel of level 0.
    Nearest,
    /// `GL_LINEAR`: bilinear in level 0.
    Linear,
    /// `GL_NEAREST_MIPMAP_NEAREST`: the nearest texel of the nearest level.
    NearestMipmapNearest,
    /// `GL_LINEAR_MIPMAP_NEAREST`: bilinear in the nearest level.
    LinearMipmapNearest,
    /// `GL_NEAREST_MIPMAP_LINEAR` (OpenGL's default): nearest texels of the two levels, blended.
    #[default]
    NearestMipmapLinear,
    /// `GL_LINEAR_MIPMAP_LINEAR`: trilinear.
    LinearMipmapLinear,
}

/// The magnification filters of `GL_TEXTURE_MAG_FILTER`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MagFilter {
    /// `GL_NEAREST`.
    Nearest,
    /// `GL_LINEAR` (OpenGL's default).
    #[default]
    Linear,
}

/// One texture parameter, as `glTexParameteri` sets it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TexParameter {
    /// `GL_TEXTURE_WRAP_S`.
    WrapS(WrapMode),
    /// `GL_TEXTURE_WRAP_T`.
    WrapT(WrapMode),
    /// `GL_TEXTURE_MIN_FILTER`.
    MinFilter(MinFilter),
    /// `GL_TEXTURE_MAG_FILTER`.
    MagFilter(MagFilter),
}

/// How the texture's colour `C_t` and the fragment's colour `C_f` combine (`GL_TEXTURE_ENV_MODE`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TexEnv {
    /// `GL_MODULATE` (the default): `C = C_f·C_t`, componentwise: a lit surface keeps its shading.
    #[default]
    Modulate,
    /// `GL_DECAL`: `C = C_t` for an RGB texture (no alpha): the texture is pasted on.
    Decal,
}

impl TexEnv {
    /// The combined colour of fragment colour `c_f` and texture colour `c_t`.
    ///
    /// ```
    /// use texture::gl::TexEnv;
    /// use glam::Vec3;
    /// let (c_f, c_t) = (Vec3::new(0.5, 1.0, 0.0), Vec3::splat(0.8));
    /// assert_eq!(TexEnv::Modulate.combine(c_f, c_t), Vec3::new(0.4, 0.8, 0.0));
    /// assert_eq!(TexEnv::Decal.combine(c_f, c_t), c_t);
    /// ```
    pub fn combine(self, c_f: Color, c_t: Color) -> Color {
        match self {
            TexEnv::Modulate => c_f * c_t, // componentwise: colour filtering
            TexEnv::Decal => c_t,
        }
    }
}

/// The capabilities [`Gl::enable`] switches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Capability {
    /// `GL_TEXTURE_2D`: texture the fragments.
    Texture2D,
}

/// A texture object: its image (as a mipmap) and its parameters.
#[derive(Clone, Debug)]
struct TextureObject {
    mipmap: Option<MipMap>,
    wrap_s: WrapMode,
    wrap_t: WrapMode,
    min_filter: MinFilter,
    mag_filter: MagFilter,
}

impl TextureObject {
    /// OpenGL's defaults: repeat, `NEAREST_MIPMAP_LINEAR`, `LINEAR`.
    fn new() -> Self {
        TextureObject {
            mipmap: None,
            wrap_s: WrapMode::Repeat,
            wrap_t: WrapMode::Repeat,
            min_filter: MinFilter::default(),
            mag_filter: MagFilter::default(),
        }
    }

    /// The filtered texture value over `footprint`.
    // ANCHOR: gl_sample
    fn sample(&self, mipmap: &MipMap, footprint: &Footprint) -> Lookup {
        let lambda = mipmap.lambda(footprint, LevelRule::OpenGl);
        let c = if self.mag_filter == MagFilter::Linear
            && matches!(
                self.min_filter,
                MinFilter::NearestMipmapNearest | MinFilter::NearestMipmapLinear
            ) {
            0.5
        } else {
            0.0
        };
        let st = footprint.st;
        let top = mipmap.level_count() - 1;
        // OpenGL's nearest level: ⌈λ + ½⌉ − 1 for λ > ½, else 0.
        let nearest_level = || {
            if lambda > 0.5 {
                ((lambda + 0.5).ceil() as usize - 1).min(top)
            } else {
                0
            }
        };
        let two_levels = |read: &dyn Fn(usize) -> Lookup| {
            let l = lambda.clamp(0.0, top as f32);
            let level = l.floor() as usize;
            let f = l - level as f32;
            if level >= top || f == 0.0 {
                read(level)
            } else {
                read(level).lerp(read(level + 1), f)
            }
        };
        if lambda.is_nan() || lambda <= c {
            return match self.mag_filter {
                MagFilter::Nearest => mipmap.nearest(0, st),
                MagFilter::Linear => mipmap.bilinear(0, st),
            };
        }
        match self.min_filter {
            MinFilter::Nearest => mipmap.nearest(0, st),
            MinFilter::Linear => mipmap.bilinear(0, st),
            MinFilter::NearestMipmapNearest => mipmap.nearest(nearest_level(), st),
            MinFilter::LinearMipmapNearest => mipmap.bilinear(nearest_level(), st),
            MinFilter::NearestMipmapLinear => two_levels(&|l| mipmap.nearest(l, st)),
            MinFilter::LinearMipmapLinear => two_levels(&|l| mipmap.bilinear(l, st)),
        }
    }
    // ANCHOR_END: gl_sample
}

/// A vertex between `begin` and `end`: position and the current texture coordinates and colour.
#[derive(Clone, Copy, Debug, PartialEq)]
struct GlVertex {
    position: Vec3,
    st: Vec2,
    color: Color,
}

/// The facade's state: texture objects, the current bindings and modes, and the framebuffer.
///
/// ```
/// use texture::gl::{Capability, Gl, MagFilter, MinFilter, TexEnv, TexParameter};
/// use glam::{Mat4, Vec2, Vec3};
/// let mut gl = Gl::new(8, 8);
/// let id = gl.gen_textures(1)[0];
/// gl.bind_texture(id).unwrap();
/// gl.tex_image_2d(2, 2, &[Vec3::ONE, Vec3::ZERO, Vec3::ZERO, Vec3::ONE]).unwrap();
/// gl.tex_parameter(TexParameter::MinFilter(MinFilter::LinearMipmapLinear)).unwrap();
/// gl.tex_parameter(TexParameter::MagFilter(MagFilter::Nearest)).unwrap(); // 4 pixels per texel: magnified
/// gl.tex_env(TexEnv::Decal);
/// gl.enable(Capability::Texture2D);
/// gl.view_projection = Mat4::IDENTITY; // vertices in NDC
/// let corner = |x: f32, y: f32| (Vec3::new(x, y, 0.0), Vec2::new((x + 1.0) / 2.0, (y + 1.0) / 2.0));
/// gl.draw_quad([corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)]).unwrap();
/// assert_eq!(gl.framebuffer().pixel(0, 7), Vec3::ONE); // bottom-left: texel (0, 0)
/// ```
#[derive(Clone, Debug)]
pub struct Gl {
    textures: Vec<TextureObject>,
    bound: Option<TextureId>,
    texture_2d: bool,
    env: TexEnv,
    color: Color,
    tex_coord: Vec2,
    primitive: Option<Vec<GlVertex>>,
    framebuffer: FrameBuffer<Color>,
    /// The matrix from object coordinates to clip space (OpenGL's projection × modelview).
    pub view_projection: Mat4,
}

impl Gl {
    /// A context drawing into a `width × height` framebuffer cleared to black; identity matrix.
    pub fn new(width: u32, height: u32) -> Gl {
        Gl {
            textures: Vec::new(),
            bound: None,
            texture_2d: false,
            env: TexEnv::default(),
            color: Color::ONE,
            tex_coord: Vec2::ZERO,
            primitive: None,
            framebuffer: FrameBuffer::new(width, height, Color::ZERO),
            view_projection: Mat4::IDENTITY,
        }
    }

    /// `glGenTextures`: `n` new texture names, each a texture object with OpenGL's defaults.
    pub fn gen_textures(&mut self, n: usize) -> Vec<TextureId> {
        (0..n)
            .map(|_| {
                self.textures.push(TextureObject::new());
                TextureId(self.textures.len() as u32)
            })
            .collect()
    }

    /// `glBindTexture(GL_TEXTURE_2D, id)`: later calls set and use this texture.
    pub fn bind_texture(&mut self, id: TextureId) -> Result<(), GlError> {
        if id.0 == 0 || id.0 as usize > self.textures.len() {
            return Err(GlError::UnknownTexture(id));
        }
        self.bound = Some(id);
        Ok(())
    }

    fn bound_object(&mut self) -> Result<&mut TextureObject, GlError> {
        let id = self.bound.ok_or(GlError::NothingBound)?;
        Ok(&mut self.textures[id.0 as usize - 1])
    }

    /// `glTexImage2D` (with `gluBuild2DMipmaps`): loads `width × height` linear
    /// RGB texels into the bound texture, **row by row from the bottom** (the
    /// first row is t = 0, as in OpenGL), and builds its mipmap.
    pub fn tex_image_2d(
        &mut self,
        width: u32,
        height: u32,
        texels: &[Color],
    ) -> Result<(), GlError> {
        if width == 0 || height == 0 || texels.len() != width as usize * height as usize {
            return Err(GlError::BadImageSize {
                width,
                height,
                texels: texels.len(),
            });
        }
        let texture = Texture::from_fn(width, height, |a, b| texels[(b * width + a) as usize]);
        let object = self.bound_object()?;
        let mut mipmap = MipMap::new(&texture);
        mipmap.wrap_s = object.wrap_s;
        mipmap.wrap_t = object.wrap_t;
        object.mipmap = Some(mipmap);
        Ok(())
    }

    /// `glTexParameteri`: sets one parameter of the bound texture.
    pub fn tex_parameter(&mut self, parameter: TexParameter) -> Result<(), GlError> {
        let object = self.bound_object()?;
        match parameter {
            TexParameter::WrapS(mode) => object.wrap_s = mode,
            TexParameter::WrapT(mode) => object.wrap_t = mode,
            TexParameter::MinFilter(filter) => object.min_filter = filter,
            TexParameter::MagFilter(filter) => object.mag_filter = filter,
        }
        let (s, t) = (object.wrap_s, object.wrap_t);
        if let Some(m) = object.mipmap.as_mut() {
            (m.wrap_s, m.wrap_t) = (s, t);
        }
        Ok(())
    }

    /// `glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode)`.
    pub fn tex_env(&mut self, mode: TexEnv) {
        self.env = mode;
    }

    /// `glEnable`.
    pub fn enable(&mut self, capability: Capability) {
        match capability {
            Capability::Texture2D => self.texture_2d = true,
        }
    }

    /// `glDisable`.
    pub fn disable(&mut self, capability: Capability) {
        match capability {
            Capability::Texture2D => self.texture_2d = false,
        }
    }

    /// `glClearColor` + `glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)`.
    pub fn clear(&mut self, color: Color) {
        self.framebuffer.clear(color);
    }

    /// `glColor3f`: the colour of the vertices that follow (`C_f`).
    pub fn color(&mut self, color: Color) {
        self.color = color;
    }

    /// `glTexCoord2f`: the texture coordinates of the vertices that follow.
    pub fn tex_coord(&mut self, s: f32, t: f32) {
        self.tex_coord = Vec2::new(s, t);
    }

    /// `glBegin(GL_QUADS)` (the one primitive of the facade).
    pub fn begin(&mut self) -> Result<(), GlError> {
        if self.primitive.is_some() {
            return Err(GlError::WrongOrder("begin inside begin ... end"));
        }
        self.primitive = Some(Vec::new());
        Ok(())
    }

    /// `glVertex3f`: a vertex with the current texture coordinates and colour
    /// (ignored outside `begin … end`, as OpenGL does).
    pub fn vertex(&mut self, x: f32, y: f32, z: f32) {
        let v = GlVertex {
            position: Vec3::new(x, y, z),
            st: self.tex_coord,
            color: self.color,
        };
        if let Some(p) = self.primitive.as_mut() {
            p.push(v);
        }
    }

    /// `glEnd`: draws the quad given since `begin` (vertices counter-clockwise).
    pub fn end(&mut self) -> Result<(), GlError> {
        let vertices = self
            .primitive
            .take()
            .ok_or(GlError::WrongOrder("end without begin"))?;
        let quad: [GlVertex; 4] = vertices
            .try_into()
            .map_err(|v: Vec<GlVertex>| GlError::NotAQuad(v.len()))?;
        self.draw(quad)
    }

    /// A whole `begin … end` of one quad: four `(position, (s, t))` corners in the current colour.
    pub fn draw_quad(&mut self, corners: [(Vec3, Vec2); 4]) -> Result<(), GlError> {
        self.begin()?;
        for (p, st) in corners {
            self.tex_coord(st.x, st.y);
            self.vertex(p.x, p.y, p.z);
        }
        self.end()
    }

    /// The framebuffer drawn so far.
    pub fn framebuffer(&self) -> &FrameBuffer<Color> {
        &self.framebuffer
    }

    /// Rasterizes one quad as two triangles, texturing each fragment.
    fn draw(&mut self, quad: [GlVertex; 4]) -> Result<(), GlError> {
        let texture = if self.texture_2d {
            let id = self.bound.ok_or(GlError::NoTextureBound)?;
            let object = &self.textures[id.0 as usize - 1];
            let mipmap = object.mipmap.as_ref().ok_or(GlError::NoImage(id))?;
            Some((object, mipmap))
        } else {
            None
        };
        let clip: Vec<ClipVertex<(Vec2, Vec3)>> = quad
            .iter()
            .map(|v| ClipVertex {
                position: self.view_projection * v.position.extend(1.0),
                varying: (v.st, v.color),
            })
            .collect();
        let triangles = [[0u32, 1, 2], [0, 2, 3]];
        let planes: Vec<Option<StPlanes>> = triangles
            .iter()
            .map(|t| StPlanes::new(t.map(|i| &clip[i as usize])))
            .collect();
        let (w, h) = (self.framebuffer.width(), self.framebuffer.height());
        let env = self.env;
        Rasterizer::default().draw(&mut self.framebuffer, &clip, &triangles, |f| {
            let (st, c_f) = f.varying;
            let Some((object, mipmap)) = texture else {
                return Some(c_f);
            };
            let (dst_dx, dst_dy) = planes[f.triangle]
                .as_ref()
                .map_or((Vec2::ZERO, Vec2::ZERO), |p| p.derivatives(f.x, f.y, w, h));
            let footprint = Footprint { st, dst_dx, dst_dy };
            let c_t = object.sample(mipmap, &footprint).value;
            Some(env.combine(c_f, c_t))
        });
        Ok(())
    }
}

/// The screen-linear functions `s/w`, `t/w`, `1/w` of one triangle, as
/// coefficients of `(X, Y, 1)` in NDC, found in homogeneous form: with the
/// rows of `M` the clip-space `(x_i, y_i, w_i)`, `M·coeffs = (a_0, a_1, a_2)`.
#[derive(Clone, Copy, Debug)]
struct StPlanes {
    s: Vec3,
    t: Vec3,
    q: Vec3,
}

impl StPlanes {
    fn new(v: [&ClipVertex<(Vec2, Vec3)>; 3]) -> Option<StPlanes> {
        let m = Mat3::from_cols(
            Vec3::new(v[0].position.x, v[1].position.x, v[2].position.x),
            Vec3::new(v[0].position.y, v[1].position.y, v[2].position.y),
            Vec3::new(v[0].position.w, v[1].position.w, v[2].position.w),
        );
        if m.determinant().abs() < 1e-12 {
            return None; // seen edge-on: no pixel to texture
        }
        let inv = m.inverse();
        let values =
            |f: fn(&ClipVertex<(Vec2, Vec3)>) -> f32| inv * Vec3::new(f(v[0]), f(v[1]), f(v[2]));
        Some(StPlanes {
            s: values(|v| v.varying.0.x),
            t: values(|v| v.varying.0.y),
            q: values(|_| 1.0),
        })
    }

    /// `(d(s,t)/dpx, d(s,t)/dpy)` at the centre of pixel `(x, y)` of a `w × h` viewport.
    fn derivatives(&self, x: u32, y: u32, w: u32, h: u32) -> (Vec2, Vec2) {
        let ndc = Vec3::new(
            2.0 * (x as f32 + 0.5) / w as f32 - 1.0,
            1.0 - 2.0 * (y as f32 + 0.5) / h as f32,
            1.0,
        );
        let (s, t, q) = (self.s.dot(ndc), self.t.dot(ndc), self.q.dot(ndc));
        // d(a/q)/dX = (a_X·q − a·q_X)/q², and dX/dpx = 2/w, dY/dpy = −2/h.
        let d = |a: f32, a_d: f32, q_d: f32| (a_d * q - a * q_d) / (q * q);
        let (kx, ky) = (2.0 / w as f32, -2.0 / h as f32);
        (
            Vec2::new(d(s, self.s.x, self.q.x), d(t, self.t.x, self.q.x)) * kx,
            Vec2::new(d(s, self.s.y, self.q.y), d(t, self.t.y, self.q.y)) * ky,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 64 × 64 texture whose texel holds its own centre's (s, t) in red and green.
    fn st_texels() -> Vec<Color> {
        (0..64 * 64)
            .map(|k| {
                Vec3::new(
                    ((k % 64) as f32 + 0.5) / 64.0,
                    ((k / 64) as f32 + 0.5) / 64.0,
                    0.0,
                )
            })
            .collect()
    }

    /// The chapter's quad filling the viewport, texture coordinates 0.2 to 0.6.
    fn quad(gl: &mut Gl) -> Result<(), GlError> {
        gl.begin()?;
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            gl.tex_coord(0.4 + 0.2 * x, 0.4 + 0.2 * y);
            gl.vertex(x, y, 0.0);
        }
        gl.end()
    }

    fn textured(env: TexEnv) -> Gl {
        let mut gl = Gl::new(32, 32);
        let id = gl.gen_textures(1)[0];
        gl.bind_texture(id).unwrap();
        gl.tex_image_2d(64, 64, &st_texels()).unwrap();
        gl.tex_parameter(TexParameter::MinFilter(MinFilter::LinearMipmapLinear))
            .unwrap();
        gl.tex_env(env);
        gl.enable(Capability::Texture2D);
        gl
    }

    #[test]
    fn drawing_with_texturing_on_and_no_texture_bound_is_an_error() {
        let mut gl = Gl::new(4, 4);
        gl.enable(Capability::Texture2D);
        assert_eq!(quad(&mut gl), Err(GlError::NoTextureBound));
        let id = gl.gen_textures(1)[0];
        gl.bind_texture(id).unwrap();
        assert_eq!(quad(&mut gl), Err(GlError::NoImage(id)));
        gl.disable(Capability::Texture2D);
        assert_eq!(quad(&mut gl), Ok(()));
    }

    #[test]
    fn binding_a_name_never_generated_is_an_error() {
        let mut gl = Gl::new(4, 4);
        assert_eq!(
            gl.bind_texture(TextureId(3)),
            Err(GlError::UnknownTexture(TextureId(3)))
        );
        assert_eq!(
            gl.tex_image_2d(1, 1, &[Color::ONE]),
            Err(GlError::NothingBound)
        );
        assert!(gl.tex_image_2d(2, 2, &[Color::ONE]).is_err());
    }

    #[test]
    fn end_without_begin_and_a_quad_of_three_vertices_are_errors() {
        let mut gl = Gl::new(4, 4);
        assert!(matches!(gl.end(), Err(GlError::WrongOrder(_))));
        gl.begin().unwrap();
        gl.vertex(0.0, 0.0, 0.0);
        gl.vertex(1.0, 0.0, 0.0);
        gl.vertex(1.0, 1.0, 0.0);
        assert_eq!(gl.end(), Err(GlError::NotAQuad(3)));
    }

    #[test]
    fn the_quads_corner_pixels_show_the_texels_near_0_2_and_0_6() {
        let mut gl = textured(TexEnv::Decal);
        quad(&mut gl).unwrap();
        let fb = gl.framebuffer();
        // Pixel centres are half a pixel (0.4/64 in s) inside the quad's corners.
        let inset = 0.4 / 64.0;
        let bottom_left = fb.pixel(0, 31);
        let top_right = fb.pixel(31, 0);
        assert!(
            (bottom_left.truncate() - Vec2::splat(0.2 + inset))
                .abs()
                .max_element()
                < 1e-3,
            "{bottom_left}"
        );
        assert!(
            (top_right.truncate() - Vec2::splat(0.6 - inset))
                .abs()
                .max_element()
                < 1e-3,
            "{top_right}"
        );
    }

    #[test]
    fn modulate_multiplies_the_fragment_colour_and_decal_replaces_it() {
        let c_f = Vec3::new(0.5, 0.25, 1.0);
        let mut values = Vec::new();
        for env in [TexEnv::Modulate, TexEnv::Decal] {
            let mut gl = textured(env);
            gl.color(c_f);
            quad(&mut gl).unwrap();
            values.push(gl.framebuffer().pixel(16, 16));
        }
        let (modulate, decal) = (values[0], values[1]);
        // Decal: the texel at the centre of pixel (16, 16), (s, t) = (0.40625, 0.39375).
        assert!(
            (decal - Vec3::new(0.40625, 0.39375, 0.0))
                .abs()
                .max_element()
                < 1e-3,
            "{decal}"
        );
        assert!(
            (modulate - c_f * decal).abs().max_element() < 1e-6,
            "{modulate} vs {decal}"
        );
    }

    #[test]
    fn the_derivatives_give_the_mipmap_level_of_a_minified_quad() {
        // The whole 64-texel texture on an 8-pixel quad: 8 texels per pixel, λ = 3.
        let mut gl = Gl::new(8, 8);
        let id = gl.gen_textures(1)[0];
        gl.bind_texture(id).unwrap();
        gl.tex_image_2d(64, 64, &st_texels()).unwrap();
        gl.enable(Capability::Texture2D);
        let v = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];
        let clip: Vec<_> = v
            .iter()
            .map(|&(x, y)| ClipVertex {
                position: glam::Vec4::new(x, y, 0.0, 1.0),
                varying: (Vec2::new((x + 1.0) / 2.0, (y + 1.0) / 2.0), Color::ONE),
            })
            .collect();
        let planes = StPlanes::new([&clip[0], &clip[1], &clip[2]]).unwrap();
        let (dx, dy) = planes.derivatives(3, 4, 8, 8);
        assert!((dx - Vec2::new(1.0 / 8.0, 0.0)).length() < 1e-6, "{dx}");
        assert!((dy - Vec2::new(0.0, -1.0 / 8.0)).length() < 1e-6, "{dy}");
    }
}
