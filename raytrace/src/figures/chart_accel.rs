//! Chart 5.3.2: what each acceleration structure costs to build and saves
//! per ray, from a thousand to a million triangles (section 5.3.5).
//!
//! For every structure of `raytrace::accel` (brute force only up to 16,384
//! triangles, the BSP auto-partition up to 65,536, the k-DOPs, the kd-tree and the octree up to 262,144) and
//! four families of scenes, it measures the build time, the trace time per
//! primary ray (one thread, the best of 3 passes; a structure so slow that
//! a pass would take more than 0.05 s traces every 2nd ... 64th ray, once), the node tests (boxes, slabs, cells or
//! nodes visited) and primitive tests per ray, and the memory:
//!
//! - **teapot**: the benchmark teapot of `shared/bench/primary-rays.md`
//!   at N = 4 ... 128 quads per patch, 1,024 to 1,048,576 triangles;
//! - **scattered**: small random triangles (edge about half their mean
//!   spacing) in a cube, 1k to 262k;
//! - **fan**: one cone of long thin triangles that all meet at the apex,
//!   1k to 16k: every cell or box that holds the apex holds them all;
//! - **stadium**: the teapot at N = 8 ... 64 inside a closed box 100 times
//!   its size (12 big triangles): the *teapot in a stadium*.
//!
//! The rays are the benchmark camera's (framing the teapot, for the
//! stadium too) at 128 × 128. Every structure's hits are checked against
//! the first structure's (brute force, or the median BVH above 16k triangles):
//! the example fails if more than 0.1% of the rays disagree.
//!
//! It also redoes the chapter's estimate (1280 × 1024 pixels × 5 rays × 4
//! levels × 100,000 objects) for the teapot at N = 40, 102,400 triangles:
//! tests per primary ray counted for each structure, times the
//! 1280 · 1024 · 5 · 4 rays of one image.
//!
//! What to look for (`docs/src/raytrace_accel.md` quotes one run): brute
//! force grows as N, every structure as about log N per ray, and the SAH
//! BVH is the fastest on the teapot; the grid matches it on the scattered
//! triangles, collapses in the stadium (the teapot falls into a handful of
//! cells: as many tests as brute force), and is the best on the fan, where
//! every box of a sliver reaches the apex and the box hierarchies and the
//! kd-tree test hundreds to thousands of triangles per ray; the kd-tree and
//! the octree cost the most to build.
//!
//! `cargo run --release -p raytrace --example chart_accel` writes
//! `out/raytrace/chart_accel.csv` (columns
//! `structure,triangles,build_seconds,trace_seconds,node_tests_per_ray,primitive_tests_per_ray,bytes`;
//! `structure` is `name@scene`, e.g. `grid@teapot`; `trace_seconds` is per
//! ray), `chart_accel.svg` (the teapot: four panels), `chart_accel_scenes.svg`
//! (the other scenes) and `chart_accel_estimate.csv` (the estimate).

use crate::accel::bsp::BspTree;
use crate::accel::bvh::Bvh;
use crate::accel::grid::UniformGrid;
use crate::accel::kdop::{Kdop3, Kdop7, Kdop13};
use crate::accel::kdtree::KdTree;
use crate::accel::octree::Octree;
use crate::accel::{Accelerator, BruteForce, Stats};
use crate::figures::primary_rays::{PrimaryRays, benchmark_teapot, mesh_triangles};
use crate::triangle::Triangle;
use glam::Vec3;
use lighting::chart::{AxisUnit, Panel, Series, plot_log_log_panels};
use lighting::figure::{Figure, FigureOutput};
use lighting::output::write_text;
use lighting::random::SplitMix64;
use shading::mesh::Up;
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "chart_accel",
    label: "Chart 5.3.2",
    caption: "Acceleration structures against the number of triangles (1k to 1M), \
    log-log: build time, trace time per primary ray, node and primitive tests per ray, for the \
    teapot, scattered triangles, a fan of slivers and the teapot in a stadium. Brute force grows \
    as N, every structure about as log N; the grid fails in the stadium and at the fan's apex.",
    render,
};

/// Image width and height of the primary rays traced per scene.
const RAYS_PER_SIDE: u32 = 128;
/// About how long one timed pass over the rays may take, in seconds; slow structures trace a subset.
const PASS_SECONDS: f64 = 0.05;
/// Timed passes over the rays; the fastest is reported.
const PASSES: usize = 3;

/// How to build one structure.
type Build = fn(&[Triangle]) -> Box<dyn Accelerator>;

/// Every structure, by its `name()`, with the largest scene it is charted on (to keep the chart fast).
const STRUCTURES: [(&str, Build, usize); 10] = [
    ("brute_force", |t| Box::new(BruteForce::new(t)), 16_384),
    ("bvh_median", |t| Box::new(Bvh::median(t)), 1 << 20),
    ("bvh_sah", |t| Box::new(Bvh::sah(t)), 1 << 20),
    ("kdop3", |t| Box::new(Kdop3::new(t)), 1 << 18),
    ("kdop7", |t| Box::new(Kdop7::new(t)), 1 << 18),
    ("kdop13", |t| Box::new(Kdop13::new(t)), 1 << 18),
    ("grid", |t| Box::new(UniformGrid::new(t)), 1 << 20),
    ("kdtree", |t| Box::new(KdTree::new(t)), 1 << 18),
    ("bsp", |t| Box::new(BspTree::new(t)), 1 << 16),
    ("octree", |t| Box::new(Octree::new(t)), 1 << 18),
];

/// The scene families.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Family {
    Teapot,
    Scattered,
    Fan,
    Stadium,
}

impl Family {
    fn name(self) -> &'static str {
        match self {
            Family::Teapot => "teapot",
            Family::Scattered => "scattered",
            Family::Fan => "fan",
            Family::Stadium => "stadium",
        }
    }

    /// The sizes charted: N quads per patch for the teapots, triangle counts otherwise.
    fn sizes(self) -> &'static [u32] {
        match self {
            Family::Teapot => &[4, 8, 16, 32, 64, 128],
            Family::Scattered => &[1 << 10, 1 << 12, 1 << 14, 1 << 16, 1 << 18],
            Family::Fan => &[1 << 10, 1 << 12, 1 << 14],
            Family::Stadium => &[8, 16, 32, 64],
        }
    }

    /// The scene's triangles, and the triangles the camera frames.
    fn scene(self, size: u32) -> (Vec<Triangle>, Vec<Triangle>) {
        match self {
            Family::Teapot => {
                let t = mesh_triangles(&benchmark_teapot(size));
                (t.clone(), t)
            }
            Family::Scattered => {
                let t = scattered(size as usize, 5335);
                (t.clone(), t)
            }
            Family::Fan => {
                let t = fan(size as usize);
                (t.clone(), t)
            }
            Family::Stadium => {
                let teapot = mesh_triangles(&benchmark_teapot(size));
                let mut all = teapot.clone();
                all.extend(stadium(100.0 * 3.15));
                (all, teapot)
            }
        }
    }
}

/// `count` small triangles at random in the cube `[−1, 1]³`, edges about half the mean spacing.
fn scattered(count: usize, seed: u64) -> Vec<Triangle> {
    let mut rng = SplitMix64::new(seed);
    let mut point = |scale: f32| {
        Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 2.0 * scale - scale
    };
    let size = 0.5 * 2.0 / (count as f32).cbrt();
    (0..count)
        .map(|_| {
            let c = point(1.0);
            Triangle::new(c + point(size), c + point(size), c + point(size))
        })
        .collect()
}

/// A cone of `count` slivers: apex `(0, 0, 2)`, base the unit circle at `z = 0`.
fn fan(count: usize) -> Vec<Triangle> {
    let apex = Vec3::new(0.0, 0.0, 2.0);
    let rim = |k: usize| {
        let a = std::f32::consts::TAU * k as f32 / count as f32;
        Vec3::new(a.cos(), a.sin(), 0.0)
    };
    (0..count)
        .map(|k| Triangle::new(apex, rim(k), rim(k + 1)))
        .collect()
}

/// A closed box `[−h, h]² × [−h/4, h]` of 12 triangles around the teapot.
fn stadium(h: f32) -> Vec<Triangle> {
    let lo = Vec3::new(-h, -h, -0.25 * h);
    let hi = Vec3::splat(h);
    let corner = |k: usize| {
        Vec3::new(
            if k & 1 != 0 { hi.x } else { lo.x },
            if k & 2 != 0 { hi.y } else { lo.y },
            if k & 4 != 0 { hi.z } else { lo.z },
        )
    };
    let faces = [
        [0, 2, 6, 4],
        [1, 5, 7, 3],
        [0, 4, 5, 1],
        [2, 3, 7, 6],
        [0, 1, 3, 2],
        [4, 6, 7, 5],
    ];
    faces
        .iter()
        .flat_map(|&[a, b, c, d]| {
            [
                Triangle::new(corner(a), corner(b), corner(c)),
                Triangle::new(corner(a), corner(c), corner(d)),
            ]
        })
        .collect()
}

/// One structure measured on one scene.
#[derive(Clone, Debug)]
struct Row {
    structure: String,
    family: Family,
    triangles: usize,
    build_seconds: f64,
    trace_seconds: f64,
    node_tests_per_ray: f64,
    primitive_tests_per_ray: f64,
    bytes: usize,
}

/// The rays a structure traces: every ray, or every `stride`-th one.
fn ray_indices(rays: &PrimaryRays, stride: usize) -> Vec<usize> {
    (0..rays.len()).step_by(stride).collect()
}

/// Traces the rays `0, stride, 2·stride, ...`: (best seconds per ray, stats of one pass, hit t per ray, stride).
///
/// The stride (a power of two) is chosen by a first pass over every 64th
/// ray so that one pass takes about [`PASS_SECONDS`]; when every ray is
/// traced, the best of [`PASSES`] passes is kept.
fn trace(structure: &dyn Accelerator, rays: &PrimaryRays) -> (f64, Stats, Vec<f32>, usize) {
    let run = |stride: usize, stats: &mut Stats| {
        let start = Instant::now();
        let hits: Vec<f32> = ray_indices(rays, stride)
            .into_iter()
            .map(|i| {
                structure
                    .closest_hit(&rays.ray(i), 0.0, f32::INFINITY, stats)
                    .map_or(f32::INFINITY, |h| h.t)
            })
            .collect();
        let seconds = start.elapsed().as_secs_f64() / hits.len() as f64;
        (seconds, hits)
    };
    let (probe, _) = run(64, &mut Stats::default());
    let mut stride = 1;
    while stride < 64 && probe * (rays.len() / stride) as f64 > PASS_SECONDS {
        stride *= 2;
    }
    let passes = if stride == 1 { PASSES } else { 1 };
    let mut best = f64::INFINITY;
    let mut stats = Stats::default();
    let mut hits = Vec::new();
    for _ in 0..passes {
        stats = Stats::default();
        let (seconds, h) = run(stride, &mut stats);
        best = best.min(seconds);
        hits = h;
    }
    (best, stats, hits, stride)
}

/// Whether a structure is charted on a scene: up to its size limit, and not the octree on the larger fans.
///
/// The octree cuts every cube holding more than 8 triangles, and near the
/// fan's apex every cube holds more: at 16k slivers it builds for seconds
/// into hundreds of megabytes (the failure is charted at 1k and 4k).
fn charted(name: &str, max_triangles: usize, family: Family, triangles: usize) -> bool {
    triangles <= max_triangles && !(name == "octree" && family == Family::Fan && triangles > 4096)
}

/// Measures every structure on one scene, checking each one's hits against the first's.
fn measure(family: Family, size: u32) -> Result<Vec<Row>, Box<dyn Error>> {
    let (triangles, framed) = family.scene(size);
    let rays = PrimaryRays::new(&framed, Up::Z, RAYS_PER_SIDE, RAYS_PER_SIDE)
        .ok_or("a scene without triangles")?;
    let mut rows = Vec::new();
    // The first structure's hit t of every ray (brute force's on its subset).
    let mut reference: Option<(usize, Vec<f32>)> = None;
    for (name, build, max_triangles) in STRUCTURES {
        if !charted(name, max_triangles, family, triangles.len()) {
            continue;
        }
        let start = Instant::now();
        let structure = build(&triangles);
        let build_seconds = start.elapsed().as_secs_f64();
        let (trace_seconds, stats, hits, stride) = trace(structure.as_ref(), &rays);
        let indices = ray_indices(&rays, stride);
        match &reference {
            None => reference = Some((stride, hits)),
            Some((ref_stride, ref_hits)) => {
                let mut disagree = 0;
                let mut compared = 0;
                for (k, &i) in indices.iter().enumerate() {
                    if i % ref_stride == 0 {
                        compared += 1;
                        let (a, b) = (hits[k], ref_hits[i / ref_stride]);
                        let same = a == b || (a - b).abs() <= 1e-4 * b.abs();
                        disagree += usize::from(!same);
                    }
                }
                if disagree * 1000 > compared {
                    return Err(format!(
                        "{name} on {} ({} triangles): {disagree} of {compared} rays disagree",
                        family.name(),
                        triangles.len()
                    )
                    .into());
                }
            }
        }
        let per_ray = |n: u64| n as f64 / indices.len() as f64;
        rows.push(Row {
            structure: name.to_owned(),
            family,
            triangles: triangles.len(),
            build_seconds,
            trace_seconds,
            node_tests_per_ray: per_ray(stats.node_tests),
            primitive_tests_per_ray: per_ray(stats.primitive_tests),
            bytes: structure.memory_bytes(),
        });
    }
    Ok(rows)
}

/// The CSV of all rows, columns `structure,triangles,build_seconds,trace_seconds,node_tests_per_ray,primitive_tests_per_ray,bytes`.
fn csv(rows: &[Row]) -> String {
    let mut text = String::from(
        "structure,triangles,build_seconds,trace_seconds,node_tests_per_ray,primitive_tests_per_ray,bytes\n",
    );
    for r in rows {
        let _ = writeln!(
            text,
            "{}@{},{},{:e},{:e},{},{},{}",
            r.structure,
            r.family.name(),
            r.triangles,
            r.build_seconds,
            r.trace_seconds,
            r.node_tests_per_ray,
            r.primitive_tests_per_ray,
            r.bytes
        );
    }
    text
}

/// A panel of one quantity against the triangle count, one series per structure.
fn panel(
    rows: &[Row],
    family: Family,
    title: &str,
    y_label: &str,
    y_unit: AxisUnit,
    value: fn(&Row) -> f64,
) -> Panel {
    let series = STRUCTURES
        .iter()
        .map(|(name, _, _)| Series {
            name: (*name).to_owned(),
            points: rows
                .iter()
                .filter(|r| r.family == family && r.structure == *name)
                .map(|r| (r.triangles as f64, value(r)))
                .collect(),
        })
        .filter(|s| !s.points.is_empty())
        .collect();
    Panel {
        title: format!("{}: {title}", family.name()),
        x_label: "triangles".into(),
        x_unit: AxisUnit::Count,
        y_label: y_label.into(),
        y_unit,
        series,
    }
}

/// The chapter's estimate redone: tests per primary ray on the 102,400-triangle teapot, times one image's rays.
fn estimate() -> Result<String, Box<dyn Error>> {
    /// The chapter's rays for one image: 1280 × 1024 pixels × 5 rays × 4 levels.
    const IMAGE_RAYS: f64 = 1280.0 * 1024.0 * 5.0 * 4.0;
    let triangles = mesh_triangles(&benchmark_teapot(40));
    let rays = PrimaryRays::new(&triangles, Up::Z, 320, 256).ok_or("no triangles")?;
    let mut text = String::from(
        "structure,triangles,node_tests_per_ray,primitive_tests_per_ray,tests_per_ray,tests_per_image\n",
    );
    for (name, build, _) in STRUCTURES {
        let stride = if name == "brute_force" { 256 } else { 1 };
        let structure = build(&triangles);
        let mut stats = Stats::default();
        let indices = ray_indices(&rays, stride);
        for &i in &indices {
            structure.closest_hit(&rays.ray(i), 0.0, f32::INFINITY, &mut stats);
        }
        let node = stats.node_tests as f64 / indices.len() as f64;
        let primitive = stats.primitive_tests as f64 / indices.len() as f64;
        let _ = writeln!(
            text,
            "{name},{},{node:.1},{primitive:.1},{:.1},{:.3e}",
            triangles.len(),
            node + primitive,
            (node + primitive) * IMAGE_RAYS
        );
    }
    Ok(text)
}

/// Writes the files into `out_dir` and returns their paths (SVGs first).
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let families = [
        Family::Teapot,
        Family::Scattered,
        Family::Fan,
        Family::Stadium,
    ];
    let mut rows = Vec::new();
    for family in families {
        for &size in family.sizes() {
            rows.extend(measure(family, size)?);
        }
    }
    let teapot = vec![
        panel(
            &rows,
            Family::Teapot,
            "build time",
            "build time",
            AxisUnit::Seconds,
            |r| r.build_seconds,
        ),
        panel(
            &rows,
            Family::Teapot,
            "trace time per ray (1 thread)",
            "time per ray",
            AxisUnit::Seconds,
            |r| r.trace_seconds,
        ),
        panel(
            &rows,
            Family::Teapot,
            "node tests per ray",
            "node tests",
            AxisUnit::Count,
            |r| r.node_tests_per_ray,
        ),
        panel(
            &rows,
            Family::Teapot,
            "primitive tests per ray",
            "triangle tests",
            AxisUnit::Count,
            |r| r.primitive_tests_per_ray,
        ),
    ];
    let mut others = Vec::new();
    for family in [Family::Scattered, Family::Fan, Family::Stadium] {
        others.push(panel(
            &rows,
            family,
            "trace time per ray",
            "time per ray",
            AxisUnit::Seconds,
            |r| r.trace_seconds,
        ));
        others.push(panel(
            &rows,
            family,
            "primitive tests per ray",
            "triangle tests",
            AxisUnit::Count,
            |r| r.primitive_tests_per_ray,
        ));
    }
    let svg = out_dir.join(format!("{}.svg", FIGURE.name));
    let scenes_svg = out_dir.join("chart_accel_scenes.svg");
    let csv_path = out_dir.join(format!("{}.csv", FIGURE.name));
    let estimate_path = out_dir.join("chart_accel_estimate.csv");
    plot_log_log_panels(
        &svg,
        "Acceleration structures on the teapot (128x128 primary rays)",
        &teapot,
        2,
    )?;
    plot_log_log_panels(
        &scenes_svg,
        "Scattered triangles, a fan of slivers, the teapot in a stadium",
        &others,
        2,
    )?;
    write_text(&csv_path, &csv(&rows))?;
    write_text(&estimate_path, &estimate()?)?;
    Ok(FigureOutput {
        files: vec![svg, scenes_svg, csv_path, estimate_path],
        measured: measured(&rows),
    })
}

/// The caption's numbers from this run, on the teapot: how the tests per ray
/// of each structure grow from the smallest mesh to the largest it is
/// charted on, and which structure traces a ray fastest on the largest mesh.
fn measured(rows: &[Row]) -> String {
    let teapot: Vec<&Row> = rows.iter().filter(|r| r.family == Family::Teapot).collect();
    let tests = |r: &Row| r.node_tests_per_ray + r.primitive_tests_per_ray;
    let mut growth = Vec::new();
    for (name, _, _) in STRUCTURES {
        let mine: Vec<&&Row> = teapot.iter().filter(|r| r.structure == name).collect();
        if let (Some(first), Some(last)) = (mine.first(), mine.last()) {
            growth.push(format!(
                "{name} x{:.1} ({} to {} triangles)",
                tests(last) / tests(first),
                first.triangles,
                last.triangles
            ));
        }
    }
    let largest = teapot.iter().map(|r| r.triangles).max().unwrap_or(0);
    let fastest = teapot
        .iter()
        .filter(|r| r.triangles == largest)
        .min_by(|a, b| a.trace_seconds.total_cmp(&b.trace_seconds));
    let fastest = fastest.map_or(String::from("none"), |r| {
        format!("{} ({:.2} µs per ray)", r.structure, r.trace_seconds * 1e6)
    });
    format!(
        "Measured on the teapot, the growth of the tests (node + primitive) per ray from the \
         smallest mesh to the largest charted: {}; the fastest per ray at {largest} triangles is \
         {fastest}.",
        growth.join(", ")
    )
}
