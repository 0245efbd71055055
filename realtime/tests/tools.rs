//! The command lines: their RESULT lines, and bad input refused with the file, line or flag named.

use clap::Parser;
use realtime::tools::{simplify, strips, vertex_cache};
use std::path::{Path, PathBuf};

fn asset(name: &str) -> String {
    format!(
        "{}/../shading/assets/{name}.obj",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("realtime_tools");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    path
}

fn file_with(name: &str, content: &[u8]) -> String {
    let path = scratch(name);
    std::fs::write(&path, content).unwrap();
    path.display().to_string()
}

#[test]
fn simplify_prints_its_result_line_and_writes_the_mesh() {
    let out = scratch("teapot.10.obj");
    let args = simplify::Args::try_parse_from([
        "simplify",
        &asset("teapot-lowpoly"),
        "--ratio",
        "0.1",
        "--output",
        out.to_str().unwrap(),
    ])
    .unwrap();
    assert_eq!(args.method, simplify::Method::QuadricPlaced); // the most accurate is the default
    let line = simplify::simplify(args).unwrap();
    let fields: Vec<&str> = line.split(' ').collect();
    assert_eq!(
        &fields[..5],
        &[
            "RESULT",
            "mesh=teapot-lowpoly",
            "method=quadric_placed",
            "ratio=0.1",
            "triangles=98"
        ]
    );
    assert!(fields[5].starts_with("ms=") && fields[5][3..].parse::<f64>().is_ok());
    let written = shading::mesh::Mesh::load_obj(&out).unwrap();
    assert_eq!(written.triangle_count(), 98);
}

#[test]
fn every_method_name_of_the_command_line_is_accepted() {
    for m in ["quadric", "quadric_placed", "cluster"] {
        let out = scratch(&format!("m_{m}.obj"));
        let args = simplify::Args::try_parse_from([
            "simplify",
            &asset("teapot-lowpoly"),
            "--ratio",
            "0.5",
            "--method",
            m,
            "--output",
            out.to_str().unwrap(),
        ])
        .unwrap();
        assert!(
            simplify::simplify(args)
                .unwrap()
                .contains(&format!("method={m} "))
        );
    }
}

#[test]
fn a_ratio_outside_zero_to_one_is_a_usage_error_naming_the_flag() {
    for bad in ["0", "1.5", "-0.1", "NaN", "x"] {
        let e = simplify::Args::try_parse_from([
            "simplify", "m.obj", "--ratio", bad, "--output", "o.obj",
        ])
        .unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(e.to_string().contains("--ratio"), "{e}");
    }
    assert!(
        simplify::Args::try_parse_from(["simplify", "m.obj", "--ratio", "1", "--output", "o.obj"])
            .is_ok()
    );
}

#[test]
fn bad_mesh_files_are_refused_with_file_and_line_and_nothing_is_written() {
    let cases: [(&str, &[u8], &str); 5] = [
        ("missing.obj", b"", "cannot read"),
        (
            "range.obj",
            b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
            ":4: vertex index 4 is out of range",
        ),
        (
            "nan.obj",
            b"v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n",
            ":2: a coordinate is not a finite number",
        ),
        ("empty.obj", b"", "no triangles"),
        ("latin1.obj", b"v 0 0 0\n# caf\xe9\nv 1 0 0\n", "UTF-8"),
    ];
    for (name, content, message) in cases {
        let mesh = if name == "missing.obj" {
            scratch(name).display().to_string()
        } else {
            file_with(name, content)
        };
        let out = scratch(&format!("{name}.out"));
        let o = out.to_str().unwrap();
        let errors = [
            simplify::simplify(
                simplify::Args::try_parse_from([
                    "simplify", &mesh, "--ratio", "0.5", "--output", o,
                ])
                .unwrap(),
            )
            .unwrap_err(),
            strips::strips(strips::Args::try_parse_from(["strips", &mesh, "--output", o]).unwrap())
                .unwrap_err(),
            vertex_cache::vertex_cache(
                vertex_cache::Args::try_parse_from([
                    "vertex_cache",
                    &mesh,
                    "--cache",
                    "16",
                    "--output",
                    o,
                ])
                .unwrap(),
            )
            .unwrap_err(),
        ];
        for e in errors {
            assert!(e.starts_with(&mesh) && e.contains(message), "{name}: {e}");
        }
        assert!(!out.exists(), "{name}: something was written");
    }
}

#[test]
fn strips_prints_its_counts_and_writes_the_bench_format() {
    let out = scratch("bunny.strips");
    let line = strips::strips(
        strips::Args::try_parse_from([
            "strips",
            &asset("bunny"),
            "--output",
            out.to_str().unwrap(),
        ])
        .unwrap(),
    )
    .unwrap();
    let fields: Vec<&str> = line.split(' ').collect();
    assert_eq!(&fields[..2], &["RESULT", "mesh=bunny"]);
    let objects: usize = fields[2].strip_prefix("objects=").unwrap().parse().unwrap();
    let sent: usize = fields[3]
        .strip_prefix("vertices_sent=")
        .unwrap()
        .parse()
        .unwrap();
    let per: f64 = fields[4]
        .strip_prefix("per_triangle=")
        .unwrap()
        .parse()
        .unwrap();
    assert!((per - sent as f64 / 3674.0).abs() < 1e-4);
    let written = realtime::strips::parse(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(
        (written.objects(), written.vertices_sent()),
        (objects, sent)
    );
}

#[test]
fn vertex_cache_writes_the_same_triangles_and_prints_both_acmrs() {
    let out = scratch("bunny.vc.obj");
    let line = vertex_cache::vertex_cache(
        vertex_cache::Args::try_parse_from([
            "vertex_cache",
            &asset("bunny"),
            "--cache",
            "16",
            "--output",
            out.to_str().unwrap(),
        ])
        .unwrap(),
    )
    .unwrap();
    assert!(
        line.starts_with("RESULT mesh=bunny acmr16=") && line.contains(" acmr32="),
        "{line}"
    );
    let written = realtime::input::load(&out).unwrap().mesh;
    let acmr16: f64 = line
        .split("acmr16=")
        .nth(1)
        .unwrap()
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        (realtime::vertex_cache::acmr(&written.triangles, 16, written.vertex_count()) - acmr16)
            .abs()
            < 1e-3
    );
    let e = vertex_cache::Args::try_parse_from([
        "vertex_cache",
        "m.obj",
        "--cache",
        "0",
        "--output",
        "o",
    ])
    .unwrap_err();
    assert!(e.to_string().contains("--cache") && e.exit_code() == 2);
}

// ---- the tools of section 5.6.2 ----

use realtime::tools::{environment_map, occlusion_culling, view_interpolation};

/// The `RESULT` line's `key=value` fields.
fn fields(line: &str) -> std::collections::HashMap<String, String> {
    assert!(line.starts_with("RESULT "), "{line}");
    line[7..]
        .split(' ')
        .map(|kv| {
            let (k, v) = kv.split_once('=').expect("key=value");
            (k.to_owned(), v.to_owned())
        })
        .collect()
}

#[test]
fn occlusion_culling_writes_the_same_view_twice_and_draws_fewer_triangles_with_culling() {
    let assets = format!("{}/../shading/assets", env!("CARGO_MANIFEST_DIR"));
    for method in ["pvs", "hzb"] {
        let out = scratch(&format!("occlusion_{method}"));
        let line = occlusion_culling::occlusion_culling(
            occlusion_culling::Args::try_parse_from([
                "occlusion_culling",
                "--output",
                out.to_str().unwrap(),
                "--method",
                method,
                "--width",
                "160",
                "--height",
                "120",
                "--frames",
                "1",
                "--assets",
                &assets,
            ])
            .unwrap(),
        )
        .unwrap();
        let f = fields(&line);
        let with: usize = f["triangles_drawn_with"].parse().unwrap();
        let without: usize = f["triangles_drawn_without"].parse().unwrap();
        assert!(2 * with <= without, "{line}");
        assert_eq!(f["objects"], "70");
        let a = image::open(out.join("with_culling.png")).unwrap().to_rgb8();
        let b = image::open(out.join("without_culling.png"))
            .unwrap()
            .to_rgb8();
        assert_eq!((a.width(), a.height()), (160, 120));
        assert!(a == b, "{method}: the images differ");
    }
}

#[test]
fn view_interpolation_writes_both_views_at_one_size_and_meets_28_db() {
    let out = scratch("view_interpolation");
    let line = view_interpolation::view_interpolation(
        view_interpolation::Args::try_parse_from([
            "view_interpolation",
            "--output",
            out.to_str().unwrap(),
            "--width",
            "160",
            "--height",
            "120",
        ])
        .unwrap(),
    )
    .unwrap();
    let f = fields(&line);
    assert_eq!(f["baseline"], "0.5");
    assert!(f["psnr_db"].parse::<f64>().unwrap() >= 28.0, "{line}");
    let a = image::open(out.join("interpolated.png")).unwrap().to_rgb8();
    let b = image::open(out.join("truth.png")).unwrap().to_rgb8();
    assert_eq!(a.dimensions(), b.dimensions());
}

#[test]
fn environment_map_writes_the_map_and_traced_reflections_and_meets_30_db() {
    let out = scratch("environment_map");
    let line = environment_map::environment_map(
        environment_map::Args::try_parse_from([
            "environment_map",
            "--output",
            out.to_str().unwrap(),
            "--width",
            "200",
            "--height",
            "150",
        ])
        .unwrap(),
    )
    .unwrap();
    let f = fields(&line);
    assert!(f["psnr_db"].parse::<f64>().unwrap() >= 30.0, "{line}");
    assert!(out.join("envmap.png").exists() && out.join("traced.png").exists());
}

#[test]
fn the_tools_of_5_6_2_refuse_bad_flags_with_code_2_naming_the_flag() {
    let cases: [(&str, Vec<&str>, &str); 4] = [
        ("view_interpolation", vec!["--baseline", "0"], "--baseline"),
        ("view_interpolation", vec!["--baseline", "x"], "--baseline"),
        ("occlusion_culling", vec!["--method", "guess"], "--method"),
        ("environment_map", vec!["--distance", "1"], "--distance"),
    ];
    for (tool, extra, flag) in cases {
        let mut argv = vec![tool, "--output", "unused"];
        argv.extend(extra);
        let e = match tool {
            "view_interpolation" => view_interpolation::Args::try_parse_from(&argv).unwrap_err(),
            "occlusion_culling" => occlusion_culling::Args::try_parse_from(&argv).unwrap_err(),
            _ => environment_map::Args::try_parse_from(&argv).unwrap_err(),
        };
        assert_eq!(e.exit_code(), 2, "{tool}");
        assert!(e.to_string().contains(flag), "{tool}: {e}");
    }
}

#[test]
fn an_output_that_is_a_file_is_refused_and_left_alone() {
    let file = file_with("not_a_folder", b"keep");
    let e = view_interpolation::view_interpolation(
        view_interpolation::Args::try_parse_from(["view_interpolation", "--output", &file])
            .unwrap(),
    )
    .unwrap_err();
    assert!(e.contains("--output") && e.contains("not a folder"), "{e}");
    assert_eq!(std::fs::read(&file).unwrap(), b"keep");
}
