//! The pipeline's stages count what they should; LOD selection is monotone; the viewer's headless path.

use glam::{Mat4, Vec3};
use realtime::lod::LodChain;
use realtime::pipeline::{Frame, LodMode, Settings, Stage, highest_threshold, render};
use realtime::scene::{Object, Scene};
use shading::camera::Camera;

fn two_spheres() -> (Scene, Camera) {
    let sphere = shading::sphere::icosphere(2);
    let mut scene = Scene::single("sphere", LodChain::single(&sphere));
    // A second sphere behind the camera: outside the view frustum.
    scene.objects.push(Object {
        model: 0,
        transform: Mat4::from_translation(Vec3::new(0.0, 0.0, 20.0)),
        color: Vec3::ONE,
    });
    let camera = Camera {
        look_from: Vec3::new(0.0, 0.0, 5.0),
        aspect: 1.0,
        ..Camera::default()
    };
    (scene, camera)
}

#[test]
fn each_stage_counts_what_it_did() {
    let (scene, camera) = two_spheres();
    let mut frame = Frame::new(64, 64);
    let report = render(&scene, &camera, &Settings::default(), &mut frame);
    let s1 = report.stage(Stage::SceneDescription).counters;
    assert_eq!((s1.objects_in, s1.objects_out), (2, 1));
    assert_eq!((s1.triangles_in, s1.triangles_out), (640, 320));
    // Stage 2 keeps exactly the triangles that face the eye, counted here independently.
    let mesh = &scene.models[0].lod.levels[0].mesh;
    let facing = (0..mesh.triangle_count())
        .filter(|&t| {
            let [a, b, c] = mesh.triangle_positions(t);
            (a - camera.look_from).dot((b - a).cross(c - a)) < 0.0
        })
        .count();
    let s2 = report.stage(Stage::ViewingTransform).counters;
    assert_eq!(
        (s2.vertices, s2.triangles_in, s2.triangles_out),
        (mesh.vertex_count(), 320, facing)
    );
    // Stage 4 lights exactly the pixels that are not background; stage 3 passed at least as many depth tests.
    let background = frame.display[0];
    let covered = frame.display.iter().filter(|&&p| p != background).count();
    let s3 = report.stage(Stage::ScanSetup).counters;
    let s4 = report.stage(Stage::Rasterization).counters;
    assert_eq!(s4.pixels_written, covered);
    assert!(covered > 200 && s3.depth_tests_passed >= covered);
    // A closed convex sphere with its back faces culled has no overdraw.
    assert_eq!(s3.depth_tests_passed, covered);
    assert_eq!(
        report.stage(Stage::Display).counters.pixels_written,
        64 * 64
    );
    // Without culling, the back faces are drawn too, but hidden: the image is the same.
    let image = frame.display.clone();
    let all = render(
        &scene,
        &camera,
        &Settings {
            back_face_culling: false,
            ..Settings::default()
        },
        &mut frame,
    );
    assert_eq!(all.triangles_drawn(), 320);
    assert_eq!(frame.display, image);
}

#[test]
fn the_chapters_thresholds_are_1_6_15_and_72_frames_per_second() {
    assert_eq!(highest_threshold(0.9), None);
    let steps: Vec<f64> = [1.0, 5.9, 6.0, 14.9, 15.0, 71.0, 72.0, 300.0]
        .iter()
        .map(|&f| highest_threshold(f).unwrap().fps)
        .collect();
    assert_eq!(steps, vec![1.0, 1.0, 6.0, 6.0, 15.0, 15.0, 72.0, 72.0]);
}

#[test]
fn lod_triangle_count_is_monotone_in_the_error_budget_and_the_distance() {
    let chain = LodChain::build(
        &shading::sphere::icosphere(3),
        &[1.0, 0.5, 0.25, 0.125, 0.0625],
        &realtime::collapse::QuadricCollapse::PLACED,
    );
    let errors: Vec<f32> = chain.levels.iter().map(|l| l.error).collect();
    assert!(errors.windows(2).all(|w| w[0] <= w[1]), "{errors:?}");
    let triangles = |ppu: f32, budget: f32| {
        chain.levels[chain.select(ppu, budget)]
            .mesh
            .triangle_count()
    };
    let mut last = usize::MAX;
    for k in 0..40 {
        let budget = 0.05 * 1.3f32.powi(k);
        let n = triangles(500.0, budget);
        assert!(n <= last, "budget {budget}: {n} > {last}");
        last = n;
    }
    assert_eq!(last, chain.levels.last().unwrap().mesh.triangle_count());
    let mut last = usize::MAX;
    for k in 0..40 {
        let n = triangles(2000.0 / 1.3f32.powi(k), 1.0); // farther and farther
        assert!(n <= last);
        last = n;
    }
}

#[test]
fn a_fixed_level_draws_that_level() {
    let chain = LodChain::build(
        &shading::sphere::icosphere(2),
        &[1.0, 0.25],
        &realtime::collapse::QuadricCollapse::PLACED,
    );
    let coarse = chain.levels[1].mesh.triangle_count();
    let scene = Scene::single("sphere", chain);
    let camera = Camera {
        aspect: 1.0,
        ..Camera::default()
    };
    let report = render(
        &scene,
        &camera,
        &Settings {
            lod: LodMode::Level(1),
            ..Settings::default()
        },
        &mut Frame::new(32, 32),
    );
    assert_eq!(
        report.stage(Stage::SceneDescription).counters.triangles_out,
        coarse
    );
    assert_eq!(report.draws, vec![(0, 1)]);
}

#[test]
fn the_diagram_is_drawn_from_the_stage_list_with_the_frames_counts() {
    let (scene, camera) = two_spheres();
    let report = render(
        &scene,
        &camera,
        &Settings::default(),
        &mut Frame::new(32, 32),
    );
    let svg = realtime::diagram::pipeline_svg(Some(&report));
    for stage in Stage::ALL {
        assert!(svg.contains(&format!("({}) {}", stage.number(), stage.name())));
    }
    assert!(svg.contains("objects 2 → 1"));
    assert!(svg.contains(&format!(
        "vertices {}",
        report.stage(Stage::ViewingTransform).counters.vertices
    )));
}

#[test]
fn the_viewers_scripted_path_renders_headless_and_steps_down_the_lod_chain() {
    let path = format!(
        "{}/../shading/assets/teapot-lowpoly.obj",
        env!("CARGO_MANIFEST_DIR")
    );
    let scene = realtime::viewer::load_scene(std::path::Path::new(&path)).unwrap();
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("viewer_headless");
    let frames = realtime::viewer::run_headless(&scene, 4, &dir, 48, 36).unwrap();
    assert_eq!(frames.len(), 4);
    let levels: Vec<usize> = frames.iter().map(|f| f.report.draws[0].1).collect();
    assert!(levels.windows(2).all(|w| w[0] <= w[1]), "{levels:?}");
    assert!(levels[3] > levels[0]);
    for f in &frames {
        let image = image::open(&f.file).unwrap().to_rgb8();
        assert_eq!(image.dimensions(), (48, 36));
    }
    // The first frame shows the teapot (the last, 24 diagonals away, is under a pixel).
    let first = image::open(&frames[0].file).unwrap().to_rgb8();
    assert!(
        first
            .pixels()
            .filter(|p| p.0 != first.get_pixel(0, 0).0)
            .count()
            > 100
    );
    assert!(dir.join("frames.csv").is_file());
}
