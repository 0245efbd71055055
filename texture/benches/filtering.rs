//! Criterion benchmark of the texture filters of `texture::sampler` on the
//! footprints of the receding-checkerboard benchmark.
//!
//! Each benchmark looks up the 512 × 512 checker texture at the footprints
//! of 4096 pixels spread over the 512 × 256 benchmark image (every 32nd
//! pixel, so near, middle and far rows are all in), so the numbers are
//! throughput per lookup (criterion reports elements per second). Catmull's
//! subdivision (`filtering/catmull/<limit>`) works on the same 4096 pixels.
//!
//! `cargo bench -p texture --bench filtering -- --warm-up-time 1 --measurement-time 2`

use criterion::{BenchmarkId, Criterion, Throughput, criterion_main};
use std::hint::black_box;
use texture::catmull::{Subdivision, catmull};
use texture::checkerboard::{Checkerboard, TO_ST, checker_texture};
use texture::ewa::Ewa;
use texture::footprint::{Footprint, LevelRule};
use texture::mipmap::MipFilter;
use texture::sampler::{Filter, FilteredTexture};

fn footprints() -> Vec<Footprint> {
    let scene = Checkerboard::BENCHMARK;
    (0..scene.width * scene.height)
        .step_by(32)
        .map(|k| {
            let (i, j) = (k % scene.width, k / scene.width);
            scene.footprint(i as f64 + 0.5, j as f64 + 0.5)
        })
        .collect()
}

fn filters(c: &mut Criterion) {
    let texture = FilteredTexture::new(&checker_texture(512));
    let fps = footprints();
    let mut group = c.benchmark_group("filtering");
    group.throughput(Throughput::Elements(fps.len() as u64));
    let trilinear = |rule| Filter::Mip {
        filter: MipFilter::Trilinear,
        rule,
    };
    let cases = [
        ("point", Filter::Point),
        ("bilinear", Filter::Bilinear),
        (
            "mip_nearest",
            Filter::Mip {
                filter: MipFilter::Nearest,
                rule: LevelRule::OpenGl,
            },
        ),
        ("trilinear_gl", trilinear(LevelRule::OpenGl)),
        ("trilinear_pbrt", trilinear(LevelRule::Pbrt)),
        ("sat", Filter::SummedArea),
        ("ewa", Filter::Ewa(Ewa::default())),
    ];
    for (name, filter) in cases {
        group.bench_function(BenchmarkId::new(name, "checkerboard"), |b| {
            b.iter(|| {
                let mut sum = 0.0f32;
                for fp in black_box(&fps) {
                    sum += texture.sample(filter, fp).value.x;
                }
                black_box(sum)
            })
        });
    }
    group.finish();

    // Catmull's subdivision: a pixel, not a footprint, per element; ten samples, since one
    // pass over the 4096 pixels takes a tenth of a second or more.
    let scene = Checkerboard::BENCHMARK;
    let pixels: Vec<(u32, u32)> = (0..scene.width * scene.height)
        .step_by(32)
        .map(|k| (k % scene.width, k / scene.width))
        .collect();
    let mut group = c.benchmark_group("filtering");
    group.throughput(Throughput::Elements(pixels.len() as u64));
    group.sample_size(10);
    for limit in [2.0, 1.0] {
        let subdivision = Subdivision::ProjectedSize { limit };
        group.bench_function(BenchmarkId::new("catmull", limit), |b| {
            b.iter(|| {
                let mut sum = 0.0f32;
                for &(i, j) in black_box(&pixels) {
                    sum += catmull(&scene, &TO_ST, &texture.sat, subdivision, i, j)
                        .value
                        .x;
                }
                black_box(sum)
            })
        });
    }
    group.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::filters;
    criterion::criterion_group!(benches, filters);
}
criterion_main!(groups::benches);
