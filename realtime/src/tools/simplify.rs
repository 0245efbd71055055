//! `simplify`: a mesh simplified to a ratio of its triangles, timed.

use crate::cluster::VertexClustering;
use crate::collapse::QuadricCollapse;
use crate::simplify::{Simplifier, target_triangles};
use clap::{Parser, ValueEnum};
use std::path::PathBuf;
use std::time::Instant;

/// Times each simplification is run; the median is printed (as the bench's meshopt figures).
pub const RUNS: usize = 21;

/// The simplification methods of the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// Quadric edge collapse keeping input positions (meshoptimizer's `simplify`).
    Quadric,
    /// Quadric edge collapse with optimal placement (the most accurate, the default).
    #[value(name = "quadric_placed")]
    QuadricPlaced,
    /// Vertex clustering on a grid (meshoptimizer's `sloppy`).
    Cluster,
}

impl Method {
    /// The simplifier behind the method.
    pub fn simplifier(self) -> &'static dyn Simplifier {
        match self {
            Method::Quadric => &QuadricCollapse::ENDPOINTS,
            Method::QuadricPlaced => &QuadricCollapse::PLACED,
            Method::Cluster => &VertexClustering,
        }
    }
}

/// Simplifies a mesh to a ratio of its triangles and writes it as OBJ.
#[derive(Debug, Parser)]
#[command(name = "simplify", about)]
pub struct Args {
    /// The mesh (OBJ), loaded by the bench's rules (welded).
    pub mesh: PathBuf,
    /// The fraction of the triangles to keep, in (0, 1].
    #[arg(long, value_parser = parse_ratio)]
    pub ratio: f64,
    /// The method.
    #[arg(long, value_enum, default_value_t = Method::QuadricPlaced)]
    pub method: Method,
    /// Where to write the simplified mesh (OBJ).
    #[arg(long)]
    pub output: PathBuf,
}

/// A ratio in (0, 1]: anything else is refused with the flag named (by clap).
pub fn parse_ratio(text: &str) -> Result<f64, String> {
    let ratio: f64 = text
        .parse()
        .map_err(|_| format!("`{text}` is not a number"))?;
    if ratio > 0.0 && ratio <= 1.0 {
        Ok(ratio)
    } else {
        Err(format!("{text} is outside (0, 1]"))
    }
}

/// Runs the tool: loads, simplifies [`RUNS`] times, writes, and returns the `RESULT` line.
pub fn simplify(args: Args) -> Result<String, String> {
    let input = crate::input::load(&args.mesh).map_err(|e| e.to_string())?;
    let target = target_triangles(input.mesh.triangle_count(), args.ratio);
    let simplifier = args.method.simplifier();
    let mut times = Vec::with_capacity(RUNS);
    let mut result = None;
    for _ in 0..RUNS {
        let start = Instant::now();
        let simplified = simplifier.simplify(&input.mesh, target);
        times.push(start.elapsed().as_secs_f64() * 1e3);
        result = Some(simplified);
    }
    let simplified = result.expect("RUNS > 0");
    let ms = super::median(&mut times);
    let line = format!(
        "RESULT mesh={} method={} ratio={} triangles={} ms={ms:.3}",
        input.name,
        simplifier.name(),
        args.ratio,
        simplified.mesh.triangle_count()
    );
    super::write_obj(&args.output, &simplified.mesh, &line)?;
    Ok(line)
}
