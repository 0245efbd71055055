//! Visibility culling (5.6.2, Fig. 5.44): back faces, the view frustum, potentially visible
//! sets and the hierarchical z-buffer, each conservative (the image is the same bit for bit),
//! and the coarse PVS that is not.

use glam::Vec3;
use realtime::hierarchical_z::DepthPyramid;
use realtime::housing::Housing;
use realtime::pipeline::{Frame, FrameReport, LodMode, Occlusion, Settings, Stage, render_with};
use realtime::pvs::{Occluders, PvsSettings, cell_set_brute_force, visible_from};
use shading::camera::Camera;

/// The housing with small icospheres for parts (fast to draw; the figures use the bunny and teapot).
fn housing() -> Housing {
    let mut a = shading::sphere::icosphere(2);
    a.uvs = None;
    let mut b = shading::sphere::icosphere(1);
    b.uvs = None;
    Housing::new(&[a, b])
}

fn settings() -> Settings {
    Settings {
        lod: LodMode::Off,
        ..Settings::default()
    }
}

const SIZE: (u32, u32) = (160, 120);

fn draw(housing: &Housing, camera: &Camera, occlusion: Occlusion) -> (Vec<u8>, FrameReport) {
    let mut frame = Frame::new(SIZE.0, SIZE.1);
    let report = render_with(&housing.scene, camera, &settings(), occlusion, &mut frame);
    (frame.to_rgb8().into_raw(), report)
}

fn path(housing: &Housing) -> Vec<Camera> {
    let _ = housing;
    Housing::camera_path(24, SIZE.0 as f32 / SIZE.1 as f32)
}

#[test]
fn back_face_culling_drops_faces_of_the_closed_walls_and_changes_no_pixel() {
    let h = housing();
    let camera = Housing::inside_camera(SIZE.0 as f32 / SIZE.1 as f32);
    let (culled, report) = draw(&h, &camera, Occlusion::Off);
    let mut frame = Frame::new(SIZE.0, SIZE.1);
    let all = Settings {
        back_face_culling: false,
        ..settings()
    };
    let every_face = render_with(&h.scene, &camera, &all, Occlusion::Off, &mut frame);
    assert_eq!(frame.to_rgb8().into_raw(), culled);
    let c2 = report.stage(Stage::ViewingTransform).counters;
    assert!(c2.culled_back_faces > 0);
    assert_eq!(
        every_face
            .stage(Stage::ViewingTransform)
            .counters
            .culled_back_faces,
        0
    );
    // What went in came out or was counted as culled.
    let c_all = every_face.stage(Stage::ViewingTransform).counters;
    assert_eq!(
        c_all.triangles_in,
        c_all.triangles_out + c_all.culled_frustum
    );
    assert_eq!(
        c2.triangles_in,
        c2.triangles_out + c2.culled_frustum + c2.culled_back_faces
    );
}

#[test]
fn frustum_culling_from_inside_drops_objects_behind_the_eye_and_counts_them() {
    let h = housing();
    let (_, report) = draw(
        &h,
        &Housing::inside_camera(SIZE.0 as f32 / SIZE.1 as f32),
        Occlusion::Off,
    );
    let c1 = report.stage(Stage::SceneDescription).counters;
    assert!(c1.culled_frustum > 0, "{c1:?}");
    assert_eq!(c1.objects_in, c1.objects_out + c1.culled_frustum);
}

#[test]
fn the_pvs_along_the_camera_path_gives_the_same_image_bit_for_bit() {
    let h = housing();
    let cameras = path(&h);
    let eyes: Vec<Vec3> = cameras.iter().map(|c| c.look_from).collect();
    let pvs = h.build_pvs_for(&PvsSettings::default(), &eyes);
    for (f, camera) in cameras.iter().enumerate() {
        let (without, _) = draw(&h, camera, Occlusion::Off);
        let (with, _) = draw(&h, camera, Occlusion::Pvs(&pvs));
        assert!(without == with, "frame {f} differs");
    }
}

#[test]
fn from_outside_the_pvs_sends_the_shell_alone() {
    let h = housing();
    let camera = Housing::outside_camera(SIZE.0 as f32 / SIZE.1 as f32);
    let pvs = h.build_pvs_for(&PvsSettings::default(), &[camera.look_from]);
    let cell = pvs.cell_of(camera.look_from).unwrap();
    let mut shell = h.shell.clone();
    shell.sort_unstable();
    assert_eq!(pvs.visible(cell), shell);
    let (with, report) = draw(&h, &camera, Occlusion::Pvs(&pvs));
    let (without, _) = draw(&h, &camera, Occlusion::Off);
    assert_eq!(with, without);
    assert!(report.objects_drawn() <= shell.len());
}

#[test]
fn from_inside_the_pvs_draws_at_most_half_the_triangles_of_frustum_culling_alone() {
    let h = housing();
    let camera = Housing::inside_camera(SIZE.0 as f32 / SIZE.1 as f32);
    let pvs = h.build_pvs_for(&PvsSettings::default(), &[camera.look_from]);
    let (_, frustum) = draw(&h, &camera, Occlusion::Off);
    let (_, with) = draw(&h, &camera, Occlusion::Pvs(&pvs));
    assert!(
        2 * with.triangles_drawn() <= frustum.triangles_drawn(),
        "{} vs {}",
        with.triangles_drawn(),
        frustum.triangles_drawn()
    );
}

#[test]
fn a_coarse_pvs_drops_a_visible_part_and_the_dense_one_keeps_it() {
    let h = housing();
    let cameras = path(&h);
    let eyes: Vec<Vec3> = cameras.iter().map(|c| c.look_from).collect();
    let coarse = h.build_pvs_for(&PvsSettings::COARSE, &eyes);
    let dense = h.build_pvs_for(&PvsSettings::default(), &eyes);
    // The failure: some frame of the path has a pixel the coarse set got wrong.
    let failure = cameras.iter().enumerate().find_map(|(f, camera)| {
        let (without, _) = draw(&h, camera, Occlusion::Off);
        let (with, _) = draw(&h, camera, Occlusion::Pvs(&coarse));
        let pixel = without
            .chunks(3)
            .zip(with.chunks(3))
            .position(|(a, b)| a != b)?;
        Some((f, pixel, without))
    });
    let (f, pixel, truth) = failure.expect("the coarse PVS drops nothing visible on the path");
    // The remedy: denser sampling, the same frame bit for bit.
    let (remedied, _) = draw(&h, &cameras[f], Occlusion::Pvs(&dense));
    assert_eq!(
        remedied[3 * pixel..3 * pixel + 3],
        truth[3 * pixel..3 * pixel + 3]
    );
    assert!(remedied == truth, "frame {f}");
}

#[test]
fn the_pvs_shortcuts_find_the_same_sets_as_brute_force() {
    let h = housing();
    let bounds = h.object_bounds();
    let occluder = h.occluder_flags();
    let scene = Occluders {
        bounds: &bounds,
        occluder: &occluder,
    };
    let s = PvsSettings {
        points_per_axis: 1,
        face_points: 2,
        directions_per_face: 6,
        margin: 0.05,
    };
    for cell in [0, 7, 20, 37, h.grid.cell_count() - 1] {
        let b = h.grid.cell_bounds(cell);
        assert_eq!(
            visible_from(&scene, &b, &h.grid.hull(), &s),
            cell_set_brute_force(&scene, &b, &h.grid.hull(), &s),
            "cell {cell}"
        );
    }
}

#[test]
fn the_pvs_takes_one_bit_per_object_per_cell_in_words() {
    let h = housing();
    let pvs = h.build_pvs_for(&PvsSettings::COARSE, &[]);
    let words = h.scene.objects.len().div_ceil(64);
    assert_eq!(pvs.memory_bytes(), 8 * words * h.grid.cell_count());
    // Cells not built cull nothing.
    assert_eq!(pvs.visible(0).len(), h.scene.objects.len());
    assert_eq!(pvs.rays_cast, 0);
}

#[test]
fn the_hierarchical_z_buffer_along_the_path_gives_the_same_image_and_culls_from_outside() {
    let h = housing();
    let mut culled_outside = 0;
    for (f, camera) in path(&h).iter().enumerate() {
        let (without, _) = draw(&h, camera, Occlusion::Off);
        let (with, report) = draw(&h, camera, Occlusion::HierarchicalZ(&h.occluders));
        assert!(without == with, "frame {f} differs");
        if f < 12 {
            culled_outside += report
                .stage(Stage::SceneDescription)
                .counters
                .culled_occluded;
        }
    }
    // From outside every part is behind the shell.
    assert!(culled_outside >= 12 * h.parts.len() / 2, "{culled_outside}");
}

#[test]
fn each_pyramid_texel_is_the_largest_depth_beneath_it() {
    let (w, h) = (13u32, 7u32);
    let mut random = lighting::random::SplitMix64::new(5);
    let depths: Vec<f32> = (0..w * h).map(|_| random.next_f32()).collect();
    let pyramid = DepthPyramid::build(&depths, w, h);
    assert!(pyramid.level_count() >= 4);
    let (w0, h0, d0) = pyramid.level(0);
    assert_eq!((w0, h0), (w, h));
    assert_eq!(d0, &depths[..]);
    for l in 1..pyramid.level_count() {
        let (wl, hl, dl) = pyramid.level(l);
        let (wp, hp, dp) = pyramid.level(l - 1);
        for y in 0..hl {
            for x in 0..wl {
                let mut largest = f32::NEG_INFINITY;
                for (cx, cy) in [
                    (2 * x, 2 * y),
                    (2 * x + 1, 2 * y),
                    (2 * x, 2 * y + 1),
                    (2 * x + 1, 2 * y + 1),
                ] {
                    if cx < wp && cy < hp {
                        largest = largest.max(dp[(cy * wp + cx) as usize]);
                    }
                }
                assert_eq!(dl[(y * wl + x) as usize], largest, "level {l} ({x}, {y})");
            }
        }
    }
    // A query over a rectangle bounds every depth in it from behind.
    let over = pyramid.max_depth_over((2, 9), (1, 5));
    let truth = (1..=5)
        .flat_map(|y| (2..=9).map(move |x| (x, y)))
        .map(|(x, y)| depths[(y * w + x) as usize])
        .fold(f32::NEG_INFINITY, f32::max);
    assert!(over >= truth, "{over} < {truth}");
}
