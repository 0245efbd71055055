//! Writes a starter copy of the workspace: the answers of the chosen exercises taken out, every test kept.
//!
//! ```text
//! cargo run -p exercises --bin starter -- --output ../starter                 # every exercise
//! cargo run -p exercises --bin starter -- --output ../ex7-10 --exercises 7-10  # 7, 8, 9 and 10 only
//! ```
//!
//! The copy is the workspace found from the current folder, every file of it
//! except what building and running write (`target/`, `out/`, `docs/book/`)
//! and `.git`. In it, for each chosen exercise, the regions between the
//! answer markers ([`exercises::starter`]) of `exercises/src/exNN.rs` and of
//! the book's pages are blanked: a function body becomes `todo!()`, the
//! answer in a doc becomes empty, the answer in the book one sentence. The
//! section crates are copied as they are, so where an answer also lives in a
//! section crate (exercises 9 and 10: `raytrace`'s triangle and sphere
//! tests) the student has a working tracer to call and writes the
//! exercise's own function. The README gets four lines on how to begin.
//! In the copy, `cargo test -p exercises` builds and the chosen exercises'
//! tests fail with `not yet implemented`; `cargo run -p exercises --bin
//! check` shows the table.
//!
//! **Its own version.** The copy's `[workspace.package] version` is the
//! original's with `-starter` added (`0.1.0-starter`), and its `Cargo.lock`
//! says so. Cargo names the compiled crates of a path package after a hash of
//! its name, version and path *relative to the workspace*, not after where
//! the workspace is, so two checkouts with the same names and versions that
//! share one `CARGO_TARGET_DIR` write the same files; whether a crate is
//! rebuilt is decided by modification times, and a crate built from the
//! starter (its files newer) counts as fresh for the original, whose tests
//! then run the starter's `todo!()`s (and the other way round). The version
//! is part of that hash, so with their own version the starter's crates are
//! distinct files and each checkout gets its own code; third-party crates
//! are shared as before. (`.ci/run` builds the original, then the starter,
//! then the original again into one target folder and checks each.)
//!
//! An exercise that is still a placeholder ([`starter::NOT_WRITTEN`]) has
//! no answer to blank: its file is copied as it is and the summary says so.
//!
//! **Bad input writes nothing.** An unknown exercise, a list of placeholders only, an output folder that
//! is not empty, or one that cannot be written gives a message naming it and
//! exit code 2. The copy is written into a temporary folder beside the
//! output and renamed into place at the end, so it is there whole or not at
//! all.

use clap::Parser;
use exercises::starter::{self, Syntax};
use std::collections::BTreeSet;
use std::fs;
use std::io;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Writes a copy of the workspace with the chosen exercises' answers replaced by todo!().
#[derive(Parser)]
#[command(name = "starter")]
struct Args {
    /// The folder to create (it must not exist, or be empty, and lie outside the workspace).
    #[arg(long, value_name = "DIR")]
    output: PathBuf,
    /// The exercises to blank, e.g. `7,8,9,10` or `7-10` [default: all, 1-20].
    #[arg(long, value_name = "LIST", value_parser = starter::parse_exercises)]
    exercises: Option<BTreeSet<u8>>,
}

/// Folders at the top of the workspace that are not copied: what building and running write, and git's.
const SKIPPED: [&str; 4] = [".git", "target", "out", "docs/book"];

/// The suffix of the starter's version.
const VERSION_SUFFIX: &str = "-starter";

/// A failure, with the exit code it gives: 2 for bad input, 1 for a failure while writing.
struct Failure {
    code: u8,
    message: String,
}

fn usage(message: String) -> Failure {
    Failure { code: 2, message }
}

fn failed(message: String) -> Failure {
    Failure { code: 1, message }
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(summary) => {
            println!("{summary}");
            ExitCode::SUCCESS
        }
        Err(f) => {
            eprintln!("error: {}", f.message);
            ExitCode::from(f.code)
        }
    }
}

fn run(args: &Args) -> Result<String, Failure> {
    let asked: BTreeSet<u8> = args
        .exercises
        .clone()
        .unwrap_or_else(|| starter::EXERCISES.collect());
    // A placeholder exercise has no answer to blank: its file is copied as it is.
    let (placeholders, chosen): (BTreeSet<u8>, BTreeSet<u8>) =
        asked.iter().partition(|n| starter::NOT_WRITTEN.contains(n));
    let not_written = if placeholders.is_empty() {
        String::new()
    } else {
        let list: Vec<String> = placeholders.iter().map(u8::to_string).collect();
        format!(
            "; exercise {} is not written in this workspace yet, so it has nothing to blank",
            list.join(", ")
        )
    };
    if chosen.is_empty() {
        return Err(usage(format!("--exercises: nothing to blank{not_written}")));
    }
    let root = lighting::output::workspace_root().map_err(|e| usage(e.to_string()))?;
    let root = root
        .canonicalize()
        .map_err(|e| usage(format!("{}: {e}", root.display())))?;
    let output = check_output(&args.output, &root)?;
    let parent = output
        .parent()
        .expect("an absolute path with a file name has a parent");
    let name = output.file_name().expect("checked").to_string_lossy();
    let temporary = parent.join(format!(".{name}.starter-{}", std::process::id()));
    fs::create_dir(&temporary).map_err(|e| {
        usage(format!(
            "cannot write into {} (for {}): {e}",
            parent.display(),
            args.output.display()
        ))
    })?;
    let written = write_starter(&root, &temporary, &chosen).and_then(|summary| {
        if output.exists() {
            // An empty folder: rename does not replace one everywhere.
            fs::remove_dir(&output).map_err(|e| failed(format!("{}: {e}", output.display())))?;
        }
        fs::rename(&temporary, &output).map_err(|e| {
            failed(format!(
                "renaming {} to {}: {e}",
                temporary.display(),
                output.display()
            ))
        })?;
        Ok(summary)
    });
    if written.is_err() {
        let _ = fs::remove_dir_all(&temporary);
    }
    let summary = written?;
    let list: Vec<String> = chosen.iter().map(u8::to_string).collect();
    Ok(format!(
        "wrote {}: exercises {} blanked ({summary}){not_written}; begin with\n  cd {} && cargo run -p exercises --bin check",
        output.display(),
        list.join(", "),
        output.display()
    ))
}

/// The output folder as an absolute path, if it may be written: missing or empty, outside `root`.
fn check_output(output: &Path, root: &Path) -> Result<PathBuf, Failure> {
    let here = std::env::current_dir().map_err(|e| usage(format!("the current folder: {e}")))?;
    let absolute = here.join(output);
    let Some(name) = absolute.file_name() else {
        return Err(usage(format!(
            "--output {}: name a new folder",
            output.display()
        )));
    };
    let parent = absolute.parent().unwrap_or(Path::new("/"));
    let parent = parent.canonicalize().map_err(|e| {
        usage(format!(
            "--output {}: its parent folder {}: {e}",
            output.display(),
            parent.display()
        ))
    })?;
    let absolute = parent.join(name);
    if absolute.starts_with(root) {
        return Err(usage(format!(
            "--output {}: {} is inside the workspace {}; choose a folder outside it",
            output.display(),
            absolute.display(),
            root.display()
        )));
    }
    match fs::read_dir(&absolute) {
        Ok(mut entries) => {
            if entries.next().is_some() {
                return Err(usage(format!(
                    "--output {}: the folder is not empty; the starter is written into a new or empty folder",
                    output.display()
                )));
            }
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => {}
        Err(e) => return Err(usage(format!("--output {}: {e}", output.display()))),
    }
    Ok(absolute)
}

/// Copies the workspace at `root` into `dir` with the chosen exercises blanked; says what it blanked.
fn write_starter(root: &Path, dir: &Path, chosen: &BTreeSet<u8>) -> Result<String, Failure> {
    let io_error = |path: &Path, e: io::Error| failed(format!("{}: {e}", path.display()));
    let mut files = Vec::new();
    list_files(root, Path::new(""), &mut files).map_err(|e| io_error(root, e))?;
    let (mut code, mut prose) = (0usize, 0usize);
    for relative in &files {
        let from = root.join(relative);
        let to = dir.join(relative);
        if let Some(folder) = to.parent() {
            fs::create_dir_all(folder).map_err(|e| io_error(folder, e))?;
        }
        let name = relative.to_string_lossy().replace('\\', "/");
        let syntax = if exercise_file(&name).is_some_and(|n| chosen.contains(&n)) {
            Some(Syntax::Rust)
        } else if name.starts_with("docs/src/") && name.ends_with(".md") {
            Some(Syntax::Markdown)
        } else {
            None
        };
        let text = match (syntax, name.as_str()) {
            (None, "Cargo.toml" | "Cargo.lock" | "README.md" | "exercises/src/lib.rs") => {
                fs::read_to_string(&from).map_err(|e| io_error(&from, e))?
            }
            (None, _) => {
                fs::copy(&from, &to).map_err(|e| io_error(&from, e))?;
                continue;
            }
            (Some(_), _) => fs::read_to_string(&from).map_err(|e| io_error(&from, e))?,
        };
        let new_text = match (syntax, name.as_str()) {
            (Some(syntax), _) => {
                for r in
                    starter::regions(&text, syntax, &name).map_err(|e| failed(e.to_string()))?
                {
                    if chosen.contains(&r.exercise) {
                        match r.kind {
                            starter::RegionKind::Code => code += 1,
                            _ => prose += 1,
                        }
                    }
                }
                starter::blank(&text, syntax, &name, chosen).map_err(|e| failed(e.to_string()))?
            }
            (None, "Cargo.toml") => {
                own_version(&text).map_err(|m| failed(format!("Cargo.toml: {m}")))?
            }
            (None, "Cargo.lock") => {
                let members = workspace_members(root).map_err(failed)?;
                own_locked_versions(&text, &members)
            }
            (None, "README.md") => {
                // A starter's README: its own four lines replace the ones it was given.
                let original = text
                    .strip_prefix("# Starter copy:")
                    .and_then(|t| t.split_once("\n---\n\n"))
                    .map_or(text.as_str(), |(_, rest)| rest);
                format!("{}{original}", readme_start(chosen))
            }
            (None, _) => allow_unused_in_blanked_modules(&text, chosen)
                .map_err(|m| failed(format!("exercises/src/lib.rs: {m}")))?,
        };
        fs::write(&to, new_text).map_err(|e| io_error(&to, e))?;
    }
    Ok(format!(
        "{} files; {code} answers in code, {prose} in prose",
        files.len()
    ))
}

/// The exercise whose file `name` is (`exercises/src/ex07.rs` is 7).
fn exercise_file(name: &str) -> Option<u8> {
    let number = name.strip_prefix("exercises/src/ex")?.strip_suffix(".rs")?;
    (number.len() == 2).then(|| number.parse().ok()).flatten()
}

/// Every file under `root/relative`, as paths relative to `root`, sorted, without [`SKIPPED`].
fn list_files(root: &Path, relative: &Path, files: &mut Vec<PathBuf>) -> io::Result<()> {
    let mut entries: Vec<_> = fs::read_dir(root.join(relative))?.collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.file_name());
    for entry in entries {
        let path = relative.join(entry.file_name());
        let name = path.to_string_lossy().replace('\\', "/");
        if SKIPPED.contains(&name.as_str()) {
            continue;
        }
        let kind = entry.file_type()?;
        if kind.is_dir() {
            list_files(root, &path, files)?;
        } else if kind.is_file() {
            files.push(path);
        }
    }
    Ok(())
}

/// `Cargo.toml` with `[workspace.package] version` given [`VERSION_SUFFIX`].
fn own_version(manifest: &str) -> Result<String, String> {
    let mut in_package = false;
    let mut done = false;
    let mut lines = Vec::new();
    for line in manifest.lines() {
        let trimmed = line.trim();
        if trimmed.starts_with('[') {
            in_package = trimmed == "[workspace.package]";
        }
        match trimmed
            .strip_prefix("version = \"")
            .and_then(|v| v.strip_suffix('"'))
        {
            Some(version) if in_package && !done => {
                // A starter made from a starter keeps its version.
                let version = version.strip_suffix(VERSION_SUFFIX).unwrap_or(version);
                lines.push(format!("version = \"{version}{VERSION_SUFFIX}\""));
                done = true;
            }
            _ => lines.push(line.to_owned()),
        }
    }
    if !done {
        return Err("no `version = \"...\"` in [workspace.package]".into());
    }
    Ok(lines.join("\n") + "\n")
}

/// The names of the workspace's member packages (each member folder's `[package] name`).
fn workspace_members(root: &Path) -> Result<Vec<String>, String> {
    let manifest =
        fs::read_to_string(root.join("Cargo.toml")).map_err(|e| format!("Cargo.toml: {e}"))?;
    let start = manifest
        .find("members = [")
        .ok_or("Cargo.toml: no `members = [` in [workspace]")?;
    let list = &manifest[start + "members = [".len()..];
    let list = &list[..list
        .find(']')
        .ok_or("Cargo.toml: `members` is not closed")?];
    let mut names = Vec::new();
    for folder in list
        .split(',')
        .map(|m| m.trim().trim_matches('"'))
        .filter(|m| !m.is_empty())
    {
        let path = root.join(folder).join("Cargo.toml");
        let text = fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let name = text
            .lines()
            .find_map(|l| {
                l.trim()
                    .strip_prefix("name = \"")?
                    .strip_suffix('"')
                    .map(str::to_owned)
            })
            .ok_or_else(|| format!("{}: no `name = \"...\"`", path.display()))?;
        names.push(name);
    }
    Ok(names)
}

/// `Cargo.lock` with the member packages' versions given [`VERSION_SUFFIX`] (so Cargo need not rewrite it).
///
/// A member is a `[[package]]` entry with a member's name and no `source`
/// (a registry package of the same name would have one).
fn own_locked_versions(lock: &str, members: &[String]) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut entry: Vec<String> = Vec::new();
    let flush = |entry: &mut Vec<String>, out: &mut Vec<String>| {
        let value = |key: &str| {
            entry.iter().find_map(|l| {
                l.strip_prefix(key)?
                    .strip_prefix(" = \"")?
                    .strip_suffix('"')
                    .map(str::to_owned)
            })
        };
        let ours = value("name").is_some_and(|n| members.contains(&n))
            && !entry.iter().any(|l| l.starts_with("source = "));
        let version = value("version");
        for line in entry.drain(..) {
            match &version {
                Some(v)
                    if ours && line.starts_with("version = ") && !v.ends_with(VERSION_SUFFIX) =>
                {
                    out.push(format!("version = \"{v}{VERSION_SUFFIX}\""));
                }
                _ => out.push(line),
            }
        }
    };
    for line in lock.lines() {
        if line == "[[package]]" {
            flush(&mut entry, &mut out);
        }
        entry.push(line.to_owned());
    }
    flush(&mut entry, &mut out);
    out.join("\n") + "\n"
}

/// `lib.rs` with `#[allow(...)]` on the blanked modules: their `todo!()`s leave the scaffold's parameters and imports unused.
fn allow_unused_in_blanked_modules(lib: &str, chosen: &BTreeSet<u8>) -> Result<String, String> {
    const ALLOW: &str =
        "#[allow(unused_variables, unused_imports, dead_code)] // starter: todo!() bodies";
    let mut out = Vec::new();
    let mut seen = BTreeSet::new();
    for line in lib.lines() {
        let module = line
            .strip_prefix("pub mod ex")
            .and_then(|n| n.strip_suffix(';'));
        if let Some(n) = module.and_then(|n| n.parse::<u8>().ok())
            && chosen.contains(&n)
        {
            if out.last().map(String::as_str) != Some(ALLOW) {
                out.push(ALLOW.to_owned());
            }
            seen.insert(n);
        }
        out.push(line.to_owned());
    }
    if let Some(missing) = chosen.difference(&seen).next() {
        return Err(format!("no `pub mod ex{missing:02};`"));
    }
    Ok(out.join("\n") + "\n")
}

/// The lines the starter's README begins with: which exercises are blanked, and how to begin, in four lines.
fn readme_start(chosen: &BTreeSet<u8>) -> String {
    let list: Vec<String> = chosen.iter().map(u8::to_string).collect();
    let first = chosen.first().copied().unwrap_or(1);
    format!(
        "# Starter copy: exercises {list} are yours to answer\n\
         \n\
         1. `cargo run -p exercises --bin check` prints every exercise: passed, failing or not started.\n\
         2. Read the question in `exercises/src/ex{first:02}.rs` (or `cargo doc -p exercises --open`).\n\
         3. Replace each `todo!()` between its `// ANSWER: ex{first:02}` markers with your answer (prose answers go in the doc).\n\
         4. `cargo test -p exercises ex{first:02}` runs that exercise's tests, the answer key, until they pass.\n\
         \n\
         ---\n\n",
        list = list.join(", ")
    )
}
