//! The figures and charts of section 5.5, in chapter order.
//!
//! Each module holds one figure's scene and rendering as library code; its
//! example (`cargo run --release -p radiosity --example <name>`) and the
//! gallery both call it through [`ALL`]. The order follows the section: the
//! Cornell box that opens it (Fig. 5.36), the form factors (Fig. 5.37's
//! subject, measured in Chart 5.5.1), the system (5.23) solved on the exact
//! empty cube (Extra 5.5.1) and the solvers timed (Chart 5.5.2), the
//! radiosity picture with its colour bleeding (Fig. 5.38), radiosity
//! combined with ray tracing, as the end of 5.5.1 suggests (Extra 5.5.2),
//! and wavelet radiosity, the third family of solvers that 5.5.2 names
//! beside the matrix and progressive refinement (Chart 5.5.3, Extra 5.5.3).

use lighting::figure::Figure;

pub mod fig5_36_cornell_box;

pub mod chart_form_factors;
pub mod empty_cube;

pub mod chart_solvers;

pub mod fig5_38_colour_bleeding;

pub mod cornell_with_tracer;

pub mod chart_wavelet;
pub mod wavelet_floor;

/// Every figure of the section, in chapter order.
pub const ALL: &[Figure] = &[
    fig5_36_cornell_box::FIGURE,
    chart_form_factors::FIGURE,
    empty_cube::FIGURE,
    chart_solvers::FIGURE,
    fig5_38_colour_bleeding::FIGURE,
    cornell_with_tracer::FIGURE,
    chart_wavelet::FIGURE,
    wavelet_floor::FIGURE,
];

/// The crate's examples that are tools rather than figures (none: `empty_cube`, once a tool
/// with options, is now the figure Extra 5.5.1 at fixed parameters).
pub const TOOLS: &[&str] = &[];
