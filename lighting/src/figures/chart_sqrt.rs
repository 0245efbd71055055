//! Chart: how wrong and how fast are the square roots of 5.1 (the fast
//! square root the chapter attributes to Lalonde, module `fast_sqrt`).
//!
//! For each method it measures the maximum relative error over every `f32`
//! in `[1, 4)` (which is the error over all positive normal floats) against
//! an `f64` reference, and the time per call over an array of 16 384 inputs
//! (median of 21 runs, `std::hint::black_box` around the data). Methods:
//! `f32::sqrt`, `1/f32::sqrt`, the bit trick `fast_inv_sqrt` and
//! `fast_sqrt` with 0, 1 and 2 Newton steps (the point labels), and
//! Lalonde and Dawson's table lookup (`sqrt_table`) indexed by `p` = 4, 7,
//! 10, 13 and 16 mantissa bits (the point labels; tables of `2^(p+1)`
//! entries, 128 B to 512 KiB), as published (`graphics_gems`) and with the
//! minimax entries (`new`).
//!
//! What to look for: each Newton step buys about three more correct digits
//! (3.4e-2, 1.8e-3, 4.7e-6) for a fraction of a nanosecond. The exact
//! hardware square root sits at the bottom of the chart at about the cost of
//! two Newton steps: on a modern CPU the trick only pays when a few percent
//! of error is acceptable. The tables gain one bit per doubling where a
//! Newton step doubles the digits, and their time grows once the table
//! leaves the cache; the lookup, the method the chapter cites, was the
//! slowest of all on the authors' machine (several times `f32::sqrt`),
//! most likely because a loop of lookups does not vectorise. Times depend
//! on the machine (and on a shared machine, on its load) and on the
//! compiler's vectorisation of each loop; the errors do not.
//!
//! `cargo run --release -p lighting --example chart_sqrt` writes
//! `out/lighting/chart_sqrt.svg` and `out/lighting/chart_sqrt.csv`
//! (columns `method,param,error,seconds`; seconds per call).

use crate::chart::{Measurement, describe_pareto_front, plot_error_vs_seconds, write_csv};
use crate::fast_sqrt::{
    FAST_INV_SQRT_MAX_REL_ERROR, FAST_SQRT_MAX_REL_ERROR, fast_inv_sqrt, fast_sqrt,
    max_relative_error,
};
use crate::figure::{Figure, FigureOutput};
use crate::sqrt_table::SqrtTable;
use std::error::Error;
use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "lighting",
    name: "chart_sqrt",
    label: "Chart 5.1.1",
    caption: "Maximum relative error against time per call of f32::sqrt, \
    1/f32::sqrt, the fast (inverse) square root with 0, 1 and 2 Newton steps, and Lalonde \
    and Dawson's table lookup indexed by 4 to 16 mantissa bits, as published and with \
    minimax entries (point labels: steps or bits), log-log. Each Newton step gains about \
    three digits, each table bit one bit.",
    render,
};

/// Number of inputs each timing loop runs over (64 KiB, in the L1/L2 cache).
const INPUTS: usize = 16_384;
/// Passes over the inputs per timed run.
const PASSES: usize = 8;
/// Timed runs per method; the median is reported.
const RUNS: usize = 21;

/// Median time per call of `f`, in seconds, over `inputs`.
fn seconds_per_call(inputs: &[f32], f: impl Fn(f32) -> f32) -> f64 {
    let mut out = vec![0.0f32; inputs.len()];
    let mut runs: Vec<f64> = (0..RUNS)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..PASSES {
                for (o, &x) in out.iter_mut().zip(black_box(inputs)) {
                    *o = f(x);
                }
                black_box(&mut out);
            }
            start.elapsed().as_secs_f64() / (PASSES * inputs.len()) as f64
        })
        .collect();
    runs.sort_by(f64::total_cmp);
    runs[RUNS / 2]
}

/// Writes the files into `out_dir` and returns their paths (SVG first).
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    // Inputs spread log-uniformly over [2^-10, 2^10].
    let inputs: Vec<f32> = (0..INPUTS)
        .map(|i| (20.0 * i as f32 / INPUTS as f32 - 10.0).exp2())
        .collect();
    let inv_exact = |x: f64| 1.0 / x.sqrt();

    let mut rows = vec![
        Measurement::new(
            "f32::sqrt",
            "",
            max_relative_error(f32::sqrt, f64::sqrt),
            seconds_per_call(&inputs, f32::sqrt),
        ),
        Measurement::new(
            "1/f32::sqrt",
            "",
            max_relative_error(|x| 1.0 / x.sqrt(), inv_exact),
            seconds_per_call(&inputs, |x| 1.0 / x.sqrt()),
        ),
    ];
    for steps in 0..3u32 {
        let error = max_relative_error(|x| fast_inv_sqrt(x, steps), inv_exact);
        if error > f64::from(FAST_INV_SQRT_MAX_REL_ERROR[steps as usize]) {
            return Err(
                format!("fast_inv_sqrt({steps} steps): {error:e} exceeds its bound").into(),
            );
        }
        // A literal step count lets the compiler unroll (and vectorise) the loop.
        let seconds = match steps {
            0 => seconds_per_call(&inputs, |x| fast_inv_sqrt(x, 0)),
            1 => seconds_per_call(&inputs, |x| fast_inv_sqrt(x, 1)),
            _ => seconds_per_call(&inputs, |x| fast_inv_sqrt(x, 2)),
        };
        rows.push(Measurement::new(
            "fast_inv_sqrt",
            steps.to_string(),
            error,
            seconds,
        ));
    }
    for steps in 0..3u32 {
        let error = max_relative_error(|x| fast_sqrt(x, steps), f64::sqrt);
        if error > f64::from(FAST_SQRT_MAX_REL_ERROR[steps as usize]) {
            return Err(format!("fast_sqrt({steps} steps): {error:e} exceeds its bound").into());
        }
        let seconds = match steps {
            0 => seconds_per_call(&inputs, |x| fast_sqrt(x, 0)),
            1 => seconds_per_call(&inputs, |x| fast_sqrt(x, 1)),
            _ => seconds_per_call(&inputs, |x| fast_sqrt(x, 2)),
        };
        rows.push(Measurement::new(
            "fast_sqrt",
            steps.to_string(),
            error,
            seconds,
        ));
    }

    for bits in [4u32, 7, 10, 13, 16] {
        let tables = [
            (
                "sqrt_table",
                SqrtTable::new(bits),
                SqrtTable::error_bound(bits),
            ),
            (
                "sqrt_table (Graphics Gems)",
                SqrtTable::graphics_gems(bits),
                SqrtTable::graphics_gems_error_bound(bits),
            ),
        ];
        for (name, table, bound) in tables {
            let error = max_relative_error(|x| table.sqrt(x), f64::sqrt);
            if error > bound {
                return Err(format!("{name} ({bits} bits): {error:e} exceeds {bound:e}").into());
            }
            let seconds = seconds_per_call(&inputs, |x| table.sqrt(x));
            rows.push(Measurement::new(name, bits.to_string(), error, seconds));
        }
    }

    let svg = out_dir.join("chart_sqrt.svg");
    let csv = out_dir.join("chart_sqrt.csv");
    plot_error_vs_seconds(
        &svg,
        "Square roots: error against time (labels: Newton steps or table bits)",
        "time per call",
        "maximum relative error",
        &rows,
    )?;
    write_csv(&csv, &rows)?;
    Ok(FigureOutput {
        files: vec![svg, csv],
        measured: format!(
            "Not beaten on both counts (maximum relative error), fastest first: {}.",
            describe_pareto_front(&rows)
        ),
    })
}
