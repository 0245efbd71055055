//! Criterion bench of the illumination functions of section 5.1.
//!
//! `cargo bench -p lighting --bench illumination`
//!
//! Each function is timed on a fixed batch of 1024 shading points on the
//! unit sphere, so the numbers are per batch; divide by 1024 for one call.

// `criterion_group!` generates an undocumented `pub fn benches`.
#![allow(missing_docs)]

use criterion::{Criterion, criterion_group, criterion_main};
use lighting::local::{ShadingPoint, local_illumination};
use lighting::{Light, LightingModel, Material, Vec3, lambert, phong};
use std::hint::black_box;

/// 1024 points on the front half of the unit sphere, on a 32 × 32 grid.
fn points() -> Vec<ShadingPoint> {
    let mut points = Vec::new();
    for a in 0..32 {
        for b in 0..32 {
            let x = (a as f32 + 0.5) / 32.0 * 1.4 - 0.7;
            let y = (b as f32 + 0.5) / 32.0 * 1.4 - 0.7;
            let normal = Vec3::new(x, y, (1.0 - x * x - y * y).sqrt()).normalize();
            points.push(ShadingPoint {
                position: normal,
                normal,
                to_viewer: Vec3::Z,
            });
        }
    }
    points
}

/// `m` point lights spread over the upper hemisphere.
fn lights(m: usize) -> Vec<Light> {
    (0..m)
        .map(|k| {
            let phi = k as f32 * 2.399; // the golden angle spreads them evenly
            Light::Point {
                position: Vec3::new(3.0 * phi.cos(), 3.0, 3.0 * phi.sin() + 2.0),
                intensity: Vec3::splat(1.0 / m as f32),
            }
        })
        .collect()
}

fn bench_terms(c: &mut Criterion) {
    let points = points();
    let l = Vec3::new(-1.0, 1.0, 1.0).normalize();
    let k = Vec3::splat(0.5);
    let mut group = c.benchmark_group("terms_x1024");
    group.bench_function("lambert", |b| {
        b.iter(|| {
            points.iter().fold(Vec3::ZERO, |acc, p| {
                acc + lambert::lambert(k, Vec3::ONE, black_box(p.normal), l)
            })
        })
    });
    group.bench_function("phong_specular", |b| {
        b.iter(|| {
            points.iter().fold(Vec3::ZERO, |acc, p| {
                acc + phong::phong_specular(k, 40.0, Vec3::ONE, black_box(p.normal), l, p.to_viewer)
            })
        })
    });
    group.bench_function("blinn_phong_specular", |b| {
        b.iter(|| {
            points.iter().fold(Vec3::ZERO, |acc, p| {
                acc + phong::blinn_phong_specular(
                    k,
                    160.0,
                    Vec3::ONE,
                    black_box(p.normal),
                    l,
                    p.to_viewer,
                )
            })
        })
    });
    group.finish();
}

fn bench_local(c: &mut Criterion) {
    let points = points();
    let material = Material {
        k_s: 0.5,
        shininess: 40.0,
        ..Material::default()
    };
    let mut group = c.benchmark_group("local_illumination_x1024");
    for m in [1, 4, 16] {
        let lights = lights(m);
        for model in [
            LightingModel::Lambert,
            LightingModel::Phong,
            LightingModel::BlinnPhong,
        ] {
            group.bench_function(format!("{model:?}/{m}_lights"), |b| {
                b.iter(|| {
                    points.iter().fold(Vec3::ZERO, |acc, p| {
                        acc + local_illumination(
                            model,
                            &material,
                            Vec3::ONE,
                            Vec3::ONE,
                            &lights,
                            black_box(p),
                        )
                    })
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench_terms, bench_local);
criterion_main!(benches);
