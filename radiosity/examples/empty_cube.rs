//! Section 5.5's exact test scene: the empty unit cube of `shared/bench/radiosity.md`, solved
//! directly and by Jacobi, Gauss-Seidel and progressive refinement.
//!
//! ```text
//! cargo run --release -p radiosity --example empty_cube -- --n 4 --rho 0.75
//! ```
//!
//! Every face of [0,1]³ is cut into n × n patches facing inward, all with
//! reflectance ρ; y is up, and the ceiling (y = 1) emits E = 1 over its
//! centre square [1/4, 3/4]² ([`radiosity::system::empty_cube`]). With the
//! exact form factors (the general-rectangle closed forms) the direct
//! solution is exact, and its mean is E_mean/(1 − ρ) = 1/(24 (1 − ρ)).
//!
//! The first line is the exact solution:
//! `mean_B=<x> mean_floor=<x> mean_wall_x0=<x> min_ceiling=<x> max_B=<x>`
//! (means over patches, which all have the same area; `wall_x0` is the wall
//! x = 0). The second gives the sweeps (and shots) each iterative solver
//! needs to bring the residual ‖E − (I − PF)B‖_∞ to 10⁻⁶. Then the same with
//! hemicube and ray-sampled form factors, each with its closure error
//! (max_i |Σ_j F_ij − 1|) and its solution's error against the exact one; a
//! solver that refuses the estimated form factors says why.
//!
//! Options: `--n N` (patches per face edge, default 4), `--rho R` (in
//! [0, 1), default 0.75), `--hemicube N` (the hemicube's resolution, default
//! 64), `--rays R` (rays per patch, default 4096), `--print-matrix` (print
//! the augmented matrix [I − PF | E] first; best with `--n 1`).

use radiosity::form_factor::{FormFactors, Method, form_factor_matrix};
use radiosity::progressive::progressive_refinement;
use radiosity::solve::{SolveError, SolveOptions, gauss_seidel, jacobi};
use radiosity::system::{CubeFace, RadiositySystem, empty_cube};

/// The residual every solver must reach.
const TOLERANCE: f64 = 1e-6;

/// The command line.
struct Options {
    n: usize,
    rho: f64,
    hemicube: u32,
    rays: u32,
    print_matrix: bool,
}

fn usage(why: &str) -> ! {
    eprintln!("empty_cube: {why}");
    eprintln!(
        "usage: empty_cube [--n N] [--rho R] [--hemicube N] [--rays R] [--print-matrix]\n  \
         N ≥ 1 patches per face edge (default 4), 0 ≤ R < 1 (default 0.75)"
    );
    std::process::exit(2)
}

fn parse_options() -> Options {
    let mut options = Options {
        n: 4,
        rho: 0.75,
        hemicube: 64,
        rays: 4096,
        print_matrix: false,
    };
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = |name: &str| {
            args.next()
                .unwrap_or_else(|| usage(&format!("{name} needs a value")))
        };
        match arg.as_str() {
            "--n" => {
                options.n = value("--n")
                    .parse()
                    .ok()
                    .filter(|&n| n >= 1)
                    .unwrap_or_else(|| usage("--n takes a whole number ≥ 1"))
            }
            "--rho" => {
                options.rho = value("--rho")
                    .parse()
                    .ok()
                    .filter(|r| (0.0..1.0).contains(r))
                    .unwrap_or_else(|| usage("--rho takes a number in [0, 1)"))
            }
            "--hemicube" => {
                options.hemicube = value("--hemicube")
                    .parse()
                    .ok()
                    .filter(|&n| n >= 2)
                    .unwrap_or_else(|| usage("--hemicube takes a resolution ≥ 2"))
            }
            "--rays" => {
                options.rays = value("--rays")
                    .parse()
                    .ok()
                    .filter(|&n| n >= 1)
                    .unwrap_or_else(|| usage("--rays takes a ray count ≥ 1"))
            }
            "--print-matrix" => options.print_matrix = true,
            other => usage(&format!("unknown argument {other:?}")),
        }
    }
    options
}

/// The summary line of a solution.
fn summary(b: &[f64], n: usize) -> String {
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    let ceiling = &b[CubeFace::Ceiling.patches(n)];
    format!(
        "mean_B={:.6} mean_floor={:.6} mean_wall_x0={:.6} min_ceiling={:.6} max_B={:.6}",
        mean(b),
        mean(&b[CubeFace::Floor.patches(n)]),
        mean(&b[CubeFace::WallX0.patches(n)]),
        ceiling.iter().copied().fold(f64::INFINITY, f64::min),
        b.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    )
}

/// The sweeps of Jacobi and Gauss-Seidel and the shots of progressive refinement, or why not.
fn sweeps(system: &RadiositySystem) -> String {
    let options = SolveOptions {
        tolerance: TOLERANCE,
        ..SolveOptions::default()
    };
    let count = |r: Result<usize, SolveError>| match r {
        Ok(k) => k.to_string(),
        Err(e) => format!("failed ({e})"),
    };
    format!(
        "sweeps_jacobi={} sweeps_gauss_seidel={} shots_progressive={}",
        count(jacobi(system, &options).map(|s| s.sweeps())),
        count(gauss_seidel(system, &options).map(|s| s.sweeps())),
        count(progressive_refinement(system, &options).map(|p| p.shots.len())),
    )
}

/// max_i |Σ_j F_ij − 1|.
fn closure_error(f: &FormFactors) -> f64 {
    (0..f.n()).fold(0.0, |m, i| f64::max(m, (f.row_sum(i) - 1.0).abs()))
}

/// Solves with estimated form factors and compares with the exact solution.
fn estimated(label: &str, patches: &[radiosity::Patch], method: Method, exact: &[f64], n: usize) {
    let f = form_factor_matrix(patches, method);
    let system = RadiositySystem::from_patches(patches, &f, 0);
    print!("{label}: closure_error={:.2e} ", closure_error(&f));
    match system.solve_direct() {
        Ok(b) => {
            let error = b
                .iter()
                .zip(exact)
                .fold(0.0, |m, (x, y)| f64::max(m, (x - y).abs()));
            let mean_exact = exact.iter().sum::<f64>() / exact.len() as f64;
            println!(
                "{} max_error={error:.2e} relative={:.2e}",
                summary(&b, n),
                error / mean_exact
            );
            println!("{label}: {}", sweeps(&system));
        }
        Err(e) => println!("not solved: {e}"),
    }
}

fn main() {
    let options = parse_options();
    let n = options.n;
    let patches = empty_cube(n, options.rho);
    let f = form_factor_matrix(&patches, Method::Analytic);
    let system = RadiositySystem::from_patches(&patches, &f, 0);
    if options.print_matrix {
        print!("{system}");
    }
    let exact = system
        .solve_direct()
        .unwrap_or_else(|e| usage(&format!("the exact system cannot be solved: {e}")));
    println!("{}", summary(&exact, n));
    println!("{}", sweeps(&system));
    println!(
        "exact: closure_error={:.2e} mean_B·24(1 − ρ)={:.12}",
        closure_error(&f),
        exact.iter().sum::<f64>() / exact.len() as f64 * 24.0 * (1.0 - options.rho)
    );
    estimated(
        &format!("hemicube_{}", options.hemicube),
        &patches,
        Method::Hemicube {
            resolution: options.hemicube,
        },
        &exact,
        n,
    );
    estimated(
        &format!("rays_{}", options.rays),
        &patches,
        Method::Rays {
            rays_per_patch: options.rays,
            seed: 1,
        },
        &exact,
        n,
    );
}
