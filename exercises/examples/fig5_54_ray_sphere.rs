//! Fig. 5.54 (exercise 10): the geometric ray-sphere test: the ray R from P along D, the foot E of the perpendicular from O, and the hit P_i.
//!
//! `cargo run -p exercises --example fig5_54_ray_sphere` writes
//! `out/exercises/fig5_54_ray_sphere.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&exercises::figures::fig5_54_ray_sphere::FIGURE)
}
