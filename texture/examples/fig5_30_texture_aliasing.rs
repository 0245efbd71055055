//! Figs. 5.29-5.30 (section 5.4.3): the aliasing of a point-sampled texture.
//!
//! The receding checkerboard of the benchmark (`texture::checkerboard`):
//! a 512 × 512 checker texture (8 × 8 checks) on a plane that recedes to
//! the horizon at the top edge of a 512 × 256 image.
//!
//! - **Top:** point sampling, the nearest texel at each pixel centre. Near
//!   the bottom a check covers many pixels and the image is right; towards
//!   the horizon a pixel covers many checks, and the one texel each pixel
//!   picks is as good as random: the checks break into moiré (curved bands
//!   of false, larger checks) and then noise. That is aliasing: detail
//!   finer than the pixels masquerading as coarser detail.
//! - **Bottom:** what the pixels should show, each pixel's exact box-filtered
//!   average of the checkerboard (exact along x, 256 stratified samples along
//!   y here, 1024 in the far rows): the checks shrink and fade to a uniform
//!   grey at the horizon, where a pixel averages many of them.
//!
//! `cargo run --release -p texture --example fig5_30_texture_aliasing` writes
//! `out/texture/fig5_30_texture_aliasing.png`.
//!
//! The scene and the rendering are library code: `texture::figures::fig5_30_texture_aliasing`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&texture::figures::fig5_30_texture_aliasing::FIGURE)
}
