//! The answer markers, and the starter copy made from them.
//!
//! An instructor hands out a copy of the workspace in which the answers of
//! some exercises are taken out and every test stays (rustlings' model: the
//! exercise and its solution share identical tests, STYLE.md P14). One
//! convention says, in the exercise files and in the book, what is answer:
//!
//! ```text
//! pub fn reflect(incident: Vec3, normal: Vec3) -> Vec3 {     scaffold: the signature,
//!     // ANSWER: ex07                                       the doc with the question,
//!     lighting::reflect(-incident, normal)                   the tests
//!     // ANSWER_END: ex07
//! }
//! ```
//!
//! - In a `.rs` file a marker is a line of its own, `// ANSWER: exNN` and
//!   `// ANSWER_END: exNN` (NN the exercise, two digits). What lies between
//!   a pair is a *region*, and a region is one of three kinds, by its lines:
//!   a **function body** (code: the starter puts `todo!("exercise N")` in its
//!   place), lines of the **module doc** (`//!`) or lines of an **item's doc**
//!   (`///`), which the starter empties (for the module doc that leaves the
//!   question and an empty answer section). A plain `//` line between doc
//!   lines is no part of the doc, so the markers never show in `cargo doc`.
//! - In the book (`docs/src/*.md`) a marker is `<!-- ANSWER: exNN -->` and
//!   `<!-- ANSWER_END: exNN -->` on lines of their own (HTML comments, which
//!   mdBook does not show); the starter puts one sentence in place of what
//!   lies between, saying where the answer is to be written.
//! - The markers stay in the starter, around the `todo!()`, so a student sees
//!   where the answer goes and a starter can be made again from a starter.
//! - Everything outside the regions is scaffold and is copied as it is: the
//!   question, the types, the helpers a test needs, every test (doc tests
//!   too: a doc test is a test, it fails with `todo!()` until answered).
//!   Regions never lie in a `#[cfg(test)]` module.
//!
//! [`regions`] reads the markers and refuses what does not pair up, naming
//! the file and line; [`blank`] writes a file's starter text;
//! `exercises/tests/markers.rs` checks every exercise file and page of the
//! book; the binaries `starter` and `check` are the instructor's and the
//! student's commands.

use std::collections::BTreeSet;
use std::fmt;

/// The exercises, 1 to 20.
pub const EXERCISES: std::ops::RangeInclusive<u8> = 1..=20;

/// The exercises whose file is still a placeholder: no question, no answer, no tests.
///
/// They have nothing to blank and nothing to grade: the starter leaves their
/// file as it is, and `check` reports them as *not written*, not as an
/// answer still to write. `exercises/tests/markers.rs` checks that each one
/// listed really is a placeholder (no markers, no tests), so an exercise
/// that gets its answer must leave this list, and then has to meet every
/// rule the others meet.
pub const NOT_WRITTEN: &[u8] = &[];

/// Where an exercise's answer starts (after `// ` in Rust, inside `<!-- -->` in Markdown).
pub const START: &str = "ANSWER:";

/// Where it ends.
pub const END: &str = "ANSWER_END:";

/// The two kinds of file that carry markers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Syntax {
    /// A Rust source file: `// ANSWER: exNN`.
    Rust,
    /// A page of the book: `<!-- ANSWER: exNN -->`.
    Markdown,
}

/// What a region holds, read from its lines.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RegionKind {
    /// A function body (or an empty region of a Rust file): the starter writes `todo!()`.
    Code,
    /// Lines of the module doc (`//!`): the starter empties them.
    ModuleDoc,
    /// Lines of an item's doc (`///`): the starter empties them.
    ItemDoc,
    /// Lines of a page of the book: the starter writes one sentence instead.
    Markdown,
}

/// One marked answer: its exercise, its kind and where its markers are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Region {
    /// The exercise, 1 to 20.
    pub exercise: u8,
    /// What it holds.
    pub kind: RegionKind,
    /// The line of `ANSWER:` (0-based).
    pub start: usize,
    /// The line of `ANSWER_END:` (0-based).
    pub end: usize,
}

/// A marker that does not fit the convention, with the file and line (from 1) it is on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MarkerError {
    /// The file, as the caller named it.
    pub file: String,
    /// The line, from 1.
    pub line: usize,
    /// What is wrong.
    pub problem: String,
}

impl fmt::Display for MarkerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {}", self.file, self.line, self.problem)
    }
}

impl std::error::Error for MarkerError {}

/// A marker line read: start or end, and the exercise it names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Marker {
    Start(u8),
    End(u8),
}

/// The marker on `line`, `Ok(None)` if the line is not one, `Err` if it looks like one but is malformed.
fn marker(line: &str, syntax: Syntax) -> Result<Option<Marker>, String> {
    let trimmed = line.trim();
    let body = match syntax {
        Syntax::Rust => match trimmed.strip_prefix("//") {
            // `//!` and `///` lines are doc text, which may talk about markers.
            Some(rest) if !rest.starts_with('!') && !rest.starts_with('/') => rest.trim(),
            _ => return Ok(None),
        },
        Syntax::Markdown => match trimmed.strip_prefix("<!--") {
            Some(rest) => match rest.strip_suffix("-->") {
                Some(inner) => inner.trim(),
                None if rest.contains(START) || rest.contains(END) => {
                    return Err("a marker comment must end with `-->` on its own line".into());
                }
                None => return Ok(None),
            },
            None => return Ok(None),
        },
    };
    let (is_end, name) = if let Some(name) = body.strip_prefix(END) {
        (true, name)
    } else if let Some(name) = body.strip_prefix(START) {
        (false, name)
    } else if body.starts_with("ANSWER") {
        return Err(format!(
            "`{body}` is neither `{START} exNN` nor `{END} exNN`"
        ));
    } else {
        return Ok(None);
    };
    let name = name.trim();
    let number = name
        .strip_prefix("ex")
        .filter(|n| n.len() == 2 && n.bytes().all(|b| b.is_ascii_digit()))
        .and_then(|n| n.parse::<u8>().ok())
        .filter(|n| EXERCISES.contains(n))
        .ok_or_else(|| format!("`{name}` is not an exercise: write ex01 ... ex20"))?;
    Ok(Some(if is_end {
        Marker::End(number)
    } else {
        Marker::Start(number)
    }))
}

/// The kind of a Rust line: `//!`, `///`, code, or none (blank).
fn line_kind(line: &str) -> Option<RegionKind> {
    let t = line.trim_start();
    if t.starts_with("//!") {
        Some(RegionKind::ModuleDoc)
    } else if t.starts_with("///") {
        Some(RegionKind::ItemDoc)
    } else if t.is_empty() {
        None
    } else {
        Some(RegionKind::Code)
    }
}

/// The kind of a region of a Rust file, from its lines and the line `before` its start marker.
///
/// A doc region must follow a line of the same doc (the question's), so that
/// an emptied one, in a starter, is still known to be a doc region: an empty
/// region takes the kind of the line before it.
fn rust_kind(before: Option<&str>, lines: &[&str]) -> Result<RegionKind, String> {
    let before = before.and_then(line_kind).unwrap_or(RegionKind::Code);
    let mut kinds = lines.iter().filter_map(|l| line_kind(l));
    let Some(kind) = kinds.next() else {
        return Ok(before);
    };
    if kinds.any(|k| k != kind) {
        return Err("a region holds either code, or `//!` lines, or `///` lines, not a mix".into());
    }
    if kind != RegionKind::Code && before != kind {
        return Err(
            "a doc region follows a line of the same doc (the question's), so that it is still one when emptied"
                .into(),
        );
    }
    Ok(kind)
}

/// The marked regions of `text`, in order; `file` names it in errors.
///
/// The markers must pair up (every `ANSWER: exNN` closed by `ANSWER_END: exNN`
/// of the same exercise, no region inside another), a Rust region must be of
/// one kind, and none may lie in the `#[cfg(test)]` part of a Rust file: the
/// tests are the rubric and stay.
///
/// ```
/// use exercises::starter::{RegionKind, Syntax, regions};
/// let text = "fn f() -> u32 {\n    // ANSWER: ex07\n    7\n    // ANSWER_END: ex07\n}\n";
/// let found = regions(text, Syntax::Rust, "f.rs").unwrap();
/// assert_eq!((found[0].exercise, found[0].kind, found[0].start, found[0].end), (7, RegionKind::Code, 1, 3));
/// assert!(regions("// ANSWER: ex07\n", Syntax::Rust, "f.rs").is_err()); // never closed
/// ```
pub fn regions(text: &str, syntax: Syntax, file: &str) -> Result<Vec<Region>, MarkerError> {
    let lines: Vec<&str> = text.lines().collect();
    let error = |line: usize, problem: String| MarkerError {
        file: file.to_owned(),
        line: line + 1,
        problem,
    };
    let mut found = Vec::new();
    let mut open: Option<(u8, usize)> = None;
    let mut in_tests = false;
    for (index, line) in lines.iter().enumerate() {
        if syntax == Syntax::Rust && line.trim() == "#[cfg(test)]" {
            in_tests = true;
        }
        let Some(m) = marker(line, syntax).map_err(|p| error(index, p))? else {
            continue;
        };
        if in_tests {
            return Err(error(
                index,
                "a marker in the tests: the tests are the answer key and stay in the starter"
                    .into(),
            ));
        }
        match (m, open) {
            (Marker::Start(n), None) => open = Some((n, index)),
            (Marker::Start(n), Some((m, at))) => {
                return Err(error(
                    index,
                    format!(
                        "`{START} ex{n:02}` inside the region of ex{m:02} opened on line {}",
                        at + 1
                    ),
                ));
            }
            (Marker::End(n), None) => {
                return Err(error(
                    index,
                    format!("`{END} ex{n:02}` without its `{START} ex{n:02}`"),
                ));
            }
            (Marker::End(n), Some((m, at))) if n != m => {
                return Err(error(
                    index,
                    format!(
                        "`{END} ex{n:02}` closes the region of ex{m:02} opened on line {}",
                        at + 1
                    ),
                ));
            }
            (Marker::End(n), Some((_, at))) => {
                let kind = match syntax {
                    Syntax::Markdown => RegionKind::Markdown,
                    Syntax::Rust => {
                        let before = at.checked_sub(1).map(|b| lines[b]);
                        rust_kind(before, &lines[at + 1..index]).map_err(|p| error(at, p))?
                    }
                };
                found.push(Region {
                    exercise: n,
                    kind,
                    start: at,
                    end: index,
                });
                open = None;
            }
        }
    }
    if let Some((n, at)) = open {
        return Err(error(
            at,
            format!("`{START} ex{n:02}` is never closed by `{END} ex{n:02}`"),
        ));
    }
    Ok(found)
}

/// The sentence the starter puts in a page of the book where exercise `n`'s answer was.
pub fn book_placeholder(n: u8) -> String {
    format!(
        "*Exercise {n}'s answer is left out of this starter copy: it is yours to write, in \
         `exercises/src/ex{n:02}.rs`, and `cargo test -p exercises ex{n:02}` grades it.*"
    )
}

/// The starter text of `text`: the regions of the exercises in `chosen` blanked, everything else as it is.
///
/// A code region becomes `todo!("exercise N")` at the indentation of its
/// start marker, a doc region becomes empty, a region of the book becomes
/// [`book_placeholder`]; the markers stay. The result ends with a newline
/// exactly when `text` does.
///
/// ```
/// use exercises::starter::{Syntax, blank};
/// let text = "fn f() -> u32 {\n    // ANSWER: ex07\n    7\n    // ANSWER_END: ex07\n}\n";
/// let starter = blank(text, Syntax::Rust, "f.rs", &[7].into()).unwrap();
/// assert_eq!(starter, "fn f() -> u32 {\n    // ANSWER: ex07\n    todo!(\"exercise 7\")\n    // ANSWER_END: ex07\n}\n");
/// assert_eq!(blank(text, Syntax::Rust, "f.rs", &[8].into()).unwrap(), text); // not chosen: as it is
/// ```
pub fn blank(
    text: &str,
    syntax: Syntax,
    file: &str,
    chosen: &BTreeSet<u8>,
) -> Result<String, MarkerError> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out: Vec<String> = Vec::with_capacity(lines.len());
    let mut next = 0;
    for region in regions(text, syntax, file)? {
        if !chosen.contains(&region.exercise) {
            continue;
        }
        out.extend(lines[next..=region.start].iter().map(|l| l.to_string()));
        let indent: String = lines[region.start]
            .chars()
            .take_while(|c| c.is_whitespace())
            .collect();
        match region.kind {
            RegionKind::Code => {
                out.push(format!("{indent}todo!(\"exercise {}\")", region.exercise))
            }
            RegionKind::ModuleDoc | RegionKind::ItemDoc => {}
            RegionKind::Markdown => {
                out.push(String::new());
                out.push(book_placeholder(region.exercise));
                out.push(String::new());
            }
        }
        next = region.end;
    }
    out.extend(lines[next..].iter().map(|l| l.to_string()));
    let mut joined = out.join("\n");
    if text.ends_with('\n') {
        joined.push('\n');
    }
    Ok(joined)
}

/// The text of a line without its indentation and its comment mark (`//!`, `///`, `//`), trimmed.
///
/// Lines of an answer are compared in this form with the rest of the
/// workspace, so that a sentence of an answer is found again in a page of
/// the book or a code comment whatever its prefix.
pub fn normalized(line: &str) -> &str {
    let t = line.trim();
    let t = t
        .strip_prefix("//!")
        .or_else(|| t.strip_prefix("///"))
        .or_else(|| t.strip_prefix("//"))
        .unwrap_or(t);
    t.trim()
}

/// The lines of `text` outside its regions and, for a Rust file, before its `#[cfg(test)]` part.
///
/// These are what a starter copy shows of the file (the tests apart), so an
/// answer's line found among them would survive blanking.
pub fn scaffold_lines<'a>(text: &'a str, found: &[Region], syntax: Syntax) -> Vec<&'a str> {
    let mut inside = vec![false; text.lines().count()];
    for r in found {
        inside[r.start..=r.end].iter_mut().for_each(|x| *x = true);
    }
    text.lines()
        .zip(inside)
        .take_while(|(line, _)| syntax == Syntax::Markdown || line.trim() != "#[cfg(test)]")
        .filter(|(_, inside)| !inside)
        .map(|(line, _)| line)
        .collect()
}

/// Parses an `--exercises` list such as `7,8,9,10` (numbers 1 to 20, ranges `7-10` too).
///
/// ```
/// use exercises::starter::parse_exercises;
/// assert_eq!(parse_exercises("7,8,9-10").unwrap(), [7, 8, 9, 10].into());
/// assert!(parse_exercises("7,21").unwrap_err().contains("21"));
/// ```
pub fn parse_exercises(list: &str) -> Result<BTreeSet<u8>, String> {
    let mut chosen = BTreeSet::new();
    for item in list.split(',').map(str::trim) {
        let number = |s: &str| {
            s.trim()
                .parse::<u8>()
                .ok()
                .filter(|n| EXERCISES.contains(n))
                .ok_or_else(|| format!("`{s}` is not an exercise: the exercises are 1 to 20"))
        };
        match item.split_once('-') {
            Some((a, b)) => {
                let (a, b) = (number(a)?, number(b)?);
                if a > b {
                    return Err(format!("`{item}` is an empty range"));
                }
                chosen.extend(a..=b);
            }
            None => {
                chosen.insert(number(item)?);
            }
        }
    }
    Ok(chosen)
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILE: &str = "\
//! # A question
//!
//! **The answer.**
// ANSWER: ex03
//! The worked answer.
// ANSWER_END: ex03
//!
//! ## Activity

/// What it returns.
// ANSWER: ex03
/// How it does it.
// ANSWER_END: ex03
pub fn f(x: u32) -> u32 {
    // ANSWER: ex03
    let y = x + 1;
    y * 2
    // ANSWER_END: ex03
}

#[cfg(test)]
mod tests {
    #[test]
    fn f_doubles() {}
}
";

    #[test]
    fn the_three_kinds_of_rust_region_are_told_apart_by_their_lines() {
        let found = regions(FILE, Syntax::Rust, "x.rs").unwrap();
        let kinds: Vec<_> = found.iter().map(|r| (r.kind, r.start, r.end)).collect();
        assert_eq!(
            kinds,
            [
                (RegionKind::ModuleDoc, 3, 5),
                (RegionKind::ItemDoc, 10, 12),
                (RegionKind::Code, 14, 17)
            ]
        );
    }

    #[test]
    fn blanking_empties_the_docs_puts_todo_in_the_body_and_keeps_the_markers_and_the_tests() {
        let starter = blank(FILE, Syntax::Rust, "x.rs", &[3].into()).unwrap();
        assert!(!starter.contains("worked answer") && !starter.contains("How it does"));
        assert!(!starter.contains("x + 1"));
        assert!(starter.contains(
            "    // ANSWER: ex03\n    todo!(\"exercise 3\")\n    // ANSWER_END: ex03\n}"
        ));
        assert!(
            starter.contains("//! **The answer.**\n// ANSWER: ex03\n// ANSWER_END: ex03\n//!\n")
        );
        assert!(starter.ends_with("fn f_doubles() {}\n}\n"));
        // A starter made from a starter is the same starter.
        assert_eq!(
            blank(&starter, Syntax::Rust, "x.rs", &[3].into()).unwrap(),
            starter
        );
    }

    #[test]
    fn the_book_gets_a_sentence_in_place_of_the_answer() {
        let page = "# Page\n\n<!-- ANSWER: ex12 -->\nThe answer's numbers.\n<!-- ANSWER_END: ex12 -->\n\nMore.";
        let starter = blank(page, Syntax::Markdown, "p.md", &[12].into()).unwrap();
        assert_eq!(
            starter,
            format!(
                "# Page\n\n<!-- ANSWER: ex12 -->\n\n{}\n\n<!-- ANSWER_END: ex12 -->\n\nMore.",
                book_placeholder(12)
            )
        );
    }

    #[test]
    fn markers_that_do_not_pair_up_are_refused_with_their_line() {
        let cases = [
            ("// ANSWER: ex01\n// ANSWER: ex01\n", 2, "inside the region"),
            ("// ANSWER_END: ex01\n", 1, "without its"),
            (
                "// ANSWER: ex01\n// ANSWER_END: ex02\n",
                2,
                "closes the region of ex01",
            ),
            ("\n// ANSWER: ex01\n", 2, "never closed"),
            ("// ANSWER: 7\n", 1, "not an exercise"),
            ("// ANSWER: ex21\n", 1, "not an exercise"),
            ("// ANSWERS ex01\n", 1, "neither"),
            (
                "//! q\n// ANSWER: ex01\n//! doc\nlet x = 1;\n// ANSWER_END: ex01\n",
                2,
                "not a mix",
            ),
            (
                "fn f() {}\n// ANSWER: ex01\n/// doc\n// ANSWER_END: ex01\n",
                2,
                "follows a line",
            ),
            (
                "#[cfg(test)]\n// ANSWER: ex01\n// ANSWER_END: ex01\n",
                2,
                "in the tests",
            ),
        ];
        for (text, line, problem) in cases {
            let e = regions(text, Syntax::Rust, "x.rs").unwrap_err();
            assert_eq!(e.line, line, "{text:?}: {e}");
            assert!(e.problem.contains(problem), "{text:?}: {e}");
        }
        let e = regions("<!-- ANSWER: ex01\n", Syntax::Markdown, "p.md").unwrap_err();
        assert!(e.problem.contains("-->"), "{e}");
    }

    #[test]
    fn doc_text_that_talks_about_markers_is_not_a_marker() {
        let text =
            "//! Write between `// ANSWER: ex07` and `// ANSWER_END: ex07`.\n/// ANSWER: ex07\n";
        assert_eq!(regions(text, Syntax::Rust, "x.rs").unwrap(), []);
        let page = "Mark it with `<!-- ANSWER: ex07 -->`.\n";
        assert_eq!(regions(page, Syntax::Markdown, "p.md").unwrap(), []);
    }

    #[test]
    fn the_exercise_lists_accept_numbers_and_ranges_and_name_what_is_wrong() {
        assert_eq!(parse_exercises("20").unwrap(), [20].into());
        assert_eq!(parse_exercises(" 1-3, 2 ").unwrap(), [1, 2, 3].into());
        for bad in ["0", "21", "x", "", "9-7", "1,,2"] {
            assert!(parse_exercises(bad).is_err(), "{bad:?}");
        }
    }
}
