//! Progressive refinement: shooting the light of one patch at a time (Cohen et al. 1988).
//!
//! Instead of sweeping over all the patches to *gather*, progressive
//! refinement keeps, beside each radiosity B_i, the part ΔB_i that the patch
//! has received but not yet passed on (its *unshot* radiosity). Each step
//! picks the patch with the most unshot power A_i·ΔB_i and *shoots* it to
//! every patch j:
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
//! It tends to zero as the unshot light does. After every shot the residual
//! ‖E − (I − P F) B‖_∞ is recorded, of B and of the displayed B.

use crate::solve::{DIVERGENCE_FACTOR, SolveError, SolveOptions};
use crate::system::RadiositySystem;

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
pub struct Progressive {
    /// The radiosities B_i (light shot so far).
    pub radiosity: Vec<f64>,
    /// The unshot radiosities ΔB_i.
    pub unshot: Vec<f64>,
    /// The ambient term at the end.
    pub ambient: f64,
    /// Every shot in order.
    pub shots: Vec<Shot>,
}

impl Progressive {
    /// The radiosities for display, B_i + ρ_i · ambient.
    pub fn display(&self, system: &RadiositySystem) -> Vec<f64> {
        with_ambient(&self.radiosity, system.reflectance(), self.ambient)
    }
}

/// The ambient term R · Σ A_i ΔB_i / Σ A_i with R = 1 / (1 − ρ_avg) (Cohen et al. 1988).
///
/// Legend: ΔB the unshot radiosities, A the areas, ρ_avg the area-weighted
/// mean reflectance; R sums the geometric series of bounces 1 + ρ + ρ² + ….
///
/// ```
/// use radiosity::{progressive::ambient, system::RadiositySystem};
/// let s = RadiositySystem::new(vec![0.0, 1.0, 1.0, 0.0], vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// // Half the area holds 1 unshot: mean 1/2, times R = 2.
/// assert_eq!(ambient(&s, &[1.0, 0.0]), 1.0);
/// ```
pub fn ambient(system: &RadiositySystem, unshot: &[f64]) -> f64 {
    let a = system.area();
    let total: f64 = a.iter().sum();
    let rho_avg = a
        .iter()
        .zip(system.reflectance())
        .map(|(a, r)| a * r)
        .sum::<f64>()
        / total;
    let unshot_mean = a.iter().zip(unshot).map(|(a, d)| a * d).sum::<f64>() / total;
    unshot_mean / (1.0 - rho_avg)
}

/// B_i + ρ_i · ambient.
fn with_ambient(b: &[f64], rho: &[f64], ambient: f64) -> Vec<f64> {
    b.iter().zip(rho).map(|(b, r)| b + r * ambient).collect()
}

/// Progressive refinement one shot at a time, for watching the picture build up.
///
/// [`progressive_refinement`] runs it to convergence; this type lets a test or
/// an example stop after any number of shots. It does not
/// [check](RadiositySystem::check) the system.
///
/// ```
/// use radiosity::{progressive::Shooter, system::RadiositySystem};
/// let s = RadiositySystem::new(vec![0.0, 1.0, 1.0, 0.0], vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// let mut shooter = Shooter::new(&s);
/// let shot = shooter.shoot();
/// assert_eq!(shot.patch, 0);
/// assert_eq!(shooter.radiosity(), &[1.0, 0.5]); // patch 1 has received half the lamp's light
/// ```
#[derive(Clone, Debug)]
pub struct Shooter<'a> {
    system: &'a RadiositySystem,
    radiosity: Vec<f64>,
    unshot: Vec<f64>,
}

impl<'a> Shooter<'a> {
    /// The start: B = ΔB = E.
    pub fn new(system: &'a RadiositySystem) -> Shooter<'a> {
        Shooter {
            system,
            radiosity: system.emission().to_vec(),
            unshot: system.emission().to_vec(),
        }
    }

    /// Shoots the patch with the most unshot power A_i ΔB_i and reports the residuals after it.
    pub fn shoot(&mut self) -> Shot {
        let system = self.system;
        let (rho, a) = (system.reflectance(), system.area());
        let unshot = &mut self.unshot;
        // ANCHOR: shot
        let i = (0..system.len())
            .max_by(|&p, &q| (a[p] * unshot[p]).total_cmp(&(a[q] * unshot[q])))
            .unwrap_or(0);
        let s = unshot[i];
        unshot[i] = 0.0;
        for (j, (b, d)) in self.radiosity.iter_mut().zip(unshot.iter_mut()).enumerate() {
            let received = rho[j] * system.form_factor(j, i) * s;
            *b += received;
            *d += received;
        }
        // ANCHOR_END: shot
        Shot {
            patch: i,
            residual: system.residual(&self.radiosity),
            residual_with_ambient: system.residual(&self.display()),
        }
    }

    /// The radiosities B_i shot so far.
    pub fn radiosity(&self) -> &[f64] {
        &self.radiosity
    }

    /// The unshot radiosities ΔB_i.
    pub fn unshot(&self) -> &[f64] {
        &self.unshot
    }

    /// The ambient term now ([`ambient`]).
    pub fn ambient(&self) -> f64 {
        ambient(self.system, &self.unshot)
    }

    /// The radiosities for display now, B_i + ρ_i · ambient.
    pub fn display(&self) -> Vec<f64> {
        with_ambient(&self.radiosity, self.system.reflectance(), self.ambient())
    }
}

/// Solves (I − P F) B = E (Eq. 5.23) by progressive refinement, shooting until the residual of B
/// is at or below `options.tolerance`.
///
/// At most `options.max_sweeps · n` shots are made (n shots do about the
/// work of one sweep). A shot costs n operations but the residual after it
/// costs n²: it is computed to be reported, and a solver tuned for speed would
/// check it only now and then.
///
/// # Errors
/// The errors of [`RadiositySystem::check`] (unless turned off), and
/// [`SolveError::Diverging`] or [`SolveError::NotConverged`] (counted in shots).
///
/// ```
/// use radiosity::{progressive::progressive_refinement, solve::SolveOptions, system::RadiositySystem};
/// let s = RadiositySystem::new(vec![0.0, 1.0, 1.0, 0.0], vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// let result = progressive_refinement(&s, &SolveOptions::default()).unwrap();
/// assert!((result.radiosity[0] - 4.0 / 3.0).abs() < 1e-5);
/// assert_eq!(result.shots[0].patch, 0); // the lamp shoots first
/// ```
#[doc(alias = "shooting")]
pub fn progressive_refinement(
    system: &RadiositySystem,
    options: &SolveOptions,
) -> Result<Progressive, SolveError> {
    if options.check_rows {
        system.check()?;
    }
    let mut shooter = Shooter::new(system);
    let start = system.residual(shooter.radiosity());
    let mut residual = start;
    let mut shots = Vec::new();
    let max_shots = options.max_sweeps.saturating_mul(system.len());
    while residual > options.tolerance {
        if shots.len() >= max_shots {
            return Err(SolveError::NotConverged {
                sweeps: shots.len(),
                residual,
            });
        }
        let shot = shooter.shoot();
        residual = shot.residual;
        shots.push(shot);
        if !residual.is_finite() || residual > DIVERGENCE_FACTOR * start.max(f64::MIN_POSITIVE) {
            return Err(SolveError::Diverging {
                sweep: shots.len(),
                residual,
            });
        }
    }
    Ok(Progressive {
        ambient: shooter.ambient(),
        radiosity: shooter.radiosity,
        unshot: shooter.unshot,
        shots,
    })
}
