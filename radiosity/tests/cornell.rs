//! The Cornell box: its loader, its traps, and its radiosity solution.

use glam::DVec3;
use radiosity::cornell::{CORNELL_BOX_JSON, CornellBox, PatchMesh};
use radiosity::display::{RadiosityField, Shading, camera, render, vertex_radiosity};
use radiosity::form_factor::{Method, form_factor_matrix};
use radiosity::solve::{SolveOptions, gauss_seidel};
use radiosity::system::RadiositySystem;
use std::f64::consts::PI;

fn cornell() -> CornellBox {
    CornellBox::load().expect("the embedded Cornell box parses")
}

/// The centre of the box, inside every wall and outside both blocks.
const INSIDE: DVec3 = DVec3::new(278.0, 274.4, 279.6);

#[test]
fn the_box_has_five_walls_two_blocks_and_a_light() {
    let c = cornell();
    let names: Vec<&str> = c.surfaces.iter().map(|s| s.name.as_str()).collect();
    for name in [
        "floor",
        "ceiling",
        "back_wall",
        "left_wall",
        "right_wall",
        "short_block",
        "tall_block",
        "light",
    ] {
        assert!(names.contains(&name), "{name} is missing from {names:?}");
    }
    assert_eq!(names.len(), 8);
    assert_eq!(c.surface("short_block").unwrap().quads.len(), 5);
    assert_eq!(c.surface("tall_block").unwrap().quads.len(), 5);
    assert_eq!(c.surface("left_wall").unwrap().material, "red");
    assert_eq!(c.surface("right_wall").unwrap().material, "green");
}

#[test]
fn surface_areas_match_the_published_ones() {
    let c = cornell();
    // area_mm2 of the file; the ceiling loses the light's 130 × 105 mm.
    for (name, area) in [
        ("floor", 308231.0),
        ("back_wall", 303376.6),
        ("right_wall", 306889.0),
        ("left_wall", 306902.0),
        ("light", 13650.0),
        ("ceiling", 310915.2 - 13650.0),
        (
            "short_block",
            27633.0 + 27344.2 + 27610.3 + 27562.4 + 27199.0,
        ),
        (
            "tall_block",
            27626.5 + 54905.1 + 54688.5 + 55220.5 + 54589.8,
        ),
    ] {
        let got = c.surface(name).unwrap().area();
        assert!(
            (got - area).abs() < 1.0,
            "{name}: {got} mm² against the published {area} mm²"
        );
    }
}

#[test]
fn the_patches_tile_every_surface_without_gaps_or_overlaps() {
    let c = cornell();
    let mesh = c.mesh(120.0);
    for (s, surface) in c.surfaces.iter().enumerate() {
        let area: f64 = (0..mesh.patches.len())
            .filter(|&p| mesh.surface[p] == s)
            .map(|p| mesh.patches[p].area())
            .sum();
        // The red wall's bilinear surface is slightly curved: its pieces add
        // up to 0.8 mm² (3 ppm) more than its quad's vector area.
        assert!(
            (area - surface.area()).abs() < 1e-5 * surface.area(),
            "{}: patches cover {area}, the surface is {}",
            surface.name,
            surface.area()
        );
    }
}

#[test]
fn no_patch_side_is_longer_than_the_target_size() {
    let mesh = cornell().mesh(120.0);
    for p in &mesh.patches {
        for i in 0..4 {
            let side = (p.vertices[(i + 1) % 4] - p.vertices[i]).length();
            assert!(side <= 120.0 + 1e-9, "a side of {side} mm");
        }
    }
}

#[test]
fn walls_floor_ceiling_and_light_face_into_the_box_and_blocks_face_out() {
    let c = cornell();
    let mesh = c.mesh(120.0);
    for (p, patch) in mesh.patches.iter().enumerate() {
        let surface = &c.surfaces[mesh.surface[p]];
        let to_inside = (INSIDE - patch.centre()).dot(patch.normal());
        if surface.name.ends_with("block") {
            // Out of the block: away from the block's own centre.
            let quads = &surface.quads;
            let centre = quads.iter().flatten().sum::<DVec3>() / (4 * quads.len()) as f64;
            assert!(
                (patch.centre() - centre).dot(patch.normal()) > 0.0,
                "{} faces into itself",
                surface.name
            );
        } else {
            assert!(
                to_inside > 0.0,
                "a patch of {} faces out of the box",
                surface.name
            );
        }
    }
}

#[test]
fn plus_x_is_the_viewers_left_so_the_red_wall_is_on_the_left() {
    let c = cornell();
    let forward = c.camera.direction;
    let right = forward.cross(c.camera.up).normalize();
    let red = c.surface("left_wall").unwrap().quads[0][0];
    let green = c.surface("right_wall").unwrap().quads[0][0];
    assert!(right.dot(DVec3::X) < -0.999, "right is {right}");
    assert!((red - c.camera.position).dot(right) < 0.0);
    assert!((green - c.camera.position).dot(right) > 0.0);
    assert!((c.camera.vfov_deg - 39.3076).abs() < 1e-3);
}

#[test]
fn the_box_is_not_rectangular_and_the_patches_follow_its_shape() {
    let c = cornell();
    let floor = c.surface("floor").unwrap().quads[0];
    assert_eq!((floor[0] - floor[1]).length(), 552.8); // front
    assert_eq!((floor[3] - floor[2]).length(), 549.6); // back
    // The floor's patches along its left (x high) edge follow the slanted edge.
    let mesh = c.mesh(100.0);
    let max_x = mesh
        .patches_of(&c.surfaces, "floor")
        .iter()
        .flat_map(|&p| mesh.patches[p].vertices.clone())
        .filter(|v| (v.z - 559.2).abs() < 1e-9)
        .map(|v| v.x)
        .fold(f64::MIN, f64::max);
    assert!((max_x - 549.6).abs() < 1e-9);
}

#[test]
fn the_red_walls_patches_are_nearly_planar_although_its_quad_is_not() {
    let c = cornell();
    let quad = c.surface("left_wall").unwrap().quads[0];
    let out_of_plane = |q: &[DVec3]| {
        let n = (q[2] - q[0]).cross(q[3] - q[1]).normalize();
        let d: Vec<f64> = q.iter().map(|v| v.dot(n)).collect();
        d.iter().cloned().fold(f64::MIN, f64::max) - d.iter().cloned().fold(f64::MAX, f64::min)
    };
    // One corner is 3.2 mm off the plane of the other three: ±0.8 mm each
    // about the mean plane, a spread of 1.6 mm.
    assert!(
        (out_of_plane(&quad) - 1.6).abs() < 0.05,
        "the published quad is {} mm out of plane",
        out_of_plane(&quad)
    );
    let mesh = c.mesh(100.0);
    for p in mesh.patches_of(&c.surfaces, "left_wall") {
        let q = &mesh.patches[p].vertices;
        assert!(
            out_of_plane(q) < 0.2,
            "a patch is {} mm out of plane",
            out_of_plane(q)
        );
    }
}

#[test]
fn the_light_is_cut_out_of_the_ceiling_so_no_patch_overlaps_it() {
    let c = cornell();
    let mesh = c.mesh(60.0);
    for p in mesh.patches_of(&c.surfaces, "ceiling") {
        let centre = mesh.patches[p].centre();
        let inside_light = (213.0..343.0).contains(&centre.x) && (227.0..332.0).contains(&centre.z);
        assert!(
            !inside_light,
            "a ceiling patch at {centre} lies behind the light"
        );
    }
    let light = c.surface("light").unwrap();
    assert_eq!(light.reflectance, DVec3::ZERO);
    let pi_l = std::f64::consts::PI * c.light_radiance;
    assert!((light.emission - pi_l).length() < 1e-9);
    assert!((c.light_radiance.x - 20.790692).abs() < 1e-9);
}

#[test]
fn neighbouring_patches_of_one_surface_share_corners_and_different_surfaces_never_do() {
    let c = cornell();
    let mesh: PatchMesh = c.mesh(100.0);
    let mut owner = vec![usize::MAX; mesh.vertices.len()];
    let mut uses = vec![0; mesh.vertices.len()];
    for (p, corners) in mesh.corners.iter().enumerate() {
        for (k, &v) in corners.iter().enumerate() {
            assert!((mesh.vertices[v] - mesh.patches[p].vertices[k]).length() < 1e-9);
            assert!(owner[v] == usize::MAX || owner[v] == mesh.surface[p]);
            owner[v] = mesh.surface[p];
            uses[v] += 1;
        }
    }
    // An interior corner of the floor's grid is shared by four patches.
    assert_eq!(uses.iter().copied().max(), Some(4));
}

#[test]
fn the_solution_balances_energy_and_the_floor_is_redder_near_the_red_wall() {
    let c = cornell();
    let mesh = c.mesh(110.0);
    let patches = &mesh.patches;
    let system = RadiositySystem::from_patches(
        patches,
        form_factor_matrix(patches, Method::Hemicube { resolution: 128 }),
    );
    let f = system.form_factors();
    let options = SolveOptions {
        tolerance: 1e-7,
        ..SolveOptions::default()
    };
    let b = gauss_seidel(&system, &options).unwrap().radiosity;

    // Energy balance per channel. Each patch's equation holds:
    // B_i = E_i + ρ_i H_i with H_i = Σ_j F_ij B_j the light arriving. And
    // the power emitted, Σ A_i E_i, is what the surfaces absorb,
    // Σ (1 − ρ_i) A_i H_i, plus what escapes through the open front of the
    // box, Σ A_i B_i (1 − Σ_j F_ij).
    for ch in [0, 1, 2] {
        let (mut emitted, mut absorbed, mut escaped) = (0.0, 0.0, 0.0);
        for (i, p) in patches.iter().enumerate() {
            let h: f64 = (0..patches.len()).map(|j| f.get(i, j) * b[j][ch]).sum();
            emitted += p.area() * p.emission[ch];
            absorbed += p.area() * (1.0 - p.reflectance[ch]) * h;
            escaped += p.area() * b[i][ch] * (1.0 - f.row_sum(i));
            let balance = p.emission[ch] + p.reflectance[ch] * h - b[i][ch];
            assert!(balance.abs() < 1e-5, "patch {i} is off by {balance}");
        }
        // Exact with exact form factors; the hemicube's rows are estimates
        // and reciprocity holds only to their error. Measured at 110 mm
        // patches: 0.975 at N = 32, 0.994 at N = 128, 0.999 by 20 000 rays
        // per patch.
        let ratio = (absorbed + escaped) / emitted;
        println!(
            "channel {ch}: absorbed {absorbed:.4e} escaped {escaped:.4e} emitted {emitted:.4e}"
        );
        assert!(
            (ratio - 1.0).abs() < 0.01,
            "channel {ch}: (absorbed + escaped)/emitted = {ratio}"
        );
        assert!(escaped > 0.2 * emitted, "the open front lets light out");
    }

    // Colour bleeding: the floor's strips nearest each wall.
    let floor = mesh.patches_of(&c.surfaces, "floor");
    let redness = |near_red: bool| {
        let strip: Vec<usize> = floor
            .iter()
            .copied()
            .filter(|&p| {
                let x = patches[p].centre().x;
                if near_red { x > 440.0 } else { x < 110.0 }
            })
            .collect();
        let sum = strip.iter().map(|&p| b[p]).sum::<DVec3>();
        sum.x / sum.y
    };
    let (near_red, near_green) = (redness(true), redness(false));
    println!(
        "red/green on the floor: {near_red:.3} near the red wall, {near_green:.3} near the green wall"
    );
    // The lamp is orange, so R/G > 1 everywhere; measured (110 mm patches,
    // hemicube N = 128): R/G = 2.55 in the strip near the red wall against
    // 1.67 near the green wall, 1.5 times redder. (Direct light alone gives
    // the lamp's 1.93 on both sides: see fig5_38_colour_bleeding.)
    assert!(
        near_red > 1.3 * near_green,
        "R/G near the red wall {near_red}, near the green wall {near_green}"
    );
}

#[test]
fn the_rendered_image_shows_the_red_wall_on_the_left_and_the_green_wall_on_the_right() {
    let c = cornell();
    let mesh = c.mesh(200.0);
    // Each patch in its own reflectance: the walls' colours, nothing mirrored.
    let b: Vec<DVec3> = mesh.patches.iter().map(|p| p.reflectance * PI).collect();
    let image = render(&mesh, &b, Shading::Gouraud, &camera(&c, 1.0), 64, 64);
    let left = image.get_pixel(4, 32).0;
    let right = image.get_pixel(59, 32).0;
    assert!(left[0] > 4.0 * left[1], "left pixel {left:?} is not red");
    assert!(
        right[1] > 2.0 * right[0],
        "right pixel {right:?} is not green"
    );
}

#[test]
fn vertex_radiosities_are_area_weighted_means_that_skip_patches_under_the_blocks() {
    let c = cornell();
    let mesh = c.mesh(100.0);
    // Patches under the blocks are found, and only on the floor.
    let hidden: Vec<usize> = (0..mesh.patches.len())
        .filter(|&p| mesh.hidden[p])
        .collect();
    assert!(!hidden.is_empty());
    assert!(
        hidden
            .iter()
            .all(|&p| c.surfaces[mesh.surface[p]].name == "floor")
    );
    // A radiosity that grows with x averages, at an interior vertex, to the
    // area-weighted mean of its four patches.
    let b: Vec<DVec3> = mesh
        .patches
        .iter()
        .map(|p| DVec3::splat(p.centre().x))
        .collect();
    let at_vertex = vertex_radiosity(&mesh, &b);
    let back = mesh.patches_of(&c.surfaces, "back_wall");
    let v = mesh.corners[back[back.len() / 2]][2];
    let around: Vec<usize> = back
        .iter()
        .copied()
        .filter(|&p| mesh.corners[p].contains(&v))
        .collect();
    assert_eq!(around.len(), 4);
    let area: f64 = around.iter().map(|&p| mesh.patches[p].area()).sum();
    let mean: f64 = around
        .iter()
        .map(|&p| mesh.patches[p].area() * b[p].x)
        .sum::<f64>()
        / area;
    assert!((at_vertex[v].x - mean).abs() < 1e-9);
}

#[test]
fn the_radiosity_field_finds_every_patch_centre_and_interpolates_its_corners() {
    let c = cornell();
    let mesh = c.mesh(150.0);
    let b: Vec<DVec3> = (0..mesh.patches.len())
        .map(|p| DVec3::splat(p as f64))
        .collect();
    let field = RadiosityField::new(&mesh, &b);
    let at_vertex = vertex_radiosity(&mesh, &b);
    for (p, patch) in mesh.patches.iter().enumerate() {
        let l = field
            .radiance_at(patch.centre(), patch.normal(), 0.5)
            .unwrap_or_else(|| panic!("patch {p} is not found"));
        // The centre of a nearly parallelogram patch: the mean of its corners.
        let mean = mesh.corners[p].iter().map(|&v| at_vertex[v]).sum::<DVec3>() / 4.0 / PI;
        assert!(
            (l - mean).length() < 0.05 * mean.length() + 1e-9,
            "patch {p}: {l} against {mean}"
        );
    }
    // A point in mid-air is on no surface.
    assert_eq!(field.radiance_at(INSIDE, DVec3::Y, 0.5), None);
}

#[test]
fn a_file_without_a_field_is_refused_with_the_fields_name() {
    let text = CORNELL_BOX_JSON.replace("\"camera\"", "\"kamera\"");
    let error = CornellBox::parse(&text).unwrap_err();
    assert!(error.contains("camera"), "{error}");
    let error = CornellBox::parse("{\"surfaces\": [1, 2").unwrap_err();
    assert!(error.starts_with("JSON"), "{error}");
}

#[test]
fn a_light_below_the_ceiling_is_refused_rather_than_cut_out() {
    let text = CORNELL_BOX_JSON.replace("548.8,\n       227.0", "540.0,\n       227.0");
    assert_ne!(text, CORNELL_BOX_JSON);
    let error = CornellBox::parse(&text).unwrap_err();
    assert!(error.contains("one plane"), "{error}");
}
