//! Renders every figure and chart of the workspace into `out/`, with `out/index.html`.
//!
//! ```text
//! cargo run --release -p exercises --bin gallery            # everything
//! cargo run --release -p exercises --bin gallery -- phong   # only names containing "phong"
//! ```
//!
//! Progress goes to stderr. A figure that fails does not stop the others:
//! its error is printed and shown in the index, and the command exits with
//! status 1 at the end.

use exercises::gallery::{FIGURES, Figure};
use indicatif::{ProgressBar, ProgressStyle};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What rendering one figure produced.
struct Rendered {
    figure: Figure,
    files: Result<Vec<PathBuf>, String>,
    seconds: f64,
}

fn main() {
    let filter: Vec<String> = std::env::args().skip(1).collect();
    let chosen: Vec<Figure> = FIGURES
        .iter()
        .filter(|f| filter.is_empty() || filter.iter().any(|p| f.name.contains(p.as_str())))
        .copied()
        .collect();
    if chosen.is_empty() {
        eprintln!("no figure matches {filter:?}; the figures are:");
        for f in FIGURES {
            eprintln!("  {}/{}", f.section, f.name);
        }
        std::process::exit(2);
    }

    let out = lighting::output::out_dir("");
    let bar = ProgressBar::new(chosen.len() as u64).with_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} figures, {elapsed} {msg}")
            .expect("the template is valid"),
    );
    let mut rendered = Vec::new();
    for figure in chosen {
        bar.set_message(format!("{}/{}", figure.section, figure.name));
        let start = Instant::now();
        let files =
            (figure.render)(&lighting::output::out_dir(figure.section)).map_err(|e| e.to_string());
        let seconds = start.elapsed().as_secs_f64();
        if let Err(e) = &files {
            bar.println(format!("FAILED {}/{}: {e}", figure.section, figure.name));
        }
        rendered.push(Rendered {
            figure,
            files,
            seconds,
        });
        bar.inc(1);
    }
    bar.finish_with_message("done");

    let index = out.join("index.html");
    if let Err(e) = std::fs::write(&index, index_html(&out, &rendered)) {
        eprintln!("cannot write {}: {e}", index.display());
        std::process::exit(1);
    }
    eprintln!("wrote {}", index.display());
    if rendered.iter().any(|r| r.files.is_err()) {
        std::process::exit(1);
    }
}

/// The gallery page: every figure with its number, caption and render time, grouped by section.
fn index_html(out: &Path, rendered: &[Rendered]) -> String {
    let mut html = String::from(
        "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>Realistic rendering: the chapter's figures</title>\n<style>\
         body{font-family:sans-serif;max-width:70em;margin:auto;padding:1em}\
         figure{margin:1.5em 0;border-top:1px solid #ccc;padding-top:.5em}\
         img{max-width:100%;image-rendering:pixelated}\
         .time{color:#666}.error{color:#b00}</style></head><body>\n\
         <h1>Realistic rendering: the chapter's figures</h1>\n\
         <p>Rendered by <code>cargo run --release -p exercises --bin gallery</code>; \
         each figure is an example of its section's crate. Times are wall-clock \
         seconds on the machine that rendered them.</p>\n",
    );
    let mut section = "";
    for r in rendered {
        if r.figure.section != section {
            section = r.figure.section;
            let _ = writeln!(html, "<h2>{section}</h2>");
        }
        let f = &r.figure;
        let _ = writeln!(
            html,
            "<figure id=\"{name}\"><figcaption><b>{number}</b> ({section}/examples/{name}.rs) {caption} \
             <span class=\"time\">[{seconds:.2} s]</span></figcaption>",
            name = f.name,
            number = escape(f.figure),
            section = f.section,
            caption = escape(f.caption),
            seconds = r.seconds,
        );
        match &r.files {
            Ok(files) => {
                for file in files {
                    let rel = file.strip_prefix(out).unwrap_or(file);
                    let rel = rel.to_string_lossy().replace('\\', "/");
                    let is_image = matches!(
                        file.extension().and_then(|e| e.to_str()),
                        Some("png" | "svg")
                    );
                    if is_image {
                        let _ = writeln!(html, "<div><img src=\"{rel}\" alt=\"{rel}\"></div>");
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
    html.push_str("</body></html>\n");
    html
}

/// Escapes text for HTML.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
