//! Chart 5.5.3: wavelet radiosity, error against the number of links and against time, for the
//! Haar basis (hierarchical radiosity) and the piecewise-linear basis.
//!
//! The scene is [`wavelet_floor`](super::wavelet_floor)'s: a unit floor of
//! ρ = ½ lit by a unit square lamp, whose exact radiosity is known at every
//! point of the floor (Lambert's formula), in its two placements:
//!
//! - `ceiling`: the lamp parallel 1 above the floor; B is smooth;
//! - `wall`: the lamp standing on the floor's edge; where the two touch, B
//!   has no limit at the corners, which no polynomial basis can follow.
//!
//! For each placement and each basis, [`WaveletRadiosity`] is built and
//! solved with hierarchical radiosity's oracle at A_ε = [`CHART_MIN_AREA`]
//! (64 × 64 elements at most) and F_ε from [`F_EPS`] downwards; the error
//! is the relative L2 error of B over the floor ([`floor_error`]). A series
//! stops after its first run with more than [`MAX_COUPLINGS`] couplings. Then every pair of
//! elements is linked (F_ε = 0) at A_ε = [`UNIFORM_MIN_AREA`], for the
//! error against the elements' side h: the order of each basis.
//!
//! Three panels per placement: the error against the links (each a 1 × 1
//! coupling for Haar, 4 × 4 for the linear basis), against seconds (the
//! build, which computes the couplings, and the solve, on one thread), and
//! against h under uniform refinement.
//!
//! What to look for: above the ceiling lamp, the linear basis reaches
//! Haar's best error with a few hundred times fewer links and far less time
//! in spite of its 16 couplings a link, and its uniform error falls like h²
//! against Haar's h. Beside the wall lamp the linear basis still needs far
//! fewer links, but its uniform error falls only like h, as Haar's does: the
//! order of a basis pays only where the radiosity is smooth.
//!
//! `cargo run --release -p radiosity --example chart_wavelet` writes
//! `out/radiosity/chart_wavelet.svg` and `out/radiosity/chart_wavelet.csv`
//! (columns `method,param,error,seconds,links,couplings,leaves,max_jump`:
//! `method` is `<lamp>_<basis>` for the F_ε runs, `param` their F_ε, and
//! `<lamp>_<basis>_uniform` for the uniform ones, `param` their A_ε;
//! `max_jump` is the largest jump across an element edge over the floor's
//! mean B).

use super::wavelet_floor::{FloorError, Lamp, floor_error, lamp_and_floor};
use crate::hierarchical::HierarchicalOptions;
use crate::wavelet::{Basis, WaveletRadiosity};
use lighting::chart::{AxisUnit, Panel, Series, plot_log_log_panels};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "radiosity",
    name: "chart_wavelet",
    label: "Chart 5.5.3",
    caption: "Wavelet radiosity on a unit floor lit by a square lamp (exact answer by \
        Lambert's formula), log-log: the relative L2 error of the floor's radiosity against the \
        number of links (left), against seconds to build and solve (middle), and against the \
        element side under uniform refinement (right), for the Haar basis, which is \
        hierarchical radiosity, and the piecewise-linear basis; the lamp parallel above the \
        floor (top row) and standing on its edge (bottom row). Each dot of the first two panels \
        is one link threshold F_ε.",
    render,
};

/// A_ε of the F_ε runs: 64 × 64 elements at most on the unit floor.
pub const CHART_MIN_AREA: f64 = 1.0 / 4096.0;
/// The link thresholds, coarse to fine.
pub const F_EPS: [f64; 8] = [0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001, 0.0005];
/// A_ε of the uniform runs (F_ε = 0): 4 × 4 to 16 × 16 elements.
pub const UNIFORM_MIN_AREA: [f64; 3] = [1.0 / 16.0, 1.0 / 64.0, 1.0 / 256.0];
/// A series stops after its first run with more couplings than this (about 2 to 4 s of work on
/// one thread): a budget in work rather than in seconds, so the chart has the same points on
/// any machine.
pub const MAX_COUPLINGS: usize = 500_000;

/// Runs shorter than this are repeated until it has passed, and timed by their mean.
const MIN_SECONDS: f64 = 0.05;

/// One measured run.
struct Run {
    param: f64,
    error: FloorError,
    seconds: f64,
    links: usize,
    couplings: usize,
    leaves: usize,
}

/// Builds and solves `basis` on `lamp`'s floor with F_ε `f_eps` and A_ε `min_area`, timed.
fn run(lamp: Lamp, basis: Basis, f_eps: f64, min_area: f64, param: f64) -> Run {
    let options = HierarchicalOptions {
        f_eps,
        min_area,
        ..Default::default()
    };
    // Cheap runs are repeated until MIN_SECONDS have passed, and their mean time is kept: a
    // single run of a millisecond is mostly the first touch of its memory.
    let clock = Instant::now();
    let mut runs = 0;
    let w = loop {
        let mut w = WaveletRadiosity::build(&lamp_and_floor(lamp), options, basis);
        w.solve();
        runs += 1;
        if clock.elapsed().as_secs_f64() >= MIN_SECONDS {
            break w;
        }
    };
    let seconds = clock.elapsed().as_secs_f64() / runs as f64;
    Run {
        param,
        error: floor_error(lamp, &w),
        seconds,
        links: w.link_count(),
        couplings: w.coupling_count(),
        leaves: w.hierarchy().leaf_count(),
    }
}

/// The smallest number of links, and its seconds, with which `runs` reach `target`, if they do.
fn first_below(runs: &[Run], target: f64) -> Option<&Run> {
    runs.iter().find(|r| r.error.l2 <= target)
}

/// Writes the files into `out_dir` and returns their paths (SVG first).
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut csv = String::from("method,param,error,seconds,links,couplings,leaves,max_jump\n");
    let mut panels = Vec::new();
    let mut sentences = Vec::new();
    for lamp in Lamp::ALL {
        let (mut by_links, mut by_seconds, mut by_side) = (Vec::new(), Vec::new(), Vec::new());
        let mut adaptive = Vec::new();
        let mut orders = Vec::new();
        for basis in Basis::ALL {
            let mut runs = Vec::new();
            for f_eps in F_EPS {
                let r = run(lamp, basis, f_eps, CHART_MIN_AREA, f_eps);
                let enough = r.couplings > MAX_COUPLINGS;
                runs.push(r);
                if enough {
                    break;
                }
            }
            let uniform: Vec<Run> = UNIFORM_MIN_AREA
                .iter()
                .map(|&a| run(lamp, basis, 0.0, a, a))
                .collect();
            let name = format!("{}_{}", lamp.name(), basis.name());
            for (method, list) in [(name.clone(), &runs), (format!("{name}_uniform"), &uniform)] {
                for r in list {
                    writeln!(
                        csv,
                        "{method},{},{:.6e},{:.6e},{},{},{},{:.6e}",
                        r.param,
                        r.error.l2,
                        r.seconds,
                        r.links,
                        r.couplings,
                        r.leaves,
                        r.error.max_jump
                    )?;
                }
            }
            let series = |points: Vec<(f64, f64)>| Series {
                name: basis.name().to_string(),
                points,
            };
            by_links.push(series(
                runs.iter().map(|r| (r.links as f64, r.error.l2)).collect(),
            ));
            by_seconds.push(series(
                runs.iter().map(|r| (r.seconds, r.error.l2)).collect(),
            ));
            by_side.push(series(
                uniform
                    .iter()
                    .map(|r| (r.param.sqrt(), r.error.l2))
                    .collect(),
            ));
            // The order from the last halving of the side: log2 of the error's ratio.
            let [.., a, b] = &uniform[..] else {
                unreachable!("UNIFORM_MIN_AREA has at least two entries")
            };
            orders.push(format!(
                "{} {:.2}",
                basis.name(),
                (a.error.l2 / b.error.l2).log2()
            ));
            adaptive.push(runs);
        }
        // How the linear basis reaches Haar's best error.
        let [haar, linear] = &adaptive[..] else {
            unreachable!("two bases")
        };
        let best = haar
            .iter()
            .min_by(|a, b| a.error.l2.total_cmp(&b.error.l2))
            .ok_or("no Haar run")?;
        let reach =
            first_below(linear, best.error.l2).map_or("does not reach it".to_string(), |r| {
                format!(
                    "reaches it with {} links in {:.3} s (F_ε = {})",
                    r.links, r.seconds, r.param
                )
            });
        sentences.push(format!(
            "{} lamp: Haar's best error {:.2e} takes {} links and {:.3} s (F_ε = {}); the linear \
             basis {reach}; its best is {:.2e}. Order under uniform refinement: {}.",
            lamp.name(),
            best.error.l2,
            best.links,
            best.seconds,
            best.param,
            linear
                .iter()
                .map(|r| r.error.l2)
                .fold(f64::INFINITY, f64::min),
            orders.join(", "),
        ));
        let title = match lamp {
            Lamp::Ceiling => "lamp above the floor",
            Lamp::Wall => "lamp on the floor's edge",
        };
        let panel = |what: &str, x_label: &str, x_unit, series| Panel {
            title: format!("{title}: {what}"),
            x_label: x_label.into(),
            x_unit,
            y_label: "relative L2 error of B".into(),
            y_unit: AxisUnit::Count,
            series,
        };
        panels.push(panel(
            "error against links",
            "links",
            AxisUnit::Count,
            by_links,
        ));
        panels.push(panel(
            "error against time",
            "seconds (build and solve, one thread)",
            AxisUnit::Seconds,
            by_seconds,
        ));
        panels.push(panel(
            "uniform refinement",
            "element side h (F_ε = 0)",
            AxisUnit::Count,
            by_side,
        ));
    }
    let svg = out_dir.join("chart_wavelet.svg");
    let csv_path = out_dir.join("chart_wavelet.csv");
    lighting::output::write_text(&csv_path, &csv)?;
    plot_log_log_panels(
        &svg,
        "Wavelet radiosity: the Haar and the linear basis on the same oracle",
        &panels,
        3,
    )?;
    Ok(FigureOutput {
        files: vec![svg, csv_path],
        measured: format!("Measured: {}", sentences.join(" ")),
    })
}
