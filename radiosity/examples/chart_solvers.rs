//! Chart 5.5.2: how fast the radiosity solvers of 5.5 bring the Cornell box's residual down.
//!
//! The Cornell box of `shared/scenes/cornell_box.json` (`CornellBox`) is
//! cut into patches of `PATCH_SIZE_MM` (a few thousand), its form factors
//! are estimated once by ray shooting (`Method::Rays`, the blocks occlude)
//! and that time is reported on its own. Then the crate's solvers, as
//! values stepped one sweep or one shot at a time, start from B = E on the
//! same RGB system (I − P F) B = E (5.23), one `RadiositySystem` whose F is
//! shared by the three channels:
//!
//! - `jacobi`: `Jacobi` sweeps, `B_i ← E_i + ρ_i Σ_j F_ij B_j` with the old B;
//! - `gauss_seidel`: `GaussSeidel`, the same with each new B_j used at once;
//! - `progressive`: `ProgressiveRefinement`, shooting the patch with the
//!   most unshot power, the residual of the radiosities shot so far;
//! - `progressive_ambient`: the same shots, the residual of the *displayed*
//!   values B_i + ρ_i · ambient (Cohen et al.'s ambient term).
//!
//! Two relative residuals, r = E − (I − P F) B, are drawn, each in a panel:
//! the largest patch residual ‖r‖_∞ / ‖E‖_∞ (the crate's norm, over
//! patches and channels, divided by the lamp's exitance) and the
//! power-weighted Σ_i A_i |r_i|₁ / Σ_i A_i |E_i|₁ (the fraction of the
//! emitted power not yet balanced, much stricter here, since the lamp is
//! tiny and bright). The param is the sweep or shot index.
//!
//! **Timing.** The clock runs only inside `step()` (and, for
//! `progressive_ambient`, the ambient term that display needs). The
//! residual costs n², as much as a whole sweep, so it is computed with the
//! clock stopped, after every sweep and at sampled shots: that the solvers
//! compute it only when asked is what makes this chart possible. A shot
//! reads a column of F, which `ProgressiveRefinement` copies out the first
//! time its patch shoots; those copies are in the shots' time.
//!
//! What to look for: the target of issue 7, 1 % residual in under a second,
//! and progressive refinement with the ambient term getting there before
//! Gauss-Seidel, whose first sweep alone costs n² operations, while one shot
//! of the lamp costs n.
//!
//! `hierarchical` is `crate::hierarchical` on the box's quads (F_ε =
//! `HIERARCHICAL_F_EPS`, A_ε = the patches' area, shadow rays for
//! visibility): its build, which computes the links' form factors, is
//! reported beside the matrix's, its sweeps are timed, and its leaves'
//! radiosities sampled at the chart's patch centres give its residuals on
//! the same system. Those level off where its solution, which is not the
//! discrete solution of *this* matrix (other elements, other form factors,
//! patches cut by a block's footprint), differs from it: its error is that
//! of a different discretisation, not of the iteration. Its cost is its link
//! count against the n² entries of the matrix.
//!
//! Times depend on the machine and its load; the residuals do not.
//!
//! `cargo run --release -p radiosity --example chart_solvers` writes
//! `out/radiosity/chart_solvers.svg` and `out/radiosity/chart_solvers.csv`
//! (columns `method,param,error,seconds`: `error` is the largest-patch
//! residual for the methods named above and the power-weighted one for the
//! same names with `_power` appended; `seconds` is solver time so far).

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&radiosity::figures::chart_solvers::FIGURE)
}
