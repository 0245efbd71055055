//! Chart 5.6.1: the error of simplification against triangle count and against time, for
//! quadric collapse with and without optimal placement and for vertex clustering, on every
//! mesh the section ships; and the table beside meshoptimizer's figures.
//!
//! Errors are the bench's metric (`shared/bench/mesh-optimisation.md`, module
//! [`crate::metric`]): RMS over 100,000 area-uniform points on each surface and the
//! Hausdorff distance by branch and bound, both as fractions of the bounding-box diagonal.
//! Times are the median of 5 runs of the simplification alone (21 for the table's rows at 10 %
//! and 5 %, as the bench's meshopt figures); they depend on the machine and its load. The
//! meshopt points are the bench file's figures, drawn for reference.
//!
//! `cargo run --release -p realtime --example chart_lod_error` writes
//! `out/realtime/chart_lod_error.svg`, `.csv` (columns `method,param,error,seconds` with
//! error = H and param = the ratio, then `mesh,triangles,rms,hausdorff`) and
//! `chart_lod_error.md`, the table of ours beside meshopt's.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::chart_lod_error::FIGURE)
}
