//! Jacobi and Gauss-Seidel: solving (I − P F) B = E (Eq. 5.23) by sweeps, one sweep at a time.
//!
//! Both start from B = E (the light before any bounce) and sweep over the
//! patches, each time replacing B_i by the right-hand side of (5.22):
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
//! **Solvers are values.** [`Jacobi`] and [`GaussSeidel`] (and
//! [`ProgressiveRefinement`](crate::progressive::ProgressiveRefinement))
//! implement [`IterativeSolver`]: [`step`](IterativeSolver::step) does one
//! sweep (one shot) and nothing else, [`radiosity`](IterativeSolver::radiosity)
//! is the current B, and [`residual`](IterativeSolver::residual) computes
//! ‖E − (I − P F) B‖_∞ only when asked (it costs n², as much as a sweep).
//! So a program can stop, time, display or measure after any step without
//! paying for what it does not use. They work on one channel or on RGB
//! alike (see [`Channel`]).
//!
//! [`jacobi`] and [`gauss_seidel`] are the whole solve: a loop over `step`
//! that records the residual after every sweep, stops when it reaches the
//! tolerance, and refuses to start on a system that cannot converge
//! ([`RadiositySystem::check`]): a reflectance at or above 1, or a row
//! whose gain ρ_i Σ_j F_ij reaches 1 (form factors estimated too high).

use crate::system::{Channel, RadiositySystem};
use std::fmt;

/// Why a solver could not produce a solution.
#[derive(Clone, Debug, PartialEq)]
pub enum SolveError {
    /// A reflectance outside `[0, 1)`: a surface reflecting all the light it
    /// receives (or more) makes the bounces sum to infinity.
    Reflectance {
        /// The patch.
        patch: usize,
        /// Its reflectance ρ (the offending channel's).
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
        /// Its reflectance ρ_i (the largest channel's).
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

/// A solver of (I − P F) B = E (Eq. 5.23) that goes one step at a time.
///
/// The contract: [`step`](IterativeSolver::step) does one sweep (or one
/// shot) and computes nothing else; [`radiosity`](IterativeSolver::radiosity)
/// is the current B; [`residual`](IterativeSolver::residual) is computed
/// when called, from the current B.
pub trait IterativeSolver<C: Channel> {
    /// The system being solved.
    fn system(&self) -> &RadiositySystem<C>;
    /// One step: a sweep over all the patches, or one shot.
    fn step(&mut self);
    /// The steps done so far.
    fn steps(&self) -> usize;
    /// How many steps do about the work of one sweep (n² multiply-adds): 1, or n for shots.
    fn steps_per_sweep(&self) -> usize;
    /// The current radiosities B_i.
    fn radiosity(&self) -> &[C];
    /// The residual ‖E − (I − P F) B‖_∞ of the current B, computed now (n² operations).
    fn residual(&self) -> f64 {
        self.system().residual(self.radiosity())
    }
}

/// Jacobi sweeps, `B_i ← E_i + ρ_i Σ_j F_ij B_j` with every B_j from the previous sweep: one
/// more bounce of light per sweep.
///
/// It starts from B = E and does not [check](RadiositySystem::check) the
/// system ([`jacobi`] does).
///
/// ```
/// use radiosity::{form_factor::FormFactors, system::RadiositySystem};
/// use radiosity::solve::{IterativeSolver, Jacobi};
/// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
/// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// let mut jacobi = Jacobi::new(&s);
/// jacobi.step(); // the first bounce: patch 1 receives half the lamp's light
/// assert_eq!(jacobi.radiosity(), &[1.0, 0.5]);
/// assert_eq!(jacobi.residual(), 0.25); // B_0 misses the second bounce, 0.5 · 0.5
/// ```
#[derive(Clone, Debug)]
pub struct Jacobi<'a, C: Channel> {
    system: &'a RadiositySystem<C>,
    b: Vec<C>,
    /// The next sweep's values, kept to avoid allocating in every sweep.
    next: Vec<C>,
    sweeps: usize,
}

impl<'a, C: Channel> Jacobi<'a, C> {
    /// The start: B = E.
    pub fn new(system: &'a RadiositySystem<C>) -> Jacobi<'a, C> {
        Jacobi {
            system,
            b: system.emission().to_vec(),
            next: vec![C::ZERO; system.len()],
            sweeps: 0,
        }
    }

    /// The radiosities, giving up the solver.
    pub fn into_radiosity(self) -> Vec<C> {
        self.b
    }
}

impl<C: Channel> IterativeSolver<C> for Jacobi<'_, C> {
    fn system(&self) -> &RadiositySystem<C> {
        self.system
    }

    fn step(&mut self) {
        let (system, b) = (self.system, &self.b);
        let (rho, e) = (system.reflectance(), system.emission());
        // ANCHOR: jacobi_sweep
        for (i, next) in self.next.iter_mut().enumerate() {
            *next = e[i] + rho[i] * system.gather(i, b);
        }
        // ANCHOR_END: jacobi_sweep
        std::mem::swap(&mut self.b, &mut self.next);
        self.sweeps += 1;
    }

    fn steps(&self) -> usize {
        self.sweeps
    }

    fn steps_per_sweep(&self) -> usize {
        1
    }

    fn radiosity(&self) -> &[C] {
        &self.b
    }
}

/// Gauss-Seidel sweeps: for i = 0 … n−1, equation i solved for B_i with the newest value of every
/// other B_j, `B_i ← (E_i + ρ_i Σ_{j≠i} F_ij B_j) / (1 − ρ_i F_ii)`.
///
/// It starts from B = E and does not [check](RadiositySystem::check) the
/// system ([`gauss_seidel`] does).
///
/// ```
/// use radiosity::{form_factor::FormFactors, system::RadiositySystem};
/// use radiosity::solve::{GaussSeidel, IterativeSolver};
/// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
/// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// let mut gauss_seidel = GaussSeidel::new(&s);
/// gauss_seidel.step(); // B_0 = 1 + 0.5 · 0 = 1, then B_1 = 0.5 · B_0 (new) = 0.5
/// gauss_seidel.step(); // B_0 = 1 + 0.5 · 0.5, B_1 = 0.5 · 1.25
/// assert_eq!(gauss_seidel.radiosity(), &[1.25, 0.625]);
/// ```
#[derive(Clone, Debug)]
pub struct GaussSeidel<'a, C: Channel> {
    system: &'a RadiositySystem<C>,
    b: Vec<C>,
    sweeps: usize,
}

impl<'a, C: Channel> GaussSeidel<'a, C> {
    /// The start: B = E.
    pub fn new(system: &'a RadiositySystem<C>) -> GaussSeidel<'a, C> {
        GaussSeidel {
            system,
            b: system.emission().to_vec(),
            sweeps: 0,
        }
    }

    /// The radiosities, giving up the solver.
    pub fn into_radiosity(self) -> Vec<C> {
        self.b
    }
}

impl<C: Channel> IterativeSolver<C> for GaussSeidel<'_, C> {
    fn system(&self) -> &RadiositySystem<C> {
        self.system
    }

    fn step(&mut self) {
        let system = self.system;
        let (rho, e) = (system.reflectance(), system.emission());
        let b = &mut self.b;
        // ANCHOR: gauss_seidel_sweep
        for i in 0..b.len() {
            // The whole row's gather less its diagonal term: Σ_{j≠i} F_ij B_j.
            let f_ii = system.form_factor(i, i);
            let others = system.gather(i, b) - b[i] * f_ii;
            b[i] = (e[i] + rho[i] * others) / (C::ONE - rho[i] * f_ii);
        }
        // ANCHOR_END: gauss_seidel_sweep
        self.sweeps += 1;
    }

    fn steps(&self) -> usize {
        self.sweeps
    }

    fn steps_per_sweep(&self) -> usize {
        1
    }

    fn radiosity(&self) -> &[C] {
        &self.b
    }
}

/// Steps `solver` until its residual is at or below `options.tolerance`, calling `after_step`
/// with the solver and its residual after every step.
///
/// The shared loop of [`jacobi`], [`gauss_seidel`] and
/// [`progressive_refinement`](crate::progressive::progressive_refinement):
/// the check of the system (unless turned off), the residual after every
/// step, the divergence guard, and the step limit of
/// `options.max_sweeps · steps_per_sweep`.
///
/// # Errors
/// The errors of [`RadiositySystem::check`] (unless turned off), and
/// [`SolveError::Diverging`] or [`SolveError::NotConverged`] (counted in steps).
pub(crate) fn run_to_tolerance<C: Channel, S: IterativeSolver<C>>(
    solver: &mut S,
    options: &SolveOptions,
    mut after_step: impl FnMut(&S, f64),
) -> Result<(), SolveError> {
    if options.check_rows {
        solver.system().check()?;
    }
    let start = solver.residual();
    let mut residual = start;
    let max_steps = options.max_sweeps.saturating_mul(solver.steps_per_sweep());
    while residual > options.tolerance {
        if solver.steps() >= max_steps {
            return Err(SolveError::NotConverged {
                sweeps: solver.steps(),
                residual,
            });
        }
        solver.step();
        residual = solver.residual();
        after_step(solver, residual);
        if !residual.is_finite() || residual > DIVERGENCE_FACTOR * start.max(f64::MIN_POSITIVE) {
            return Err(SolveError::Diverging {
                sweep: solver.steps(),
                residual,
            });
        }
    }
    Ok(())
}

/// The result of an iterative solve.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution<C = f64> {
    /// The radiosities B_i.
    pub radiosity: Vec<C>,
    /// The residual ‖E − (I − P F) B‖_∞ after each sweep, in order.
    pub residuals: Vec<f64>,
}

impl<C> Solution<C> {
    /// The number of sweeps done.
    pub fn sweeps(&self) -> usize {
        self.residuals.len()
    }
}

/// The loop of [`jacobi`] and [`gauss_seidel`]: `solver` stepped to the tolerance, its residual
/// recorded after every sweep.
fn sweep_to_tolerance<C: Channel>(
    mut solver: impl IterativeSolver<C>,
    options: &SolveOptions,
) -> Result<Solution<C>, SolveError> {
    let mut residuals = Vec::new();
    run_to_tolerance(&mut solver, options, |_, r| residuals.push(r))?;
    Ok(Solution {
        radiosity: solver.radiosity().to_vec(),
        residuals,
    })
}

/// Solves (I − P F) B = E (Eq. 5.23) by [`Jacobi`] sweeps from B = E until the residual reaches
/// `options.tolerance`, recording it after every sweep.
///
/// # Errors
/// The errors of [`RadiositySystem::check`] (unless turned off), and
/// [`SolveError::Diverging`] or [`SolveError::NotConverged`].
///
/// ```
/// use radiosity::{form_factor::FormFactors, system::RadiositySystem};
/// use radiosity::solve::{jacobi, SolveOptions};
/// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
/// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// let solution = jacobi(&s, &SolveOptions::default()).unwrap();
/// assert!((solution.radiosity[0] - 4.0 / 3.0).abs() < 1e-5);
/// ```
pub fn jacobi<C: Channel>(
    system: &RadiositySystem<C>,
    options: &SolveOptions,
) -> Result<Solution<C>, SolveError> {
    sweep_to_tolerance(Jacobi::new(system), options)
}

/// Solves (I − P F) B = E (Eq. 5.23) by [`GaussSeidel`] sweeps from B = E until the residual
/// reaches `options.tolerance`, recording it after every sweep.
///
/// # Errors
/// As [`jacobi`].
///
/// ```
/// use radiosity::{form_factor::FormFactors, system::RadiositySystem};
/// use radiosity::solve::{gauss_seidel, SolveOptions};
/// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
/// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// let solution = gauss_seidel(&s, &SolveOptions::default()).unwrap();
/// assert!((solution.radiosity[1] - 2.0 / 3.0).abs() < 1e-5);
/// ```
pub fn gauss_seidel<C: Channel>(
    system: &RadiositySystem<C>,
    options: &SolveOptions,
) -> Result<Solution<C>, SolveError> {
    sweep_to_tolerance(GaussSeidel::new(system), options)
}
