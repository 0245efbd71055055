//! Times the render of `assets/spheres.json` (640×480, one ray per pixel), the POV-Ray reference scene.
//!
//! POV-Ray 3.7 traces the same scene in 0.24-0.34 s on one thread of the
//! machine the scene's README was written on; the target is half of
//! that on one thread, and less again on all cores.

use criterion::{Criterion, criterion_main};
use raytrace::render::RenderConfig;
use raytrace::scene::Scene;

fn spheres(c: &mut Criterion) {
    let scene = Scene::load(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/spheres.json"))
        .expect("the bundled scene loads");
    let mut group = c.benchmark_group("render_spheres_json");
    group.sample_size(10);
    for threads in [1, 2] {
        let config = RenderConfig {
            threads: Some(threads),
            ..RenderConfig::default()
        };
        group.bench_function(format!("{threads}_threads"), |b| {
            b.iter(|| scene.render(&config))
        });
    }
    group.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::spheres;
    criterion::criterion_group!(benches, spheres);
}
criterion_main!(groups::benches);
