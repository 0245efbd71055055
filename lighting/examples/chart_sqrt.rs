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

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::chart_sqrt::FIGURE)
}
