//! Fig. 5.13: Gouraud shading: (a) vertex normals as the average of the faces around each vertex, (b) intensities interpolated along a scan line.
//!
//! `cargo run -p shading --example fig5_13_gouraud_diagram` writes
//! `out/shading/fig5_13_gouraud_diagram.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&shading::figures::fig5_13_gouraud_diagram::FIGURE)
}
