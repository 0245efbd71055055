//! The figures and charts of section 5.1, in chapter order.
//!
//! Each module holds one figure's scene and rendering; its example
//! (`cargo run --release -p lighting --example <name>`) and the gallery both
//! call it through [`ALL`].

use crate::figure::Figure;

pub mod fig5_01_ambient;
pub mod fig5_04_lambert;
pub mod fig5_09_phong;
pub mod phong_terms;
pub mod phong_vs_blinn;

pub mod chart_sqrt;

pub mod chart_brdf;
pub mod fig5_11_brdf_representations;
pub mod ward_anisotropic;

/// Every figure of the section, in chapter order.
pub const ALL: &[Figure] = &[
    fig5_01_ambient::FIGURE,
    fig5_04_lambert::FIGURE,
    fig5_09_phong::FIGURE,
    phong_terms::FIGURE,
    phong_vs_blinn::FIGURE,
    chart_sqrt::FIGURE,
    ward_anisotropic::FIGURE,
    fig5_11_brdf_representations::FIGURE,
    chart_brdf::FIGURE,
];

/// The crate's examples that are tools rather than figures (none in this section).
pub const TOOLS: &[&str] = &[];
