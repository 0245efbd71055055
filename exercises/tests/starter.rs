//! The `starter` binary: what it writes, and that bad input writes nothing.

use exercises::starter::{self, Syntax};
use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The workspace: the folder above this crate.
fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .unwrap()
}

/// A fresh folder outside the workspace for one test (the starter refuses to write inside it).
fn scratch(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("exercises-starter-{}-{test}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs the starter binary from the workspace with `args`.
fn starter_binary(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_starter"))
        .current_dir(workspace())
        .args(args)
        .output()
        .unwrap()
}

/// Every file under `dir`, relative to it, without the folders the starter does not copy.
fn tree(dir: &Path) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    let mut folders = vec![dir.to_owned()];
    while let Some(folder) = folders.pop() {
        for entry in fs::read_dir(&folder).unwrap() {
            let path = entry.unwrap().path();
            let name = path
                .strip_prefix(dir)
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            if [".git", "target", "out", "docs/book"].contains(&name.as_str()) {
                continue;
            }
            if path.is_dir() {
                folders.push(path);
            } else {
                found.insert(name);
            }
        }
    }
    found
}

#[test]
fn a_starter_of_two_exercises_blanks_their_answers_and_copies_everything_else() {
    let dir = scratch("two");
    let output = dir.join("starter");
    let run = starter_binary(&["--output", output.to_str().unwrap(), "--exercises", "7,9"]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let root = workspace();
    let root_is_a_starter = fs::read_to_string(root.join("README.md"))
        .unwrap()
        .starts_with("# Starter copy:");
    assert_eq!(tree(&output), tree(&root), "the same files");
    assert!(!output.join("target").exists() && !output.join(".git").exists());
    let chosen: BTreeSet<u8> = [7, 9].into();
    let read = |base: &Path, name: &str| fs::read_to_string(base.join(name)).unwrap();
    for name in tree(&root) {
        let (original, copy) = (
            fs::read(root.join(&name)).unwrap(),
            fs::read(output.join(&name)).unwrap(),
        );
        let expected: Vec<u8> = match name.as_str() {
            "exercises/src/ex07.rs" | "exercises/src/ex09.rs" => {
                starter::blank(&read(&root, &name), Syntax::Rust, &name, &chosen)
                    .unwrap()
                    .into_bytes()
            }
            n if n.starts_with("docs/src/") && n.ends_with(".md") => {
                starter::blank(&read(&root, &name), Syntax::Markdown, &name, &chosen)
                    .unwrap()
                    .into_bytes()
            }
            "Cargo.toml" | "Cargo.lock" | "README.md" | "exercises/src/lib.rs" => continue,
            _ => original.clone(),
        };
        assert!(
            copy == expected,
            "{name} is not what the starter should write"
        );
    }
    let ex07 = read(&output, "exercises/src/ex07.rs");
    assert!(
        ex07.contains("todo!(\"exercise 7\")")
            && !ex07.contains("lighting::reflect(-incident, normal)\n")
    );
    assert_eq!(
        read(&output, "exercises/src/ex08.rs"),
        read(&root, "exercises/src/ex08.rs")
    );
    // Its own version, in the manifest and in the lock file, for every member and nothing else.
    let manifest = read(&output, "Cargo.toml");
    assert!(
        manifest.contains("version = \"0.1.0-starter\"") && !manifest.contains("-starter-"),
        "{manifest}"
    );
    // (This test runs in a starter too, whose versions have the suffix already.)
    let unsuffixed = |lock: String| lock.replace("-starter\"", "\"");
    let lock = read(&output, "Cargo.lock");
    assert_eq!(lock.matches("-starter\"").count(), 8, "the eight members");
    assert_eq!(
        unsuffixed(lock),
        unsuffixed(read(&root, "Cargo.lock")),
        "only the members' versions change"
    );
    // The blanked modules allow the unused parameters their todo!()s leave.
    let lib = read(&output, "exercises/src/lib.rs");
    assert_eq!(lib.matches("#[allow(unused_variables").count(), 2);
    assert!(
        lib.contains("todo!() bodies\npub mod ex07;")
            && lib.contains("todo!() bodies\npub mod ex09;")
    );
    // The README says which exercises and how to begin, in four numbered lines.
    let readme = read(&output, "README.md");
    assert!(readme.starts_with("# Starter copy: exercises 7, 9 are yours to answer\n"));
    assert_eq!(
        readme
            .lines()
            .filter(|l| l.starts_with(|c: char| c.is_ascii_digit()))
            .take(5)
            .count(),
        4
    );
    assert!(readme.ends_with(&read(&root, "README.md")) || root_is_a_starter);
    assert_eq!(readme.matches("# Starter copy:").count(), 1);
    // A second starter cannot be written over the first.
    let again = starter_binary(&["--output", output.to_str().unwrap()]);
    assert_eq!(again.status.code(), Some(2));
    fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_input_names_what_is_wrong_exits_with_2_and_writes_nothing() {
    let dir = scratch("bad");
    let fresh = dir.join("fresh");
    let full = dir.join("full");
    fs::create_dir(&full).unwrap();
    fs::write(full.join("notes.txt"), "mine").unwrap();
    let file = dir.join("a_file");
    fs::write(&file, "not a folder").unwrap();
    let inside = workspace().join("docs").join("starter_here");
    let mut cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec![
                "--output".into(),
                fresh.display().to_string(),
                "--exercises".into(),
                "7,21".into(),
            ],
            "21",
        ),
        (
            vec![
                "--output".into(),
                fresh.display().to_string(),
                "--exercises".into(),
                "seven".into(),
            ],
            "seven",
        ),
        (
            vec!["--output".into(), full.display().to_string()],
            "not empty",
        ),
        (
            vec![
                "--output".into(),
                file.join("starter").display().to_string(),
            ],
            "a_file",
        ),
        (
            vec!["--output".into(), inside.display().to_string()],
            "inside the workspace",
        ),
    ];
    // A list of exercises that are only placeholders (not written yet) has nothing to blank.
    if let Some(placeholder) = starter::NOT_WRITTEN.first() {
        cases.push((
            vec![
                "--output".into(),
                fresh.display().to_string(),
                "--exercises".into(),
                placeholder.to_string(),
            ],
            "nothing to blank",
        ));
    }
    for (args, named) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let run = starter_binary(&args);
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(
            stderr.contains(named),
            "{args:?}: the message does not name `{named}`: {stderr}"
        );
    }
    // Nothing was written: the folder holds what it held, and no temporary folder is left.
    let mut left: Vec<String> = fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, ["a_file", "full"]);
    assert_eq!(fs::read_dir(&full).unwrap().count(), 1);
    assert!(!inside.exists());
    fs::remove_dir_all(&dir).unwrap();
}
