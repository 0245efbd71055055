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

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::chart_brdf::FIGURE)
}
