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

pub mod texture;

pub use texture::{Texture, WrapMode};
