//! The gallery lists every figure example, and every entry follows the contract.

use exercises::gallery::FIGURES;
use std::collections::BTreeSet;
use std::path::Path;

/// The crates whose `examples/` folders hold figures, in chapter order.
const SECTIONS: [&str; 7] = [
    "lighting",
    "shading",
    "raytrace",
    "texture",
    "radiosity",
    "realtime",
    "npr",
];

/// Examples that are tools rather than figures (they take command-line input).
const NOT_FIGURES: [&str; 3] = [
    "shading/frame_rate",
    "raytrace/primary_rays",
    "radiosity/empty_cube",
];

#[test]
fn every_example_of_every_section_is_in_the_gallery() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let listed: BTreeSet<String> = FIGURES
        .iter()
        .map(|f| format!("{}/{}", f.section, f.name))
        .collect();
    let mut missing = Vec::new();
    for section in SECTIONS {
        let Ok(entries) = std::fs::read_dir(root.join(section).join("examples")) else {
            continue;
        };
        for entry in entries {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "rs") {
                let name = path.file_stem().unwrap().to_string_lossy().into_owned();
                let key = format!("{section}/{name}");
                if !listed.contains(&key) && !NOT_FIGURES.contains(&key.as_str()) {
                    missing.push(key);
                }
            }
        }
    }
    assert!(
        missing.is_empty(),
        "examples missing from exercises/src/gallery.rs: {missing:?}"
    );
}

#[test]
fn every_gallery_entry_has_a_figure_number_a_caption_and_a_unique_name() {
    let mut names = BTreeSet::new();
    for f in FIGURES {
        assert!(!f.figure.is_empty(), "{} has no figure number", f.name);
        assert!(
            f.caption.len() > 20,
            "{} needs a caption that says what to look for",
            f.name
        );
        assert!(names.insert(f.name), "{} is listed twice", f.name);
        assert!(
            f.name.starts_with("fig5_")
                || f.name.starts_with("table5_")
                || f.name.starts_with("chart_")
                || f.figure.starts_with("Extra"),
            "{}: figure examples are named fig5_NN_topic, table5_N_topic or chart_topic (STYLE.md)",
            f.name
        );
    }
}

/// The sections whose figures `cargo test` renders (each in well under a second at `opt-level = 1`).
const RENDERED_SECTIONS: [&str; 2] = ["lighting", "shading"];

#[test]
fn the_lighting_and_shading_figures_render_to_pngs_that_are_not_blank() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("gallery_figures");
    // Charts time their methods, and tests do not time things: only the figures here.
    for f in FIGURES
        .iter()
        .filter(|f| RENDERED_SECTIONS.contains(&f.section) && !f.name.starts_with("chart_"))
    {
        let section_dir = dir.join(f.section);
        std::fs::create_dir_all(&section_dir).unwrap();
        let files = (f.render)(&section_dir).unwrap_or_else(|e| panic!("{} failed: {e}", f.name));
        assert!(!files.is_empty(), "{} wrote nothing", f.name);
        for file in files {
            let img = image::open(&file).unwrap().to_rgb8();
            let max = img
                .pixels()
                .map(|p| p.0.iter().copied().max().unwrap())
                .max()
                .unwrap();
            let min = img
                .pixels()
                .map(|p| p.0.iter().copied().min().unwrap())
                .min()
                .unwrap();
            assert!(
                max > 100 && min < 20,
                "{} looks blank: values in {min}..={max}",
                file.display()
            );
        }
    }
}
