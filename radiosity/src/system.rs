//! The radiosity system (Eqs. 5.19-5.23) and its direct solution.
//!
//! Each patch i sends out what it emits plus what it reflects of the light
//! arriving from every other patch j, `B_i = E_i + ρ_i H_i` (5.19), the light
//! arriving being H_i, written with the form factors F_ji from the other
//! patches (5.20) and, by reciprocity, with the patch's own row F_ij (5.21):
//!
//! ```text
//! B_i = E_i + ρ_i H_i                          (5.19)
//! H_i = Σ_{j≠i} F_ji B_j A_j / A_i              (5.20)
//! H_i = Σ_j F_ij B_j                            (5.21)
//! ```
//!
//! Moving the unknowns to the left gives one linear equation per patch,
//! `B_i = E_i + ρ_i Σ_j F_ij B_j` (5.22), that is `B_i − ρ_i Σ_j F_ij B_j = E_i`, and all of them together the
//! matrix form (5.23):
//!
//! ```text
//! (I − P F) B = E,     P = diag(ρ_1, …, ρ_n)
//! ```
//!
//! **One F for all the colour channels.** Reflectance and emission are RGB
//! ([`Patch`] holds a `DVec3` of each), but the three channels never mix:
//! they share F and differ only in P and E. A [`RadiositySystem`] therefore
//! holds the form factors once and is generic over what one patch's B, E
//! and ρ are, a [`Channel`]: `RadiositySystem<DVec3>` solves the three
//! colour channels together ([`RadiositySystem::from_patches`]), and
//! `RadiositySystem<f64>` one channel (a grey scene, or a test with a closed
//! form; [`RadiositySystem::from_patches_channel`]). Every operation is
//! componentwise, so the RGB system gives exactly the three scalar systems'
//! answers, while each form factor is read once for the three channels
//! instead of three times. Everything is `f64`.
//!
//! [`RadiositySystem::solve_direct`] solves (5.23) by Gaussian elimination;
//! the iterative solvers are in [`crate::solve`] and [`crate::progressive`].

use crate::form_factor::FormFactors;
use crate::patch::Patch;
use crate::solve::SolveError;
use glam::DVec3;
use rayon::prelude::*;
use std::fmt;
use std::iter::Sum;
use std::ops::{Add, AddAssign, Div, Mul, Sub};

/// What one patch's radiosity B, emission E and reflectance ρ are: one scalar channel (`f64`) or
/// the three colour channels at once (`DVec3`, linear RGB).
///
/// All arithmetic is componentwise: `Mul<Self>` multiplies channel by
/// channel (ρ_i B_j), `Mul<f64>` scales every channel by a form factor, and
/// `Div<Self>` divides channel by channel. The norms below are over the
/// channels, so that a solver's residual and stopping rule read the same
/// for one channel and for three.
pub trait Channel:
    Copy
    + fmt::Debug
    + PartialEq
    + Send
    + Sync
    + Add<Output = Self>
    + AddAssign
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Mul<f64, Output = Self>
    + Div<Output = Self>
    + Sum
{
    /// 0 in every channel.
    const ZERO: Self;
    /// 1 in every channel.
    const ONE: Self;
    /// The largest |value| over the channels (for the maximum norm ‖·‖_∞).
    fn max_abs(self) -> f64;
    /// The smallest |value| over the channels.
    fn min_abs(self) -> f64;
    /// The sum over the channels (the power of an RGB value, for choosing a shooter).
    fn total(self) -> f64;
    /// The smallest channel.
    fn min_channel(self) -> f64;
    /// The largest channel.
    fn max_channel(self) -> f64;
}

impl Channel for f64 {
    const ZERO: f64 = 0.0;
    const ONE: f64 = 1.0;
    fn max_abs(self) -> f64 {
        self.abs()
    }
    fn min_abs(self) -> f64 {
        self.abs()
    }
    fn total(self) -> f64 {
        self
    }
    fn min_channel(self) -> f64 {
        self
    }
    fn max_channel(self) -> f64 {
        self
    }
}

impl Channel for DVec3 {
    const ZERO: DVec3 = DVec3::ZERO;
    const ONE: DVec3 = DVec3::ONE;
    fn max_abs(self) -> f64 {
        self.abs().max_element()
    }
    fn min_abs(self) -> f64 {
        self.abs().min_element()
    }
    fn total(self) -> f64 {
        self.element_sum()
    }
    fn min_channel(self) -> f64 {
        self.min_element()
    }
    fn max_channel(self) -> f64 {
        self.max_element()
    }
}

/// The radiosity system (I − P F) B = E (Eq. 5.23) over n patches, for one channel (`C = f64`) or
/// all three (`C = DVec3`), with the form factors stored once.
///
/// Legend: `f` the form factors F_ij (the fraction of the light leaving
/// patch i that arrives at patch j), `rho` the reflectances ρ_i, `emission`
/// the emitted radiosities E_i, `area` the patch areas A_i (used for the
/// energy balance and for progressive refinement's choice of shooter).
#[derive(Clone, Debug, PartialEq)]
pub struct RadiositySystem<C = f64> {
    f: FormFactors,
    rho: Vec<C>,
    emission: Vec<C>,
    area: Vec<f64>,
}

impl<C: Channel> RadiositySystem<C> {
    /// A system from its form factors, reflectances, emissions and areas.
    ///
    /// # Panics
    /// If `f` is not `n × n` where `n = rho.len()`, or `emission` or `area` do not have n entries.
    ///
    /// ```
    /// use radiosity::{form_factor::FormFactors, system::RadiositySystem};
    /// // Two halves of a sphere, each seeing only the other.
    /// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
    /// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
    /// assert_eq!(s.len(), 2);
    /// assert_eq!(s.matrix_entry(0, 1), -0.5);
    /// ```
    pub fn new(
        f: FormFactors,
        rho: Vec<C>,
        emission: Vec<C>,
        area: Vec<f64>,
    ) -> RadiositySystem<C> {
        let n = rho.len();
        assert_eq!(f.n(), n, "the form factors must be an n×n matrix");
        assert_eq!(emission.len(), n, "one emission per patch");
        assert_eq!(area.len(), n, "one area per patch");
        RadiositySystem {
            f,
            rho,
            emission,
            area,
        }
    }

    /// The number of patches n.
    pub fn len(&self) -> usize {
        self.rho.len()
    }

    /// Whether the system has no patches.
    pub fn is_empty(&self) -> bool {
        self.rho.is_empty()
    }

    /// The form factor F_ij.
    pub fn form_factor(&self, i: usize, j: usize) -> f64 {
        self.f.get(i, j)
    }

    /// The form factors.
    pub fn form_factors(&self) -> &FormFactors {
        &self.f
    }

    /// The reflectances ρ_i.
    pub fn reflectance(&self) -> &[C] {
        &self.rho
    }

    /// The emissions E_i.
    pub fn emission(&self) -> &[C] {
        &self.emission
    }

    /// The areas A_i.
    pub fn area(&self) -> &[f64] {
        &self.area
    }

    /// The entry (i, j) of the matrix I − P F of Eq. (5.23): `δ_ij − ρ_i F_ij`.
    pub fn matrix_entry(&self, i: usize, j: usize) -> C {
        let identity = if i == j { C::ONE } else { C::ZERO };
        identity - self.rho[i] * self.form_factor(i, j)
    }

    /// The light patch i gathers, `H_i = Σ_j F_ij B_j` (Eq. 5.21): its row of F times B.
    ///
    /// This is the inner loop of every gathering solver (n multiply-adds,
    /// reading row i of F once for every channel of `C`).
    ///
    /// ```
    /// use radiosity::{form_factor::FormFactors, system::RadiositySystem};
    /// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
    /// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
    /// assert_eq!(s.gather(1, &[2.0, 3.0]), 2.0);
    /// ```
    pub fn gather(&self, i: usize, b: &[C]) -> C {
        self.f
            .row(i)
            .iter()
            .zip(b)
            .map(|(&f_ij, &b_j)| b_j * f_ij)
            .sum()
    }

    /// The residual vector r = E − (I − P F) B, whose entries are zero at the solution.
    ///
    /// It costs n² operations, as much as a whole sweep; rows are computed
    /// in parallel (each row's sum in order, so the result does not depend
    /// on the number of threads).
    ///
    /// # Panics
    /// If `b` does not have one entry per patch.
    pub fn residual_vector(&self, b: &[C]) -> Vec<C> {
        assert_eq!(b.len(), self.len(), "one radiosity per patch");
        (0..self.len())
            .into_par_iter()
            .map(|i| self.emission[i] - b[i] + self.rho[i] * self.gather(i, b))
            .collect()
    }

    /// The residual ‖E − (I − P F) B‖_∞, the largest error of any one patch's equation (in any channel).
    ///
    /// Every solver in this crate reports this norm: the maximum norm reads in
    /// the units of B ("no patch's balance is off by more than 10⁻⁶"), does
    /// not depend on how finely the scene is cut, and for Jacobi it cannot
    /// grow from one sweep to the next once ρ_i Σ_j F_ij < 1 for every i.
    ///
    /// ```
    /// use radiosity::{form_factor::FormFactors, system::RadiositySystem};
    /// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
    /// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
    /// // B = (4/3, 2/3) solves B_1 = 1 + B_2/2, B_2 = B_1/2.
    /// assert!(s.residual(&[4.0 / 3.0, 2.0 / 3.0]) < 1e-15);
    /// assert_eq!(s.residual(&[1.0, 0.0]), 0.5);
    /// ```
    pub fn residual(&self, b: &[C]) -> f64 {
        self.residual_vector(b)
            .iter()
            .fold(0.0, |m, r| f64::max(m, r.max_abs()))
    }

    /// Checks that the iterations will converge and that the solution is physical.
    ///
    /// The conditions, in this order: every ρ_i in `[0, 1)` in every
    /// channel, every F_ij finite and ≥ 0, and the gain of every row
    /// `ρ_i Σ_j F_ij` below 1 in every channel. The last one makes
    /// ‖P F‖_∞ < 1, so the spectral radius of P F is below 1 and Jacobi,
    /// Gauss-Seidel and progressive refinement all converge. Form factors
    /// from a hemicube or from sampling can have rows that sum above 1;
    /// with ρ close to 1 the gain then reaches 1 and the light would grow
    /// without bound from bounce to bounce.
    ///
    /// # Errors
    /// [`SolveError::Reflectance`], [`SolveError::FormFactor`] or
    /// [`SolveError::RowGain`], naming the first patch that fails (and its
    /// offending channel's ρ).
    pub fn check(&self) -> Result<(), SolveError> {
        for (i, &rho) in self.rho.iter().enumerate() {
            for value in [rho.min_channel(), rho.max_channel()] {
                if !(0.0..1.0).contains(&value) {
                    return Err(SolveError::Reflectance {
                        patch: i,
                        rho: value,
                    });
                }
            }
        }
        for i in 0..self.len() {
            for j in 0..self.len() {
                let f = self.form_factor(i, j);
                if !f.is_finite() || f < 0.0 {
                    return Err(SolveError::FormFactor { i, j, value: f });
                }
            }
        }
        // ANCHOR: row_gain
        for i in 0..self.len() {
            let row_sum = self.f.row_sum(i);
            let rho = self.rho[i].max_channel();
            if rho * row_sum >= 1.0 {
                return Err(SolveError::RowGain {
                    patch: i,
                    rho,
                    row_sum,
                });
            }
        }
        // ANCHOR_END: row_gain
        Ok(())
    }

    /// Solves (I − P F) B = E (Eq. 5.23) directly by Gaussian elimination, every channel at once.
    ///
    /// The cost is n³/3 multiply-adds, fine for a few thousand patches; the
    /// answer is exact up to round-off, which makes it the reference for the
    /// iterative solvers. The system is [checked](RadiositySystem::check)
    /// first, so that an unphysical system is reported rather than solved.
    ///
    /// No pivoting is needed: a checked matrix is strictly diagonally
    /// dominant by rows (`1 − ρ_i F_ii > ρ_i Σ_{j≠i} F_ij`), elimination
    /// keeps it so, its pivots stay at least `1 − ρ_i Σ_j F_ij` away from 0
    /// and its entries grow at most by a factor 2 (Wilkinson). That is also
    /// what lets the three channels, whose matrices differ in P, be
    /// eliminated together, channel by channel in the same order.
    ///
    /// # Errors
    /// The errors of [`RadiositySystem::check`], or [`SolveError::Singular`]
    /// if a pivot vanishes (which a checked system cannot produce).
    ///
    /// ```
    /// use radiosity::{form_factor::FormFactors, system::RadiositySystem};
    /// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
    /// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
    /// let b = s.solve_direct().unwrap();
    /// assert!((b[0] - 4.0 / 3.0).abs() < 1e-15 && (b[1] - 2.0 / 3.0).abs() < 1e-15);
    /// ```
    pub fn solve_direct(&self) -> Result<Vec<C>, SolveError> {
        self.check()?;
        let n = self.len();
        // The augmented matrix [I − P F | E], row-major with n + 1 columns.
        let w = n + 1;
        let mut a = vec![C::ZERO; n * w];
        for i in 0..n {
            for j in 0..n {
                a[i * w + j] = self.matrix_entry(i, j);
            }
            a[i * w + n] = self.emission[i];
        }
        for k in 0..n {
            let pivot = a[k * w + k];
            if pivot.min_abs() < f64::EPSILON {
                return Err(SolveError::Singular { column: k });
            }
            let (above, below) = a.split_at_mut((k + 1) * w);
            let pivot_row = &above[k * w..];
            for row in below.chunks_exact_mut(w) {
                let factor = row[k] / pivot;
                if factor != C::ZERO {
                    for (x, &p) in row[k..].iter_mut().zip(&pivot_row[k..]) {
                        *x = *x - factor * p;
                    }
                }
            }
        }
        // Back substitution.
        let mut b = vec![C::ZERO; n];
        for i in (0..n).rev() {
            let known: C = (i + 1..n).map(|j| a[i * w + j] * b[j]).sum();
            b[i] = (a[i * w + n] - known) / a[i * w + i];
        }
        Ok(b)
    }
}

impl RadiositySystem<DVec3> {
    /// The RGB system of `patches` with their form factors `f` (e.g. from
    /// [`form_factor_matrix`](crate::form_factor::form_factor_matrix)), which it keeps.
    ///
    /// # Panics
    /// If `f` is not `patches.len()` square.
    pub fn from_patches(patches: &[Patch], f: FormFactors) -> RadiositySystem<DVec3> {
        assert_eq!(f.n(), patches.len(), "one row of form factors per patch");
        RadiositySystem::new(
            f,
            patches.iter().map(|p| p.reflectance).collect(),
            patches.iter().map(|p| p.emission).collect(),
            patches.iter().map(Patch::area).collect(),
        )
    }
}

impl RadiositySystem<f64> {
    /// The system of one colour channel (`0` red, `1` green, `2` blue) of `patches`, with their
    /// form factors `f`, which it keeps: for a grey scene, where one channel says it all.
    ///
    /// # Panics
    /// If `channel > 2` or `f` is not `patches.len()` square.
    pub fn from_patches_channel(
        patches: &[Patch],
        f: FormFactors,
        channel: usize,
    ) -> RadiositySystem<f64> {
        assert!(channel < 3, "channel is 0 (red), 1 (green) or 2 (blue)");
        assert_eq!(f.n(), patches.len(), "one row of form factors per patch");
        RadiositySystem::new(
            f,
            patches.iter().map(|p| p.reflectance[channel]).collect(),
            patches.iter().map(|p| p.emission[channel]).collect(),
            patches.iter().map(Patch::area).collect(),
        )
    }
}

/// Prints the augmented matrix `[I − P F | E]` of Eq. (5.23), one patch a row.
///
/// ```
/// use radiosity::{form_factor::FormFactors, system::RadiositySystem};
/// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![1.0, 0.0]]);
/// let s = RadiositySystem::new(f, vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// assert_eq!(s.to_string(), " 1.0000 -0.5000 | 1.0000\n-0.5000  1.0000 | 0.0000\n");
/// ```
impl fmt::Display for RadiositySystem<f64> {
    fn fmt(&self, out: &mut fmt::Formatter<'_>) -> fmt::Result {
        for i in 0..self.len() {
            for j in 0..self.len() {
                if j > 0 {
                    write!(out, " ")?;
                }
                write!(out, "{:7.4}", self.matrix_entry(i, j))?;
            }
            writeln!(out, " | {:.4}", self.emission[i])?;
        }
        Ok(())
    }
}
