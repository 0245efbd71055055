//! Fig. 5.31: one far pixel of the receding checkerboard prefiltered two ways, over the texel
//! grid with the pixel's pre-image outlined: (a) Catmull's subdivision into pieces that each
//! project within the pixel, (b) Crow's summed-area table over the pre-image's bounding box,
//! its four corner entries with their signs. Look how the pieces hug the thin pre-image while
//! the box takes in texels the pixel never sees; the lines under the panels give both averages
//! and the pixel's true one.
//!
//! `cargo run --release -p texture --example fig5_31_prefilter` writes
//! `out/texture/fig5_31_prefilter.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&texture::figures::fig5_31_prefilter::FIGURE)
}
