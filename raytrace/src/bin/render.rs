//! `render`: ray-traces a scene file to a PNG.
//!
//! ```text
//! cargo run --release -p raytrace --bin render -- SCENE.json --output OUT.png
//!     [--linear] [--supersampling none|ss3] [--threads N] [--ray-tree I,J TREE.json] [--quiet]
//! ```
//!
//! - `--output OUT.png`: where to write (required);
//! - `--linear`: a 16-bit PNG of linear values (what the POV-Ray references
//!   are) instead of 8-bit sRGB;
//! - `--supersampling none|ss3`: overrides the scene's `render.supersampling`;
//! - `--threads N`: render with N threads (default: all cores);
//! - `--ray-tree I,J TREE.json`: also write the ray tree (Fig. 5.20) of pixel
//!   column I, row J as JSON;
//! - `--quiet`: no progress bar.
//!
//! Bad arguments, an unreadable or malformed scene and an unwritable output
//! are reported on stderr with exit code 2.

use raytrace::render::RenderConfig;
use raytrace::sampling::Sampler;
use raytrace::scene::Scene;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

const USAGE: &str = "usage: render SCENE.json --output OUT.png [--linear] [--supersampling none|ss3] \
                     [--threads N] [--ray-tree I,J TREE.json] [--quiet]";

/// The parsed command line.
struct Args {
    scene: PathBuf,
    output: PathBuf,
    linear: bool,
    sampler: Option<Sampler>,
    threads: Option<usize>,
    ray_tree: Option<((u32, u32), PathBuf)>,
    quiet: bool,
}

fn parse_args(mut args: impl Iterator<Item = String>) -> Result<Args, String> {
    let mut scene = None;
    let mut output = None;
    let mut linear = false;
    let mut sampler = None;
    let mut threads = None;
    let mut ray_tree = None;
    let mut quiet = false;
    while let Some(arg) = args.next() {
        let mut value = |what: &str| args.next().ok_or_else(|| format!("{arg} needs {what}"));
        match arg.as_str() {
            "--output" | "-o" => output = Some(PathBuf::from(value("a file name")?)),
            "--linear" => linear = true,
            "--quiet" | "-q" => quiet = true,
            "--supersampling" => {
                sampler = Some(match value("none or ss3")?.as_str() {
                    "none" => Sampler::Centre,
                    "ss3" => Sampler::SS3,
                    other => {
                        return Err(format!(
                            "--supersampling must be none or ss3, not `{other}`"
                        ));
                    }
                })
            }
            "--threads" => {
                let v = value("a number")?;
                match v.parse::<usize>() {
                    Ok(n) if n > 0 => threads = Some(n),
                    _ => return Err(format!("--threads needs a positive number, not `{v}`")),
                }
            }
            "--ray-tree" => {
                let pixel = value("a pixel I,J")?;
                let file = PathBuf::from(value("a file name after the pixel")?);
                let parsed = pixel
                    .split_once(',')
                    .and_then(|(i, j)| Some((i.trim().parse().ok()?, j.trim().parse().ok()?)));
                match parsed {
                    Some(p) => ray_tree = Some((p, file)),
                    None => return Err(format!("--ray-tree needs a pixel as I,J, not `{pixel}`")),
                }
            }
            "--help" | "-h" => return Err(String::new()),
            flag if flag.starts_with('-') => return Err(format!("unknown option `{flag}`")),
            _ if scene.is_none() => scene = Some(PathBuf::from(arg)),
            _ => return Err(format!("one scene file only (got a second one, `{arg}`)")),
        }
    }
    Ok(Args {
        scene: scene.ok_or("no scene file given")?,
        output: output.ok_or("no --output file given")?,
        linear,
        sampler,
        threads,
        ray_tree,
        quiet,
    })
}

fn run(args: Args) -> Result<(), String> {
    let started = Instant::now();
    let mut scene = Scene::load(&args.scene).map_err(|e| e.to_string())?;
    if let Some(sampler) = args.sampler {
        scene.sampler = sampler;
    }
    if let Some(((i, j), file)) = &args.ray_tree {
        if *i >= scene.width || *j >= scene.height {
            return Err(format!(
                "--ray-tree pixel {i},{j} is outside the {}x{} image",
                scene.width, scene.height
            ));
        }
        let json = scene
            .pixel_ray_tree(*i, *j)
            .map(|tree| tree.to_json())
            .unwrap_or_else(|| "null".into());
        std::fs::write(file, json).map_err(|e| format!("cannot write {}: {e}", file.display()))?;
    }
    let config = RenderConfig {
        threads: args.threads,
        progress: !args.quiet,
    };
    let rendered = scene.render(&config);
    let traced = started.elapsed();
    let written = if args.linear {
        lighting::output::write_png_linear16(&rendered.image, &args.output)
    } else {
        lighting::output::write_png(&rendered.image, &args.output)
    };
    written.map_err(|e| e.to_string())?;
    if !args.quiet {
        eprintln!(
            "{}: {}x{}, {} primary rays, {:.3} s (loading and tracing), written to {}",
            args.scene.display(),
            scene.width,
            scene.height,
            rendered.primary_rays,
            traced.as_secs_f64(),
            args.output.display()
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    let args = match parse_args(std::env::args().skip(1)) {
        Ok(args) => args,
        Err(message) => {
            if message.is_empty() {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            eprintln!("render: {message}\n{USAGE}");
            return ExitCode::from(2);
        }
    };
    match run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("render: {message}");
            ExitCode::from(2)
        }
    }
}
