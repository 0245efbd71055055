//! Fig. 5.21: hard and soft shadows (section 5.3.3 and the text after Fig. 5.21).
//!
//! The scene file `raytrace/assets/shadows.json`: a blue sphere floating
//! above a plain floor, lit by a 2 × 2 square area light that the tracer
//! models as a grid of 12 × 12 point lights, each with 1/144 of the light's
//! intensity (`raytrace::tracer::AreaLight`). Left, the same total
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
//!
//! The scene and the rendering are library code: `raytrace::figures::fig5_21_shadows`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::fig5_21_shadows::FIGURE)
}
