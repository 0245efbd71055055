//! The book in `docs/` stays honest without mdBook: every listing it includes exists.
//!
//! The book never pastes code (STYLE.md P12); it includes it from compiled
//! files with `{{#include PATH:ANCHOR}}` (or `{{#rustdoc_include ...}}`) and
//! `// ANCHOR: name` ... `// ANCHOR_END: name` lines in the source. mdBook
//! only *warns* about a missing file or anchor, and building the workspace
//! does not run mdBook, so these tests read the Markdown themselves: a
//! renamed file, a deleted anchor or a page left out of `SUMMARY.md` fails
//! `cargo test --workspace`.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

/// The book's source folder, `docs/src` at the top of the workspace.
fn book_src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("docs")
        .join("src")
}

/// Every `.md` file under `dir`, recursively, sorted.
fn markdown_files(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let entries =
        fs::read_dir(dir).unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()));
    for entry in entries {
        let path = entry.expect("a readable directory entry").path();
        if path.is_dir() {
            files.extend(markdown_files(&path));
        } else if path.extension().is_some_and(|e| e == "md") {
            files.push(path);
        }
    }
    files.sort();
    files
}

/// One include directive found in a page.
#[derive(Debug)]
struct Include {
    /// The page it is in.
    page: PathBuf,
    /// Its line in the page, from 1.
    line: usize,
    /// `include` or `rustdoc_include`.
    directive: String,
    /// The file it names, as written (relative to the page's folder).
    path: String,
    /// The anchor after the path's `:`, if it is a name (not line numbers).
    anchor: Option<String>,
}

/// Whether the part after `path:` selects lines (`10`, `10:20`, `:20`) rather than an anchor.
fn is_line_range(selector: &str) -> bool {
    selector.chars().all(|c| c.is_ascii_digit() || c == ':')
}

/// Every `{{#include ...}}` and `{{#rustdoc_include ...}}` of `text`, skipping escaped `\{{#...}}`.
fn includes_of(page: &Path, text: &str) -> Vec<Include> {
    let mut found = Vec::new();
    for (index, line) in text.lines().enumerate() {
        let mut rest = line;
        let mut offset = 0;
        while let Some(start) = rest.find("{{#") {
            let escaped = line[..offset + start].ends_with('\\');
            let body_start = start + 3;
            let Some(len) = rest[body_start..].find("}}") else {
                break;
            };
            let body = rest[body_start..body_start + len].trim();
            offset += body_start + len + 2;
            rest = &line[offset..];
            if escaped {
                continue;
            }
            let (directive, argument) = body.split_once(char::is_whitespace).unwrap_or((body, ""));
            if directive != "include" && directive != "rustdoc_include" {
                continue;
            }
            let argument = argument.trim();
            let (path, anchor) = match argument.split_once(':') {
                Some((path, selector)) if !is_line_range(selector) => {
                    (path, Some(selector.trim().to_owned()))
                }
                Some((path, _)) => (path, None),
                None => (argument, None),
            };
            found.push(Include {
                page: page.to_owned(),
                line: index + 1,
                directive: directive.to_owned(),
                path: path.trim().to_owned(),
                anchor,
            });
        }
    }
    found
}

/// Every include of every page of the book.
fn all_includes() -> Vec<Include> {
    markdown_files(&book_src())
        .iter()
        .flat_map(|page| {
            let text = fs::read_to_string(page)
                .unwrap_or_else(|e| panic!("cannot read {}: {e}", page.display()));
            includes_of(page, &text)
        })
        .collect()
}

/// The name after `marker` (`ANCHOR:` or `ANCHOR_END:`) on `line`, as mdBook reads it.
fn anchor_on_line<'a>(line: &'a str, marker: &str) -> Option<&'a str> {
    let (_, after) = line.split_once(marker)?;
    let name = after.trim_start();
    let end = name
        .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == '-'))
        .unwrap_or(name.len());
    Some(&name[..end])
}

/// Where `ANCHOR: name` and `ANCHOR_END: name` are in `text` (0-based lines), if both are.
fn anchor_lines(text: &str, name: &str) -> (Option<usize>, Option<usize>) {
    let mut start = None;
    let mut end = None;
    for (index, line) in text.lines().enumerate() {
        if anchor_on_line(line, "ANCHOR_END:") == Some(name) {
            end = end.or(Some(index));
        } else if anchor_on_line(line, "ANCHOR:") == Some(name) {
            start = start.or(Some(index));
        }
    }
    (start, end)
}

/// The pages `SUMMARY.md` links to, as paths relative to `docs/src`.
fn summary_links(summary: &str) -> Vec<String> {
    let mut links = Vec::new();
    let mut rest = summary;
    while let Some(open) = rest.find("](") {
        let after = &rest[open + 2..];
        let Some(close) = after.find(')') else {
            break;
        };
        let target = after[..close].trim();
        // Drop a fragment (`page.md#section`); keep only Markdown pages.
        let target = target.split('#').next().unwrap_or("");
        if target.ends_with(".md") {
            links.push(target.to_owned());
        }
        rest = &after[close + 1..];
    }
    links
}

#[test]
fn the_include_parser_reads_paths_anchors_and_line_ranges_and_skips_escapes() {
    let text = "{{#include ../a.rs:alpha}} and {{#rustdoc_include b.rs}}\n\
                `\\{{#include not/this.rs}}` {{#include c.rs:3:9}} {{#title x}}";
    let found = includes_of(Path::new("page.md"), text);
    let summary: Vec<_> = found
        .iter()
        .map(|i| {
            (
                i.directive.as_str(),
                i.path.as_str(),
                i.anchor.as_deref(),
                i.line,
            )
        })
        .collect();
    assert_eq!(
        summary,
        [
            ("include", "../a.rs", Some("alpha"), 1),
            ("rustdoc_include", "b.rs", None, 1),
            ("include", "c.rs", None, 2),
        ]
    );
}

#[test]
fn an_anchor_name_does_not_match_a_longer_name_that_starts_with_it() {
    let text = "// ANCHOR: render_all\nfn f() {}\n// ANCHOR_END: render_all\n";
    assert_eq!(anchor_lines(text, "render"), (None, None));
    assert_eq!(anchor_lines(text, "render_all"), (Some(0), Some(2)));
}

#[test]
fn the_book_includes_code_from_the_crates() {
    // Guards the tests below against passing because they found nothing.
    let includes = all_includes();
    assert!(
        includes.iter().any(|i| i.anchor.is_some()),
        "no anchored {{{{#include}}}} found under {}",
        book_src().display()
    );
}

#[test]
fn every_included_file_exists() {
    let missing: Vec<String> = all_includes()
        .iter()
        .filter(|i| {
            !i.page
                .parent()
                .expect("a page has a folder")
                .join(&i.path)
                .is_file()
        })
        .map(|i| {
            format!(
                "{}:{}: {{{{#{} {}}}}}",
                i.page.display(),
                i.line,
                i.directive,
                i.path
            )
        })
        .collect();
    assert!(
        missing.is_empty(),
        "included files that do not exist:\n{}",
        missing.join("\n")
    );
}

#[test]
fn every_included_anchor_has_a_start_and_an_end_line_in_that_order() {
    let mut problems = Vec::new();
    for include in all_includes() {
        let Some(name) = &include.anchor else {
            continue;
        };
        let file = include
            .page
            .parent()
            .expect("a page has a folder")
            .join(&include.path);
        let Ok(text) = fs::read_to_string(&file) else {
            continue; // reported by every_included_file_exists
        };
        let place = format!("{}:{}", include.page.display(), include.line);
        let file = file.display();
        match anchor_lines(&text, name) {
            (Some(start), Some(end)) if start + 1 < end => {}
            (Some(_), Some(_)) => problems.push(format!(
                "{place}: in {file}, no code between ANCHOR: {name} and a later ANCHOR_END: {name}"
            )),
            (start, end) => {
                if start.is_none() {
                    problems.push(format!("{place}: no `ANCHOR: {name}` in {file}"));
                }
                if end.is_none() {
                    problems.push(format!("{place}: no `ANCHOR_END: {name}` in {file}"));
                }
            }
        }
    }
    assert!(
        problems.is_empty(),
        "broken anchors:\n{}",
        problems.join("\n")
    );
}

#[test]
fn every_page_listed_in_the_summary_exists() {
    let src = book_src();
    let summary = fs::read_to_string(src.join("SUMMARY.md")).expect("docs/src/SUMMARY.md exists");
    let links = summary_links(&summary);
    assert!(!links.is_empty(), "SUMMARY.md lists no pages");
    let missing: Vec<&String> = links.iter().filter(|l| !src.join(l).is_file()).collect();
    assert!(
        missing.is_empty(),
        "SUMMARY.md lists pages that do not exist: {missing:?}"
    );
}

#[test]
fn every_page_of_the_book_is_listed_in_the_summary() {
    let src = book_src();
    let summary = fs::read_to_string(src.join("SUMMARY.md")).expect("docs/src/SUMMARY.md exists");
    let listed: BTreeSet<PathBuf> = summary_links(&summary).iter().map(PathBuf::from).collect();
    let unlisted: Vec<PathBuf> = markdown_files(&src)
        .into_iter()
        .map(|p| p.strip_prefix(&src).expect("under docs/src").to_owned())
        .filter(|p| p != Path::new("SUMMARY.md") && !listed.contains(p))
        .collect();
    assert!(
        unlisted.is_empty(),
        "pages missing from SUMMARY.md: {unlisted:?}"
    );
}
