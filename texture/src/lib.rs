//! # Section 5.4: textures
//!
//! A texture adds detail to a surface without adding geometry: a colour
//! looked up at the surface's parameters (u, v) (a colour texture), or a
//! perturbation of its normal (bump mapping, Eqs. 5.17-5.18). Looking a
//! texture up once per pixel aliases where many texels fall in one pixel;
//! prefiltering, supersampling and mipmaps are the remedies (5.4.3).
//!
//! | module | what it holds | equations | figures (examples) |
//! |---|---|---|---|
//! | [`texture`] | a 2D texture of texels, the (s, t) convention, wrap modes, point sampling | | |
//! | [`procedural`] | "a colour at (s, t)" for images and formulas: checker, bricks, Perlin noise, fBm, turbulence; grass, sky, granite | | `fig5_26_grass_and_sky` |
//! | [`figures::fig5_26_brick_wall`] | the chapter's eight polygons with image textures, the bricks loaded from `assets/bricks.png` | | `fig5_26_brick_wall` |
//! | [`mapping`] | a surface's (u, v) to (s, t): linear maps, the sphere, the teapot's patches; the tracer's colour hook and the rasterizer's specular map | | `fig5_28_granite` |
//! | [`bump`] | Blinn's bump mapping, analytic and from a height image, and its measured first-order error | (5.17)-(5.18) | `fig5_27_bump_spheres`, `fig5_28_granite` |
//! | [`footprint`] | a pixel's footprint in (s, t): the derivatives, the level of detail λ (OpenGL's and pbrt's rule) | | |
//! | [`sampler`] | texture antialiasing behind one call: point, bilinear, Crow's four corners, mipmap, summed-area table, EWA; texel reads per lookup | | `fig5_30_texture_aliasing` |
//! | [`mipmap`] | the pyramid of 2 × 2 box averages (odd sizes handled), mip-nearest and trilinear filtering | | `fig5_34_antialiasing` |
//! | [`sat`] | Crow's summed-area table: the exact box average over any rectangle in 36 reads, and over the footprint's bounding rectangle | | |
//! | [`catmull`] | Catmull's subdivision of the surface until a piece maps to one pixel, each piece's texels averaged; its convergence, cost and the failure of stopping early | | `chart_texture_filtering` |
//! | [`ewa`] | the elliptically weighted average, an anisotropic filter beyond the chapter | | |
//! | [`checkerboard`] | the receding-checkerboard benchmark: scene, exact ground truth, every method, the metrics | | `chart_texture_filtering` |
//! | [`gl`] | the chapter's OpenGL texturing steps (5.4.4) as a small facade on the sampler and the rasterizer | | `fig5_35_opengl_quad` |
//! | [`figures`] | this section's figures and chart, in chapter order; the ray-traced sphere they share | | every example |

pub mod texture;

pub mod mapping;
pub mod procedural;

pub mod bump;

pub mod catmull;
pub mod checkerboard;
pub mod ewa;
pub mod footprint;
pub mod gl;
pub mod mipmap;
pub mod sampler;
pub mod sat;

pub use texture::{Texture, WrapMode};

pub mod figures;
