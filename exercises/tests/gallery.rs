//! The gallery lists every figure of every section, and every entry follows the contract.

use exercises::gallery::{SECTIONS, all_figures};
use std::collections::BTreeSet;
use std::path::Path;

/// The workspace, found from the folder `cargo test` runs this test in.
fn workspace() -> std::path::PathBuf {
    let here = std::env::current_dir().unwrap();
    lighting::output::find_workspace_root(&here).expect("the test runs inside the workspace")
}

#[test]
fn every_example_of_every_section_is_a_figure_of_its_crate_or_a_tool() {
    let root = workspace();
    let mut missing = Vec::new();
    for section in SECTIONS {
        let listed: BTreeSet<&str> = section.figures.iter().map(|f| f.name).collect();
        let Ok(entries) = std::fs::read_dir(root.join(section.krate).join("examples")) else {
            continue;
        };
        for entry in entries {
            let path = entry.unwrap().path();
            let name = path.file_stem().unwrap().to_string_lossy().into_owned();
            let is_example =
                path.extension().is_some_and(|e| e == "rs") || path.join("main.rs").is_file();
            if is_example
                && !listed.contains(name.as_str())
                && !section.tools.contains(&name.as_str())
            {
                missing.push(format!("{}/examples/{name}", section.krate));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "examples that are neither in their crate's figures::ALL nor in figures::TOOLS: {missing:?}"
    );
}

#[test]
fn every_figure_has_a_valid_label_a_caption_and_a_unique_name_in_its_own_section() {
    let mut names = BTreeSet::new();
    for section in SECTIONS {
        for f in section.figures {
            assert_eq!(
                f.section, section.krate,
                "{} is listed under the wrong crate",
                f.name
            );
            assert!(
                lighting::figure::is_valid_label(f.label),
                "{}: label {:?} is not \"Fig. 5.N\", \"Table 5.N\", \"Chart 5.S.k\" or \"Extra 5.S.k\"",
                f.name,
                f.label
            );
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
                    || f.label.starts_with("Extra"),
                "{}: figure examples are named fig5_NN_topic, table5_N_topic or chart_topic (STYLE.md)",
                f.name
            );
        }
    }
}

#[test]
fn the_example_of_every_figure_is_a_thin_main_over_its_crate() {
    let root = workspace();
    for f in all_figures() {
        let path = root
            .join(f.section)
            .join("examples")
            .join(format!("{}.rs", f.name));
        let text =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let code: Vec<&str> = text
            .lines()
            .filter(|l| !l.trim_start().starts_with("//") && !l.trim().is_empty())
            .collect();
        assert!(
            code.len() <= 5,
            "{} has {} lines of code: an example is a thin main over {}::figures",
            path.display(),
            code.len(),
            f.section
        );
        assert!(
            text.contains(&format!("{}::figures::{}", f.section, f.name)),
            "{} does not call {}::figures::{}",
            path.display(),
            f.section,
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
    for f in all_figures()
        .filter(|f| RENDERED_SECTIONS.contains(&f.section) && !f.name.starts_with("chart_"))
    {
        let section_dir = dir.join(f.section);
        std::fs::create_dir_all(&section_dir).unwrap();
        let output = (f.render)(&section_dir).unwrap_or_else(|e| panic!("{} failed: {e}", f.name));
        assert!(!output.files.is_empty(), "{} wrote nothing", f.name);
        // The diagrams' SVGs are checked by `tests/diagrams.rs`; here the renders.
        for file in output
            .files
            .iter()
            .filter(|p| p.extension().is_some_and(|e| e == "png"))
        {
            let img = image::open(file).unwrap().to_rgb8();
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
