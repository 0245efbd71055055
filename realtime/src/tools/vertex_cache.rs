//! `vertex_cache`: a mesh's triangles reordered for the post-transform vertex cache.

use crate::vertex_cache::{acmr, optimise};
use clap::Parser;
use shading::mesh::Mesh;
use std::path::PathBuf;

/// Reorders a mesh's triangles for a FIFO vertex cache and writes them (same triangles, same vertices).
#[derive(Debug, Parser)]
#[command(name = "vertex_cache", about)]
pub struct Args {
    /// The mesh (OBJ), loaded by the bench's rules (welded).
    pub mesh: PathBuf,
    /// The cache size to optimise for (FIFO entries), at least 3.
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(3..=1024))]
    pub cache: u32,
    /// Where to write the reordered mesh (OBJ).
    #[arg(long)]
    pub output: PathBuf,
}

/// Runs the tool and returns the `RESULT` line (ACMR of the written order for caches of 16 and 32).
pub fn vertex_cache(args: Args) -> Result<String, String> {
    let input = crate::input::load(&args.mesh).map_err(|e| e.to_string())?;
    let (order, kept) = optimise(&input.mesh, args.cache as usize);
    let v = input.mesh.vertex_count();
    let line = format!(
        "RESULT mesh={} acmr16={:.4} acmr32={:.4}",
        input.name,
        acmr(&order, 16, v),
        acmr(&order, 32, v)
    );
    let mesh = Mesh::from_triangles(input.mesh.positions.clone(), order);
    let comment = format!(
        "{line}\norder: {kept:?} for a FIFO cache of {} (the input order had ACMR {:.4})",
        args.cache,
        acmr(&input.mesh.triangles, args.cache as usize, v)
    );
    super::write_obj(&args.output, &mesh, &comment)?;
    Ok(line)
}
