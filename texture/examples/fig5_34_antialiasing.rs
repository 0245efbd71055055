//! Fig. 5.34 (section 5.4.3): the receding checkerboard without and with
//! antialiasing, 512 × 324 per panel, texture 512 × 512.
//!
//! Extends `fig5_30_texture_aliasing` (the same plane and camera, a taller
//! image whose bottom row looks 52° down). Four panels, left to right and
//! top to bottom:
//!
//! 1. **none:** point sampling at the pixel centre: moiré and noise towards
//!    the horizon;
//! 2. **mipmap:** trilinear filtering, λ by OpenGL's rule: the moiré is gone,
//!    but the far checks blur to grey early, because the mipmap's level
//!    follows the footprint's longer side (the depth direction) and blurs
//!    across too;
//! 3. **9x supersampling:** 3 × 3 point samples per pixel: the near and
//!    middle checks have clean edges, the far rows still alias (finer moiré);
//! 4. **9x + mipmap:** 3 × 3 samples with a trilinear lookup each (derivatives
//!    scaled by 1/3): each sample's footprint is a third as long, so the
//!    mipmap blurs less, and the nine samples average the rest. The best of
//!    the four, measured: the figure computes each panel's RMSE against the
//!    box-filtered truth of its own image (for the caption) and fails if the
//!    fourth is not the lowest. On the benchmark (512 × 256) one run gave
//!    0.036 against 0.197 (none), 0.077 (mipmap) and 0.071 (9x);
//!    `chart_texture_filtering` prints them and a test checks the order.
//!
//! `cargo run --release -p texture --example fig5_34_antialiasing` writes
//! `out/texture/fig5_34_antialiasing.png`.
//!
//! The scene and the rendering are library code: `texture::figures::fig5_34_antialiasing`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&texture::figures::fig5_34_antialiasing::FIGURE)
}
