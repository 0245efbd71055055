//! Fig. 5.28: granite as a colour texture, as a bump map, and as both (section 5.4).
//!
//! Extends `fig5_27_bump_spheres`: the same sphere and light (`SphereStudio`), now with one
//! procedural pattern, Perlin noise (`Granite`: thresholded fBm for the grains, turbulence for the relief), used
//! three ways. Left, as a **colour texture** only (`TextureHook`: C
//! becomes the granite's colour, dark, grey and pink crystals); middle, as a
//! **bump map** only (`BumpHook` with `P = A·turbulence`, A = 0.01, on a
//! grey sphere); right, **both**, one after the other (`HookChain`), so that
//! the crystals' colour and their relief line up. The pattern is looked up
//! at `(s, t) = (2u, v)` of the sphere's (longitude, latitude), so that a
//! noise cell is about as wide as it is tall.
//!
//! What to look for: the colour texture alone looks painted on, smooth
//! under the highlight; the bump alone looks like rough stone but of one
//! colour, its highlight broken into glints; together they read as polished
//! granite. The silhouette is the same smooth circle in all three (checked).
//!
//! `cargo run --release -p texture --example fig5_28_granite`
//! writes `out/texture/fig5_28_granite.png`.
//!
//! The scene and the rendering are library code: `texture::figures::fig5_28_granite`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&texture::figures::fig5_28_granite::FIGURE)
}
