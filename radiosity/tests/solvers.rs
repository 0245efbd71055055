//! The radiosity solvers (Eqs. 5.19-5.23) against the direct solution, on hand-made closed
//! scenes and on the empty cube of `shared/bench/radiosity.md`.

use glam::DVec3;
use radiosity::figures::empty_cube::{CubeFace, empty_cube};
use radiosity::form_factor::{FormFactors, Method, form_factor_matrix};
use radiosity::progressive::{ProgressiveRefinement, progressive_refinement};
use radiosity::solve::{
    GaussSeidel, IterativeSolver, Jacobi, SolveError, SolveOptions, gauss_seidel, jacobi,
};
use radiosity::system::RadiositySystem;

/// Two concentric spheres: inner of area 1, outer of area 4, the inner one glowing.
/// F_12 = 1, F_21 = A1/A2 = 1/4, F_22 = 1 − A1/A2 = 3/4.
fn spheres(rho: f64) -> RadiositySystem {
    RadiositySystem::new(
        FormFactors::from_rows(vec![vec![0.0, 1.0], vec![0.25, 0.75]]),
        vec![rho, rho],
        vec![1.0, 0.0],
        vec![1.0, 4.0],
    )
}

/// Four patches: the two concentric spheres, each cut into halves (areas 1, 1, 4, 4).
/// The form factors are made by hand to satisfy reciprocity and closure: an inner half sends
/// half its light to each outer half; an outer half sends 1/8 to each inner half and 3/8 to
/// each outer half.
fn four_patch_form_factors() -> FormFactors {
    FormFactors::from_rows(vec![
        vec![0.0, 0.0, 0.5, 0.5],
        vec![0.0, 0.0, 0.5, 0.5],
        vec![0.125, 0.125, 0.375, 0.375],
        vec![0.125, 0.125, 0.375, 0.375],
    ])
}

/// A form-factor matrix scaled by `factor` (rows summing to `factor` in a closed scene).
fn scaled(f: &FormFactors, factor: f64) -> FormFactors {
    FormFactors::from_rows(
        (0..f.n())
            .map(|i| f.row(i).iter().map(|x| x * factor).collect())
            .collect(),
    )
}

/// The four-patch scene with one reflectance for all.
fn four_patches(rho: f64) -> RadiositySystem {
    RadiositySystem::new(
        four_patch_form_factors(),
        vec![rho; 4],
        vec![2.0, 0.0, 0.0, 0.5],
        vec![1.0, 1.0, 4.0, 4.0],
    )
}

/// The four-patch scene with a different reflectance per patch.
fn four_coloured_patches() -> RadiositySystem {
    RadiositySystem::new(
        four_patch_form_factors(),
        vec![0.2, 0.9, 0.6, 0.4],
        vec![2.0, 0.0, 0.0, 0.5],
        vec![1.0, 1.0, 4.0, 4.0],
    )
}

/// The empty cube with n × n patches per face, exact form factors, one channel.
fn cube(n: usize, rho: f64) -> RadiositySystem {
    let patches = empty_cube(n, rho);
    let f = form_factor_matrix(&patches, Method::Analytic);
    RadiositySystem::from_patches_channel(&patches, f, 0)
}

/// The largest difference between two vectors.
fn max_difference(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0, |m, (x, y)| f64::max(m, (x - y).abs()))
}

/// Σ_i A_i x_i.
fn area_weighted_sum(system: &RadiositySystem, x: &[f64]) -> f64 {
    system.area().iter().zip(x).map(|(a, x)| a * x).sum()
}

#[test]
fn the_concentric_spheres_have_the_closed_form_solution() {
    // B_1 = 1 + ρ B_2 and B_2 = ρ (B_1 + 3 B_2)/4 give B_2 = ρ/(4 − 3ρ − ρ²) · … ; check ρ = 1/2:
    // B_2 = (1/2)(B_1 + 3 B_2)/4 → 5 B_2 = B_1, B_1 = 1 + B_2/2 → B_1 = 10/9, B_2 = 2/9.
    let b = spheres(0.5).solve_direct().unwrap();
    assert!(max_difference(&b, &[10.0 / 9.0, 2.0 / 9.0]) < 1e-15);
}

#[test]
fn the_direct_solution_satisfies_the_system() {
    for system in [four_patches(0.7), four_coloured_patches(), cube(2, 0.9)] {
        let b = system.solve_direct().unwrap();
        assert!(
            system.residual(&b) < 1e-14,
            "residual {}",
            system.residual(&b)
        );
    }
}

#[test]
fn the_printed_matrix_is_the_identity_minus_rho_times_f_beside_e() {
    let text = four_patches(0.8).to_string();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 4);
    assert_eq!(lines[0], " 1.0000  0.0000 -0.4000 -0.4000 | 2.0000");
    assert_eq!(lines[3], "-0.1000 -0.1000 -0.3000  0.7000 | 0.5000");
}

#[test]
fn jacobi_and_gauss_seidel_converge_to_the_direct_solution() {
    let options = SolveOptions {
        tolerance: 1e-12,
        ..SolveOptions::default()
    };
    for system in [
        spheres(0.9),
        four_patches(0.7),
        four_coloured_patches(),
        cube(2, 0.75),
    ] {
        let exact = system.solve_direct().unwrap();
        for solution in [
            jacobi(&system, &options).unwrap(),
            gauss_seidel(&system, &options).unwrap(),
        ] {
            assert!(*solution.residuals.last().unwrap() <= 1e-12);
            // ‖B − B*‖_∞ ≤ ‖(I − PF)⁻¹‖_∞ · residual ≤ residual / (1 − max ρ).
            assert!(max_difference(&solution.radiosity, &exact) < 1e-10);
        }
    }
}

#[test]
fn the_jacobi_residual_is_reported_after_every_sweep_and_never_grows() {
    let system = four_coloured_patches();
    let solution = jacobi(&system, &SolveOptions::default()).unwrap();
    assert!(solution.sweeps() > 5);
    assert_eq!(solution.residuals.len(), solution.sweeps());
    assert!(solution.residuals.windows(2).all(|w| w[1] <= w[0]));
    assert_eq!(
        *solution.residuals.last().unwrap(),
        system.residual(&solution.radiosity)
    );
}

#[test]
fn gauss_seidel_needs_about_half_the_sweeps_of_jacobi_on_the_cube() {
    let (rho, tolerance) = (0.75, 1e-6);
    let system = cube(4, rho);
    let options = SolveOptions {
        tolerance,
        ..SolveOptions::default()
    };
    let jacobi_solution = jacobi(&system, &options).unwrap();
    let jacobi_sweeps = jacobi_solution.sweeps() as f64;
    let gauss_seidel_sweeps = gauss_seidel(&system, &options).unwrap().sweeps() as f64;
    // The spectral radius of ρF is exactly ρ (every row of F sums to 1): each Jacobi sweep
    // shrinks the residual by ρ in the end, so from the starting residual r_0 it needs about
    // ln(tol/r_0)/ln(ρ) sweeps (ln(tol)/ln(ρ) when r_0 is about 1).
    let residuals = &jacobi_solution.residuals;
    let last_ratio = residuals[residuals.len() - 1] / residuals[residuals.len() - 2];
    assert!(
        (last_ratio - rho).abs() < 1e-3,
        "residual ratio {last_ratio}"
    );
    let start = system.residual(system.emission());
    let predicted = (tolerance / start).ln() / rho.ln();
    assert!(
        (0.85 * predicted..=1.15 * predicted).contains(&jacobi_sweeps),
        "Jacobi took {jacobi_sweeps} sweeps, predicted {predicted:.1}"
    );
    let ratio = gauss_seidel_sweeps / jacobi_sweeps;
    assert!(
        (0.35..=0.65).contains(&ratio),
        "Gauss-Seidel {gauss_seidel_sweeps} against Jacobi {jacobi_sweeps} sweeps"
    );
}

#[test]
fn progressive_refinement_converges_to_the_matrix_solution() {
    let options = SolveOptions {
        tolerance: 1e-10,
        ..SolveOptions::default()
    };
    for system in [
        spheres(0.9),
        four_patches(0.7),
        four_coloured_patches(),
        cube(2, 0.75),
    ] {
        let exact = system.solve_direct().unwrap();
        let result = progressive_refinement(&system, &options).unwrap();
        assert!(result.shots.last().unwrap().residual <= 1e-10);
        assert!(max_difference(&result.radiosity, &exact) < 1e-8);
        // The ambient term has vanished with the unshot light.
        assert!(result.ambient.abs() < 1e-8, "ambient {}", result.ambient);
        assert!(max_difference(&result.display(&system), &exact) < 1e-8);
    }
}

#[test]
fn progressive_refinement_shoots_the_light_first_then_the_most_unshot_power() {
    let system = cube(4, 0.75);
    let result = progressive_refinement(&system, &SolveOptions::default()).unwrap();
    let ceiling = CubeFace::Ceiling.patches(4);
    // The four emitting patches of the ceiling shoot first.
    for shot in &result.shots[..4] {
        assert!(ceiling.contains(&shot.patch));
        assert_eq!(system.emission()[shot.patch], 1.0);
    }
    assert_ne!(result.shots[0].patch, result.shots[1].patch);
}

#[test]
fn with_the_ambient_term_the_displayed_mean_is_exact_after_every_shot() {
    // Closed scene, one ρ: Σ A (B + ρ·ambient) = Σ A E / (1 − ρ) whatever is still unshot,
    // while Σ A B without it falls short until the end.
    let rho = 0.75;
    let system = cube(4, rho);
    let exact_total = area_weighted_sum(&system, system.emission()) / (1.0 - rho);
    let mut shooter = ProgressiveRefinement::new(&system);
    for _ in 0..50 {
        shooter.step();
        let displayed = area_weighted_sum(&system, &shooter.display());
        assert!((displayed - exact_total).abs() < 1e-12);
        assert!(area_weighted_sum(&system, shooter.radiosity()) < exact_total - 1e-3);
    }
}

#[test]
fn progressive_refinement_reports_the_residual_after_every_shot_and_stops_at_its_limit() {
    let system = cube(2, 0.75);
    let options = SolveOptions {
        tolerance: 0.0,
        max_sweeps: 2,
        ..SolveOptions::default()
    };
    let error = progressive_refinement(&system, &options).unwrap_err();
    assert!(
        matches!(error, SolveError::NotConverged { sweeps: 48, .. }),
        "{error}"
    );
    // The whole solve is the stepped solver, with the residuals asked for after every shot.
    let result = progressive_refinement(&system, &SolveOptions::default()).unwrap();
    let mut shooter = ProgressiveRefinement::new(&system);
    for shot in &result.shots {
        assert_eq!(shooter.shoot(), shot.patch);
        assert_eq!(shooter.residual(), shot.residual);
        assert_eq!(shooter.residual_with_ambient(), shot.residual_with_ambient);
    }
    assert_eq!(shooter.radiosity(), &result.radiosity[..]);
}

#[test]
fn the_energy_identity_holds_in_a_closed_environment_with_one_reflectance() {
    // Σ A_i B_i = Σ A_i E_i / (1 − ρ), from closure and reciprocity alone.
    for rho in [0.5, 0.75, 0.95] {
        for system in [spheres(rho), four_patches(rho), cube(4, rho)] {
            let b = system.solve_direct().unwrap();
            let expected = area_weighted_sum(&system, system.emission()) / (1.0 - rho);
            let total = area_weighted_sum(&system, &b);
            assert!(
                (total - expected).abs() < 1e-12 * expected,
                "{total} against {expected}"
            );
        }
    }
    // On the cube the mean emission is 1/24, so the mean radiosity is 1/(24 (1 − ρ)).
    let b = cube(4, 0.75).solve_direct().unwrap();
    let mean = b.iter().sum::<f64>() / b.len() as f64;
    assert!((mean - 1.0 / 6.0).abs() < 1e-12);
}

#[test]
fn a_reflectance_of_one_is_refused_with_a_clear_error() {
    for rho in [1.0, 1.2] {
        let system = four_patches(rho);
        let expected = SolveError::Reflectance { patch: 0, rho };
        let options = SolveOptions::default();
        assert_eq!(system.solve_direct(), Err(expected.clone()));
        assert_eq!(jacobi(&system, &options), Err(expected.clone()));
        assert_eq!(gauss_seidel(&system, &options), Err(expected.clone()));
        assert_eq!(progressive_refinement(&system, &options), Err(expected));
    }
    let message = jacobi(&four_patches(1.0), &SolveOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("reflectance 1") && message.contains("[0, 1)"),
        "{message}"
    );
}

#[test]
fn form_factor_rows_summing_above_one_with_rho_near_one_are_refused() {
    // A closed scene's F scaled by 1.01, ρ = 0.999: every row's gain is 1.00899.
    let f = scaled(&four_patch_form_factors(), 1.01);
    let system = RadiositySystem::new(
        f,
        vec![0.999; 4],
        vec![2.0, 0.0, 0.0, 0.5],
        vec![1.0, 1.0, 4.0, 4.0],
    );
    let options = SolveOptions::default();
    for error in [
        jacobi(&system, &options).unwrap_err(),
        gauss_seidel(&system, &options).unwrap_err(),
        progressive_refinement(&system, &options).unwrap_err(),
        system.solve_direct().unwrap_err(),
    ] {
        let SolveError::RowGain {
            patch,
            rho,
            row_sum,
        } = error
        else {
            panic!("expected a row-gain error, got {error}");
        };
        assert_eq!((patch, rho), (0, 0.999));
        assert!((row_sum - 1.01).abs() < 1e-12);
        assert!(error.to_string().contains("≥ 1"), "{error}");
    }
}

#[test]
fn without_the_check_a_diverging_iteration_is_caught_by_its_growing_residual() {
    let f = scaled(&four_patch_form_factors(), 1.01);
    let system = RadiositySystem::new(
        f,
        vec![0.999; 4],
        vec![2.0, 0.0, 0.0, 0.5],
        vec![1.0, 1.0, 4.0, 4.0],
    );
    let options = SolveOptions {
        check_rows: false,
        max_sweeps: 1_000_000,
        ..SolveOptions::default()
    };
    for error in [
        jacobi(&system, &options).unwrap_err(),
        gauss_seidel(&system, &options).unwrap_err(),
        progressive_refinement(&system, &options).unwrap_err(),
    ] {
        assert!(
            matches!(error, SolveError::Diverging { .. }),
            "expected divergence, got {error}"
        );
    }
}

#[test]
fn a_solver_gives_up_after_its_sweep_limit() {
    let options = SolveOptions {
        tolerance: 1e-12,
        max_sweeps: 3,
        ..SolveOptions::default()
    };
    let error = jacobi(&four_patches(0.9), &options).unwrap_err();
    let SolveError::NotConverged { sweeps, residual } = error else {
        panic!("expected NotConverged, got {error}");
    };
    assert_eq!(sweeps, 3);
    assert!(residual > 1e-12);
}

#[test]
fn hemicube_form_factors_at_n_16_with_rho_0_999_are_refused_because_their_rows_sum_above_one() {
    // Issue #7: the hemicube's delta form factors over-count at low resolution, and with
    // ρ = 0.999 a row's gain ρ Σ_j F_ij passes 1.
    let patches = empty_cube(4, 0.999);
    let f = form_factor_matrix(&patches, Method::Hemicube { resolution: 16 });
    let system = RadiositySystem::from_patches_channel(&patches, f, 0);
    let error = gauss_seidel(&system, &SolveOptions::default()).unwrap_err();
    let SolveError::RowGain { rho, row_sum, .. } = error else {
        panic!("expected a row-gain error, got {error}");
    };
    assert_eq!(rho, 0.999);
    assert!(rho * row_sum >= 1.0 && row_sum > 1.0);
}

// ---- Solvers as values: stepping, residuals on demand, one system for RGB ----

#[test]
fn the_whole_solves_are_their_solvers_stepped_until_the_residual_reaches_the_tolerance() {
    let system = cube(2, 0.75);
    let options = SolveOptions::default();
    let solution = jacobi(&system, &options).unwrap();
    let mut stepped = Jacobi::new(&system);
    for &residual in &solution.residuals {
        stepped.step();
        assert_eq!(stepped.residual(), residual);
    }
    assert_eq!(stepped.steps(), solution.sweeps());
    assert_eq!(stepped.radiosity(), &solution.radiosity[..]);
    let solution = gauss_seidel(&system, &options).unwrap();
    let mut stepped = GaussSeidel::new(&system);
    for _ in 0..solution.sweeps() {
        stepped.step();
    }
    assert_eq!(stepped.radiosity(), &solution.radiosity[..]);
    // One sweep short of the end, the residual is still above the tolerance.
    let mut short = GaussSeidel::new(&system);
    for _ in 1..solution.sweeps() {
        short.step();
    }
    assert!(short.residual() > options.tolerance);
}

#[test]
fn asking_for_the_residual_does_not_change_the_iteration() {
    let system = four_coloured_patches();
    let (mut asked, mut not_asked) = (GaussSeidel::new(&system), GaussSeidel::new(&system));
    let (mut shooter_asked, mut shooter) = (
        ProgressiveRefinement::new(&system),
        ProgressiveRefinement::new(&system),
    );
    for _ in 0..10 {
        asked.step();
        not_asked.step();
        let _ = asked.residual();
        shooter_asked.step();
        shooter.step();
        let _ = (
            shooter_asked.residual(),
            shooter_asked.residual_with_ambient(),
        );
    }
    assert_eq!(asked.radiosity(), not_asked.radiosity());
    assert_eq!(shooter_asked.radiosity(), shooter.radiosity());
    assert_eq!(shooter_asked.unshot(), shooter.unshot());
}

/// The four-patch scene with a different reflectance and emission per patch and per channel.
fn four_rgb_patches() -> RadiositySystem<DVec3> {
    RadiositySystem::new(
        four_patch_form_factors(),
        vec![
            DVec3::new(0.2, 0.5, 0.8),
            DVec3::new(0.9, 0.1, 0.3),
            DVec3::new(0.6, 0.6, 0.05),
            DVec3::new(0.4, 0.7, 0.95),
        ],
        vec![
            DVec3::new(2.0, 1.0, 0.5),
            DVec3::ZERO,
            DVec3::ZERO,
            DVec3::new(0.5, 0.0, 1.5),
        ],
        vec![1.0, 1.0, 4.0, 4.0],
    )
}

/// Channel `k` of an RGB system as a scalar system (F copied, which the RGB system avoids).
fn channel(system: &RadiositySystem<DVec3>, k: usize) -> RadiositySystem<f64> {
    RadiositySystem::new(
        system.form_factors().clone(),
        system.reflectance().iter().map(|r| r[k]).collect(),
        system.emission().iter().map(|e| e[k]).collect(),
        system.area().to_vec(),
    )
}

#[test]
fn one_rgb_system_gives_the_answers_of_its_three_channel_systems() {
    let rgb = four_rgb_patches();
    let options = SolveOptions {
        tolerance: 1e-12,
        ..SolveOptions::default()
    };
    let direct = rgb.solve_direct().unwrap();
    let mut jacobi_rgb = Jacobi::new(&rgb);
    let mut gauss_seidel_rgb = GaussSeidel::new(&rgb);
    for _ in 0..20 {
        jacobi_rgb.step();
        gauss_seidel_rgb.step();
    }
    let progressive = progressive_refinement(&rgb, &options).unwrap();
    for k in 0..3 {
        let system = channel(&rgb, k);
        // Every operation is componentwise and in the same order: the same numbers to the bit.
        let exact = system.solve_direct().unwrap();
        assert!(direct.iter().zip(&exact).all(|(b, x)| b[k] == *x));
        let (mut j, mut g) = (Jacobi::new(&system), GaussSeidel::new(&system));
        for _ in 0..20 {
            j.step();
            g.step();
        }
        assert!(
            jacobi_rgb
                .radiosity()
                .iter()
                .zip(j.radiosity())
                .all(|(b, x)| b[k] == *x)
        );
        assert!(
            gauss_seidel_rgb
                .radiosity()
                .iter()
                .zip(g.radiosity())
                .all(|(b, x)| b[k] == *x)
        );
        // Progressive refinement shoots in the order of the power over all three channels, so
        // it takes another path to the same solution.
        assert!(
            progressive
                .radiosity
                .iter()
                .zip(&exact)
                .all(|(b, x)| (b[k] - x).abs() < 1e-10)
        );
    }
    assert!(rgb.residual(&direct) < 1e-14);
}

#[test]
fn the_rgb_residual_is_the_largest_over_patches_and_channels() {
    let rgb = four_rgb_patches();
    let b = vec![DVec3::new(1.0, 0.5, 0.25); 4];
    let worst = (0..3)
        .map(|k| channel(&rgb, k).residual(&b.iter().map(|b| b[k]).collect::<Vec<_>>()))
        .fold(0.0, f64::max);
    assert_eq!(rgb.residual(&b), worst);
}

#[test]
fn a_reflectance_of_one_in_any_channel_is_refused() {
    let mut rho = vec![DVec3::splat(0.5); 4];
    rho[2] = DVec3::new(0.5, 1.0, 0.5);
    let system = RadiositySystem::new(
        four_patch_form_factors(),
        rho,
        vec![DVec3::ONE; 4],
        vec![1.0, 1.0, 4.0, 4.0],
    );
    let expected = SolveError::Reflectance { patch: 2, rho: 1.0 };
    assert_eq!(system.solve_direct(), Err(expected.clone()));
    assert_eq!(
        gauss_seidel(&system, &SolveOptions::default()),
        Err(expected)
    );
}
