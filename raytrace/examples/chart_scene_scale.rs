//! Chart 5.3.3: render time against the number of objects (1 to 100,000 spheres), brute force and every
//! acceleration structure, build included (section 5.3.5's motivation, measured). Writes
//! `out/raytrace/chart_scene_scale.svg` and `.csv`; run it with `--release` (about a minute).
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&raytrace::figures::chart_scene_scale::FIGURE)
}
