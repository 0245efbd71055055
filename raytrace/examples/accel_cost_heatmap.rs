//! Extra 5.3.5: where each acceleration structure spends its tests, pixel by pixel (section 5.3.5).
//!
//! The benchmark teapot of `shared/bench/primary-rays.md` at N = 32
//! (65,536 triangles), 192 × 192 primary rays of its camera, traced with
//! every structure. Each panel shows one structure's node tests (boxes,
//! slabs, cells or nodes visited) per primary ray as a heat map, all on one
//! colour scale: black 0, through blue, red and yellow, to white at
//! `SCALE_MAX` or more. A second image shows the primitive (triangle)
//! tests on the same layout, white at `PRIMITIVE_SCALE_MAX`. Panels, left
//! to right and top to bottom: bvh_median, bvh_sah, kdop3, kdop7, kdop13,
//! grid, kdtree, octree; the last strip is the colour bar.
//!
//! What to look for: the silhouette glows in every structure (rays that
//! graze the teapot descend into many nodes and find nothing); the grid's
//! rays pay for the empty cells they step through, so its background is not
//! black where rays cross the teapot's box; the k-DOPs' tighter slabs
//! darken the background near the teapot compared with bvh_sah (same tree);
//! the octree and the grid test several triangles per ray where the trees
//! test about one. The means are printed and written to
//! `accel_cost_heatmap.csv`.
//!
//! `cargo run --release -p raytrace --example accel_cost_heatmap` writes
//! `out/raytrace/accel_cost_heatmap.png`,
//! `accel_cost_heatmap_primitives.png` and `accel_cost_heatmap.csv`.
//!
//! The scene and the rendering are library code: `raytrace::figures::accel_cost_heatmap`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::accel_cost_heatmap::FIGURE)
}
