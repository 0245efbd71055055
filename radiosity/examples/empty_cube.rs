//! Extra 5.5.1: the empty unit cube of `shared/bench/radiosity.md`, the section's exact test
//! scene, solved directly and by Jacobi, Gauss-Seidel and progressive refinement, with exact,
//! hemicube and ray-sampled form factors.
//!
//! Every face of [0,1]³ is cut into n × n patches facing inward, all with
//! reflectance ρ; y is up, and the ceiling (y = 1) emits E = 1 over its
//! centre square [1/4, 3/4]² (`empty_cube`). With the exact form factors
//! (the general-rectangle closed forms) the direct solution is exact, and
//! its mean is E_mean/(1 − ρ) = 1/(24 (1 − ρ)). The module also holds the
//! scene for the tests, the bench and exercise 16.
//!
//! The figure writes `empty_cube.txt`, three runs:
//!
//! 1. n = 1, ρ = 0.5: the augmented matrix [I − PF | E] of Eq. (5.23),
//!    rows floor, ceiling, walls x = 0, x = 1, z = 0, z = 1.
//! 2. n = 4 (96 patches), ρ = 0.75: first the exact solution,
//!    `mean_B=<x> mean_floor=<x> mean_wall_x0=<x> min_ceiling=<x> max_B=<x>`
//!    (means over patches, which all have the same area; `wall_x0` is the
//!    wall x = 0), then the sweeps (and shots) each iterative solver needs
//!    to bring the residual ‖E − (I − PF)B‖_∞ to 10⁻⁶. Then the same with
//!    form factors from the centre hemicube (N = 64), from 4 × 4 hemicubes
//!    over each patch (N = 64) and from 4096 rays per patch, each with its
//!    closure error (max_i |Σ_j F_ij − 1|) and its solution's error against
//!    the exact one.
//! 3. n = 4, ρ = 0.999: the hemicube at N = 16, whose rows sum above 1, is
//!    refused (`SolveError::RowGain`); with the exact form factors Jacobi
//!    runs out of sweeps where Gauss-Seidel converges.
//!
//! What to look for: mean_B = 1/(24 (1 − ρ)) to every digit; Gauss-Seidel
//! needs about half of Jacobi's sweeps; the centre hemicube's rows close
//! to 10⁻⁴ and still its solution is off by several per cent, because the
//! centre stands for patches that touch along the cube's edges, and the
//! hemicubes over the patch bring that error down.
//!
//! `cargo run --release -p radiosity --example empty_cube` writes
//! `out/radiosity/empty_cube.txt`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&radiosity::figures::empty_cube::FIGURE)
}
