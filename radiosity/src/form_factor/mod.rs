//! Form factors F_ij (Section 5.5.1): what fraction of the light leaving patch i arrives at patch j.
//!
//! ```text
//! F_ij = (1/A_i) ∫_{A_i} ∫_{A_j} cos θ_i cos θ_j / (π r²) · V(x, y) dA_j dA_i
//! ```
//!
//! Three ways to compute them, one against the other:
//!
//! - [`analytic`]: the closed forms (rectangles, disks, Lambert's polygon
//!   formula), exact, for scenes without occluders;
//! - [`hemicube`]: five faces rendered with `shading`'s z-buffer around a
//!   point of the patch, patch ids as pixels, summed with delta form
//!   factors: at the patch centre (the chapter's method, which converges to
//!   the centre's form factor, not the patch's), or at `k × k` points over
//!   the patch, averaged (which converges to F_ij);
//! - [`rays`]: cosine-distributed rays from stratified points on the patch,
//!   visibility from `raytrace`'s BVH; and a point-pair estimate, safe only
//!   for patches well apart.
//!
//! [`form_factor_matrix`] builds the whole matrix by any of them. Every
//! method must satisfy the identities of `shared/bench/radiosity.md`:
//! reciprocity `A_i F_ij = A_j F_ji`, closure `Σ_j F_ij = 1` in a closed
//! scene, `F_ii = 0` for planar patches; `tests/form_factors.rs` checks them.

pub mod analytic;
pub mod hemicube;
pub mod rays;

use crate::patch::Patch;
use rayon::prelude::*;

/// A dense `n × n` matrix of form factors, row-major: row `i` holds F_ij for every `j`.
#[derive(Clone, Debug, PartialEq)]
pub struct FormFactors {
    n: usize,
    values: Vec<f64>,
}

impl FormFactors {
    /// The `n × n` matrix of zeros.
    pub fn zeros(n: usize) -> FormFactors {
        FormFactors {
            n,
            values: vec![0.0; n * n],
        }
    }

    /// The matrix from its rows.
    ///
    /// # Panics
    /// If a row's length is not the number of rows.
    pub fn from_rows(rows: Vec<Vec<f64>>) -> FormFactors {
        let n = rows.len();
        assert!(rows.iter().all(|r| r.len() == n), "rows must be n long");
        FormFactors {
            n,
            values: rows.concat(),
        }
    }

    /// The number of patches n.
    pub fn n(&self) -> usize {
        self.n
    }

    /// F_ij.
    ///
    /// ```
    /// use radiosity::form_factor::FormFactors;
    /// let f = FormFactors::from_rows(vec![vec![0.0, 1.0], vec![0.5, 0.5]]);
    /// assert_eq!(f.get(1, 0), 0.5);
    /// ```
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.values[i * self.n + j]
    }

    /// Sets F_ij.
    pub fn set(&mut self, i: usize, j: usize, value: f64) {
        self.values[i * self.n + j] = value;
    }

    /// Row `i`: F_ij for every `j`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.values[i * self.n..(i + 1) * self.n]
    }

    /// `Σ_j F_ij`: 1 for every row of a closed scene.
    pub fn row_sum(&self, i: usize) -> f64 {
        self.row(i).iter().sum()
    }

    /// All values, row after row.
    pub fn as_slice(&self) -> &[f64] {
        &self.values
    }
}

/// How [`form_factor_matrix`] computes the form factors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Method {
    /// The closed form for axis-aligned rectangles ([`analytic::rectangles`]):
    /// exact, but every patch must be an axis-aligned rectangle and nothing
    /// may occlude (e.g. the empty cube).
    Analytic,
    /// A hemicube of `resolution × resolution` pixels on its top face at each
    /// patch centre ([`hemicube::Hemicube::patch_row`]): the chapter's
    /// method, which converges to the form factor from the centre, not
    /// from the patch (see `tests/form_factors.rs`).
    Hemicube {
        /// N: pixels along a side of the top face.
        resolution: u32,
    },
    /// `k × k` hemicubes placed over each patch, their delta form factors
    /// averaged ([`hemicube::Hemicube::patch_row_k`]): converges to F_ij as k
    /// and N grow, for k² times the cost.
    HemicubeK {
        /// N: pixels along a side of each hemicube's top face.
        resolution: u32,
        /// k: points along each side of the patch.
        k: u32,
    },
    /// Cosine-distributed rays from stratified points on each patch,
    /// visibility by a BVH ([`rays::RayScene`]).
    Rays {
        /// Rays shot from each patch.
        rays_per_patch: u32,
        /// Seed of the random numbers; the matrix is the same for the same seed.
        seed: u64,
    },
}

/// The form-factor matrix F_ij of `patches` by `method`.
///
/// Row `i` is computed from patch `i` (for the hemicube and the rays the
/// rows are independent estimates, so reciprocity holds only within their
/// error). Rows are computed in parallel; the result does not depend on the
/// number of threads.
///
/// # Panics
/// With [`Method::Analytic`], if a patch is not an axis-aligned rectangle.
///
/// ```
/// use radiosity::form_factor::{form_factor_matrix, Method};
/// use radiosity::patch::Patch;
/// use glam::DVec3;
/// let q = |v: [DVec3; 4]| Patch::new(v.to_vec(), DVec3::ZERO, DVec3::ZERO);
/// // Two unit squares facing each other at distance 1.
/// let floor = q([DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y]);
/// let ceiling = q([DVec3::Z, DVec3::new(0.0, 1.0, 1.0), DVec3::ONE, DVec3::new(1.0, 0.0, 1.0)]);
/// let f = form_factor_matrix(&[floor, ceiling], Method::Analytic);
/// assert!((f.get(0, 1) - 0.199825).abs() < 1e-6);
/// assert_eq!(f.get(0, 0), 0.0);
/// ```
pub fn form_factor_matrix(patches: &[Patch], method: Method) -> FormFactors {
    let n = patches.len();
    let rows: Vec<Vec<f64>> = match method {
        Method::Analytic => {
            let rectangles: Vec<analytic::AxisRectangle> = patches
                .iter()
                .map(|p| {
                    analytic::AxisRectangle::from_patch(p)
                        .expect("Method::Analytic needs axis-aligned rectangles")
                })
                .collect();
            (0..n)
                .into_par_iter()
                .map(|i| {
                    (0..n)
                        .map(|j| {
                            if i == j {
                                0.0
                            } else {
                                analytic::axis_rectangles(&rectangles[i], &rectangles[j])
                            }
                        })
                        .collect()
                })
                .collect()
        }
        Method::Hemicube { resolution } => {
            let hemicube = hemicube::Hemicube::new(resolution);
            (0..n)
                .into_par_iter()
                .map(|i| hemicube.patch_row(patches, i))
                .collect()
        }
        Method::HemicubeK { resolution, k } => {
            let hemicube = hemicube::Hemicube::new(resolution);
            (0..n)
                .into_par_iter()
                .map(|i| hemicube.patch_row_k(patches, i, k))
                .collect()
        }
        Method::Rays {
            rays_per_patch,
            seed,
        } => {
            let scene = rays::RayScene::new(patches);
            (0..n)
                .into_par_iter()
                .map(|i| scene.shoot_row(i, rays_per_patch, seed))
                .collect()
        }
    };
    FormFactors::from_rows(rows)
}
