//! Fig. 5.25: the chapter's ray tracing framework scene: spheres, shadows and simple anti-aliasing (section 5.3).
//!
//! The scene file `raytrace/assets/spheres.json` exactly as written (a copy
//! of `shared/scenes/spheres.json`, the scene that POV-Ray renders for
//! `tests/povray_reference.rs`): a checkered floor, a red plastic sphere
//! (left), a mirror sphere (back) and a glass sphere (front right), two
//! point lights with hard shadows, MAXDEPTH 8, 640 × 480. The file asks for
//! one ray per pixel; this figure renders it with the framework's simple
//! anti-aliasing, 3 × 3 regular supersampling (the files' `ss3`), as the
//! `render` command's `--supersampling ss3` does.
//!
//! What to look for: everything the framework's parts add up to - local
//! Blinn-Phong colour, shadow rays, mirror reflection (the red sphere and the
//! floor in the mirror), refraction (the checker upside down in the glass),
//! and smooth edges, except at the horizon, where 3 × 3 rays per pixel are
//! still too few for the checker cells that shrink below a pixel (compare
//! `fig5_22_supersampling` and `chart_antialiasing`).
//!
//! `cargo run --release -p raytrace --example fig5_25_framework`
//! writes `out/raytrace/fig5_25_framework.png`.
//!
//! The scene and the rendering are library code: `raytrace::figures::fig5_25_framework`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::fig5_25_framework::FIGURE)
}
