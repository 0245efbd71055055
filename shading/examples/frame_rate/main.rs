//! The rasterizer's frame rate on the benchmark scene of `shared/bench/raster.md`.
//!
//! Section 5.2's scan-line rasterizer, timed the way raster.md times Mesa's
//! llvmpipe and the `euc` crate, so the numbers can be put side by side:
//!
//! ```text
//! cargo run --release -p shading --example frame_rate -- MESH.obj --up z --width 640 --height 480 --output frame.png
//! cargo run --release -p shading --example frame_rate -- --write-obj teapot-bpt16.obj   # the built-in teapot
//! ```
//!
//! - `MESH.obj`: the mesh; its `vn` normals are used (one index stream), and a
//!   file without them gets raster.md's position-averaged normals. Without
//!   a file (or with `--teapot N`) the Bezier teapot is tessellated here at
//!   N×N quads per patch (16 by default: raster.md's `teapot-bpt16`), z up.
//! - `--up y|z`: which axis is up in the file, which picks raster.md's camera
//!   rule (default `y`; the built-in teapot is always `z`).
//! - `--width`, `--height`: the image size (default 640×480).
//! - `--output PATH`: write the last frame as an RGBA8 PNG (linear values).
//! - `--write-obj PATH`: write the mesh as raster.md's generator does (`v`,
//!   `vn` with `%.9g`, `f a//a b//b c//c`), for the other renderers. For the
//!   teapot its md5 differs from raster.md's, because the generator's vertex
//!   order is not specified; the vertices, normals and triangles are the same.
//! - `--breakdown`: also time cheaper frames (clear and vertex stage only;
//!   every fragment passing the depth test but the fragment function writing
//!   nothing; a constant colour instead of the shader), to see where the time
//!   goes: set-up and scan conversion, the colour and depth writes, shading.
//!
//! It prints the camera (compare with raster.md's table) and then one line
//! per thread count, for one thread and for all cores:
//!
//! ```text
//! RESULT renderer=shading threads=<n> fps=<x> cpu_ms_per_frame=<y>
//! ```
//!
//! Timing: 5 untimed warm-up frames, then frames until at least 10 frames
//! and at least 1 s have passed; fps = frames / wall time (`Instant`); CPU
//! ms per frame = the process's CPU time (user + system, all threads, from
//! `/proc/self/stat`, in clock ticks of 1/100 s, Linux's `CLK_TCK` on every
//! common platform) / frames. One frame = clear colour and depth, the vertex
//! stage, one draw call (raster.md, "What is timed"). The images of all
//! thread counts are compared, and must be identical bit for bit.
//!
//! Bad input (a missing file, a bad flag or number) prints what is wrong
//! and exits with status 2.

// The benchmark scene, shared with `benches/raster.rs` and `tests/bench_scene.rs`, which use
// parts of it this program does not.
#[allow(dead_code)]
mod bench_scene;

use bench_scene::{BACKGROUND, BenchScene, BenchVarying, TEAPOT_QUADS, teapot_z_up, write_obj};
use clap::Parser;
use shading::clip::ClipVertex;
use shading::mesh::{Mesh, Up};
use shading::raster::FrameBuffer;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// Untimed frames before each measurement.
const WARM_UP_FRAMES: u32 = 5;
/// A measurement lasts at least this many frames...
const MIN_FRAMES: u32 = 10;
/// ...and at least this long.
const MIN_TIME: Duration = Duration::from_secs(1);
/// Clock ticks per second of `/proc/self/stat`'s `utime` and `stime` (`sysconf(_SC_CLK_TCK)`,
/// 100 on Linux; std cannot ask for it without the `libc` crate).
const CLOCK_TICKS_PER_SECOND: f64 = 100.0;

/// The largest width or height accepted (a 16384² frame already takes 2 GiB).
const MAX_SIZE: u32 = 16384;

/// The up axis of a mesh file on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum UpFlag {
    /// y up
    Y,
    /// z up
    Z,
}

/// The rasterizer's frame rate on the benchmark scene of `shared/bench/raster.md`.
#[derive(Parser, Debug)]
#[command(name = "frame_rate")]
struct Options {
    /// The mesh (OBJ); without it, the built-in Bezier teapot (z up)
    obj: Option<PathBuf>,
    /// Which axis is up in the mesh file [default: y]
    #[arg(long, value_enum)]
    up: Option<UpFlag>,
    /// The built-in teapot at N x N quads per patch [default: 16]
    #[arg(long, value_name = "N", conflicts_with = "obj",
          value_parser = clap::value_parser!(u32).range(1..))]
    teapot: Option<u32>,
    /// Image width in pixels
    #[arg(long, default_value_t = 640, value_parser = clap::value_parser!(u32).range(1..=i64::from(MAX_SIZE)))]
    width: u32,
    /// Image height in pixels
    #[arg(long, default_value_t = 480, value_parser = clap::value_parser!(u32).range(1..=i64::from(MAX_SIZE)))]
    height: u32,
    /// Write the last frame as an RGBA8 PNG (linear values)
    #[arg(long, value_name = "PATH")]
    output: Option<PathBuf>,
    /// Write the mesh as raster.md's generator does (v, vn with %.9g, f a//a b//b c//c)
    #[arg(long, value_name = "PATH")]
    write_obj: Option<PathBuf>,
    /// Also time cheaper frames, to see where the time goes
    #[arg(long)]
    breakdown: bool,
}

/// The process's CPU time so far, user + system, all threads (`/proc/self/stat` fields 14 and 15).
fn process_cpu_time() -> Result<Duration, String> {
    let stat = std::fs::read_to_string("/proc/self/stat")
        .map_err(|e| format!("cannot read /proc/self/stat for the CPU time: {e}"))?;
    // The command name (field 2) is in parentheses and may hold spaces: count after the last ')'.
    let after_name = stat.rsplit_once(')').map(|(_, rest)| rest).unwrap_or("");
    let fields: Vec<&str> = after_name.split_whitespace().collect();
    let ticks = |k: usize| fields.get(k).and_then(|f| f.parse::<u64>().ok());
    // Field 3 (the state) is fields[0], so utime (14) and stime (15) are fields[11] and [12].
    match (ticks(11), ticks(12)) {
        (Some(user), Some(system)) => Ok(Duration::from_secs_f64(
            (user + system) as f64 / CLOCK_TICKS_PER_SECOND,
        )),
        _ => Err("/proc/self/stat has no utime and stime fields".into()),
    }
}

/// A timed run: frames per second (wall time) and CPU milliseconds per frame.
struct Timing {
    fps: f64,
    cpu_ms_per_frame: f64,
}

/// Times `frame` as raster.md says: warm up, then until ≥ 10 frames and ≥ 1 s.
fn time_frames(mut frame: impl FnMut()) -> Result<Timing, String> {
    for _ in 0..WARM_UP_FRAMES {
        frame();
    }
    let cpu_start = process_cpu_time()?;
    let start = Instant::now();
    let mut frames = 0u32;
    while frames < MIN_FRAMES || start.elapsed() < MIN_TIME {
        frame();
        frames += 1;
    }
    let wall = start.elapsed().as_secs_f64();
    let cpu = (process_cpu_time()? - cpu_start).as_secs_f64();
    Ok(Timing {
        fps: f64::from(frames) / wall,
        cpu_ms_per_frame: 1000.0 * cpu / f64::from(frames),
    })
}

fn run(options: Options) -> Result<(), String> {
    let (mesh, up, name) = match &options.obj {
        Some(path) => (
            Mesh::load_obj(path).map_err(|e| e.to_string())?,
            match options.up {
                Some(UpFlag::Z) => Up::Z,
                Some(UpFlag::Y) | None => Up::Y,
            },
            path.display().to_string(),
        ),
        None => {
            let n = options.teapot.unwrap_or(TEAPOT_QUADS);
            let mesh = teapot_z_up(n);
            (mesh, Up::Z, format!("teapot-bpt{n} (built in)"))
        }
    };
    if mesh.triangle_count() == 0 {
        return Err(format!("{name}: the mesh has no triangles"));
    }
    let had_normals = mesh.normals.is_some();
    let (width, height) = (options.width, options.height);
    let scene = BenchScene::new(mesh, up, width, height)
        .ok_or_else(|| format!("{name}: the mesh has no vertices"))?;

    if let Some(path) = &options.write_obj {
        lighting::output::write_atomically(path, |w| write_obj(&scene.mesh, w))
            .map_err(|e| format!("cannot write the OBJ: {e}"))?;
        println!("wrote {}", path.display());
    }

    let c = &scene.camera;
    println!(
        "mesh {name}: {} vertices, {} triangles, normals {}; up {}; {width}x{height}",
        scene.mesh.vertex_count(),
        scene.mesh.triangle_count(),
        if had_normals {
            "from the mesh"
        } else {
            "averaged over positions"
        },
        if up == Up::Z { "z" } else { "y" },
    );
    let v = |p: glam::DVec3| format!("({}, {}, {})", p.x, p.y, p.z);
    println!("camera eye={} look_at={}", v(c.eye), v(c.look_at));
    println!(
        "camera D={} near={} far={} light={}",
        c.distance,
        c.near,
        c.far,
        v(c.light)
    );

    let all = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut thread_counts = vec![1];
    if all > 1 {
        thread_counts.push(all);
    }
    let mut image = FrameBuffer::new(width, height, [0u8; 4]);
    let mut vertices: Vec<ClipVertex<_>> = Vec::new();
    let mut first_image: Option<Vec<[u8; 4]>> = None;
    for threads in thread_counts {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| format!("cannot start {threads} threads: {e}"))?;
        let timing = pool.install(|| time_frames(|| scene.frame(&mut image, &mut vertices)))?;
        println!(
            "RESULT renderer=shading threads={threads} fps={:.1} cpu_ms_per_frame={:.2}",
            timing.fps, timing.cpu_ms_per_frame
        );
        match &first_image {
            None => first_image = Some(image.pixels().to_vec()),
            Some(first) => {
                if first.as_slice() != image.pixels() {
                    return Err(format!(
                        "the image on {threads} threads differs from the one on 1 thread"
                    ));
                }
            }
        }
        if options.breakdown {
            breakdown(&pool, &scene, threads, &mut vertices)?;
        }
    }
    let covered = image.pixels().iter().filter(|&&p| p != BACKGROUND);
    println!(
        "{} pixels covered; the image is the same for every thread count",
        covered.count()
    );

    if let Some(path) = &options.output {
        write_rgba8_png(&image, path).map_err(|e| format!("cannot write the PNG: {e}"))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// Times cheaper versions of the frame, each adding one stage, to see where the time goes.
fn breakdown(
    pool: &rayon::ThreadPool,
    scene: &BenchScene,
    threads: usize,
    vertices: &mut Vec<ClipVertex<BenchVarying>>,
) -> Result<(), String> {
    let mut image = FrameBuffer::new(scene.width, scene.height, [0u8; 4]);
    let report = |what: &str, t: Timing| {
        println!(
            "BREAKDOWN threads={threads} {what}: {:.3} ms/frame (cpu {:.2} ms)",
            1000.0 / t.fps,
            t.cpu_ms_per_frame
        );
    };
    pool.install(|| -> Result<(), String> {
        let t = time_frames(|| {
            image.clear(BACKGROUND);
            scene.vertex_stage(vertices);
        })?;
        report("clear + vertex stage", t);
        // Set-up, binning, span walking and interpolation: the fragment function runs for
        // every fragment but writes nothing (so the depth buffer stays clear and every
        // depth test passes): an upper bound on scan conversion.
        let t = time_frames(|| {
            scene.frame_with(&mut image, vertices, |f| {
                std::hint::black_box(f.x == u32::MAX).then_some([0; 4])
            });
        })?;
        report("+ set-up, scan conversion, depth test (fragment function returns None: nothing written)", t);
        let t = time_frames(|| {
            scene.frame_with(&mut image, vertices, |_| Some([255, 255, 255, 255]));
        })?;
        report("+ depth and colour writes (constant colour)", t);
        let t = time_frames(|| scene.frame(&mut image, vertices))?;
        report("+ Blinn-Phong per fragment (the benchmark frame)", t);
        Ok(())
    })
}

/// Writes an RGBA8 frame as PNG, whole or not at all.
fn write_rgba8_png(
    image: &FrameBuffer<[u8; 4]>,
    path: &std::path::Path,
) -> Result<(), lighting::output::OutputError> {
    use image::ImageEncoder;
    let bytes: Vec<u8> = image.pixels().iter().flatten().copied().collect();
    lighting::output::write_atomically(path, |w| {
        image::codecs::png::PngEncoder::new(w)
            .write_image(
                &bytes,
                image.width(),
                image.height(),
                image::ExtendedColorType::Rgba8,
            )
            .map_err(std::io::Error::other)
    })
}

fn main() -> ExitCode {
    let options = Options::parse();
    if options.obj.is_none() && options.up == Some(UpFlag::Y) {
        use clap::CommandFactory;
        Options::command()
            .error(
                clap::error::ErrorKind::ArgumentConflict,
                "the built-in teapot is z up; `--up y` applies to a mesh file",
            )
            .exit();
    }
    match run(options) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("frame_rate: {message}");
            ExitCode::from(2)
        }
    }
}
