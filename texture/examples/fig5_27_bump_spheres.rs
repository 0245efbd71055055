//! Fig. 5.27: bump-mapped spheres, a regular bump and a noise bump (section 5.4.2).
//!
//! Three unit spheres ray traced by raytrace's Whitted tracer, one point
//! light, 3 × 3 supersampling. Left, the plain sphere; middle, a regular
//! pattern of dimples `P = A·sin(2π·20u)·sin(2π·10v)`, A = 0.01 (`Dimples`, the
//! slopes analytic); right, a noise bump, `P = A·fBm(6·S(u, v))`, A = 0.012, Perlin's
//! fBm of 4 octaves evaluated at the sphere's point (so there is no seam),
//! its slopes by central differences (`BumpFn`). Each bump is a
//! `BumpHook` that replaces the tracer's normal by Blinn's n' of
//! Eq. (5.18). The bottom row magnifies 4 × (nearest neighbour) the upper
//! right limb of each sphere.
//!
//! What to look for:
//!
//! - the dimples and the noise catch the light and break up the highlight,
//!   as real bumps would: lit on the side facing the light, dark on the side
//!   facing away;
//! - **the silhouette stays smooth**: the magnified limbs are the same arc
//!   on all three, because a bump map changes the normal, never the surface.
//!   The example checks it: the set of pixels that show the background is
//!   identical, pixel for pixel, with and without the bumps.
//!
//! `cargo run --release -p texture --example fig5_27_bump_spheres`
//! writes `out/texture/fig5_27_bump_spheres.png`.
//!
//! The scene and the rendering are library code: `texture::figures::fig5_27_bump_spheres`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&texture::figures::fig5_27_bump_spheres::FIGURE)
}
