//! The `render` command: its help, its flags, and what it does with bad input (exit code 2, nothing
//! written), including the corpus of broken inputs of `tests/broken/`, each with its expected message.

use std::path::{Path, PathBuf};
use std::process::Command;

const RENDER: &str = env!("CARGO_BIN_EXE_render");
const SPHERES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/spheres.json");
const CORPUS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/broken");

/// A fresh folder for one test's files.
fn folder(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("render_command")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn the_help_describes_every_flag_with_its_default() {
    let out = Command::new(RENDER).arg("--help").output().unwrap();
    assert!(out.status.success());
    let help = String::from_utf8(out.stdout).unwrap();
    for flag in [
        "--output",
        "--linear",
        "--accelerator",
        "--threads",
        "--supersampling",
        "--size",
        "--ray-tree",
        "--povray",
        "--compare",
        "--quiet",
    ] {
        let line = help
            .lines()
            .find(|l| l.trim_start().starts_with(flag) || l.contains(&format!(", {flag}")))
            .unwrap_or_else(|| panic!("{flag} is not in the help:\n{help}"));
        assert!(
            line.contains("[default") || line.contains("[required"),
            "{flag} does not say its default: {line}"
        );
    }
    assert!(help.contains("bvh_sah, the fastest"));
}

#[test]
fn a_scene_renders_with_any_structure_size_and_thread_count_to_the_same_png() {
    let dir = folder("structures");
    let mut pngs = Vec::new();
    for (accelerator, threads) in [("brute_force", "1"), ("grid", "2"), ("kdtree", "1")] {
        let png = dir.join(format!("{accelerator}.png"));
        let status = Command::new(RENDER)
            .args([SPHERES, "--size", "64x48", "--quiet", "--threads", threads])
            .args(["--accelerator", accelerator, "--output"])
            .arg(&png)
            .status()
            .unwrap();
        assert!(status.success(), "{accelerator}");
        let image = image::open(&png).unwrap().to_rgb8();
        assert_eq!(image.dimensions(), (64, 48));
        pngs.push(std::fs::read(&png).unwrap());
    }
    assert!(pngs.windows(2).all(|w| w[0] == w[1]), "the PNGs differ");
}

#[test]
fn bad_arguments_and_bad_scenes_exit_with_2_and_write_nothing() {
    let dir = folder("bad");
    let png = dir.join("out.png");
    let pov = dir.join("out.pov");
    let broken = dir.join("broken.json");
    std::fs::write(&broken, "{ \"image\": 3 }").unwrap();
    let runs: [Vec<&std::ffi::OsStr>; 5] = [
        vec![
            SPHERES.as_ref(),
            "--accelerator".as_ref(),
            "quadtree".as_ref(),
        ],
        vec![SPHERES.as_ref(), "--threads".as_ref(), "0".as_ref()],
        vec![SPHERES.as_ref(), "--size".as_ref(), "64by48".as_ref()],
        vec![broken.as_os_str()],
        vec![
            SPHERES.as_ref(),
            "--ray-tree".as_ref(),
            "900,5".as_ref(),
            "t.json".as_ref(),
        ],
    ];
    for args in runs {
        let out = Command::new(RENDER)
            .args(&args)
            .arg("--output")
            .arg(&png)
            .arg("--povray")
            .arg(&pov)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(!out.stderr.is_empty(), "{args:?}: no message");
        assert!(!png.exists() && !pov.exists(), "{args:?} wrote a file");
    }
}

#[test]
fn povray_alone_writes_the_export_at_the_size_asked_for() {
    let dir = folder("povray");
    let pov = dir.join("spheres.pov");
    let status = Command::new(RENDER)
        .args([SPHERES, "--size", "320x240", "--povray"])
        .arg(&pov)
        .status()
        .unwrap();
    assert!(status.success());
    let text = std::fs::read_to_string(&pov).unwrap();
    assert!(text.contains("right -x*320/240"), "{text}");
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
