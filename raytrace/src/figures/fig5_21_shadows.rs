//! Fig. 5.21: hard and soft shadows (section 5.3.3 and the text after Fig. 5.21).
//!
//! The scene file `raytrace/assets/shadows.json`: a blue sphere floating
//! above a plain floor, lit by a 2 × 2 square area light that the tracer
//! models as a grid of 12 × 12 point lights, each with 1/144 of the light's
//! intensity ([`crate::tracer::AreaLight`]). Left, the same total
//! intensity from one point light at the square's centre; right, the grid.
//! Ray casting with shadow rays (MAXDEPTH 1). Adaptive supersampling
//! (section 5.3.4) in place of the file's 3 × 3: three rays where a pixel is
//! flat, nine at the silhouette and the shadow's edge, so that the 144
//! shadow rays per hit point are paid about three times per pixel, not nine.
//!
//! What to look for:
//!
//! - left, a **hard shadow**: a floor point either sees the point light or
//!   does not, so the shadow's edge is sharp;
//! - right, a **soft shadow**: a floor point that sees none of the 144 point
//!   lights is in the **umbra** (as dark as the hard shadow, only ambient
//!   light), one that sees some of them is in the **penumbra**, whose
//!   brightness rises with the fraction it sees; the umbra is smaller than
//!   the hard shadow, and the penumbra widens with the distance from the
//!   sphere to the floor;
//! - the lit floor and the sphere itself look the same in both: away from
//!   shadows 144 point lights of 1/144 the intensity add up to about one.
//!
//! The price: 144 shadow rays per hit point instead of one. The penumbra is
//! a sum of 144 hard shadows, so with too coarse a grid (try 4 × 4 in the
//! scene file) it shows as steps.
//!
//! `cargo run --release -p raytrace --example fig5_21_shadows`
//! writes `out/raytrace/fig5_21_shadows.png`.

use super::load_scene;
use crate::render::RenderConfig;
use crate::sampling::Sampler;
use glam::Vec3;
use lighting::Light;
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{grid, write_png};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "fig5_21_shadows",
    label: "Fig. 5.21",
    caption: "Hard and soft shadows: left, one point light (a sharp shadow); \
    right, a 2 x 2 area light modelled as 12 x 12 point lights of the same total intensity \
    (a dark umbra where no point light is seen, surrounded by a penumbra that brightens \
    with the share of the light that is seen).",
    render,
};

/// The area light collapsed to one point light at its centre, with the same total intensity.
///
/// `lights` are the point lights of the area light's grid, whose centre is
/// their mean position.
fn point_light_at_centre(lights: &[Light]) -> Light {
    let (mut sum_position, mut sum_intensity) = (Vec3::ZERO, Vec3::ZERO);
    for light in lights {
        if let Light::Point {
            position,
            intensity,
        } = *light
        {
            sum_position += position;
            sum_intensity += intensity;
        }
    }
    Light::Point {
        position: sum_position / lights.len() as f32,
        intensity: sum_intensity,
    }
}

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut scene = load_scene("shadows.json")?;
    scene.sampler = Sampler::Adaptive {
        threshold: 0.03,
        max_level: 1,
    };
    let soft = scene.render(&RenderConfig::default()).image;
    let centre = point_light_at_centre(&scene.tracer.world.lights);
    scene.tracer.world.lights = vec![centre];
    let hard = scene.render(&RenderConfig::default()).image;
    let path = out_dir.join(format!("{}.png", FIGURE.name));
    write_png(&grid(&[hard, soft], 2, 4, [1.0; 3]), &path)?;
    Ok(FigureOutput::files(vec![path]))
}
// ANCHOR_END: render
