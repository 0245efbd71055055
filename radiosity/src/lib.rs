//! # Section 5.5: radiosity
//!
//! Not written yet (issue #7). This crate will hold what the section covers:
//! patches with reflectance and emission (Eq. 5.19), form factors (analytic,
//! hemicube, ray-sampled), the linear system (Eqs. 5.19-5.23) and its solvers
//! (Jacobi, Gauss-Seidel, progressive refinement), and the Cornell box.
