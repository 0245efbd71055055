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

use crate::strips::stripify;
use crate::vertex_cache::{acmr, misses, tipsify};
use lighting::chart::{AxisUnit, Panel, Series, plot_log_log_panels};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "chart_strips_cache",
    label: "Chart 5.6.3",
    caption: "Vertices sent per triangle against cache misses per triangle (ACMR, FIFO caches \
    of 16 and 32), for the triangle list in file order and in Tipsify's order and for the \
    greedy strips, on the bunny and the low-poly teapot. Strips send about a third of a \
    list's indices, but a cache-ordered list transforms no more vertices than strips do.",
    render,
};

/// Writes the chart and its CSV into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut text = String::from(
        "method,param,error,seconds,vertices_per_triangle,acmr16,acmr32,lower_bound\n",
    );
    let mut series16 = Vec::new();
    let mut series32 = Vec::new();
    let mut measured = Vec::new();
    for name in super::MESHES {
        let input = super::load_mesh(name)?;
        let mesh = &input.mesh;
        let v = mesh.vertex_count();
        let m = mesh.triangle_count() as f64;
        let start = Instant::now();
        let tipsified = tipsify(mesh, 16);
        let t_tipsify = start.elapsed().as_secs_f64();
        let start = Instant::now();
        let strips = stripify(mesh);
        let t_strips = start.elapsed().as_secs_f64();
        let stream: Vec<u32> = strips
            .strips
            .iter()
            .flat_map(|s| s.indices.clone())
            .collect();
        let strip_acmr = |k| misses(stream.iter().copied(), k, v) as f64 / m;
        let points = [
            (
                "list, file order",
                3.0,
                acmr(&mesh.triangles, 16, v),
                acmr(&mesh.triangles, 32, v),
                0.0,
            ),
            (
                "list, Tipsify",
                3.0,
                acmr(&tipsified, 16, v),
                acmr(&tipsified, 32, v),
                t_tipsify,
            ),
            (
                "strips",
                strips.per_triangle(),
                strip_acmr(16),
                strip_acmr(32),
                t_strips,
            ),
        ];
        for (method, per, a16, a32, seconds) in points {
            let _ = writeln!(
                text,
                "{method},{name},{a16},{seconds},{per},{a16},{a32},{}",
                v as f64 / m
            );
            let label = format!("{name}: {method}");
            series16.push(Series {
                name: label.clone(),
                points: vec![(per, a16)],
            });
            series32.push(Series {
                name: label,
                points: vec![(per, a32)],
            });
        }
        measured.push(format!(
            "{name}: list in file order ACMR {:.3} (16) / {:.3} (32), Tipsify {:.3} / {:.3}, \
             strips {:.3} sent per triangle with ACMR {:.3} / {:.3}; lower bound {:.3}",
            points[0].2,
            points[0].3,
            points[1].2,
            points[1].3,
            points[2].1,
            points[2].2,
            points[2].3,
            v as f64 / m
        ));
    }
    let csv = out_dir.join("chart_strips_cache.csv");
    lighting::output::write_text(&csv, &text)?;
    let panel = |title: &str, series| Panel {
        title: title.into(),
        x_label: "vertices sent per triangle".into(),
        x_unit: AxisUnit::Count,
        y_label: "cache misses per triangle (ACMR)".into(),
        y_unit: AxisUnit::Count,
        series,
    };
    let svg = out_dir.join("chart_strips_cache.svg");
    plot_log_log_panels(
        &svg,
        "Strips against the vertex cache",
        &[
            panel("FIFO cache of 16", series16),
            panel("FIFO cache of 32", series32),
        ],
        2,
    )?;
    Ok(FigureOutput {
        files: vec![svg, csv],
        measured: format!("This run: {}.", measured.join("; ")),
    })
}
