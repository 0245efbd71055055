//! Jacobi and Gauss-Seidel: solving (I − P F) B = E (Eq. 5.23) by sweeps.
//!
//! Both start from B = E (the light before any bounce) and sweep over the
//! patches, each time replacing B_i by the right-hand side of (5.19):
//!
//! ```text
//! Jacobi:        B_i ← E_i + ρ_i Σ_j F_ij B_j(old)              (all i from the old sweep)
//! Gauss-Seidel:  B_i ← (E_i + ρ_i Σ_{j≠i} F_ij B_j) / (1 − ρ_i F_ii)   (new values as soon as known)
//! ```
//!
//! A Jacobi sweep is one more bounce of light, so after k sweeps the error
//! has shrunk by about ρ^k: it needs about ln(tol)/ln(ρ) sweeps. Gauss-Seidel
//! uses each new value at once and needs about half as many on the empty cube.
//!
//! After every sweep the solvers record the residual ‖E − (I − P F) B‖_∞
//! (see [`RadiositySystem::residual`]). They stop when it reaches the
//! tolerance, and they refuse to start on a system that cannot converge
//! ([`RadiositySystem::check`]): a reflectance at or above 1, or a row whose
//! gain ρ_i Σ_j F_ij reaches 1 (form factors estimated too high).

use crate::system::RadiositySystem;
use std::fmt;

/// Why a solver could not produce a solution.
#[derive(Clone, Debug, PartialEq)]
pub enum SolveError {
    /// A reflectance outside `[0, 1)`: a surface reflecting all the light it
    /// receives (or more) makes the bounces sum to infinity.
    Reflectance {
        /// The patch.
        patch: usize,
        /// Its reflectance ρ.
        rho: f64,
    },
    /// A form factor that is negative or not finite.
    FormFactor {
        /// The sending patch.
        i: usize,
        /// The receiving patch.
        j: usize,
        /// The value F_ij.
        value: f64,
    },
    /// A row whose gain ρ_i Σ_j F_ij is at least 1, so the spectral radius of
    /// P F can reach 1 and the iterations diverge (estimated form factors
    /// that sum above 1, with ρ close to 1).
    RowGain {
        /// The patch.
        patch: usize,
        /// Its reflectance ρ_i.
        rho: f64,
        /// Σ_j F_ij, which closure says is at most 1.
        row_sum: f64,
    },
    /// The residual grew by [`DIVERGENCE_FACTOR`] over its starting value, or became infinite or NaN.
    Diverging {
        /// The sweep (or shot) at which it was noticed.
        sweep: usize,
        /// The residual then.
        residual: f64,
    },
    /// The residual did not reach the tolerance within the allowed sweeps (or shots).
    NotConverged {
        /// The sweeps (or shots) done.
        sweeps: usize,
        /// The residual reached.
        residual: f64,
    },
    /// Gaussian elimination met a zero pivot.
    Singular {
        /// The column without a usable pivot.
        column: usize,
    },
}

impl fmt::Display for SolveError {
    fn fmt(&self, out: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::Reflectance { patch, rho } => write!(
                out,
                "patch {patch} has reflectance {rho}, outside [0, 1): light would never decay"
            ),
            SolveError::FormFactor { i, j, value } => {
                write!(
                    out,
                    "form factor F[{i}][{j}] = {value} is negative or not finite"
                )
            }
            SolveError::RowGain {
                patch,
                rho,
                row_sum,
            } => write!(
                out,
                "patch {patch}: reflectance {rho} × form-factor row sum {row_sum} = {} ≥ 1, \
                 so the iteration cannot converge (form factors summing above 1?)",
                rho * row_sum
            ),
            SolveError::Diverging { sweep, residual } => write!(
                out,
                "the residual grew to {residual} at sweep {sweep}: the iteration diverges"
            ),
            SolveError::NotConverged { sweeps, residual } => write!(
                out,
                "the residual was still {residual} after {sweeps} sweeps"
            ),
            SolveError::Singular { column } => {
                write!(
                    out,
                    "the matrix I − PF is singular (no pivot in column {column})"
                )
            }
        }
    }
}

impl std::error::Error for SolveError {}

/// The factor by which the residual may grow over its starting value before
/// an iteration is declared divergent.
///
/// A checked system never gets near it (its Jacobi residual cannot grow at
/// all); it is the guard for systems run with
/// [`SolveOptions::check_rows`] turned off.
pub const DIVERGENCE_FACTOR: f64 = 1e6;

/// When to stop iterating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveOptions {
    /// Stop when the residual ‖E − (I − P F) B‖_∞ is at or below this.
    pub tolerance: f64,
    /// Give up with [`SolveError::NotConverged`] after this many sweeps
    /// (progressive refinement: this many times n shots).
    pub max_sweeps: usize,
    /// Refuse to start on a system that fails [`RadiositySystem::check`].
    /// Only turn this off to watch the growing-residual guard catch a
    /// divergence instead.
    pub check_rows: bool,
}

impl Default for SolveOptions {
    /// Tolerance 10⁻⁶, at most 10 000 sweeps, the system checked.
    fn default() -> SolveOptions {
        SolveOptions {
            tolerance: 1e-6,
            max_sweeps: 10_000,
            check_rows: true,
        }
    }
}

/// The result of an iterative solve.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// The radiosities B_i.
    pub radiosity: Vec<f64>,
    /// The residual ‖E − (I − P F) B‖_∞ after each sweep, in order.
    pub residuals: Vec<f64>,
}

impl Solution {
    /// The number of sweeps done.
    pub fn sweeps(&self) -> usize {
        self.residuals.len()
    }
}

/// Which sweep to run.
#[derive(Clone, Copy, PartialEq)]
enum Sweep {
    Jacobi,
    GaussSeidel,
}

/// Solves (I − P F) B = E (Eq. 5.23) by Jacobi sweeps, starting from B = E.
///
/// Each sweep is `B_i ← E_i + ρ_i Σ_j F_ij B_j` with every B_j from the
/// previous sweep: one more bounce of light per sweep.
///
/// # Errors
/// The errors of [`RadiositySystem::check`] (unless turned off), and
/// [`SolveError::Diverging`] or [`SolveError::NotConverged`].
///
/// ```
/// use radiosity::{solve::{jacobi, SolveOptions}, system::RadiositySystem};
/// let s = RadiositySystem::new(vec![0.0, 1.0, 1.0, 0.0], vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// let solution = jacobi(&s, &SolveOptions::default()).unwrap();
/// assert!((solution.radiosity[0] - 4.0 / 3.0).abs() < 1e-5);
/// ```
pub fn jacobi(system: &RadiositySystem, options: &SolveOptions) -> Result<Solution, SolveError> {
    iterate(system, options, Sweep::Jacobi)
}

/// Solves (I − P F) B = E (Eq. 5.23) by Gauss-Seidel sweeps, starting from B = E.
///
/// Each sweep runs i = 0 … n−1 and solves equation i for B_i using the
/// newest value of every other B_j:
/// `B_i ← (E_i + ρ_i Σ_{j≠i} F_ij B_j) / (1 − ρ_i F_ii)`.
///
/// # Errors
/// As [`jacobi`].
///
/// ```
/// use radiosity::{solve::{gauss_seidel, SolveOptions}, system::RadiositySystem};
/// let s = RadiositySystem::new(vec![0.0, 1.0, 1.0, 0.0], vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// let solution = gauss_seidel(&s, &SolveOptions::default()).unwrap();
/// assert!((solution.radiosity[1] - 2.0 / 3.0).abs() < 1e-5);
/// ```
pub fn gauss_seidel(
    system: &RadiositySystem,
    options: &SolveOptions,
) -> Result<Solution, SolveError> {
    iterate(system, options, Sweep::GaussSeidel)
}

/// The shared loop of Jacobi and Gauss-Seidel.
fn iterate(
    system: &RadiositySystem,
    options: &SolveOptions,
    sweep: Sweep,
) -> Result<Solution, SolveError> {
    if options.check_rows {
        system.check()?;
    }
    let n = system.len();
    let (f, rho, e) = (
        system.form_factors(),
        system.reflectance(),
        system.emission(),
    );
    let mut b = e.to_vec();
    let start = system.residual(&b);
    let mut residuals = Vec::new();
    let mut residual = start;
    while residual > options.tolerance {
        if residuals.len() >= options.max_sweeps {
            return Err(SolveError::NotConverged {
                sweeps: residuals.len(),
                residual,
            });
        }
        match sweep {
            Sweep::Jacobi => {
                // ANCHOR: jacobi_sweep
                let old = b.clone();
                for i in 0..n {
                    let row = &f[i * n..(i + 1) * n];
                    let gathered: f64 = row.iter().zip(&old).map(|(f, b)| f * b).sum();
                    b[i] = e[i] + rho[i] * gathered;
                }
                // ANCHOR_END: jacobi_sweep
            }
            Sweep::GaussSeidel => {
                // ANCHOR: gauss_seidel_sweep
                for i in 0..n {
                    let row = &f[i * n..(i + 1) * n];
                    let others: f64 = (0..n).filter(|&j| j != i).map(|j| row[j] * b[j]).sum();
                    b[i] = (e[i] + rho[i] * others) / (1.0 - rho[i] * row[i]);
                }
                // ANCHOR_END: gauss_seidel_sweep
            }
        }
        residual = system.residual(&b);
        residuals.push(residual);
        if !residual.is_finite() || residual > DIVERGENCE_FACTOR * start.max(f64::MIN_POSITIVE) {
            return Err(SolveError::Diverging {
                sweep: residuals.len(),
                residual,
            });
        }
    }
    Ok(Solution {
        radiosity: b,
        residuals,
    })
}
