//! Chart: how wrong and how fast are the representations of a BRDF (5.1.5).
//!
//! Every representation of `brdf_table`, `separable` and `sh_lobe` stands
//! in for the same analytic Cook-Torrance BRDF (GGX, α = 0.15, the model of
//! Fig. 5.11). For each one at several
//! budgets the chart plots its error against that model,
//! `brdf::relative_rms_error` over 2¹⁸ cosine-weighted pairs of directions (the
//! relative `L²` error of `f·cos θ_l·cos θ_v`), against its time per
//! evaluation (median of 15 runs over the same 4096 pairs, one call each,
//! direction to value, coordinates included). The point labels are the
//! budgets: a table's nodes per axis `n` (`n³` values), the number of
//! separable terms `K` (on a 32³ table: `K·(32 + 32²)` values), the order
//! `L` of the spherical-harmonic lobe (`L + 1` coefficients). A second
//! chart plots the same errors against the number of stored values, the
//! cost the chapter names ("tens, hundreds or thousands of coefficients").
//!
//! What to look for: the tables and the separable terms cost about the same
//! per call, most of it computing the half and difference angles, while the
//! series costs a few nanoseconds per order; the analytic model itself is
//! the fastest and exact. The representations earn their place when there
//! is no model, as with measured data.
//!
//! `cargo run --release -p lighting --example chart_brdf` writes
//! `out/lighting/chart_brdf.svg`, `out/lighting/chart_brdf.csv` (columns
//! `method,param,error,seconds`; seconds per evaluation) and
//! `out/lighting/chart_brdf_coefficients.svg`.

use crate::Vec3;
use crate::brdf::{Brdf, cosine_weighted_pairs, relative_rms_error};
use crate::brdf_table::{BrdfTable, Parameterization};
use crate::chart::{
    AxisUnit, Measurement, Panel, Series, describe_pareto_front, plot_error_vs_seconds,
    plot_log_log_panels, write_csv,
};
use crate::figure::{Figure, FigureOutput};
use crate::figures::fig5_11_brdf_representations::MODEL;
use crate::separable::SeparableBrdf;
use crate::sh_lobe::{ShCookTorrance, Window};
use std::error::Error;
use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "chart_brdf",
    label: "Chart 5.1.2",
    caption: "Relative RMS error of f·cos θ_l·cos θ_v against time per evaluation, log-log, \
    for a Cook-Torrance BRDF (α = 0.15) stored as tables over (θ_i, θ_o, Δφ), (θ_h, θ_d, φ_d) \
    and (√θ_h, θ_d, φ_d) (labels: nodes per axis), as separable terms (labels: terms) and as \
    spherical harmonics of D, truncated and Hann-windowed (labels: order); the analytic \
    model at error 0. A second chart: the same errors against the number of stored values.",
    render,
};

/// Pairs of directions the errors are measured over.
const ERROR_PAIRS: usize = 1 << 18;
/// Pairs each timing run evaluates.
const TIME_PAIRS: usize = 4096;
/// Timed runs per representation; the median is reported.
const RUNS: usize = 15;

/// Median time of one evaluation of `brdf`, in seconds, over `pairs` (normal `+z`).
fn seconds_per_eval<B: Brdf + ?Sized>(brdf: &B, pairs: &[(Vec3, Vec3)]) -> f64 {
    let mut runs: Vec<f64> = (0..RUNS)
        .map(|_| {
            let start = Instant::now();
            let mut sum = 0.0f32;
            for &(l, v) in black_box(pairs) {
                sum += brdf.eval(Vec3::Z, l, v);
            }
            black_box(sum);
            start.elapsed().as_secs_f64() / pairs.len() as f64
        })
        .collect();
    runs.sort_by(f64::total_cmp);
    runs[RUNS / 2]
}

/// One point: a measurement and the number of values the representation stores.
struct Point {
    measurement: Measurement,
    coefficients: usize,
}

/// Writes the files into `out_dir` and returns their paths (SVG first).
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let error_pairs = cosine_weighted_pairs(ERROR_PAIRS, 11);
    let time_pairs = cosine_weighted_pairs(TIME_PAIRS, 12);
    // Every representation is timed through `&dyn Brdf`, the model too, so
    // that all pay the same virtual call.
    let measure = |method: &str, param: String, brdf: &dyn Brdf, coefficients: usize| Point {
        measurement: Measurement::new(
            method,
            param,
            relative_rms_error(brdf, &MODEL, &error_pairs),
            seconds_per_eval(brdf, &time_pairs),
        ),
        coefficients,
    };

    // k_d, k_s, α and F0. The model comes first (`rows[0]`).
    let mut points = vec![measure(
        "Cook-Torrance (analytic)",
        String::new(),
        &MODEL,
        4,
    )];
    let tables = [
        ("table (θ_i, θ_o, Δφ)", Parameterization::IncidentOutgoing),
        ("table (θ_h, θ_d, φ_d)", Parameterization::HalfDifference),
        (
            "table (√θ_h, θ_d, φ_d)",
            Parameterization::HalfDifferenceSqrt,
        ),
    ];
    for (name, p) in tables {
        for n in [8, 16, 32, 64] {
            let table = BrdfTable::from_brdf(&MODEL, p, [n; 3]);
            points.push(measure(name, n.to_string(), &table, n * n * n));
        }
    }
    let separables = [
        (
            "separable (θ_i | θ_o, Δφ)",
            Parameterization::IncidentOutgoing,
        ),
        (
            "separable (√θ_h | θ_d, φ_d)",
            Parameterization::HalfDifferenceSqrt,
        ),
    ];
    for (name, p) in separables {
        let table = BrdfTable::from_brdf(&MODEL, p, [32; 3]);
        for terms in [1, 2, 4, 8] {
            let s = SeparableBrdf::factorize(&table, terms);
            let count = s.coefficient_count();
            points.push(measure(name, terms.to_string(), &s, count));
        }
    }
    for (name, window) in [("SH of D", Window::None), ("SH of D, Hann", Window::Hann)] {
        for order in [8, 16, 32, 64] {
            let sh = ShCookTorrance::new(MODEL, order, window);
            points.push(measure(name, order.to_string(), &sh, order + 1));
        }
    }

    let rows: Vec<Measurement> = points.iter().map(|p| p.measurement.clone()).collect();
    let svg = out_dir.join("chart_brdf.svg");
    let csv = out_dir.join("chart_brdf.csv");
    let coefficients_svg = out_dir.join("chart_brdf_coefficients.svg");
    plot_error_vs_seconds(
        &svg,
        "Representations of a BRDF: error against time (labels: n, K or L)",
        "time per evaluation",
        "relative RMS error of f·cos θl·cos θv",
        &rows,
    )?;
    write_csv(&csv, &rows)?;

    let mut series: Vec<Series> = Vec::new();
    for p in points.iter().filter(|p| p.measurement.error > 0.0) {
        let point = (p.coefficients as f64, p.measurement.error);
        match series.iter_mut().find(|s| s.name == p.measurement.method) {
            Some(s) => s.points.push(point),
            None => series.push(Series {
                name: p.measurement.method.clone(),
                points: vec![point],
            }),
        }
    }
    // Two panels, so that each legend finds a free corner: the series of
    // the lobe (tens of coefficients) and the tables (thousands).
    let (lobe, tables): (Vec<Series>, Vec<Series>) =
        series.into_iter().partition(|s| s.name.starts_with("SH"));
    let panel = |title: &str, series: Vec<Series>| Panel {
        title: title.into(),
        x_label: "stored values (coefficients)".into(),
        x_unit: AxisUnit::Count,
        y_label: "relative RMS error".into(),
        y_unit: AxisUnit::Count,
        series,
    };
    plot_log_log_panels(
        &coefficients_svg,
        "Representations of a BRDF: error against the number of stored values",
        &[
            panel("spherical harmonics of the lobe D", lobe),
            panel("tables and separable terms", tables),
        ],
        2,
    )?;

    let find = |method: &str, param: &str| {
        rows.iter()
            .find(|r| r.method == method && r.param == param)
            .map(|r| (r.error, r.seconds * 1e9))
            .unwrap_or((f64::NAN, f64::NAN))
    };
    let describe = |method: &str, param: &str, what: &str| {
        let (e, ns) = find(method, param);
        format!("{what} {:.2} % at {ns:.0} ns", 100.0 * e)
    };
    let measured = format!(
        "Analytic model {:.0} ns per evaluation; {}; {}; {}; {}. \
        Among the representations, not beaten on both counts, fastest first: {}.",
        find("Cook-Torrance (analytic)", "").1,
        describe(
            "table (√θ_h, θ_d, φ_d)",
            "32",
            "table 32³ over (√θ_h, θ_d, φ_d)"
        ),
        describe("separable (√θ_h | θ_d, φ_d)", "1", "one separable term"),
        describe(
            "separable (θ_i | θ_o, Δφ)",
            "1",
            "one term in (θ_i | θ_o, Δφ)"
        ),
        describe("SH of D", "32", "SH of D to order 32"),
        describe_pareto_front(&rows[1..]),
    );
    Ok(FigureOutput {
        files: vec![svg, csv, coefficients_svg],
        measured,
    })
}
