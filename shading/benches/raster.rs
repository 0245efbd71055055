//! The rasterizer on the benchmark scene of `shared/bench/raster.md`: the
//! 16×16 Bezier teapot (16,384 triangles) at 640×480 and 1920×1080, one
//! frame = clear, vertex stage, draw with per-pixel Blinn-Phong into RGBA8.
//!
//! ```text
//! cargo bench -p shading --bench raster
//! ```
//!
//! The scene, camera (in `f64`, as raster.md's table) and frame are the
//! `frame_rate` example's harness (`examples/frame_rate/bench_scene.rs`,
//! included here), so this bench and that example, which times the frames
//! the way raster.md does for the other renderers, draw the same frame. Each
//! size is measured on one thread and on all cores.

// The example's harness, the same file (this crate's own): the bench uses only a part of it.
#[allow(dead_code)]
#[path = "../examples/frame_rate/bench_scene.rs"]
mod bench_scene;

use bench_scene::{BACKGROUND, BenchScene, benchmark_teapot};
use criterion::{Criterion, criterion_main};
use shading::mesh::Up;
use shading::raster::FrameBuffer;

fn bench_teapot(criterion: &mut Criterion) {
    let all = std::thread::available_parallelism().map_or(1, |n| n.get());
    for (width, height) in [(640, 480), (1920, 1080)] {
        let scene = BenchScene::new(benchmark_teapot(), Up::Z, width, height)
            .expect("the teapot has vertices");
        let mut image = FrameBuffer::new(width, height, [0u8; 4]);
        let mut vertices = Vec::new();
        for threads in [1, all] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            criterion.bench_function(
                &format!("teapot-bpt16 {width}x{height} threads={threads}"),
                |b| b.iter(|| pool.install(|| scene.frame(&mut image, &mut vertices))),
            );
        }
        let covered = image.pixels().iter().filter(|&&p| p != BACKGROUND).count();
        println!("teapot-bpt16 {width}x{height}: {covered} pixels covered");
    }
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::bench_teapot;
    criterion::criterion_group!(benches, bench_teapot);
}
criterion_main!(groups::benches);
