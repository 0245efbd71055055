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

// The page, out/index.html: built from entries that were never rendered, so
// these tests check the HTML without rendering the gallery.

use exercises::gallery::{CHAPTER_FIGURES, Section, missing_chapter_figures};
use exercises::gallery_html::{Machine, Rendered, book_link, escape, index_html};
use lighting::figure::{Figure, FigureOutput};

/// The render function of the entries here: they are never rendered.
fn not_rendered(_: &Path) -> Result<FigureOutput, Box<dyn std::error::Error>> {
    Err("the page's tests render nothing".into())
}

/// A machine that no test machine is, so that the page cannot have found it elsewhere.
const FAKE_MACHINE: Machine = Machine {
    logical_cpus: 3,
    os: "plan9",
    arch: "mips",
};

/// The folder the fake entries are written into.
fn fake_out() -> std::path::PathBuf {
    Path::new("/nowhere/out").to_path_buf()
}

/// Every figure of the registry as if rendered: one PNG and one CSV each.
fn registry_as_rendered() -> Vec<Rendered> {
    let out = fake_out();
    all_figures()
        .enumerate()
        .map(|(i, f)| Rendered {
            figure: *f,
            output: Ok(FigureOutput::files(vec![
                out.join(f.section).join(format!("{}.png", f.name)),
                out.join(f.section).join(format!("{}.csv", f.name)),
            ])),
            seconds: 0.01 * i as f64,
        })
        .collect()
}

/// The page of `rendered`, with the sections and missing figures of the real registry.
fn page_of(rendered: &[Rendered]) -> String {
    let missing = missing_chapter_figures(all_figures());
    index_html(SECTIONS, &fake_out(), rendered, &FAKE_MACHINE, &missing)
}

/// The tags `<img ...>` of a page.
fn img_tags(html: &str) -> Vec<&str> {
    html.split("<img ")
        .skip(1)
        .map(|rest| &rest[..rest.find('>').expect("an <img> tag is closed")])
        .collect()
}

/// The value of the attribute `name` in a tag's text.
fn attribute<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let start = tag.find(&format!("{name}=\""))? + name.len() + 2;
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// The byte offset of each section's heading in the page, in `SECTIONS` order.
fn heading_offsets(html: &str, sections: &[Section]) -> Vec<usize> {
    sections
        .iter()
        .map(|s| {
            let heading = format!("<h2 id=\"{}\">", s.krate);
            assert_eq!(
                html.matches(&heading).count(),
                1,
                "section {} must have exactly one heading",
                s.krate
            );
            html.find(&heading).unwrap()
        })
        .collect()
}

#[test]
fn the_page_has_every_section_once_in_chapter_order_each_linking_to_its_book_page() {
    let html = page_of(&registry_as_rendered());
    let sections: Vec<Section> = SECTIONS
        .iter()
        .filter(|s| !s.figures.is_empty())
        .copied()
        .collect();
    let offsets = heading_offsets(&html, &sections);
    assert!(
        offsets.windows(2).all(|w| w[0] < w[1]),
        "sections out of chapter order: {offsets:?}"
    );
    let root = workspace();
    for (i, s) in sections.iter().enumerate() {
        let end = offsets.get(i + 1).copied().unwrap_or(html.len());
        let link = format!("href=\"{}\"", book_link(s));
        assert!(
            html[offsets[i]..end].contains(&link),
            "section {} has no link {link}",
            s.krate
        );
        assert_eq!(book_link(s), format!("../docs/book/{}.html", s.book));
        let page = root.join("docs/src").join(format!("{}.md", s.book));
        assert!(
            page.is_file(),
            "{} links to a missing {}",
            s.krate,
            page.display()
        );
    }
}

#[test]
fn sections_come_once_in_chapter_order_whatever_order_the_figures_were_rendered_in() {
    // Rendered out of order, with two figures of one section apart: the page
    // still has texture after raytrace, each once, and keeps a stray section.
    let fake = |section, name, label| Rendered {
        figure: Figure {
            section,
            name,
            label,
            caption: "A fake figure.",
            render: not_rendered,
        },
        output: Err("not rendered".into()),
        seconds: 0.0,
    };
    let rendered = [
        fake("texture", "fig5_40_fake", "Fig. 5.40"),
        fake("raytrace", "fig5_20_fake", "Fig. 5.20"),
        fake("texture", "fig5_41_fake", "Fig. 5.41"),
        fake("nowhere", "stray_fake", "Extra 5.9.1"),
    ];
    let html = page_of(&rendered);
    let chosen: Vec<Section> = SECTIONS
        .iter()
        .filter(|s| s.krate == "raytrace" || s.krate == "texture")
        .copied()
        .collect();
    let offsets = heading_offsets(&html, &chosen);
    assert!(offsets[0] < offsets[1], "texture comes before raytrace");
    assert!(
        !html.contains("<h2 id=\"lighting\">"),
        "an empty section is shown"
    );
    let other = html
        .find("<h2 id=\"other\">")
        .expect("the stray figure's section");
    assert!(other > offsets[1] && html[other..].contains("id=\"stray_fake\""));
    // Each figure under its own section's heading.
    let texture = &html[offsets[1]..other];
    assert!(texture.contains("id=\"fig5_40_fake\"") && texture.contains("id=\"fig5_41_fake\""));
    assert!(html[offsets[0]..offsets[1]].contains("id=\"fig5_20_fake\""));
    // A failed figure says so where its images would be.
    assert_eq!(html.matches("class=\"error\"").count(), rendered.len());
}

#[test]
fn every_figure_has_one_anchor_a_contents_entry_and_images_with_its_label_and_caption_as_alt() {
    let rendered = registry_as_rendered();
    let html = page_of(&rendered);
    let contents = &html[..html.find("</nav>").expect("a table of contents")];
    for r in &rendered {
        let f = &r.figure;
        let anchor = format!("id=\"{}\"", f.name);
        assert_eq!(html.matches(&anchor).count(), 1, "{}: one anchor", f.name);
        assert!(
            contents.contains(&format!("href=\"#{}\"", f.name)),
            "{} is not in the table of contents",
            f.name
        );
        let src = format!("src=\"{}/{}.png\"", f.section, f.name);
        let tag = img_tags(&html)
            .into_iter()
            .find(|t| t.contains(&src))
            .unwrap_or_else(|| panic!("{} has no image {src}", f.name));
        assert_eq!(
            attribute(tag, "alt"),
            Some(escape(&format!("{}: {}", f.label, f.caption)).as_str()),
            "{}'s alt text",
            f.name
        );
    }
    // Every image, not only those found above, has alt text; CSV files are links.
    let images = img_tags(&html);
    assert_eq!(images.len(), rendered.len());
    assert!(
        images
            .iter()
            .all(|t| attribute(t, "alt").is_some_and(|a| a.len() > 10))
    );
    assert_eq!(html.matches(".csv\">").count(), rendered.len());
    // The sections and the missing list are in the contents too.
    for s in SECTIONS.iter().filter(|s| !s.figures.is_empty()) {
        assert!(contents.contains(&format!("href=\"#{}\"", s.krate)));
    }
    assert!(contents.contains("href=\"#missing\"") && html.contains("id=\"missing\""));
}

#[test]
fn the_page_has_a_viewport_tag_and_scales_images_to_its_width_without_pixelated_scaling() {
    let html = page_of(&registry_as_rendered());
    let head = &html[..html.find("</head>").expect("a head")];
    assert!(
        head.contains("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">")
    );
    let style = &head[head.find("<style>").unwrap()..head.find("</style>").unwrap()];
    let img_rule = style
        .lines()
        .find(|l| l.starts_with("img{"))
        .expect("a rule for images");
    assert!(img_rule.contains("max-width:100%") && img_rule.contains("height:auto"));
    assert!(!html.contains("pixelated") && !html.contains("crisp-edges"));
    // No fixed sizes on the images themselves that would override the rule.
    assert!(
        img_tags(&html)
            .iter()
            .all(|t| attribute(t, "width").is_none()
                && attribute(t, "height").is_none()
                && attribute(t, "style").is_none())
    );
}

#[test]
fn every_time_names_the_machine_and_its_logical_cpus() {
    let rendered = registry_as_rendered();
    let html = page_of(&rendered);
    let times: Vec<&str> = html
        .split("<span class=\"time\">")
        .skip(1)
        .map(|rest| &rest[..rest.find("</span>").unwrap()])
        .collect();
    assert_eq!(times.len(), rendered.len());
    for (r, time) in rendered.iter().zip(&times) {
        assert_eq!(
            *time,
            format!("[{:.2} s on plan9 mips, 3 logical CPUs]", r.seconds)
        );
    }
    assert!(html[..html.find("<nav>").unwrap()].contains("plan9 mips, 3 logical CPUs"));
    // The real machine is found at run time.
    let here = Machine::this();
    assert!(here.logical_cpus >= 1);
    assert_eq!(
        (here.os, here.arch),
        (std::env::consts::OS, std::env::consts::ARCH)
    );
}

#[test]
fn the_missing_figures_are_1_to_54_minus_the_chapter_figures_the_registry_names() {
    // The registered figure numbers, read from the labels here independently
    // of `chapter_figure_number`.
    let registered: BTreeSet<u32> = all_figures()
        .filter(|f| f.label.starts_with("Fig. 5."))
        .map(|f| f.label["Fig. 5.".len()..].parse::<u32>().unwrap())
        .collect();
    assert!(
        registered.iter().all(|n| (1..=54).contains(n)),
        "{registered:?}"
    );
    let expected: Vec<u32> = (1..=54).filter(|n| !registered.contains(n)).collect();
    assert_eq!(CHAPTER_FIGURES, 54);
    assert_eq!(missing_chapter_figures(all_figures()), expected);

    // The page lists exactly these, in order.
    let html = page_of(&registry_as_rendered());
    let list_start = html
        .find("<ul class=\"missing\">")
        .expect("the missing list");
    let list = &html[list_start..list_start + html[list_start..].find("</ul>").unwrap()];
    let listed: Vec<u32> = list
        .split("<li>Fig. 5.")
        .skip(1)
        .map(|item| item[..item.find("</li>").unwrap()].parse().unwrap())
        .collect();
    assert_eq!(listed, expected);

    // Charts, tables and extras of a section do not count as its figures:
    // "Chart 5.2.1" is not Fig. 5.2.
    let fake = |label| Figure {
        section: "lighting",
        name: "fake",
        label,
        caption: "A fake figure.",
        render: not_rendered,
    };
    let few = [
        fake("Fig. 5.1"),
        fake("Fig. 5.3"),
        fake("Chart 5.2.1"),
        fake("Table 5.4"),
    ];
    let mut rest = vec![2];
    rest.extend(4..=54);
    assert_eq!(missing_chapter_figures(&few), rest);
}
