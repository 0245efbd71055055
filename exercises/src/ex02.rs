//! # Exercise 2: shading a mesh, flat, Gouraud or Phong
//!
//! **The question** (习题 2). Compare Gouraud shading with Phong shading;
//! here flat shading joins them. A polygon mesh stands in for a curved
//! surface, and it can be shaded *flat* (one colour per polygon, from its
//! face normal), with *Gouraud* (the lighting model at the vertices, the
//! colours interpolated over each polygon) or with *Phong* (the normals
//! interpolated, the lighting model at every pixel). What does each cost,
//! what does each get wrong, and when do the three agree? Use the teapot of
//! Figs. 5.12, 5.14 and 5.16.
//!
//! **Activity.** [`render_counted`] is the three methods of
//! [`shading::shade::render`] again, step for step, with counters: how many
//! times the lighting model is evaluated, how many fragments the rasterizer
//! shades (pixels that pass the depth test, counting a pixel again each time
//! a nearer triangle overwrites it) and how many pixels end up covered. A
//! test checks that it draws the same image as the crate's methods, bit for
//! bit, so the counts are those of the real thing. [`measure`] runs it on
//! the scene of Figs. 5.12, 5.14 and 5.16 (this module uses
//! [`shading::figures::fig5_12_flat`]): the teapot at 6 × 6 quads per patch,
//! 640 × 480, Phong's lighting model, one directional light. The error of
//! each image is measured against the same scene with the teapot
//! tessellated at 16 × 16 and Phong shaded (the reference image of
//! Fig. 5.16), on the pixels both cover; the highlight's height is the
//! brightest pixel of Phong's model minus Lambert's (the specular term
//! alone), whose exact top is `K_s = 0.8`.
//!
//! **The answer** (measured by [`measure`]; the tests recompute every number).
// ANSWER: ex02
//! The teapot has 2,304 triangles (48 of them of zero area, along the
//! patches' collapsed edges) and 1,568 vertices; the image has 307,200
//! pixels, of which it covers 79,353; the rasterizer shades 92,240
//! fragments for every method (each covered pixel 1.16 times: the handle,
//! spout and lid overlap the body).
//!
//! | method | lighting evaluations | one per | RMSE against the reference | highlight (exact 0.8) |
//! |---|---|---|---|---|
//! | flat | 2,256 | triangle with an area | 0.0771 | 0.517 |
//! | Gouraud | 1,568 | vertex | 0.0542 | 0.698 |
//! | Phong | 92,240 | fragment | 0.0179 | 0.800 |
//!
//! What the numbers say:
//!
//! - **Cost.** Flat shading evaluates the lighting model once per triangle
//!   (2,256: a zero-area triangle has no normal and covers no pixel),
//!   Gouraud once per vertex (1,568: the vertices of each patch's grid are
//!   shared by its triangles, 0.68 per triangle), Phong once per *fragment*
//!   (92,240), 59 times as often as Gouraud at this size, and growing with
//!   the image's area while the other two do not. What the rasterizer does
//!   per fragment (the depth test, the interpolation) is the same for all
//!   three; Phong shading adds a renormalisation and the lighting model to
//!   each, and interpolates six numbers (position and normal) instead of
//!   three (a colour) or none.
//! - **What each gets wrong.** Flat shading shows the facets: the largest
//!   error, and its highlight is a few facets at 65% of the height.
//!   Gouraud's image is smooth and its error 30% smaller, but the highlight
//!   is wrong: its peak (87% of the height here, where a vertex happens to
//!   lie near a mirror point) is smeared over the triangles around that
//!   vertex and takes their shape, and a highlight between vertices is
//!   lost. Phong shading keeps the highlight's full height and shape and has
//!   a third of Gouraud's error; what is left is mostly at the coarse
//!   silhouette and from the coarse mesh's slightly different surface,
//!   which no shading method can fix.
//! - **When they agree.** On a single planar triangle whose vertex normals
//!   are its face normal, lit by a directional light, the three methods give
//!   the same image (to rounding) with Lambert's model: `N` and `L` are the
//!   same everywhere, so there is nothing to interpolate. With Phong's
//!   model `V` changes across the triangle too, so they agree only when the
//!   viewer is far away as well (the tests put it 10⁴ triangle sizes away).
//!   A point light near the triangle, or a near viewer with a highlight,
//!   makes `L` or `V` vary, and then the three differ: flat shading cannot
//!   follow the variation at all, Gouraud only linearly.
// ANSWER_END: ex02
//!
//! See also: [`shading::flat`], [`shading::gouraud`],
//! [`shading::phong_shading`]; exercise 5 ([`crate::ex05`]) for the nine
//! combinations of Table 5.1 measured against an exact sphere.

use glam::Vec3;
use lighting::{Color, LightingModel};
use shading::ShadingMode;
use shading::camera::Camera;
use shading::clip::ClipVertex;
use shading::figures::fig5_12_flat;
use shading::raster::{FrameBuffer, Interpolation, Rasterizer};
use shading::shade::Scene;
use std::sync::atomic::{AtomicUsize, Ordering};

/// What one rendering cost.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    /// Evaluations of the lighting model ([`Scene::illuminate`]).
    pub lighting_evaluations: usize,
    /// Fragments shaded: pixels of a triangle that passed the depth test.
    pub fragments: usize,
}

/// Renders `scene` with `mode` exactly as [`shading::shade::render`] does, counting the work.
///
/// - flat: the lighting model at each triangle's centroid with its face
///   normal, before rasterizing (every triangle, seen or not);
/// - Gouraud: at each vertex with its vertex normal, then the colours
///   interpolated linearly on the screen;
/// - Phong: the positions and normals interpolated perspective-correctly,
///   and the lighting model at each fragment.
///
/// # Panics
/// For Gouraud and Phong shading, if the mesh has no vertex normals.
pub fn render_counted(
    scene: &Scene,
    camera: &Camera,
    mode: ShadingMode,
    target: &mut FrameBuffer<Color>,
) -> Counts {
    // ANSWER: ex02
    let lighting = AtomicUsize::new(0);
    let fragments = AtomicUsize::new(0);
    let illuminate = |position: Vec3, normal: Vec3| {
        lighting.fetch_add(1, Ordering::Relaxed);
        scene.illuminate(position, normal, camera.look_from)
    };
    let mesh = scene.mesh;
    let view_projection = camera.view_projection();
    let clip = |p: Vec3| view_projection * p.extend(1.0);
    match mode {
        ShadingMode::Flat => {
            let colours: Vec<Color> = (0..mesh.triangle_count())
                .map(|t| match mesh.face_normal(t) {
                    Some(normal) => {
                        let [a, b, c] = mesh.triangle_positions(t);
                        illuminate((a + b + c) / 3.0, normal)
                    }
                    None => Color::ZERO,
                })
                .collect();
            let vertices: Vec<ClipVertex<()>> = mesh
                .positions
                .iter()
                .map(|&p| ClipVertex {
                    position: clip(p),
                    varying: (),
                })
                .collect();
            Rasterizer::default().draw(target, &vertices, &mesh.triangles, |f| {
                fragments.fetch_add(1, Ordering::Relaxed);
                Some(colours[f.triangle])
            });
        }
        ShadingMode::Gouraud => {
            let vertices: Vec<ClipVertex<Color>> = mesh
                .positions
                .iter()
                .zip(scene.normals())
                .map(|(&p, &n)| ClipVertex {
                    position: clip(p),
                    varying: illuminate(p, n),
                })
                .collect();
            let rasterizer = Rasterizer {
                interpolation: Interpolation::ScreenLinear,
                ..Rasterizer::default()
            };
            rasterizer.draw(target, &vertices, &mesh.triangles, |f| {
                fragments.fetch_add(1, Ordering::Relaxed);
                Some(f.varying)
            });
        }
        ShadingMode::Phong => {
            let vertices: Vec<ClipVertex<(Vec3, Vec3)>> = mesh
                .positions
                .iter()
                .zip(scene.normals())
                .map(|(&p, &n)| ClipVertex {
                    position: clip(p),
                    varying: (p, n),
                })
                .collect();
            Rasterizer::default().draw(target, &vertices, &mesh.triangles, |f| {
                fragments.fetch_add(1, Ordering::Relaxed);
                let (position, normal) = f.varying;
                Some(illuminate(position, normal))
            });
        }
    }
    Counts {
        lighting_evaluations: lighting.into_inner(),
        fragments: fragments.into_inner(),
    }
    // ANSWER_END: ex02
}

/// One method on the figures' teapot: what it cost and how far it is from the reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement {
    /// The method.
    pub mode: ShadingMode,
    /// Its work with Phong's lighting model.
    pub counts: Counts,
    /// Pixels the coarse teapot covers.
    pub covered_pixels: usize,
    /// Root mean square error (linear RGB, the three channels) against the
    /// fine, Phong-shaded teapot, over the pixels both cover.
    pub rmse: f64,
    /// The highlight's height: the largest brightness (mean of R, G, B) of
    /// Phong's model minus Lambert's, the specular term alone.
    pub highlight: f64,
}

/// The numbers of the scene itself.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Workload {
    /// Triangles of the coarse teapot.
    pub triangles: usize,
    /// Its vertices.
    pub vertices: usize,
    /// Pixels of the image.
    pub pixels: usize,
    /// The reference's highlight height (the fine teapot, Phong shaded).
    pub reference_highlight: f64,
}

/// The brightness of a colour: the mean of its channels.
fn brightness(c: Color) -> f64 {
    f64::from(c.x + c.y + c.z) / 3.0
}

/// The figures' scene with lighting model `model`.
fn scene(figure: &fig5_12_flat::TeapotFigure, model: LightingModel) -> Scene<'_> {
    Scene {
        mesh: &figure.mesh,
        material: figure.material,
        model,
        ambient_light: figure.ambient_light,
        lights: &figure.lights,
    }
}

/// Renders the figures' scene (`figure`'s mesh, its camera) with `model` and `mode`.
fn draw(
    figure: &fig5_12_flat::TeapotFigure,
    model: LightingModel,
    mode: ShadingMode,
) -> (FrameBuffer<Color>, Counts) {
    let mut image = FrameBuffer::new(
        fig5_12_flat::WIDTH,
        fig5_12_flat::HEIGHT,
        fig5_12_flat::BACKGROUND,
    );
    let counts = render_counted(&scene(figure, model), &figure.camera, mode, &mut image);
    (image, counts)
}

/// The largest brightness of (Phong's model − Lambert's model) over the covered pixels.
fn highlight(phong: &FrameBuffer<Color>, lambert: &FrameBuffer<Color>) -> f64 {
    phong
        .pixels()
        .iter()
        .zip(lambert.pixels())
        .zip(phong.depths())
        .filter(|(_, d)| **d < 1.0)
        .map(|((p, l), _)| brightness(*p - *l))
        .fold(0.0, f64::max)
}

/// Shades the figures' teapot with each method, counting the work and measuring the error.
///
/// ```
/// let (workload, methods) = exercises::ex02::measure();
/// assert_eq!(workload.triangles, 2304);
/// assert_eq!(methods[1].counts.lighting_evaluations, workload.vertices); // Gouraud: one per vertex
/// ```
pub fn measure() -> (Workload, [Measurement; 3]) {
    // ANSWER: ex02
    let coarse = fig5_12_flat::TeapotFigure::new(fig5_12_flat::N);
    let fine = fig5_12_flat::TeapotFigure {
        mesh: shading::teapot::teapot(16),
        ..fig5_12_flat::TeapotFigure::new(fig5_12_flat::N)
    };
    let (reference, _) = draw(&fine, LightingModel::Phong, ShadingMode::Phong);
    let (reference_lambert, _) = draw(&fine, LightingModel::Lambert, ShadingMode::Phong);
    let methods = ShadingMode::ALL.map(|mode| {
        let (image, counts) = draw(&coarse, LightingModel::Phong, mode);
        let (lambert, _) = draw(&coarse, LightingModel::Lambert, mode);
        let (mut sum, mut both) = (0.0, 0usize);
        for (((c, r), d), dr) in image
            .pixels()
            .iter()
            .zip(reference.pixels())
            .zip(image.depths())
            .zip(reference.depths())
        {
            if *d < 1.0 && *dr < 1.0 {
                sum += f64::from((*c - *r).length_squared());
                both += 1;
            }
        }
        Measurement {
            mode,
            counts,
            covered_pixels: image.depths().iter().filter(|d| **d < 1.0).count(),
            rmse: (sum / (3 * both.max(1)) as f64).sqrt(),
            highlight: highlight(&image, &lambert),
        }
    });
    let workload = Workload {
        triangles: coarse.mesh.triangle_count(),
        vertices: coarse.mesh.vertex_count(),
        pixels: (fig5_12_flat::WIDTH * fig5_12_flat::HEIGHT) as usize,
        reference_highlight: highlight(&reference, &reference_lambert),
    };
    (workload, methods)
    // ANSWER_END: ex02
}

/// The largest difference, over pixels and channels, between two images of the same size.
///
/// ```
/// use shading::raster::FrameBuffer;
/// use glam::Vec3;
/// let a = FrameBuffer::new(2, 2, Vec3::ZERO);
/// let b = FrameBuffer::new(2, 2, Vec3::new(0.0, 0.5, 0.0));
/// assert_eq!(exercises::ex02::max_difference(&a, &b), 0.5);
/// ```
pub fn max_difference(a: &FrameBuffer<Color>, b: &FrameBuffer<Color>) -> f32 {
    a.pixels()
        .iter()
        .zip(b.pixels())
        .map(|(x, y)| (*x - *y).abs().max_element())
        .fold(0.0, f32::max)
}

/// One planar triangle in the plane z = 0, its vertex normals its face normal +z, seen from `distance` along +z.
///
/// The triangle `(−1, −1, 0)`, `(1, −1, 0)`, `(0, 1, 0)`; the camera's
/// field of view is set so that it fills most of a square image whatever
/// the distance. Returns the mesh and the camera.
pub fn planar_triangle(distance: f32) -> (shading::Mesh, Camera) {
    let mut mesh = shading::Mesh::from_triangles(
        vec![
            Vec3::new(-1.0, -1.0, 0.0),
            Vec3::new(1.0, -1.0, 0.0),
            Vec3::new(0.0, 1.0, 0.0),
        ],
        vec![[0, 1, 2]],
    );
    mesh.normals = Some(vec![Vec3::Z; 3]);
    let camera = Camera {
        look_from: Vec3::new(0.0, 0.0, distance),
        look_at: Vec3::ZERO,
        vup: Vec3::Y,
        vfov: 2.0 * (1.2 / distance).atan().to_degrees(),
        aspect: 1.0,
        near: 0.5 * distance,
        far: 2.0 * distance,
    };
    (mesh, camera)
}

/// The three methods' images of [`planar_triangle`] at `distance`, lit by `light` with `model`, 64 × 64.
pub fn planar_triangle_images(
    distance: f32,
    light: lighting::Light,
    model: LightingModel,
) -> [FrameBuffer<Color>; 3] {
    // ANSWER: ex02
    let (mesh, camera) = planar_triangle(distance);
    let lights = [light];
    let scene = Scene {
        mesh: &mesh,
        material: lighting::Material {
            k_s: 0.8,
            shininess: 20.0,
            ..lighting::Material::default()
        },
        model,
        ambient_light: Color::splat(0.2),
        lights: &lights,
    };
    ShadingMode::ALL.map(|mode| {
        let mut image = FrameBuffer::new(64, 64, Color::ZERO);
        shading::shade::render(&scene, &camera, mode, &mut image);
        image
    })
    // ANSWER_END: ex02
}

#[cfg(test)]
mod tests {
    use super::*;
    use lighting::Light;

    /// A directional light above the triangle, a little to the upper right.
    fn sun() -> Light {
        Light::Directional {
            to_light: Vec3::new(0.3, 0.3, 1.0).normalize(),
            intensity: Color::ONE,
        }
    }

    #[test]
    fn the_counted_methods_draw_the_same_images_as_the_crates_methods() {
        let figure = fig5_12_flat::TeapotFigure::new(fig5_12_flat::N);
        for mode in ShadingMode::ALL {
            let (counted, _) = draw(&figure, LightingModel::Phong, mode);
            let crates = figure.render(mode);
            assert!(counted == crates, "{mode:?}: the images differ");
        }
    }

    #[test]
    fn flat_lights_each_triangle_gouraud_each_vertex_and_phong_each_fragment_once() {
        let (workload, methods) = measure();
        let figure = fig5_12_flat::TeapotFigure::new(fig5_12_flat::N);
        let with_area = (0..figure.mesh.triangle_count())
            .filter(|&t| figure.mesh.face_normal(t).is_some())
            .count();
        let [flat, gouraud, phong] = methods;
        assert_eq!(flat.counts.lighting_evaluations, with_area);
        assert_eq!(gouraud.counts.lighting_evaluations, workload.vertices);
        assert_eq!(phong.counts.lighting_evaluations, phong.counts.fragments);
        // The same triangles go through the same rasterizer: the same fragments and coverage.
        for m in [flat, gouraud] {
            assert_eq!(m.counts.fragments, phong.counts.fragments);
            assert_eq!(m.covered_pixels, phong.covered_pixels);
        }
        assert!(
            phong.counts.fragments > phong.covered_pixels,
            "the teapot overlaps itself"
        );
    }

    #[test]
    fn the_counts_and_errors_are_the_ones_in_the_table() {
        let (workload, methods) = measure();
        assert_eq!(
            (workload.triangles, workload.vertices, workload.pixels),
            (2304, 1568, 307_200)
        );
        let documented = [
            (2256, 0.0771, 0.517),
            (1568, 0.0542, 0.698),
            (92_240, 0.0179, 0.800),
        ];
        for (m, (evaluations, rmse, highlight)) in methods.iter().zip(documented) {
            assert_eq!(m.counts.lighting_evaluations, evaluations, "{:?}", m.mode);
            assert_eq!(m.counts.fragments, 92_240, "{:?}", m.mode);
            assert_eq!(m.covered_pixels, 79_353, "{:?}", m.mode);
            assert!(
                (m.rmse - rmse).abs() < 0.05 * rmse,
                "{:?}: RMSE {}",
                m.mode,
                m.rmse
            );
            assert!(
                (m.highlight - highlight).abs() < 0.01,
                "{:?}: highlight {}",
                m.mode,
                m.highlight
            );
        }
        assert!((workload.reference_highlight - 0.8).abs() < 1e-3);
    }

    #[test]
    fn phong_shading_has_the_smallest_error_and_keeps_the_whole_highlight() {
        let (workload, [flat, gouraud, phong]) = measure();
        assert!(phong.rmse < gouraud.rmse / 2.0 && gouraud.rmse < flat.rmse);
        assert!((phong.highlight - workload.reference_highlight).abs() < 1e-3);
        assert!(flat.highlight < gouraud.highlight && gouraud.highlight < phong.highlight - 0.05);
    }

    #[test]
    fn the_three_methods_agree_exactly_on_a_planar_triangle_under_a_directional_light_with_lamberts_model()
     {
        let [flat, gouraud, phong] = planar_triangle_images(3.0, sun(), LightingModel::Lambert);
        assert_eq!(max_difference(&flat, &gouraud), 0.0);
        assert_eq!(max_difference(&flat, &phong), 0.0);
        assert!(flat.pixel(32, 40).x > 0.7, "the triangle is drawn and lit");
    }

    #[test]
    fn with_phongs_model_they_agree_on_a_planar_triangle_only_when_the_viewer_is_far_away() {
        let [flat, gouraud, phong] = planar_triangle_images(1e4, sun(), LightingModel::Phong);
        assert!(max_difference(&flat, &gouraud) < 1e-3 && max_difference(&flat, &phong) < 1e-3);
        // Up close V changes across the triangle, and so does the highlight.
        let [flat, gouraud, phong] = planar_triangle_images(3.0, sun(), LightingModel::Phong);
        assert!(max_difference(&flat, &gouraud) > 0.1 && max_difference(&gouraud, &phong) > 0.1);
    }

    #[test]
    fn a_nearby_point_light_makes_the_three_methods_differ_on_a_planar_triangle() {
        let lamp = Light::Point {
            position: Vec3::new(0.0, 0.0, 0.5),
            intensity: Color::ONE,
        };
        let [flat, gouraud, phong] = planar_triangle_images(3.0, lamp, LightingModel::Lambert);
        assert!(max_difference(&flat, &gouraud) > 0.1);
        assert!(max_difference(&gouraud, &phong) > 0.1);
    }
}
