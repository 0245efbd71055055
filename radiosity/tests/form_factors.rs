//! The form-factor identities, the three methods against the closed forms, and where the hemicube fails, with numbers.

use glam::DVec3;
use proptest::prelude::*;
use radiosity::form_factor::analytic::{
    coaxial_disks, parallel_rectangles, perpendicular_rectangles, point_to_disk, point_to_polygon,
    point_to_polygon_unclipped, point_to_rectangle_corner, rectangles,
};
use radiosity::form_factor::hemicube::{Hemicube, points_over_patch};
use radiosity::form_factor::rays::RayScene;
use radiosity::form_factor::{Method, form_factor_matrix};
use radiosity::patch::Patch;
use std::f64::consts::PI;

fn patch(vertices: &[DVec3]) -> Patch {
    Patch::new(vertices.to_vec(), DVec3::splat(0.5), DVec3::ZERO)
}

/// The axis-aligned rectangle `[lo, hi]` (flat along `axis`) facing `sign · axis`.
fn rect(axis: usize, sign: f64, lo: DVec3, hi: DVec3) -> Patch {
    let (p, q) = ((axis + 1) % 3, (axis + 2) % 3);
    let corner = |a: f64, b: f64| {
        let mut v = lo;
        v[p] = a;
        v[q] = b;
        v
    };
    let mut v = vec![
        corner(lo[p], lo[q]),
        corner(hi[p], lo[q]),
        corner(hi[p], hi[q]),
        corner(lo[p], hi[q]),
    ];
    if sign < 0.0 {
        v.reverse();
    }
    let r = patch(&v);
    assert!((r.normal()[axis] - sign).abs() < 1e-12);
    r
}

/// The unit cube's six faces, each cut into `n × n` squares, all facing inwards.
fn cube(n: usize) -> Vec<Patch> {
    let mut patches = Vec::new();
    for axis in 0..3 {
        for (plane, sign) in [(0.0, 1.0), (1.0, -1.0)] {
            let (p, q) = ((axis + 1) % 3, (axis + 2) % 3);
            for a in 0..n {
                for b in 0..n {
                    let (mut lo, mut hi) = (DVec3::splat(plane), DVec3::splat(plane));
                    lo[p] = a as f64 / n as f64;
                    hi[p] = (a + 1) as f64 / n as f64;
                    lo[q] = b as f64 / n as f64;
                    hi[q] = (b + 1) as f64 / n as f64;
                    patches.push(rect(axis, sign, lo, hi));
                }
            }
        }
    }
    patches
}

fn floor() -> Patch {
    rect(2, 1.0, DVec3::ZERO, DVec3::new(1.0, 1.0, 0.0))
}

fn ceiling(height: f64) -> Patch {
    rect(
        2,
        -1.0,
        DVec3::new(0.0, 0.0, height),
        DVec3::new(1.0, 1.0, height),
    )
}

/// The wall x = 0 of the unit cube, facing +x: it shares the edge x = z = 0 with the floor.
fn wall() -> Patch {
    rect(0, 1.0, DVec3::ZERO, DVec3::new(0.0, 1.0, 1.0))
}

// ---- The closed forms ----

#[test]
fn the_cube_opposite_face_and_four_adjacent_faces_sum_to_one() {
    let sum = parallel_rectangles(1.0, 1.0, 1.0) + 4.0 * perpendicular_rectangles(1.0, 1.0, 1.0);
    assert!((sum - 1.0).abs() < 1e-12, "{sum}");
    let general = rectangles(&floor(), &ceiling(1.0)) + 4.0 * rectangles(&floor(), &wall());
    assert!((general - 1.0).abs() < 1e-12, "{general}");
}

#[test]
fn a_spherical_octant_seen_from_its_apex_gives_a_quarter() {
    let f = point_to_polygon(DVec3::ZERO, DVec3::Z, &[DVec3::X, DVec3::Y, DVec3::Z]);
    assert!((f - 0.25).abs() < 1e-15, "{f}");
    // Either winding.
    let g = point_to_polygon(DVec3::ZERO, DVec3::Z, &[DVec3::Z, DVec3::Y, DVec3::X]);
    assert!((g - 0.25).abs() < 1e-15, "{g}");
}

#[test]
fn the_general_rectangle_formula_reproduces_c11_and_c14() {
    for c in [0.1, 0.5, 1.0, 2.0, 10.0] {
        let general = rectangles(&floor(), &ceiling(c));
        assert!(
            (general - parallel_rectangles(1.0, 1.0, c)).abs() < 1e-12,
            "c = {c}"
        );
    }
    // From A1 = w × l (the floor, width w along x) to A2 = h × l (the wall x = 0, height h).
    for (w, h) in [(1.0, 1.0), (1.0, 2.0), (2.0, 1.0), (0.3, 5.0)] {
        let a1 = rect(2, 1.0, DVec3::ZERO, DVec3::new(w, 1.0, 0.0));
        let a2 = rect(0, 1.0, DVec3::ZERO, DVec3::new(0.0, 1.0, h));
        let general = rectangles(&a1, &a2);
        let c14 = perpendicular_rectangles(w, h, 1.0);
        assert!((general - c14).abs() < 1e-12, "{w}x{h}: {general} vs {c14}");
    }
}

#[test]
fn reciprocity_holds_for_offset_rectangles_in_parallel_and_perpendicular_planes() {
    let a = rect(
        2,
        1.0,
        DVec3::new(0.2, -0.3, 0.0),
        DVec3::new(1.1, 0.4, 0.0),
    );
    let b = rect(
        2,
        -1.0,
        DVec3::new(0.7, 0.1, 0.8),
        DVec3::new(2.0, 1.5, 0.8),
    );
    let c = rect(
        0,
        -1.0,
        DVec3::new(3.0, -1.0, 0.5),
        DVec3::new(3.0, 2.0, 1.7),
    );
    for (p, q) in [(&a, &b), (&a, &c), (&b, &c)] {
        let (f_pq, f_qp) = (rectangles(p, q), rectangles(q, p));
        assert!(f_pq > 0.0);
        assert!(
            (p.area() * f_pq - q.area() * f_qp).abs() < 1e-14,
            "{f_pq} {f_qp}"
        );
    }
}

#[test]
fn form_factors_add_up_over_the_pieces_of_the_receiver() {
    // F from the floor to the whole wall = the sum over its four quarters.
    let whole = rectangles(&floor(), &wall());
    let mut parts = 0.0;
    for (y, z) in [(0.0, 0.0), (0.5, 0.0), (0.0, 0.5), (0.5, 0.5)] {
        let piece = rect(
            0,
            1.0,
            DVec3::new(0.0, y, z),
            DVec3::new(0.0, y + 0.5, z + 0.5),
        );
        parts += rectangles(&floor(), &piece);
    }
    assert!((whole - parts).abs() < 1e-13, "{whole} vs {parts}");
}

#[test]
fn rectangles_that_face_away_or_share_a_plane_exchange_nothing() {
    let behind = rect(
        2,
        1.0,
        DVec3::new(0.0, 0.0, -1.0),
        DVec3::new(1.0, 1.0, -1.0),
    );
    assert_eq!(rectangles(&floor(), &behind), 0.0);
    let same_way = rect(2, 1.0, DVec3::new(0.0, 0.0, 1.0), DVec3::new(1.0, 1.0, 1.0));
    assert_eq!(rectangles(&floor(), &same_way), 0.0);
    let beside = rect(2, 1.0, DVec3::new(1.0, 0.0, 0.0), DVec3::new(2.0, 1.0, 0.0));
    assert_eq!(rectangles(&floor(), &beside), 0.0);
    let outside_wall = rect(0, -1.0, DVec3::ZERO, DVec3::new(0.0, 1.0, 1.0));
    assert_eq!(rectangles(&floor(), &outside_wall), 0.0);
}

#[test]
fn the_exact_cube_matrix_is_closed_reciprocal_and_zero_on_the_diagonal() {
    let patches = cube(4);
    let f = form_factor_matrix(&patches, Method::Analytic);
    assert_eq!(f.n(), 96);
    for i in 0..f.n() {
        assert_eq!(f.get(i, i), 0.0);
        assert!(
            (f.row_sum(i) - 1.0).abs() < 1e-12,
            "row {i}: {}",
            f.row_sum(i)
        );
        for j in 0..f.n() {
            let (a_i, a_j) = (patches[i].area(), patches[j].area());
            assert!((a_i * f.get(i, j) - a_j * f.get(j, i)).abs() < 1e-15);
        }
    }
}

#[test]
fn the_exact_matrix_of_the_cube_cut_eight_ways_closes_to_1e_12() {
    let f = form_factor_matrix(&cube(8), Method::Analytic);
    let worst = (0..f.n())
        .map(|i| (f.row_sum(i) - 1.0).abs())
        .fold(0.0, f64::max);
    println!("cube(8): worst |row sum − 1| = {worst:e}");
    assert!(worst < 1e-12);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    #[test]
    fn random_axis_aligned_rectangles_are_reciprocal_and_between_zero_and_one(
        x in (-2.0..2.0f64, 0.1..2.0f64), y in (-2.0..2.0f64, 0.1..2.0f64),
        u in (-2.0..2.0f64, 0.1..2.0f64), v in (-2.0..2.0f64, 0.1..2.0f64),
        height in 0.05..3.0f64, perpendicular in any::<bool>(),
    ) {
        let a = rect(2, 1.0, DVec3::new(x.0, y.0, 0.0), DVec3::new(x.0 + x.1, y.0 + y.1, 0.0));
        let b = if perpendicular {
            // The plane x = u.0, facing −x, from height·0 to v.1 above the floor.
            rect(0, -1.0, DVec3::new(u.0, v.0, 0.0), DVec3::new(u.0, v.0 + v.1, height))
        } else {
            rect(2, -1.0, DVec3::new(u.0, v.0, height), DVec3::new(u.0 + u.1, v.0 + v.1, height))
        };
        let (f_ab, f_ba) = (rectangles(&a, &b), rectangles(&b, &a));
        prop_assert!((0.0..=1.0).contains(&f_ab) && (0.0..=1.0).contains(&f_ba));
        let (ab, ba) = (a.area() * f_ab, b.area() * f_ba);
        prop_assert!((ab - ba).abs() <= 1e-12 * ab.max(1e-3), "{} vs {}", ab, ba);
    }
}

#[test]
fn coaxial_disks_are_reciprocal_and_approach_the_point_formula_when_small() {
    let (r1, r2, h) = (1.0, 2.0, 1.5);
    let (f12, f21) = (coaxial_disks(r1, r2, h), coaxial_disks(r2, r1, h));
    assert!((r1 * r1 * f12 - r2 * r2 * f21).abs() < 1e-14);
    // A tiny emitter is a differential element.
    let tiny = coaxial_disks(1e-4, 1.0, 1.0);
    assert!((tiny - point_to_disk(1.0, 1.0)).abs() < 1e-8, "{tiny}");
}

/// A regular polygon of `sides` corners inscribed in the circle of radius `r` about `centre`, facing `facing` (±z).
fn disk(centre: DVec3, r: f64, sides: usize, facing: f64) -> Patch {
    let mut v: Vec<DVec3> = (0..sides)
        .map(|k| {
            let a = 2.0 * PI * k as f64 / sides as f64;
            centre + DVec3::new(r * a.cos(), r * a.sin(), 0.0)
        })
        .collect();
    if facing < 0.0 {
        v.reverse();
    }
    patch(&v)
}

#[test]
fn lamberts_formula_agrees_with_the_disk_and_the_corner_rectangle_formulas() {
    // An inscribed 1024-gon lacks a fraction ~ (2π²/3)/1024² ≈ 6e-6 of the disk's area.
    let polygon = disk(DVec3::new(0.0, 0.0, 1.0), 1.0, 1024, -1.0);
    let f = point_to_polygon(DVec3::ZERO, DVec3::Z, &polygon.vertices);
    assert!((f - point_to_disk(1.0, 1.0)).abs() < 1e-5, "{f}");
    // A unit square centred above the element is four 0.5 × 0.5 corner rectangles.
    let square = rect(
        2,
        -1.0,
        DVec3::new(-0.5, -0.5, 1.0),
        DVec3::new(0.5, 0.5, 1.0),
    );
    let lambert = point_to_polygon(DVec3::ZERO, DVec3::Z, &square.vertices);
    let corners = 4.0 * point_to_rectangle_corner(0.5, 0.5, 1.0);
    assert!((lambert - corners).abs() < 1e-14, "{lambert} vs {corners}");
}

#[test]
fn lamberts_formula_must_clip_a_polygon_at_the_horizon() {
    // The wall x = 1 from z = −0.5 to 1 seen from the origin facing +z: only its upper part counts.
    let straddling = rect(
        0,
        -1.0,
        DVec3::new(1.0, -0.5, -0.5),
        DVec3::new(1.0, 0.5, 1.0),
    );
    let upper = rect(
        0,
        -1.0,
        DVec3::new(1.0, -0.5, 0.0),
        DVec3::new(1.0, 0.5, 1.0),
    );
    let clipped = point_to_polygon(DVec3::ZERO, DVec3::Z, &straddling.vertices);
    let exact = point_to_polygon(DVec3::ZERO, DVec3::Z, &upper.vertices);
    assert!((clipped - exact).abs() < 1e-15);
    let unclipped = point_to_polygon_unclipped(DVec3::ZERO, DVec3::Z, &straddling.vertices);
    let low = 1.0 - unclipped / exact;
    println!("unclipped is {:.1} % low", 100.0 * low);
    assert!(low > 0.05, "{unclipped} vs {exact}");
}

// ---- The hemicube ----

#[test]
fn the_delta_form_factors_sum_to_more_than_one_at_low_resolution_and_converge_to_one() {
    let sums: Vec<f64> = [2, 4, 8, 16, 32, 64, 128, 256]
        .iter()
        .map(|&n| Hemicube::new(n).delta_sum())
        .collect();
    println!("delta sums at N = 2..256: {sums:?}");
    assert!((sums[0] - 8.0 / (2.25 * PI)).abs() < 1e-15); // 1.1318
    assert!(sums[0] > 1.13);
    for pair in sums.windows(2) {
        assert!(pair[0] > 1.0 && pair[1] > 1.0);
        // The midpoint rule's error falls as 1/N².
        let ratio = (pair[0] - 1.0) / (pair[1] - 1.0);
        assert!(ratio > 3.5, "{pair:?}");
    }
    assert!(sums[7] - 1.0 < 1e-5);
}

#[test]
fn the_hemicube_at_a_point_converges_to_lamberts_formula() {
    let square = rect(
        2,
        -1.0,
        DVec3::new(-0.5, -0.5, 1.0),
        DVec3::new(0.5, 0.5, 1.0),
    );
    let exact = point_to_polygon(DVec3::ZERO, DVec3::Z, &square.vertices);
    let errors: Vec<f64> = [8, 32, 128]
        .iter()
        .map(|&n| {
            let f = Hemicube::new(n).from_point(
                DVec3::ZERO,
                DVec3::Z,
                std::slice::from_ref(&square),
                None,
            )[0];
            (f - exact).abs()
        })
        .collect();
    println!("point_square_1: exact {exact}, errors at N = 8, 32, 128: {errors:?}");
    assert!(errors[2] < 2e-4);
    assert!(errors[2] < errors[0]);
}

#[test]
fn hemicube_rows_of_the_cube_almost_close_and_skip_the_patch_itself() {
    let patches = cube(2);
    let f = form_factor_matrix(&patches, Method::Hemicube { resolution: 64 });
    let exact = form_factor_matrix(&patches, Method::Analytic);
    let mut worst: f64 = 0.0;
    for i in 0..f.n() {
        assert_eq!(f.get(i, i), 0.0);
        // The rows sum to the delta sum (every pixel sees a patch), not to 1.
        assert!((f.row_sum(i) - Hemicube::new(64).delta_sum()).abs() < 1e-9);
        for j in 0..f.n() {
            worst = worst.max((f.get(i, j) - exact.get(i, j)).abs());
        }
    }
    println!("cube(2), N = 64: worst |F − F_exact| = {worst}");
    assert!(worst < 0.05);
}

#[test]
fn taking_the_centre_for_the_whole_patch_is_wrong_for_near_large_patches() {
    // Two unit squares sharing an edge: 5 % low.
    let exact = rectangles(&floor(), &wall()); // 0.2000
    let centre = point_to_polygon(DVec3::new(0.5, 0.5, 0.0), DVec3::Z, &wall().vertices);
    let hemicube = Hemicube::new(256).patch_row(&[floor(), wall()], 0)[1];
    println!(
        "adjacent squares: exact {exact}, at the centre {centre}, hemicube N = 256: {hemicube}"
    );
    // The hemicube converges to the centre's value, not to the patches'.
    assert!((hemicube - centre).abs() < 1e-3);
    assert!((exact - hemicube) / exact > 0.04);
    // A low strip (1 × 0.1) along the floor's edge: the centre sees it at a grazing angle.
    let strip = rect(0, 1.0, DVec3::ZERO, DVec3::new(0.0, 1.0, 0.1));
    let exact = rectangles(&floor(), &strip);
    let hemicube = Hemicube::new(256).patch_row(&[floor(), strip], 0)[1];
    println!("strip: exact {exact}, hemicube N = 256: {hemicube}");
    assert!((exact - hemicube) / exact > 0.5);
    // Parallel unit squares 0.1 apart: the centre sees more than the corners do.
    let exact = rectangles(&floor(), &ceiling(0.1));
    let hemicube = Hemicube::new(256).patch_row(&[floor(), ceiling(0.1)], 0)[1];
    println!("squares 0.1 apart: exact {exact}, hemicube N = 256: {hemicube}");
    assert!((hemicube - exact) / exact > 0.1);
}

#[test]
fn the_centre_hemicube_stalls_where_hemicubes_over_the_patch_converge() {
    // The failure and its remedy side by side, on the two configurations where the centre is
    // worst: parallel unit squares 0.1 apart, and a 2 × 1 floor to the 1 × 1 wall on its short
    // edge. The centre hemicube's error does not fall with N; k × k hemicubes over the patch,
    // their delta form factors averaged, converge as k and N grow.
    let parallel = vec![floor(), ceiling(0.1)];
    let perpendicular = vec![rect(2, 1.0, DVec3::ZERO, DVec3::new(2.0, 1.0, 0.0)), wall()];
    let cases = [
        (
            "parallel_squares_0.1",
            parallel,
            parallel_rectangles(1.0, 1.0, 0.1),
        ),
        (
            "perpendicular_2x1",
            perpendicular,
            perpendicular_rectangles(2.0, 1.0, 1.0),
        ),
    ];
    for (name, scene, exact) in cases {
        let error = |f: f64| (f - exact).abs() / exact;
        let centre = [32, 64, 128].map(|n| error(Hemicube::new(n).patch_row(&scene, 0)[1]));
        let over_patch = [(2, 32), (4, 64), (8, 128)]
            .map(|(k, n)| error(Hemicube::new(n).patch_row_k(&scene, 0, k)[1]));
        println!(
            "{name}: F = {exact:.5}; centre hemicube at N = 32, 64, 128: {centre:.4?}; \
             k × k hemicubes at (k, N) = (2, 32), (4, 64), (8, 128): {over_patch:.4?}"
        );
        // The failure: above 15 % at every N, and N = 128 no better than N = 32 by 1 %.
        assert!(centre.iter().all(|&e| e > 0.15), "{name}: {centre:?}");
        assert!((centre[0] - centre[2]).abs() < 0.01, "{name}: {centre:?}");
        // The remedy: the error falls with k and N, to 2 % or less.
        assert!(
            over_patch[0] > over_patch[1] && over_patch[1] > over_patch[2],
            "{name}: {over_patch:?}"
        );
        assert!(over_patch[2] <= 0.02, "{name}: {over_patch:?}");
    }
}

#[test]
fn the_points_over_a_patch_tile_it_with_weights_that_sum_to_one() {
    // A unit square: the k² cell centres, equal weights.
    let points = points_over_patch(&floor(), 4);
    assert_eq!(points.len(), 16);
    for p in &points {
        assert!((p.weight - 1.0 / 16.0).abs() < 1e-15);
        let cell = (p.point * 8.0 - DVec3::new(1.0, 1.0, 0.0)) / 2.0; // (2a + 1)/8 → a
        assert!((cell - cell.round()).length() < 1e-12, "{}", p.point);
    }
    // A disk (a 64-gon): the cells that cover it, weighted by the part inside, centroid at its centre.
    let d = disk(DVec3::ZERO, 1.0, 64, 1.0);
    let points = points_over_patch(&d, 8);
    assert!(points.len() < 64 && points.len() > 40);
    let total: f64 = points.iter().map(|p| p.weight).sum();
    assert!((total - 1.0).abs() < 1e-12);
    let centroid: DVec3 = points.iter().map(|p| p.point * p.weight).sum();
    assert!(centroid.length() < 1e-12);
    assert!(
        points
            .iter()
            .all(|p| p.point.z == 0.0 && p.point.length() < 1.0)
    );
}

#[test]
fn a_small_distant_patch_vanishes_between_pixel_centres_or_counts_several_times_too_much() {
    let n = 16;
    let pixel = 2.0 / n as f64; // on the top face, at distance 1
    let distance = 10.0;
    let small = |width: f64| {
        let h = width / 2.0;
        rect(
            2,
            -1.0,
            DVec3::new(-h, -h, distance),
            DVec3::new(h, h, distance),
        )
    };
    let hemicube = Hemicube::new(n);
    // Half a pixel wide, centred on a pixel corner: it covers no pixel centre.
    let tiny = small(0.5 * pixel * distance);
    let exact = point_to_polygon(DVec3::ZERO, DVec3::Z, &tiny.vertices);
    let seen = hemicube.from_point(DVec3::ZERO, DVec3::Z, &[tiny], None)[0];
    println!("half a pixel: exact {exact}, hemicube {seen}");
    assert!(exact > 1e-3);
    assert_eq!(seen, 0.0);
    // 1.1 pixels wide: it covers four pixel centres, 4 ΔA for an area of 1.21 ΔA.
    let bigger = small(1.1 * pixel * distance);
    let exact = point_to_polygon(DVec3::ZERO, DVec3::Z, &bigger.vertices);
    let seen = hemicube.from_point(DVec3::ZERO, DVec3::Z, &[bigger], None)[0];
    println!(
        "1.1 pixels: exact {exact}, hemicube {seen}, ratio {}",
        seen / exact
    );
    assert!(seen / exact > 3.0);
}

#[test]
fn an_occluder_above_the_centre_hides_a_patch_it_barely_shades() {
    // A 0.1 × 0.1 square 0.02 above the floor's centre, facing down.
    let occluder = rect(
        2,
        -1.0,
        DVec3::new(0.45, 0.45, 0.02),
        DVec3::new(0.55, 0.55, 0.02),
    );
    let scene = [floor(), ceiling(1.0), occluder];
    let hemicube = Hemicube::new(64).patch_row(&scene, 0)[1];
    let rays = RayScene::new(&scene).shoot_row(0, 100_000, 3)[1];
    let free = rectangles(&floor(), &ceiling(1.0));
    // The remedy: hemicubes over the whole floor see past the occluder from their other points.
    let over_patch = Hemicube::new(64).patch_row_k(&scene, 0, 4)[1];
    println!(
        "unoccluded {free}, rays {rays}, centre hemicube {hemicube}, 4 × 4 hemicubes {over_patch}"
    );
    assert_eq!(hemicube, 0.0);
    assert!(
        (over_patch - rays).abs() < 0.02,
        "{over_patch} against {rays}"
    );
    // The occluder takes at most its own form factor from the floor (≲ 0.01).
    assert!(rays > free - 0.015 && rays < free, "{rays}");
}

// ---- Ray sampling ----

#[test]
fn ray_shooting_closes_every_row_of_the_cube_and_agrees_with_the_closed_forms() {
    let patches = cube(2);
    let rays = 20_000;
    let f = form_factor_matrix(
        &patches,
        Method::Rays {
            rays_per_patch: rays,
            seed: 7,
        },
    );
    let exact = form_factor_matrix(&patches, Method::Analytic);
    let mut worst_sigmas: f64 = 0.0;
    for i in 0..f.n() {
        assert!(
            (f.row_sum(i) - 1.0).abs() < 1e-9,
            "row {i}: {}",
            f.row_sum(i)
        );
        assert_eq!(f.get(i, i), 0.0);
        for j in 0..f.n() {
            let e = exact.get(i, j);
            let sigma = (e * (1.0 - e) / rays as f64).sqrt().max(1e-9);
            worst_sigmas = worst_sigmas.max((f.get(i, j) - e).abs() / sigma);
        }
    }
    println!("cube(2) by rays: worst error {worst_sigmas} σ");
    // 24 × 24 entries; stratification makes the error smaller than binomial.
    assert!(worst_sigmas < 5.0);
}

#[test]
fn rays_from_a_point_agree_with_the_disk_formula_within_their_noise() {
    let rays = 50_000;
    for h in [0.5, 1.0, 2.0] {
        let polygon = disk(DVec3::new(0.0, 0.0, h), 1.0, 1024, -1.0);
        let f = RayScene::new(std::slice::from_ref(&polygon)).shoot_from_point(
            DVec3::ZERO,
            DVec3::Z,
            rays,
            9,
        )[0];
        let exact = point_to_disk(1.0, h);
        let sigma = (exact * (1.0 - exact) / rays as f64).sqrt();
        assert!((f - exact).abs() < 5.0 * sigma, "h = {h}: {f} vs {exact}");
    }
}

#[test]
fn ray_shooting_is_deterministic_for_a_seed() {
    let scene = RayScene::new(&[floor(), wall()]);
    assert_eq!(scene.shoot_row(0, 1000, 5), scene.shoot_row(0, 1000, 5));
    assert_ne!(scene.shoot_row(0, 1000, 5), scene.shoot_row(0, 1000, 6));
}

#[test]
fn ray_shooting_is_reciprocal_within_its_error() {
    let a = rect(2, 1.0, DVec3::ZERO, DVec3::new(2.0, 1.0, 0.0));
    let b = rect(0, 1.0, DVec3::ZERO, DVec3::new(0.0, 1.0, 1.0));
    let scene = RayScene::new(&[a.clone(), b.clone()]);
    let rays = 40_000;
    let (f_ab, f_ba) = (
        scene.shoot_row(0, rays, 1)[1],
        scene.shoot_row(1, rays, 2)[0],
    );
    let exact = rectangles(&a, &b);
    let sigma = (exact / rays as f64).sqrt();
    assert!((a.area() * f_ab - b.area() * f_ba).abs() < 5.0 * 2.0 * sigma * a.area());
}

#[test]
fn point_pairs_are_accurate_far_apart_and_erratic_for_adjacent_patches() {
    let samples = 4096;
    let spread = |scene: &RayScene, exact: f64| {
        let errors: Vec<f64> = (0..8)
            .map(|seed| (scene.point_pairs(0, 1, samples, seed) - exact).abs() / exact)
            .collect();
        errors.iter().cloned().fold(0.0, f64::max)
    };
    let far = RayScene::new(&[floor(), ceiling(2.0)]);
    let far_error = spread(&far, rectangles(&floor(), &ceiling(2.0)));
    let near = RayScene::new(&[floor(), wall()]);
    let near_error = spread(&near, rectangles(&floor(), &wall()));
    let shoot_error = (0..8)
        .map(|seed| (near.shoot_row(0, samples, seed)[1] - 0.2000437760754).abs() / 0.2)
        .fold(0.0, f64::max);
    println!(
        "worst relative error of 8 seeds, {samples} samples: point pairs far {far_error}, adjacent {near_error}; shooting adjacent {shoot_error}"
    );
    assert!(far_error < 0.01);
    assert!(near_error > 3.0 * far_error);
    assert!(near_error > 2.0 * shoot_error);
}
