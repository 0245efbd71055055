//! # Exercise 1: local versus global illumination
//!
//! **The question** (习题 1). How does a *local* lighting model, one that
//! shades a point from the lights alone (Eq. (5.13)), differ from a
//! *global* one, which also lets light arrive from the other surfaces of the
//! scene (Whitted's model, Eq. (5.14), and radiosity)? Show the difference:
//! render one scene with each model, and the difference of the two images.
//!
//! **The answer.**
// ANSWER: ex01
//! A local model needs, at a point, only the point itself
//! (P, N, V, the material) and the lights:
//!
//! ```text
//! I = Ka·Ia·C + Σ f_i·I_i·(Kd·C·(N·L_i) + Ks·(N·H_i)^n)          (5.15), (5.16)
//! ```
//!
//! Every point is shaded on its own, which is why it fits a rasteriser's
//! pipeline and is cheap. A global model makes one point's colour depend on
//! the *other* surfaces: Whitted adds `ks·I_reflected + kt·I_transmitted`,
//! the colours that rays in the mirror and refraction directions bring back
//! from wherever they land (5.14); radiosity adds the diffuse light that
//! surfaces pass on to each other (section 5.5). The shadow factor `f_i` is
//! already a first step out of the local model (it asks the rest of the
//! scene whether the light is blocked), so the two
//! renders here both have shadows and differ only in the recursion:
//!
//! - **local**: ray casting, `max_depth = 1`: the primary ray's hit, shaded
//!   by (5.15) with shadow rays;
//! - **global**: Whitted's ray tracing of `spheres.json` (`max_depth = 8`,
//!   THRESHOLD 0.004).
//!
//! Measured at 160×120 by [`local_and_global`] (the tests check these facts):
//!
//! | | pixels | changed | mean change, changed pixels (max over R, G, B) | largest change |
//! |---|---|---|---|---|
//! | the whole image | 19,200 | 3,311 (17.2 %) | 0.22 | 0.59 |
//! | primary ray hits the mirror | 1,630 | 1,630 (all) | 0.19 | 0.59 |
//! | primary ray hits the glass | 1,681 | 1,681 (all) | 0.25 | 0.52 |
//! | primary ray hits the floor, the plastic sphere or nothing | 15,889 | 0 | 0 | 0 |
//!
//! The difference lives **only** where the eye sees the mirror or the glass:
//! every other surface has `ks = kt = 0`, so its colour is the local model's
//! whichever depth is allowed, bit for bit. In the local image the mirror is
//! a dull grey ball (Ka = 0.02, Kd = 0.08: almost black, with its
//! highlight) and the glass an almost black one (Ka = 0, Kd = 0.05); in the
//! global image the mirror shows the floor, the red sphere and the glass, and
//! the glass shows the floor behind it upside down. The difference image
//! (`ex01_difference.png`, ×2) is exactly those two discs: what the local
//! model leaves out. Light passed on *diffusely* (the red sphere tinting the
//! floor beside it) is in neither image: that needs radiosity.
// ANSWER_END: ex01
//!
//! ## Activity
//!
//! - Run `cargo test -p exercises ex01 -- --nocapture` and look at
//!   `out/exercises/ex01_local_global.png` (local, global, difference).
//! - Set the floor's `ks` to 0.3 in a copy of `spheres.json`. Which pixels
//!   change now, and why does the test
//!   `pixels_that_see_neither_mirror_nor_glass_are_identical` no longer hold
//!   for it?
//! - Render with `max_depth = 2`: which part of the difference appears
//!   first, and what needs the deeper levels? (Hint: how many surfaces does
//!   a ray cross to come out of the glass?)
//!
//! ## See also
//!
//! - [`raytrace::tracer`]: `RayTrace(R, ratio, depth)`, the global model.
//! - [`lighting::local`]: the local model, with and without shadows.
//! - [Exercise 6](crate::ex06): the minimal ray caster; [Exercise 12](crate::ex12):
//!   what the mirror and the glass add, ray by ray.

use lighting::output::LinearImage;
use raytrace::render::RenderConfig;
use raytrace::scene::{Scene, SceneConfig};
use std::path::Path;

/// The two renders of one scene and what separates them.
#[derive(Clone, Debug)]
pub struct LocalGlobal {
    /// Ray casting with shadows (`max_depth = 1`).
    pub local: LinearImage,
    /// Whitted's ray tracing at the scene's own `max_depth`.
    pub global: LinearImage,
    /// `|global − local|` per channel.
    pub difference: LinearImage,
    /// For each pixel, the index of the object its primary ray hits (`None`: nothing).
    pub primary_object: Vec<Option<usize>>,
}

/// How much the pixels of one group change from the local to the global render.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChangeStats {
    /// Pixels in the group.
    pub pixels: usize,
    /// Pixels whose colour changed at all.
    pub changed: usize,
    /// The mean over the changed pixels of the largest channel change.
    pub mean_change: f32,
    /// The largest channel change of any pixel.
    pub max_change: f32,
}

impl LocalGlobal {
    /// The change statistics of the pixels for which `select(primary object)` holds.
    pub fn stats(&self, select: impl Fn(Option<usize>) -> bool) -> ChangeStats {
        let (mut pixels, mut changed, mut sum, mut max) = (0, 0, 0.0f32, 0.0f32);
        for (p, &object) in self.difference.pixels().zip(&self.primary_object) {
            if !select(object) {
                continue;
            }
            pixels += 1;
            let d = p.0[0].max(p.0[1]).max(p.0[2]);
            if d > 0.0 {
                changed += 1;
                sum += d;
                max = max.max(d);
            }
        }
        ChangeStats {
            pixels,
            changed,
            mean_change: if changed > 0 {
                sum / changed as f32
            } else {
                0.0
            },
            max_change: max,
        }
    }
}

/// Renders the scene file at `path` at `width × height`, locally (depth 1) and globally (its own depth).
///
/// # Panics
/// If the scene file does not load.
pub fn local_and_global(path: &Path, width: u32, height: u32) -> LocalGlobal {
    // ANSWER: ex01
    let scene = crate::ex11::scene_at_size(path, width, height).expect("the scene parses");
    let base = path.parent().unwrap_or(Path::new("."));
    let mut scene: Scene = scene
        .build(&path.display().to_string(), base, &SceneConfig::default())
        .expect("the scene builds");
    let config = RenderConfig::default();
    let global = scene.render(&config).image;
    scene.tracer.settings.max_depth = 1;
    let local = scene.render(&config).image;
    let difference = LinearImage::from_fn(width, height, |x, y| {
        let (a, b) = (local.get_pixel(x, y).0, global.get_pixel(x, y).0);
        image::Rgb([0, 1, 2].map(|c| (b[c] - a[c]).abs()))
    });
    let view = scene.view();
    let primary_object = (0..height)
        .flat_map(|j| (0..width).map(move |i| (i, j)))
        .map(|(i, j)| {
            let ray = view.pixel_centre_ray(i, j);
            let eps = scene.tracer.settings.ray_epsilon;
            scene
                .tracer
                .world
                .closest_hit(&ray, eps, f32::INFINITY)
                .map(|(_, k)| k)
        })
        .collect();
    LocalGlobal {
        local,
        global,
        difference,
        primary_object,
    }
    // ANSWER_END: ex01
}

/// Writes `local | global | difference ×2` side by side as `out/exercises/ex01_local_global.png`, and the difference alone.
pub fn write_figure(renders: &LocalGlobal) -> Result<(), lighting::output::OutputError> {
    let dir = lighting::output::out_dir("exercises")?;
    let mut doubled = renders.difference.clone();
    doubled
        .pixels_mut()
        .for_each(|p| p.0 = p.0.map(|c| 2.0 * c));
    lighting::output::write_png(&doubled, &dir.join("ex01_difference.png"))?;
    let grid = lighting::output::grid(
        &[renders.local.clone(), renders.global.clone(), doubled],
        3,
        4,
        [1.0; 3],
    );
    lighting::output::write_png(&grid, &dir.join("ex01_local_global.png"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ex11::scene_path;
    use std::sync::OnceLock;

    /// `spheres.json`: objects 2 and 3 are the mirror and the glass.
    const MIRROR: usize = 2;
    const GLASS: usize = 3;

    fn renders() -> &'static LocalGlobal {
        static RENDERS: OnceLock<LocalGlobal> = OnceLock::new();
        RENDERS.get_or_init(|| local_and_global(&scene_path(), 160, 120))
    }

    #[test]
    fn pixels_that_see_neither_mirror_nor_glass_are_identical() {
        let r = renders();
        let others = r.stats(|o| o != Some(MIRROR) && o != Some(GLASS));
        assert!(others.pixels > 15_000);
        assert_eq!(others.changed, 0, "{others:?}");
    }

    #[test]
    fn every_pixel_that_sees_the_mirror_or_the_glass_changes() {
        let r = renders();
        let _ = write_figure(r);
        let whole = r.stats(|_| true);
        let mirror = r.stats(|o| o == Some(MIRROR));
        let glass = r.stats(|o| o == Some(GLASS));
        println!("whole image: {whole:?}\nmirror: {mirror:?}\nglass: {glass:?}");
        assert_eq!(mirror.changed, mirror.pixels);
        assert_eq!(glass.changed, glass.pixels);
        assert_eq!(whole.changed, mirror.changed + glass.changed);
        // About one pixel in seven; the glass changes more than the mirror on average.
        let share = whole.changed as f64 / whole.pixels as f64;
        assert!((0.10..0.20).contains(&share), "{share}");
        assert!(glass.mean_change > mirror.mean_change);
    }

    #[test]
    fn the_global_image_is_never_darker_than_the_local_one() {
        // Whitted only adds: ks·I_r + kt·I_t ≥ 0 on top of the same local colour.
        let r = renders();
        for (a, b) in r.local.pixels().zip(r.global.pixels()) {
            assert!((0..3).all(|c| b.0[c] >= a.0[c]), "{a:?} > {b:?}");
        }
    }
}
