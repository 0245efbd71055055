//! Chart: how close and how fast is every texture-antialiasing method of
//! section 5.4.3, on the receding-checkerboard benchmark
//! (`shared/bench/texture-checkerboard.md`, `texture::checkerboard`).
//!
//! - **Scene:** a checkerboard plane receding to the horizon at the top edge
//!   of a 512 × 256 image; texture 512 × 512 (64 texels per check), and a
//!   second run with 128 × 128 (16 per check, so that the near rows magnify).
//! - **Methods:** point, bilinear, Crow's four corners, mip-nearest (OpenGL
//!   λ), trilinear (OpenGL λ and pbrt's), the summed-area table, EWA, k × k
//!   ordered-grid supersampling with point samples (k = 2, 3, 4, 8, 16),
//!   3 × 3 with a trilinear lookup per sample, 32 × 32 jittered.
//! - **Ground truth:** the box-filtered pixel integral of the analytic
//!   checkerboard, exact along x, 1024 stratified jittered samples along y
//!   (8192 in rows 0-31). It is computed with two seeds; the RMSE of their
//!   difference over √2 is its own noise σ, printed and checked to be well
//!   under the smallest error measured.
//! - **Error:** the RMSE over all pixels (the chart and `chart_texture_filtering.csv`);
//!   the detail CSV adds the RMSE of the far (rows 0-31), middle (32-127)
//!   and near (128-255) bands, the mean signed error, the PSNR and the texel
//!   reads per pixel, for both texture sizes.
//! - **Time:** seconds per frame, the fastest of a few renders on all cores
//!   (rows in parallel), in the build you run (use `--release`).
//!
//! What to look for (errors are deterministic; times were measured on a
//! shared 2-core machine under load and move by up to 2x between runs;
//! RMSE over all pixels, then far / middle / near bands, texture 512²):
//!
//! - **No filtering aliases:** point 0.197 (far band 0.457: the moiré is
//!   as wrong as a coin toss), bilinear 0.185 (it smooths the near edges,
//!   0.039, but is no help where a pixel covers many texels), Crow's four
//!   corners 0.162 (far 0.30, but *worse* than point in the middle band:
//!   four samples at the corners are still far too few).
//! - **Mipmaps** cut the error by 2.5 for 4-8 reads and a few milliseconds per
//!   frame (5-8 ms on the shared 2-core machine): mip-nearest 0.080, trilinear 0.077 (OpenGL's λ); pbrt's λ, one
//!   level blurrier, 0.128. What is left is the isotropic blur: far band 0.149.
//! - **The summed-area table** (36 table reads) 0.058, and **EWA** (about 35
//!   texel reads, a Gaussian, not a box) 0.041, far band 0.076: the only
//!   single-lookup filter that keeps the grazing rows. EWA's near band (0.024)
//!   is worse than the SAT's (0.013) because its Gaussian is not the truth's box.
//! - **Supersampling** with point samples converges as about 1/k: 2 × 2
//!   0.109, 3 × 3 0.071, 4 × 4 0.056, 8 × 8 0.030, 16 × 16 0.016, at k²
//!   reads; 32 × 32 jittered (1024 reads, seconds per frame) 0.0031.
//! - **3 × 3 with a trilinear lookup per sample** 0.036 (57 reads): the best
//!   of Fig. 5.34's four panels (none 0.197, mipmap 0.077, 9x 0.071), close to
//!   8 × 8 point supersampling (0.030 with 64 reads) with 57 reads and one
//!   ninth of the samples.
//! - With the **128² texture** (16 texels per check, the near rows magnified)
//!   the point-sampled methods do not change (nearest-texel reconstruction is
//!   still exact), but every bilinear-based one blurs the sharp edges of the
//!   near checks: trilinear's near band goes from 0.019 to 0.062, 3 × 3 +
//!   trilinear from 0.012 to 0.064; the SAT (exact box over the texels) is
//!   unchanged, 0.058.
//! - The ground truth's own noise is σ = 1.3e-4, 24 times below the smallest
//!   error (jitter32's 3.1e-3).
//!
//! `cargo run --release -p texture --example chart_texture_filtering` writes
//! `out/texture/chart_texture_filtering.svg`, `.csv` (columns
//! `method,param,error,seconds`) and `chart_texture_filtering_detail.csv`.
//!
//! The scene and the rendering are library code: `texture::figures::chart_texture_filtering`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&texture::figures::chart_texture_filtering::FIGURE)
}
