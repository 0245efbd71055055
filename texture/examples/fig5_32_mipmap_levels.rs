//! Fig. 5.32: the mipmap pyramid: each level halves the sides and each of its texels is the average of 2 × 2 texels of the level below.
//!
//! `cargo run -p texture --example fig5_32_mipmap_levels` writes
//! `out/texture/fig5_32_mipmap_levels.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&texture::figures::fig5_32_mipmap_levels::FIGURE)
}
