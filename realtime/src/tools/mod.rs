//! The command-line tools of the section: `simplify`, `strips`, `vertex_cache` (and the `viewer`);
//! `occlusion_culling`, `environment_map`, `view_interpolation`.
//!
//! Each tool is a function from its parsed arguments to its `RESULT` line,
//! so that tests call it directly; its example (`examples/simplify.rs`, ...)
//! is a `main` over [`run`]. The formats are the bench file's
//! (`shared/bench/mesh-optimisation.md`):
//!
//! ```text
//! cargo run --release -p realtime --example simplify -- MESH.obj --ratio 0.1 [--method quadric|quadric_placed|cluster] --output OUT.obj
//! RESULT mesh=<name> method=<m> ratio=<f> triangles=<n> ms=<median time of the simplification itself>
//! cargo run --release -p realtime --example strips -- MESH.obj --output OUT.strips
//! RESULT mesh=<name> objects=<k> vertices_sent=<n> per_triangle=<x>
//! cargo run --release -p realtime --example vertex_cache -- MESH.obj --cache 16 --output OUT.obj
//! RESULT mesh=<name> acmr16=<x> acmr32=<y>
//! cargo run --release -p realtime --example occlusion_culling -- --output DIR
//! RESULT objects=<n> triangles_drawn_with=<a> triangles_drawn_without=<b> ms_with=<x> ms_without=<y>
//! cargo run --release -p realtime --example environment_map -- --output DIR
//! RESULT distance=<d> map=<cube|sphere> psnr_db=<x> ms_map=<y> ms_traced=<z>
//! cargo run --release -p realtime --example view_interpolation -- --output DIR
//! RESULT baseline=<b> psnr_db=<x> holes_filled=<n> ms_interpolated=<y> ms_rendered=<z>
//! ```
//!
//! Bad input (a missing file, an index out of range, a NaN coordinate, an
//! empty or non-UTF-8 file, a flag out of range) gives a message naming the
//! file and line or the flag, exit code 2, and writes nothing: every file is
//! written whole at the end ([`lighting::output::write_atomically`]).

pub mod environment_map;
pub mod occlusion_culling;
pub mod simplify;
pub mod strips;
pub mod vertex_cache;
pub mod view_interpolation;

use clap::Parser;
use shading::mesh::Mesh;
use std::ffi::OsString;
use std::path::Path;
use std::process::ExitCode;

/// Parses `args` (the program name first) as `T` and runs `tool` on it.
///
/// Prints the `RESULT` line on success (exit 0); a usage error is clap's
/// message and usage (exit 2, `--help` exit 0); a failure is `error: ...`
/// on standard error (exit 2).
pub fn run<T: Parser>(
    args: impl IntoIterator<Item = impl Into<OsString> + Clone>,
    tool: impl FnOnce(T) -> Result<String, String>,
) -> ExitCode {
    let parsed = match T::try_parse_from(args) {
        Ok(parsed) => parsed,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(e.exit_code().clamp(0, 255) as u8);
        }
    };
    match tool(parsed) {
        Ok(line) => {
            println!("{line}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
    }
}

/// Writes `mesh` as OBJ (`v x y z`, `f i j k` counted from 1, counter-clockwise), whole or not at all.
pub fn write_obj(path: &Path, mesh: &Mesh, comment: &str) -> Result<(), String> {
    lighting::output::write_atomically(path, |w| {
        for line in comment.lines() {
            writeln!(w, "# {line}")?;
        }
        for p in &mesh.positions {
            writeln!(w, "v {} {} {}", p.x, p.y, p.z)?;
        }
        for t in &mesh.triangles {
            writeln!(w, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1)?;
        }
        Ok(())
    })
    .map_err(|e| e.to_string())
}

/// Checks `--output DIR` before any work: an existing path must be a folder (the error names the flag).
///
/// Nothing is created here, so a run refused later writes nothing;
/// [`create_output_folder`] makes the folder just before the files are written.
pub fn check_output_folder(dir: &Path) -> Result<(), String> {
    if dir.exists() && !dir.is_dir() {
        return Err(format!("--output {}: not a folder", dir.display()));
    }
    Ok(())
}

/// Creates `--output DIR` (and its parents) if missing, naming the flag if it cannot.
pub fn create_output_folder(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("--output {}: cannot create the folder: {e}", dir.display()))
}

/// The median of `samples` (sorted in place); 0 for none.
pub fn median(samples: &mut [f64]) -> f64 {
    if samples.is_empty() {
        return 0.0;
    }
    samples.sort_by(f64::total_cmp);
    samples[samples.len() / 2]
}
