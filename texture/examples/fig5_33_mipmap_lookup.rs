//! Fig. 5.33: the colour of a pixel from a mipmap: its footprint gives λ, and trilinear filtering blends bilinear lookups in levels ⌊λ⌋ and ⌊λ⌋ + 1.
//!
//! `cargo run -p texture --example fig5_33_mipmap_lookup` writes
//! `out/texture/fig5_33_mipmap_lookup.svg`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&texture::figures::fig5_33_mipmap_lookup::FIGURE)
}
