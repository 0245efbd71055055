//! The radiosity system (Eqs. 5.19-5.23) and its direct solution.
//!
//! Each patch i sends out what it emits plus what it reflects of the light
//! arriving from every other patch j (5.19):
//!
//! ```text
//! B_i = E_i + ρ_i Σ_j F_ij B_j
//! ```
//!
//! Moving the unknowns to the left gives one linear equation per patch,
//! `B_i − ρ_i Σ_j F_ij B_j = E_i`, and all of them together the matrix form
//! (5.23):
//!
//! ```text
//! (I − P F) B = E,     P = diag(ρ_1, …, ρ_n)
//! ```
//!
//! **One channel at a time.** Reflectance and emission are RGB
//! ([`Patch`] holds a `DVec3` of each), but the three
//! channels never mix: they share F and differ only in P and E. A
//! [`RadiositySystem`] therefore holds one scalar channel, and an RGB scene
//! is three systems ([`RadiositySystem::from_patches`] takes the channel
//! index). Everything is `f64`.
//!
//! [`RadiositySystem::solve_direct`] solves (5.23) by Gaussian elimination
//! with partial pivoting; the iterative solvers are in [`crate::solve`] and
//! [`crate::progressive`].
//!
//! [`empty_cube`] builds the exact test scene of `shared/bench/radiosity.md`
//! (the unit cube, y up, its ceiling's centre square emitting) on which the
//! solvers are compared (`examples/empty_cube.rs`, `tests/solvers.rs`).

use crate::form_factor::FormFactors;
use crate::patch::Patch;
use crate::solve::SolveError;
use glam::DVec3;
use std::fmt;

/// One channel of the radiosity system (I − P F) B = E (Eq. 5.23) over n patches.
///
/// Legend: `f` the form factors F_ij row-major (`f[i * n + j]`, the fraction
/// of the light leaving patch i that arrives at patch j), `rho` the
/// reflectances ρ_i, `emission` the emitted radiosities E_i, `area` the patch
/// areas A_i (used for the energy balance and for progressive refinement's
/// choice of shooter).
#[derive(Clone, Debug, PartialEq)]
pub struct RadiositySystem {
    n: usize,
    f: Vec<f64>,
    rho: Vec<f64>,
    emission: Vec<f64>,
    area: Vec<f64>,
}

impl RadiositySystem {
    /// A system from its form factors (row-major n×n), reflectances, emissions and areas.
    ///
    /// # Panics
    /// If `f.len() != n²` where `n = rho.len()`, or `emission` or `area` do not have n entries.
    ///
    /// ```
    /// use radiosity::system::RadiositySystem;
    /// // Two halves of a sphere, each seeing only the other.
    /// let s = RadiositySystem::new(vec![0.0, 1.0, 1.0, 0.0], vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
    /// assert_eq!(s.len(), 2);
    /// assert_eq!(s.matrix_entry(0, 1), -0.5);
    /// ```
    pub fn new(f: Vec<f64>, rho: Vec<f64>, emission: Vec<f64>, area: Vec<f64>) -> RadiositySystem {
        let n = rho.len();
        assert_eq!(f.len(), n * n, "the form factors must be an n×n matrix");
        assert_eq!(emission.len(), n, "one emission per patch");
        assert_eq!(area.len(), n, "one area per patch");
        RadiositySystem {
            n,
            f,
            rho,
            emission,
            area,
        }
    }

    /// The system of one colour channel (`0` red, `1` green, `2` blue) of `patches`,
    /// with their form factors `f` (e.g. from [`form_factor_matrix`](crate::form_factor::form_factor_matrix)).
    ///
    /// # Panics
    /// If `channel > 2` or `f` is not `patches.len()` square.
    pub fn from_patches(patches: &[Patch], f: &FormFactors, channel: usize) -> RadiositySystem {
        assert!(channel < 3, "channel is 0 (red), 1 (green) or 2 (blue)");
        assert_eq!(f.n(), patches.len(), "one row of form factors per patch");
        RadiositySystem::new(
            f.as_slice().to_vec(),
            patches.iter().map(|p| p.reflectance[channel]).collect(),
            patches.iter().map(|p| p.emission[channel]).collect(),
            patches.iter().map(Patch::area).collect(),
        )
    }

    /// The number of patches n.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether the system has no patches.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The form factor F_ij.
    pub fn form_factor(&self, i: usize, j: usize) -> f64 {
        self.f[i * self.n + j]
    }

    /// The form factors, row-major (`F_ij` at `i * n + j`).
    pub fn form_factors(&self) -> &[f64] {
        &self.f
    }

    /// The reflectances ρ_i.
    pub fn reflectance(&self) -> &[f64] {
        &self.rho
    }

    /// The emissions E_i.
    pub fn emission(&self) -> &[f64] {
        &self.emission
    }

    /// The areas A_i.
    pub fn area(&self) -> &[f64] {
        &self.area
    }

    /// The entry (i, j) of the matrix I − P F of Eq. (5.23): `δ_ij − ρ_i F_ij`.
    pub fn matrix_entry(&self, i: usize, j: usize) -> f64 {
        let identity = if i == j { 1.0 } else { 0.0 };
        identity - self.rho[i] * self.form_factor(i, j)
    }

    /// The residual vector r = E − (I − P F) B, whose entries are zero at the solution.
    pub fn residual_vector(&self, b: &[f64]) -> Vec<f64> {
        assert_eq!(b.len(), self.n, "one radiosity per patch");
        (0..self.n)
            .map(|i| {
                let row = &self.f[i * self.n..(i + 1) * self.n];
                let gathered: f64 = row.iter().zip(b).map(|(f, b)| f * b).sum();
                self.emission[i] - b[i] + self.rho[i] * gathered
            })
            .collect()
    }

    /// The residual ‖E − (I − P F) B‖_∞, the largest error of any one patch's equation.
    ///
    /// Every solver in this crate reports this norm: the maximum norm reads in
    /// the units of B ("no patch's balance is off by more than 10⁻⁶"), does
    /// not depend on how finely the scene is cut, and for Jacobi it cannot
    /// grow from one sweep to the next once ρ_i Σ_j F_ij < 1 for every i.
    ///
    /// ```
    /// use radiosity::system::RadiositySystem;
    /// let s = RadiositySystem::new(vec![0.0, 1.0, 1.0, 0.0], vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
    /// // B = (4/3, 2/3) solves B_1 = 1 + B_2/2, B_2 = B_1/2.
    /// assert!(s.residual(&[4.0 / 3.0, 2.0 / 3.0]) < 1e-15);
    /// assert_eq!(s.residual(&[1.0, 0.0]), 0.5);
    /// ```
    pub fn residual(&self, b: &[f64]) -> f64 {
        self.residual_vector(b)
            .iter()
            .fold(0.0, |m, r| f64::max(m, r.abs()))
    }

    /// Checks that the iterations will converge and that the solution is physical.
    ///
    /// The conditions, in this order: every ρ_i in `[0, 1)`, every F_ij
    /// finite and ≥ 0, and the gain of every row `ρ_i Σ_j F_ij` below 1. The
    /// last one makes ‖P F‖_∞ < 1, so the spectral radius of P F is below 1
    /// and Jacobi, Gauss-Seidel and progressive refinement all converge. Form
    /// factors from a hemicube or from sampling can have rows that sum above 1;
    /// with ρ close to 1 the gain then reaches 1 and the light would grow
    /// without bound from bounce to bounce.
    ///
    /// # Errors
    /// [`SolveError::Reflectance`], [`SolveError::FormFactor`] or
    /// [`SolveError::RowGain`], naming the first patch that fails.
    pub fn check(&self) -> Result<(), SolveError> {
        for (i, &rho) in self.rho.iter().enumerate() {
            if !(0.0..1.0).contains(&rho) {
                return Err(SolveError::Reflectance { patch: i, rho });
            }
        }
        for i in 0..self.n {
            for j in 0..self.n {
                let f = self.form_factor(i, j);
                if !f.is_finite() || f < 0.0 {
                    return Err(SolveError::FormFactor { i, j, value: f });
                }
            }
        }
        // ANCHOR: row_gain
        for i in 0..self.n {
            let row_sum: f64 = self.f[i * self.n..(i + 1) * self.n].iter().sum();
            if self.rho[i] * row_sum >= 1.0 {
                return Err(SolveError::RowGain {
                    patch: i,
                    rho: self.rho[i],
                    row_sum,
                });
            }
        }
        // ANCHOR_END: row_gain
        Ok(())
    }

    /// Solves (I − P F) B = E (Eq. 5.23) directly by Gaussian elimination with partial pivoting.
    ///
    /// The cost is n³/3 multiply-adds, fine for a few thousand patches; the
    /// answer is exact up to round-off, which makes it the reference for the
    /// iterative solvers. The system is [checked](RadiositySystem::check)
    /// first, so that an unphysical system is reported rather than solved.
    ///
    /// # Errors
    /// The errors of [`RadiositySystem::check`], or [`SolveError::Singular`]
    /// if a pivot vanishes (which a checked system cannot produce: its matrix
    /// is strictly diagonally dominant by rows).
    ///
    /// ```
    /// use radiosity::system::RadiositySystem;
    /// let s = RadiositySystem::new(vec![0.0, 1.0, 1.0, 0.0], vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
    /// let b = s.solve_direct().unwrap();
    /// assert!((b[0] - 4.0 / 3.0).abs() < 1e-15 && (b[1] - 2.0 / 3.0).abs() < 1e-15);
    /// ```
    pub fn solve_direct(&self) -> Result<Vec<f64>, SolveError> {
        self.check()?;
        let n = self.n;
        // The augmented matrix [I − P F | E], row-major with n + 1 columns.
        let w = n + 1;
        let mut a = vec![0.0; n * w];
        for i in 0..n {
            for j in 0..n {
                a[i * w + j] = self.matrix_entry(i, j);
            }
            a[i * w + n] = self.emission[i];
        }
        for k in 0..n {
            // Partial pivoting: bring up the row with the largest |a_ik|, i ≥ k.
            let pivot = (k..n)
                .max_by(|&p, &q| a[p * w + k].abs().total_cmp(&a[q * w + k].abs()))
                .unwrap_or(k);
            if a[pivot * w + k].abs() < f64::EPSILON {
                return Err(SolveError::Singular { column: k });
            }
            if pivot != k {
                for c in 0..w {
                    a.swap(k * w + c, pivot * w + c);
                }
            }
            for i in k + 1..n {
                let factor = a[i * w + k] / a[k * w + k];
                if factor != 0.0 {
                    for c in k..w {
                        a[i * w + c] -= factor * a[k * w + c];
                    }
                }
            }
        }
        // Back substitution.
        let mut b = vec![0.0; n];
        for i in (0..n).rev() {
            let known: f64 = (i + 1..n).map(|j| a[i * w + j] * b[j]).sum();
            b[i] = (a[i * w + n] - known) / a[i * w + i];
        }
        Ok(b)
    }
}

/// Prints the augmented matrix `[I − P F | E]` of Eq. (5.23), one patch a row.
///
/// ```
/// use radiosity::system::RadiositySystem;
/// let s = RadiositySystem::new(vec![0.0, 1.0, 1.0, 0.0], vec![0.5, 0.5], vec![1.0, 0.0], vec![1.0, 1.0]);
/// assert_eq!(s.to_string(), " 1.0000 -0.5000 | 1.0000\n-0.5000  1.0000 | 0.0000\n");
/// ```
impl fmt::Display for RadiositySystem {
    fn fmt(&self, out: &mut fmt::Formatter<'_>) -> fmt::Result {
        for i in 0..self.n {
            for j in 0..self.n {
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

/// The six faces of the empty unit cube `[0,1]³` of `shared/bench/radiosity.md`, in the order
/// [`empty_cube`] lays out their patches.
///
/// y is up: the floor is y = 0 and the ceiling, which holds the light, y = 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CubeFace {
    /// y = 0, facing +y.
    Floor,
    /// y = 1, facing −y; its centre square [1/4, 3/4]² in (x, z) emits.
    Ceiling,
    /// x = 0, facing +x.
    WallX0,
    /// x = 1, facing −x.
    WallX1,
    /// z = 0, facing +z.
    WallZ0,
    /// z = 1, facing −z.
    WallZ1,
}

impl CubeFace {
    /// All six, in [`empty_cube`]'s order.
    pub const ALL: [CubeFace; 6] = [
        CubeFace::Floor,
        CubeFace::Ceiling,
        CubeFace::WallX0,
        CubeFace::WallX1,
        CubeFace::WallZ0,
        CubeFace::WallZ1,
    ];

    /// The indices of this face's patches in `empty_cube(n, _)`.
    ///
    /// ```
    /// use radiosity::system::CubeFace;
    /// assert_eq!(CubeFace::Ceiling.patches(4), 16..32);
    /// ```
    pub fn patches(self, n: usize) -> std::ops::Range<usize> {
        let k = CubeFace::ALL.iter().position(|&f| f == self).unwrap_or(0);
        k * n * n..(k + 1) * n * n
    }

    /// The axis of the face's normal (0 = x, 1 = y, 2 = z) and its plane's coordinate, 0 or 1.
    fn plane(self) -> (usize, f64) {
        match self {
            CubeFace::Floor => (1, 0.0),
            CubeFace::Ceiling => (1, 1.0),
            CubeFace::WallX0 => (0, 0.0),
            CubeFace::WallX1 => (0, 1.0),
            CubeFace::WallZ0 => (2, 0.0),
            CubeFace::WallZ1 => (2, 1.0),
        }
    }
}

/// The emitting square of the empty cube's ceiling: [1/4, 3/4] in x and in z.
pub const CUBE_LIGHT: [f64; 2] = [0.25, 0.75];

/// The empty unit cube of `shared/bench/radiosity.md`: every face cut into n × n square patches,
/// all with reflectance `rho` (grey), facing inward.
///
/// The patches come face by face in the order of [`CubeFace::ALL`]
/// ([`CubeFace::patches`] gives each face's range), row by row within a face.
/// Each patch's corners run counter-clockwise seen from inside the cube, so
/// [`Patch::normal`] points inward. The ceiling's centre square
/// [`CUBE_LIGHT`]² emits E = 1: a patch's emission is the fraction of it that
/// the square covers (for n divisible by 4, 1 inside and 0 outside, as in
/// the benchmark), so the mean emission is 1/24 for every n.
///
/// # Panics
/// If `n == 0`.
///
/// ```
/// use radiosity::system::{empty_cube, CubeFace};
/// let patches = empty_cube(4, 0.75);
/// assert_eq!(patches.len(), 96);
/// let ceiling = &patches[CubeFace::Ceiling.patches(4)];
/// assert_eq!(ceiling.iter().filter(|p| p.emission.x == 1.0).count(), 4);
/// assert_eq!(ceiling[0].normal(), glam::DVec3::NEG_Y);
/// ```
pub fn empty_cube(n: usize, rho: f64) -> Vec<Patch> {
    assert!(n > 0, "each face needs at least one patch");
    let h = 1.0 / n as f64;
    let overlap = |lo: f64, hi: f64| (hi.min(CUBE_LIGHT[1]) - lo.max(CUBE_LIGHT[0])).max(0.0) / h;
    let mut patches = Vec::with_capacity(6 * n * n);
    for face in CubeFace::ALL {
        let (k, c) = face.plane();
        // (p, q, k) is a right-handed frame, so u along p and v along q turn counter-clockwise around +k.
        let (p, q) = ((k + 1) % 3, (k + 2) % 3);
        for a in 0..n {
            for b in 0..n {
                let (u0, u1) = (a as f64 * h, (a + 1) as f64 * h);
                let (v0, v1) = (b as f64 * h, (b + 1) as f64 * h);
                let corner = |u: f64, v: f64| {
                    let mut x = DVec3::ZERO;
                    x[k] = c;
                    x[p] = u;
                    x[q] = v;
                    x
                };
                let mut vertices = vec![
                    corner(u0, v0),
                    corner(u1, v0),
                    corner(u1, v1),
                    corner(u0, v1),
                ];
                if c == 1.0 {
                    vertices.reverse(); // face −k, inward
                }
                let emission = if face == CubeFace::Ceiling {
                    overlap(u0, u1) * overlap(v0, v1)
                } else {
                    0.0
                };
                patches.push(Patch::new(
                    vertices,
                    DVec3::splat(rho),
                    DVec3::splat(emission),
                ));
            }
        }
    }
    patches
}
