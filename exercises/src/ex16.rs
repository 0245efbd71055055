//! # Exercise 16: the principle of radiosity
//!
//! **The question** (习题 16). Explain in a few sentences the idea of the
//! radiosity method, and derive the system of equations it solves for a
//! scene of ideal diffuse surfaces, Eqs. (5.19)-(5.23): from the balance of
//! light of one patch to one linear system for all of them. Then solve it
//! for a closed box with a coloured wall ([`closed_box`]) two ways
//! ([`solve_rgb`]), and check the solution against the balance of every
//! patch and against the closed scene's energy.
//!
//! **The answer.**
// ANSWER: ex16
//!
//! **The principle.** Radiosity follows the light that *diffuse* surfaces
//! pass to each other, the colour bleeding and soft indirect light that a
//! Whitted ray tracer misses. Three simplifications make it a finite
//! problem:
//!
//! 1. every surface is an ideal diffuse (Lambertian) reflector or emitter,
//!    so the light leaving a point is the same in every direction and can be
//!    described by one number per colour, the *radiosity* B (power leaving
//!    per unit area);
//! 2. the scene is cut into patches small enough that B, the emission E and
//!    the reflectance ρ are constant over each one;
//! 3. the geometry of the exchange between two patches is captured once and
//!    for all by the *form factor* F_ij, the fraction of the light leaving
//!    patch i that arrives at patch j:
//!    `F_ij = (1/A_i) ∫_{A_i} ∫_{A_j} cos θ_i cos θ_j / (π r²) · V dA_j dA_i`.
//!
//! The solution does not depend on the viewer: once B is known, any view is
//! a rasterization of the patches (with their radiosities interpolated at
//! the vertices for Gouraud shading).
//!
//! **The derivation, step by step.**
//!
//! 1. *Energy balance of patch i* (5.19). The light leaving a unit of its
//!    area is what it emits plus the fraction ρ_i it reflects of the light
//!    H_i arriving on a unit of its area: `B_i = E_i + ρ_i H_i`.
//! 2. *What arrives* (5.20). Patch j sends out B_j A_j, of which the
//!    fraction F_ji reaches patch i; per unit of patch i's area:
//!    `H_i = Σ_{j≠i} F_ji B_j A_j / A_i`.
//! 3. *Reciprocity* (5.21). In the definition of F the integrand is
//!    symmetric in i and j; only the factor 1/A_i in front differs, so
//!    `A_i F_ij = A_j F_ji` (see `radiosity/tests/form_factors.rs`), and
//!    (5.20) becomes (5.21), `H_i = Σ_j F_ij B_j`: what patch i *gathers*
//!    through its own row of form factors. (F_ii = 0 for a flat patch, which cannot see
//!    itself.)
//! 4. *Substitute* (5.22). Putting (5.21) into (5.19):
//!    `B_i = E_i + ρ_i Σ_j F_ij B_j`, one linear equation per patch. Move the
//!    unknowns to the left, `B_i − ρ_i Σ_j F_ij B_j = E_i`, that is, for n
//!    patches,
//!
//!    ```text
//!    | 1 − ρ_1 F_11    −ρ_1 F_12   …    −ρ_1 F_1n | | B_1 |   | E_1 |
//!    |  −ρ_2 F_21    1 − ρ_2 F_22  …    −ρ_2 F_2n | | B_2 | = | E_2 |
//!    |      …             …        …        …     | |  …  |   |  …  |
//!    |  −ρ_n F_n1     −ρ_n F_n2    …  1 − ρ_n F_nn| | B_n |   | E_n |
//!    ```
//! 5. *Matrix form (5.23).* With P = diag(ρ_1, …, ρ_n): `(I − P F) B = E`,
//!    one such system per colour channel (they share F and differ in P and
//!    E). The matrix is strictly diagonally dominant when every ρ_i < 1 and
//!    the rows of F sum to at most 1 (closure: Σ_j F_ij = 1 in a closed
//!    scene), so it is invertible, and B = Σ_k (P F)^k E is the series of
//!    bounces: emission, one bounce, two bounces, …
//!
//! **Solving it.** [`radiosity::system::RadiositySystem`] holds (5.23) with
//! F stored once for the three colour channels (they share F and differ in
//! P and E); [`radiosity::system::RadiositySystem::solve_direct`]
//! eliminates (n³/3 operations); Jacobi sweeps add one bounce each,
//! Gauss-Seidel uses new values at once ([`radiosity::solve`]); progressive
//! refinement *shoots* the patch with the most unshot power instead of
//! gathering, so the first picture comes after a few shots
//! ([`radiosity::progressive`]). Each iterative solver is a value you can
//! step one sweep (or shot) at a time and ask for its residual.
//!
//! **A check that needs no form factor.** Multiply step 3 by A_i, sum over
//! i and use reciprocity and closure: in a closed scene with one
//! reflectance ρ everywhere, `Σ_i A_i B_i = Σ_i A_i E_i / (1 − ρ)`
//! (`shared/bench/radiosity.md`). The tests below check it.
//!
//! **The answer**, as code: [`closed_box`] builds the empty unit cube of
//! `shared/bench/radiosity.md` with a coloured wall, and [`solve_rgb`]
//! solves its one RGB system by the matrix and by progressive refinement.
// ANSWER_END: ex16
//!
//! ## Activity
//!
//! - Make the wall x = 0 red in [`closed_box`] and look at the floor's red
//!   channel next to it: colour bleeding.
//! - Raise ρ towards 1 and count the shots progressive refinement needs.
//!
//! ## See also
//!
//! [`radiosity::system`], [`radiosity::solve`], [`radiosity::progressive`],
//! [`radiosity::form_factor`], and the figure [`radiosity::figures::empty_cube`]
//! (`cargo run --release -p radiosity --example empty_cube`).

use glam::DVec3;
use radiosity::Patch;
use radiosity::figures::empty_cube::{CubeFace, empty_cube};
use radiosity::form_factor::{Method, form_factor_matrix};
use radiosity::progressive::progressive_refinement;
use radiosity::solve::{SolveError, SolveOptions};
use radiosity::system::RadiositySystem;

/// The empty unit cube with `n × n` patches per face (y up, the ceiling's centre square
/// emitting 1), reflectance `rho` everywhere except the wall x = 0, which has `wall`.
pub fn closed_box(n: usize, rho: f64, wall: DVec3) -> Vec<Patch> {
    let mut patches = empty_cube(n, rho);
    for p in &mut patches[CubeFace::WallX0.patches(n)] {
        p.reflectance = wall;
    }
    patches
}

/// The radiosities of a scene, solved two ways.
#[derive(Clone, Debug, PartialEq)]
pub struct RadiositySolutions {
    /// B per patch (RGB) by Gaussian elimination of (I − P F) B = E.
    pub direct: Vec<DVec3>,
    /// B per patch (RGB) by progressive refinement.
    pub progressive: Vec<DVec3>,
    /// The shots progressive refinement needed (each shoots all three channels).
    pub shots: usize,
}

/// Solves the radiosity system of axis-aligned rectangular `patches` (exact form factors),
/// all three RGB channels in one system, directly and by progressive refinement down to the
/// residual `tolerance`.
///
/// # Errors
/// A [`SolveError`] if the system cannot be solved (e.g. a reflectance ≥ 1 in any channel).
///
/// # Panics
/// If a patch is not an axis-aligned rectangle.
pub fn solve_rgb(patches: &[Patch], tolerance: f64) -> Result<RadiositySolutions, SolveError> {
    // ANSWER: ex16
    let system =
        RadiositySystem::from_patches(patches, form_factor_matrix(patches, Method::Analytic));
    let options = SolveOptions {
        tolerance,
        ..SolveOptions::default()
    };
    let direct = system.solve_direct()?;
    let progressive = progressive_refinement(&system, &options)?;
    Ok(RadiositySolutions {
        direct,
        shots: progressive.shots.len(),
        progressive: progressive.radiosity,
    })
    // ANSWER_END: ex16
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_matrix_and_progressive_refinement_agree_on_a_closed_box() {
        let red = DVec3::new(0.8, 0.1, 0.1);
        let patches = closed_box(2, 0.6, red);
        let s = solve_rgb(&patches, 1e-9).unwrap();
        for (d, p) in s.direct.iter().zip(&s.progressive) {
            // Residual 1e-9 means an error of at most 1e-9 / (1 − max ρ) = 5e-9.
            assert!((*d - *p).abs().max_element() < 5e-9, "{d} vs {p}");
        }
        assert!(s.shots > 3 * patches.len());
    }

    #[test]
    fn the_direct_solution_satisfies_every_patch_balance() {
        let patches = closed_box(2, 0.6, DVec3::new(0.8, 0.1, 0.1));
        let f = form_factor_matrix(&patches, Method::Analytic);
        let s = solve_rgb(&patches, 1e-6).unwrap();
        for (i, p) in patches.iter().enumerate() {
            let gathered: DVec3 = (0..patches.len()).map(|j| f.get(i, j) * s.direct[j]).sum();
            let balance = p.emission + p.reflectance * gathered;
            assert!((s.direct[i] - balance).abs().max_element() < 1e-14);
        }
    }

    #[test]
    fn the_red_wall_bleeds_red_onto_the_floor_next_to_it() {
        let n = 4;
        let patches = closed_box(n, 0.6, DVec3::new(0.8, 0.1, 0.1));
        let b = solve_rgb(&patches, 1e-6).unwrap().direct;
        // The floor's first patch is its corner at x = 0 (z = 0), its last the corner at x = 1.
        let floor = CubeFace::Floor.patches(n);
        let near = b[floor.start];
        let far = b[floor.end - 1];
        assert!(near.x > near.y, "red dominates near the red wall: {near}");
        assert!(near.x / near.y > far.x / far.y);
    }

    #[test]
    fn the_energy_identity_holds_in_a_grey_closed_box() {
        for rho in [0.5, 0.75, 0.95] {
            let patches = closed_box(2, rho, DVec3::splat(rho));
            let s = solve_rgb(&patches, 1e-9).unwrap();
            let emitted: f64 = patches.iter().map(|p| p.area() * p.emission.x).sum();
            for b in [&s.direct, &s.progressive] {
                let total: f64 = patches.iter().zip(b).map(|(p, b)| p.area() * b.x).sum();
                let expected = emitted / (1.0 - rho);
                assert!(
                    (total - expected).abs() < 1e-7 * expected,
                    "{total} vs {expected}"
                );
            }
        }
    }

    #[test]
    fn a_reflectance_of_one_cannot_be_solved() {
        let patches = closed_box(1, 0.5, DVec3::new(1.0, 0.5, 0.5));
        assert_eq!(
            solve_rgb(&patches, 1e-6),
            Err(SolveError::Reflectance { patch: 2, rho: 1.0 })
        );
    }
}
