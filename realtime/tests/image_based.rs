//! Image-based rendering (5.6.2): environment maps, cylindrical panoramas (Fig. 5.45) and view
//! interpolation, each against the true render, each with its failure and remedy.

use glam::Vec3;
use realtime::environment_map::{CubeMap, Environment, MapKind, SphereMap, compare, room};
use realtime::image_error::psnr;
use realtime::panorama::{
    HALL_NODES, Panorama, PanoramaSettings, Tour, ViewDirection, cylinder_coordinates, hall,
};
use realtime::view_interpolation::{
    blocks_room, camera_at, forward_warp, interpolate, interpolate_from_row, interpolate_middle,
};

// ---- environment maps ----

/// The view of the environment-map tests (small: the error is over the ball's pixels).
const MIRROR: (u32, u32) = (200, 150);

#[test]
fn a_cube_map_looked_up_at_its_centre_is_what_a_ray_from_the_centre_sees() {
    let scene = room(20.0);
    let cube = CubeMap::render(&scene, Vec3::ZERO, 128, 5.0, 80.0);
    let mut random = lighting::random::SplitMix64::new(3);
    let mut close = 0;
    let n = 400;
    for _ in 0..n {
        let d = Vec3::new(
            2.0 * random.next_f32() - 1.0,
            2.0 * random.next_f32() - 1.0,
            2.0 * random.next_f32() - 1.0,
        )
        .normalize();
        let traced = scene.trace(Vec3::ZERO, d, 1e-4);
        let looked_up = cube.look_up(d);
        close += ((traced - looked_up).abs().max_element() < 0.02) as usize;
    }
    // Off a checker edge or a box edge (where the bilinear look-up blends), they agree.
    assert!(close >= 9 * n / 10, "{close} of {n}");
}

#[test]
fn a_sphere_map_answers_like_the_cube_map_it_was_made_from_except_behind_the_ball() {
    let scene = room(20.0);
    let cube = CubeMap::render(&scene, Vec3::ZERO, 128, 5.0, 80.0);
    let view = Vec3::new(0.0, 0.0, -1.0);
    let sphere = SphereMap::from_cube_map(&cube, view, 512);
    let (mut front, mut front_close) = (0, 0);
    let mut random = lighting::random::SplitMix64::new(4);
    for _ in 0..400 {
        let d = Vec3::new(
            2.0 * random.next_f32() - 1.0,
            2.0 * random.next_f32() - 1.0,
            2.0 * random.next_f32() - 1.0,
        )
        .normalize();
        // Directions back towards the viewer are squeezed into the rim: test the others.
        if d.dot(view) < -0.5 {
            continue;
        }
        front += 1;
        let a = sphere.radiance(Vec3::ZERO, d);
        let b = cube.radiance(Vec3::ZERO, d);
        front_close += ((a - b).abs().max_element() < 0.05) as usize;
    }
    assert!(front_close >= 9 * front / 10, "{front_close} of {front}");
}

#[test]
fn a_far_environment_is_reflected_within_30_db_and_a_near_one_is_not_and_the_corrected_map_helps() {
    let (w, h) = MIRROR;
    let far = compare(300.0, MapKind::Cube, 256, w, h);
    assert!(far.psnr >= 30.0, "far: {:.2} dB", far.psnr);
    assert!(far.ball_pixels > 1000);
    // The failure: the map assumes the room infinitely far.
    let near = compare(3.0, MapKind::Cube, 256, w, h);
    assert!(near.psnr < 30.0, "near: {:.2} dB", near.psnr);
    // The remedy for a room: parallax correction against its walls.
    let corrected = compare(3.0, MapKind::LocalCube, 256, w, h);
    assert!(
        corrected.psnr > near.psnr + 3.0,
        "corrected {:.2} dB vs {:.2}",
        corrected.psnr,
        near.psnr
    );
}

#[test]
fn the_reflection_error_grows_as_the_room_comes_near() {
    let (w, h) = MIRROR;
    let psnrs: Vec<f64> = [3.0f32, 10.0, 100.0]
        .iter()
        .map(|&d| compare(d, MapKind::Cube, 128, w, h).psnr)
        .collect();
    assert!(psnrs[0] < psnrs[1] && psnrs[1] < psnrs[2], "{psnrs:?}");
}

// ---- panoramas ----

fn small_panorama(width: u32) -> Panorama {
    Panorama::render(
        &hall(),
        HALL_NODES[0],
        &PanoramaSettings {
            width,
            ..PanoramaSettings::default()
        },
    )
}

#[test]
fn each_texel_of_the_panorama_records_its_own_direction() {
    let p = small_panorama(256);
    assert_eq!(p.height, Panorama::height_for(256, p.y_max));
    for (u, v) in [(0u32, 0u32), (17, 40), (128, 41), (255, p.height - 1)] {
        let theta = std::f32::consts::TAU * (u as f32 + 0.5) / p.width as f32;
        let y = p.y_max * (1.0 - 2.0 * (v as f32 + 0.5) / p.height as f32);
        let d = Vec3::new(theta.sin(), y, -theta.cos());
        let (t, yy) = cylinder_coordinates(d);
        assert!((t - theta).abs() < 1e-4 && (yy - y).abs() < 1e-5);
        // The look-up at a texel's own direction is the texel.
        let value = p.look_up(d).unwrap();
        let texel = p.texels[(v * p.width + u) as usize];
        assert!(
            (value - texel).abs().max_element() < 1e-4,
            "{value} vs {texel}"
        );
    }
    // Nothing is recorded beyond the cylinder's top.
    assert!(p.look_up(Vec3::new(0.0, 2.0, -1.0)).is_none());
}

#[test]
fn clamping_keeps_every_ray_of_the_view_on_the_cylinder() {
    let p = small_panorama(256);
    let aspect = 4.0 / 3.0;
    let v = p.clamp(
        ViewDirection {
            pan: -1.0,
            tilt: 1.2,
            vfov: 120.0,
        },
        aspect,
    );
    assert!(v.vfov <= p.max_vfov() + 1e-4 && v.tilt <= 1.2);
    assert!((0.0..std::f32::consts::TAU).contains(&v.pan));
    assert!(Panorama::reach(&v, aspect) <= p.y_max);
    // A re-projected clamped view has no black pixel (no ray off the cylinder).
    let image = p.reproject(&v, 64, 48);
    assert!(image.pixels().all(|px| px.0.iter().any(|&c| c > 0.0)));
}

#[test]
fn a_reprojected_view_matches_the_true_render_and_zooming_past_the_panorama_blurs_it() {
    let scene = hall();
    let (w, h) = (160, 120);
    let aspect = w as f32 / h as f32;
    let view_psnr = |p: &Panorama, vfov: f32| {
        let v = p.clamp(
            ViewDirection {
                pan: 1.5,
                tilt: 0.0,
                vfov,
            },
            aspect,
        );
        let re = lighting::output::to_srgb8(&p.reproject(&v, w, h));
        let truth = scene.render(&v.camera(p.centre, aspect), w, h).to_rgb8();
        psnr(&re, &truth, None)
    };
    let small = small_panorama(512);
    let wide = view_psnr(&small, 60.0);
    let zoomed = view_psnr(&small, 8.0);
    assert!(wide >= 25.0, "60°: {wide:.2} dB");
    // The failure: zoomed in, a view asks for more texels than the panorama holds.
    assert!(zoomed < wide - 3.0, "8°: {zoomed:.2} dB vs {wide:.2}");
    // The remedy: a panorama with more texels round.
    let big = small_panorama(4096);
    let zoomed_big = view_psnr(&big, 8.0);
    assert!(zoomed_big > zoomed + 3.0, "{zoomed_big:.2} vs {zoomed:.2}");
}

#[test]
fn hot_spots_link_the_nodes_that_see_each_other_and_a_click_follows_them() {
    let tour = Tour::build(
        &hall(),
        &HALL_NODES,
        &PanoramaSettings {
            width: 128,
            ..PanoramaSettings::default()
        },
    );
    assert_eq!(tour.nodes.len(), HALL_NODES.len());
    let spot = tour.nodes[0]
        .hot_spots
        .first()
        .expect("node 0 links somewhere");
    let target = HALL_NODES[spot.target];
    // Look straight at the target node: the centre pixel is on its hot spot.
    let to = target - HALL_NODES[0];
    let (theta, _) = cylinder_coordinates(to);
    let view = ViewDirection {
        pan: theta,
        tilt: 0.0,
        vfov: 40.0,
    };
    assert_eq!(tour.pick(0, &view, (80, 60), (160, 120)), Some(spot.target));
    // Looking the other way picks nothing of that spot.
    let away = ViewDirection {
        pan: theta + std::f32::consts::PI,
        ..view
    };
    assert_ne!(tour.pick(0, &away, (80, 60), (160, 120)), Some(spot.target));
}

// ---- view interpolation ----

const VIEW: (u32, u32) = (160, 120);

#[test]
fn warping_a_view_to_its_own_camera_gives_it_back() {
    let scene = blocks_room();
    let (w, h) = VIEW;
    let camera = camera_at(0.0, w as f32 / h as f32);
    let view = scene.render(&camera, w, h);
    let warped = forward_warp(&view, &camera, w, h);
    assert_eq!(warped.holes(), 0);
    let p = psnr(
        &lighting::output::to_srgb8(&warped.image()),
        &view.to_rgb8(),
        None,
    );
    assert!(p >= 50.0, "{p:.2} dB");
}

#[test]
fn the_other_view_fills_most_holes_of_the_first() {
    let (i, _) = interpolate_middle(&blocks_room(), 1.0, VIEW.0, VIEW.1);
    assert!(i.holes_first > 0);
    assert!(
        4 * i.holes_after_merge < i.holes_first,
        "{} after merging, {} before",
        i.holes_after_merge,
        i.holes_first
    );
}

#[test]
fn at_the_default_baseline_the_interpolated_view_is_within_28_db_and_a_wide_one_is_not() {
    let scene = blocks_room();
    let (w, h) = VIEW;
    let (i, truth) = interpolate_middle(&scene, 0.5, w, h);
    let truth = truth.to_rgb8();
    let near = psnr(&lighting::output::to_srgb8(&i.image), &truth, None);
    assert!(near >= 28.0, "baseline 0.5: {near:.2} dB");
    // The failure: a wide baseline.
    let (wide, _) = interpolate_middle(&scene, 4.0, w, h);
    let far = psnr(&lighting::output::to_srgb8(&wide.image), &truth, None);
    assert!(far < 28.0, "baseline 4: {far:.2} dB");
    // The remedy: more reference views over the same baseline.
    let row = interpolate_from_row(&scene, 4.0, 4, w, h);
    let remedied = psnr(&lighting::output::to_srgb8(&row.image), &truth, None);
    assert!(remedied > far + 3.0, "{remedied:.2} vs {far:.2} dB");
}

#[test]
fn interpolating_at_t_zero_from_one_camera_is_that_camera_view() {
    let scene = blocks_room();
    let (w, h) = VIEW;
    let aspect = w as f32 / h as f32;
    let a = scene.render(&camera_at(0.0, aspect), w, h);
    let b = scene.render(&camera_at(1.0, aspect), w, h);
    let i = interpolate(&a, &b, &camera_at(0.0, aspect), 0.0, w, h);
    let p = psnr(&lighting::output::to_srgb8(&i.image), &a.to_rgb8(), None);
    assert!(p >= 45.0, "{p:.2} dB");
}
