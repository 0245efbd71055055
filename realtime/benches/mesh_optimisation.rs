//! Criterion benches of the mesh optimisations on the shipped meshes: simplification (three
//! methods, to 10 %), strips, the vertex cache order, and the metric.
//!
//! `cargo bench -p realtime --bench mesh_optimisation`

use criterion::{Criterion, criterion_main};
use realtime::cluster::VertexClustering;
use realtime::collapse::QuadricCollapse;
use realtime::simplify::{Simplifier, target_triangles};
use std::hint::black_box;

fn load(name: &str) -> shading::mesh::Mesh {
    let path = format!(
        "{}/../shading/assets/{name}.obj",
        env!("CARGO_MANIFEST_DIR")
    );
    realtime::input::load(path).unwrap().mesh
}

fn simplification(c: &mut Criterion) {
    for name in ["bunny", "teapot-lowpoly"] {
        let mesh = load(name);
        let target = target_triangles(mesh.triangle_count(), 0.1);
        let methods: [&dyn Simplifier; 3] = [
            &QuadricCollapse::ENDPOINTS,
            &QuadricCollapse::PLACED,
            &VertexClustering,
        ];
        for method in methods {
            c.bench_function(&format!("simplify/{name}/{}/10%", method.name()), |b| {
                b.iter(|| method.simplify(black_box(&mesh), target))
            });
        }
    }
}

fn strips_and_cache(c: &mut Criterion) {
    for name in ["bunny", "teapot-lowpoly"] {
        let mesh = load(name);
        c.bench_function(&format!("stripify/{name}"), |b| {
            b.iter(|| realtime::strips::stripify(black_box(&mesh)))
        });
        c.bench_function(&format!("tipsify/{name}/16"), |b| {
            b.iter(|| realtime::vertex_cache::tipsify(black_box(&mesh), 16))
        });
    }
}

fn metric(c: &mut Criterion) {
    let mesh = load("bunny");
    let coarse = QuadricCollapse::PLACED.simplify(&mesh, 367).mesh;
    let mut group = c.benchmark_group("metric/bunny/10%");
    group.sample_size(10);
    group.bench_function("hausdorff", |b| {
        b.iter(|| realtime::metric::hausdorff_distance(black_box(&mesh), &coarse))
    });
    group.bench_function("rms_100k", |b| {
        b.iter(|| realtime::metric::rms_error(black_box(&mesh), &coarse, 100_000, 1))
    });
    group.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::{metric, simplification, strips_and_cache};
    criterion::criterion_group!(benches, simplification, strips_and_cache, metric);
}
criterion_main!(groups::benches);
