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

use crate::cluster::VertexClustering;
use crate::collapse::QuadricCollapse;
use crate::metric::{RMS_SAMPLES, hausdorff_distance, rms_error};
use crate::simplify::{Simplifier, target_triangles};
use lighting::chart::{AxisUnit, Panel, Series, plot_log_log_panels};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "chart_lod_error",
    label: "Chart 5.6.1",
    caption: "Simplification error (RMS and Hausdorff, fractions of the bounding-box \
    diagonal) against triangles kept and against time, for quadric edge collapse keeping \
    input positions, with optimal placement, and vertex clustering, on the bunny and the \
    low-poly teapot; meshoptimizer's bench figures as reference points. Clustering is the \
    least accurate; optimal placement has the lowest RMS error at every count. Our \
    clustering searches its grid size for the target count, which costs it most of its \
    speed advantage.",
    render,
};

/// The ratios charted.
pub const RATIOS: [f64; 6] = [0.5, 0.25, 0.1, 0.05, 0.025, 0.0125];

/// meshoptimizer's figures from the bench file: (mesh, ratio, method, triangles, RMS, H, ms).
pub const MESHOPT: [(&str, f64, &str, usize, f64, f64, f64); 6] = [
    ("bunny", 0.1, "simplify", 366, 0.00373, 0.0201, 2.1),
    ("bunny", 0.1, "simplify+update", 366, 0.00252, 0.0168, 2.1),
    ("bunny", 0.05, "simplify+update", 184, 0.00552, 0.0277, 2.0),
    ("bunny", 0.1, "sloppy", 310, 0.00745, 0.0434, 0.23),
    (
        "teapot-lowpoly",
        0.1,
        "simplify+update",
        97,
        0.00878,
        0.0381,
        0.42,
    ),
    (
        "teapot-lowpoly",
        0.05,
        "simplify+update",
        48,
        0.0153,
        0.0772,
        0.43,
    ),
];

/// One measured simplification.
#[derive(Clone, Debug)]
pub struct Row {
    /// The mesh.
    pub mesh: String,
    /// The method's name.
    pub method: &'static str,
    /// The ratio asked for.
    pub ratio: f64,
    /// Triangles kept.
    pub triangles: usize,
    /// RMS error.
    pub rms: f64,
    /// Hausdorff error.
    pub hausdorff: f64,
    /// Median seconds of the simplification alone.
    pub seconds: f64,
}

/// Simplifies `mesh` by `method` to `ratio`, `runs` times, and measures it.
pub fn measure(
    name: &str,
    mesh: &shading::mesh::Mesh,
    method: &dyn Simplifier,
    ratio: f64,
    runs: usize,
) -> Row {
    let target = target_triangles(mesh.triangle_count(), ratio);
    let mut times = Vec::new();
    let mut result = None;
    for _ in 0..runs.max(1) {
        let start = Instant::now();
        result = Some(method.simplify(mesh, target));
        times.push(start.elapsed().as_secs_f64());
    }
    let simplified = result.expect("one run").mesh;
    Row {
        mesh: name.to_owned(),
        method: method.name(),
        ratio,
        triangles: simplified.triangle_count(),
        rms: rms_error(mesh, &simplified, RMS_SAMPLES, 1),
        hausdorff: hausdorff_distance(mesh, &simplified).h,
        seconds: crate::tools::median(&mut times),
    }
}

/// Writes the chart, its CSV and the comparison table into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let methods: [&dyn Simplifier; 3] = [
        &QuadricCollapse::ENDPOINTS,
        &QuadricCollapse::PLACED,
        &VertexClustering,
    ];
    let mut rows = Vec::new();
    let mut table = String::from(
        "| mesh | f | ours: method | tris | RMS | H | ms | meshopt simplify+update: tris | RMS | H | ms | RMS ratio | H ratio | time ratio |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let mut measured = Vec::new();
    for name in super::MESHES {
        let input = super::load_mesh(name)?;
        for method in methods {
            for ratio in RATIOS {
                rows.push(measure(name, &input.mesh, method, ratio, 5));
            }
        }
        for ratio in [0.1, 0.05] {
            let ours = measure(name, &input.mesh, &QuadricCollapse::PLACED, ratio, 21);
            let Some(m) = MESHOPT
                .iter()
                .find(|m| m.0 == name && m.1 == ratio && m.2 == "simplify+update")
            else {
                continue;
            };
            let _ = writeln!(
                table,
                "| {name} | {:.0} % | {} | {} | {:.5} | {:.4} | {:.2} | {} | {} | {} | {} | {:.2} | {:.2} | {:.1} |",
                100.0 * ratio,
                ours.method,
                ours.triangles,
                ours.rms,
                ours.hausdorff,
                ours.seconds * 1e3,
                m.3,
                m.4,
                m.5,
                m.6,
                ours.rms / m.4,
                ours.hausdorff / m.5,
                ours.seconds * 1e3 / m.6
            );
            measured.push(format!(
                "{name} {:.0} %: {} triangles, RMS {:.5} ({:.2}× meshopt), H {:.4} ({:.2}×), {:.2} ms",
                100.0 * ratio,
                ours.triangles,
                ours.rms,
                ours.rms / m.4,
                ours.hausdorff,
                ours.hausdorff / m.5,
                ours.seconds * 1e3
            ));
        }
    }

    let csv = out_dir.join("chart_lod_error.csv");
    let mut text = String::from("method,param,error,seconds,mesh,triangles,rms,hausdorff\n");
    for r in &rows {
        let _ = writeln!(
            text,
            "{},{},{},{},{},{},{},{}",
            r.method, r.ratio, r.hausdorff, r.seconds, r.mesh, r.triangles, r.rms, r.hausdorff
        );
    }
    lighting::output::write_text(&csv, &text)?;
    let md = out_dir.join("chart_lod_error.md");
    lighting::output::write_text(&md, &table)?;

    let mut panels = Vec::new();
    for name in super::MESHES {
        for (what, pick) in [("RMS", 0usize), ("Hausdorff", 1)] {
            for (x_label, x_unit, by_time) in [
                ("triangles kept", AxisUnit::Count, false),
                ("time of the simplification", AxisUnit::Seconds, true),
            ] {
                let error = |r: &Row| if pick == 0 { r.rms } else { r.hausdorff };
                let mut series: Vec<Series> = methods
                    .iter()
                    .map(|m| Series {
                        name: m.name().to_owned(),
                        points: rows
                            .iter()
                            .filter(|r| r.mesh == name && r.method == m.name())
                            .map(|r| {
                                (
                                    if by_time {
                                        r.seconds
                                    } else {
                                        r.triangles as f64
                                    },
                                    error(r),
                                )
                            })
                            .collect(),
                    })
                    .collect();
                for method in ["simplify+update", "simplify", "sloppy"] {
                    let points: Vec<(f64, f64)> = MESHOPT
                        .iter()
                        .filter(|m| m.0 == name && m.2 == method)
                        .map(|m| {
                            let x = if by_time { m.6 * 1e-3 } else { m.3 as f64 };
                            (x, if pick == 0 { m.4 } else { m.5 })
                        })
                        .collect();
                    if !points.is_empty() {
                        series.push(Series {
                            name: format!("meshopt {method} (bench)"),
                            points,
                        });
                    }
                }
                panels.push(Panel {
                    title: format!("{name}: {what}"),
                    x_label: x_label.into(),
                    x_unit,
                    y_label: format!("{what} error / diagonal"),
                    y_unit: AxisUnit::Count,
                    series,
                });
            }
        }
    }
    let svg = out_dir.join("chart_lod_error.svg");
    plot_log_log_panels(
        &svg,
        "Simplification: error against triangles and time",
        &panels,
        4,
    )?;
    Ok(FigureOutput {
        files: vec![svg, csv, md],
        measured: format!(
            "Quadric collapse with optimal placement, this run (median of 21): {}.",
            measured.join("; ")
        ),
    })
}
