//! Criterion benchmarks of section 5.3.5's structures: building, and tracing the primary-ray benchmark's rays.
//!
//! The rays are those of `shared/bench/primary-rays.md` at 256 × 256 (every
//! 16th pixel of the 1024 × 1024 benchmark, roughly), through the teapot at
//! N = 32 (65,536 triangles); the `bvh` crate traces the same rays with the
//! same watertight triangle test. `examples/primary_rays.rs` is the full
//! benchmark, with checksums.
//!
//! `cargo bench -p raytrace --bench accel -- --warm-up-time 1 --measurement-time 3`

use criterion::{BenchmarkId, Criterion, Throughput, criterion_main};
use raytrace::Ray;
use raytrace::accel::bsp::BspTree;
use raytrace::accel::bvh::Bvh;
use raytrace::accel::kdop::{Kdop7, Kdop13};
use raytrace::accel::kdtree::KdTree;
use raytrace::accel::{Accelerator, Stats};
use raytrace::figures::primary_rays::{PrimaryRays, benchmark_teapot, mesh_triangles};
use raytrace::triangle::Triangle;
use shading::mesh::Up;
use std::hint::black_box;

/// The teapot's tessellation, 32 × 32 quads per patch.
const TEAPOT_N: u32 = 32;

/// The image size of the benchmarked rays.
const SIZE: u32 = 256;

fn scene() -> (Vec<Triangle>, Vec<Ray>) {
    let triangles = mesh_triangles(&benchmark_teapot(TEAPOT_N));
    let rays = PrimaryRays::new(&triangles, Up::Z, SIZE, SIZE).expect("the teapot has triangles");
    let rays = (0..rays.len()).map(|k| rays.ray(k)).collect();
    (triangles, rays)
}

/// A triangle for the `bvh` crate.
struct CrateTriangle {
    triangle: Triangle,
    node_index: usize,
}

impl bvh::aabb::Bounded<f32, 3> for CrateTriangle {
    fn aabb(&self) -> bvh::aabb::Aabb<f32, 3> {
        let [a, b, c] = self.triangle.vertices;
        let (lo, hi) = (a.min(b).min(c), a.max(b).max(c));
        bvh::aabb::Aabb::with_bounds(
            nalgebra::Point3::new(lo.x, lo.y, lo.z),
            nalgebra::Point3::new(hi.x, hi.y, hi.z),
        )
    }
}

impl bvh::bounding_hierarchy::BHShape<f32, 3> for CrateTriangle {
    fn set_bh_node_index(&mut self, index: usize) {
        self.node_index = index;
    }
    fn bh_node_index(&self) -> usize {
        self.node_index
    }
}

fn crate_shapes(triangles: &[Triangle]) -> Vec<CrateTriangle> {
    triangles
        .iter()
        .map(|&triangle| CrateTriangle {
            triangle,
            node_index: 0,
        })
        .collect()
}

fn build(c: &mut Criterion) {
    let (triangles, _) = scene();
    let mut group = c.benchmark_group("build_teapot_n32");
    group.sample_size(10);
    group.bench_function("bvh_median", |b| {
        b.iter(|| Bvh::median(black_box(&triangles)))
    });
    group.bench_function("bvh_sah", |b| b.iter(|| Bvh::sah(black_box(&triangles))));
    group.bench_function("kdop13", |b| b.iter(|| Kdop13::new(black_box(&triangles))));
    group.bench_function("kdtree", |b| b.iter(|| KdTree::new(black_box(&triangles))));
    group.bench_function("bsp", |b| b.iter(|| BspTree::new(black_box(&triangles))));
    group.bench_function("bvh_crate", |b| {
        b.iter(|| {
            let mut shapes = crate_shapes(&triangles);
            bvh::bvh::Bvh::build(black_box(&mut shapes))
        })
    });
    group.finish();
}

/// Benchmarks the nearest hit of every ray through `accel`.
fn bench_trace(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    accel: &dyn Accelerator,
    rays: &[Ray],
) {
    group.bench_function(BenchmarkId::from_parameter(accel.name()), |b| {
        b.iter(|| {
            let mut stats = Stats::default();
            rays.iter()
                .filter_map(|ray| accel.closest_hit(ray, 0.0, f32::INFINITY, &mut stats))
                .count()
        })
    });
}

fn trace(c: &mut Criterion) {
    let (triangles, rays) = scene();
    let mut group = c.benchmark_group("trace_teapot_n32");
    group.throughput(Throughput::Elements(rays.len() as u64));
    group.sample_size(10);
    bench_trace(&mut group, &Bvh::median(&triangles), &rays);
    bench_trace(&mut group, &Bvh::sah(&triangles), &rays);
    bench_trace(&mut group, &Kdop7::new(&triangles), &rays);
    bench_trace(&mut group, &KdTree::new(&triangles), &rays);
    bench_trace(&mut group, &BspTree::new(&triangles), &rays);
    let mut shapes = crate_shapes(&triangles);
    let crate_bvh = bvh::bvh::Bvh::build(&mut shapes);
    group.bench_function(BenchmarkId::from_parameter("bvh_crate"), |b| {
        b.iter(|| {
            let mut hits = 0;
            for ray in &rays {
                let o = nalgebra::Point3::new(ray.origin.x, ray.origin.y, ray.origin.z);
                let d = nalgebra::Vector3::new(ray.direction.x, ray.direction.y, ray.direction.z);
                let crate_ray = bvh::ray::Ray::new(o, d);
                let mut t_max = f32::INFINITY;
                for shape in crate_bvh.traverse_iterator(&crate_ray, &shapes) {
                    if let Some(hit) = shape.triangle.intersect_watertight(ray, 0.0, t_max) {
                        t_max = hit.t;
                    }
                }
                hits += usize::from(t_max.is_finite());
            }
            hits
        })
    });
    group.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::{build, trace};
    criterion::criterion_group!(benches, build, trace);
}
criterion_main!(groups::benches);
