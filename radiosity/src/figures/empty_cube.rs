//! Extra 5.5.1: the empty unit cube of `shared/bench/radiosity.md`, the section's exact test
//! scene, solved directly and by Jacobi, Gauss-Seidel and progressive refinement, with exact,
//! hemicube and ray-sampled form factors.
//!
//! Every face of \[0,1\]³ is cut into n × n patches facing inward, all with
//! reflectance ρ; y is up, and the ceiling (y = 1) emits E = 1 over its
//! centre square [1/4, 3/4]² ([`empty_cube`]). With the exact form factors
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

use crate::form_factor::{FormFactors, Method, form_factor_matrix};
use crate::patch::Patch;
use crate::progressive::progressive_refinement;
use crate::solve::{SolveError, SolveOptions, gauss_seidel, jacobi};
use crate::system::RadiositySystem;
use glam::DVec3;
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "radiosity",
    name: "empty_cube",
    label: "Extra 5.5.1",
    caption: "The empty unit cube of shared/bench/radiosity.md (96 patches, one reflectance, \
        the ceiling's centre square emitting), the section's exact test: the printed matrix of \
        Eq. (5.23), the exact solution, the sweeps each solver needs, and the error of the \
        solution with form factors from the centre hemicube, from hemicubes over each patch and \
        from ray sampling; a diverging system refused.",
    render,
};

/// The residual every solver must reach.
pub const TOLERANCE: f64 = 1e-6;
/// Patches per face edge of the main run.
pub const N: usize = 4;
/// The reflectance of the main run.
pub const RHO: f64 = 0.75;
/// N of the hemicubes of the main run.
pub const HEMICUBE_N: u32 = 64;
/// k of the hemicubes over each patch (k × k per patch).
pub const HEMICUBE_K: u32 = 4;
/// Rays per patch of the main run.
pub const RAYS: u32 = 4096;
/// The reflectance near 1 of the third run.
pub const RHO_NEAR_ONE: f64 = 0.999;
/// The hemicube resolution of the third run, whose rows sum above 1 (the delta sum at N = 16).
pub const COARSE_HEMICUBE_N: u32 = 16;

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
    /// use radiosity::figures::empty_cube::CubeFace;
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
/// use radiosity::figures::empty_cube::{empty_cube, CubeFace};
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

/// The empty unit cube of `shared/bench/radiosity.md` as ten input patches, all of reflectance `rho`:
/// five whole faces, and the ceiling cut into its emitting centre square [`CUBE_LIGHT`]² (E = 1) and
/// four rectangles around it.
///
/// The light must be an input patch of its own, since a node's emission is
/// its input patch's. The order is the floor, the ceiling's five pieces (the
/// light first), then the walls x = 0, x = 1, z = 0, z = 1, each facing inward.
///
/// ```
/// use radiosity::figures::empty_cube::cube_input_patches;
/// let inputs = cube_input_patches(0.75);
/// assert_eq!(inputs.len(), 10);
/// assert_eq!(inputs.iter().map(|p| p.area()).sum::<f64>(), 6.0);
/// ```
pub fn cube_input_patches(rho: f64) -> Vec<Patch> {
    let [a, b] = CUBE_LIGHT;
    let rho = DVec3::splat(rho);
    // An axis-aligned square on the plane x[k] = c, facing +k (c = 0) or −k (c = 1).
    let rect = |k: usize, c: f64, u: [f64; 2], v: [f64; 2], e: f64| {
        let (p, q) = ((k + 1) % 3, (k + 2) % 3);
        let corner = |s: f64, t: f64| {
            let mut x = DVec3::ZERO;
            x[k] = c;
            x[p] = s;
            x[q] = t;
            x
        };
        let mut vertices = vec![
            corner(u[0], v[0]),
            corner(u[1], v[0]),
            corner(u[1], v[1]),
            corner(u[0], v[1]),
        ];
        if c == 1.0 {
            vertices.reverse();
        }
        Patch::new(vertices, rho, DVec3::splat(e))
    };
    // On the ceiling (k = 1), u runs along z and v along x.
    vec![
        rect(1, 0.0, [0.0, 1.0], [0.0, 1.0], 0.0),
        rect(1, 1.0, [a, b], [a, b], 1.0),
        rect(1, 1.0, [0.0, a], [0.0, 1.0], 0.0),
        rect(1, 1.0, [b, 1.0], [0.0, 1.0], 0.0),
        rect(1, 1.0, [a, b], [0.0, a], 0.0),
        rect(1, 1.0, [a, b], [b, 1.0], 0.0),
        rect(0, 0.0, [0.0, 1.0], [0.0, 1.0], 0.0),
        rect(0, 1.0, [0.0, 1.0], [0.0, 1.0], 0.0),
        rect(2, 0.0, [0.0, 1.0], [0.0, 1.0], 0.0),
        rect(2, 1.0, [0.0, 1.0], [0.0, 1.0], 0.0),
    ]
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

/// The sweeps (or shots) a solver needed, or why it failed.
fn count(result: Result<usize, SolveError>) -> String {
    match result {
        Ok(k) => k.to_string(),
        Err(e) => format!("failed ({e})"),
    }
}

/// The sweeps of Jacobi and Gauss-Seidel and the shots of progressive refinement, or why not.
fn sweeps(system: &RadiositySystem) -> String {
    let options = SolveOptions {
        tolerance: TOLERANCE,
        ..SolveOptions::default()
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

/// Solves with estimated form factors, writes the comparison with the exact solution and
/// returns the largest error relative to the exact mean (None if it could not be solved).
fn estimated(
    text: &mut String,
    label: &str,
    patches: &[Patch],
    method: Method,
    exact: &[f64],
    n: usize,
) -> Result<Option<f64>, Box<dyn Error>> {
    let f = form_factor_matrix(patches, method);
    write!(text, "{label}: closure_error={:.2e} ", closure_error(&f))?;
    let system = RadiositySystem::from_patches_channel(patches, f, 0);
    match system.solve_direct() {
        Ok(b) => {
            let error = b
                .iter()
                .zip(exact)
                .fold(0.0, |m, (x, y)| f64::max(m, (x - y).abs()));
            let mean_exact = exact.iter().sum::<f64>() / exact.len() as f64;
            let relative = error / mean_exact;
            writeln!(
                text,
                "{} max_error={error:.2e} relative={relative:.2e}",
                summary(&b, n),
            )?;
            writeln!(text, "{label}: {}", sweeps(&system))?;
            Ok(Some(relative))
        }
        Err(e) => {
            writeln!(text, "not solved: {e}")?;
            Ok(None)
        }
    }
}

/// Writes `empty_cube.txt` into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut text = String::from(
        "The empty unit cube of shared/bench/radiosity.md (y up; the ceiling's centre square \
         [1/4, 3/4]² emits E = 1)\n",
    );

    // 1. The matrix of the smallest cube.
    let (rho_small, n_small) = (0.5, 1);
    let patches = empty_cube(n_small, rho_small);
    let f = form_factor_matrix(&patches, Method::Analytic);
    let system = RadiositySystem::from_patches_channel(&patches, f, 0);
    writeln!(
        text,
        "\n## n = {n_small}, ρ = {rho_small}: [I − PF | E] of Eq. (5.23) \
         (rows floor, ceiling, walls x = 0, x = 1, z = 0, z = 1)\n{system}"
    )?;

    // 2. The main run: exact, then estimated form factors.
    let patches = empty_cube(N, RHO);
    let f = form_factor_matrix(&patches, Method::Analytic);
    let closure = closure_error(&f);
    let system = RadiositySystem::from_patches_channel(&patches, f, 0);
    let exact = system.solve_direct()?;
    let mean_b = exact.iter().sum::<f64>() / exact.len() as f64;
    let options = SolveOptions {
        tolerance: TOLERANCE,
        ..SolveOptions::default()
    };
    let (jacobi_sweeps, gauss_seidel_sweeps, shots) = (
        jacobi(&system, &options)?.sweeps(),
        gauss_seidel(&system, &options)?.sweeps(),
        progressive_refinement(&system, &options)?.shots.len(),
    );
    writeln!(
        text,
        "## n = {N} ({} patches), ρ = {RHO}, tolerance {TOLERANCE:e}\n{}",
        patches.len(),
        summary(&exact, N)
    )?;
    writeln!(
        text,
        "sweeps_jacobi={jacobi_sweeps} sweeps_gauss_seidel={gauss_seidel_sweeps} \
         shots_progressive={shots}"
    )?;
    writeln!(
        text,
        "exact: closure_error={closure:.2e} mean_B·24(1 − ρ)={:.12}",
        mean_b * 24.0 * (1.0 - RHO)
    )?;
    let hemicube = estimated(
        &mut text,
        &format!("hemicube_{HEMICUBE_N}"),
        &patches,
        Method::Hemicube {
            resolution: HEMICUBE_N,
        },
        &exact,
        N,
    )?;
    let hemicube_k = estimated(
        &mut text,
        &format!("hemicube_k{HEMICUBE_K}_{HEMICUBE_N}"),
        &patches,
        Method::HemicubeK {
            resolution: HEMICUBE_N,
            k: HEMICUBE_K,
        },
        &exact,
        N,
    )?;
    let rays = estimated(
        &mut text,
        &format!("rays_{RAYS}"),
        &patches,
        Method::Rays {
            rays_per_patch: RAYS,
            seed: 1,
        },
        &exact,
        N,
    )?;

    // 3. ρ near 1: refused with the hemicube's rows, slow with the exact ones.
    let patches = empty_cube(N, RHO_NEAR_ONE);
    let f = form_factor_matrix(&patches, Method::Analytic);
    let system = RadiositySystem::from_patches_channel(&patches, f, 0);
    let exact = system.solve_direct()?;
    writeln!(text, "\n## n = {N}, ρ = {RHO_NEAR_ONE}")?;
    estimated(
        &mut text,
        &format!("hemicube_{COARSE_HEMICUBE_N}"),
        &patches,
        Method::Hemicube {
            resolution: COARSE_HEMICUBE_N,
        },
        &exact,
        N,
    )?;
    writeln!(
        text,
        "exact: sweeps_jacobi={} sweeps_gauss_seidel={}",
        count(jacobi(&system, &options).map(|s| s.sweeps())),
        count(gauss_seidel(&system, &options).map(|s| s.sweeps())),
    )?;

    let path = out_dir.join("empty_cube.txt");
    lighting::output::write_text(&path, &text)?;
    let percent = |e: Option<f64>| e.map_or("not solved".into(), |e| format!("{:.1} %", 100.0 * e));
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Measured: n = {N}, ρ = {RHO}: mean B = {mean_b:.6} against 1/(24(1 − ρ)) = {:.6}; \
             to a residual of {TOLERANCE:e} Jacobi takes {jacobi_sweeps} sweeps, Gauss-Seidel \
             {gauss_seidel_sweeps}, progressive refinement {shots} shots; the solution's largest \
             error relative to the mean is {} with the centre hemicube (N = {HEMICUBE_N}), {} \
             with {HEMICUBE_K} × {HEMICUBE_K} hemicubes over each patch and {} with {RAYS} rays \
             per patch.",
            1.0 / (24.0 * (1.0 - RHO)),
            percent(hemicube),
            percent(hemicube_k),
            percent(rays),
        ),
    })
}
