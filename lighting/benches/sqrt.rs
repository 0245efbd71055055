//! Criterion benchmark of the square roots of `lighting::fast_sqrt` and
//! `lighting::sqrt_table`.
//!
//! Each benchmark maps one method over the same 4096 inputs (spread
//! log-uniformly over `[2^-10, 2^10]`) into an output array, so the numbers
//! are throughput per element (criterion reports elements per second) with
//! whatever vectorisation the compiler finds, as in a renderer's inner loop.
//!
//! `cargo bench -p lighting --bench sqrt -- --warm-up-time 1 --measurement-time 2`

use criterion::{BenchmarkId, Criterion, Throughput, criterion_main};
use lighting::Vec3;
use lighting::fast_sqrt::{
    LOMONT_MAGIC, fast_inv_sqrt, fast_inv_sqrt_with_magic, fast_normalize, fast_sqrt,
};
use lighting::sqrt_table::SqrtTable;
use std::hint::black_box;

/// Number of inputs per benchmark iteration.
const INPUTS: usize = 4096;

fn inputs() -> Vec<f32> {
    (0..INPUTS)
        .map(|i| (20.0 * i as f32 / INPUTS as f32 - 10.0).exp2())
        .collect()
}

/// Benchmarks `f` mapped over `inputs` in the group under `name`/`param`.
fn bench_map(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    param: &str,
    inputs: &[f32],
    f: impl Fn(f32) -> f32,
) {
    let mut out = vec![0.0f32; inputs.len()];
    group.bench_function(BenchmarkId::new(name, param), |b| {
        b.iter(|| {
            for (o, &x) in out.iter_mut().zip(black_box(inputs)) {
                *o = f(x);
            }
            black_box(&mut out);
        })
    });
}

fn square_roots(c: &mut Criterion) {
    let xs = inputs();
    let mut group = c.benchmark_group("sqrt");
    group.throughput(Throughput::Elements(INPUTS as u64));
    bench_map(&mut group, "f32::sqrt", "exact", &xs, f32::sqrt);
    bench_map(&mut group, "1/f32::sqrt", "exact", &xs, |x| 1.0 / x.sqrt());
    // Literal step counts, so that the Newton loop is unrolled as in real use.
    bench_map(&mut group, "fast_inv_sqrt", "0 steps", &xs, |x| {
        fast_inv_sqrt(x, 0)
    });
    bench_map(&mut group, "fast_inv_sqrt", "1 steps", &xs, |x| {
        fast_inv_sqrt(x, 1)
    });
    bench_map(&mut group, "fast_inv_sqrt", "2 steps", &xs, |x| {
        fast_inv_sqrt(x, 2)
    });
    bench_map(&mut group, "fast_sqrt", "0 steps", &xs, |x| fast_sqrt(x, 0));
    bench_map(&mut group, "fast_sqrt", "1 steps", &xs, |x| fast_sqrt(x, 1));
    bench_map(&mut group, "fast_sqrt", "2 steps", &xs, |x| fast_sqrt(x, 2));
    bench_map(&mut group, "fast_inv_sqrt_lomont", "1 steps", &xs, |x| {
        fast_inv_sqrt_with_magic(x, LOMONT_MAGIC, 1)
    });
    // Lalonde and Dawson's table, 128 B to 512 KiB.
    for bits in [4u32, 7, 10, 13, 16] {
        let table = SqrtTable::new(bits);
        bench_map(
            &mut group,
            "sqrt_table",
            &format!("{bits} bits"),
            &xs,
            |x| table.sqrt(x),
        );
    }
    let gems = SqrtTable::graphics_gems(7);
    bench_map(&mut group, "sqrt_table_graphics_gems", "7 bits", &xs, |x| {
        gems.sqrt(x)
    });
    group.finish();
}

fn normalize(c: &mut Criterion) {
    let vs: Vec<Vec3> = inputs()
        .iter()
        .enumerate()
        .map(|(i, &x)| Vec3::new(x, (i as f32).sin(), 1.0 + (i as f32).cos()))
        .collect();
    let mut out = vec![Vec3::ZERO; vs.len()];
    let mut group = c.benchmark_group("normalize");
    group.throughput(Throughput::Elements(INPUTS as u64));
    group.bench_function("Vec3::normalize", |b| {
        b.iter(|| {
            for (o, &v) in out.iter_mut().zip(black_box(&vs)) {
                *o = v.normalize();
            }
            black_box(&mut out);
        })
    });
    group.bench_function("fast_normalize/1 steps", |b| {
        b.iter(|| {
            for (o, &v) in out.iter_mut().zip(black_box(&vs)) {
                *o = fast_normalize(v, 1);
            }
            black_box(&mut out);
        })
    });
    group.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::{normalize, square_roots};
    criterion::criterion_group!(benches, square_roots, normalize);
}
criterion_main!(groups::benches);
