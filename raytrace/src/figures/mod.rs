//! The figures and charts of this section, in chapter order (being moved here from `examples/`).

use lighting::figure::Figure;

pub mod chart_scene_scale;

/// Every figure of the section, in chapter order.
pub const ALL: &[Figure] = &[chart_scene_scale::FIGURE];

/// The crate's examples that are tools rather than figures.
pub const TOOLS: &[&str] = &[];
