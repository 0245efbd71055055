//! Line charts whose axes may be linear: PSNR in decibels, frames along a path.
//!
//! `lighting::chart` draws log-log panels, right for error against cost.
//! Section 5.6.2's measurements also need a linear axis: a PSNR is already
//! a logarithm (dB), and a camera path is counted in frames. This is the
//! same kind of figure (SVG, panels of named series, one colour per name
//! in every panel, plotters' palette) with a choice per axis.

use lighting::chart::Series;
use plotters::coord::ranged1d::{AsRangedCoord, Ranged, ValueFormatter};
use plotters::prelude::*;
use std::error::Error;
use std::path::Path;

/// One chart of a [`plot_lines`] figure.
#[derive(Clone, Debug, PartialEq)]
pub struct LinePanel {
    /// The panel's title.
    pub title: String,
    /// The x axis' label.
    pub x_label: String,
    /// The y axis' label.
    pub y_label: String,
    /// Whether x is on a log scale (else linear).
    pub x_log: bool,
    /// Whether y is on a log scale (else linear).
    pub y_log: bool,
    /// The lines, joined in the order of their points (points a log axis cannot show are left out).
    pub series: Vec<Series>,
}

/// The axis range of `values` with a margin: a factor on a log axis, a share of the span on a linear one.
fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return (1.0, 10.0);
    }
    if log {
        (lo / 1.3, hi * 1.3)
    } else {
        let margin = ((hi - lo) * 0.06).max(1e-9 * hi.abs().max(1.0));
        (lo - margin, hi + margin)
    }
}

/// A tick label: at most four significant digits, no trailing zeros.
fn tick(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let text = format!("{:.4}", v);
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if v.abs() >= 1e4 {
        format!("{v:.0}")
    } else {
        text.to_owned()
    }
}

/// Draws `panels`, `columns` per row, under `title`, as one SVG at `path` (written whole).
///
/// ```
/// use realtime::figures::lines::{plot_lines, LinePanel};
/// use lighting::chart::Series;
/// let path = std::env::temp_dir().join("realtime_doc_lines/lines.svg");
/// let panel = LinePanel {
///     title: "PSNR".into(), x_label: "distance".into(), y_label: "dB".into(),
///     x_log: true, y_log: false,
///     series: vec![Series { name: "cube map".into(), points: vec![(3.0, 15.0), (300.0, 33.0)] }],
/// };
/// plot_lines(&path, "demo", &[panel], 1).unwrap();
/// assert!(std::fs::read_to_string(&path).unwrap().contains("cube map"));
/// ```
pub fn plot_lines(
    path: &Path,
    title: &str,
    panels: &[LinePanel],
    columns: usize,
) -> Result<(), Box<dyn Error>> {
    let columns = columns.max(1);
    let rows = panels.len().div_ceil(columns).max(1);
    let (panel_w, panel_h) = (620u32, 440u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(
            &mut svg,
            (panel_w * columns as u32, panel_h * rows as u32 + 40),
        )
        .into_drawing_area();
        root.fill(&WHITE)?;
        let root = root.titled(title, ("sans-serif", 24))?;
        let mut names: Vec<String> = Vec::new();
        for s in panels.iter().flat_map(|p| &p.series) {
            if !names.contains(&s.name) {
                names.push(s.name.clone());
            }
        }
        for (panel, area) in panels.iter().zip(root.split_evenly((rows, columns))) {
            let keep = |&(x, y): &(f64, f64)| {
                x.is_finite()
                    && y.is_finite()
                    && (!panel.x_log || x > 0.0)
                    && (!panel.y_log || y > 0.0)
            };
            let points = || {
                panel
                    .series
                    .iter()
                    .flat_map(|s| s.points.iter().filter(|p| keep(p)))
            };
            let (x0, x1) = range(points().map(|p| p.0), panel.x_log);
            let (y0, y1) = range(points().map(|p| p.1), panel.y_log);
            match (panel.x_log, panel.y_log) {
                (false, false) => draw_panel(&area, panel, &names, x0..x1, y0..y1)?,
                (true, false) => draw_panel(&area, panel, &names, (x0..x1).log_scale(), y0..y1)?,
                (false, true) => draw_panel(&area, panel, &names, x0..x1, (y0..y1).log_scale())?,
                (true, true) => draw_panel(
                    &area,
                    panel,
                    &names,
                    (x0..x1).log_scale(),
                    (y0..y1).log_scale(),
                )?,
            }
        }
        root.present()?;
    }
    lighting::output::write_text(path, &svg)?;
    Ok(())
}

/// One panel on `area` with the axes `x` and `y` (linear or log ranges).
fn draw_panel<DB, X, Y>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    panel: &LinePanel,
    names: &[String],
    x: X,
    y: Y,
) -> Result<(), Box<dyn Error>>
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y::CoordDescType: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(64)
        .build_cartesian_2d(x, y)?;
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .x_label_formatter(&|v| tick(*v))
        .y_label_formatter(&|v| tick(*v))
        .draw()?;
    for s in &panel.series {
        let index = names.iter().position(|n| *n == s.name).unwrap_or(0);
        let color = Palette99::pick(index).to_rgba();
        let points: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|&(x, y)| {
                x.is_finite()
                    && y.is_finite()
                    && (!panel.x_log || x > 0.0)
                    && (!panel.y_log || y > 0.0)
            })
            .collect();
        chart
            .draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))?
            .label(s.name.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
        if points.len() <= 40 {
            chart.draw_series(
                points
                    .into_iter()
                    .map(|p| Circle::new(p, 3, color.filled())),
            )?;
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 12))
        .draw()?;
    Ok(())
}
