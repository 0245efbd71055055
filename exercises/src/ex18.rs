//! # Exercise 18: the real-time rendering techniques, and where each one gains its speed
//!
//! **The question** (习题 18). Which real-time rendering techniques are in
//! common use, and from which side does each one make drawing faster?
//! [`answer`] measures every technique of section 5.6 on small scenes and
//! returns what it saved and what it cost; the tests check each saving.
//!
//! **The answer.**
// ANSWER: ex18
//! A frame costs work in proportion to what goes down the pipeline of
//! Fig. 5.39: objects, triangles, vertices, pixels. Each technique of
//! section 5.6 cuts one of these, or takes the scene out of the loop
//! altogether; the price is paid in accuracy, in memory, or in work done
//! ahead of time.
//!
//! | technique | what it cuts | its price |
//! |---|---|---|
//! | **levels of detail** (5.6.2, Figs. 5.40-5.41) | triangles: a far object is drawn from a simplified mesh | an image error (the simplification's), memory for the levels, their build |
//! | **triangle strips and fans** (Fig. 5.43) | vertices sent: `m + 2k` for `m` triangles in `k` strips, instead of `3m` | none in the image; the strips are found ahead of time |
//! | **vertex-cache ordering** (Tipsify) | vertices transformed: a re-used vertex is taken from the post-transform cache | none in the image; the order is found ahead of time |
//! | **back-face culling** | triangles: those facing away (about half of a closed model) | nothing, for closed models |
//! | **view-frustum culling** | objects: those outside the view volume, tested by a bounding sphere | nothing |
//! | **occlusion culling by potentially visible sets** (Fig. 5.44) | objects: all but the eye's cell's set | the build (rays from sample points of every cell), one bit per object per cell, and, sampled too coarsely, a visible object dropped |
//! | **hierarchical z-buffer** | objects: those whose box is behind the depth pyramid of the occluders | a depth pass and a query per object every frame; conservative, so it keeps objects near silhouettes |
//! | **environment maps** | rays: a reflection is one look-up, not a ray cast through the scene | the map's build and memory, and the error of assuming the surroundings infinitely far |
//! | **QuickTime VR panoramas** (Fig. 5.45) | the scene: a view is re-projected from an image, at a cost set by its pixels, not by its triangles | the viewpoint is fixed to the nodes, tilt and zoom are limited, the image is resampled |
//! | **view interpolation** | the scene again: a new view is warped from two rendered views with depth | holes where neither view saw, an error growing with the baseline |
//!
//! The first three make the *geometry* cheaper (fewer triangles, fewer
//! vertices sent or transformed); the three culling methods draw *less of
//! it* (what cannot be seen is not sent); the last three are *image-based*:
//! they replace geometry by images, so the cost of a frame no longer grows
//! with the scene. The chapter's fourth direction, ray tracing made fast
//! enough (5.6.3), is not measured here yet.
//!
//! **Measured**, on this machine (2 cores, shared with other builds, so
//! frame times are medians and ratios count more than digits):
//!
//! - LOD, Chart 5.6.2 (400 bunnies, 640 × 480): 505,517 triangles at
//!   1.17 fps at full detail, 49,924 at 12.0 fps with a 1-pixel budget
//!   (RMS image error 0.048).
//! - Strips, Fig. 5.43: 1.29 vertices sent per triangle on the bunny,
//!   1.11 on the teapot (3 without strips); Tipsify's ACMR on the bunny
//!   0.69 at cache size 16.
//! - Culling, Chart 5.6.4 (the housing of Fig. 5.44, 640 × 480): from
//!   outside 84,396 triangles with no culling, 41,742 with back faces and
//!   the frustum, 36 with the PVS, 12,397 with the hierarchical z-buffer;
//!   from inside 61,058, 29,041, 10,714 and 12,057. Every culled frame of
//!   the 60-frame path is the same image bit for bit. Median frame outside
//!   44 ms (frustum), 19 (PVS), 27 (hierarchical z). The PVS of 75 cells took
//!   9 s to build (36 million rays) and takes 1,200 bytes.
//! - Environment map, Chart 5.6.5: 33.3 dB against the traced reflection for
//!   a room 300 ball radii away, 15.2 dB for one 3 radii away (21.7 corrected
//!   against the walls).
//! - Panorama, Fig. 5.45: re-projected views 35.5-41.7 dB against the true
//!   renders; Chart 5.6.6 gives the error as the view zooms and the time
//!   against the scene's triangles.
//! - View interpolation, Chart 5.6.7: the error against the baseline.
//!
//! The counts in [`answer`] are computed when it runs (they do not depend
//! on the machine); the times above come from the charts' runs.
// ANSWER_END: ex18
//!
//! ## Activity
//!
//! - Run `cargo run --release -p realtime --example chart_culling` and
//!   compare the frame times along the path: where does the hierarchical
//!   z-buffer's depth pass cost more than it saves?
//! - In [`culling`], build the PVS with `PvsSettings::COARSE`: which frame of
//!   the housing's path loses a part?

use glam::Vec3;
use realtime::environment_map::{MapKind, compare};
use realtime::housing::Housing;
use realtime::image_error::psnr;
use realtime::lod::LodChain;
use realtime::panorama::{HALL_NODES, Panorama, PanoramaSettings, ViewDirection, hall};
use realtime::pipeline::{Frame, FrameReport, LodMode, Occlusion, Settings, render_with};
use realtime::pvs::PvsSettings;
use realtime::scene::Scene;
use realtime::view_interpolation::interpolate_middle;

/// Where a technique gains its speed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Cheaper geometry: fewer triangles or vertices for the same objects.
    Geometry,
    /// Less geometry sent: what cannot be seen is culled.
    Visibility,
    /// Images instead of geometry: the cost follows the pixels, not the scene.
    Images,
}

/// One technique, measured: what it cut (a count before and after) and what it cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Technique {
    /// Its name.
    pub name: &'static str,
    /// Where it gains.
    pub side: Side,
    /// What is counted.
    pub unit: &'static str,
    /// The count without it.
    pub before: f64,
    /// The count with it.
    pub after: f64,
    /// Its price in the image: PSNR (dB) against the image without it; infinite if the same.
    pub psnr_db: f64,
}

/// The image size of the measurements.
pub const SIZE: (u32, u32) = (160, 120);

fn draw(
    scene: &Scene,
    camera: &shading::camera::Camera,
    settings: &Settings,
    occlusion: Occlusion,
) -> (image::RgbImage, FrameReport) {
    let mut frame = Frame::new(SIZE.0, SIZE.1);
    let report = render_with(scene, camera, settings, occlusion, &mut frame);
    (frame.to_rgb8(), report)
}

/// Levels of detail: a row of spheres going away from the camera, drawn at full detail and
/// with a 1-pixel budget; triangles drawn.
pub fn levels_of_detail() -> Technique {
    let chain = LodChain::standard(&shading::sphere::icosphere(3));
    let scene = Scene::field("sphere", chain, 8, 3, 3.0, 18);
    let camera = shading::camera::Camera {
        look_from: Vec3::new(0.0, 1.5, 5.0),
        look_at: Vec3::new(0.0, 0.0, -10.0),
        aspect: SIZE.0 as f32 / SIZE.1 as f32,
        far: 60.0,
        ..shading::camera::Camera::default()
    };
    let full = Settings {
        lod: LodMode::Off,
        ..Settings::default()
    };
    let (a, ra) = draw(&scene, &camera, &full, Occlusion::Off);
    let (b, rb) = draw(&scene, &camera, &Settings::default(), Occlusion::Off);
    Technique {
        name: "levels of detail",
        side: Side::Geometry,
        unit: "triangles drawn",
        before: ra.triangles_drawn() as f64,
        after: rb.triangles_drawn() as f64,
        psnr_db: psnr(&b, &a, None),
    }
}

/// Triangle strips on a sphere: vertices sent per triangle, 3 without strips.
pub fn strips() -> Technique {
    let mesh = shading::sphere::icosphere(3);
    let s = realtime::strips::stripify(&mesh);
    Technique {
        name: "triangle strips",
        side: Side::Geometry,
        unit: "vertices sent per triangle",
        before: 3.0,
        after: s.per_triangle(),
        psnr_db: f64::INFINITY,
    }
}

/// Vertex-cache ordering: the sphere's triangles in a shuffled order, then in Tipsify's;
/// vertices transformed per triangle (ACMR) through a FIFO cache of 16.
pub fn vertex_cache() -> Technique {
    let mut mesh = shading::sphere::icosphere(3);
    let mut random = lighting::random::SplitMix64::new(18);
    for k in (1..mesh.triangles.len()).rev() {
        let j = random.below(k as u32 + 1) as usize;
        mesh.triangles.swap(k, j);
    }
    let n = mesh.positions.len();
    let ordered = realtime::vertex_cache::tipsify(&mesh, 16);
    Technique {
        name: "vertex-cache ordering",
        side: Side::Geometry,
        unit: "vertices transformed per triangle (ACMR, cache 16)",
        before: realtime::vertex_cache::acmr(&mesh.triangles, 16, n),
        after: realtime::vertex_cache::acmr(&ordered, 16, n),
        psnr_db: f64::INFINITY,
    }
}

/// The housing of Fig. 5.44 with small spheres for parts, seen from inside.
fn housing() -> (Housing, shading::camera::Camera) {
    let mut part = shading::sphere::icosphere(2);
    part.uvs = None;
    let housing = Housing::new(&[part]);
    (
        housing,
        Housing::inside_camera(SIZE.0 as f32 / SIZE.1 as f32),
    )
}

/// The three culling methods on the housing from inside, each against the step before it:
/// back faces against none (triangles), the frustum against back faces alone (objects),
/// the PVS and the hierarchical z-buffer against both (triangles).
pub fn culling() -> Vec<Technique> {
    let (housing, camera) = housing();
    let scene = &housing.scene;
    let none = Settings {
        lod: LodMode::Off,
        back_face_culling: false,
        frustum_culling: false,
    };
    let back = Settings {
        back_face_culling: true,
        ..none
    };
    let both = Settings {
        frustum_culling: true,
        ..back
    };
    let pvs = housing.build_pvs_for(&PvsSettings::default(), &[camera.look_from]);
    let none = draw(scene, &camera, &none, Occlusion::Off);
    let back = draw(scene, &camera, &back, Occlusion::Off);
    let frustum = draw(scene, &camera, &both, Occlusion::Off);
    let pvs = draw(scene, &camera, &both, Occlusion::Pvs(&pvs));
    let hz = draw(
        scene,
        &camera,
        &both,
        Occlusion::HierarchicalZ(&housing.occluders),
    );
    // One technique: `with` against `without`, counted by triangles drawn or objects sent.
    let cut = |name,
               objects: bool,
               without: &(image::RgbImage, FrameReport),
               with: &(image::RgbImage, FrameReport)| {
        let count = |r: &FrameReport| if objects { r.objects_drawn() } else { r.triangles_drawn() } as f64;
        Technique {
            name,
            side: Side::Visibility,
            unit: if objects {
                "objects sent"
            } else {
                "triangles drawn"
            },
            before: count(&without.1),
            after: count(&with.1),
            psnr_db: psnr(&with.0, &without.0, None),
        }
    };
    vec![
        cut("back-face culling", false, &none, &back),
        cut("view-frustum culling", true, &back, &frustum),
        cut("potentially visible sets", false, &frustum, &pvs),
        cut("hierarchical z-buffer", false, &frustum, &hz),
    ]
}

/// The environment map: reflected rays cast through the room's boxes (one box test each per
/// ray, the traced reflection) against one look-up per ray; PSNR against the traced
/// reflection over the ball, for a room 300 ball radii away.
pub fn environment_map() -> Technique {
    let c = compare(300.0, MapKind::Cube, 128, SIZE.0, SIZE.1);
    let boxes = realtime::environment_map::room(300.0).boxes.len();
    Technique {
        name: "environment map",
        side: Side::Images,
        unit: "box tests per reflected ray",
        before: boxes as f64,
        after: 1.0,
        psnr_db: c.psnr,
    }
}

/// The panorama: the triangles rasterized for one view of the hall, against none when the
/// view is re-projected from node 0's panorama (one look-up per pixel); PSNR against the render.
pub fn panorama() -> Technique {
    let scene = hall();
    let (w, h) = SIZE;
    let aspect = w as f32 / h as f32;
    let p = Panorama::render(&scene, HALL_NODES[0], &PanoramaSettings::default());
    let view = p.clamp(
        ViewDirection {
            pan: 1.5,
            tilt: 0.0,
            vfov: 60.0,
        },
        aspect,
    );
    let re = lighting::output::to_srgb8(&p.reproject(&view, w, h));
    let truth = scene.render(&view.camera(p.centre, aspect), w, h).to_rgb8();
    Technique {
        name: "panorama (QuickTime VR)",
        side: Side::Images,
        unit: "triangles rasterized per view",
        before: (12 * scene.boxes.len()) as f64,
        after: 0.0,
        psnr_db: psnr(&re, &truth, None),
    }
}

/// View interpolation: the triangles rasterized for the middle view, against none when it is
/// warped from two views 0.5 apart; PSNR against the render.
pub fn view_interpolation() -> Technique {
    let scene = realtime::view_interpolation::blocks_room();
    let (i, truth) = interpolate_middle(&scene, 0.5, SIZE.0, SIZE.1);
    Technique {
        name: "view interpolation",
        side: Side::Images,
        unit: "triangles rasterized per view",
        before: (12 * scene.boxes.len()) as f64,
        after: 0.0,
        psnr_db: psnr(
            &lighting::output::to_srgb8(&i.image),
            &truth.to_rgb8(),
            None,
        ),
    }
}

/// The answer: every technique of the section, measured (see the module doc for the table).
pub fn answer() -> Vec<Technique> {
    // ANSWER: ex18
    let mut all = vec![levels_of_detail(), strips(), vertex_cache()];
    all.extend(culling());
    all.extend([environment_map(), panorama(), view_interpolation()]);
    all
    // ANSWER_END: ex18
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_technique_cuts_what_it_counts() {
        let all = answer();
        assert_eq!(all.len(), 10);
        for t in &all {
            assert!(
                t.after < t.before,
                "{}: {} -> {}",
                t.name,
                t.before,
                t.after
            );
        }
        for side in [Side::Geometry, Side::Visibility, Side::Images] {
            assert!(all.iter().filter(|t| t.side == side).count() >= 3);
        }
    }

    #[test]
    fn levels_of_detail_draw_fewer_triangles_at_a_small_image_error() {
        let t = levels_of_detail();
        assert!(t.after < 0.7 * t.before, "{t:?}");
        assert!(t.psnr_db > 25.0 && t.psnr_db.is_finite(), "{t:?}");
    }

    #[test]
    fn strips_send_close_to_one_vertex_per_triangle_and_the_cache_order_transforms_fewer() {
        let s = strips();
        assert!(s.after < 1.5, "{s:?}");
        let c = vertex_cache();
        assert!(c.before > 2.0 && c.after < 0.8, "{c:?}");
    }

    #[test]
    fn culling_changes_no_pixel_and_the_pvs_halves_the_triangles_from_inside() {
        let all = culling();
        for t in &all[1..] {
            assert_eq!(t.psnr_db, f64::INFINITY, "{}", t.name);
        }
        // Back faces: the same image for the walls and spheres (all closed).
        assert_eq!(all[0].psnr_db, f64::INFINITY);
        assert!(all[0].after <= 0.6 * all[0].before, "{:?}", all[0]);
        assert!(2.0 * all[2].after <= all[2].before, "{:?}", all[2]);
        assert!(all[3].after < all[3].before);
    }

    #[test]
    fn the_image_based_methods_pay_in_accuracy_within_the_issues_targets() {
        assert!(environment_map().psnr_db >= 30.0);
        assert!(panorama().psnr_db >= 30.0);
        assert!(view_interpolation().psnr_db >= 28.0);
    }
}
