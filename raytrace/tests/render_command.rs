//! The `render` command: its help, its flags, and what it does with bad input (exit code 2, nothing written).

use std::path::{Path, PathBuf};
use std::process::Command;

const RENDER: &str = env!("CARGO_BIN_EXE_render");
const SPHERES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/spheres.json");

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
