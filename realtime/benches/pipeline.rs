//! Criterion benches of one pipeline frame: the 400-bunny field of Chart 5.6.2 at full detail
//! and with levels of detail (1 px), at 640 × 480.
//!
//! `cargo bench -p realtime --bench pipeline`

use criterion::{Criterion, criterion_main};
use realtime::pipeline::{Frame, LodMode, Settings, render};

fn frames(c: &mut Criterion) {
    // The chart's own scene and camera (found from the working directory, which cargo sets to
    // the crate's folder).
    let (scene, camera) = realtime::figures::chart_lod_frame_rate::field_scene().unwrap();
    let mut frame = Frame::new(640, 480);
    let mut group = c.benchmark_group("frame/400 bunnies/640x480");
    group.sample_size(10);
    for (label, lod) in [
        ("full detail", LodMode::Off),
        ("lod 1px", LodMode::PixelBudget(1.0)),
    ] {
        let settings = Settings {
            lod,
            ..Settings::default()
        };
        group.bench_function(label, |b| {
            b.iter(|| render(&scene, &camera, &settings, &mut frame))
        });
    }
    group.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::frames;
    criterion::criterion_group!(benches, frames);
}
criterion_main!(groups::benches);
