//! # 5.1.5 A separable approximation: Kautz and McCool's factorisation
//!
//! Section 5.1.5 names Kautz et al.'s representation of a BRDF as a *sum of
//! separable functions*. Kautz and McCool (1999) wrote a tabulated BRDF as a
//! matrix, one coordinate of a [`Parameterization`] down the rows and the
//! other two across the columns, and kept the first `K` terms of its
//! singular value decomposition:
//!
//! ```text
//! f(u₀, u₁, u₂) ≈ Σ_{k<K} g_k(u₀) · h_k(u₁, u₂)        M ≈ Σ_{k<K} σ_k · u_k · v_kᵀ
//! ```
//!
//! `g_k = σ_k u_k` is a 1-D table, `h_k = v_k` a 2-D one: each could be a
//! texture, and a few terms replace the whole 3-D table. By Eckart and
//! Young's theorem no other rank-`K` matrix is closer to `M` in the
//! Frobenius norm, and the error left is `√(Σ_{k≥K} σ_k²)`
//! ([`SeparableBrdf::singular_values`]; tested).
//!
//! What is factorised is the *cosine-weighted* BRDF `f·cos θ_l·cos θ_v`
//! at the table's nodes, divided out again when evaluated: a microfacet
//! BRDF grows like `1/(cos θ_l cos θ_v)` towards the horizon, and
//! factorising `f` itself would spend the terms on pairs of grazing
//! directions that pass on almost no light. The weight is the one of
//! [`crate::brdf::relative_rms_error`], so the SVD minimises (over the
//! nodes) the error that is measured.
//!
//! **Where it fails, and the remedy.** How many terms a BRDF needs depends
//! on the parameterisation. In the chapter's `(θ_i, θ_o, Δφ)` a highlight is
//! a thin ridge along the diagonal `θ_i = θ_o`, `Δφ = π`, and a ridge along
//! a diagonal is far from a product of a row function and a column function:
//! one term misses most of it. In Rusinkiewicz's `(θ_h, θ_d, φ_d)` the
//! microfacet lobe `D(θ_h)` is a function of the row alone and the
//! rest (`F`, `G`) varies slowly, so one term is already close: the
//! remedy is Kautz and McCool's change of variables, measured in
//! `tests/brdf_representations.rs` and on `chart_brdf`. A second failure:
//! a BRDF is never negative, but from two terms on the truncated sum can
//! be ([`SeparableBrdf::sum_of_terms`]); [`SeparableBrdf`] clamps it at 0,
//! which can only bring it closer to the (non-negative) table.
//!
//! The decomposition itself: the eigenvectors `u_k` of the small symmetric
//! matrix `M·Mᵀ` (`r₀ × r₀`) by Jacobi's rotations, `σ_k = √λ_k` and
//! `v_k = Mᵀ u_k / σ_k`, all in `f64`. Squaring `M` loses the small
//! singular values to rounding, but only the first few are kept.

use crate::brdf::Brdf;
use crate::brdf_table::{BrdfTable, Parameterization, grid_cell};
use glam::Vec3;

/// A BRDF as a sum of `K` products of a 1-D and a 2-D table: the truncated
/// SVD of a [`BrdfTable`] (module doc).
///
/// `f(l, v) = max(0, Σ_k g_k(u₀) · h_k(u₁, u₂)) / ((n·l)(n·v))` with `u` = the
/// table's [`Parameterization::coordinates`] of `(l, v)`, `g_k` linearly and
/// `h_k` bilinearly interpolated: with every term kept it is the trilinear
/// interpolation of the table's `f·cos θ_l·cos θ_v`, equal to the table at
/// its nodes. Zero when `n·l ≤ 0` or `n·v ≤ 0`.
///
/// ```
/// use lighting::brdf::{Brdf, CookTorrance};
/// use lighting::brdf_table::{BrdfTable, Parameterization};
/// use lighting::separable::SeparableBrdf;
/// use lighting::Vec3;
/// let model = CookTorrance { k_d: 0.3, k_s: 0.7, roughness: 0.3, f0: 0.9 };
/// let table = BrdfTable::from_brdf(&model, Parameterization::HalfDifferenceSqrt, [8, 8, 8]);
/// let all_terms = SeparableBrdf::factorize(&table, 8);
/// // At a node (the mirror configuration l = v = n) every term kept gives the table back.
/// let (f, f_table) = (all_terms.eval(Vec3::Z, Vec3::Z, Vec3::Z), table.eval(Vec3::Z, Vec3::Z, Vec3::Z));
/// assert!((f - f_table).abs() < 1e-4 * f_table);
/// ```
#[doc(alias = "Kautz-McCool")]
#[doc(alias = "SVD")]
#[derive(Clone, Debug, PartialEq)]
pub struct SeparableBrdf {
    parameterization: Parameterization,
    resolution: [usize; 3],
    /// `g_k = σ_k u_k`, one row of `r₀` values per term.
    row_factors: Vec<Vec<f32>>,
    /// `h_k = v_k`, one row of `r₁·r₂` values (the last axis fastest) per term.
    column_factors: Vec<Vec<f32>>,
    singular_values: Vec<f64>,
}

impl SeparableBrdf {
    // ANCHOR: factorize
    /// The first `terms` terms of the SVD of `table` seen as an
    /// `r₀ × (r₁·r₂)` matrix (at most `r₀` terms exist; more are ignored).
    pub fn factorize(table: &BrdfTable, terms: usize) -> SeparableBrdf {
        let [r0, r1, r2] = table.resolution();
        let columns = r1 * r2;
        // The cosine-weighted BRDF f·cos θ_l·cos θ_v at every node (module doc).
        let m: Vec<f64> = table
            .values()
            .iter()
            .enumerate()
            .map(|(index, &f)| {
                f64::from(f) * node_cosines(table.parameterization(), table.resolution(), index)
            })
            .collect();
        let row = |i: usize| &m[i * columns..(i + 1) * columns];
        // The Gram matrix M·Mᵀ, r₀ × r₀.
        let mut gram = vec![0.0; r0 * r0];
        for i in 0..r0 {
            for j in 0..=i {
                let dot: f64 = row(i).iter().zip(row(j)).map(|(a, b)| a * b).sum();
                gram[i * r0 + j] = dot;
                gram[j * r0 + i] = dot;
            }
        }
        let (eigenvalues, eigenvectors) = symmetric_eigen(gram, r0);
        let singular_values: Vec<f64> = eigenvalues.iter().map(|&l| l.max(0.0).sqrt()).collect();
        let (mut row_factors, mut column_factors) = (Vec::new(), Vec::new());
        for (k, &sigma) in singular_values.iter().enumerate().take(terms) {
            if sigma <= 0.0 {
                break;
            }
            let u_k = &eigenvectors[k * r0..(k + 1) * r0];
            // v_k = Mᵀ u_k / σ_k.
            let mut v_k = vec![0.0f64; columns];
            for (i, &u_ik) in u_k.iter().enumerate() {
                for (v, &m_ij) in v_k.iter_mut().zip(row(i)) {
                    *v += m_ij * u_ik;
                }
            }
            row_factors.push(u_k.iter().map(|&u| (sigma * u) as f32).collect());
            column_factors.push(v_k.iter().map(|&v| (v / sigma) as f32).collect());
        }
        SeparableBrdf {
            parameterization: table.parameterization(),
            resolution: table.resolution(),
            row_factors,
            column_factors,
            singular_values,
        }
    }
    // ANCHOR_END: factorize

    /// Every singular value `σ₀ ≥ σ₁ ≥ ...` of the table's matrix (all `r₀`,
    /// not only the kept ones): the error of keeping `K` terms is
    /// `√(Σ_{k≥K} σ_k²)` in the Frobenius norm over the table's nodes.
    pub fn singular_values(&self) -> &[f64] {
        &self.singular_values
    }

    /// The number of terms kept.
    pub fn terms(&self) -> usize {
        self.row_factors.len()
    }

    /// The number of stored values: `K · (r₀ + r₁·r₂)` (against `r₀·r₁·r₂` for the table).
    pub fn coefficient_count(&self) -> usize {
        self.terms() * (self.resolution[0] + self.resolution[1] * self.resolution[2])
    }

    /// The sum of the kept terms at table coordinates `u`: the approximate
    /// `f·cos θ_l·cos θ_v`, before the clamp at 0 that [`Brdf::eval`] applies
    /// (it can be negative).
    pub fn sum_of_terms(&self, u: [f32; 3]) -> f32 {
        let [r0, r1, r2] = self.resolution;
        let (i0, t0) = grid_cell(u[0], r0);
        let (i1, t1) = grid_cell(u[1], r1);
        let (i2, t2) = grid_cell(u[2], r2);
        let lerp = |a: f32, b: f32, t: f32| a + t * (b - a);
        self.row_factors
            .iter()
            .zip(&self.column_factors)
            .map(|(g, h)| {
                let at = |a: usize, b: usize| h[(i1 + a) * r2 + i2 + b];
                let h_value = lerp(
                    lerp(at(0, 0), at(0, 1), t2),
                    lerp(at(1, 0), at(1, 1), t2),
                    t1,
                );
                lerp(g[i0], g[i0 + 1], t0) * h_value
            })
            .sum()
    }

    /// The rank-`K` matrix's value at node `(i₀, i₁, i₂)`, unclamped: the
    /// approximate `f·cos θ_l·cos θ_v` there (the Eckart-Young test compares
    /// it with the table's).
    pub fn node_value(&self, node: [usize; 3]) -> f64 {
        let column = node[1] * self.resolution[2] + node[2];
        self.row_factors
            .iter()
            .zip(&self.column_factors)
            .map(|(g, h)| f64::from(g[node[0]]) * f64::from(h[column]))
            .sum()
    }
}

impl Brdf for SeparableBrdf {
    fn eval(&self, normal: Vec3, to_light: Vec3, to_viewer: Vec3) -> f32 {
        let Some(u) = self
            .parameterization
            .coordinates_above_horizon(normal, to_light, to_viewer)
        else {
            return 0.0;
        };
        let cosines = normal.dot(to_light) * normal.dot(to_viewer);
        (self.sum_of_terms(u) / cosines).max(0.0)
    }
}

/// `cos θ_l · cos θ_v` of the directions of node `index` of a table, or 0 below the horizon.
fn node_cosines(parameterization: Parameterization, resolution: [usize; 3], index: usize) -> f64 {
    let [_, r1, r2] = resolution;
    let node = [index / (r1 * r2), index / r2 % r1, index % r2];
    let u = [0, 1, 2].map(|axis| node[axis] as f32 / (resolution[axis] - 1) as f32);
    let (l, v) = parameterization.directions(u);
    f64::from(l.z.max(0.0)) * f64::from(v.z.max(0.0))
}

/// The eigenvalues (descending) and unit eigenvectors (one per row of the
/// second vector, in the same order) of the symmetric `n × n` matrix `a`
/// (row-major), by cyclic Jacobi rotations.
///
/// Each rotation zeroes one off-diagonal pair (Numerical Recipes' form,
/// `t = sgn θ/(|θ| + √(θ² + 1))`, `θ = (a_qq − a_pp)/(2 a_pq)`); sweeps stop
/// when the off-diagonal part is below `1e-22` of the whole (at most 50).
fn symmetric_eigen(mut a: Vec<f64>, n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut v = vec![0.0; n * n];
    for i in 0..n {
        v[i * n + i] = 1.0;
    }
    let total: f64 = a.iter().map(|x| x * x).sum();
    for _sweep in 0..50 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i * n + j] * a[i * n + j])
            .sum();
        if off <= 1e-22 * total {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let a_pq = a[p * n + q];
                if a_pq == 0.0 {
                    continue;
                }
                let theta = (a[q * n + q] - a[p * n + p]) / (2.0 * a_pq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let (a_kp, a_kq) = (a[k * n + p], a[k * n + q]);
                    a[k * n + p] = c * a_kp - s * a_kq;
                    a[k * n + q] = s * a_kp + c * a_kq;
                }
                for k in 0..n {
                    let (a_pk, a_qk) = (a[p * n + k], a[q * n + k]);
                    a[p * n + k] = c * a_pk - s * a_qk;
                    a[q * n + k] = s * a_pk + c * a_qk;
                }
                for k in 0..n {
                    let (v_kp, v_kq) = (v[k * n + p], v[k * n + q]);
                    v[k * n + p] = c * v_kp - s * v_kq;
                    v[k * n + q] = s * v_kp + c * v_kq;
                }
            }
        }
    }
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| a[j * n + j].total_cmp(&a[i * n + i]));
    let eigenvalues = order.iter().map(|&i| a[i * n + i]).collect();
    let eigenvectors = order
        .iter()
        .flat_map(|&i| (0..n).map(move |k| (k, i)))
        .map(|(k, i)| v[k * n + i])
        .collect();
    (eigenvalues, eigenvectors)
}
