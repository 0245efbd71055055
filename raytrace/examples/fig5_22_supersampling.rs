//! Fig. 5.22: one ray per pixel, 3 × 3 supersampling and adaptive supersampling, side by side (section 5.3.4).
//!
//! Extends `fig5_25_framework`'s scene (`raytrace/assets/spheres.json`,
//! the chapter's framework scene), rendered small (240 × 180) so that every
//! pixel's worth of aliasing is visible. Top row, left to right:
//!
//! - **one ray** through each pixel centre: the sphere outlines and the
//!   checker's edges are staircases (jaggies), and near the horizon, where a
//!   pixel covers several checker cells, the pattern breaks up into moiré;
//! - **3 × 3 regular supersampling** (the scene files' `ss3`): nine rays on
//!   a grid in each pixel, averaged: the edges are smoothed with 10 levels
//!   of grey, at 9 rays per pixel everywhere;
//! - **adaptive supersampling**: three rays on the pixel's diagonal first,
//!   and only where their colours differ by more than 0.05 in a channel the
//!   whole 3 × 3 grid (one level: `max_level: 1`). As smooth as 3 × 3 at the
//!   edges it detects, for far fewer rays: flat regions cost three. Where
//!   the three rays happen to agree across an edge it is not detected, and
//!   the pixel keeps its steps: see the checker's edges in the enlargement,
//!   smooth on the sphere's outline, stepped here and there. (Two
//!   levels would cost 27 to 81 rays in each pixel that divides, since each
//!   of the nine cells starts again with three rays: on this scene more than
//!   3 × 3's nine on average, see `chart_antialiasing`.)
//!
//! The bottom row is the boxed region of each image (the edge of the red
//! sphere against the checker), cut out and enlarged 6 times with
//! nearest-neighbour pixels. The figure prints the primary rays per pixel
//! of each image (summed over its pixels from each `PixelSample.rays`), and
//! fails if the adaptive image did not take fewer than 3 × 3's nine.
//! `chart_antialiasing` measures how close each comes to a 256-ray reference,
//! and says where adaptive sampling misses what regular sampling sees.
//!
//! `cargo run --release -p raytrace --example fig5_22_supersampling`
//! writes `out/raytrace/fig5_22_supersampling.png`.
//!
//! The scene and the rendering are library code: `raytrace::figures::fig5_22_supersampling`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::fig5_22_supersampling::FIGURE)
}
