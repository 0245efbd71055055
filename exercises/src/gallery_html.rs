//! The gallery's page, `out/index.html`, built from what the `gallery` binary rendered.
//!
//! The page is a plain string built here, apart from the rendering, so that
//! its tests (in `tests/gallery.rs`) check it without rendering anything:
//!
//! - a table of contents links to each section (`#lighting`) and each figure
//!   (`#fig5_01_ambient`, the anchors the book links to);
//! - the sections come in chapter order, each once, each with a link back to
//!   its page of the book (`../docs/book/<page>.html`, the book being built
//!   into `docs/book/` beside `out/`);
//! - images scale down to the page width (a phone included: the page has a
//!   viewport tag) and are never scaled with `pixelated`, which would hide the
//!   anti-aliasing that several figures are there to show;
//! - every image has the figure's label and caption as alt text;
//! - the times name the machine (OS, architecture, logical CPUs);
//! - the chapter's figures 5.1-5.54 that no figure reproduces yet are listed,
//!   computed from the registry by [`missing_chapter_figures`].
//!
//! [`missing_chapter_figures`]: crate::gallery::missing_chapter_figures

use crate::gallery::Section;
use lighting::figure::{Figure, FigureOutput};
use std::fmt::Write as _;
use std::path::Path;

/// What rendering one figure produced.
pub struct Rendered {
    /// The figure.
    pub figure: Figure,
    /// What it wrote, or why it failed.
    pub output: Result<FigureOutput, String>,
    /// Its wall-clock rendering time in seconds.
    pub seconds: f64,
}

/// The machine the times were measured on.
#[derive(Clone, Debug, PartialEq)]
pub struct Machine {
    /// Logical CPUs available to the program (`std::thread::available_parallelism`).
    pub logical_cpus: usize,
    /// The operating system, e.g. `"linux"` (`std::env::consts::OS`).
    pub os: &'static str,
    /// The processor architecture, e.g. `"x86_64"` (`std::env::consts::ARCH`).
    pub arch: &'static str,
}

impl Machine {
    /// The machine this program runs on.
    pub fn this() -> Machine {
        Machine {
            logical_cpus: std::thread::available_parallelism().map_or(1, |n| n.get()),
            os: std::env::consts::OS,
            arch: std::env::consts::ARCH,
        }
    }

    /// E.g. `"linux x86_64, 2 logical CPUs"`.
    pub fn describe(&self) -> String {
        let cpus = if self.logical_cpus == 1 {
            "CPU"
        } else {
            "CPUs"
        };
        format!(
            "{} {}, {} logical {cpus}",
            self.os, self.arch, self.logical_cpus
        )
    }
}

/// Where a section's book page is, seen from `out/index.html`.
pub fn book_link(section: &Section) -> String {
    format!("../docs/book/{}.html", section.book)
}

/// The gallery page.
///
/// `sections` in chapter order (the registry's [`SECTIONS`]); `out` is the
/// folder the page is written into (file links are made relative to it);
/// `missing` the chapter's figure numbers that nothing reproduces (see
/// [`missing_chapter_figures`]). A rendered figure whose section is not in
/// `sections` still appears, in a last section "Other".
///
/// [`SECTIONS`]: crate::gallery::SECTIONS
/// [`missing_chapter_figures`]: crate::gallery::missing_chapter_figures
pub fn index_html(
    sections: &[Section],
    out: &Path,
    rendered: &[Rendered],
    machine: &Machine,
    missing: &[u32],
) -> String {
    let machine = escape(&machine.describe());
    let mut html = format!(
        "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>Realistic rendering: the chapter's figures</title>\n<style>\n\
         body{{font-family:sans-serif;max-width:70em;margin:auto;padding:1em;line-height:1.4}}\n\
         figure{{margin:1.5em 0;border-top:1px solid #ccc;padding-top:.5em}}\n\
         img{{max-width:100%;height:auto}}\n\
         nav ul ul{{font-size:90%}}\n\
         .time{{color:#555}}.error{{color:#b00}}\n</style></head><body>\n\
         <h1>Realistic rendering: the chapter's figures</h1>\n\
         <p>Rendered by <code>cargo run --release -p exercises --bin gallery</code>; \
         each figure is library code of its section's crate (<code>figures</code>), \
         also runnable as that crate's example. Times are wall-clock seconds of one \
         run on {machine}, shared with whatever else ran then.</p>\n"
    );

    // Which rendered figures go in which section, in chapter order.
    let mut groups: Vec<Group> = sections
        .iter()
        .map(|s| Group {
            id: s.krate,
            title: s.title,
            book: Some(book_link(s)),
            figures: rendered
                .iter()
                .filter(|r| r.figure.section == s.krate)
                .collect(),
        })
        .collect();
    groups.push(Group {
        id: "other",
        title: "Other",
        book: None,
        figures: rendered
            .iter()
            .filter(|r| !sections.iter().any(|s| s.krate == r.figure.section))
            .collect(),
    });
    groups.retain(|g| !g.figures.is_empty());

    html.push_str("<nav><h2>Contents</h2><ul>\n");
    for g in &groups {
        let _ = writeln!(
            html,
            "<li><a href=\"#{}\">{}</a><ul>",
            g.id,
            escape(g.title)
        );
        for r in &g.figures {
            let _ = writeln!(
                html,
                "<li><a href=\"#{name}\">{label}</a> <code>{name}</code></li>",
                name = r.figure.name,
                label = escape(r.figure.label),
            );
        }
        html.push_str("</ul></li>\n");
    }
    html.push_str(
        "<li><a href=\"#missing\">The chapter's figures not yet reproduced</a></li>\n</ul></nav>\n",
    );

    for g in &groups {
        let _ = writeln!(
            html,
            "<section><h2 id=\"{}\">{}</h2>",
            g.id,
            escape(g.title)
        );
        if let Some(book) = &g.book {
            let _ = writeln!(
                html,
                "<p><a class=\"book\" href=\"{book}\">This section in the book</a></p>"
            );
        }
        for r in &g.figures {
            figure_html(&mut html, out, r, &machine);
        }
        html.push_str("</section>\n");
    }

    html.push_str(
        "<section><h2 id=\"missing\">The chapter's figures not yet reproduced</h2>\n<ul class=\"missing\">\n",
    );
    for n in missing {
        let _ = writeln!(html, "<li>Fig. 5.{n}</li>");
    }
    if missing.is_empty() {
        html.push_str("<li>none: every figure of the chapter is reproduced</li>\n");
    }
    html.push_str("</ul></section>\n</body></html>\n");
    html
}

/// One section of the page: its anchor, title, book page and figures.
struct Group<'a> {
    id: &'static str,
    title: &'static str,
    book: Option<String>,
    figures: Vec<&'a Rendered>,
}

/// One figure's entry of the page; `machine` is already escaped.
fn figure_html(html: &mut String, out: &Path, r: &Rendered, machine: &str) {
    let f = &r.figure;
    let measured = match &r.output {
        Ok(o) if !o.measured.is_empty() => format!(" {}", escape(&o.measured)),
        _ => String::new(),
    };
    let _ = writeln!(
        html,
        "<figure id=\"{name}\"><figcaption><b>{label}</b> ({section}::figures::{name}) \
         {caption}{measured} <span class=\"time\">[{seconds:.2} s on {machine}]</span></figcaption>",
        name = f.name,
        label = escape(f.label),
        section = f.section,
        caption = escape(f.caption),
        seconds = r.seconds,
    );
    match &r.output {
        Ok(output) => {
            for file in &output.files {
                let rel = file.strip_prefix(out).unwrap_or(file);
                let rel = escape(&rel.to_string_lossy().replace('\\', "/"));
                let is_image = matches!(
                    file.extension().and_then(|e| e.to_str()),
                    Some("png" | "svg")
                );
                if is_image {
                    let _ = writeln!(
                        html,
                        "<div><img src=\"{rel}\" alt=\"{label}: {caption}\"></div>",
                        label = escape(f.label),
                        caption = escape(f.caption)
                    );
                } else {
                    let _ = writeln!(html, "<div><a href=\"{rel}\">{rel}</a></div>");
                }
            }
        }
        Err(e) => {
            let _ = writeln!(html, "<p class=\"error\">failed: {}</p>", escape(e));
        }
    }
    html.push_str("</figure>\n");
}

/// Escapes text for HTML (element content and attribute values).
pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
