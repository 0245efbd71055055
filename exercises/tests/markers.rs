//! The answer markers of the exercises and of the book (`exercises::starter`) keep the starter honest.
//!
//! Every exercise has a marked answer in code and tests that call it, the
//! markers pair up in every exercise file and page of the book, no line of
//! an answer is written a second time where the starter keeps it (the
//! scaffold of the exercise files, the book, the README, the examples), and
//! `cargo test -p exercises exNN` selects exactly exercise NN's tests.

use exercises::starter::{self, Region, RegionKind, Syntax};
use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

/// The workspace: the folder above this crate.
fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Exercise `n`'s file and its text.
fn exercise(n: u8) -> (String, String) {
    let name = format!("exercises/src/ex{n:02}.rs");
    let text =
        fs::read_to_string(workspace().join(&name)).unwrap_or_else(|e| panic!("{name}: {e}"));
    (name, text)
}

/// Every file under `dir` whose name ends with `suffix`, recursively, as (workspace-relative name, text).
fn files(dir: &str, suffix: &str) -> Vec<(String, String)> {
    let mut found = Vec::new();
    let mut folders = vec![workspace().join(dir)];
    while let Some(folder) = folders.pop() {
        let Ok(entries) = fs::read_dir(&folder) else {
            continue;
        };
        for entry in entries {
            let path = entry.unwrap().path();
            if path.is_dir() {
                folders.push(path);
            } else if path.to_string_lossy().ends_with(suffix) {
                let name = path
                    .strip_prefix(workspace())
                    .unwrap()
                    .to_string_lossy()
                    .replace('\\', "/");
                found.push((name, fs::read_to_string(&path).unwrap()));
            }
        }
    }
    found.sort();
    found
}

/// The pages of the book.
fn pages() -> Vec<(String, String)> {
    files("docs/src", ".md")
}

/// The name of the function whose body a code region is: the nearest `fn NAME` above it.
fn function_of(text: &str, region: &Region) -> Option<String> {
    text.lines()
        .take(region.start)
        .collect::<Vec<_>>()
        .iter()
        .rev()
        .find_map(|l| {
            let after = l.split("fn ").nth(1)?;
            let name: String = after
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            (!name.is_empty() && !l.trim_start().starts_with("//")).then_some(name)
        })
}

#[test]
fn every_exercise_has_an_answer_in_code_that_its_tests_call() {
    let mut problems = Vec::new();
    for n in starter::EXERCISES.filter(|n| !starter::NOT_WRITTEN.contains(n)) {
        let (name, text) = exercise(n);
        let found = match starter::regions(&text, Syntax::Rust, &name) {
            Ok(found) => found,
            Err(e) => {
                problems.push(e.to_string());
                continue;
            }
        };
        if let Some(r) = found.iter().find(|r| r.exercise != n) {
            problems.push(format!(
                "{name}:{}: a region of ex{:02} in exercise {n}'s file",
                r.start + 1,
                r.exercise
            ));
        }
        let answers: Vec<String> = found
            .iter()
            .filter(|r| r.kind == RegionKind::Code)
            .filter_map(|r| function_of(&text, r))
            .collect();
        if answers.is_empty() {
            problems.push(format!("{name}: no function body is marked as the answer"));
        }
        if !found.iter().any(|r| r.kind == RegionKind::ModuleDoc) {
            problems.push(format!(
                "{name}: the module doc marks no answer (the question stays, the answer goes)"
            ));
        }
        let Some(tests_at) = text.find("#[cfg(test)]") else {
            problems.push(format!("{name}: no tests"));
            continue;
        };
        let tests = &text[tests_at..];
        if tests.matches("#[test]").count() == 0 {
            problems.push(format!("{name}: no #[test] in its tests"));
        }
        if !answers.iter().any(|f| tests.contains(&format!("{f}("))) {
            problems.push(format!(
                "{name}: the tests call none of the marked answers {answers:?}"
            ));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn an_exercise_listed_as_not_written_is_a_placeholder_with_no_answer_and_no_tests() {
    // `starter::NOT_WRITTEN` spares an exercise the rules above; it must not spare a written one.
    for &n in starter::NOT_WRITTEN {
        let (name, text) = exercise(n);
        let found = starter::regions(&text, Syntax::Rust, &name).unwrap();
        assert!(
            found.is_empty() && !text.contains("#[test]") && !text.contains("#[cfg(test)]"),
            "{name} has answer markers or tests: take {n} out of `starter::NOT_WRITTEN`"
        );
        assert!(
            text.contains("Not done yet"),
            "{name}: a placeholder says that it is not done yet"
        );
    }
}

#[test]
fn the_markers_of_the_book_pair_up_and_every_exercise_of_the_answer_index_is_marked() {
    let mut problems = Vec::new();
    let mut marked: BTreeMap<(String, u8), usize> = BTreeMap::new();
    for (name, text) in pages() {
        match starter::regions(&text, Syntax::Markdown, &name) {
            Ok(found) => found
                .iter()
                .for_each(|r| *marked.entry((name.clone(), r.exercise)).or_default() += 1),
            Err(e) => problems.push(e.to_string()),
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    // Each exercise's section of the answer index holds its answer, marked.
    let index = fs::read_to_string(workspace().join("docs/src/exercises.md")).unwrap();
    for n in starter::EXERCISES {
        if index.contains(&format!("\n## Exercise {n}:")) {
            assert!(
                marked.contains_key(&("docs/src/exercises.md".to_owned(), n)),
                "docs/src/exercises.md: the section of exercise {n} marks no answer"
            );
        }
    }
}

#[test]
fn no_line_of_an_answer_is_written_again_where_the_starter_keeps_it() {
    /// Shorter lines (`}`, `Ok(x)`, `| ambient | 0 | 0 | 0 |`) are common words, not an answer's.
    const LONG: usize = 30;
    // An answer's line, where it is, and whether it is code (a function body).
    let mut answers: BTreeMap<String, (String, bool)> = BTreeMap::new();
    let mut kept: Vec<(String, String, bool)> = Vec::new();
    let mut rust: Vec<(String, String)> = (1..=20).map(exercise).collect();
    rust.extend(files("exercises/src/bin", ".rs"));
    let gallery = "exercises/src/gallery.rs";
    rust.push((
        gallery.into(),
        fs::read_to_string(workspace().join(gallery)).unwrap(),
    ));
    for krate in [
        "lighting",
        "shading",
        "raytrace",
        "texture",
        "radiosity",
        "realtime",
        "npr",
        "exercises",
    ] {
        rust.extend(files(&format!("{krate}/examples"), ".rs"));
    }
    let mut markdown = pages();
    markdown.push((
        "README.md".into(),
        fs::read_to_string(workspace().join("README.md")).unwrap(),
    ));
    for (syntax, list) in [(Syntax::Rust, rust), (Syntax::Markdown, markdown)] {
        for (name, text) in list {
            let found = starter::regions(&text, syntax, &name).unwrap_or_default();
            let lines: Vec<&str> = text.lines().collect();
            for r in &found {
                for line in &lines[r.start + 1..r.end] {
                    let l = starter::normalized(line);
                    if l.chars().count() >= LONG && l.chars().any(char::is_alphabetic) {
                        let at = format!("{name}:{}", r.start + 1);
                        answers
                            .entry(l.to_owned())
                            .or_insert((at, r.kind == RegionKind::Code));
                    }
                }
            }
            for line in starter::scaffold_lines(&text, &found, syntax) {
                // A line of code kept in an exercise (`.expect("out/ of the workspace")`) may
                // be the same as one of an answer's; prose and the book may not.
                let is_code = syntax == Syntax::Rust && !line.trim_start().starts_with("//");
                kept.push((name.clone(), starter::normalized(line).to_owned(), is_code));
            }
        }
    }
    let leaks: Vec<String> = kept
        .iter()
        .filter_map(|(name, line, is_code)| {
            let (at, answer_is_code) = answers.get(line)?;
            (!(*is_code && *answer_is_code))
                .then(|| format!("{name}: `{line}` (the answer at {at})"))
        })
        .collect();
    assert!(
        leaks.is_empty(),
        "lines of answers that a starter would keep:\n{}",
        leaks.join("\n")
    );
}

#[test]
fn a_filter_on_an_exercise_number_selects_only_that_exercises_tests() {
    // `cargo test -p exercises ex09` runs the tests whose names contain "ex09": the module
    // `ex09`'s (`ex09::tests::...`, doc tests `exercises/src/ex09.rs - ex09::...`). No test
    // elsewhere in the crate may have "ex" and two digits in its name.
    let mut sources = files("exercises/src", ".rs");
    sources.extend(files("exercises/tests", ".rs"));
    sources.extend(files("exercises/examples", ".rs"));
    let mut problems = Vec::new();
    for (name, text) in sources {
        let own = name
            .strip_prefix("exercises/src/")
            .and_then(|n| n.strip_suffix(".rs"))
            .filter(|n| n.len() == 4 && n.starts_with("ex"));
        let mut next_is_test = false;
        for (k, line) in text.lines().enumerate() {
            let t = line.trim();
            if t.starts_with("#[test]") {
                next_is_test = true;
                continue;
            }
            let test_name = t
                .strip_prefix("fn ")
                .or_else(|| t.strip_prefix("pub fn "))
                .filter(|_| next_is_test)
                .map(|rest| rest.split('(').next().unwrap_or(""));
            if !t.starts_with("#[") && !t.starts_with("///") && !t.is_empty() {
                next_is_test = false;
            }
            let Some(test_name) = test_name else { continue };
            let numbered = test_name.as_bytes().windows(4).any(|w| {
                w[0] == b'e' && w[1] == b'x' && w[2].is_ascii_digit() && w[3].is_ascii_digit()
            });
            if numbered && own.is_none() {
                problems.push(format!(
                    "{name}:{}: test `{test_name}` would be selected by an exercise filter",
                    k + 1
                ));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    // And every exercise's module is named exNN, so that its tests carry the number.
    let lib = fs::read_to_string(workspace().join("exercises/src/lib.rs")).unwrap();
    for n in starter::EXERCISES {
        assert!(
            lib.contains(&format!("pub mod ex{n:02};")),
            "lib.rs: no `pub mod ex{n:02};`"
        );
    }
}
