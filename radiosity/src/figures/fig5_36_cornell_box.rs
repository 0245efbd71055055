//! Fig. 5.36: the Cornell box by radiosity, flat patches and Gouraud-averaged display.
//!
//! The box of `shared/scenes/cornell_box.json` ([`CornellBox::load`]) cut
//! into patches of at most [`PATCH_SIZE_MM`] (about 1 100 patches), form
//! factors by the hemicube at N = [`HEMICUBE_N`], the three colour channels
//! solved together by Gauss-Seidel (one [`RadiositySystem`] over RGB, F
//! stored once), and drawn from the file's camera twice: left, each patch
//! flat in its own radiosity; right, the vertex radiosities (area-weighted
//! means of the patches around each vertex) interpolated by Gouraud
//! shading. The red wall (+x in the data) is on the viewer's left. Light
//! reflected by the red and green walls tints the white floor, ceiling and
//! blocks next to them (colour bleeding), and the area light casts soft
//! shadows: a penumbra around each block, no hard edge.
//!
//! `cargo run --release -p radiosity --example fig5_36_cornell_box` writes
//! `out/radiosity/fig5_36_cornell_box.png` and prints the time of each stage.

use crate::cornell::{CornellBox, PatchMesh};
use crate::display::{self, Shading, Tone, camera};
use crate::form_factor::{Method, form_factor_matrix};
use crate::solve::{SolveOptions, gauss_seidel};
use crate::system::RadiositySystem;
use glam::DVec3;
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{grid, write_png};
use std::error::Error;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "radiosity",
    name: "fig5_36_cornell_box",
    label: "Fig. 5.36",
    caption: "The Cornell box from its measured data by radiosity (patches of at most 45 mm, \
        hemicube form factors at N = 64, Gauss-Seidel on the three colour channels at once): \
        left, flat patches; right, vertex radiosities averaged from the patches around each \
        vertex and Gouraud-shaded. The red wall is on the left, the green on the right; their \
        reflected light tints the floor, ceiling and blocks (colour bleeding), and the area \
        light casts soft shadows.",
    render,
};

/// The largest side of a patch, in millimetres.
pub const PATCH_SIZE_MM: f64 = 45.0;
/// N of the hemicube.
pub const HEMICUBE_N: u32 = 64;
/// Pixels along each side of one view.
pub const SIZE: u32 = 400;
/// The exposure of the tone (see [`Tone::for_box`]).
pub const EXPOSURE: f64 = 2.0;

/// The box, its patches, its RGB system and the solution, with the time each stage took.
pub struct Solved {
    /// The box.
    pub cornell: CornellBox,
    /// Its patches.
    pub mesh: PatchMesh,
    /// The RGB radiosity system of the patches (with their form factors).
    pub system: RadiositySystem<DVec3>,
    /// The RGB radiosity of each patch.
    pub b: Vec<DVec3>,
    /// The Gauss-Seidel sweeps the solve took.
    pub sweeps: usize,
    /// Seconds for the form factors.
    pub form_factor_seconds: f64,
    /// Seconds for the solve.
    pub solve_seconds: f64,
}

/// Loads the box, cuts it into patches of at most `patch_size_mm`, computes the form factors
/// (the centre hemicube at N = [`HEMICUBE_N`]) and solves the RGB system by Gauss-Seidel.
///
/// # Errors
/// If the box's data does not load, or the system cannot be solved.
pub fn solve_box(patch_size_mm: f64) -> Result<Solved, Box<dyn Error>> {
    let cornell = CornellBox::load()?;
    let mesh = cornell.mesh(patch_size_mm);
    let start = Instant::now();
    let f = form_factor_matrix(
        &mesh.patches,
        Method::Hemicube {
            resolution: HEMICUBE_N,
        },
    );
    let form_factor_seconds = start.elapsed().as_secs_f64();
    let system = RadiositySystem::from_patches(&mesh.patches, f);
    let start = Instant::now();
    let options = SolveOptions {
        tolerance: 1e-6 * cornell.light_radiance.max_element(),
        ..SolveOptions::default()
    };
    let solution = gauss_seidel(&system, &options)?;
    let solve_seconds = start.elapsed().as_secs_f64();
    Ok(Solved {
        cornell,
        mesh,
        system,
        sweeps: solution.sweeps(),
        b: solution.radiosity,
        form_factor_seconds,
        solve_seconds,
    })
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let solved = solve_box(PATCH_SIZE_MM)?;
    let start = Instant::now();
    let cam = camera(&solved.cornell, 1.0);
    let tone = Tone::for_box(&solved.cornell, EXPOSURE);
    let views: Vec<_> = [Shading::Flat, Shading::Gouraud]
        .into_iter()
        .map(|shading| {
            tone.apply_image(&display::render(
                &solved.mesh,
                &solved.b,
                shading,
                &cam,
                SIZE,
                SIZE,
            ))
        })
        .collect();
    let path = out_dir.join("fig5_36_cornell_box.png");
    write_png(&grid(&views, 2, 6, [1.0; 3]), &path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Measured: {} patches; form factors {:.2} s, solve {:.2} s ({} sweeps), display \
             {:.2} s.",
            solved.mesh.patches.len(),
            solved.form_factor_seconds,
            solved.solve_seconds,
            solved.sweeps,
            start.elapsed().as_secs_f64()
        ),
    })
}
