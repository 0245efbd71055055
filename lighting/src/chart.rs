//! # Measurements: error against time, as CSV and as an SVG chart
//!
//! The chapter keeps trading accuracy for speed: a fast square root, fewer
//! lights, a coarser hemicube, a lower level of detail. Every crate of the
//! workspace measures such a trade the same way, as rows of a
//! [`Measurement`] (which method, with which parameter, how wrong, how
//! slow), writes them with [`write_csv`] (columns `method,param,error,seconds`)
//! and draws them with [`plot_error_vs_seconds`]: a log-log chart with one
//! coloured line per method, its points joined in the order of the
//! parameter. Good methods sit in the bottom-left corner.
//!
//! Measurements of another shape (cost against problem size, one line per
//! method, several quantities side by side) are drawn with
//! [`plot_log_log_panels`]: a figure of log-log [`Panel`]s of [`Series`].
//!
//! The charts are SVG (no system fonts, no bitmap backend): open them in a
//! browser.

use plotters::prelude::*;
use std::io;
use std::path::Path;

/// One measured point: a method, its parameter, its error and its cost.
///
/// ```
/// use lighting::chart::Measurement;
/// let m = Measurement::new("fast_inv_sqrt", "1", 1.75e-3, 1.2e-9);
/// assert_eq!(m.param, "1");
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Measurement {
    /// The method's name, e.g. `"fast_inv_sqrt"`; one chart series per method.
    pub method: String,
    /// The method's parameter, e.g. a number of Newton steps (`"1"`); may be empty.
    /// Points of one method are joined in the order of `param` (numerically
    /// when every `param` of the method is a number).
    pub param: String,
    /// The error, in whatever unit the chart's y label names (≥ 0).
    pub error: f64,
    /// The cost in seconds (per call, per frame, ...: the caller says which).
    pub seconds: f64,
}

impl Measurement {
    /// A measurement from its four fields.
    pub fn new(
        method: impl Into<String>,
        param: impl Into<String>,
        error: f64,
        seconds: f64,
    ) -> Self {
        Measurement {
            method: method.into(),
            param: param.into(),
            error,
            seconds,
        }
    }
}

/// The CSV header line [`write_csv`] writes (without the newline).
pub const CSV_HEADER: &str = "method,param,error,seconds";

/// Quotes a CSV field only if it needs it (RFC 4180: comma, quote, newline).
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_owned()
    }
}

/// Formats a number so that it reads back exactly: plain decimals between
/// 1e-3 and 1e6, scientific notation otherwise (Rust's shortest round trip).
fn csv_number(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) || !x.is_finite() {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// Writes `rows` as CSV to `path`, creating the parent folders.
///
/// The header is exactly `method,param,error,seconds`; fields are quoted only
/// when they contain a comma, a quote or a line break; numbers are written so
/// that they parse back to the same `f64` (`0.0343`, `1.2e-9`). Lines end
/// with `\n`.
///
/// ```
/// use lighting::chart::{write_csv, Measurement};
/// let path = std::env::temp_dir().join("lighting_doc_write_csv/m.csv");
/// write_csv(&path, &[Measurement::new("a, b", "2", 0.5, 1e-9)]).unwrap();
/// let text = std::fs::read_to_string(&path).unwrap();
/// assert_eq!(text, "method,param,error,seconds\n\"a, b\",2,0.5,1e-9\n");
/// ```
pub fn write_csv(path: &Path, rows: &[Measurement]) -> io::Result<()> {
    let mut text = format!("{CSV_HEADER}\n");
    for row in rows {
        text += &format!(
            "{},{},{},{}\n",
            csv_field(&row.method),
            csv_field(&row.param),
            csv_number(row.error),
            csv_number(row.seconds)
        );
    }
    crate::output::write_text(path, &text).map_err(|e| io::Error::new(e.source.kind(), e))
}

/// Splits CSV text into records of fields (RFC 4180 quoting).
fn parse_csv_records(text: &str) -> Vec<Vec<String>> {
    let mut records = Vec::new();
    let mut record = Vec::new();
    let mut field = String::new();
    let mut in_quotes = false;
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match (in_quotes, c) {
            (true, '"') if chars.peek() == Some(&'"') => {
                chars.next();
                field.push('"');
            }
            (true, '"') => in_quotes = false,
            (true, c) => field.push(c),
            (false, '"') => in_quotes = true,
            (false, ',') => record.push(std::mem::take(&mut field)),
            (false, '\r') => {}
            (false, '\n') => {
                record.push(std::mem::take(&mut field));
                records.push(std::mem::take(&mut record));
            }
            (false, c) => field.push(c),
        }
    }
    if !field.is_empty() || !record.is_empty() {
        record.push(field);
        records.push(record);
    }
    records
}

/// Reads a CSV file written by [`write_csv`] back into measurements.
///
/// Expects the header [`CSV_HEADER`]; fails with `InvalidData` on a wrong
/// header, a row without four fields or a number that does not parse.
///
/// ```
/// use lighting::chart::{read_csv, write_csv, Measurement};
/// let path = std::env::temp_dir().join("lighting_doc_read_csv/m.csv");
/// let rows = vec![Measurement::new("f32::sqrt", "", 5.96e-8, 3.1e-10)];
/// write_csv(&path, &rows).unwrap();
/// assert_eq!(read_csv(&path).unwrap(), rows);
/// ```
pub fn read_csv(path: &Path) -> io::Result<Vec<Measurement>> {
    let invalid = |what: String| io::Error::new(io::ErrorKind::InvalidData, what);
    let text = std::fs::read_to_string(path)?;
    let mut records = parse_csv_records(&text).into_iter();
    match records.next() {
        Some(header) if header.join(",") == CSV_HEADER => {}
        other => {
            return Err(invalid(format!(
                "expected header {CSV_HEADER}, found {other:?}"
            )));
        }
    }
    records
        .map(|fields| match <[String; 4]>::try_from(fields) {
            Ok([method, param, error, seconds]) => {
                let number = |s: &str| {
                    s.parse::<f64>()
                        .map_err(|e| invalid(format!("bad number {s:?}: {e}")))
                };
                Ok(Measurement {
                    error: number(&error)?,
                    seconds: number(&seconds)?,
                    method,
                    param,
                })
            }
            Err(fields) => Err(invalid(format!("expected 4 fields, found {fields:?}"))),
        })
        .collect()
}

/// The points no other point beats on both counts, fastest first: the lower
/// left edge of a chart of error against time (its Pareto front).
///
/// Each point of the front is more accurate than every faster point, so
/// reading it left to right says which method (and parameter) to take for
/// each budget of time. Points with a non-finite error or time are skipped.
///
/// ```
/// use lighting::chart::{Measurement, pareto_front};
/// let rows = [
///     Measurement::new("fine", "1", 0.01, 2.0),
///     Measurement::new("coarse", "1", 0.1, 1.0),
///     Measurement::new("coarse", "2", 0.05, 3.0), // slower and less accurate than "fine"
/// ];
/// let front: Vec<&str> = pareto_front(&rows).iter().map(|m| m.method.as_str()).collect();
/// assert_eq!(front, ["coarse", "fine"]);
/// ```
pub fn pareto_front(rows: &[Measurement]) -> Vec<&Measurement> {
    let mut points: Vec<&Measurement> = rows
        .iter()
        .filter(|r| r.error.is_finite() && r.seconds.is_finite())
        .collect();
    points.sort_by(|a, b| {
        a.seconds
            .total_cmp(&b.seconds)
            .then(a.error.total_cmp(&b.error))
    });
    let mut front: Vec<&Measurement> = Vec::new();
    for point in points {
        if front.last().is_none_or(|best| point.error < best.error) {
            front.push(point);
        }
    }
    front
}

/// A number with three significant digits, in plain decimals from 0.001 up, else in
/// scientific notation: `0.197`, `0.00310`, `3.10e-5`.
fn three_digits(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        format!("{x}")
    } else if x.abs() >= 1e-3 {
        let decimals = (2 - x.abs().log10().floor() as i32).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.2e}")
    }
}

/// [`pareto_front`] as a phrase for a caption: each point's method, parameter
/// and error, fastest first, e.g. `"point 0.197, trilinear gl 0.0770, ewa 0.0410"`.
///
/// ```
/// use lighting::chart::{Measurement, describe_pareto_front};
/// let rows = [
///     Measurement::new("fine", "1", 0.0123, 2.0),
///     Measurement::new("coarse", "", 0.1, 1.0),
/// ];
/// assert_eq!(describe_pareto_front(&rows), "coarse 0.100, fine 1 0.0123");
/// ```
pub fn describe_pareto_front(rows: &[Measurement]) -> String {
    let points: Vec<String> = pareto_front(rows)
        .iter()
        .map(|m| match m.param.as_str() {
            "" => format!("{} {}", m.method, three_digits(m.error)),
            param => format!("{} {param} {}", m.method, three_digits(m.error)),
        })
        .collect();
    points.join(", ")
}

/// Formats a time in seconds with an SI prefix: `1 ns`, `20 µs`, `3 s`.
fn format_seconds(seconds: f64) -> String {
    let (scale, unit) = match seconds.abs() {
        s if s >= 1.0 => (1.0, "s"),
        s if s >= 1e-3 => (1e3, "ms"),
        s if s >= 1e-6 => (1e6, "µs"),
        s if s >= 1e-9 => (1e9, "ns"),
        _ => (1e12, "ps"),
    };
    let value = seconds * scale;
    if (value - value.round()).abs() < 1e-6 * value.abs().max(1.0) {
        format!("{value:.0} {unit}")
    } else {
        format!("{value:.1} {unit}")
    }
}

/// Labels a log-axis tick only at 1, 2 and 5 times a power of ten, so that
/// the many minor ticks plotters draws do not overlap.
fn label_if_round(value: f64, format: impl Fn(f64) -> String) -> String {
    let mantissa = value / 10f64.powf(value.log10().floor());
    if [1.0, 2.0, 5.0, 10.0]
        .iter()
        .any(|m| (mantissa - m).abs() < 1e-6)
    {
        format(value)
    } else {
        String::new()
    }
}

/// Series colours: the Tableau 10 palette, distinct on white.
const SERIES_COLORS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Sort key for the parameters of one series: numeric if all parse.
fn param_order(rows: &mut [&Measurement]) {
    if rows.iter().all(|r| r.param.trim().parse::<f64>().is_ok()) {
        rows.sort_by(|a, b| {
            let a: f64 = a.param.trim().parse().unwrap_or(0.0);
            let b: f64 = b.param.trim().parse().unwrap_or(0.0);
            a.total_cmp(&b)
        });
    } else {
        rows.sort_by(|a, b| a.param.cmp(&b.param));
    }
}

/// A log axis range covering `[lo, hi]` with a margin of a fifth of the span
/// (at least a factor of 2) on each side.
fn log_range(lo: f64, hi: f64) -> std::ops::Range<f64> {
    let (llo, lhi) = (lo.log10(), hi.log10());
    let margin = ((lhi - llo) * 0.2).max(2f64.log10());
    10f64.powf(llo - margin)..10f64.powf(lhi + margin)
}

/// The place for the legend of a log-log chart over `x_range` × `y_range`
/// that covers the fewest of `points`: the legend is `size` (width, height,
/// as fractions of the plotting area) and may sit in a corner or in the
/// middle of a side; `preferred` wins a tie, then the corners, then the
/// middles of the sides.
fn legend_position(
    points: &[(f64, f64)],
    x_range: &std::ops::Range<f64>,
    y_range: &std::ops::Range<f64>,
    size: (f64, f64),
    preferred: SeriesLabelPosition,
) -> SeriesLabelPosition {
    use SeriesLabelPosition::*;
    let unit = |v: f64, r: &std::ops::Range<f64>| {
        (v.log10() - r.start.log10()) / (r.end.log10() - r.start.log10())
    };
    // A point's dot and label reach about 3 % beyond it.
    let pad = 0.03;
    let (w, h) = (size.0 + pad, size.1 + pad);
    let band = |t: f64, extent: f64, place: u8| match place {
        0 => t < extent,
        1 => (t - 0.5).abs() < extent / 2.0,
        _ => t > 1.0 - extent,
    };
    // (position, horizontal place, vertical place): 0 low, 1 middle, 2 high.
    let candidates = [
        (UpperRight, 2, 2),
        (UpperLeft, 0, 2),
        (LowerRight, 2, 0),
        (LowerLeft, 0, 0),
        (UpperMiddle, 1, 2),
        (LowerMiddle, 1, 0),
        (MiddleRight, 2, 1),
        (MiddleLeft, 0, 1),
    ];
    let covered = |&(_, across, up): &(SeriesLabelPosition, u8, u8)| {
        points
            .iter()
            .filter(|&&(x, y)| band(unit(x, x_range), w, across) && band(unit(y, y_range), h, up))
            .count()
    };
    let fewest = candidates.iter().map(covered).min().unwrap_or(0);
    candidates
        .iter()
        .find(|c| c.0 == preferred && covered(c) == fewest)
        .or_else(|| candidates.iter().find(|c| covered(c) == fewest))
        .map_or(preferred, |c| c.0.clone())
}

/// The size of a legend of `names` as fractions of a plotting area of
/// `width` × `height` pixels, at a label font of `font_px`.
fn legend_size<'a>(
    names: impl Iterator<Item = &'a str>,
    width: f64,
    height: f64,
    font_px: f64,
) -> (f64, f64) {
    let (mut count, mut longest) = (0usize, 0usize);
    for name in names {
        count += 1;
        longest = longest.max(name.chars().count());
    }
    let w = 0.55 * font_px * longest as f64 + 45.0;
    let h = 1.3 * font_px * count as f64 + 16.0;
    (w / width, h / height)
}

/// Draws `rows` as an SVG chart of error against time, log-log, at `path`.
///
/// - x axis: `seconds`, log scale, ticks labelled with SI prefixes
///   (`1 ns`, `10 ns`, ...) under `x_label`; y axis: `error`, log scale,
///   labelled `y_label`; `title` above.
/// - One coloured series per distinct `method` (in order of first
///   appearance), its points joined in the order of `param` (numeric order
///   when all of the method's params are numbers) and each point labelled
///   with its `param`; a legend names the methods.
/// - Axis ranges come from the data with a margin on each side; the legend
///   goes in the corner (or the middle of a side) where it covers the
///   fewest points (upper right if it ties).
/// - **Zero (or negative) errors** cannot be drawn on a log axis: they are
///   drawn at a floor one decade below the smallest positive error of all
///   rows (1e-16 if there is none), and their label gets a "(0)" suffix.
///   Times ≤ 0 are clamped the same way. Rows with a NaN or infinite error
///   or time are left out.
///
/// The parent folders of `path` are created. Fails if the file cannot be
/// written.
///
/// ```
/// use lighting::chart::{plot_error_vs_seconds, Measurement};
/// let path = std::env::temp_dir().join("lighting_doc_plot/chart.svg");
/// let rows = [Measurement::new("exact", "", 0.0, 2e-9), Measurement::new("fast", "0", 0.03, 1e-9)];
/// plot_error_vs_seconds(&path, "demo", "time per call", "max relative error", &rows).unwrap();
/// assert!(std::fs::read_to_string(&path).unwrap().contains("fast"));
/// ```
pub fn plot_error_vs_seconds(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    rows: &[Measurement],
) -> Result<(), Box<dyn std::error::Error>> {
    let rows: Vec<&Measurement> = rows
        .iter()
        .filter(|r| r.error.is_finite() && r.seconds.is_finite())
        .collect();
    let floor_of = |values: &mut dyn Iterator<Item = f64>| {
        values
            .filter(|&v| v > 0.0)
            .fold(None, |m: Option<f64>, v| Some(m.map_or(v, |m| m.min(v))))
            .map_or(1e-16, |m| m / 10.0)
    };
    let error_floor = floor_of(&mut rows.iter().map(|r| r.error));
    let seconds_floor = floor_of(&mut rows.iter().map(|r| r.seconds));
    let point = |r: &Measurement| (r.seconds.max(seconds_floor), r.error.max(error_floor));

    let (mut x_lo, mut x_hi, mut y_lo, mut y_hi) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for r in &rows {
        let (x, y) = point(r);
        (x_lo, x_hi, y_lo, y_hi) = (x_lo.min(x), x_hi.max(x), y_lo.min(y), y_hi.max(y));
    }
    if rows.is_empty() {
        (x_lo, x_hi, y_lo, y_hi) = (1e-9, 1e-6, 1e-6, 1.0);
    }

    let mut methods: Vec<&str> = Vec::new();
    for r in &rows {
        if !methods.contains(&r.method.as_str()) {
            methods.push(&r.method);
        }
    }

    let (x_range, y_range) = (log_range(x_lo, x_hi), log_range(y_lo, y_hi));
    let all_points: Vec<(f64, f64)> = rows.iter().map(|r| point(r)).collect();
    // The plotting area is about 800 × 480 of the 900 × 600 pixels.
    let size = legend_size(methods.iter().copied(), 800.0, 480.0, 14.0);
    let legend = legend_position(
        &all_points,
        &x_range,
        &y_range,
        size,
        SeriesLabelPosition::UpperRight,
    );
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 600)).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x_range.clone().log_scale(), y_range.clone().log_scale())?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .x_label_formatter(&|x| label_if_round(*x, format_seconds))
            .y_label_formatter(&|y| label_if_round(*y, |y| format!("{y:.0e}")))
            .draw()?;

        for (index, method) in methods.iter().enumerate() {
            let color = SERIES_COLORS[index % SERIES_COLORS.len()].to_rgba();
            let mut series: Vec<&Measurement> = rows
                .iter()
                .copied()
                .filter(|r| r.method == *method)
                .collect();
            param_order(&mut series);
            let points: Vec<(f64, f64)> = series.iter().map(|r| point(r)).collect();
            chart
                .draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))?
                .label(*method)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            chart.draw_series(series.iter().zip(&points).map(|(r, &p)| {
                let label = if r.error > 0.0 {
                    r.param.clone()
                } else if r.param.is_empty() {
                    "(0)".to_owned()
                } else {
                    format!("{} (0)", r.param)
                };
                EmptyElement::at(p)
                    + Circle::new((0, 0), 4, color.filled())
                    + Text::new(label, (6, -14), ("sans-serif", 13))
            }))?;
        }
        chart
            .configure_series_labels()
            .position(legend)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()?;
        root.present()?;
    }
    crate::output::write_text(path, &svg)?;
    Ok(())
}

/// What the numbers on a log axis of [`plot_log_log_panels`] count, for their tick labels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AxisUnit {
    /// Plain counts: `1`, `10`, `1k`, `1M`.
    Count,
    /// Times in seconds, with SI prefixes: `1 ns`, `10 µs`, `2 s`.
    Seconds,
    /// Sizes in bytes: `1 kB`, `10 MB` (powers of 1000).
    Bytes,
}

impl AxisUnit {
    /// The tick label of `value` in this unit.
    fn format(self, value: f64) -> String {
        match self {
            AxisUnit::Seconds => format_seconds(value),
            AxisUnit::Count | AxisUnit::Bytes => {
                let (scale, prefix) = match value.abs() {
                    v if v >= 1e9 => (1e9, "G"),
                    v if v >= 1e6 => (1e6, "M"),
                    v if v >= 1e3 => (1e3, "k"),
                    _ => (1.0, ""),
                };
                let v = value / scale;
                let number = if v >= 1.0 {
                    format!("{v:.0}")
                } else {
                    format!("{}", (v * 1e6).round() / 1e6)
                };
                if self == AxisUnit::Bytes {
                    format!("{number} {prefix}B")
                } else {
                    format!("{number}{prefix}")
                }
            }
        }
    }
}

/// One line of a panel: a name (the legend's, and the colour's key) and its points `(x, y)`, joined in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// The name in the legend; series of the same name get the same colour in every panel.
    pub name: String,
    /// The points, in the order they are joined; points with `x ≤ 0` or `y ≤ 0` are left out.
    pub points: Vec<(f64, f64)>,
}

/// One log-log chart of a [`plot_log_log_panels`] figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// The panel's title.
    pub title: String,
    /// The x axis' label.
    pub x_label: String,
    /// What the x values count.
    pub x_unit: AxisUnit,
    /// The y axis' label.
    pub y_label: String,
    /// What the y values count.
    pub y_unit: AxisUnit,
    /// The lines.
    pub series: Vec<Series>,
}

/// Draws `panels` as one SVG figure of log-log charts, `columns` per row, under `title`.
///
/// Each panel has its own axes (ranges from its data with a margin), its
/// series as coloured lines with a dot at each point, and a legend (where
/// it covers the fewest points, upper left if it ties). A
/// series name has the same colour in every panel (colours are given in
/// order of first appearance over all panels). Points that a log axis
/// cannot show (`≤ 0`, NaN, infinite) are left out. The parent folders of
/// `path` are created.
///
/// ```
/// use lighting::chart::{plot_log_log_panels, AxisUnit, Panel, Series};
/// let path = std::env::temp_dir().join("lighting_doc_panels/panels.svg");
/// let panel = Panel {
///     title: "cost".into(),
///     x_label: "triangles".into(),
///     x_unit: AxisUnit::Count,
///     y_label: "time".into(),
///     y_unit: AxisUnit::Seconds,
///     series: vec![Series { name: "grid".into(), points: vec![(1e3, 1e-6), (1e6, 3e-6)] }],
/// };
/// plot_log_log_panels(&path, "demo", &[panel.clone(), panel], 2).unwrap();
/// assert!(std::fs::read_to_string(&path).unwrap().contains("grid"));
/// ```
pub fn plot_log_log_panels(
    path: &Path,
    title: &str,
    panels: &[Panel],
    columns: usize,
) -> Result<(), Box<dyn std::error::Error>> {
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
        let mut names: Vec<&str> = Vec::new();
        for panel in panels {
            for s in &panel.series {
                if !names.contains(&s.name.as_str()) {
                    names.push(&s.name);
                }
            }
        }
        let areas = root.split_evenly((rows, columns));
        for (panel, area) in panels.iter().zip(areas) {
            let drawable =
                |&(x, y): &(f64, f64)| x > 0.0 && y > 0.0 && x.is_finite() && y.is_finite();
            let points = panel
                .series
                .iter()
                .flat_map(|s| s.points.iter().filter(|p| drawable(p)));
            let (mut x_lo, mut x_hi, mut y_lo, mut y_hi) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
            for &(x, y) in points {
                (x_lo, x_hi, y_lo, y_hi) = (x_lo.min(x), x_hi.max(x), y_lo.min(y), y_hi.max(y));
            }
            if x_lo > x_hi {
                (x_lo, x_hi, y_lo, y_hi) = (1.0, 10.0, 1.0, 10.0);
            }
            let (x_range, y_range) = (log_range(x_lo, x_hi), log_range(y_lo, y_hi));
            let all_points: Vec<(f64, f64)> = panel
                .series
                .iter()
                .flat_map(|s| s.points.iter().copied().filter(|p| drawable(p)))
                .collect();
            // The plotting area is about 530 × 350 of the 620 × 440 pixels of a panel.
            let size = legend_size(
                panel.series.iter().map(|s| s.name.as_str()),
                530.0,
                350.0,
                12.0,
            );
            let legend = legend_position(
                &all_points,
                &x_range,
                &y_range,
                size,
                SeriesLabelPosition::UpperLeft,
            );
            let mut chart = ChartBuilder::on(&area)
                .caption(&panel.title, ("sans-serif", 18))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(64)
                .build_cartesian_2d(x_range.clone().log_scale(), y_range.clone().log_scale())?;
            let (x_unit, y_unit) = (panel.x_unit, panel.y_unit);
            chart
                .configure_mesh()
                .x_desc(panel.x_label.as_str())
                .y_desc(panel.y_label.as_str())
                .x_label_formatter(&|x| label_if_round(*x, |v| x_unit.format(v)))
                .y_label_formatter(&|y| label_if_round(*y, |v| y_unit.format(v)))
                .draw()?;
            for s in &panel.series {
                let index = names.iter().position(|n| *n == s.name).unwrap_or(0);
                let color = SERIES_COLORS[index % SERIES_COLORS.len()].to_rgba();
                let points: Vec<(f64, f64)> = s.points.iter().copied().filter(drawable).collect();
                chart
                    .draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))?
                    .label(s.name.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                    });
                chart.draw_series(
                    points
                        .into_iter()
                        .map(|p| Circle::new(p, 3, color.filled())),
                )?;
            }
            chart
                .configure_series_labels()
                .position(legend)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .label_font(("sans-serif", 12))
                .draw()?;
        }
        root.present()?;
    }
    crate::output::write_text(path, &svg)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> std::path::PathBuf {
        std::env::temp_dir()
            .join(format!("lighting_chart_tests_{}", std::process::id()))
            .join(name)
    }

    fn rows() -> Vec<Measurement> {
        vec![
            Measurement::new("f32::sqrt", "", 5.960464477539063e-8, 4.2e-10),
            Measurement::new("fast_inv_sqrt", "0", 0.0343757, 3.0e-10),
            Measurement::new("fast_inv_sqrt", "1", 0.0017523, 5.5e-10),
            Measurement::new("quoted \"name\", with comma", "a\nb", 0.0, 1.5),
        ]
    }

    #[test]
    fn csv_text_has_the_exact_header_and_quotes_only_when_needed() {
        let path = scratch("sub/dir/rows.csv");
        write_csv(&path, &rows()).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(
            text,
            "method,param,error,seconds\n\
             f32::sqrt,,5.960464477539063e-8,4.2e-10\n\
             fast_inv_sqrt,0,0.0343757,3e-10\n\
             fast_inv_sqrt,1,0.0017523,5.5e-10\n\
             \"quoted \"\"name\"\", with comma\",\"a\nb\",0,1.5\n"
        );
    }

    #[test]
    fn csv_round_trips_every_field_exactly() {
        let path = scratch("round_trip.csv");
        write_csv(&path, &rows()).unwrap();
        assert_eq!(read_csv(&path).unwrap(), rows());
    }

    #[test]
    fn reading_a_csv_with_a_wrong_header_fails() {
        let path = scratch("wrong.csv");
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, "a,b,c,d\n").unwrap();
        assert_eq!(
            read_csv(&path).unwrap_err().kind(),
            io::ErrorKind::InvalidData
        );
    }

    #[test]
    fn the_svg_chart_is_written_and_names_every_method() {
        let path = scratch("charts/chart.svg");
        plot_error_vs_seconds(&path, "test chart", "time per call", "error", &rows()).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..80.min(svg.len())]);
        for method in ["f32::sqrt", "fast_inv_sqrt", "test chart"] {
            assert!(svg.contains(method), "{method} missing from the SVG");
        }
        // XML-escaped, but present.
        assert!(svg.contains("quoted"));
    }

    #[test]
    fn a_chart_of_no_rows_is_still_a_valid_svg() {
        let path = scratch("empty.svg");
        plot_error_vs_seconds(&path, "empty", "x", "y", &[]).unwrap();
        assert!(std::fs::read_to_string(&path).unwrap().contains("</svg>"));
    }

    #[test]
    fn the_legend_goes_where_it_covers_the_fewest_points() {
        let (x, y, size) = (1.0..1e4, 1.0..1e4, (0.3, 0.3));
        let upper = SeriesLabelPosition::UpperRight;
        let upper_right = [(5e3, 5e3), (6e3, 7e3)];
        let place = legend_position(&upper_right, &x, &y, size, upper.clone());
        assert_eq!(place, SeriesLabelPosition::UpperLeft);
        // Every corner taken: the middle of a side.
        let corners = [(2.0, 2.0), (2.0, 5e3), (5e3, 2.0), (5e3, 5e3)];
        let place = legend_position(&corners, &x, &y, size, upper.clone());
        assert_eq!(place, SeriesLabelPosition::UpperMiddle);
        // A tie keeps the preferred place.
        let centre = [(100.0, 100.0)];
        let place = legend_position(&centre, &x, &y, size, SeriesLabelPosition::LowerLeft);
        assert_eq!(place, SeriesLabelPosition::LowerLeft);
        assert!(legend_size(["a", "bbbb"].into_iter(), 800.0, 480.0, 14.0).1 > 0.05);
    }

    #[test]
    fn times_are_labelled_with_si_prefixes() {
        assert_eq!(format_seconds(1e-9), "1 ns");
        assert_eq!(format_seconds(2.5e-6), "2.5 µs");
        assert_eq!(format_seconds(3.0), "3 s");
    }

    #[test]
    fn numeric_params_are_joined_in_numeric_order() {
        let a = Measurement::new("m", "10", 1.0, 1.0);
        let b = Measurement::new("m", "9", 1.0, 1.0);
        let mut series = vec![&a, &b];
        param_order(&mut series);
        assert_eq!(series[0].param, "9");
    }

    #[test]
    fn axis_units_label_counts_times_and_bytes() {
        assert_eq!(AxisUnit::Count.format(1000.0), "1k");
        assert_eq!(AxisUnit::Count.format(2e6), "2M");
        assert_eq!(AxisUnit::Count.format(5.0), "5");
        assert_eq!(AxisUnit::Bytes.format(1e6), "1 MB");
        assert_eq!(AxisUnit::Seconds.format(2e-6), "2 µs");
    }

    #[test]
    fn a_panel_figure_names_every_series_and_skips_points_a_log_axis_cannot_show() {
        let path = scratch("panels/panels.svg");
        let panel = |name: &str| Panel {
            title: format!("panel {name}"),
            x_label: "n".into(),
            x_unit: AxisUnit::Count,
            y_label: "t".into(),
            y_unit: AxisUnit::Seconds,
            series: vec![Series {
                name: name.into(),
                points: vec![(1.0, 1e-3), (10.0, 0.0), (100.0, 2e-3)],
            }],
        };
        plot_log_log_panels(&path, "figure", &[panel("a"), panel("b"), panel("c")], 2).unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        for text in ["figure", "panel a", "panel c", "</svg>"] {
            assert!(svg.contains(text), "{text} missing");
        }
    }
}
