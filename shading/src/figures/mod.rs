//! The figures, the table and the chart of section 5.2, in chapter order.
//!
//! Each module holds one figure's scene and rendering; its example
//! (`cargo run --release -p shading --example <name>`) and the gallery both
//! call it through [`ALL`]. Figs. 5.12, 5.14 and 5.16 shade one scene, the
//! coarse teapot of [`fig5_12_flat::TeapotFigure`], three ways.

use lighting::figure::Figure;

pub mod fig5_12_flat;
pub mod fig5_13_gouraud_diagram;
pub mod fig5_14_gouraud;
pub mod fig5_15_normal_interpolation;
pub mod fig5_16_phong;
pub mod table5_1_shading_lighting;

pub mod chart_shading;

/// Every figure of the section, in chapter order.
pub const ALL: &[Figure] = &[
    fig5_12_flat::FIGURE,
    fig5_13_gouraud_diagram::FIGURE,
    fig5_14_gouraud::FIGURE,
    fig5_15_normal_interpolation::FIGURE,
    fig5_16_phong::FIGURE,
    table5_1_shading_lighting::FIGURE,
    chart_shading::FIGURE,
];

/// The crate's examples that are command-line tools rather than figures:
/// `frame_rate` times the rasterizer on `shared/bench/raster.md`'s scene.
pub const TOOLS: &[&str] = &["frame_rate"];
