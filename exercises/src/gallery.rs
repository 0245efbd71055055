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
    /// Its page of the book, `docs/src/<book>.md`, built to `docs/book/<book>.html`.
    pub book: &'static str,
    /// Its figures, in chapter order.
    pub figures: &'static [Figure],
    /// Its examples that are tools (they take command-line input), not figures.
    pub tools: &'static [&'static str],
}

/// The sections in chapter order.
pub const SECTIONS: &[Section] = &[
    Section {
        krate: "lighting",
        book: "lighting",
        title: "5.1 Lighting models",
        figures: lighting::figures::ALL,
        tools: lighting::figures::TOOLS,
    },
    Section {
        krate: "shading",
        book: "shading",
        title: "5.2 Shading polygon meshes",
        figures: shading::figures::ALL,
        tools: shading::figures::TOOLS,
    },
    Section {
        krate: "raytrace",
        book: "raytrace",
        title: "5.3 Ray tracing",
        figures: raytrace::figures::ALL,
        tools: raytrace::figures::TOOLS,
    },
    Section {
        krate: "texture",
        book: "texture",
        title: "5.4 Textures",
        figures: texture::figures::ALL,
        tools: texture::figures::TOOLS,
    },
    Section {
        krate: "radiosity",
        book: "radiosity",
        title: "5.5 Radiosity",
        figures: radiosity::figures::ALL,
        tools: radiosity::figures::TOOLS,
    },
    Section {
        krate: "realtime",
        book: "realtime",
        title: "5.6 Real-time rendering",
        figures: realtime::figures::ALL,
        tools: realtime::figures::TOOLS,
    },
    Section {
        krate: "npr",
        book: "npr",
        title: "5.7 Non-photorealistic rendering",
        figures: npr::figures::ALL,
        tools: npr::figures::TOOLS,
    },
    Section {
        krate: "exercises",
        book: "exercises",
        title: "Exercises",
        figures: crate::figures::ALL,
        tools: crate::figures::TOOLS,
    },
];

/// The number of the chapter's last figure: its figures are Fig. 5.1 ... Fig. 5.54.
pub const CHAPTER_FIGURES: u32 = 54;

/// The chapter figure a label names: `Some(22)` for `"Fig. 5.22"`, `None` for
/// a table, chart or extra.
///
/// ```
/// use exercises::gallery::chapter_figure_number;
/// assert_eq!(chapter_figure_number("Fig. 5.22"), Some(22));
/// assert_eq!(chapter_figure_number("Chart 5.3.2"), None);
/// ```
pub fn chapter_figure_number(label: &str) -> Option<u32> {
    label.strip_prefix("Fig. 5.")?.parse().ok()
}

/// The chapter's figures (5.1 ... 5.54, by number) that none of `figures` reproduces.
pub fn missing_chapter_figures<'a>(figures: impl IntoIterator<Item = &'a Figure>) -> Vec<u32> {
    let present: std::collections::BTreeSet<u32> = figures
        .into_iter()
        .filter_map(|f| chapter_figure_number(f.label))
        .collect();
    (1..=CHAPTER_FIGURES)
        .filter(|n| !present.contains(n))
        .collect()
}

/// Every figure of every section, in chapter order.
pub fn all_figures() -> impl Iterator<Item = &'static Figure> {
    SECTIONS.iter().flat_map(|s| s.figures.iter())
}
