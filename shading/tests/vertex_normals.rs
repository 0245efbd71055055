//! Spheres with exact normals, and averaged vertex normals (Fig. 5.13a): the facts that hold for every mesh.

use glam::{Mat4, Quat, Vec3};
use proptest::prelude::*;
use shading::mesh::Mesh;
use shading::sphere::{icosphere, lat_long_sphere};
use shading::vertex_normals::{NormalWeighting, vertex_normals};
use std::collections::HashMap;

/// Every directed edge `(a, b)` of the triangles, with how often it occurs.
fn directed_edges(mesh: &Mesh) -> HashMap<(u32, u32), usize> {
    let mut edges = HashMap::new();
    for &[a, b, c] in &mesh.triangles {
        for edge in [(a, b), (b, c), (c, a)] {
            *edges.entry(edge).or_insert(0) += 1;
        }
    }
    edges
}

/// Closed and consistently wound: every edge is used once in each direction.
fn assert_closed_and_consistent(mesh: &Mesh) {
    let edges = directed_edges(mesh);
    for (&(a, b), &count) in &edges {
        assert_eq!(count, 1, "edge {a}-{b} used {count} times in one direction");
        assert_eq!(edges.get(&(b, a)), Some(&1), "edge {a}-{b} has no twin");
    }
}

fn spheres() -> Vec<(String, Mesh)> {
    let mut all = vec![];
    for (stacks, slices) in [(2, 3), (3, 4), (8, 16), (15, 7)] {
        all.push((
            format!("lat-long {stacks}x{slices}"),
            lat_long_sphere(stacks, slices),
        ));
    }
    for level in 0..4 {
        all.push((format!("icosphere {level}"), icosphere(level)));
    }
    all
}

#[test]
fn the_spheres_are_closed_and_wound_counter_clockwise_seen_from_outside() {
    for (name, sphere) in spheres() {
        assert_closed_and_consistent(&sphere);
        for t in 0..sphere.triangle_count() {
            let [a, b, c] = sphere.triangle_positions(t);
            let n = sphere.face_normal(t).expect(&name);
            assert!(n.dot(a + b + c) > 0.0, "{name}, triangle {t} faces inwards");
        }
        assert!(sphere.signed_volume() > 0.0, "{name}");
    }
}

#[test]
fn the_spheres_vertices_lie_on_the_unit_sphere_and_carry_their_exact_normals() {
    for (name, sphere) in spheres() {
        let normals = sphere.normals.as_ref().unwrap();
        for (p, n) in sphere.positions.iter().zip(normals) {
            assert!((p.length() - 1.0).abs() < 1e-6, "{name}: {p}");
            assert_eq!(p, n, "{name}");
        }
    }
}

#[test]
fn finer_spheres_enclose_a_volume_closer_to_four_thirds_pi() {
    let exact = 4.0 / 3.0 * std::f32::consts::PI;
    let errors: Vec<f32> = (0..5)
        .map(|l| exact - icosphere(l).signed_volume())
        .collect();
    assert!(
        errors.windows(2).all(|w| 0.0 < w[1] && w[1] < w[0]),
        "{errors:?}"
    );
    let errors: Vec<f32> = [4, 8, 16, 32]
        .map(|n| exact - lat_long_sphere(n, 2 * n).signed_volume())
        .to_vec();
    assert!(
        errors.windows(2).all(|w| 0.0 < w[1] && w[1] < w[0]),
        "{errors:?}"
    );
}

#[test]
fn on_a_regular_octahedron_every_weighting_gives_the_exact_normal() {
    // The lat-long sphere with 2 stacks and 4 slices is the octahedron: by symmetry all
    // three weightings average to the direction of the vertex.
    let octahedron = lat_long_sphere(2, 4);
    for weighting in NormalWeighting::ALL {
        for (k, n) in vertex_normals(&octahedron, weighting).iter().enumerate() {
            assert!(
                (*n - octahedron.positions[k]).length() < 1e-6,
                "{weighting:?} {k}: {n}"
            );
        }
    }
}

#[test]
fn splitting_a_face_changes_the_plain_average_but_not_the_angle_weighted_one() {
    // A vertex at the origin with two faces of different tilt: face A and face B.
    // Splitting face B in two (at the midpoint of its far edge) doubles its plain weight,
    // while the two halves' angles add up to the original angle.
    let positions = vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::new(-1.0, 0.0, 1.0)];
    let whole = Mesh::from_triangles(positions.clone(), vec![[0, 1, 2], [0, 2, 3]]);
    let mut split_positions = positions;
    split_positions.push((split_positions[2] + split_positions[3]) * 0.5);
    let split = Mesh::from_triangles(split_positions, vec![[0, 1, 2], [0, 2, 4], [0, 4, 3]]);
    let before = |w| vertex_normals(&whole, w)[0];
    let after = |w| vertex_normals(&split, w)[0];
    assert!((before(NormalWeighting::Angle) - after(NormalWeighting::Angle)).length() < 1e-6);
    assert!((before(NormalWeighting::Area) - after(NormalWeighting::Area)).length() < 1e-6);
    assert!((before(NormalWeighting::Plain) - after(NormalWeighting::Plain)).length() > 1e-2);
}

#[test]
fn a_vertex_that_no_face_touches_gets_the_zero_vector() {
    let mesh = Mesh::from_triangles(
        vec![Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z, 2.0 * Vec3::X],
        vec![[0, 1, 2], [0, 1, 4]], // the second has zero area
    );
    for weighting in NormalWeighting::ALL {
        let n = vertex_normals(&mesh, weighting);
        assert_eq!(n[3], Vec3::ZERO); // no face
        assert_eq!(n[4], Vec3::ZERO); // only a zero-area face
        assert_eq!(n[0], Vec3::Z);
    }
}

/// A rigid motion and an anisotropic scale: maps a convex mesh to a convex mesh.
fn affine() -> impl Strategy<Value = Mat4> {
    (
        prop::array::uniform3(0.2f32..3.0),
        prop::array::uniform4(-1.0f32..1.0),
        prop::array::uniform3(-5.0f32..5.0),
    )
        .prop_filter_map("a rotation needs a non-zero quaternion", |(s, q, t)| {
            let q = Quat::from_xyzw(q[0], q[1], q[2], q[3]);
            (q.length() > 0.1).then(|| {
                Mat4::from_scale_rotation_translation(
                    Vec3::from_array(s),
                    q.normalize(),
                    Vec3::from_array(t),
                )
            })
        })
}

fn weighting() -> impl Strategy<Value = NormalWeighting> {
    prop::sample::select(NormalWeighting::ALL.to_vec())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn on_a_closed_convex_mesh_the_vertex_normals_point_outward(
        m in affine(), w in weighting(), level in 0u32..3, lat_long in any::<bool>(),
    ) {
        let sphere = if lat_long { lat_long_sphere(3 + 2 * level, 4 + 3 * level) } else { icosphere(level) };
        // An ellipsoid, rotated and moved: still closed and convex.
        let mesh = sphere.transform(m);
        let centre = m.transform_point3(Vec3::ZERO);
        let normals = vertex_normals(&mesh, w);
        for (k, (p, n)) in mesh.positions.iter().zip(&normals).enumerate() {
            prop_assert!((n.length() - 1.0).abs() < 1e-5, "vertex {}: {}", k, n);
            prop_assert!(n.dot(*p - centre) > 0.0, "vertex {} at {} has normal {}", k, p, n);
        }
    }

    #[test]
    fn on_a_planar_mesh_the_vertex_normals_equal_the_plane_normal(
        m in affine(), w in weighting(),
        jitter in prop::collection::vec((-0.25f32..0.25, -0.25f32..0.25), 25),
    ) {
        // A 5 x 5 grid in the z = 0 plane, each vertex moved by less than a quarter of
        // the spacing (so no triangle flips), then moved onto some plane by m.
        let positions = (0..25)
            .map(|k| Vec3::new((k % 5) as f32 + jitter[k].0, (k / 5) as f32 + jitter[k].1, 0.0))
            .collect();
        let mut triangles = vec![];
        for i in 0..4u32 {
            for j in 0..4u32 {
                let a = 5 * j + i;
                triangles.push([a, a + 1, a + 6]);
                triangles.push([a, a + 6, a + 5]);
            }
        }
        let mesh = Mesh::from_triangles(positions, triangles).transform(m);
        let plane_normal = mesh.face_normal(0).unwrap();
        for n in vertex_normals(&mesh, w) {
            prop_assert!((n - plane_normal).length() < 1e-4, "{} vs {}", n, plane_normal);
        }
    }
}
