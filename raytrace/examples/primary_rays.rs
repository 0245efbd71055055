//! Section 5.3.5's benchmark: primary rays through a mesh, traced by every acceleration structure and by the `bvh` crate.
//!
//! The scene, camera and rays are those of `shared/bench/primary-rays.md`,
//! bit for bit ([`raytrace::figures::primary_rays`]): the printed `ray_hash`
//! must equal the table's, and `hits` and `tsum` must match it up to the
//! handful of rays that graze a shared edge.
//!
//! ```text
//! cargo run --release -p raytrace --example primary_rays -- ../shared/models/bunny.obj --up y
//! cargo run --release -p raytrace --example primary_rays -- --teapot 32
//! ```
//!
//! Options: `--up y|z` (the mesh's up axis; default y for a file, z for the
//! teapot), `--teapot N` (the benchmark's teapot at N × N quads per patch
//! instead of a file), `--width W --height H` (default 1024 × 1024),
//! `--repeat R` (timed repetitions, default 5; the median is printed),
//! `--threads T` (the multi-threaded lines; default all cores), `--only
//! NAME,NAME` (just these structures), `--brute-force` (also trace brute
//! force: minutes on a big mesh).
//!
//! Each structure prints one line, single-threaded and then with all cores:
//! `structure=<name> threads=<t> build_ms=<x> build_cpu_ms=<x> mrays_per_s=<y> hits=<n> tsum=<t> ray_hash=<hex>`
//! plus, single-threaded, `cpu_mrays_per_s` (rays per CPU second of the tracing
//! thread, from `/proc/thread-self/schedstat`, which a busy machine disturbs
//! less than wall time) and the counted tests per ray. The trace order is the benchmark's: 8 × 8
//! tiles in row-major order, rays row-major inside a tile; with several
//! threads the tiles are handed out by an atomic counter, and each thread
//! keeps its tiles' results in its own buffer (no shared cache lines).
//! The machine's load (`/proc/loadavg`) is printed before and after: the
//! machine is shared, and a busy second core halves the wall-clock rates.

use raytrace::Ray;
use raytrace::accel::bvh::Bvh;
use raytrace::accel::kdop::{Kdop3, Kdop7, Kdop13};
use raytrace::accel::{Accelerator, BruteForce, PrimitiveHit, Stats};
use raytrace::figures::primary_rays::{
    Checksums, DEFAULT_SIZE, PrimaryRays, benchmark_teapot, mesh_triangles,
};
use raytrace::triangle::Triangle;
use shading::mesh::Mesh;
use shading::mesh::Up;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The benchmark's tile edge, 8 pixels.
const TILE: u32 = 8;

/// The command line.
struct Options {
    mesh: Mesh,
    scene: String,
    up: Up,
    width: u32,
    height: u32,
    repeat: usize,
    threads: usize,
    only: Option<Vec<String>>,
    brute_force: bool,
}

/// The up axis of the mesh's file.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum UpArg {
    /// y up (OBJ files).
    Y,
    /// z up (the benchmark teapot).
    Z,
}

/// Times the acceleration structures' primary rays on a mesh (the benchmark of section 5.3.5).
#[derive(clap::Parser, Debug)]
#[command(name = "primary_rays")]
#[command(group(clap::ArgGroup::new("input").required(true).args(["mesh", "teapot"])))]
struct Args {
    /// The mesh, an OBJ file [or --teapot].
    #[arg(value_name = "MESH.obj")]
    mesh: Option<String>,
    /// The benchmark's teapot at N x N quads per patch, in place of a file.
    #[arg(long, value_name = "N")]
    teapot: Option<u32>,
    /// The up axis [default: y for a file, z for the teapot].
    #[arg(long, value_enum)]
    up: Option<UpArg>,
    /// The image's width.
    #[arg(long, value_name = "W", default_value_t = DEFAULT_SIZE, value_parser = clap::value_parser!(u32).range(1..))]
    width: u32,
    /// The image's height.
    #[arg(long, value_name = "H", default_value_t = DEFAULT_SIZE, value_parser = clap::value_parser!(u32).range(1..))]
    height: u32,
    /// Runs of each structure (the median is reported).
    #[arg(long, value_name = "R", default_value_t = 5, value_parser = clap::value_parser!(u64).range(1..))]
    repeat: u64,
    /// Threads [default: all cores].
    #[arg(long, value_name = "T", value_parser = clap::value_parser!(u64).range(1..))]
    threads: Option<u64>,
    /// Only these structures, comma-separated [default: all].
    #[arg(long, value_name = "NAME,NAME", value_delimiter = ',')]
    only: Option<Vec<String>>,
    /// Also time the brute-force search.
    #[arg(long)]
    brute_force: bool,
}

/// The arguments; exits with 2 and the usage on a usage error, with 2 and the reason on a bad mesh.
fn parse_options() -> Options {
    let args = <Args as clap::Parser>::parse();
    let (mesh, scene, default_up) = match (args.teapot, &args.mesh) {
        (Some(n), _) => (benchmark_teapot(n), format!("teapot-n{n}"), Up::Z),
        (None, Some(path)) => {
            let mesh = Mesh::load_obj(path).unwrap_or_else(|e| {
                eprintln!("primary_rays: {e}");
                std::process::exit(2)
            });
            let name = std::path::Path::new(path)
                .file_stem()
                .map_or(path.clone(), |s| s.to_string_lossy().into_owned());
            (mesh, name, Up::Y)
        }
        (None, None) => unreachable!("clap requires a mesh or --teapot"),
    };
    let up = match args.up {
        Some(UpArg::Y) => Up::Y,
        Some(UpArg::Z) => Up::Z,
        None => default_up,
    };
    Options {
        mesh,
        scene,
        up,
        width: args.width,
        height: args.height,
        repeat: args.repeat as usize,
        threads: args.threads.map_or_else(
            || std::thread::available_parallelism().map_or(1, |n| n.get()),
            |t| t as usize,
        ),
        only: args.only,
        brute_force: args.brute_force,
    }
}

/// `/proc/loadavg`'s first three numbers, or `unknown`.
fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg").map_or("unknown".into(), |s| {
        s.split_whitespace().take(3).collect::<Vec<_>>().join(",")
    })
}

/// The CPU time this thread has used (Linux's `/proc/thread-self/schedstat`), if known.
fn thread_cpu_time() -> Option<Duration> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let nanos: u64 = text.split_whitespace().next()?.parse().ok()?;
    Some(Duration::from_nanos(nanos))
}

fn median(mut xs: Vec<f64>) -> f64 {
    xs.sort_by(f64::total_cmp);
    xs[xs.len() / 2]
}

/// One traced tile: its index and the nearest `t` of each of its (up to 64) rays, row-major.
type TileResult = (usize, [f32; (TILE * TILE) as usize]);

/// Traces the tiles handed out by `next` until none is left; returns their results and the tests counted.
fn trace_tiles(
    accel: &dyn Accelerator,
    rays: &PrimaryRays,
    next: &AtomicUsize,
) -> (Vec<TileResult>, Stats) {
    let tiles_x = rays.width.div_ceil(TILE);
    let tiles = (tiles_x * rays.height.div_ceil(TILE)) as usize;
    let mut results = Vec::with_capacity(tiles);
    let mut stats = Stats::default();
    loop {
        let tile = next.fetch_add(1, Ordering::Relaxed);
        if tile >= tiles {
            break;
        }
        let (x0, y0) = (
            (tile as u32 % tiles_x) * TILE,
            (tile as u32 / tiles_x) * TILE,
        );
        let mut t = [f32::INFINITY; (TILE * TILE) as usize];
        for y in y0..(y0 + TILE).min(rays.height) {
            for x in x0..(x0 + TILE).min(rays.width) {
                let ray = rays.ray((y * rays.width + x) as usize);
                if let Some(hit) = accel.closest_hit(&ray, 0.0, f32::INFINITY, &mut stats) {
                    t[((y - y0) * TILE + (x - x0)) as usize] = hit.t;
                }
            }
        }
        results.push((tile, t));
    }
    (results, stats)
}

/// What one trace measured.
struct Traced {
    /// Wall-clock seconds.
    seconds: f64,
    /// CPU seconds of the tracing thread (single-threaded traces only, where known).
    cpu_seconds: Option<f64>,
    /// Every ray's nearest `t`, in index order (`+∞` for a miss).
    t: Vec<f32>,
    /// The tests counted.
    stats: Stats,
}

/// Traces every ray with `threads` threads.
fn trace(accel: &dyn Accelerator, rays: &PrimaryRays, threads: usize) -> Traced {
    let next = AtomicUsize::new(0);
    let start = Instant::now();
    let cpu_start = thread_cpu_time();
    let mut cpu_seconds = None;
    let parts: Vec<(Vec<TileResult>, Stats)> = if threads == 1 {
        let part = trace_tiles(accel, rays, &next);
        if let (Some(a), Some(b)) = (cpu_start, thread_cpu_time()) {
            cpu_seconds = Some((b - a).as_secs_f64());
        }
        vec![part]
    } else {
        std::thread::scope(|s| {
            let handles: Vec<_> = (0..threads)
                .map(|_| s.spawn(|| trace_tiles(accel, rays, &next)))
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().expect("a tracing thread panicked"))
                .collect()
        })
    };
    let seconds = start.elapsed().as_secs_f64();
    let tiles_x = rays.width.div_ceil(TILE);
    let mut t = vec![f32::INFINITY; rays.len()];
    let mut stats = Stats::default();
    for (results, part) in parts {
        stats += part;
        for (tile, values) in results {
            let (x0, y0) = (
                (tile as u32 % tiles_x) * TILE,
                (tile as u32 / tiles_x) * TILE,
            );
            for y in y0..(y0 + TILE).min(rays.height) {
                for x in x0..(x0 + TILE).min(rays.width) {
                    t[(y * rays.width + x) as usize] =
                        values[((y - y0) * TILE + (x - x0)) as usize];
                }
            }
        }
    }
    Traced {
        seconds,
        cpu_seconds,
        t,
        stats,
    }
}

/// A triangle as the `bvh` crate wants a shape: its box and the node it sits in.
struct CrateTriangle {
    triangle: Triangle,
    index: u32,
    node_index: usize,
}

fn point(v: glam::Vec3) -> nalgebra::Point3<f32> {
    nalgebra::Point3::new(v.x, v.y, v.z)
}

impl bvh::aabb::Bounded<f32, 3> for CrateTriangle {
    fn aabb(&self) -> bvh::aabb::Aabb<f32, 3> {
        let [a, b, c] = self.triangle.vertices;
        bvh::aabb::Aabb::with_bounds(point(a.min(b).min(c)), point(a.max(b).max(c)))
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

/// How the `bvh` crate is asked for a ray's candidates.
#[derive(Clone, Copy, PartialEq, Eq)]
enum CrateQuery {
    /// `traverse_iterator`: every triangle whose box the ray meets, in tree order, all tested.
    Iterator,
    /// `nearest_traverse_iterator`: boxes in order of entry distance, stopping at the first box beyond the nearest hit.
    Nearest,
}

/// The `bvh` crate (0.13, SAH build, one triangle per leaf) behind our trait, with the same watertight triangle test.
struct CrateBvh {
    bvh: bvh::bvh::Bvh<f32, 3>,
    shapes: Vec<CrateTriangle>,
    query: CrateQuery,
}

impl Accelerator for CrateBvh {
    fn name(&self) -> String {
        match self.query {
            CrateQuery::Iterator => "bvh_crate".into(),
            CrateQuery::Nearest => "bvh_crate_nearest".into(),
        }
    }

    fn closest_hit(
        &self,
        ray: &Ray,
        t_min: f32,
        mut t_max: f32,
        stats: &mut Stats,
    ) -> Option<PrimitiveHit> {
        let crate_ray = bvh::ray::Ray::new(
            point(ray.origin),
            nalgebra::Vector3::new(ray.direction.x, ray.direction.y, ray.direction.z),
        );
        let mut nearest = None;
        let mut test = |shape: &CrateTriangle, t_max: &mut f32| {
            stats.primitive_tests += 1;
            if let Some(hit) = shape.triangle.intersect_watertight(ray, t_min, *t_max) {
                *t_max = hit.t;
                nearest = Some(PrimitiveHit {
                    t: hit.t,
                    primitive: shape.index,
                });
            }
        };
        match self.query {
            CrateQuery::Iterator => {
                for shape in self.bvh.traverse_iterator(&crate_ray, &self.shapes) {
                    test(shape, &mut t_max);
                }
            }
            CrateQuery::Nearest => {
                for shape in self.bvh.nearest_traverse_iterator(&crate_ray, &self.shapes) {
                    use bvh::aabb::Bounded;
                    match crate_ray.intersection_slice_for_aabb(&shape.aabb()) {
                        Some((enter, _)) if enter > t_max => break,
                        _ => test(shape, &mut t_max),
                    }
                }
            }
        }
        nearest
    }

    fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32, stats: &mut Stats) -> bool {
        self.closest_hit(ray, t_min, t_max, stats).is_some()
    }

    fn memory_bytes(&self) -> usize {
        self.bvh.nodes.len() * size_of::<bvh::bvh::BvhNode<f32, 3>>()
    }
}

/// A named way to build a structure.
type Builder = (&'static str, fn(&[Triangle]) -> Box<dyn Accelerator>);

fn crate_bvh(triangles: &[Triangle], query: CrateQuery) -> Box<dyn Accelerator> {
    let mut shapes: Vec<CrateTriangle> = triangles
        .iter()
        .zip(0..)
        .map(|(&triangle, index)| CrateTriangle {
            triangle,
            index,
            node_index: 0,
        })
        .collect();
    let bvh = bvh::bvh::Bvh::build(&mut shapes);
    Box::new(CrateBvh { bvh, shapes, query })
}

fn builders(brute_force: bool) -> Vec<Builder> {
    let mut list: Vec<Builder> = vec![
        ("bvh_median", |t| Box::new(Bvh::median(t))),
        ("bvh_sah", |t| Box::new(Bvh::sah(t))),
        ("kdop3", |t| Box::new(Kdop3::new(t))),
        ("kdop7", |t| Box::new(Kdop7::new(t))),
        ("kdop13", |t| Box::new(Kdop13::new(t))),
        // The other structures of section 5.3.5 (grid, kd-tree, octree) go here.
        ("bvh_crate", |t| crate_bvh(t, CrateQuery::Iterator)),
        ("bvh_crate_nearest", |t| crate_bvh(t, CrateQuery::Nearest)),
    ];
    if brute_force {
        list.insert(0, ("brute_force", |t| Box::new(BruteForce::new(t))));
    }
    list
}

fn main() {
    let options = parse_options();
    let triangles = mesh_triangles(&options.mesh);
    let Some(rays) = PrimaryRays::new(&triangles, options.up, options.width, options.height) else {
        eprintln!("primary_rays: the mesh has no triangles");
        std::process::exit(2)
    };
    let ray_hash = format!("{:016x}", rays.ray_hash());
    println!(
        "scene={} triangles={} width={} height={} eye=({:.17}, {:.17}, {:.17}) look_at=({:.17}, {:.17}, {:.17}) ray_hash={ray_hash} loadavg={}",
        options.scene,
        triangles.len(),
        rays.width,
        rays.height,
        rays.eye.x,
        rays.eye.y,
        rays.eye.z,
        rays.look_at.x,
        rays.look_at.y,
        rays.look_at.z,
        load_average()
    );
    let mut thread_counts = vec![1];
    if options.threads > 1 {
        thread_counts.push(options.threads);
    }
    for (name, build) in builders(options.brute_force) {
        if options
            .only
            .as_ref()
            .is_some_and(|only| !only.iter().any(|o| o == name))
        {
            continue;
        }
        // The build: median wall and CPU time of up to `repeat` builds (one for brute force).
        let builds = if name == "brute_force" {
            1
        } else {
            options.repeat.min(3)
        };
        let (mut wall, mut cpu) = (Vec::new(), Vec::new());
        let mut accel = None;
        for _ in 0..builds {
            drop(accel.take());
            let (cpu0, start) = (thread_cpu_time(), Instant::now());
            accel = Some(build(&triangles));
            wall.push(start.elapsed().as_secs_f64() * 1e3);
            if let (Some(a), Some(b)) = (cpu0, thread_cpu_time()) {
                cpu.push((b - a).as_secs_f64() * 1e3);
            }
        }
        let accel = accel.expect("built at least once");
        let build_cpu = if cpu.is_empty() {
            "unknown".into()
        } else {
            format!("{:.1}", median(cpu))
        };
        let build_ms = median(wall);
        for &threads in &thread_counts {
            let repeat = if name == "brute_force" {
                1
            } else {
                options.repeat
            };
            let (mut rates, mut cpu_rates) = (Vec::new(), Vec::new());
            let mut last = None;
            for _ in 0..repeat {
                let traced = trace(accel.as_ref(), &rays, threads);
                rates.push(rays.len() as f64 / traced.seconds / 1e6);
                if let Some(cpu) = traced.cpu_seconds {
                    cpu_rates.push(rays.len() as f64 / cpu / 1e6);
                }
                last = Some((traced.t, traced.stats));
            }
            let (t, stats) = last.expect("traced at least once");
            // Per CPU second of the tracing thread: less sensitive to a busy machine than wall time.
            let cpu_rate = if cpu_rates.is_empty() {
                String::new()
            } else {
                format!(" cpu_mrays_per_s={:.3}", median(cpu_rates))
            };
            let checksums = Checksums::of(&t);
            let per_ray = |x: u64| x as f64 / rays.len() as f64;
            println!(
                "structure={name} threads={threads} build_ms={build_ms:.1} build_cpu_ms={build_cpu} mrays_per_s={:.3}{cpu_rate} hits={} tsum={:.2} ray_hash={ray_hash} node_tests_per_ray={:.1} primitive_tests_per_ray={:.1} bytes={} loadavg={}",
                median(rates),
                checksums.hits,
                checksums.tsum,
                per_ray(stats.node_tests),
                per_ray(stats.primitive_tests),
                accel.memory_bytes(),
                load_average()
            );
        }
    }
}
