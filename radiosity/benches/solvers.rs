//! The radiosity solvers of 5.5, one step at a time: a Jacobi sweep, a Gauss-Seidel sweep, a
//! progressive-refinement shot, and the residual that each of them leaves out of its step.
//!
//! ```text
//! cargo bench -p radiosity --bench solvers
//! ```
//!
//! Two systems:
//!
//! - the empty cube of `shared/bench/radiosity.md` cut 8 × 8 per face (384
//!   patches, exact form factors, ρ = 0.75), as one channel and as RGB;
//! - the Cornell box of `chart_solvers` (25 mm patches, 3 333 of them,
//!   89 MB of form factors, here from 64 rays per patch: the values do not
//!   change the time of a sweep), RGB, once with one RGB system and once as
//!   three one-channel systems, which is what the crate did before F was
//!   shared by the channels.
//!
//! The last group measures why [`ProgressiveRefinement`] copies the column
//! a shot reads: reading column i of the row-major F in place (a value every
//! n) against reading the same values contiguously, and a shot whose
//! columns are all copied already against one that copies its column.

use criterion::{Criterion, criterion_main};
use glam::DVec3;
use radiosity::cornell::CornellBox;
use radiosity::figures::empty_cube::empty_cube;
use radiosity::form_factor::{Method, form_factor_matrix};
use radiosity::progressive::ProgressiveRefinement;
use radiosity::solve::{GaussSeidel, IterativeSolver, Jacobi};
use radiosity::system::{Channel, RadiositySystem};
use std::hint::black_box;

/// The step, the residual and a shot of the three solvers on `system`, named `name`.
fn steps<C: Channel>(criterion: &mut Criterion, name: &str, system: &RadiositySystem<C>) {
    let mut group = criterion.benchmark_group(name);
    group.sample_size(20);
    let mut jacobi = Jacobi::new(system);
    group.bench_function("jacobi sweep", |b| b.iter(|| jacobi.step()));
    let mut gauss_seidel = GaussSeidel::new(system);
    group.bench_function("gauss_seidel sweep", |b| b.iter(|| gauss_seidel.step()));
    group.bench_function("residual", |b| {
        b.iter(|| black_box(gauss_seidel.residual()))
    });
    let mut shooter = ProgressiveRefinement::new(system);
    group.bench_function("progressive shot", |b| b.iter(|| shooter.step()));
    group.bench_function("progressive display (ambient term)", |b| {
        b.iter(|| black_box(shooter.display()))
    });
    group.finish();
}

fn cube(criterion: &mut Criterion) {
    let patches = empty_cube(8, 0.75);
    let f = form_factor_matrix(&patches, Method::Analytic);
    steps(
        criterion,
        "empty cube, 384 patches, one channel",
        &RadiositySystem::from_patches_channel(&patches, f.clone(), 0),
    );
    steps(
        criterion,
        "empty cube, 384 patches, RGB",
        &RadiositySystem::from_patches(&patches, f),
    );
}

/// The Cornell box of `chart_solvers`, its RGB system with cheap ray-shot form factors.
fn cornell_system() -> RadiositySystem<DVec3> {
    let cornell = CornellBox::load().expect("the embedded Cornell box loads");
    let patches = cornell.patches(25.0);
    let f = form_factor_matrix(
        &patches,
        Method::Rays {
            rays_per_patch: 64,
            seed: 5,
        },
    );
    RadiositySystem::from_patches(&patches, f)
}

fn cornell(criterion: &mut Criterion) {
    let rgb = cornell_system();
    steps(criterion, "Cornell box, 3333 patches, RGB", &rgb);
    // The same sweep as three one-channel systems (each with its own copy of F, as before).
    let channels: Vec<RadiositySystem<f64>> = (0..3)
        .map(|k| {
            RadiositySystem::new(
                rgb.form_factors().clone(),
                rgb.reflectance().iter().map(|r| r[k]).collect(),
                rgb.emission().iter().map(|e| e[k]).collect(),
                rgb.area().to_vec(),
            )
        })
        .collect();
    let mut group = criterion.benchmark_group("Cornell box, 3333 patches, RGB as 3 channels");
    group.sample_size(20);
    let mut solvers: Vec<GaussSeidel<f64>> = channels.iter().map(GaussSeidel::new).collect();
    group.bench_function("gauss_seidel sweep", |b| {
        b.iter(|| solvers.iter_mut().for_each(|s| s.step()))
    });
    group.finish();

    let f = rgb.form_factors();
    let n = f.n();
    let i = n / 2;
    let column: Vec<f64> = (0..n).map(|j| f.get(j, i)).collect();
    let mut group = criterion.benchmark_group("Cornell box, 3333 patches, column of F");
    group.bench_function("read in place (stride n)", |b| {
        b.iter(|| black_box((0..n).map(|j| f.get(j, black_box(i))).sum::<f64>()))
    });
    group.bench_function("read contiguously (the copy)", |b| {
        b.iter(|| black_box(black_box(&column).iter().sum::<f64>()))
    });
    // The first shot (it copies the lamp patch's column) against a shot once all are copied.
    group.sample_size(20);
    group.bench_function("first shot (copies its column)", |b| {
        b.iter_batched(
            || ProgressiveRefinement::new(&rgb),
            |mut shooter| {
                shooter.step();
                shooter
            },
            criterion::BatchSize::LargeInput,
        )
    });
    // After 20 000 shots (the chart's run to a power-weighted residual of 1e-4) every patch has
    // shot, so every column is copied.
    let mut warm = ProgressiveRefinement::new(&rgb);
    for _ in 0..20_000 {
        warm.step();
    }
    group.bench_function("a shot after 20 000 (columns copied)", |b| {
        b.iter(|| warm.step())
    });
    group.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::{cornell, cube};
    criterion::criterion_group!(benches, cube, cornell);
}
criterion_main!(groups::benches);
