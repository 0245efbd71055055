//! The registry of every figure and chart of the workspace, in chapter order.
//!
//! Each section crate lists its figures in `figures::ALL` (the scenes and
//! renderings are library code there; the crate's examples are thin `main`s
//! over them, see [`lighting::figure`]). The gallery walks the crates in
//! chapter order, so nothing here is compiled from another crate's folder.

use lighting::figure::Figure;

/// One section of the chapter and its crate's figures.
#[derive(Clone, Copy, Debug)]
pub struct Section {
    /// The crate, which is also the folder under `out/`, e.g. `"lighting"`.
    pub krate: &'static str,
    /// The chapter's section number and title.
    pub title: &'static str,
    /// Its figures, in chapter order.
    pub figures: &'static [Figure],
    /// Its examples that are tools (they take command-line input), not figures.
    pub tools: &'static [&'static str],
}

/// The sections in chapter order.
pub const SECTIONS: &[Section] = &[
    Section {
        krate: "lighting",
        title: "5.1 Lighting models",
        figures: lighting::figures::ALL,
        tools: lighting::figures::TOOLS,
    },
    Section {
        krate: "shading",
        title: "5.2 Shading polygon meshes",
        figures: shading::figures::ALL,
        tools: shading::figures::TOOLS,
    },
    Section {
        krate: "raytrace",
        title: "5.3 Ray tracing",
        figures: raytrace::figures::ALL,
        tools: raytrace::figures::TOOLS,
    },
    Section {
        krate: "texture",
        title: "5.4 Textures",
        figures: texture::figures::ALL,
        tools: texture::figures::TOOLS,
    },
    Section {
        krate: "radiosity",
        title: "5.5 Radiosity",
        figures: radiosity::figures::ALL,
        tools: radiosity::figures::TOOLS,
    },
    Section {
        krate: "realtime",
        title: "5.6 Real-time rendering",
        figures: realtime::figures::ALL,
        tools: realtime::figures::TOOLS,
    },
    Section {
        krate: "npr",
        title: "5.7 Non-photorealistic rendering",
        figures: npr::figures::ALL,
        tools: npr::figures::TOOLS,
    },
    Section {
        krate: "exercises",
        title: "Exercises",
        figures: crate::figures::ALL,
        tools: crate::figures::TOOLS,
    },
];

/// Every figure of every section, in chapter order.
pub fn all_figures() -> impl Iterator<Item = &'static Figure> {
    SECTIONS.iter().flat_map(|s| s.figures.iter())
}
