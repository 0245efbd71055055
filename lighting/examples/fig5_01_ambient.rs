//! Fig. 5.1: a sphere lit by ambient light only, Eqs. (5.1)-(5.2).
//!
//! Every point reflects `K_a·I_a` whatever its normal, so the sphere is a flat
//! disk: ambient light alone gives no sense of shape. Three spheres, with
//! Ka = 0.2, 0.5 and 1.0 under the same I_a, differ only in brightness.
//!
//! `cargo run --release -p lighting --example fig5_01_ambient` writes
//! `out/lighting/fig5_01_ambient.png`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::fig5_01_ambient::FIGURE)
}
