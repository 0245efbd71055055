//! Fig. 5.41 with our own model: three levels of detail of Newell's teapot, down to about a
//! tenth of its triangles, drawn faceted so that the triangles show.
//!
//! The chapter's aeroplane has 4629, 2002 and 483 triangles; the teapot here is tessellated
//! at 8 × 8 quads per patch (4096 triangles, welded into one surface, its degenerate pole
//! triangles dropped) and simplified by quadric collapse with optimal placement to 43 % and
//! 10 %. Even at a tenth the outline (spout, handle, lid) is kept.
//!
//! `cargo run --release -p realtime --example fig5_41_lod_levels` writes
//! `out/realtime/fig5_41_lod_levels.png`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::fig5_41_lod_levels::FIGURE)
}
