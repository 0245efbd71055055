//! Chart 5.6.3: vertices sent (strips) against vertices transformed (the cache), per mesh.
//!
//! Strips cut what is *sent*; a post-transform cache cuts what is *transformed*. For each
//! mesh the chart places, at (vertices sent per triangle, cache misses per triangle):
//! the triangle list in file order and in Tipsify's order (3 sent per triangle), and the
//! greedy strips (sent as their index streams through the same FIFO cache). Caches of 16
//! and 32 entries, one panel each. The lower bound of misses is V/T (each vertex once).
//!
//! `cargo run --release -p realtime --example chart_strips_cache` writes
//! `out/realtime/chart_strips_cache.svg` and `.csv` (columns `method,param,error,seconds`:
//! param = the mesh, error = ACMR with 16 entries, seconds = the time to make the order;
//! then `vertices_per_triangle,acmr16,acmr32,lower_bound`).
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::chart_strips_cache::FIGURE)
}
