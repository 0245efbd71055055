//! Criterion benches of section 5.6.2: one frame of the housing of Fig. 5.44 from inside and
//! from outside with no occlusion culling, the PVS and the hierarchical z-buffer; the PVS
//! build of one cell; and one view of each image-based method (environment-map look-up
//! against the traced reflection, panorama re-projection against rendering, view
//! interpolation against rendering), at the sizes of their charts.
//!
//! `cargo bench -p realtime --bench culling_and_images`

use criterion::{Criterion, criterion_main};
use realtime::environment_map::{
    CubeMap, MirrorBall, MirrorView, TracedReflection, mirror_camera, room,
};
use realtime::housing::Housing;
use realtime::panorama::{HALL_NODES, Panorama, PanoramaSettings, ViewDirection, hall};
use realtime::pipeline::{Frame, Occlusion, render_with};
use realtime::pvs::PvsSettings;
use realtime::view_interpolation::{blocks_room, camera_at, interpolate};

fn culling(c: &mut Criterion) {
    // The figures' housing (bunnies and teapots, found from the working directory).
    let housing = realtime::figures::housing().unwrap();
    let settings = realtime::figures::culling_settings();
    let aspect = 4.0 / 3.0;
    let mut frame = Frame::new(640, 480);
    for (view, camera) in [
        ("inside", Housing::inside_camera(aspect)),
        ("outside", Housing::outside_camera(aspect)),
    ] {
        let pvs = housing.build_pvs_for(&PvsSettings::default(), &[camera.look_from]);
        let mut group = c.benchmark_group(format!("housing frame/{view}/640x480"));
        group.sample_size(10);
        for (label, occlusion) in [
            ("frustum and back faces", Occlusion::Off),
            ("pvs", Occlusion::Pvs(&pvs)),
            (
                "hierarchical z",
                Occlusion::HierarchicalZ(&housing.occluders),
            ),
        ] {
            group.bench_function(label, |b| {
                b.iter(|| render_with(&housing.scene, &camera, &settings, occlusion, &mut frame))
            });
        }
        group.finish();
    }
    let mut group = c.benchmark_group("pvs build/one cell");
    group.sample_size(10);
    let eye = Housing::inside_camera(aspect).look_from;
    for (label, s) in [
        ("coarse", PvsSettings::COARSE),
        ("default", PvsSettings::default()),
    ] {
        group.bench_function(label, |b| b.iter(|| housing.build_pvs_for(&s, &[eye])));
    }
    group.finish();
}

fn image_based(c: &mut Criterion) {
    let (w, h) = (400, 300);
    let distance = 300.0;
    let scene = room(distance);
    let ball = MirrorBall::default();
    let camera = mirror_camera(distance, w as f32 / h as f32);
    let cube = CubeMap::render(&scene, ball.centre, 256, 0.25 * distance, 4.0 * distance);
    let view = MirrorView::new(&scene, ball, &camera, w, h);
    let mut group = c.benchmark_group("environment map/400x300");
    group.sample_size(10);
    group.bench_function("render cube map 256", |b| {
        b.iter(|| CubeMap::render(&scene, ball.centre, 256, 0.25 * distance, 4.0 * distance))
    });
    group.bench_function("shade by cube map", |b| {
        b.iter(|| view.shade(&scene, &cube))
    });
    group.bench_function("shade by traced reflection", |b| {
        b.iter(|| view.shade(&scene, &TracedReflection { scene: &scene }))
    });
    group.finish();

    let (w, h) = (320, 240);
    let aspect = w as f32 / h as f32;
    let hall = hall();
    let panorama = Panorama::render(&hall, HALL_NODES[0], &PanoramaSettings::default());
    let direction = ViewDirection {
        pan: 1.5,
        tilt: 0.0,
        vfov: 60.0,
    };
    let mut group = c.benchmark_group("panorama/320x240");
    group.sample_size(10);
    group.bench_function("reproject", |b| {
        b.iter(|| panorama.reproject(&direction, w, h))
    });
    group.bench_function("render", |b| {
        b.iter(|| hall.render(&direction.camera(HALL_NODES[0], aspect), w, h))
    });
    group.finish();

    let rooms = blocks_room();
    let a = rooms.render(&camera_at(-0.25, aspect), w, h);
    let bv = rooms.render(&camera_at(0.25, aspect), w, h);
    let target = camera_at(0.0, aspect);
    let mut group = c.benchmark_group("view interpolation/320x240");
    group.sample_size(10);
    group.bench_function("interpolate", |b| {
        b.iter(|| interpolate(&a, &bv, &target, 0.5, w, h))
    });
    group.bench_function("render", |b| b.iter(|| rooms.render(&target, w, h)));
    group.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::{culling, image_based};
    criterion::criterion_group!(benches, culling, image_based);
}
criterion_main!(groups::benches);
