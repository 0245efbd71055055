//! # Exercise 5: Table 5.1, three shading methods by three lighting models
//!
//! **The question** (习题 5). Shade a sphere made of triangles, drawn with
//! the scan-line z-buffer, in every combination of Table 5.1: the three
//! shading methods (flat, Gouraud, Phong) by the three lighting models
//! (ambient, Lambert, Phong), nine images in all, and compare them: what
//! does each combination keep or lose (for example the highlight that
//! Gouraud shading can miss)?
//!
//! **Activity.** The nine images are the figure
//! [`shading::figures::table5_1_shading_lighting`] (this module uses its
//! scene, so it measures exactly what the figure shows): a coarse
//! latitude/longitude unit sphere (8 × 16, 224 triangles) carrying its
//! exact normals, one directional light from the upper left front, a red
//! plastic, 200 × 200 pixels. [`exact`] renders the *analytic* sphere
//! through the same camera (for each pixel, the ray through its centre, the
//! point where it meets the sphere, the normal there, the lighting model),
//! and [`measure`] compares each cell with it on the pixels the mesh covers
//! (the mesh's silhouette is a polygon inside the sphere's disk; outside it
//! there is nothing to shade). The errors are in linear RGB, unclamped, over
//! the three channels; "peak" is the brightest pixel's mean of R, G, B.
//!
//! **The answer** (measured by [`measure`]; the tests recompute every claim).
// ANSWER: ex05
//! RMSE against the exact sphere, over the 19,688 pixels the mesh covers:
//!
//! | lighting model \ shading | flat | Gouraud | Phong |
//! |---|---|---|---|
//! | ambient | 0 | 0 | 0 |
//! | Lambert | 0.0192 | 0.0058 | 0.0032 |
//! | Phong | 0.0716 | 0.0560 | 0.0090 |
//!
//! The brightest pixel (mean of R, G, B), against the exact sphere's:
//!
//! | lighting model \ shading | exact | flat | Gouraud | Phong |
//! |---|---|---|---|---|
//! | ambient | 0.0860 | 0.0860 | 0.0860 | 0.0860 |
//! | Lambert | 0.258 | 0.256 | 0.255 | 0.258 |
//! | Phong | 1.034 | 0.359 | 0.490 | 1.034 |
//!
//! The highlight alone ([`highlight_peaks`]: Phong's model minus Lambert's,
//! its largest value), whose exact height is `K_s = 0.8`: flat 0.139 (17%),
//! Gouraud 0.247 (31%), Phong 0.800 (100%).
//!
//! What the numbers say:
//!
//! - **Ambient**: the three methods give the *same image*, bit for bit, and
//!   it is exact: `K_a·I_a·C` does not depend on the normal, so there is
//!   nothing for the methods to differ on. Shading methods only matter once
//!   the light depends on the surface's orientation.
//! - **Lambert**: flat shading is the worst by far (RMSE 6 times Phong
//!   shading's, 3.3 times Gouraud's): its one normal per triangle is up to half a
//!   facet's angle off. Gouraud and Phong shading are both close to exact
//!   and close to each other: the diffuse term `max(0, N·L)` changes slowly
//!   over the sphere, so interpolating it linearly is nearly as good as
//!   evaluating it at every pixel.
//! - **Phong's model**: here the methods separate. Phong shading is best
//!   (RMSE 6 times smaller than Gouraud's, 8 times smaller than flat's),
//!   and its highlight has the exact height, to 10⁻⁵; Gouraud shading's
//!   highlight reaches under a third of it, because the highlight is
//!   narrower than a triangle and only the vertices that happen to lie in
//!   it see it, and their values are spread over their triangles (the
//!   polygonal blotch in the figure); flat shading keeps a sixth, on whole
//!   facets. A highlight needs the normal at every pixel. Note also that
//!   Gouraud's RMSE is not much better than flat's here (0.056 against
//!   0.072): its image is smooth, but not right.
// ANSWER_END: ex05
//!
//! See also: [`shading::shade`] (the three methods, one `Scene`),
//! [`lighting::local`] (the three models), exercise 2 ([`crate::ex02`]) for
//! what each method costs.

use lighting::{Color, LightingModel};
use shading::ShadingMode;
use shading::camera::Viewport;
use shading::figures::table5_1_shading_lighting as table5_1;
use shading::raster::FrameBuffer;

/// The lighting models of the table's rows, top to bottom.
pub const MODELS: [LightingModel; 3] = table5_1::MODELS;

/// The exact image of the analytic unit sphere with lighting model `model`, through the table's camera.
///
/// Each pixel gets the lighting model, seen from the eye, at the point where
/// the ray through the pixel's centre first meets the sphere, with the
/// sphere's exact normal there; pixels whose ray misses get `None`. Row by
/// row from the top, as [`FrameBuffer::pixels`].
// ANSWER: ex05
///
/// The ray from the eye `o` (direction `d`, unit) meets the unit sphere
/// where `|o + t·d|² = 1`, at the nearer root
/// `t = −o·d − √((o·d)² − o·o + 1)`; the point there is `p`, and its normal
/// is `p` itself.
// ANSWER_END: ex05
pub fn exact(model: LightingModel) -> Vec<Option<Color>> {
    // ANSWER: ex05
    let table = table5_1::Table51::default();
    let scene = table.scene(model);
    let camera = table.camera;
    let viewport = Viewport::new(table5_1::CELL, table5_1::CELL);
    let o = camera.look_from;
    let mut image = Vec::with_capacity((viewport.width * viewport.height) as usize);
    for y in 0..viewport.height {
        for x in 0..viewport.width {
            let d = camera.direction_through(viewport, Viewport::pixel_centre(x, y));
            let b = o.dot(d);
            let discriminant = b * b - o.length_squared() + 1.0;
            image.push((discriminant >= 0.0).then(|| {
                let p = (o + (-b - discriminant.sqrt()) * d).normalize();
                scene.illuminate(p, p, o)
            }));
        }
    }
    image
    // ANSWER_END: ex05
}

/// One cell of the table, measured against the exact sphere.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// The row: the lighting model.
    pub model: LightingModel,
    /// The column: the shading method.
    pub mode: ShadingMode,
    /// Root mean square error against [`exact`], over the three channels of the pixels the mesh covers.
    pub rmse: f64,
    /// The largest brightness (mean of R, G, B) of the cell's pixels.
    pub peak: f64,
    /// The largest brightness of the exact image on the same pixels.
    pub exact_peak: f64,
    /// How many pixels the mesh covers.
    pub pixels: usize,
}

/// The brightness of a colour: the mean of its channels.
fn brightness(c: Color) -> f64 {
    f64::from(c.x + c.y + c.z) / 3.0
}

/// The pixels of a cell that the mesh covers (depth below the far plane's 1), with the exact value there.
fn covered<'a>(
    image: &'a FrameBuffer<Color>,
    exact: &'a [Option<Color>],
) -> impl Iterator<Item = (Color, Color)> + 'a {
    image
        .pixels()
        .iter()
        .zip(image.depths())
        .zip(exact)
        .filter(|((_, depth), _)| **depth < 1.0)
        .map(|((c, _), e)| {
            (
                *c,
                e.expect("the mesh lies inside the sphere, so its pixels see the sphere"),
            )
        })
}

/// Renders the nine cells and measures each: rows [`MODELS`], columns [`ShadingMode::ALL`].
///
/// ```
/// let cells = exercises::ex05::measure();
/// assert_eq!(cells.len(), 9);
/// ```
pub fn measure() -> Vec<Cell> {
    // ANSWER: ex05
    let table = table5_1::Table51::default();
    let mut cells = Vec::new();
    for model in MODELS {
        let reference = exact(model);
        for mode in ShadingMode::ALL {
            let image = table.cell(model, mode);
            let (mut sum, mut pixels, mut peak, mut exact_peak) = (0.0, 0, 0.0f64, 0.0f64);
            for (c, e) in covered(&image, &reference) {
                sum += f64::from((c - e).length_squared());
                pixels += 1;
                peak = peak.max(brightness(c));
                exact_peak = exact_peak.max(brightness(e));
            }
            cells.push(Cell {
                model,
                mode,
                rmse: (sum / (3 * pixels.max(1)) as f64).sqrt(),
                peak,
                exact_peak,
                pixels,
            });
        }
    }
    cells
    // ANSWER_END: ex05
}

/// The highlight's height with each method: the largest brightness of (Phong's model − Lambert's model).
///
/// The two models differ only by the specular term `K_s·max(0, R·V)^n`,
/// so the difference of the two images is the highlight alone, as each
/// method shades it; the exact sphere's is `K_s` (mean of its channels)
/// where `R = V`, if that point is in view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HighlightPeaks {
    /// The exact sphere's.
    pub exact: f64,
    /// Each method's, in [`ShadingMode::ALL`]'s order: flat, Gouraud, Phong.
    pub methods: [f64; 3],
}

/// Measures [`HighlightPeaks`] on the table's sphere.
pub fn highlight_peaks() -> HighlightPeaks {
    // ANSWER: ex05
    let table = table5_1::Table51::default();
    let specular_peak = |phong: &[Color], lambert: &[Color], covered: &[bool]| {
        phong
            .iter()
            .zip(lambert)
            .zip(covered)
            .filter(|(_, c)| **c)
            .map(|((p, l), _)| brightness(*p - *l))
            .fold(0.0, f64::max)
    };
    let exact_phong: Vec<Color> = exact(LightingModel::Phong)
        .iter()
        .map(|c| c.unwrap_or(Color::ZERO))
        .collect();
    let exact_lambert: Vec<Color> = exact(LightingModel::Lambert)
        .iter()
        .map(|c| c.unwrap_or(Color::ZERO))
        .collect();
    let all = vec![true; exact_phong.len()];
    let methods = ShadingMode::ALL.map(|mode| {
        let phong = table.cell(LightingModel::Phong, mode);
        let lambert = table.cell(LightingModel::Lambert, mode);
        let covered: Vec<bool> = phong.depths().iter().map(|d| *d < 1.0).collect();
        specular_peak(phong.pixels(), lambert.pixels(), &covered)
    });
    HighlightPeaks {
        exact: specular_peak(&exact_phong, &exact_lambert, &all),
        methods,
    }
    // ANSWER_END: ex05
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cell(cells: &[Cell], model: LightingModel, mode: ShadingMode) -> Cell {
        *cells
            .iter()
            .find(|c| c.model == model && c.mode == mode)
            .expect("measure returns all nine cells")
    }

    /// The RMSE table of the module doc, row by row.
    const DOCUMENTED_RMSE: [[f64; 3]; 3] = [
        [0.0, 0.0, 0.0],
        [0.0192, 0.0058, 0.0032],
        [0.0716, 0.0560, 0.0090],
    ];

    #[test]
    fn the_measured_errors_are_the_ones_in_the_table() {
        let cells = measure();
        for (model, row) in MODELS.iter().zip(DOCUMENTED_RMSE) {
            for (mode, documented) in ShadingMode::ALL.iter().zip(row) {
                let c = cell(&cells, *model, *mode);
                assert!(
                    (c.rmse - documented).abs() <= 0.05 * documented + 1e-5,
                    "{model:?} × {mode:?}: measured {:.5}, documented {documented}",
                    c.rmse
                );
                assert_eq!(c.pixels, 19_688, "the mesh's coverage");
            }
        }
    }

    #[test]
    fn with_the_ambient_model_the_three_methods_give_the_same_exact_image() {
        let table = table5_1::Table51::default();
        let [flat, gouraud, phong] =
            ShadingMode::ALL.map(|mode| table.cell(LightingModel::Ambient, mode));
        assert_eq!(flat, gouraud);
        assert_eq!(flat, phong);
        let cells = measure();
        for mode in ShadingMode::ALL {
            assert!(cell(&cells, LightingModel::Ambient, mode).rmse < 1e-7);
        }
    }

    #[test]
    fn with_lambert_gouraud_and_phong_shading_are_close_and_flat_shading_is_worst() {
        let cells = measure();
        let [flat, gouraud, phong] =
            ShadingMode::ALL.map(|mode| cell(&cells, LightingModel::Lambert, mode).rmse);
        assert!(
            flat > 3.0 * gouraud && flat > 3.0 * phong,
            "{flat} {gouraud} {phong}"
        );
        assert!(gouraud < 0.01 && phong < 0.01 && (gouraud - phong).abs() < 0.005);
    }

    #[test]
    fn with_phongs_model_phong_shading_is_best_by_far() {
        let cells = measure();
        let [flat, gouraud, phong] =
            ShadingMode::ALL.map(|mode| cell(&cells, LightingModel::Phong, mode).rmse);
        assert!(
            5.0 * phong < gouraud && gouraud < flat,
            "{flat} {gouraud} {phong}"
        );
    }

    #[test]
    fn phong_shading_keeps_the_whole_highlight_and_gouraud_shading_less_than_a_third() {
        let peaks = highlight_peaks();
        // The mirror point is in view: the exact highlight reaches K_s.
        assert!((peaks.exact - 0.8).abs() < 1e-3, "{peaks:?}");
        let [flat, gouraud, phong] = peaks.methods;
        assert!((phong - peaks.exact).abs() < 1e-3, "{peaks:?}");
        assert!(gouraud < peaks.exact / 3.0, "{peaks:?}");
        assert!(flat < gouraud, "{peaks:?}");
    }

    #[test]
    fn the_exact_image_covers_every_pixel_the_mesh_covers_and_more() {
        let table = table5_1::Table51::default();
        let mesh_image = table.cell(LightingModel::Lambert, ShadingMode::Phong);
        let exact_image = exact(LightingModel::Lambert);
        let mesh_pixels = mesh_image.depths().iter().filter(|d| **d < 1.0).count();
        let sphere_pixels = exact_image.iter().filter(|c| c.is_some()).count();
        // `covered` panics if a mesh pixel misses the sphere.
        assert_eq!(covered(&mesh_image, &exact_image).count(), mesh_pixels);
        assert!(sphere_pixels > mesh_pixels);
    }
}
