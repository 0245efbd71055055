//! Times the tracer on the sphereflake of `assets/sphereflake.json`: 7,381 spheres on a checkered
//! floor, two lights, mirror rays, 640×480, one ray per pixel, one thread.
//!
//! `render/<structure>` renders the whole image with each acceleration structure (the default,
//! `bvh_sah`, first); `build/<structure>` builds the scene's structure alone. POV-Ray 3.7 traces the
//! same scene (exported with `raytrace::povray::to_pov`) in about 0.75-0.9 s of CPU on one thread
//! of the machine this was written on.

use criterion::{Criterion, criterion_main};
use raytrace::accel::AcceleratorKind;
use raytrace::render::RenderConfig;
use raytrace::scene::{Scene, SceneConfig, SceneFile};
use std::hint::black_box;
use std::path::Path;
use std::time::Duration;

/// The structures timed: the default first, then the others that render it in under a second.
const STRUCTURES: [AcceleratorKind; 6] = [
    AcceleratorKind::BvhSah,
    AcceleratorKind::BvhMedian,
    AcceleratorKind::Kdop7,
    AcceleratorKind::Grid,
    AcceleratorKind::KdTree,
    AcceleratorKind::Octree,
];

fn scene(kind: AcceleratorKind) -> Scene {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/sphereflake.json");
    let text = std::fs::read_to_string(&path).expect("the bundled scene");
    let config = SceneConfig {
        accelerator: Some(kind),
        ..SceneConfig::default()
    };
    SceneFile::parse(&text, "sphereflake.json")
        .and_then(|file| file.build("sphereflake.json", path.parent().unwrap(), &config))
        .expect("the bundled scene builds")
}

fn sphereflake(c: &mut Criterion) {
    let one_thread = RenderConfig {
        threads: Some(1),
        progress: false,
    };
    let mut render = c.benchmark_group("sphereflake/render");
    render.sample_size(10);
    render.measurement_time(Duration::from_secs(6));
    for kind in STRUCTURES {
        let scene = scene(kind);
        render.bench_function(kind.name(), |b| b.iter(|| scene.render(&one_thread)));
    }
    render.finish();

    let mut build = c.benchmark_group("sphereflake/build");
    build.sample_size(10);
    let objects = || {
        scene(AcceleratorKind::BruteForce)
            .tracer
            .world
            .objects
            .into_vec()
    };
    for kind in STRUCTURES {
        build.bench_function(kind.name(), |b| {
            b.iter_batched(
                objects,
                |list| black_box(raytrace::objects::Objects::with_accelerator(list, kind)),
                criterion::BatchSize::LargeInput,
            )
        });
    }
    build.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::sphereflake;
    criterion::criterion_group!(benches, sphereflake);
}
criterion_main!(groups::benches);
