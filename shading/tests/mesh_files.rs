//! Reading meshes from files: good input loads, and every kind of bad input is an error that names the file and the line.

use glam::Vec3;
use shading::mesh::{Mesh, MeshError, Problem};
use shading::teapot::{TEAPOT_BPT, parse_bpt};

const DATA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data");
const ASSETS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets");

fn obj_error(text: &str) -> MeshError {
    Mesh::from_obj_str(text, "test.obj").expect_err("the OBJ text should be rejected")
}

fn bpt_error(text: &str) -> MeshError {
    parse_bpt(text, "test.bpt").expect_err("the .bpt text should be rejected")
}

const TRIANGLE: &str = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

// ---------------------------------------------------------------- OBJ, good input

#[test]
fn the_low_poly_teapot_loads_with_its_792_vertices_and_992_triangles() {
    let teapot = Mesh::load_obj(format!("{ASSETS}/teapot-lowpoly.obj")).unwrap();
    assert_eq!(teapot.vertex_count(), 792);
    assert_eq!(teapot.triangle_count(), 992);
    assert_eq!(teapot.normals, None); // the file has none: vertex_normals computes them
    assert!(
        teapot.signed_volume() > 0.0,
        "wound counter-clockwise seen from outside"
    );
}

#[test]
fn a_quad_and_a_pentagon_are_triangulated() {
    let text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\nf 1 2 3 4\nf 1 2 3 4 5\n";
    let mesh = Mesh::from_obj_str(text, "polygons.obj").unwrap();
    assert_eq!(mesh.triangle_count(), 2 + 3);
    for t in 0..mesh.triangle_count() {
        assert_eq!(mesh.face_normal(t), Some(Vec3::Z), "triangle {t}");
    }
}

#[test]
fn normals_and_texture_coordinates_are_kept_one_per_vertex() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\n";
    let mesh = Mesh::from_obj_str(text, "attributes.obj").unwrap();
    assert_eq!(mesh.normals, Some(vec![Vec3::Z; 3]));
    assert_eq!(mesh.uvs.as_ref().unwrap()[1], glam::Vec2::X);
}

#[test]
fn negative_indices_count_back_from_the_last_vertex() {
    let mesh = Mesh::from_obj_str(&format!("{TRIANGLE}f -3 -2 -1\n"), "relative.obj").unwrap();
    assert_eq!(mesh.triangle_count(), 1);
    assert_eq!(mesh.face_normal(0), Some(Vec3::Z));
}

#[test]
fn two_objects_in_one_file_become_one_mesh() {
    let text = format!("o a\n{TRIANGLE}f 1 2 3\no b\nv 0 0 1\nf 1 2 4\n");
    let mesh = Mesh::from_obj_str(&text, "two.obj").unwrap();
    assert_eq!(mesh.triangle_count(), 2);
    assert_eq!(mesh.triangle_positions(1)[2], Vec3::Z);
}

// ---------------------------------------------------------------- OBJ, bad input

#[test]
fn a_missing_obj_file_is_an_error_naming_the_file() {
    let e = Mesh::load_obj(format!("{DATA}/no_such_file.obj")).unwrap_err();
    assert!(e.file.ends_with("no_such_file.obj"));
    assert_eq!(e.line, None);
    assert!(matches!(e.problem, Problem::Unreadable(_)));
}

#[test]
fn an_obj_file_with_a_face_past_the_last_vertex_names_the_file_and_line() {
    let e = Mesh::load_obj(format!("{DATA}/bad_index.obj")).unwrap_err();
    assert!(e.file.ends_with("bad_index.obj"));
    assert_eq!(e.line, Some(7));
    assert_eq!(
        e.problem,
        Problem::IndexOutOfRange {
            element: "vertex",
            index: 5,
            count: 4
        }
    );
    assert!(e.to_string().contains("bad_index.obj:7: vertex index 5"));
}

#[test]
fn a_malformed_coordinate_names_its_line() {
    let e = obj_error("v 0 0 0\nv 1 zero 0\n");
    assert_eq!(e.line, Some(2));
    assert!(matches!(e.problem, Problem::Malformed(ref m) if m.contains("`zero`")));
}

#[test]
fn a_vertex_with_two_coordinates_is_malformed() {
    let e = obj_error("v 0 0\n");
    assert_eq!(
        (e.line, matches!(e.problem, Problem::Malformed(_))),
        (Some(1), true)
    );
}

#[test]
fn nan_and_infinite_coordinates_are_rejected() {
    for bad in ["v 0 NaN 0", "v inf 0 0", "vn 0 0 nan", "vt -inf 0"] {
        let e = obj_error(&format!("{TRIANGLE}{bad}\n"));
        assert_eq!(
            (e.line, &e.problem),
            (Some(4), &Problem::NotFinite),
            "{bad}"
        );
    }
}

#[test]
fn out_of_range_indices_are_errors_not_panics() {
    for (face, element, index) in [
        ("f 1 2 4", "vertex", 4),
        ("f 0 1 2", "vertex", 0),
        ("f -4 1 2", "vertex", -4),
        ("f 1/2 2/1 3/1", "texture coordinate", 2),
        ("f 1/-7 2/1 3/1", "texture coordinate", -7),
        ("f 1//9 2//1 3//1", "normal", 9),
    ] {
        let e = obj_error(&format!("{TRIANGLE}vt 0 0\nvn 0 0 1\n{face}\n"));
        assert_eq!(e.line, Some(6), "{face}");
        assert!(
            matches!(e.problem, Problem::IndexOutOfRange { element: el, index: i, .. } if el == element && i == index),
            "{face}: {e}"
        );
    }
}

#[test]
fn a_face_with_two_vertices_is_malformed() {
    let e = obj_error(&format!("{TRIANGLE}f 1 2\n"));
    assert_eq!(e.line, Some(4));
    assert!(e.to_string().contains("at least 3 vertices"));
}

#[test]
fn a_face_index_that_is_not_a_number_names_its_line() {
    let e = obj_error(&format!("{TRIANGLE}f 1 2 x\n"));
    assert_eq!(e.line, Some(4));
    let e = obj_error(&format!("{TRIANGLE}f 1/1/1/1 2 3\n"));
    assert_eq!(e.line, Some(4));
}

#[test]
fn faces_that_mix_normals_with_none_are_an_error_naming_both_lines() {
    let e = obj_error(&format!("{TRIANGLE}vn 0 0 1\nf 1//1 2//1 3//1\nf 1 2 3\n"));
    assert_eq!(e.line, Some(6));
    assert!(e.to_string().contains("line 5"), "{e}");
}

#[test]
fn a_vertex_with_w_zero_is_an_error() {
    let e = obj_error("v 1 2 3 0\n");
    assert_eq!(e.line, Some(1));
}

// ---------------------------------------------------------------- .bpt, good and bad input

#[test]
fn the_bundled_teapot_has_32_bicubic_patches() {
    assert_eq!(parse_bpt(TEAPOT_BPT, "teapot.bpt").unwrap().len(), 32);
    let from_file = Mesh::load_bpt(format!("{ASSETS}/teapot.bpt"), 2).unwrap();
    assert_eq!(from_file, shading::teapot::teapot(2));
}

#[test]
fn a_missing_bpt_file_is_an_error_naming_the_file() {
    let e = Mesh::load_bpt(format!("{DATA}/no_such_file.bpt"), 4).unwrap_err();
    assert!(e.file.ends_with("no_such_file.bpt") && e.line.is_none());
}

#[test]
fn a_nan_control_point_in_a_bpt_file_names_the_file_and_line() {
    let e = Mesh::load_bpt(format!("{DATA}/nan.bpt"), 4).unwrap_err();
    assert!(e.file.ends_with("nan.bpt"));
    assert_eq!((e.line, e.problem), (Some(16), Problem::NotFinite));
}

/// The bundled teapot's text with its `line`-th line (1-based) replaced.
fn teapot_with_line(line: usize, replacement: &str) -> String {
    let mut lines: Vec<&str> = TEAPOT_BPT.lines().collect();
    lines[line - 1] = replacement;
    lines.join("\n")
}

#[test]
fn a_patch_count_that_is_not_a_number_is_malformed() {
    let e = bpt_error(&teapot_with_line(1, "thirty-two"));
    assert_eq!(e.line, Some(1));
    assert!(matches!(e.problem, Problem::Malformed(_)));
    let empty = bpt_error("");
    assert_eq!(empty.line, None);
}

#[test]
fn a_degree_line_other_than_3_3_names_its_line() {
    // Line 19 is the second patch's `3 3` (1 count line, then 17 lines per patch).
    assert_eq!(TEAPOT_BPT.lines().nth(18), Some("3 3"));
    let e = bpt_error(&teapot_with_line(19, "2 3"));
    assert_eq!(e.line, Some(19));
    assert!(e.to_string().contains("`3 3`"));
}

#[test]
fn a_control_point_with_two_coordinates_names_its_line() {
    let e = bpt_error(&teapot_with_line(5, "1.4 0.0"));
    assert_eq!(e.line, Some(5));
    let e = bpt_error(&teapot_with_line(6, "1.4 x 2.4"));
    assert_eq!(e.line, Some(6));
}

#[test]
fn a_file_with_fewer_patches_than_it_announces_is_a_wrong_count() {
    let text = teapot_with_line(1, "33");
    let e = bpt_error(&text);
    assert_eq!(
        e.problem,
        Problem::WrongCount {
            what: "patches",
            expected: 33,
            found: 32
        }
    );
    assert_eq!(e.line, Some(text.lines().count() + 1)); // just past the end
}

#[test]
fn a_file_that_ends_inside_a_patch_is_a_wrong_count_of_control_points() {
    let text: String = TEAPOT_BPT
        .lines()
        .take(1 + 17 + 5)
        .collect::<Vec<_>>()
        .join("\n");
    let e = bpt_error(&text);
    assert_eq!(
        e.problem,
        Problem::WrongCount {
            what: "control points",
            expected: 16,
            found: 4
        }
    );
}

#[test]
fn text_after_the_announced_patches_is_an_error() {
    let e = bpt_error(&teapot_with_line(1, "31"));
    // Patch 32's `3 3` is the first line left over: 1 + 31·17 + 1.
    assert_eq!(e.line, Some(1 + 31 * 17 + 1));
}
