//! Progressive refinement: shooting the light of one patch at a time (Cohen et al. 1988).
//!
//! Instead of sweeping over all the patches to *gather*, progressive
//! refinement keeps, beside each radiosity B_i, the part ΔB_i that the patch
//! has received but not yet passed on (its *unshot* radiosity). Each step
//! picks the patch with the most unshot power A_i·ΔB_i (summed over the
//! channels) and *shoots* it to every patch j:
//!
//! ```text
//! s = ΔB_i,   ΔB_i ← 0,   for all j:  B_j ← B_j + ρ_j F_ji s,   ΔB_j ← ΔB_j + ρ_j F_ji s
//! ```
//!
//! It starts from B = ΔB = E, so the first shots spread the light of the
//! lamps and the picture is useful after a handful of them. (With a
//! hemicube on the shooter one knows row i, and writes F_ji = A_i F_ij / A_j
//! by reciprocity; here the whole matrix is known and column i is used
//! directly, so the iteration converges to the matrix solution even for
//! estimated form factors that are not exactly reciprocal.)
//!
//! **The ambient term.** Early on, the light not yet shot is missing from
//! the picture. For display only, Cohen et al. add its average, bounced
//! through an average room:
//!
//! ```text
//! ambient = R · Σ_i A_i ΔB_i / Σ_i A_i,   R = 1 / (1 − ρ_avg),   ρ_avg = Σ_i A_i ρ_i / Σ_i A_i
//! B_i(display) = B_i + ρ_i · ambient
//! ```
//!
//! It tends to zero as the unshot light does.
//!
//! [`ProgressiveRefinement`] is the solver as a value, one shot per
//! [`step`](IterativeSolver::step), its residuals (of B, and of the
//! displayed B) computed only when asked; [`progressive_refinement`] shoots
//! until the residual reaches the tolerance, recording every shot.

use crate::solve::{IterativeSolver, SolveError, SolveOptions, run_to_tolerance};
use crate::system::{Channel, RadiositySystem};

/// What one shot did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shot {
    /// The patch that shot (the one with the most unshot power A_i ΔB_i).
    pub patch: usize,
    /// The residual ‖E − (I − P F) B‖_∞ after the shot.
    pub residual: f64,
    /// The same residual for the displayed radiosities B_i + ρ_i · ambient.
    pub residual_with_ambient: f64,
}

/// The result of progressive refinement.
#[derive(Clone, Debug, PartialEq)]
pub struct Progressive<C = f64> {
    /// The radiosities B_i (light shot so far).
    pub radiosity: Vec<C>,
    /// The unshot radiosities ΔB_i.
    pub unshot: Vec<C>,
    /// The ambient term at the end.
    pub ambient: C,
    /// Every shot in order.
    pub shots: Vec<Shot>,
}

impl<C: Channel> Progressive<C> {
    /// The radiosities for display, B_i + ρ_i · ambient.
    pub fn display(&self, system: &RadiositySystem<C>) -> Vec<C> {
        with_ambient(&self.radiosity, system.reflectance(), self.ambient)
    }
}

/// R = 1 / (1 − ρ_avg) with ρ_avg = Σ A_i ρ_i / Σ A_i: the geometric series of bounces
/// 1 + ρ + ρ² + … through an average room.
fn reflection_factor<C: Channel>(system: &RadiositySystem<C>) -> C {
    let a = system.area();
    let total: f64 = a.iter().sum();
    let rho_avg = a
        .iter()
        .zip(system.reflectance())
        .map(|(&a, &r)| r * a)
        .sum::<C>()
        * (1.0 / total);
    C::ONE / (C::ONE - rho_avg)
}

/// The ambient term R · Σ A_i ΔB_i / Σ A_i with R = 1 / (1 − ρ_avg) (Cohen et al. 1988).
///
/// Legend: ΔB the unshot radiosities, A the areas, ρ_avg the area-weighted
/// mean reflectance (per channel); R sums the geometric series of bounces
/// 1 + ρ + ρ² + ….
///
/// ```
/// use radiosity::{form_factor::FormFactors, progressive::ambient, system::RadiositySystem};
/// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
/// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// // Half the area holds 1 unshot: mean 1/2, times R = 2.
/// assert_eq!(ambient(&s, &[1.0, 0.0]), 1.0);
/// ```
pub fn ambient<C: Channel>(system: &RadiositySystem<C>, unshot: &[C]) -> C {
    unshot_mean(system.area(), unshot) * reflection_factor(system)
}

/// Σ A_i ΔB_i / Σ A_i.
fn unshot_mean<C: Channel>(area: &[f64], unshot: &[C]) -> C {
    let total: f64 = area.iter().sum();
    area.iter().zip(unshot).map(|(&a, &d)| d * a).sum::<C>() * (1.0 / total)
}

/// B_i + ρ_i · ambient.
fn with_ambient<C: Channel>(b: &[C], rho: &[C], ambient: C) -> Vec<C> {
    b.iter().zip(rho).map(|(&b, &r)| b + r * ambient).collect()
}

/// Progressive refinement one shot per [`step`](IterativeSolver::step), for watching the picture
/// build up; [`progressive_refinement`] runs it to convergence.
///
/// It starts from B = ΔB = E and does not [check](RadiositySystem::check)
/// the system.
///
/// **Columns of F, copied as they are needed.** A shot of patch i reads
/// column i of F (F_ji for every j), which in the row-major matrix is one
/// value every n: on the Cornell box of `chart_solvers` (3 333 patches,
/// 89 MB of form factors) each lands on its own cache line and memory page,
/// and reading a column in place takes about twice as long as a whole shot
/// from a contiguous copy (`benches/solvers.rs`, 2 cores under load: 0.07 ms
/// against 0.03 ms). So the first shot of
/// a patch copies its column out once, and later shots of it (the lamps
/// shoot again and again) read the copy. Eight neighbouring entries of a row
/// share one or two cache lines, so the copy takes the columns of
/// [`COLUMNS_PER_COPY`] neighbouring patches in the same pass, at about a
/// third of the price per column (the bench: 0.17 to 0.23 ms for a first
/// shot that copies eight columns, against 0.07 ms to read one in place). Copying all
/// of F transposed up front would cost several sweeps before the first
/// shot (0.25 s there under load, of which about 0.06 s is the copying and
/// the rest faulting in 89 MB of fresh memory), which is what progressive
/// refinement is meant to avoid; copied as needed, the price is paid for
/// the patches that shoot, and counted in the shots' time.
///
/// ```
/// use radiosity::{form_factor::FormFactors, system::RadiositySystem};
/// use radiosity::progressive::ProgressiveRefinement;
/// use radiosity::solve::IterativeSolver;
/// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
/// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// let mut shooter = ProgressiveRefinement::new(&s);
/// assert_eq!(shooter.shoot(), 0); // the lamp shoots first
/// assert_eq!(shooter.radiosity(), &[1.0, 0.5]); // patch 1 has received half the lamp's light
/// assert_eq!(shooter.unshot(), &[0.0, 0.5]);
/// ```
#[derive(Clone, Debug)]
pub struct ProgressiveRefinement<'a, C: Channel> {
    system: &'a RadiositySystem<C>,
    /// Columns of F copied so far, [`COLUMNS_PER_COPY`] at a time: entry b holds the columns
    /// of patches `b·K … b·K + K − 1` (K = `COLUMNS_PER_COPY`), column `b·K + c` at
    /// `c·n … (c + 1)·n`; empty until one of them shoots.
    columns: Vec<Vec<f64>>,
    radiosity: Vec<C>,
    unshot: Vec<C>,
    /// R = 1 / (1 − ρ_avg), for the ambient term.
    reflection_factor: C,
    shots: usize,
    last_shooter: Option<usize>,
}

impl<'a, C: Channel> ProgressiveRefinement<'a, C> {
    /// The start: B = ΔB = E, no column of F copied yet.
    pub fn new(system: &'a RadiositySystem<C>) -> ProgressiveRefinement<'a, C> {
        ProgressiveRefinement {
            system,
            columns: vec![Vec::new(); system.len().div_ceil(COLUMNS_PER_COPY)],
            radiosity: system.emission().to_vec(),
            unshot: system.emission().to_vec(),
            reflection_factor: reflection_factor(system),
            shots: 0,
            last_shooter: None,
        }
    }

    /// Shoots the patch with the most unshot power A_i ΔB_i (summed over the channels) and
    /// returns it.
    pub fn shoot(&mut self) -> usize {
        let system = self.system;
        let (rho, a) = (system.reflectance(), system.area());
        let unshot = &mut self.unshot;
        // ANCHOR: shot
        let (mut i, mut most) = (0, f64::NEG_INFINITY);
        for (p, (&a_p, d)) in a.iter().zip(unshot.iter()).enumerate() {
            let power = a_p * d.total();
            if power >= most {
                (i, most) = (p, power); // ties go to the later patch
            }
        }
        let s = unshot[i];
        unshot[i] = C::ZERO;
        let column = column_of(&mut self.columns, system, i); // F_ji for every j
        for (j, (b, d)) in self.radiosity.iter_mut().zip(unshot.iter_mut()).enumerate() {
            let received = rho[j] * column[j] * s;
            *b += received;
            *d += received;
        }
        // ANCHOR_END: shot
        self.shots += 1;
        self.last_shooter = Some(i);
        i
    }

    /// The patch that shot last, if any did.
    pub fn last_shooter(&self) -> Option<usize> {
        self.last_shooter
    }

    /// The unshot radiosities ΔB_i.
    pub fn unshot(&self) -> &[C] {
        &self.unshot
    }

    /// The ambient term now ([`ambient`]; n operations).
    pub fn ambient(&self) -> C {
        unshot_mean(self.system.area(), &self.unshot) * self.reflection_factor
    }

    /// The radiosities for display now, B_i + ρ_i · ambient (n operations).
    pub fn display(&self) -> Vec<C> {
        with_ambient(&self.radiosity, self.system.reflectance(), self.ambient())
    }

    /// The residual ‖E − (I − P F) B‖_∞ of the displayed radiosities, computed now (n² operations).
    pub fn residual_with_ambient(&self) -> f64 {
        self.system.residual(&self.display())
    }

    /// The result so far, with the shots recorded by the caller.
    fn into_result(self, shots: Vec<Shot>) -> Progressive<C> {
        Progressive {
            ambient: self.ambient(),
            radiosity: self.radiosity,
            unshot: self.unshot,
            shots,
        }
    }
}

impl<C: Channel> IterativeSolver<C> for ProgressiveRefinement<'_, C> {
    fn system(&self) -> &RadiositySystem<C> {
        self.system
    }

    /// One shot ([`ProgressiveRefinement::shoot`]).
    fn step(&mut self) {
        self.shoot();
    }

    fn steps(&self) -> usize {
        self.shots
    }

    /// n: a shot costs n operations, a sweep n².
    fn steps_per_sweep(&self) -> usize {
        self.system.len()
    }

    fn radiosity(&self) -> &[C] {
        &self.radiosity
    }
}

/// How many neighbouring columns of F [`ProgressiveRefinement`] copies in one pass over the rows:
/// 8 `f64`, the 64 bytes of a cache line.
pub const COLUMNS_PER_COPY: usize = 8;

/// Column `i` of the system's F (F_ji for every j), copied into `columns` with its neighbours the
/// first time it is needed.
fn column_of<'c, C: Channel>(
    columns: &'c mut [Vec<f64>],
    system: &RadiositySystem<C>,
    i: usize,
) -> &'c [f64] {
    let f = system.form_factors();
    let n = f.n();
    let (block, c) = (i / COLUMNS_PER_COPY, i % COLUMNS_PER_COPY);
    let copy = &mut columns[block];
    if copy.is_empty() {
        let first = block * COLUMNS_PER_COPY;
        let width = COLUMNS_PER_COPY.min(n - first);
        *copy = vec![0.0; width * n];
        for j in 0..n {
            for (k, &f_jk) in f.row(j)[first..first + width].iter().enumerate() {
                copy[k * n + j] = f_jk;
            }
        }
    }
    &copy[c * n..(c + 1) * n]
}

/// Solves (I − P F) B = E (Eq. 5.23) by progressive refinement, shooting until the residual of B
/// is at or below `options.tolerance`.
///
/// At most `options.max_sweeps · n` shots are made (n shots do about the
/// work of one sweep). A shot costs n operations but the residuals after
/// it cost n² each: this loop computes both after every shot to record
/// them, which is fine for a test; a program tuned for speed steps a
/// [`ProgressiveRefinement`] and asks for the residual now and then.
///
/// # Errors
/// The errors of [`RadiositySystem::check`] (unless turned off), and
/// [`SolveError::Diverging`] or [`SolveError::NotConverged`] (counted in shots).
///
/// ```
/// use radiosity::{form_factor::FormFactors, system::RadiositySystem};
/// use radiosity::{progressive::progressive_refinement, solve::SolveOptions};
/// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
/// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// let result = progressive_refinement(&s, &SolveOptions::default()).unwrap();
/// assert!((result.radiosity[0] - 4.0 / 3.0).abs() < 1e-5);
/// assert_eq!(result.shots[0].patch, 0); // the lamp shoots first
/// ```
#[doc(alias = "shooting")]
pub fn progressive_refinement<C: Channel>(
    system: &RadiositySystem<C>,
    options: &SolveOptions,
) -> Result<Progressive<C>, SolveError> {
    let mut solver = ProgressiveRefinement::new(system);
    let mut shots = Vec::new();
    run_to_tolerance(&mut solver, options, |solver, residual| {
        shots.push(Shot {
            patch: solver.last_shooter().unwrap_or(0),
            residual,
            residual_with_ambient: solver.residual_with_ambient(),
        });
    })?;
    Ok(solver.into_result(shots))
}
