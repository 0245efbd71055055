//! Renders every figure and chart of the workspace into `out/`, with `out/index.html`.
//!
//! ```text
//! cargo run --release -p exercises --bin gallery            # everything
//! cargo run --release -p exercises --bin gallery -- phong   # only names containing "phong"
//! ```
//!
//! The sections come in chapter order, each crate's figures in the order of
//! its `figures::ALL`. Progress goes to stderr. A figure that fails does not
//! stop the others: its error is printed and shown in the index, and the
//! command exits with status 1 at the end. The page itself is built by
//! [`exercises::gallery_html::index_html`].

use clap::Parser;
use exercises::gallery::{SECTIONS, all_figures, missing_chapter_figures};
use exercises::gallery_html::{Machine, Rendered, index_html};
use indicatif::{ProgressBar, ProgressStyle};
use lighting::figure::Figure;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Renders the chapter's figures into out/ and writes out/index.html.
#[derive(Parser)]
#[command(name = "gallery")]
struct Args {
    /// Render only the figures whose names contain one of these words (all if none).
    filter: Vec<String>,
    /// The folder to write into [default: out/ of the workspace you are in].
    #[arg(long, value_name = "DIR")]
    out_dir: Option<PathBuf>,
}

fn main() -> ExitCode {
    let args = Args::parse();
    let chosen: Vec<Figure> = all_figures()
        .filter(|f| args.filter.is_empty() || args.filter.iter().any(|p| f.name.contains(p)))
        .copied()
        .collect();
    if chosen.is_empty() {
        eprintln!("no figure matches {:?}; the figures are:", args.filter);
        for f in all_figures() {
            eprintln!("  {}/{}", f.section, f.name);
        }
        return ExitCode::from(2);
    }
    let out = match args.out_dir {
        Some(dir) => dir,
        None => match lighting::output::out_dir("") {
            Ok(dir) => dir,
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::from(2);
            }
        },
    };

    let bar = ProgressBar::new(chosen.len() as u64).with_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} figures, {elapsed} {msg}")
            .expect("the template is valid"),
    );
    let mut rendered = Vec::new();
    for figure in chosen {
        bar.set_message(format!("{}/{}", figure.section, figure.name));
        let start = Instant::now();
        let dir = out.join(figure.section);
        let output = std::fs::create_dir_all(&dir)
            .map_err(|e| format!("{}: {e}", dir.display()))
            .and_then(|()| (figure.render)(&dir).map_err(|e| e.to_string()));
        let seconds = start.elapsed().as_secs_f64();
        if let Err(e) = &output {
            bar.println(format!("FAILED {}/{}: {e}", figure.section, figure.name));
        }
        rendered.push(Rendered {
            figure,
            output,
            seconds,
        });
        bar.inc(1);
    }
    bar.finish_with_message("done");

    let index = out.join("index.html");
    // The missing figures come from the whole registry, not from the filter.
    let missing = missing_chapter_figures(all_figures());
    let page = index_html(SECTIONS, &out, &rendered, &Machine::this(), &missing);
    if let Err(e) = lighting::output::write_text(&index, &page) {
        eprintln!("error: {e}");
        return ExitCode::from(1);
    }
    eprintln!("wrote {}", index.display());
    if rendered.iter().any(|r| r.output.is_err()) {
        return ExitCode::from(1);
    }
    ExitCode::SUCCESS
}
