//! `render`: ray-traces a scene file to a PNG (section 5.3).
//!
//! ```text
//! cargo run --release -p raytrace --bin render -- SCENE.json --output OUT.png
//!     [--linear] [--accelerator NAME] [--threads N] [--supersampling none|ss3]
//!     [--size WxH] [--ray-tree I,J TREE.json] [--povray OUT.pov] [--compare REF.png] [--quiet]
//!     [--limit-pixels N] [--limit-depth N] [--limit-light-samples N] [--limit-triangles N]
//! ```
//!
//! `render --help` describes every flag and its default. The `--limit-…`
//! flags raise the limits a scene is checked against before anything is
//! allocated ([`raytrace::scene::Limits`]). The scene's rays
//! find their hits through the acceleration structure `--accelerator` names
//! (or the scene file's `render.accelerator`, else `bvh_sah`, the fastest):
//! render one scene with each and compare the times; the images are the
//! same, bit for bit. `--povray` writes the scene in POV-Ray's language
//! ([`raytrace::povray::to_pov`]), for rendering the same scene with POV-Ray.
//!
//! Bad arguments, an unreadable or malformed scene and an unwritable output
//! are reported on stderr with exit code 2, and nothing is written.

use clap::Parser;
use raytrace::accel::AcceleratorKind;
use raytrace::render::RenderConfig;
use raytrace::scene::{Limits, SceneConfig, SceneFile, Supersampling};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// Ray-traces a scene file (JSON, see shared/scenes/README.md) to a PNG image.
#[derive(Parser, Debug)]
#[command(name = "render", version)]
struct Args {
    /// The scene file.
    #[arg(value_name = "SCENE.json")]
    scene: PathBuf,

    /// Where to write the image, a PNG [required unless --povray is given].
    #[arg(
        short,
        long,
        value_name = "OUT.png",
        required_unless_present = "povray"
    )]
    output: Option<PathBuf>,

    /// Write a 16-bit PNG of linear values, the format of the POV-Ray references [default: 8-bit sRGB].
    #[arg(long)]
    linear: bool,

    /// The acceleration structure: brute_force, bvh_median, bvh_sah, kdop3, kdop7, kdop13 (a k-DOP of
    /// 3, 7 or 13 slab directions), grid, kdtree, bsp or octree. Every one gives the same image
    /// [default: the scene's render.accelerator, else bvh_sah, the fastest].
    #[arg(long, value_name = "NAME")]
    accelerator: Option<AcceleratorKind>,

    /// The number of threads [default: all cores].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    threads: Option<u32>,

    /// The rays of each pixel: `none` (one through its centre) or `ss3` (a 3 x 3 grid)
    /// [default: the scene's render.supersampling].
    #[arg(long, value_name = "none|ss3", value_parser = ["none", "ss3"])]
    supersampling: Option<String>,

    /// The image's size in pixels, e.g. 640x480 [default: the scene's image].
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    size: Option<(u32, u32)>,

    /// Also write the ray tree (Fig. 5.20) of the pixel in column I, row J as JSON [default: none].
    #[arg(long, num_args = 2, value_names = ["I,J", "TREE.json"])]
    ray_tree: Option<Vec<String>>,

    /// Also (or, without --output, only) write the scene in POV-Ray's language, at --size if given
    /// [default: none].
    #[arg(long, value_name = "OUT.pov")]
    povray: Option<PathBuf>,

    /// Compare the image with a 16-bit linear reference (e.g. POV-Ray's render of --povray's export)
    /// and print the PSNR and the pixels more than 1/255 apart [default: none].
    #[arg(long, value_name = "REF.png")]
    compare: Option<PathBuf>,

    /// No progress bar and no summary line [default: both, on stderr].
    #[arg(short, long)]
    quiet: bool,

    /// Refuse images of more pixels than this (width x height) [default: 16777216, 4096 x 4096].
    #[arg(long, value_name = "N", default_value_t = Limits::PIXELS, hide_default_value = true)]
    limit_pixels: u64,

    /// Refuse a render.max_depth above this [default: 64].
    #[arg(long, value_name = "N", default_value_t = Limits::DEPTH, hide_default_value = true)]
    limit_depth: u32,

    /// Refuse an area light of more point lights (samples_u x samples_v) than this [default: 4096].
    #[arg(long, value_name = "N", default_value_t = Limits::LIGHT_SAMPLES, hide_default_value = true)]
    limit_light_samples: u32,

    /// Refuse scenes whose meshes and patches hold more triangles than this [default: 4000000].
    #[arg(long, value_name = "N", default_value_t = Limits::TRIANGLES, hide_default_value = true)]
    limit_triangles: usize,
}

/// `WxH` as two positive numbers.
fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let parse = |s: &str| s.trim().parse::<u32>().ok().filter(|&n| n > 0);
    text.split_once(['x', 'X'])
        .and_then(|(w, h)| Some((parse(w)?, parse(h)?)))
        .ok_or_else(|| format!("a size is WxH with positive numbers, e.g. 640x480, not `{text}`"))
}

/// `I,J` as a pixel.
fn parse_pixel(text: &str) -> Result<(u32, u32), String> {
    text.split_once(',')
        .and_then(|(i, j)| Some((i.trim().parse().ok()?, j.trim().parse().ok()?)))
        .ok_or_else(|| format!("--ray-tree needs a pixel as I,J, not `{text}`"))
}

fn run(args: Args) -> Result<(), String> {
    let started = Instant::now();
    let name = args.scene.display().to_string();
    let text = std::fs::read_to_string(&args.scene)
        .map_err(|e| format!("{name}: cannot read the scene file: {e}"))?;
    let mut file = SceneFile::parse(&text, &name).map_err(|e| e.to_string())?;
    if let Some((width, height)) = args.size {
        file.image.width = width;
        file.image.height = height;
    }
    if let Some(supersampling) = &args.supersampling {
        file.render.supersampling = match supersampling.as_str() {
            "ss3" => Supersampling::Ss3,
            _ => Supersampling::None,
        };
    }
    let ray_tree = match &args.ray_tree {
        Some(values) => Some((parse_pixel(&values[0])?, PathBuf::from(&values[1]))),
        None => None,
    };
    let base = args.scene.parent().unwrap_or(Path::new("."));
    // Everything is checked before anything is written.
    let config = SceneConfig {
        accelerator: args.accelerator,
        limits: Limits {
            pixels: args.limit_pixels,
            depth: args.limit_depth,
            light_samples: args.limit_light_samples,
            triangles: args.limit_triangles,
        },
    };
    let scene = file
        .build(&name, base, &config)
        .map_err(|e| e.to_string())?;
    let built = started.elapsed();
    if let Some(((i, j), _)) = &ray_tree
        && (*i >= scene.width || *j >= scene.height)
    {
        return Err(format!(
            "--ray-tree pixel {i},{j} is outside the {}x{} image",
            scene.width, scene.height
        ));
    }
    if let Some(pov) = &args.povray {
        let text = raytrace::povray::to_pov(&file, base).map_err(|e| e.to_string())?;
        lighting::output::write_text(pov, &text).map_err(|e| e.to_string())?;
    }
    let Some(output) = &args.output else {
        return Ok(());
    };
    let reference = match &args.compare {
        Some(path) => Some(raytrace::povray::read_linear_png(path)?),
        None => None,
    };
    if let Some(((i, j), tree_file)) = &ray_tree {
        let json = scene
            .pixel_ray_tree(*i, *j)
            .map(|tree| tree.to_json())
            .unwrap_or_else(|| "null".into());
        lighting::output::write_text(tree_file, &json).map_err(|e| e.to_string())?;
    }
    let rendered = scene.render(&RenderConfig {
        threads: args.threads.map(|n| n as usize),
        progress: !args.quiet,
    });
    let traced = started.elapsed();
    let written = if args.linear {
        lighting::output::write_png_linear16(&rendered.image, output)
    } else {
        lighting::output::write_png(&rendered.image, output)
    };
    written.map_err(|e| e.to_string())?;
    if let (Some(reference), Some(path)) = (&reference, &args.compare) {
        let c = raytrace::povray::compare(&rendered.image, reference).ok_or_else(|| {
            format!(
                "{} is {}x{}, the image {}x{}",
                path.display(),
                reference.width(),
                reference.height(),
                scene.width,
                scene.height
            )
        })?;
        println!(
            "against {}: PSNR {:.2} dB, {} of {} pixels ({:.3} %) more than 1/255 apart",
            path.display(),
            c.psnr_db,
            c.far_apart,
            c.pixels,
            100.0 * c.far_apart_share()
        );
    }
    if !args.quiet {
        let objects = &scene.tracer.world.objects;
        eprintln!(
            "{name}: {}x{}, {} primary rays, {} primitives in {}; read and built {:.3} s, traced {:.3} s, \
             written {:.3} s; {}",
            scene.width,
            scene.height,
            rendered.primary_rays,
            objects.primitive_count(),
            objects.accelerator(),
            built.as_secs_f64(),
            (traced - built).as_secs_f64(),
            (started.elapsed() - traced).as_secs_f64(),
            output.display()
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    // Usage errors exit with 2 (clap's rule), `--help` with 0.
    let args = Args::parse();
    match run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("render: {message}");
            ExitCode::from(2)
        }
    }
}
