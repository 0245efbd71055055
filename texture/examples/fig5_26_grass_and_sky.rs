//! Fig. 5.26: grass and sky made of Perlin noise (section 5.4).
//!
//! Two ray-traced planes and no image at all: the ground `y = 0` carries the
//! procedural `Grass` (two greens mixed by fBm, with fine turbulence
//! for the blades) and a cloud layer `y = 40` the procedural `Sky` (blue,
//! with white where fBm of 6 octaves rises above a threshold). Each is a
//! `TextureHook` on a raytrace `Plane`, whose (u, v) are its in-plane
//! coordinates (x, z); a `LinearMap` scales them to (s, t) (one grass unit
//! per 4 m, one cloud unit per 60 m). The sun is a point light far away,
//! below the cloud layer so that the layer does not shadow the ground; the
//! clouds are lit by the ambient term alone (Ka = 1, Kd = 0: they show their
//! texture's colour). 3 × 3 supersampling.
//!
//! What to look for: the texture shrinks with distance, as it must on a
//! plane in perspective, and both layers fade into a smooth average towards
//! the horizon, where one pixel covers many noise cells and the nine rays
//! of the supersampling average them (with one ray per pixel the horizon
//! would sparkle: the aliasing of section 5.4.3).
//!
//! `cargo run --release -p texture --example fig5_26_grass_and_sky`
//! writes `out/texture/fig5_26_grass_and_sky.png`.
//!
//! The scene and the rendering are library code: `texture::figures::fig5_26_grass_and_sky`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&texture::figures::fig5_26_grass_and_sky::FIGURE)
}
