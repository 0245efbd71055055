//! Chart 5.5.2: how fast the radiosity solvers of 5.5 bring the Cornell box's residual down.
//!
//! The Cornell box of `shared/scenes/cornell_box.json` ([`CornellBox`]) is
//! cut into patches of [`PATCH_SIZE_MM`] (a few thousand), its form factors
//! are estimated once by ray shooting ([`Method::Rays`], the blocks occlude)
//! and that time is reported on its own. Then the crate's solvers, as
//! values stepped one sweep or one shot at a time, start from B = E on the
//! same RGB system (I − P F) B = E (5.23), one [`RadiositySystem`] whose F is
//! shared by the three channels:
//!
//! - `jacobi`: [`Jacobi`] sweeps, `B_i ← E_i + ρ_i Σ_j F_ij B_j` with the old B;
//! - `gauss_seidel`: [`GaussSeidel`], the same with each new B_j used at once;
//! - `progressive`: [`ProgressiveRefinement`], shooting the patch with the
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
//! reads a column of F, which [`ProgressiveRefinement`] copies out the first
//! time its patch shoots; those copies are in the shots' time.
//!
//! What to look for: the target of issue 7, 1 % residual in under a second,
//! and progressive refinement with the ambient term getting there before
//! Gauss-Seidel, whose first sweep alone costs n² operations, while one shot
//! of the lamp costs n.
//!
//! `hierarchical` is [`crate::hierarchical`] on the box's quads (F_ε =
//! [`HIERARCHICAL_F_EPS`], A_ε = the patches' area, shadow rays for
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

use crate::cornell::CornellBox;
use crate::form_factor::{Method, form_factor_matrix};
use crate::hierarchical::{HierarchicalOptions, Hierarchy};
use crate::patch::Patch;
use crate::progressive::ProgressiveRefinement;
use crate::solve::{GaussSeidel, IterativeSolver, Jacobi};
use crate::system::RadiositySystem;
use glam::DVec3;
use lighting::chart::{AxisUnit, Measurement, Panel, Series, plot_log_log_panels, write_csv};
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "radiosity",
    name: "chart_solvers",
    label: "Chart 5.5.2",
    caption: "Relative residual against solver seconds on the Cornell box (ray-shot form \
        factors computed once, one RGB system), log-log: the largest patch residual (left) and \
        the power-weighted one (right), for Jacobi and Gauss-Seidel (a dot per sweep), \
        progressive refinement with and without the ambient term (a dot per sampled shot), and \
        hierarchical radiosity (its leaves sampled at the patches; a dot per sweep). Shooting \
        the lamp's patches brings the largest residual under 1 % long before one Gauss-Seidel \
        sweep ends; the power still unshot then takes longer to clear than the sweeps do.",
    render,
};

/// The patches' target size in millimetres.
pub const PATCH_SIZE_MM: f64 = 25.0;
/// Rays per patch for the form factors.
pub const RAYS_PER_PATCH: u32 = 1024;
/// F_ε of the hierarchical solver (its A_ε is the patches' area, [`PATCH_SIZE_MM`]²).
pub const HIERARCHICAL_F_EPS: f64 = 0.01;
/// The residual the issue asks for.
pub const TARGET: f64 = 0.01;
/// Each solver runs until this power-weighted residual.
const STOP: f64 = 1e-4;
/// ... or this many seconds of solver time.
const MAX_SECONDS: f64 = 3.0;

/// The two relative norms of the residual, with what they are divided by.
struct Norms<'a> {
    system: &'a RadiositySystem<DVec3>,
    /// ‖E‖_∞.
    emission_max: f64,
    /// Σ_i A_i |E_i|₁, the emitted power (relative units).
    emitted_power: f64,
}

impl Norms<'_> {
    /// `(Σ_i A_i |r_i|₁ / Σ_i A_i |E_i|₁,  ‖r‖_∞ / ‖E‖_∞)` with `r = E − (I − P F) B`
    /// and `|·|₁` the sum over the three channels; never timed.
    fn of(&self, b: &[DVec3]) -> (f64, f64) {
        let r = self.system.residual_vector(b);
        let power: f64 = r
            .iter()
            .zip(self.system.area())
            .map(|(r, a)| a * r.abs().element_sum())
            .sum();
        let max = r
            .iter()
            .fold(0.0, |m, r| f64::max(m, r.abs().max_element()));
        (power / self.emitted_power, max / self.emission_max)
    }
}

/// A sampled point of a run: the sweep or shot, the two relative residuals, the solver seconds.
#[derive(Clone, Copy)]
struct Point {
    param: usize,
    power: f64,
    max: f64,
    seconds: f64,
}

/// The shots at which the residual is sampled: every one up to 16, then about 15 % apart.
fn next_sample(k: usize) -> usize {
    if k < 16 { k + 1 } else { k + k.div_ceil(7) }
}

/// Sweeps of `solver` (Jacobi or Gauss-Seidel), timed, the residual after every sweep, untimed.
fn sweeps<S: IterativeSolver<DVec3>>(mut solver: S, norms: &Norms) -> Vec<Point> {
    let mut seconds = 0.0;
    let mut points = Vec::new();
    loop {
        // ANCHOR: timed_step
        let clock = Instant::now();
        solver.step();
        seconds += clock.elapsed().as_secs_f64();
        let (power, max) = norms.of(solver.radiosity()); // the residual, with the clock stopped
        // ANCHOR_END: timed_step
        points.push(Point {
            param: solver.steps(),
            power,
            max,
            seconds,
        });
        if power <= STOP || seconds > MAX_SECONDS {
            return points;
        }
    }
}

/// Progressive refinement: shots timed, the displayed values (with the ambient term) timed at
/// sampled shots, the residuals of B and of the displayed B at those shots, untimed.
fn shooting(mut solver: ProgressiveRefinement<DVec3>, norms: &Norms) -> [Vec<Point>; 2] {
    let (mut plain, mut ambient) = (Vec::new(), Vec::new());
    let mut seconds = 0.0;
    let mut sample = 1;
    let max_shots = 20 * solver.system().len();
    while solver.steps() < max_shots {
        let clock = Instant::now();
        solver.step();
        let shot = solver.steps();
        if shot < sample {
            seconds += clock.elapsed().as_secs_f64();
            continue;
        }
        sample = next_sample(shot);
        let display = solver.display();
        seconds += clock.elapsed().as_secs_f64();
        let (power, max) = norms.of(solver.radiosity());
        plain.push(Point {
            param: shot,
            power,
            max,
            seconds,
        });
        let (power_a, max_a) = norms.of(&display);
        ambient.push(Point {
            param: shot,
            power: power_a,
            max: max_a,
            seconds,
        });
        if power <= STOP || seconds > MAX_SECONDS {
            break;
        }
    }
    [plain, ambient]
}

/// What the hierarchical run measured.
struct HierarchicalRun {
    points: Vec<Point>,
    build_seconds: f64,
    links: usize,
    leaves: usize,
}

/// Hierarchical radiosity on the box's quads, with shadow-ray visibility: the build (its links'
/// form factors) is timed apart, each sweep is timed, and the leaves' radiosities sampled at the
/// centres of the chart's patches give the residuals on the same system as the other solvers.
fn hierarchical(norms: &Norms, cornell: &CornellBox) -> HierarchicalRun {
    let n = norms.system.len();
    let mesh = cornell.mesh(PATCH_SIZE_MM);
    let inputs: Vec<Patch> = mesh
        .grids
        .iter()
        .map(|g| {
            let surface = &cornell.surfaces[g.surface];
            Patch::new(g.corners.to_vec(), surface.reflectance, surface.emission)
        })
        .collect();
    // The chart's patch j lies in grid (quad) g.
    let mut grid_of = vec![0; n];
    for (g, grid) in mesh.grids.iter().enumerate() {
        for k in 0..grid.m * grid.n {
            grid_of[grid.first_patch + k] = g;
        }
    }
    let clock = Instant::now();
    let mut h = Hierarchy::build(
        &inputs,
        HierarchicalOptions {
            f_eps: HIERARCHICAL_F_EPS,
            min_area: PATCH_SIZE_MM * PATCH_SIZE_MM,
            visibility: true,
            ..Default::default()
        },
    );
    let build_seconds = clock.elapsed().as_secs_f64();
    h.reset();
    let mut seconds = 0.0;
    let mut points = Vec::new();
    for sweep in 1..=100 {
        let clock = Instant::now();
        let change = h.sweep();
        seconds += clock.elapsed().as_secs_f64();
        let b: Vec<DVec3> = (0..n)
            .map(|j| h.radiosity_at(grid_of[j], mesh.patches[j].centre()))
            .collect();
        let (power, max) = norms.of(&b);
        points.push(Point {
            param: sweep,
            power,
            max,
            seconds,
        });
        if change <= 1e-6 * norms.emission_max || seconds > MAX_SECONDS {
            break;
        }
    }
    HierarchicalRun {
        points,
        build_seconds,
        links: h.link_count(),
        leaves: h.leaf_count(),
    }
}

/// The solver seconds at which `points` first reach `target`, if they do.
fn time_to(points: &[Point], target: f64, norm: fn(&Point) -> f64) -> Option<f64> {
    points.iter().find(|p| norm(p) <= target).map(|p| p.seconds)
}

/// A time in milliseconds, or "never".
fn show(t: Option<f64>) -> String {
    t.map_or("never".to_string(), |t| format!("{:.1} ms", 1e3 * t))
}

/// Writes the files into `out_dir` and returns their paths (SVG first).
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let cornell = CornellBox::load()?;
    let patches = cornell.patches(PATCH_SIZE_MM);
    let n = patches.len();
    let clock = Instant::now();
    let f = form_factor_matrix(
        &patches,
        Method::Rays {
            rays_per_patch: RAYS_PER_PATCH,
            seed: 5,
        },
    );
    let form_factor_seconds = clock.elapsed().as_secs_f64();
    let system = RadiositySystem::from_patches(&patches, f);
    system.check()?;
    let norms = Norms {
        system: &system,
        emission_max: system
            .emission()
            .iter()
            .map(|e| e.max_element())
            .fold(0.0, f64::max),
        emitted_power: system
            .emission()
            .iter()
            .zip(system.area())
            .map(|(e, a)| a * e.element_sum())
            .sum(),
    };

    let [progressive, progressive_ambient] = shooting(ProgressiveRefinement::new(&system), &norms);
    let h = hierarchical(&norms, &cornell);
    let runs = [
        ("jacobi", sweeps(Jacobi::new(&system), &norms)),
        ("gauss_seidel", sweeps(GaussSeidel::new(&system), &norms)),
        ("progressive", progressive),
        ("progressive_ambient", progressive_ambient),
        ("hierarchical", h.points),
    ];
    let mut rows = Vec::new();
    let mut panels = [("max", Vec::new()), ("power", Vec::new())];
    let power: fn(&Point) -> f64 = |p| p.power;
    let max: fn(&Point) -> f64 = |p| p.max;
    let mut to_target = Vec::new();
    for (method, points) in &runs {
        for p in points {
            rows.push(Measurement::new(
                *method,
                p.param.to_string(),
                p.max,
                p.seconds,
            ));
        }
        for p in points {
            rows.push(Measurement::new(
                format!("{method}_power"),
                p.param.to_string(),
                p.power,
                p.seconds,
            ));
        }
        for (norm, series) in panels.iter_mut() {
            let norm: fn(&Point) -> f64 = if *norm == "max" { max } else { power };
            series.push(Series {
                name: method.to_string(),
                points: points.iter().map(|p| (p.seconds, norm(p))).collect(),
            });
        }
        to_target.push(format!(
            "{method} {} (largest) / {} (power)",
            show(time_to(points, TARGET, max)),
            show(time_to(points, TARGET, power)),
        ));
    }

    let svg = out_dir.join("chart_solvers.svg");
    let csv = out_dir.join("chart_solvers.csv");
    write_csv(&csv, &rows)?;
    let [(_, max_series), (_, power_series)] = panels;
    let panel = |title: &str, y_label: &str, series| Panel {
        title: title.into(),
        x_label: "solver seconds (form factors and residuals excluded)".into(),
        x_unit: AxisUnit::Seconds,
        y_label: y_label.into(),
        y_unit: AxisUnit::Count,
        series,
    };
    plot_log_log_panels(
        &svg,
        &format!("Cornell box, {n} patches: residual against solver time"),
        &[
            panel(
                "largest patch residual",
                "‖E − (I − PF)B‖∞ / ‖E‖∞",
                max_series,
            ),
            panel(
                "power-weighted residual",
                "Σ A|E − (I − PF)B| / Σ A E",
                power_series,
            ),
        ],
        2,
    )?;
    Ok(FigureOutput {
        files: vec![svg, csv],
        measured: format!(
            "Measured: {n} patches of {PATCH_SIZE_MM} mm; form factors by {RAYS_PER_PATCH} rays \
             per patch in {form_factor_seconds:.2} s; hierarchical: {} links ({:.1} % of the matrix's n²), {} \
             leaves, built in {:.2} s. Solver time to a residual of 1 % (largest patch / \
             power-weighted): {}.",
            h.links,
            100.0 * h.links as f64 / (n * n) as f64,
            h.leaves,
            h.build_seconds,
            to_target.join("; "),
        ),
    })
}
