//! The tessellated teapot: the benchmark's mesh, with normals that are unit, outward and defined even at the collapsed patch corners.

use glam::{DVec3, Vec3};
use shading::mesh::Mesh;
use shading::teapot::{BezierPatch, teapot, teapot_patches, y_up_to_z_up};
use std::sync::OnceLock;

/// The benchmark's mesh, tessellated once for all tests.
fn teapot16() -> &'static Mesh {
    static MESH: OnceLock<Mesh> = OnceLock::new();
    MESH.get_or_init(|| teapot(16))
}

/// The vertex range of patches `patches` in a mesh tessellated at `n`.
fn vertices_of(patches: std::ops::Range<usize>, n: usize) -> std::ops::Range<usize> {
    let per_patch = (n + 1) * (n + 1);
    patches.start * per_patch..patches.end * per_patch
}

#[test]
fn the_16x16_teapot_has_the_benchmarks_9248_vertices_and_16384_triangles() {
    let mesh = teapot16();
    assert_eq!(mesh.vertex_count(), 9248);
    assert_eq!(mesh.triangle_count(), 16384);
    assert_eq!(mesh.normals.as_ref().unwrap().len(), 9248);
    assert_eq!(mesh.uvs.as_ref().unwrap().len(), 9248);
}

#[test]
fn every_normal_is_unit_length_and_none_is_nan() {
    for n in [1, 3, 16] {
        let mesh = teapot(n);
        for (k, normal) in mesh.normals.as_ref().unwrap().iter().enumerate() {
            assert!(normal.is_finite(), "n = {n}, vertex {k}: {normal}");
            assert!(
                (normal.length() - 1.0).abs() < 1e-6,
                "n = {n}, vertex {k}: {normal}"
            );
        }
    }
}

#[test]
fn the_naive_normal_is_zero_at_the_lids_tip_and_the_limit_points_up() {
    let lid = teapot_patches()[20];
    // The failure: the whole edge u = 0 is one point, so S_v = 0 and S_u × S_v = 0.
    let naive = lid.s_u(0.0, 0.5).cross(lid.s_v(0.0, 0.5));
    assert_eq!(naive, DVec3::ZERO);
    assert!(naive.normalize().is_nan());
    // The remedy: the normal from just inside the patch.
    // 10⁻⁴ inside, the normal is tilted by about 10⁻⁴ radians (0.006°) from the exact +y.
    let n = lid.normal(0.0, 0.5).unwrap();
    assert!((n - DVec3::Y).length() < 1e-3, "{n}");
}

#[test]
fn the_lids_tip_has_normal_up_and_the_bottoms_centre_has_normal_down() {
    for n in [2, 5, 16] {
        let mesh = teapot(n);
        let normals = mesh.normals.as_ref().unwrap();
        let (mut tips, mut centres) = (0, 0);
        for (p, normal) in mesh.positions.iter().zip(normals) {
            if *p == Vec3::new(0.0, 3.15, 0.0) {
                tips += 1;
                assert!(
                    (*normal - Vec3::Y).length() < 1e-3,
                    "n = {n}: tip normal {normal}"
                );
            }
            if *p == Vec3::ZERO {
                centres += 1;
                assert!(
                    (*normal + Vec3::Y).length() < 1e-3,
                    "n = {n}: centre normal {normal}"
                );
            }
        }
        // Four patches meet at each, each with its whole collapsed edge of n + 1 vertices.
        assert_eq!(
            (tips, centres),
            (4 * (n as usize + 1), 4 * (n as usize + 1))
        );
    }
}

#[test]
fn the_normal_at_a_collapsed_edge_is_the_limit_of_the_normals_inside() {
    let patches = teapot_patches();
    for (k, u, v) in [
        (20, 0.0, 0.0),
        (20, 0.0, 0.7),
        (28, 0.0, 1.0),
        (29, 0.0, 0.25),
    ] {
        let patch: BezierPatch = patches[k];
        let at = patch.normal(u, v).unwrap();
        let near = patch.normal(u + 1e-3, v).unwrap();
        assert!(
            (at - near).length() < 1e-2,
            "patch {k} at ({u}, {v}): {at} vs {near}"
        );
    }
}

#[test]
fn the_patch_derivatives_match_finite_differences() {
    let h = 1e-6;
    for (k, patch) in teapot_patches().iter().enumerate() {
        for (u, v) in [(0.3, 0.6), (0.9, 0.1), (0.5, 0.5)] {
            let s_u = (patch.point(u + h, v) - patch.point(u - h, v)) / (2.0 * h);
            let s_v = (patch.point(u, v + h) - patch.point(u, v - h)) / (2.0 * h);
            assert!((patch.s_u(u, v) - s_u).length() < 1e-6, "patch {k}");
            assert!((patch.s_v(u, v) - s_v).length() < 1e-6, "patch {k}");
        }
    }
}

#[test]
fn the_bodys_normals_point_away_from_the_axis() {
    let mesh = teapot16();
    let normals = mesh.normals.as_ref().unwrap();
    // Patches 4-11 are the body, a surface of revolution about the y axis.
    for k in vertices_of(4..12, 16) {
        let p = mesh.positions[k];
        let from_axis = p - Vec3::new(0.0, p.y, 0.0);
        assert!(
            normals[k].dot(from_axis) > 0.0,
            "vertex {k} at {p}: {}",
            normals[k]
        );
    }
    // And over the whole teapot, most normals do (not all: the spout's and the
    // handle's insides face the body, the lid's and bottom's flat centres are horizontal).
    let outward = (0..mesh.vertex_count())
        .filter(|&k| {
            let p = mesh.positions[k];
            normals[k].dot(p - Vec3::new(0.0, p.y, 0.0)) > 0.0
        })
        .count();
    assert!(
        outward as f32 > 0.75 * mesh.vertex_count() as f32,
        "{outward}"
    );
}

#[test]
fn every_triangle_is_wound_the_way_its_vertex_normals_point() {
    let mesh = teapot16();
    let normals = mesh.normals.as_ref().unwrap();
    let mut degenerate = 0;
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let Some(face) = mesh.face_normal(t) else {
            degenerate += 1;
            continue;
        };
        let vertex_sum: Vec3 = tri.iter().map(|&i| normals[i as usize]).sum();
        assert!(
            face.dot(vertex_sum) > 0.0,
            "triangle {t}: face {face}, vertices {vertex_sum}"
        );
    }
    // The zero-area triangles along the collapsed edges are kept, as in the benchmark:
    // one per square on the 4 lid-tip and 4 bottom-centre patches' edge rows.
    assert_eq!(degenerate, 8 * 16);
    assert!(mesh.signed_volume() > 0.0);
}

#[test]
fn each_vertex_carries_its_patchs_u_v() {
    let mesh = teapot(4);
    let uvs = mesh.uvs.as_ref().unwrap();
    // Vertex (i, j) of patch k is k·25 + 5i + j, at u = i/4, v = j/4.
    assert_eq!(uvs[25 * 3 + 5 * 2 + 1], glam::Vec2::new(0.5, 0.25));
    let rim = teapot_patches()[0];
    assert_eq!(mesh.positions[0], rim.point(0.0, 0.0).as_vec3());
    assert_eq!(mesh.positions[24], rim.point(1.0, 1.0).as_vec3());
}

#[test]
// The literals are copied digit for digit from raster.md, so they can be searched for there.
#[allow(clippy::excessive_precision)]
fn the_16x16_teapot_reproduces_the_benchmarks_look_at_point_and_camera_distance() {
    // shared/bench/raster.md, steps 1-4, computed in the file's z-up frame at 640 x 480.
    let z_up: Vec<DVec3> = teapot16()
        .positions
        .iter()
        .map(|p| y_up_to_z_up(p.as_dvec3()))
        .collect();
    let lo = z_up.iter().fold(DVec3::INFINITY, |a, &p| a.min(p));
    let hi = z_up.iter().fold(DVec3::NEG_INFINITY, |a, &p| a.max(p));
    let c = (lo + hi) * 0.5;
    assert!(
        (c - DVec3::new(0.21675717830657959, 0.0, 1.5750000476837158)).length() < 1e-12,
        "{c}"
    );
    let o = DVec3::new(1.0, -2.0, 1.0).normalize();
    let f = -o;
    let r = f.cross(DVec3::Z).normalize();
    let v = r.cross(f);
    let t_f = 0.9 * 0.36397023426620236135;
    let aspect = 640.0 / 480.0;
    let d = z_up.iter().fold(0.0f64, |d, &p| {
        let q = p - c;
        d.max(q.dot(o) + q.dot(r).abs() / (t_f * aspect))
            .max(q.dot(o) + q.dot(v).abs() / t_f)
    });
    assert!((d - 8.2682014964073538).abs() < 1e-9, "D = {d:.17}");
}
