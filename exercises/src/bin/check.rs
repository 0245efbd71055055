//! Prints which exercises pass: a table of exercises 1-20, each passed, failing or not started.
//!
//! ```text
//! cargo run -p exercises --bin check                  # all twenty
//! cargo run -p exercises --bin check -- --exercises 7-10
//! ```
//!
//! It runs the answer key, the unit tests of `cargo test -p exercises --lib`
//! (the examples in the docs are tests too, `cargo test -p exercises ex07`
//! runs them, but the table grades by the answer key), in the workspace
//! found from the current folder, and sorts every test by the module it is
//! in (`ex07::tests::...`). An exercise is
//!
//! - **passed** when all its tests pass;
//! - **not started** when the tests that fail all panic with `todo!()`'s
//!   message, "not yet implemented": an answer is still to be written (a
//!   starter copy's exercise as it is handed out; a few tests of some
//!   exercises check the section crates they use, and pass already, and as
//!   a student fills in one function of several its tests start to pass:
//!   the counts say how far it is);
//! - **failing** when a test fails for another reason: an answer is wrong;
//! - **not written** when the workspace has no such exercise yet, only a
//!   placeholder file without question or tests ([`starter::NOT_WRITTEN`]):
//!   there is nothing to answer and nothing to grade.
//!
//! The same table comes out in a starter copy and in the solutions. The exit
//! code is 0 when every exercise shown passed (the ones not written aside),
//! 1 when one did not (or the tests do not build: cargo's message is
//! printed), 2 for a usage error.

use clap::Parser;
use exercises::starter;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::process::{Command, ExitCode};

/// Runs the exercises' answer key and prints one line per exercise: passed, failing or not started.
#[derive(Parser)]
#[command(name = "check")]
struct Args {
    /// The exercises to show, e.g. `7,8,9,10` or `7-10` [default: all, 1-20].
    #[arg(long, value_name = "LIST", value_parser = starter::parse_exercises)]
    exercises: Option<BTreeSet<u8>>,
}

/// How one test ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Outcome {
    Passed,
    /// It panicked with "not yet implemented": an answer still `todo!()`.
    NotYetImplemented,
    Failed,
}

/// The panic message of `todo!()`.
const TODO: &str = "not yet implemented";

fn main() -> ExitCode {
    let args = Args::parse();
    let chosen: BTreeSet<u8> = args
        .exercises
        .unwrap_or_else(|| starter::EXERCISES.collect());
    let root = match lighting::output::workspace_root() {
        Ok(root) => root,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    let filters: Vec<String> = chosen.iter().map(|n| format!("ex{n:02}")).collect();
    let mut outcomes: BTreeMap<u8, Vec<Outcome>> = BTreeMap::new();
    match run_tests(&root, &filters) {
        Ok(found) => {
            for (n, outcome) in found {
                outcomes.entry(n).or_default().push(outcome);
            }
        }
        Err(message) => {
            eprintln!("{message}");
            return ExitCode::from(1);
        }
    }
    println!(
        "{:<9} {:<12} {:>6} {:>7} {:>7} {:>20}",
        "exercise", "status", "tests", "passed", "failed", "not yet implemented"
    );
    let mut all_passed = true;
    for n in &chosen {
        let tests = outcomes.get(n).map(Vec::as_slice).unwrap_or(&[]);
        let count = |o: Outcome| tests.iter().filter(|t| **t == o).count();
        let (passed, failed, todo) = (
            count(Outcome::Passed),
            count(Outcome::Failed),
            count(Outcome::NotYetImplemented),
        );
        let not_written = starter::NOT_WRITTEN.contains(n);
        let status = if not_written && tests.is_empty() {
            "not written"
        } else if tests.is_empty() {
            "no tests"
        } else if passed == tests.len() {
            "passed"
        } else if failed == 0 {
            "not started"
        } else {
            "failing"
        };
        all_passed &= status == "passed" || status == "not written";
        println!(
            "{n:<9} {status:<12} {:>6} {passed:>7} {failed:>7} {todo:>20}",
            tests.len()
        );
    }
    let placeholders: Vec<String> = chosen
        .iter()
        .filter(|n| starter::NOT_WRITTEN.contains(n))
        .map(u8::to_string)
        .collect();
    if !placeholders.is_empty() {
        println!(
            "not written: exercise {} has no question and no tests in this workspace yet",
            placeholders.join(", ")
        );
    }
    if all_passed {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// Runs `cargo test -p exercises --lib` filtered to `filters`, and returns each exercise test's outcome.
fn run_tests(root: &Path, filters: &[String]) -> Result<Vec<(u8, Outcome)>, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    eprintln!("running cargo test -p exercises --lib ...");
    let output = Command::new(&cargo)
        .current_dir(root)
        .args(["test", "-p", "exercises", "--lib", "--"])
        .args(filters)
        .output()
        .map_err(|e| format!("error: could not run {cargo}: {e}"))?;
    let stdout = String::from_utf8_lossy(&output.stdout);
    let results = parse_results(&stdout);
    if results.is_empty() && !output.status.success() {
        let stderr = String::from_utf8_lossy(&output.stderr);
        let tail: Vec<&str> = stderr.lines().rev().take(40).collect();
        let tail: Vec<&str> = tail.into_iter().rev().collect();
        return Err(format!(
            "error: `cargo test -p exercises --lib` did not run (does it build?):\n{}",
            tail.join("\n")
        ));
    }
    Ok(results)
}

/// The exercise a test belongs to, from its name: `ex07::tests::x` is 7.
fn exercise_of(name: &str) -> Option<u8> {
    let module = name.split("::").next()?;
    let n: u8 = module.strip_prefix("ex")?.parse().ok()?;
    starter::EXERCISES.contains(&n).then_some(n)
}

/// Every `test NAME ... ok|FAILED` line of libtest's output, with the outcome read from its failure's output.
fn parse_results(stdout: &str) -> Vec<(u8, Outcome)> {
    // The failures' captured output: `---- NAME stdout ----` up to the next such line or `failures:`.
    let mut failure_text: BTreeMap<String, String> = BTreeMap::new();
    let mut current: Option<String> = None;
    for line in stdout.lines() {
        if let Some(name) = line
            .strip_prefix("---- ")
            .and_then(|l| l.strip_suffix(" stdout ----"))
        {
            current = Some(name.to_owned());
            failure_text.entry(name.to_owned()).or_default();
        } else if line == "failures:" || line.starts_with("test result:") {
            current = None;
        } else if let Some(name) = &current {
            let text = failure_text.get_mut(name).expect("inserted above");
            text.push_str(line);
            text.push('\n');
        }
    }
    let mut results = Vec::new();
    for line in stdout.lines() {
        let Some(rest) = line.strip_prefix("test ") else {
            continue;
        };
        let (name, outcome) = if let Some(name) = rest.strip_suffix(" ... ok") {
            (name, Outcome::Passed)
        } else if let Some(name) = rest.strip_suffix(" ... FAILED") {
            let todo = failure_text.get(name).is_some_and(|t| t.contains(TODO));
            let outcome = if todo {
                Outcome::NotYetImplemented
            } else {
                Outcome::Failed
            };
            (name, outcome)
        } else {
            continue; // ignored, or a line of a test's own output
        };
        if let Some(n) = exercise_of(name) {
            results.push((n, outcome));
        }
    }
    results
}
