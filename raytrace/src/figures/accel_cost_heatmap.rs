//! Extra 5.3.5: where each acceleration structure spends its tests, pixel by pixel (section 5.3.5).
//!
//! The benchmark teapot of `shared/bench/primary-rays.md` at N = 32
//! (65,536 triangles), 192 × 192 primary rays of its camera, traced with
//! every structure. Each panel shows one structure's node tests (boxes,
//! slabs, cells or nodes visited) per primary ray as a heat map, all on one
//! colour scale: black 0, through blue, red and yellow, to white at
//! [`SCALE_MAX`] or more. A second image shows the primitive (triangle)
//! tests on the same layout, white at [`PRIMITIVE_SCALE_MAX`]. Panels, left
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

use crate::accel::bvh::Bvh;
use crate::accel::grid::UniformGrid;
use crate::accel::kdop::{Kdop3, Kdop7, Kdop13};
use crate::accel::kdtree::KdTree;
use crate::accel::octree::Octree;
use crate::accel::{Accelerator, Stats};
use crate::figures::primary_rays::{PrimaryRays, benchmark_teapot, mesh_triangles};
use crate::triangle::Triangle;
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{LinearImage, grid, write_png, write_text};
use shading::mesh::Up;
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "accel_cost_heatmap",
    label: "Extra 5.3.1",
    caption: "Node tests per primary ray as a heat map (black 0, white 64 or more), \
    teapot at N = 32 (65,536 triangles), one panel per structure: bvh_median, bvh_sah, kdop3, \
    kdop7, kdop13 / grid, kdtree, octree, colour bar. Silhouettes cost most; the grid pays for \
    empty cells; the means per ray are measured.",
    render,
};

/// Width and height of each panel in pixels (one primary ray per pixel).
const SIZE: u32 = 192;
/// The node-test count drawn white: every panel shares this scale.
pub const SCALE_MAX: f32 = 64.0;
/// The primitive-test count drawn white in the second image.
pub const PRIMITIVE_SCALE_MAX: f32 = 16.0;

/// How to build one structure.
type Build = fn(&[Triangle]) -> Box<dyn Accelerator>;

/// The structures shown, in panel order.
const STRUCTURES: [Build; 8] = [
    |t| Box::new(Bvh::median(t)),
    |t| Box::new(Bvh::sah(t)),
    |t| Box::new(Kdop3::new(t)),
    |t| Box::new(Kdop7::new(t)),
    |t| Box::new(Kdop13::new(t)),
    |t| Box::new(UniformGrid::new(t)),
    |t| Box::new(KdTree::new(t)),
    |t| Box::new(Octree::new(t)),
];

/// The heat colour map at `x` in `[0, 1]`: black, blue, red, yellow, white (linear RGB).
fn heat(x: f32) -> [f32; 3] {
    const STOPS: [[f32; 3]; 5] = [
        [0.0, 0.0, 0.0],
        [0.05, 0.1, 0.8],
        [0.9, 0.05, 0.05],
        [1.0, 0.85, 0.0],
        [1.0, 1.0, 1.0],
    ];
    let x = x.clamp(0.0, 1.0) * (STOPS.len() - 1) as f32;
    let k = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - k as f32;
    std::array::from_fn(|c| STOPS[k][c] + f * (STOPS[k + 1][c] - STOPS[k][c]))
}

/// A panel of `counts` (one per pixel, row-major) on the scale `0..=max`.
fn panel(counts: &[u64], max: f32) -> LinearImage {
    LinearImage::from_fn(SIZE, SIZE, |x, y| {
        image::Rgb(heat(counts[(y * SIZE + x) as usize] as f32 / max))
    })
}

/// The colour bar: the scale from 0 (left) to the maximum (right).
fn colour_bar() -> LinearImage {
    LinearImage::from_fn(SIZE, SIZE, |x, y| {
        if (SIZE / 3..2 * SIZE / 3).contains(&y) {
            image::Rgb(heat(x as f32 / (SIZE - 1) as f32))
        } else {
            image::Rgb([1.0; 3])
        }
    })
}

/// Writes the files into `out_dir` and returns their paths (PNGs first).
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let triangles = mesh_triangles(&benchmark_teapot(32));
    let rays = PrimaryRays::new(&triangles, Up::Z, SIZE, SIZE).ok_or("no triangles")?;
    let mut node_panels = Vec::new();
    let mut primitive_panels = Vec::new();
    let mut csv = String::from("structure,node_tests_per_ray,primitive_tests_per_ray\n");
    let mut means = Vec::new();
    for build in STRUCTURES {
        let structure = build(&triangles);
        let (mut nodes, mut primitives) = (Vec::new(), Vec::new());
        for i in 0..rays.len() {
            let mut stats = Stats::default();
            structure.closest_hit(&rays.ray(i), 0.0, f32::INFINITY, &mut stats);
            nodes.push(stats.node_tests);
            primitives.push(stats.primitive_tests);
        }
        let mean = |v: &[u64]| v.iter().sum::<u64>() as f64 / v.len() as f64;
        let (node_mean, primitive_mean) = (mean(&nodes), mean(&primitives));
        let _ = writeln!(
            csv,
            "{},{node_mean:.2},{primitive_mean:.2}",
            structure.name()
        );
        means.push(format!(
            "{} {node_mean:.1} / {primitive_mean:.1}",
            structure.name()
        ));
        node_panels.push(panel(&nodes, SCALE_MAX));
        primitive_panels.push(panel(&primitives, PRIMITIVE_SCALE_MAX));
    }
    node_panels.push(colour_bar());
    primitive_panels.push(colour_bar());
    let columns = 5;
    let png = out_dir.join(format!("{}.png", FIGURE.name));
    let primitives_png = out_dir.join("accel_cost_heatmap_primitives.png");
    let csv_path = out_dir.join(format!("{}.csv", FIGURE.name));
    write_png(&grid(&node_panels, columns, 4, [1.0; 3]), &png)?;
    write_png(
        &grid(&primitive_panels, columns, 4, [1.0; 3]),
        &primitives_png,
    )?;
    write_text(&csv_path, &csv)?;
    Ok(FigureOutput {
        files: vec![png, primitives_png, csv_path],
        measured: format!(
            "Measured node / primitive tests per primary ray: {}.",
            means.join(", ")
        ),
    })
}
