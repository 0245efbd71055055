//! # Exercise 12: mirrors and transparency in the framework scene
//!
//! **The question** (习题 12). Starting from a ray-tracing program and the
//! pseudocode of section 5.3.2, add mirrors and transparency: the secondary
//! rays in the reflection direction (Exercise 7) and in the refraction
//! direction (Exercise 8), weighted by the material's ks and kt. Here the
//! program is the section's tracer and the scene is `spheres.json` (spheres
//! on a floor, with shadows); [`scene`] builds it in three stages, and the
//! tests compare the stages pixel by pixel and ray tree by ray tree.
//!
//! **The answer.**
// ANSWER: ex12
//! The framework scene is `spheres.json` with `ks = kt = 0`
//! everywhere ([`Variant::Framework`]); the scene file itself is the answer,
//! with a mirror (`ks = 0.8`) and a glass sphere (`ks = 0.1, kt = 0.9, η =
//! 1.5`). [`raytrace::tracer::Tracer`] adds, at each hit,
//!
//! ```text
//! I = local + ks·RayTrace(R, ratio·ks, depth + 1) + kt·RayTrace(T, ratio·kt, depth + 1)
//! R = D − 2(D·N)N                                  (Exercise 7)
//! T = r·D + (r·c − √(1 + r²(c² − 1)))·N, r = n_from/n_to, c = −D·N   (Exercise 8)
//! ```
//!
//! where a ray entering the glass uses `r = 1/η` and one leaving it `r = η`,
//! and `k = 1 + r²(c² − 1) < 0` (total internal reflection) traces the
//! mirror ray with weight 1 in its place.
//!
//! Measured at 160×120 (the tests check the facts behind these numbers):
//!
//! | scene | pixels changed from the row above | mean ray-tree size per pixel (rays, shadow rays included) |
//! |---|---|---|
//! | framework: `ks = kt = 0` | | 2.29 |
//! | + the mirror (`ks = 0.8`) | 1,603 (8.3 %), all on the mirror | 2.45 |
//! | + the glass (`kt = 0.9`, `ks = 0.1`) = `spheres.json` | 1,733 (9.0 %): the glass and the glass seen in the mirror | 3.80 |
//!
//! (27 of the mirror's 1,630 pixels do not change when the mirror is added:
//! they reflect the glass sphere where it is in shadow, black while it is
//! still opaque with Ka = 0.)
//!
//! The ray tree of one pixel (Fig. 5.20; [`raytrace::ray_tree`]) against
//! the depth limit MAXDEPTH, THRESHOLD 0.004:
//!
//! | MAXDEPTH | 1 | 2 | 3 | 4 | 5 | 6 | 7 | 8 |
//! |---|---|---|---|---|---|---|---|---|
//! | the middle pixel of the mirror | 3 | 4 | 4 | 4 | 4 | 4 | 4 | 4 |
//! | the middle pixel of the glass | 3 | 7 | 11 | 15 | 18 | 18 | 18 | 18 |
//!
//! (Each count includes the shadow rays: at depth 1 the primary ray and its
//! two shadow rays.)
//!
//! The mirror's tree stops growing at depth 2: at the middle of the mirror
//! the normal faces the eye, the reflected ray goes back up past the eye
//! and leaves the scene, a leaf that brings the background (and no shadow
//! rays: there is no hit to light). The glass's grows
//! until depth 5: every hit on the glass spawns a reflected ray (`ks = 0.1`)
//! and a transmitted one (`kt = 0.9`), and the weights along the path
//! (0.9, 0.9·0.1 = 0.09, 0.9·0.1·0.1 = 0.009, ...) fall below THRESHOLD
//! 0.004 after a few reflections inside; from then on MAXDEPTH no longer
//! matters. A binary tree of primary and secondary rays has at most
//! `2^D − 1` nodes. Over the whole image the total-internal-reflection
//! rule fires 0 times at 160×120 (in exact arithmetic a ray that entered a
//! sphere can always leave it; in f32 it can fail at the critical angle
//! near the rim, [`raytrace::tracer`]).
//!
//! **Energy.** With `ks + kt ≤ 1` Whitted's sum is a weighted average of
//! the children plus the local colour, so the pixel values stay bounded: by
//! `M·(1 + s + s² + … + s^(D−1))`, where `M` is the largest local colour or
//! background and `s ≤ 1` the largest `ks + kt` (1 for the glass on total
//! internal reflection). It is not bounded by 1: a highlight on the glass
//! adds `Ks·I_i` on top of what the glass lets through. At 80×60 the
//! brightest channel is 1.11 (a highlight on the glass), the bound 13.2:
//! true, and loose, because `s = 1` makes it grow with the depth.
// ANSWER_END: ex12
//!
//! ## Activity
//!
//! - Run `cargo test -p exercises ex12 -- --nocapture`, look at
//!   `out/exercises/ex12_variants.png`, and write the ray tree of the glass
//!   pixel as JSON (`RayNode::to_json`). Draw it as Fig. 5.20.
//! - Set the glass's `ks` to 0: how many rays does its tree have then, and
//!   why is it now a chain?
//! - Raise THRESHOLD to 0.1: which branches of the glass's tree disappear?
//!
//! ## See also
//!
//! - [`raytrace::tracer`], [`raytrace::ray_tree`].
//! - [Exercise 7](crate::ex07) and [Exercise 8](crate::ex08): the two directions.
//! - [Exercise 1](crate::ex01): the same difference as local versus global.

use lighting::output::LinearImage;
use raytrace::ray_tree::RayNode;
use raytrace::render::RenderConfig;
use raytrace::scene::{Scene, SceneConfig, SceneFile};

/// The three stages of the framework scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// Every material's ks and kt set to 0: spheres with shadows, ray casting's picture.
    Framework,
    /// The mirror's ks back (kt still 0 everywhere).
    Mirror,
    /// The scene file as written: the mirror and the glass.
    MirrorAndGlass,
}

/// `spheres.json` at `width × height` in the given variant.
///
/// # Panics
/// If the bundled scene does not load.
pub fn scene(variant: Variant, width: u32, height: u32) -> Scene {
    // ANSWER: ex12
    let path = &crate::ex11::scene_path();
    let mut file: SceneFile =
        crate::ex11::scene_at_size(path, width, height).expect("spheres.json parses");
    for m in file.materials.values_mut() {
        match variant {
            Variant::Framework => (m.k_r, m.k_t) = (0.0, 0.0),
            Variant::Mirror => m.k_t = 0.0,
            Variant::MirrorAndGlass => {}
        }
        if variant == Variant::Mirror && m.k_r < 0.5 {
            // Only the mirror keeps its ks (the glass's 0.1 goes with its kt).
            m.k_r = 0.0;
        }
    }
    file.build(
        "spheres.json",
        path.parent().unwrap(),
        &SceneConfig::default(),
    )
    .expect("spheres.json builds")
    // ANSWER_END: ex12
}

/// The ray tree of pixel `(i, j)` with MAXDEPTH set to `max_depth`.
pub fn ray_tree_at_depth(scene: &mut Scene, i: u32, j: u32, max_depth: u32) -> Option<RayNode> {
    scene.tracer.settings.max_depth = max_depth;
    scene.pixel_ray_tree(i, j)
}

/// The pixel nearest the middle of the pixels whose primary ray hits `object`.
///
/// # Panics
/// If no pixel sees it.
pub fn pixel_seeing(scene: &Scene, object: usize) -> (u32, u32) {
    let view = scene.view();
    let eps = scene.tracer.settings.ray_epsilon;
    let seen: Vec<(u32, u32)> = (0..scene.height)
        .flat_map(|j| (0..scene.width).map(move |i| (i, j)))
        .filter(|&(i, j)| {
            let hit =
                scene
                    .tracer
                    .world
                    .closest_hit(&view.pixel_centre_ray(i, j), eps, f32::INFINITY);
            hit.is_some_and(|(_, k)| k == object)
        })
        .collect();
    assert!(!seen.is_empty(), "no pixel sees object {object}");
    let n = seen.len() as f32;
    let (cx, cy) = seen.iter().fold((0.0, 0.0), |(x, y), &(i, j)| {
        (x + i as f32 / n, y + j as f32 / n)
    });
    *seen
        .iter()
        .min_by(|a, b| {
            let d = |p: &(u32, u32)| (p.0 as f32 - cx).powi(2) + (p.1 as f32 - cy).powi(2);
            d(a).total_cmp(&d(b))
        })
        .expect("not empty")
}

/// The mean ray-tree size (all rays, shadow rays included) over every pixel of `scene`.
pub fn mean_tree_size(scene: &Scene) -> f64 {
    let total: usize = (0..scene.height)
        .flat_map(|j| (0..scene.width).map(move |i| (i, j)))
        .map(|(i, j)| scene.pixel_ray_tree(i, j).map_or(0, |t| t.count()))
        .sum();
    total as f64 / f64::from(scene.width * scene.height)
}

/// Renders the three variants and writes them side by side as `out/exercises/ex12_variants.png`.
pub fn write_figure(width: u32, height: u32) -> Vec<LinearImage> {
    let images: Vec<LinearImage> = [Variant::Framework, Variant::Mirror, Variant::MirrorAndGlass]
        .map(|v| {
            scene(v, width, height)
                .render(&RenderConfig::default())
                .image
        })
        .into();
    let grid = lighting::output::grid(&images, 3, 4, [1.0; 3]);
    let _ = lighting::output::write_png(
        &grid,
        &lighting::output::out_dir("exercises")
            .expect("out/ of the workspace")
            .join("ex12_variants.png"),
    );
    images
}

#[cfg(test)]
mod tests {
    use super::*;
    use raytrace::ray_tree::RayKind;

    const FLOOR: usize = 0;
    const MIRROR: usize = 2;
    const GLASS: usize = 3;
    const SIZE: (u32, u32) = (160, 120);

    /// Rays of the tree that are not shadow rays.
    fn secondary_and_primary(tree: &RayNode) -> usize {
        tree.count() - tree.count_kind(RayKind::Shadow)
    }

    /// Whether a non-shadow ray of the tree hits one of `objects`.
    fn sees(tree: &RayNode, objects: &[usize]) -> bool {
        (tree.kind != RayKind::Shadow && tree.hit.is_some_and(|h| objects.contains(&h.object)))
            || tree.children.iter().any(|c| sees(c, objects))
    }

    #[test]
    fn a_floor_pixels_tree_is_its_primary_ray_and_shadow_rays_at_any_depth() {
        let mut s = scene(Variant::MirrorAndGlass, SIZE.0, SIZE.1);
        let (i, j) = pixel_seeing(&s, FLOOR);
        for depth in 1..=8 {
            let tree = ray_tree_at_depth(&mut s, i, j, depth).unwrap();
            assert_eq!(secondary_and_primary(&tree), 1);
            assert!(tree.count() <= 1 + 2, "two lights: at most two shadow rays");
        }
    }

    #[test]
    fn the_trees_grow_with_the_depth_limit_and_never_pass_it() {
        let mut s = scene(Variant::MirrorAndGlass, SIZE.0, SIZE.1);
        let mut table = Vec::new();
        for object in [MIRROR, GLASS] {
            let (i, j) = pixel_seeing(&s, object);
            let mut previous = 0;
            let mut row = Vec::new();
            for depth in 1..=8 {
                let tree = ray_tree_at_depth(&mut s, i, j, depth).unwrap();
                assert!(tree.max_level() <= depth);
                assert!(tree.count() >= previous, "depth {depth}");
                // A binary tree of primary and secondary rays.
                assert!(secondary_and_primary(&tree) < 1 << depth);
                // Every ray traced is at or above THRESHOLD.
                assert!(tree.min_weight() >= 0.004);
                previous = tree.count();
                row.push(tree.count());
            }
            table.push(row);
        }
        println!(
            "ray-tree sizes at depth 1..8: mirror {:?}, glass {:?}",
            table[0], table[1]
        );
        // At depth 1 there are no secondary rays at all.
        let (i, j) = pixel_seeing(&s, GLASS);
        let flat = ray_tree_at_depth(&mut s, i, j, 1).unwrap();
        assert_eq!(secondary_and_primary(&flat), 1);
        // The glass's tree keeps growing past the mirror's.
        assert!(table[1][7] > table[0][7]);
        assert!(table[1][7] > table[1][2]);
    }

    #[test]
    fn a_higher_threshold_prunes_the_glass_tree() {
        let mut s = scene(Variant::MirrorAndGlass, SIZE.0, SIZE.1);
        let (i, j) = pixel_seeing(&s, GLASS);
        let full = ray_tree_at_depth(&mut s, i, j, 8).unwrap();
        s.tracer.settings.min_weight = 0.1;
        let pruned = s.pixel_ray_tree(i, j).unwrap();
        assert!(pruned.count() < full.count());
        assert!(pruned.min_weight() >= 0.1);
    }

    #[test]
    fn without_ks_and_kt_the_recursion_changes_nothing() {
        let mut s = scene(Variant::Framework, 80, 60);
        let deep = s.render(&RenderConfig::default()).image;
        s.tracer.settings.max_depth = 1;
        let cast = s.render(&RenderConfig::default()).image;
        assert_eq!(deep, cast);
    }

    #[test]
    fn each_addition_changes_only_the_pixels_whose_rays_meet_it() {
        let images = write_figure(SIZE.0, SIZE.1);
        let (mut s, mut counts) = (scene(Variant::MirrorAndGlass, SIZE.0, SIZE.1), [0usize; 2]);
        s.tracer.settings.max_depth = 8;
        let mirror_only = scene(Variant::Mirror, SIZE.0, SIZE.1);
        let mut tir = 0;
        let mut sizes = [0usize; 3];
        let framework = scene(Variant::Framework, SIZE.0, SIZE.1);
        for (j, i) in (0..SIZE.1).flat_map(|j| (0..SIZE.0).map(move |i| (j, i))) {
            let tree = s.pixel_ray_tree(i, j).unwrap();
            let mirror_tree = mirror_only.pixel_ray_tree(i, j).unwrap();
            tir += tree.count_kind(RayKind::TotalInternalReflection);
            sizes[0] += framework.pixel_ray_tree(i, j).unwrap().count();
            sizes[1] += mirror_tree.count();
            sizes[2] += tree.count();
            for (k, (before, after, tree, objects)) in [
                (&images[0], &images[1], &mirror_tree, &[MIRROR][..]),
                (&images[1], &images[2], &tree, &[GLASS][..]),
            ]
            .into_iter()
            .enumerate()
            {
                if before.get_pixel(i, j) != after.get_pixel(i, j) {
                    counts[k] += 1;
                    assert!(sees(tree, objects), "pixel ({i}, {j}) changed");
                }
            }
        }
        let pixels = (SIZE.0 * SIZE.1) as f64;
        println!(
            "changed: +mirror {}, +glass {}; mean tree size {:.2} / {:.2} / {:.2}; TIR rays {tir}",
            counts[0],
            counts[1],
            sizes[0] as f64 / pixels,
            sizes[1] as f64 / pixels,
            sizes[2] as f64 / pixels
        );
        assert!(counts[0] > 1000 && counts[1] > 1000);
    }

    #[test]
    fn the_pixel_values_stay_within_the_geometric_bound() {
        let s = scene(Variant::MirrorAndGlass, 80, 60);
        let image = s.render(&RenderConfig::default()).image;
        let world = &s.tracer.world;
        // M: the largest local colour any surface can reach, or the background.
        let light_sum: glam::Vec3 = world
            .lights
            .iter()
            .map(|l| match l {
                lighting::Light::Point { intensity, .. } => *intensity,
                _ => glam::Vec3::ZERO,
            })
            .sum();
        let mut m = world.background.max_element();
        let mut s_max = 0.0f32;
        for o in &world.objects {
            let mat = &o.material;
            // Colours (the checker's too) are at most 1.
            let local = mat.k_a * world.ambient_light.max_element()
                + light_sum.max_element() * (mat.k_d + mat.k_s);
            m = m.max(local);
            // On total internal reflection the glass passes on weight 1.
            s_max = s_max
                .max(mat.k_r + mat.k_t)
                .max(if mat.k_t > 0.0 { 1.0 } else { 0.0 });
        }
        let depth = s.tracer.settings.max_depth as i32;
        let bound = m * (0..depth).map(|k| s_max.powi(k)).sum::<f32>();
        let brightest = image.pixels().flat_map(|p| p.0).fold(0.0f32, f32::max);
        println!("brightest {brightest}, bound {bound}");
        assert!(brightest <= bound);
        assert!(brightest > 1.0, "a highlight on the glass exceeds 1");
    }
}
