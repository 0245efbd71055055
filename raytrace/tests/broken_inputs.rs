//! The corpus of broken inputs (`tests/broken/`): each gives its expected message, exit code 2, and writes nothing.

use std::path::{Path, PathBuf};
use std::process::Command;

const RENDER: &str = env!("CARGO_BIN_EXE_render");
const CORPUS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/broken");

/// A fresh folder for one test's files.
fn folder(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("broken_inputs")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `render` run in the corpus folder with `args`: exit code and stderr.
fn render_in_corpus(args: &[&std::ffi::OsStr]) -> (Option<i32>, String) {
    let out = Command::new(RENDER)
        .current_dir(CORPUS)
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn every_broken_file_of_the_corpus_gives_its_expected_message_exit_code_2_and_no_output() {
    let expected = std::fs::read_to_string(Path::new(CORPUS).join("expected.tsv")).unwrap();
    let dir = folder("corpus");
    let png = dir.join("out.png");
    let mut cases = 0;
    for line in expected.lines().filter(|l| !l.starts_with('#')) {
        let (file, message) = line.split_once('\t').expect("file<TAB>message");
        let (code, stderr) =
            render_in_corpus(&[file.as_ref(), "-q".as_ref(), "-o".as_ref(), png.as_os_str()]);
        assert_eq!(code, Some(2), "{file}: {stderr}");
        assert_eq!(stderr.trim_end(), message, "{file}");
        assert!(!png.exists(), "{file} wrote the image");
        cases += 1;
    }
    // Every scene of the corpus but the valid one has its line.
    let scenes = std::fs::read_dir(CORPUS)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "json")
        })
        .count();
    assert_eq!(cases, scenes - 1);
}

#[test]
fn the_corpus_base_scene_renders_so_each_error_is_its_one_break() {
    let png = folder("valid").join("valid.png");
    let (code, stderr) = render_in_corpus(&[
        "valid.json".as_ref(),
        "-q".as_ref(),
        "-o".as_ref(),
        png.as_os_str(),
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    assert_eq!(image::open(&png).unwrap().to_rgb8().dimensions(), (16, 12));
}

#[test]
fn a_huge_size_on_the_command_line_is_refused_before_allocating_and_the_limit_can_be_raised() {
    let dir = folder("size");
    let png = dir.join("out.png");
    let (code, stderr) = render_in_corpus(&[
        "valid.json".as_ref(),
        "--size".as_ref(),
        "200000x200000".as_ref(),
        "-o".as_ref(),
        png.as_os_str(),
    ]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("image: 200000x200000 is 40000000000 pixels"),
        "{stderr}"
    );
    assert!(stderr.contains("--limit-pixels 40000000000"), "{stderr}");
    assert!(!png.exists());
    // Raised (here: lowered to just the pixels asked for), the same limit lets a small image through.
    let (code, stderr) = render_in_corpus(&[
        "valid.json".as_ref(),
        "-q".as_ref(),
        "--limit-pixels".as_ref(),
        "192".as_ref(),
        "-o".as_ref(),
        png.as_os_str(),
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    let (code, stderr) = render_in_corpus(&[
        "valid.json".as_ref(),
        "-q".as_ref(),
        "--limit-pixels".as_ref(),
        "191".as_ref(),
        "-o".as_ref(),
        dir.join("other.png").as_os_str(),
    ]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(!dir.join("other.png").exists());
}

#[test]
fn a_depth_beyond_the_limit_renders_once_the_limit_is_raised() {
    let png = folder("depth").join("deep.png");
    let args = |limit: &'static str| -> Vec<std::ffi::OsString> {
        vec![
            "too_deep.json".into(),
            "-q".into(),
            "--limit-depth".into(),
            limit.into(),
            "-o".into(),
            png.clone().into(),
        ]
    };
    let run = |args: Vec<std::ffi::OsString>| {
        let refs: Vec<&std::ffi::OsStr> = args.iter().map(|a| a.as_os_str()).collect();
        render_in_corpus(&refs)
    };
    assert_eq!(run(args("99999")).0, Some(2));
    assert!(!png.exists());
    let (code, stderr) = run(args("100000"));
    assert_eq!(code, Some(0), "{stderr}");
}

#[test]
fn a_usage_error_prints_the_usage_and_exits_with_2() {
    for args in [
        &["--no-such-flag"][..],
        &[][..],
        &["valid.json", "valid.json", "-o", "x.png"][..],
    ] {
        let out = Command::new(RENDER)
            .current_dir(CORPUS)
            .args(args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains("Usage: render"), "{args:?}: {stderr}");
    }
}
