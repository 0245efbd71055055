//! Fig. 5.36: the Cornell box by radiosity, flat patches and Gouraud-averaged display.
//!
//! The box of `shared/scenes/cornell_box.json` (`CornellBox::load`) cut
//! into patches of at most `PATCH_SIZE_MM` (about 1 100 patches), form
//! factors by the hemicube at N = `HEMICUBE_N`, the three colour channels
//! solved together by Gauss-Seidel (one `RadiositySystem` over RGB, F
//! stored once), and drawn from the file's camera twice: left, each patch
//! flat in its own radiosity; right, the vertex radiosities (area-weighted
//! means of the patches around each vertex) interpolated by Gouraud
//! shading. The red wall (+x in the data) is on the viewer's left. Light
//! reflected by the red and green walls tints the white floor, ceiling and
//! blocks next to them (colour bleeding), and the area light casts soft
//! shadows: a penumbra around each block, no hard edge.
//!
//! `cargo run --release -p radiosity --example fig5_36_cornell_box` writes
//! `out/radiosity/fig5_36_cornell_box.png` and prints the time of each stage.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&radiosity::figures::fig5_36_cornell_box::FIGURE)
}
