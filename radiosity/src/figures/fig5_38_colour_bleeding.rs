//! Fig. 5.38: colour bleeding in the Cornell box: direct light, all the light, and the difference.
//!
//! The same box, patches, hemicube form factors and solve as
//! [`fig5_36_cornell_box`](super::fig5_36_cornell_box) (45 mm patches,
//! N = 64), all Gouraud-shaded from the file's camera:
//!
//! - left, the light that comes straight from the lamp: `B = E + ρ·F·E`,
//!   which is one [`Jacobi`] sweep from B = E (one bounce). Every white
//!   surface has the lamp's colour, shadows are black, and nothing is red
//!   or green but the two walls themselves;
//! - middle, the full radiosity solution `(I − ρF) B = E`;
//! - right, the difference, the light that arrived after at least one
//!   diffuse reflection off another surface, four times brighter. The floor,
//!   ceiling and blocks are red next to the red wall (left, +x in the data)
//!   and green next to the green wall: that is colour bleeding.
//!
//! `cargo run --release -p radiosity --example fig5_38_colour_bleeding`
//! writes `out/radiosity/fig5_38_colour_bleeding.png`; the floor's red/green
//! ratio next to each wall, direct and full, is in the measured sentence.

use super::fig5_36_cornell_box::{PATCH_SIZE_MM, solve_box};
use crate::display::{self, Shading, Tone, camera};
use crate::solve::{IterativeSolver, Jacobi};
use glam::DVec3;
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{grid, write_png};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "radiosity",
    name: "fig5_38_colour_bleeding",
    label: "Fig. 5.38",
    caption: "Colour bleeding in the Cornell box (the patches, form factors and solve of \
        Fig. 5.36): left, direct light only (B = E + ρFE, one Jacobi sweep); middle, the full \
        radiosity solution; right, their difference ×4, the light reflected at least once by \
        another surface: red next to the red wall (left), green next to the green wall (right).",
    render,
};

/// Pixels along each side of one view.
pub const SIZE: u32 = 320;

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let solved = solve_box(PATCH_SIZE_MM)?;
    let (cornell, mesh, full) = (&solved.cornell, &solved.mesh, &solved.b);
    let patches = &mesh.patches;
    // ANCHOR: one_bounce
    // One bounce: B_i = E_i + ρ_i Σ_j F_ij E_j, the first Jacobi sweep from B = E.
    let mut one_bounce = Jacobi::new(&solved.system);
    one_bounce.step();
    let direct = one_bounce.into_radiosity();
    // ANCHOR_END: one_bounce
    let bled: Vec<DVec3> = full.iter().zip(&direct).map(|(b, d)| *b - *d).collect();

    let floor = mesh.patches_of(&cornell.surfaces, "floor");
    let red_over_green = |b: &[DVec3], near_red: bool| {
        let sum: DVec3 = floor
            .iter()
            .filter(|&&p| !mesh.hidden[p])
            .filter(|&&p| {
                let x = patches[p].centre().x;
                if near_red { x > 450.0 } else { x < 100.0 }
            })
            .map(|&p| b[p])
            .sum();
        sum.x / sum.y
    };

    let cam = camera(cornell, 1.0);
    let view = |b: &[DVec3], exposure: f64| {
        Tone::for_box(cornell, exposure).apply_image(&display::render(
            mesh,
            b,
            Shading::Gouraud,
            &cam,
            SIZE,
            SIZE,
        ))
    };
    let views = [view(&direct, 2.0), view(full, 2.0), view(&bled, 8.0)];
    let path = out_dir.join("fig5_38_colour_bleeding.png");
    write_png(&grid(&views, 3, 6, [1.0; 3]), &path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Measured: the floor's red/green ratio near the red wall / near the green wall is \
             {:.3} / {:.3} in the direct light and {:.3} / {:.3} in the full solution.",
            red_over_green(&direct, true),
            red_over_green(&direct, false),
            red_over_green(full, true),
            red_over_green(full, false)
        ),
    })
}
