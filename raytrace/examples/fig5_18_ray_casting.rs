//! Fig. 5.18: ray casting only, to compare with Whitted's ray tracing (sections 5.3.1-5.3.2).
//!
//! Extends `fig5_17_glass_and_mirror`: the same scene file, with MAXDEPTH
//! set to 1, so that only the primary ray of each pixel is traced. It still
//! sends a **shadow ray** to each light from the point it hits (shadows are
//! part of the local colour, Eqs. 5.15-5.16), but no reflected and no
//! transmitted ray. What to look for, against Fig. 5.17:
//!
//! - the mirror sphere is its dull local colour (Kd = 0.08) and its two
//!   highlights: nothing is reflected in it;
//! - the glass sphere is nearly black (Kd = 0.05) with highlights: nothing is
//!   seen through it, and it still casts a full shadow;
//! - the floor, whose material has neither ks nor kt, is the same in both.
//!
//! `cargo run --release -p raytrace --example fig5_18_ray_casting`
//! writes `out/raytrace/fig5_18_ray_casting.png`.
//!
//! The scene and the rendering are library code: `raytrace::figures::fig5_18_ray_casting`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::fig5_18_ray_casting::FIGURE)
}
