//! Where the shading methods fail, each a test: the naive method failing and the remedy passing.
//!
//! 1. **The lost highlight.** Gouraud shading evaluates the lighting model
//!    only at the vertices, so a highlight whose peak falls inside a large
//!    triangle, far from every vertex, is lost; Phong shading evaluates it at
//!    every pixel and keeps it. Shown on a coarse sphere and on a flat square,
//!    each against the exact peak worked out by hand.
//! 2. **Mach bands.** On a faceted cylinder, flat shading's intensity jumps
//!    at every edge; Gouraud's is continuous but its slope jumps; Phong
//!    shading's slope jumps much less where the surface faces the viewer.
//! 3. **Where the three must agree.** On one planar triangle lit by a
//!    directional light with a view-independent model (ambient + Lambert) the
//!    intensity is the same at every point, and flat, Gouraud and Phong give
//!    the same image; with a highlight and a near viewer they do not, and
//!    only Phong shading is still exact.
//!
//! Every number quoted was measured by these tests (the renders are
//! deterministic); each tolerance says how far a number may move from the
//! measured one before the claim it supports is in doubt. Everything is grey
//! (white lights, white material), so the red channel stands for all three.

use glam::{Mat4, Quat, Vec3};
use lighting::{Color, Light, LightingModel, Material};
use shading::camera::{Camera, Viewport, transform_point};
use shading::mesh::Mesh;
use shading::raster::FrameBuffer;
use shading::shade::{Scene, ShadingMode, render};
use shading::sphere::icosphere;
use std::f32::consts::{PI, TAU};

/// Renders `scene` with `mode` into a fresh black `width × height` image.
fn draw(
    scene: &Scene,
    camera: &Camera,
    mode: ShadingMode,
    width: u32,
    height: u32,
) -> FrameBuffer<Color> {
    let mut image = FrameBuffer::new(width, height, Color::ZERO);
    render(scene, camera, mode, &mut image);
    image
}

/// The brightest pixel's value (red channel) and its column and row.
fn peak(image: &FrameBuffer<Color>) -> (f32, u32, u32) {
    let mut best = (f32::MIN, 0, 0);
    for y in 0..image.height() {
        for x in 0..image.width() {
            let v = image.pixel(x, y).x;
            if v > best.0 {
                best = (v, x, y);
            }
        }
    }
    best
}

/// The number of pixels brighter than `level` (red channel).
fn pixels_above(image: &[Color], level: f32) -> usize {
    image.iter().filter(|c| c.x > level).count()
}

/// A shiny grey material whose terms add up to 1 at a mirror point lit head-on:
/// `K_a·I_a + K_d·(N·L) + K_s·(R·V)^n = 0.1 + 0.6·1 + 0.3·1`.
const SHINY: Material = Material {
    color: Color::ONE,
    k_a: 0.1,
    k_d: 0.6,
    k_s: 0.3,
    shininess: 50.0,
    k_r: 0.0,
    k_t: 0.0,
    eta: 1.0,
};

/// The exact peak of [`SHINY`] under white lights, where N·L = R·V = 1.
const EXACT_PEAK: f32 = 0.1 + 0.6 + 0.3;

/// Where the unit sphere at the origin is hit by the ray from `origin` along unit `direction`.
fn hit_unit_sphere(origin: Vec3, direction: Vec3) -> Option<Vec3> {
    // |o + t·d|² = 1: t² + 2(o·d)t + |o|² − 1 = 0, the nearer root.
    let b = origin.dot(direction);
    let disc = b * b - (origin.length_squared() - 1.0);
    (disc >= 0.0).then(|| origin + (-b - disc.sqrt()) * direction)
}

/// The exact image of the unit sphere: a ray through each pixel centre, lit with the true normal.
fn exact_sphere(scene: &Scene, camera: &Camera, size: u32) -> Vec<Color> {
    let viewport = Viewport::new(size, size);
    let mut image = Vec::new();
    for y in 0..size {
        for x in 0..size {
            let d = camera.direction_through(viewport, Viewport::pixel_centre(x, y));
            image.push(match hit_unit_sphere(camera.look_from, d) {
                Some(p) => scene.illuminate(p, p, camera.look_from),
                None => Color::ZERO,
            });
        }
    }
    image
}

/// The level-1 icosphere (80 triangles), turned so that its triangle 3 (the
/// middle one of the four that split the icosahedron's first face, an
/// equilateral triangle) has its centroid on the +z axis: the point of the
/// true sphere nearest the eye, where the highlight peaks, is then straight
/// behind the middle of that triangle.
fn icosphere_with_a_face_towards_z() -> Mesh {
    let mesh = icosphere(1);
    let [a, b, c] = mesh.triangle_positions(3);
    let centroid = ((a + b + c) / 3.0).normalize();
    mesh.transform(Mat4::from_quat(Quat::from_rotation_arc(centroid, Vec3::Z)))
}

/// The lost highlight, on a sphere.
///
/// Scene: the 80-triangle icosphere with its *exact* vertex normals, one
/// equilateral face centred on the +z axis; the eye at (0, 0, 5) looking at
/// the centre, 30° field of view, 129 × 129 pixels (odd, so a pixel centre
/// sits on the axis); a white directional light from +z, straight behind
/// the eye; [`SHINY`] with a white ambient light. On the true unit sphere the
/// point (0, 0, 1) has N = L = V = +z, so N·L = 1 and R·V = 1 there, both
/// at their maximum: the brightest point of the exact image is
/// `K_a + K_d + K_s = 1.0`, at the centre pixel.
///
/// - **Phong shading** keeps it: the centre pixel sees the face's centroid,
///   where the interpolated normal is the mean of the three vertex normals,
///   +z, and L and V are +z too. Measured: 1.000000 at pixel (64, 64).
/// - **Gouraud** loses it: the three vertex normals are 20.9° from +z (R is
///   then 42° from V, and cos⁵⁰ 42° ≈ 4e-7), so the vertices carry only
///   `0.1 + 0.6·cos 20.9° = 0.6606`, and an interpolated value is never
///   brighter than its brightest vertex. Measured peak: 0.6605, a third
///   below the exact 1.0.
/// - **Flat shading** happens to hit the peak's value, because this face
///   looks straight at the eye and the light, but paints the whole face with
///   it: 580 pixels above 0.9, where the exact image has 37.
///
/// Phong shading's highlight has 29 pixels above 0.9, a little smaller than
/// the exact 37: across the flat face the interpolated normal turns by
/// about ρ/cos 20.9° for an offset ρ from the centroid, 9% faster than the
/// true sphere's normal at the same pixel, so the area above any level is
/// about 1.09² ≈ 1.2 times smaller. The peak itself is exact.
#[test]
fn gouraud_loses_a_highlight_inside_a_large_triangle_that_phong_shading_keeps() {
    let mesh = icosphere_with_a_face_towards_z();
    let lights = [Light::Directional {
        to_light: Vec3::Z,
        intensity: Color::ONE,
    }];
    let scene = Scene {
        mesh: &mesh,
        material: SHINY,
        model: LightingModel::Phong,
        ambient_light: Color::ONE,
        lights: &lights,
    };
    let camera = Camera {
        vfov: 30.0,
        aspect: 1.0,
        ..Camera::default()
    };
    let size = 129;
    let exact = exact_sphere(&scene, &camera, size);
    let exact_centre = exact[(size * (size / 2) + size / 2) as usize].x;
    assert!((exact_centre - EXACT_PEAK).abs() < 1e-6, "{exact_centre}");

    let phong = draw(&scene, &camera, ShadingMode::Phong, size, size);
    let (phong_peak, x, y) = peak(&phong);
    assert!(
        (phong_peak - EXACT_PEAK).abs() < 1e-5,
        "Phong: {phong_peak}"
    );
    assert_eq!((x, y), (size / 2, size / 2), "Phong's peak is on the axis");

    let gouraud = draw(&scene, &camera, ShadingMode::Gouraud, size, size);
    let (gouraud_peak, ..) = peak(&gouraud);
    let vertex = 0.1 + 0.6 * 20.905f32.to_radians().cos();
    assert!(
        (gouraud_peak - vertex).abs() < 1e-3,
        "Gouraud: {gouraud_peak}"
    );
    assert!(EXACT_PEAK - gouraud_peak > 0.33, "Gouraud loses a third");

    let flat = draw(&scene, &camera, ShadingMode::Flat, size, size);
    let exact_bright = pixels_above(&exact, 0.9);
    let phong_bright = pixels_above(phong.pixels(), 0.9);
    let flat_bright = pixels_above(flat.pixels(), 0.9);
    assert_eq!(pixels_above(gouraud.pixels(), 0.9), 0);
    assert!(
        (7 * exact_bright / 10..=exact_bright).contains(&phong_bright),
        "highlight area: Phong {phong_bright}, exact {exact_bright}"
    );
    assert!(
        flat_bright > 10 * exact_bright,
        "flat {flat_bright} against exact {exact_bright}"
    );
}

/// The lost highlight, on a plane: a square of two triangles.
///
/// Scene: the square `[−1, 1]² × {0}` (normal +z at every vertex), split
/// along its diagonal from (−1, −1) to (1, 1); the eye 1.5 above the point
/// F = (0.4, −0.4, 0), looking straight down at it with a 60° field of
/// view, 129 × 129 pixels; a white point light *at* the eye. At F the light
/// and the eye are both straight up, N·L = 1 and R·V = 1: the exact peak is
/// again `K_a + K_d + K_s = 1.0`, at F, which is 0.57 from the diagonal and
/// 0.6 from the nearest sides, far from every vertex.
///
/// Every normal of the square is the same; the highlight comes only from
/// how L and V turn across it, which Phong shading gets right because it
/// lights each pixel at its own interpolated position. Measured: Phong's
/// peak 1.000000 at the centre pixel; Gouraud's 0.6213, at the corner
/// (1, −1) nearest F (the brightest vertex: `0.1 + 0.6·cos 29.5°`).
#[test]
fn gouraud_loses_a_highlight_in_the_middle_of_a_flat_square_that_phong_shading_keeps() {
    let positions = vec![
        Vec3::new(-1.0, -1.0, 0.0),
        Vec3::new(1.0, -1.0, 0.0),
        Vec3::new(1.0, 1.0, 0.0),
        Vec3::new(-1.0, 1.0, 0.0),
    ];
    let mut mesh = Mesh::from_triangles(positions, vec![[0, 1, 2], [0, 2, 3]]);
    mesh.normals = Some(vec![Vec3::Z; 4]);
    let foot = Vec3::new(0.4, -0.4, 0.0);
    let eye = foot + Vec3::new(0.0, 0.0, 1.5);
    let lights = [Light::Point {
        position: eye,
        intensity: Color::ONE,
    }];
    let scene = Scene {
        mesh: &mesh,
        material: SHINY,
        model: LightingModel::Phong,
        ambient_light: Color::ONE,
        lights: &lights,
    };
    let camera = Camera {
        look_from: eye,
        look_at: foot,
        vfov: 60.0,
        aspect: 1.0,
        ..Camera::default()
    };
    let size = 129;
    let (phong, x, y) = peak(&draw(&scene, &camera, ShadingMode::Phong, size, size));
    assert!((phong - EXACT_PEAK).abs() < 1e-5, "Phong: {phong}");
    assert_eq!(
        (x, y),
        (size / 2, size / 2),
        "Phong's peak is below the eye"
    );

    let (gouraud, ..) = peak(&draw(&scene, &camera, ShadingMode::Gouraud, size, size));
    let nearest_corner = Vec3::new(1.0, -1.0, 0.0);
    let cos = (eye - nearest_corner).normalize().z;
    assert!(
        (gouraud - (0.1 + 0.6 * cos)).abs() < 1e-3,
        "Gouraud: {gouraud}"
    );
    assert!(EXACT_PEAK - gouraud > 0.35, "Gouraud loses over a third");
}

/// A cylinder of radius 1 around the y axis, `y ∈ [−1, 1]`, of `facets`
/// flat sides, with a vertical edge at longitude φ = 0 (facing +z), the
/// edges at `φ_s = 2πs/facets` and the exact normals `(sin φ, 0, cos φ)` at
/// their vertices; no caps.
fn cylinder(facets: u32) -> Mesh {
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    for s in 0..facets {
        let phi = TAU * s as f32 / facets as f32;
        let n = Vec3::new(phi.sin(), 0.0, phi.cos());
        positions.extend([n - Vec3::Y, n + Vec3::Y]);
        normals.extend([n, n]);
    }
    let bottom = |s: u32| 2 * (s % facets);
    let top = |s: u32| 2 * (s % facets) + 1;
    let triangles = (0..facets)
        .flat_map(|s| {
            [
                [bottom(s), bottom(s + 1), top(s + 1)],
                [bottom(s), top(s + 1), top(s)],
            ]
        })
        .collect();
    Mesh {
        positions,
        normals: Some(normals),
        uvs: None,
        triangles,
    }
}

/// What happens to the intensity `I` of a scan line where it crosses one edge.
///
/// The edge crosses the scan line at screen `x_e`, between the pixel
/// centres `k + 0.5 ≤ x_e < k + 1.5`; pixels `k − 1`, `k` lie on the facet
/// to its left and `k + 1`, `k + 2` on the facet to its right.
#[derive(Clone, Copy, Debug)]
struct EdgeCrossing {
    /// The edge's longitude φ_e in degrees (0 faces the eye).
    longitude: f32,
    /// The **jump** `|I[k+1] − I[k]|`: the change between the two pixels on
    /// either side. A smooth image changes here only by its slope (a
    /// hundredth or so); flat shading by the step between facets.
    jump: f32,
    /// The **bend** `|(I[k+2] − I[k+1]) − (I[k] − I[k−1])|`: how much the
    /// first difference (the discrete slope) changes across the edge. Zero for
    /// a straight line, small for a smooth curve, large at a kink.
    bend: f32,
}

/// The Mach-band scene: a 16-sided cylinder, lit from 20° right of the eye.
///
/// The cylinder of [`cylinder`] with its exact vertex normals; Lambert's
/// model (`K_a = 0.1` under white ambient light, `K_d = 0.9`) and one white
/// directional light at 20° to the right of the view direction, in the
/// horizontal plane; the eye at (0, 0, 6) looking at the axis with a
/// 4.4° vertical field of view, 200 × 40 pixels (the cylinder spans about
/// 170 of the 200 columns). The scan line is row 20. Returns the three
/// methods' scan lines and the exact cylinder's (a ray through each pixel
/// centre, lit with the true normal), and where the five edges at
/// φ ∈ {0°, ±22.5°, ±45°} cross the scan line (the next ones, at ±67.5°,
/// are too close to the silhouette to have two pixels on each side).
fn mach_band_scan_lines() -> ([Vec<f32>; 4], Vec<(f32, f32)>) {
    let facets = 16;
    let mesh = cylinder(facets);
    let alpha = 20f32.to_radians();
    let lights = [Light::Directional {
        to_light: Vec3::new(alpha.sin(), 0.0, alpha.cos()),
        intensity: Color::ONE,
    }];
    let scene = Scene {
        mesh: &mesh,
        material: Material {
            k_a: 0.1,
            k_d: 0.9,
            ..Material::default()
        },
        model: LightingModel::Lambert,
        ambient_light: Color::ONE,
        lights: &lights,
    };
    let (width, height) = (200, 40);
    let camera = Camera {
        look_from: Vec3::new(0.0, 0.0, 6.0),
        vfov: 4.4,
        aspect: width as f32 / height as f32,
        ..Camera::default()
    };
    let viewport = Viewport::new(width, height);
    let row = height / 2;
    let scan = |mode| {
        let image = draw(&scene, &camera, mode, width, height);
        (0..width)
            .map(|x| image.pixel(x, row).x)
            .collect::<Vec<f32>>()
    };
    let exact = (0..width)
        .map(|x| {
            // The ray o + t·d meets x² + z² = 1 where a·t² + 2b·t + c = 0.
            let o = camera.look_from;
            let d = camera.direction_through(viewport, Viewport::pixel_centre(x, row));
            let a = d.x * d.x + d.z * d.z;
            let b = o.x * d.x + o.z * d.z;
            let c = o.x * o.x + o.z * o.z - 1.0;
            let disc = b * b - a * c;
            if disc < 0.0 {
                return 0.0;
            }
            let p = o + (-b - disc.sqrt()) / a * d;
            scene.illuminate(p, Vec3::new(p.x, 0.0, p.z), o).x
        })
        .collect();
    // The camera looks horizontally with y up, so the vertical edges stay
    // vertical on the screen: one x per edge.
    let view_projection = camera.view_projection();
    let edges = (0..facets)
        .map(|s| {
            let phi = TAU * s as f32 / facets as f32;
            if phi > PI { phi - TAU } else { phi }
        })
        .filter(|phi| phi.abs() <= 45f32.to_radians() + 1e-4)
        .map(|phi| {
            let p = Vec3::new(phi.sin(), 0.0, phi.cos());
            let x = viewport.to_screen(transform_point(&view_projection, p)).x;
            (phi.to_degrees(), x)
        })
        .collect();
    let [flat, gouraud, phong] = ShadingMode::ALL.map(scan);
    ([flat, gouraud, phong, exact], edges)
}

/// The jump and the bend of scan line `i` at each edge.
fn crossings(i: &[f32], edges: &[(f32, f32)]) -> Vec<EdgeCrossing> {
    edges
        .iter()
        .map(|&(longitude, x)| {
            let k = (x - 0.5).floor() as usize;
            let (a, b, c, d) = (i[k - 1], i[k], i[k + 1], i[k + 2]);
            EdgeCrossing {
                longitude,
                jump: (c - b).abs(),
                bend: ((d - c) - (b - a)).abs(),
            }
        })
        .collect()
}

/// The largest `measure` over `crossings`.
fn largest(crossings: &[EdgeCrossing], measure: fn(&EdgeCrossing) -> f32) -> f32 {
    crossings.iter().map(measure).fold(0.0, f32::max)
}

/// Mach bands: flat shading's intensity jumps at the edges, Gouraud's does not.
///
/// The scene of [`mach_band_scan_lines`]; the largest [`EdgeCrossing::jump`]
/// over the five edges. Measured: flat 0.318 (at −45°, where neighbouring
/// facets differ most); Gouraud 0.021, Phong 0.018, and the exact cylinder
/// itself 0.014, which is just its slope there. Flat shading's step is 15
/// times the others'.
#[test]
fn flat_shading_jumps_at_every_edge_of_a_curved_surface_and_gouraud_does_not() {
    let ([flat, gouraud, phong, exact], edges) = mach_band_scan_lines();
    assert_eq!(edges.len(), 5);
    let jump = |i: &[f32]| largest(&crossings(i, &edges), |c| c.jump);
    let (flat, gouraud, phong, exact) = (jump(&flat), jump(&gouraud), jump(&phong), jump(&exact));
    assert!(flat > 0.3, "flat: {flat}");
    assert!((0.012..0.016).contains(&exact), "exact: {exact}");
    for (name, smooth) in [("Gouraud", gouraud), ("Phong", phong)] {
        assert!(smooth < 0.025, "{name}: {smooth}");
        assert!(flat > 12.0 * smooth, "flat {flat} against {name} {smooth}");
    }
}

/// Mach bands: Gouraud's slope bends at the edges, and Phong shading bends far less.
///
/// The scene of [`mach_band_scan_lines`]; the [`EdgeCrossing::bend`] at
/// each of the five edges. Measured (φ = 0°, 22.5°, 45°, −45°, −22.5°):
///
/// | | 0° | 22.5° | 45° | −45° | −22.5° | largest |
/// |---|---|---|---|---|---|---|
/// | Gouraud | 0.0033 | 0.0041 | 0.0102 | 0.0119 | 0.0047 | 0.0119 |
/// | Phong   | 0.0002 | 0.0003 | 0.0044 | 0.0083 | 0.0015 | 0.0083 |
/// | exact   | 0.0002 | 0.0002 | 0.0008 | 0.0010 | 0.0003 | 0.0010 |
///
/// Gouraud's largest bend is 12 times the exact cylinder's: the kinks of a
/// piecewise-linear intensity, which the eye sees as Mach bands. Phong
/// shading bends less at every edge, and on the three edges of the facets
/// that face the eye and the light (|φ| ≤ 22.5°, the bright middle) at most
/// a third as much (0.0015 against 0.0047; at 0° and 22.5° a fourteenth, as
/// smooth as the exact surface). It does not remove the bend at ±45°: there
/// neighbouring facets are foreshortened differently, so the interpolated
/// normal turns at a different rate on each facet's image, a kink in the
/// *normal*'s slope that interpolating normals cannot smooth (only more
/// facets shrink it).
#[test]
fn gouraud_shading_bends_at_every_edge_and_phong_shading_bends_far_less() {
    let ([_, gouraud, phong, exact], edges) = mach_band_scan_lines();
    let (gouraud, phong, exact) = (
        crossings(&gouraud, &edges),
        crossings(&phong, &edges),
        crossings(&exact, &edges),
    );
    let bend = |c: &EdgeCrossing| c.bend;
    assert!(largest(&exact, bend) < 0.0012);
    assert!(largest(&gouraud, bend) > 10.0 * largest(&exact, bend));
    for (g, p) in gouraud.iter().zip(&phong) {
        assert!(p.bend < g.bend, "{p:?} against Gouraud's {g:?}");
    }
    let facing = |crossings: &[EdgeCrossing]| -> Vec<EdgeCrossing> {
        crossings
            .iter()
            .copied()
            .filter(|c| c.longitude.abs() < 23.0)
            .collect()
    };
    let (gouraud_facing, phong_facing) = (
        largest(&facing(&gouraud), bend),
        largest(&facing(&phong), bend),
    );
    assert!(
        phong_facing < 0.35 * gouraud_facing,
        "facing the eye: Phong {phong_facing}, Gouraud {gouraud_facing}"
    );
}

/// One planar triangle lit by a directional light: where the three methods must agree.
///
/// With the same normal at every vertex (the face normal), a directional
/// light and a model that does not depend on the viewer (ambient +
/// Lambert), N·L is the same everywhere on the triangle: the exact image is
/// one constant, and flat (one value), Gouraud (three equal values
/// interpolated) and Phong shading (the same normal at every pixel) must
/// all produce it, on exactly the same pixels. Measured: 851 pixels of a
/// 64 × 64 image, largest difference 6e-8 (rounding).
///
/// Add a highlight (Phong's model) and the eye is near: V turns across the
/// triangle, the intensity is no longer constant, and they part. Measured
/// largest differences: flat–Gouraud 0.037, flat–Phong 0.030,
/// Gouraud–Phong 0.027. Phong shading is then the only one still exact: it
/// lights each pixel at the surface point it sees, which on a plane is
/// what a ray through the pixel centre hits (measured largest difference
/// from that exact image: 9e-6).
#[test]
fn flat_gouraud_and_phong_agree_on_a_planar_triangle_under_a_directional_light() {
    let positions = vec![
        Vec3::new(-1.0, -0.8, 0.3),
        Vec3::new(1.2, -0.5, -0.4),
        Vec3::new(0.1, 1.0, 0.0),
    ];
    let mut mesh = Mesh::from_triangles(positions, vec![[0, 1, 2]]);
    let n = mesh.face_normal(0).unwrap();
    mesh.normals = Some(vec![n; 3]);
    let lights = [Light::Directional {
        to_light: Vec3::new(0.3, 0.5, 1.0).normalize(),
        intensity: Color::ONE,
    }];
    let camera = Camera {
        look_from: Vec3::new(0.5, 0.3, 2.5),
        vfov: 60.0,
        aspect: 1.0,
        ..Camera::default()
    };
    let size = 64;
    let largest_difference = |a: &[Color], b: &[Color]| {
        a.iter()
            .zip(b)
            .map(|(p, q)| (*p - *q).abs().max_element())
            .fold(0.0, f32::max)
    };
    let scene = |model| Scene {
        mesh: &mesh,
        material: SHINY,
        model,
        ambient_light: Color::ONE,
        lights: &lights,
    };

    let lambert = scene(LightingModel::Lambert);
    let [flat, gouraud, phong] =
        ShadingMode::ALL.map(|mode| draw(&lambert, &camera, mode, size, size));
    assert_eq!(pixels_above(flat.pixels(), 0.0), 851);
    for (name, image) in [("Gouraud", &gouraud), ("Phong", &phong)] {
        let d = largest_difference(flat.pixels(), image.pixels());
        assert!(d < 1e-6, "flat and {name} differ by {d}");
    }

    let shiny = scene(LightingModel::Phong);
    let [flat, gouraud, phong] =
        ShadingMode::ALL.map(|mode| draw(&shiny, &camera, mode, size, size));
    for (names, a, b) in [
        ("flat–Gouraud", &flat, &gouraud),
        ("flat–Phong", &flat, &phong),
        ("Gouraud–Phong", &gouraud, &phong),
    ] {
        let d = largest_difference(a.pixels(), b.pixels());
        assert!(d > 0.02, "{names} differ by only {d}");
    }
    // The exact image: the ray through each covered pixel's centre meets the plane n·(p − a) = 0.
    let a = mesh.positions[0];
    let viewport = Viewport::new(size, size);
    let mut exact = Vec::new();
    for y in 0..size {
        for x in 0..size {
            if phong.depth_at(x, y) == 1.0 {
                exact.push(Color::ZERO);
                continue;
            }
            let o = camera.look_from;
            let d = camera.direction_through(viewport, Viewport::pixel_centre(x, y));
            let p = o + n.dot(a - o) / n.dot(d) * d;
            exact.push(shiny.illuminate(p, n, o));
        }
    }
    let d = largest_difference(phong.pixels(), &exact);
    assert!(
        d < 1e-4,
        "Phong shading differs from the exact plane by {d}"
    );
}
