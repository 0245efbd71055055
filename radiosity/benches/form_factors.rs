//! Form factors of 5.5.1: one estimate between two patches, and one row of the Cornell box's
//! matrix, by each method.
//!
//! ```text
//! cargo bench -p radiosity --bench form_factors
//! ```
//!
//! - *One pair*: parallel unit squares 0.1 apart (Howell C-11, F = 0.82699),
//!   where the centre hemicube is 17 % off whatever its N: the closed form,
//!   the centre hemicube, k × k hemicubes over the patch, and ray shooting.
//!   `chart_form_factors` charts the accuracy each of these buys.
//! - *One row* of the Cornell box cut into 45 mm patches (1 095 patches, as
//!   Figs. 5.36 and 5.38): a floor patch's row by the centre hemicube at
//!   N = 64 (the figures' method), by 2 × 2 hemicubes at N = 32 and N = 64,
//!   and by 1 024 rays.
//!
//! The hemicubes rasterize on `shading`'s threads (all cores); the rays run
//! on one thread.

use criterion::{Criterion, criterion_main};
use glam::DVec3;
use radiosity::cornell::CornellBox;
use radiosity::form_factor::analytic::parallel_rectangles;
use radiosity::form_factor::hemicube::Hemicube;
use radiosity::form_factor::rays::RayScene;
use radiosity::patch::Patch;
use std::hint::black_box;

/// A unit square at height z, facing up (+z) or down.
fn square(z: f64, up: bool) -> Patch {
    let mut v = vec![
        DVec3::new(0.0, 0.0, z),
        DVec3::new(1.0, 0.0, z),
        DVec3::new(1.0, 1.0, z),
        DVec3::new(0.0, 1.0, z),
    ];
    if !up {
        v.reverse();
    }
    Patch::new(v, DVec3::splat(0.5), DVec3::ZERO)
}

fn pair(criterion: &mut Criterion) {
    let scene = [square(0.0, true), square(0.1, false)];
    let mut group = criterion.benchmark_group("parallel squares 0.1 apart, one estimate");
    group.sample_size(20);
    group.bench_function("analytic", |b| {
        b.iter(|| parallel_rectangles(black_box(1.0), 1.0, 0.1))
    });
    for n in [64, 256] {
        let hemicube = Hemicube::new(n);
        group.bench_function(format!("hemicube N={n}"), |b| {
            b.iter(|| hemicube.patch_row(&scene, 0)[1])
        });
    }
    for (k, n) in [(4, 64), (8, 64), (16, 64)] {
        let hemicube = Hemicube::new(n);
        group.bench_function(format!("hemicube_k{k} N={n}"), |b| {
            b.iter(|| hemicube.patch_row_k(&scene, 0, k)[1])
        });
    }
    let rays = RayScene::new(&scene);
    for count in [8_000, 64_000] {
        group.bench_function(format!("rays {count}"), |b| {
            b.iter(|| rays.shoot_row(0, count, 1)[1])
        });
    }
    group.finish();
}

fn cornell_row(criterion: &mut Criterion) {
    let cornell = CornellBox::load().expect("the embedded Cornell box loads");
    let mesh = cornell.mesh(45.0);
    let patches = &mesh.patches;
    let i = mesh.patches_of(&cornell.surfaces, "floor")[0];
    let mut group = criterion.benchmark_group("Cornell box, 1095 patches, one row");
    group.sample_size(20);
    let hemicube = Hemicube::new(64);
    group.bench_function("hemicube N=64", |b| {
        b.iter(|| black_box(hemicube.patch_row(patches, i)))
    });
    for n in [32, 64] {
        let hemicube = Hemicube::new(n);
        group.bench_function(format!("hemicube_k2 N={n}"), |b| {
            b.iter(|| black_box(hemicube.patch_row_k(patches, i, 2)))
        });
    }
    let rays = RayScene::new(patches);
    group.bench_function("rays 1024", |b| {
        b.iter(|| black_box(rays.shoot_row(i, 1024, 1)))
    });
    group.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::{cornell_row, pair};
    criterion::criterion_group!(benches, pair, cornell_row);
}
criterion_main!(groups::benches);
