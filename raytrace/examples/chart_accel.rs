//! Chart 5.3.2: what each acceleration structure costs to build and saves
//! per ray, from a thousand to a million triangles (section 5.3.5).
//!
//! For every structure of `raytrace::accel` (brute force only up to 16,384
//! triangles, the k-DOPs, the kd-tree and the octree up to 262,144) and
//! four families of scenes, it measures the build time, the trace time per
//! primary ray (one thread, the best of 3 passes; a structure so slow that
//! a pass would take more than 0.05 s traces every 2nd ... 64th ray, once), the node tests (boxes, slabs, cells or
//! nodes visited) and primitive tests per ray, and the memory:
//!
//! - **teapot**: the benchmark teapot of `shared/bench/primary-rays.md`
//!   at N = 4 ... 128 quads per patch, 1,024 to 1,048,576 triangles;
//! - **scattered**: small random triangles (edge about half their mean
//!   spacing) in a cube, 1k to 262k;
//! - **fan**: one cone of long thin triangles that all meet at the apex,
//!   1k to 16k: every cell or box that holds the apex holds them all;
//! - **stadium**: the teapot at N = 8 ... 64 inside a closed box 100 times
//!   its size (12 big triangles): the *teapot in a stadium*.
//!
//! The rays are the benchmark camera's (framing the teapot, for the
//! stadium too) at 128 × 128. Every structure's hits are checked against
//! the first structure's (brute force, or the median BVH above 16k triangles):
//! the example fails if more than 0.1% of the rays disagree.
//!
//! It also redoes the chapter's estimate (1280 × 1024 pixels × 5 rays × 4
//! levels × 100,000 objects) for the teapot at N = 40, 102,400 triangles:
//! tests per primary ray counted for each structure, times the
//! 1280 · 1024 · 5 · 4 rays of one image.
//!
//! What to look for (`docs/src/raytrace_accel.md` quotes one run): brute
//! force grows as N, every structure as about log N per ray, and the SAH
//! BVH is the fastest on the teapot; the grid matches it on the scattered
//! triangles, collapses in the stadium (the teapot falls into a handful of
//! cells: as many tests as brute force), and is the best on the fan, where
//! every box of a sliver reaches the apex and the box hierarchies and the
//! kd-tree test hundreds to thousands of triangles per ray; the kd-tree and
//! the octree cost the most to build.
//!
//! `cargo run --release -p raytrace --example chart_accel` writes
//! `out/raytrace/chart_accel.csv` (columns
//! `structure,triangles,build_seconds,trace_seconds,node_tests_per_ray,primitive_tests_per_ray,bytes`;
//! `structure` is `name@scene`, e.g. `grid@teapot`; `trace_seconds` is per
//! ray), `chart_accel.svg` (the teapot: four panels), `chart_accel_scenes.svg`
//! (the other scenes) and `chart_accel_estimate.csv` (the estimate).
//!
//! The scene and the rendering are library code: `raytrace::figures::chart_accel`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::chart_accel::FIGURE)
}
