//! # Section 5.1: lighting models
//!
//! How much light leaves a point of a surface towards the eye. The section
//! builds the answer term by term, and this crate follows it in the same
//! order; read the modules top to bottom.
//!
//! | module | what it holds | equations | figures (examples) |
//! |---|---|---|---|
//! | [`color`] | linear RGB colours, sRGB encoding | | |
//! | [`light`] | point and directional lights | | |
//! | [`material`] | the chapter's coefficients Ka, Kd, Ks, n, ks, kt, eta | | |
//! | [`ambient`] | ambient light | (5.1)-(5.2) | `fig5_01_ambient` |
//! | [`lambert`] | Lambert's diffuse reflection | (5.3)-(5.6) | `fig5_04_lambert` |
//! | [`phong`] | Phong's highlight and Blinn's half-vector form | (5.7)-(5.11) | `fig5_09_phong`, `phong_terms`, `phong_vs_blinn` |
//! | [`local`] | the sum over many lights, with and without shadows | (5.12)-(5.13), (5.15)-(5.16) | |
//! | [`whitted`] | Whitted's global model | (5.14) | |
//! | [`optics`] | the reflection and refraction directions (Snell's law) | (5.10) | |
//! | [`fast_sqrt`] | the bit-trick (inverse) square root with Newton steps (Quake III, Lomont) | (5.5) | `chart_sqrt` |
//! | [`sqrt_table`] | Lalonde and Dawson's table-lookup square root, which the chapter cites | (5.5) | `chart_sqrt` |
//! | [`brdf`] | 5.1.5: physically based BRDFs (normalised Blinn-Phong, Cook-Torrance), the white furnace, the error of a representation | | |
//! | [`ward`] | 5.1.5: Ward's anisotropic BRDF (brushed metal, the chapter's silk) and its three normalisations | | `ward_anisotropic` |
//! | [`brdf_table`] | 5.1.5: a data-driven BRDF, a table over Rusinkiewicz's half and difference angles | | `fig5_11_brdf_representations`, `chart_brdf` |
//! | [`separable`] | 5.1.5: Kautz and McCool's separable approximation (the SVD of a table) | | `fig5_11_brdf_representations`, `chart_brdf` |
//! | [`sh_lobe`] | 5.1.5: spherical harmonics of a lobe, and the window that stops their ringing | | `fig5_11_brdf_representations`, `chart_brdf` |
//! | [`sphere_view`] | the analytic sphere every lighting figure shades | | |
//! | [`output`] | where output goes (found at run time), files written whole or not at all, PNG | | |
//! | [`random`] | SplitMix64, the one seeded generator of the workspace | | |
//! | [`figure`] | what a figure is, and the `main` every figure example shares | | |
//! | [`figures`] | this section's figures and charts, in chapter order | | every example |
//! | [`chart`] | measurements (`method,param,error,seconds`), their CSV and SVG chart | | |
//!
//! Conventions (the same in every crate of the workspace): vectors are
//! [`glam::Vec3`], colours are linear RGB in a `Vec3`, the world is
//! right-handed with y up. Every direction passed to a lighting function
//! points *away* from the surface point: `normal` out of the surface,
//! `to_light` towards the light, `to_viewer` towards the eye, and each of them
//! must be unit length (checked with `debug_assert!`).
//!
//! ```
//! use lighting::{lambert, Vec3};
//! // A light straight above a floor: cos(0) = 1, all of Kd * Il is reflected.
//! let i = lambert::lambert(Vec3::splat(0.8), Vec3::ONE, Vec3::Y, Vec3::Y);
//! assert_eq!(i, Vec3::splat(0.8));
//! ```

pub mod color;
pub mod light;
pub mod material;

pub mod ambient;
pub mod lambert;
pub mod local;
pub mod optics;
pub mod phong;
pub mod whitted;

pub mod fast_sqrt;
pub mod sqrt_table;

pub mod brdf;
pub mod brdf_table;
pub mod separable;
pub mod sh_lobe;
pub mod ward;

pub mod chart;
pub mod figure;
pub mod figures;
pub mod output;
pub mod random;
pub mod sphere_view;

pub use color::Color;
pub use glam::Vec3;
pub use light::Light;
pub use local::LightingModel;
pub use material::Material;
pub use optics::{reflect, refract};
