//! Fig. 5.44 with our own machine: a closed housing seen from outside and from inside, drawn
//! with its potentially visible sets, and what the sets left out.
//!
//! The scene is [`crate::housing`]: a housing of walls with nine
//! compartments and four parts (bunnies and teapots) in each. Four panels,
//! left to right and top to bottom:
//!
//! - (a) the view from outside, drawn with the PVS of the eye's cell: only
//!   the housing is sent, and the image is the same, bit for bit, as with
//!   every object sent;
//! - (b) the same view without the roof and the outer walls: the parts and
//!   inner walls that (a) did not send (the chapter's Fig. 5.44b);
//! - (c) a view from inside a corner compartment, drawn with its cell's PVS
//!   (again bit-identical to drawing everything);
//! - (d) the plan from above without the roof: the objects in (c)'s set in
//!   their colours, the rest (and the floor, which is in every set) dark,
//!   the eye a red block. The set is the
//!   compartment and what can be seen through its door, and beyond it
//!   through the next.
//!
//! `cargo run --release -p realtime --example fig5_44_occlusion_culling` writes
//! `out/realtime/fig5_44_occlusion_culling.png`.

use super::{median_frame, render_image, side_by_side};
use crate::housing::Housing;
use crate::pipeline::Occlusion;
use crate::pvs::PvsSettings;
use crate::scene::Object;
use glam::{Mat4, Vec3};
use lighting::figure::{Figure, FigureOutput};
use shading::camera::Camera;
use std::error::Error;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "fig5_44_occlusion_culling",
    label: "Fig. 5.44",
    caption: "Occlusion culling with potentially visible sets. (a) A closed housing seen from \
    outside, drawn with its cell's PVS: only the housing is sent, and the image is bit for bit \
    the one with every object sent. (b) The same view without roof and outer walls: the parts inside \
    that were never sent. (c) A view from inside a corner compartment, drawn with its cell's set. \
    (d) The plan without the roof: the objects in (c)'s set in colour, the rest and the floor \
    dark, the eye in red; the set is the compartment and what its door lets it see.",
    render,
};

/// Panel size in pixels.
const PANEL: (u32, u32) = (480, 360);

/// The plan camera: straight down on the housing.
fn plan_camera() -> Camera {
    Camera {
        look_from: Vec3::new(0.0, 32.0, 0.0),
        look_at: Vec3::ZERO,
        vup: Vec3::NEG_Z,
        vfov: 25.0,
        aspect: PANEL.0 as f32 / PANEL.1 as f32,
        near: 20.0,
        far: 40.0,
    }
}

/// Writes the PNG into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let housing = super::housing()?;
    let start = Instant::now();
    let pvs = housing.build_pvs(&PvsSettings::default());
    let build_seconds = start.elapsed().as_secs_f64();
    let settings = super::culling_settings();
    let aspect = PANEL.0 as f32 / PANEL.1 as f32;
    let (w, h) = PANEL;
    let mut measured = Vec::new();
    let mut panels = Vec::new();
    for (name, camera) in [
        ("outside", Housing::outside_camera(aspect)),
        ("inside", Housing::inside_camera(aspect)),
    ] {
        let (all, all_image) =
            median_frame(&housing.scene, &camera, &settings, Occlusion::Off, 1, w, h);
        let (with, image) = median_frame(
            &housing.scene,
            &camera,
            &settings,
            Occlusion::Pvs(&pvs),
            1,
            w,
            h,
        );
        if image != all_image {
            return Err(format!("the PVS changed the {name} view").into());
        }
        measured.push(format!(
            "{name}: the PVS sends {} of {} objects and {} triangles are drawn ({} with frustum \
             and back-face culling alone), the same image",
            with.objects_drawn(),
            housing.scene.objects.len(),
            with.triangles_drawn(),
            all.triangles_drawn()
        ));
        panels.push(image);
        if name == "outside" {
            // (b): everything but the shell's roof and outer walls (the floor stays, to stand on).
            let mut inner = housing.scene.clone();
            inner.objects = (0..housing.scene.objects.len())
                .filter(|k| !housing.shell[1..].contains(k))
                .map(|k| housing.scene.objects[k])
                .collect();
            panels.push(render_image(&inner, &camera, &settings, w, h).0);
        }
    }
    // (d): the plan, coloured by the inside view's set.
    let eye = Housing::inside_camera(aspect).look_from;
    let cell = pvs
        .cell_of(eye)
        .ok_or("the inside eye is outside the cells")?;
    let (floor, roof) = (housing.shell[0], housing.shell[1]);
    let mut plan = housing.scene.clone();
    plan.objects = (0..housing.scene.objects.len())
        .filter(|&k| k != roof)
        .map(|k| {
            let o = housing.scene.objects[k];
            if pvs.contains(cell, k) && k != floor {
                o
            } else {
                Object {
                    color: o.color * 0.15,
                    ..o
                }
            }
        })
        .collect();
    plan.objects.push(Object {
        model: 0,
        transform: Mat4::from_translation(eye - Vec3::splat(0.3))
            * Mat4::from_scale(Vec3::splat(0.6)),
        color: Vec3::new(1.0, 0.05, 0.05),
    });
    panels.push(render_image(&plan, &plan_camera(), &settings, w, h).0);
    let path = super::write_png(
        out_dir,
        "fig5_44_occlusion_culling.png",
        &side_by_side(&panels, 2, 6),
    )?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "This run: {}. The PVS of {} cells took {:.1} s to build ({} rays), and takes {} bytes.",
            measured.join("; "),
            pvs.grid.cell_count(),
            build_seconds,
            pvs.rays_cast,
            pvs.memory_bytes()
        ),
    })
}
