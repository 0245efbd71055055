//! Wavelet radiosity of 5.5: building the links and their couplings, and one gather/push-pull
//! sweep, in the Haar basis (hierarchical radiosity) and the piecewise-linear basis.
//!
//! ```text
//! cargo bench -p radiosity --bench wavelet
//! ```
//!
//! The scene is the floor of `figures::wavelet_floor` lit by the lamp parallel above it
//! (`Lamp::Ceiling`), at A_ε = 1/1024 (32 × 32 elements at most), with two link thresholds:
//!
//! - F_ε = 0.01: the same 2 812 links for both bases, where the linear basis errs 22 times
//!   less (L2 error 0.17 % against 3.8 %); its build computes 16 couplings a link instead of
//!   1, with 17 times as many form-factor evaluations, and its sweep reads 16;
//! - the linear basis at F_ε = 0.05 (76 links, 1.2 %) against Haar at F_ε = 0.002
//!   (52 792 links, 1.7 %), about the same answer (`chart_wavelet` measures the errors):
//!   what it costs in each basis.
//!
//! Everything runs on one thread.

use criterion::{Criterion, criterion_main};
use radiosity::figures::wavelet_floor::{Lamp, lamp_and_floor};
use radiosity::hierarchical::HierarchicalOptions;
use radiosity::wavelet::{Basis, WaveletRadiosity};
use std::hint::black_box;

fn options(f_eps: f64) -> HierarchicalOptions {
    HierarchicalOptions {
        f_eps,
        min_area: 1.0 / 1024.0,
        ..Default::default()
    }
}

fn build_and_sweep(criterion: &mut Criterion) {
    let inputs = lamp_and_floor(Lamp::Ceiling);
    let mut group = criterion.benchmark_group("floor under a lamp, wavelet radiosity");
    group.sample_size(10);
    for (basis, f_eps) in [
        (Basis::Haar, 0.01),
        (Basis::Linear, 0.01),
        (Basis::Haar, 0.002),
        (Basis::Linear, 0.05),
    ] {
        let name = format!("{} F_eps={f_eps}", basis.name());
        group.bench_function(format!("build {name}"), |b| {
            b.iter(|| black_box(WaveletRadiosity::build(&inputs, options(f_eps), basis)))
        });
        let mut w = WaveletRadiosity::build(&inputs, options(f_eps), basis);
        w.reset();
        group.bench_function(format!("sweep {name}"), |b| b.iter(|| black_box(w.sweep())));
    }
    group.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::build_and_sweep;
    criterion::criterion_group!(benches, build_and_sweep);
}
criterion_main!(groups::benches);
