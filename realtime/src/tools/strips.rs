//! `strips`: a mesh as strips, fans and lone triangles, counted the chapter's way.

use clap::Parser;
use std::path::PathBuf;

/// Turns a mesh into strips and fans and writes them (the bench's strips format).
#[derive(Debug, Parser)]
#[command(name = "strips", about)]
pub struct Args {
    /// The mesh (OBJ), loaded by the bench's rules (welded).
    pub mesh: PathBuf,
    /// Where to write the strips (one object a line, `strip i j k ...` or `fan i j k ...`).
    #[arg(long)]
    pub output: PathBuf,
}

/// Runs the tool and returns the `RESULT` line.
pub fn strips(args: Args) -> Result<String, String> {
    let input = crate::input::load(&args.mesh).map_err(|e| e.to_string())?;
    let strips = crate::strips::stripify(&input.mesh);
    debug_assert!(crate::strips::draws_exactly(&strips, &input.mesh.triangles));
    let line = format!(
        "RESULT mesh={} objects={} vertices_sent={} per_triangle={:.4}",
        input.name,
        strips.objects(),
        strips.vertices_sent(),
        strips.per_triangle()
    );
    let (long, fans, lone) = strips.kinds();
    let comment = format!(
        "{line}\n{} triangles: {long} strips, {fans} fans, {lone} lone triangles, {} swaps\n\
         indices are the v lines of {} (counted from 1)",
        input.mesh.triangle_count(),
        strips.swaps(),
        args.mesh.display()
    );
    let text = crate::strips::to_text(&strips, &input.file_vertex, &comment);
    lighting::output::write_text(&args.output, &text).map_err(|e| e.to_string())?;
    Ok(line)
}
