//! The hemicube (Cohen and Greenberg 1985): form factors by rendering the scene around a patch with the z-buffer.
//!
//! Half a cube of side 2 is set on the patch centre, its top face at
//! distance 1 along the normal, its four side faces half as tall. Each face
//! is a `shading` z-buffer render (90° perspective) whose pixel value is the
//! id of the patch seen there; a pixel that sees patch j adds its *delta form
//! factor* to F_ij:
//!
//! ```text
//! top face  (x, y, 1):  ΔF = ΔA / (π (x² + y² + 1)²)
//! side face (y, z):     ΔF = z ΔA / (π (y² + z² + 1)²),   ΔA = (2/N)²
//! ```
//!
//! with `(x, y)` the pixel centre on the top face in `[−1, 1]²`, `z ∈ [0, 1]`
//! the height of a side pixel. The method is exact in the limit only for a
//! *point*, and its errors are the subject of `tests/form_factors.rs`:
//!
//! 1. the patch's centre stands for the whole patch, which is badly wrong for
//!    large patches close together (two unit squares sharing an edge: 0.190
//!    at the centre against 0.200 for the areas; a strip 0.1 high along the
//!    edge: 0.008 against 0.043; parallel unit squares 0.1 apart: 0.967
//!    against 0.827);
//! 2. the delta form factors, a midpoint rule, sum to 1.132 at N = 2 and
//!    approach 1 only as N grows ([`Hemicube::delta_sum`]);
//! 3. a patch is seen only where it covers pixel *centres*: a small distant
//!    patch falls between them and vanishes, or one a little larger than a
//!    pixel covers four centres and counts about three times too much;
//! 4. visibility is decided from the centre only: a small occluder just
//!    above the centre hides a patch that the rest of the patch sees freely.
//!
//! `shading`'s rasterizer works in `f32` clip coordinates; the scene is moved
//! to the eye in `f64` first, so only distances relative to the patch centre
//! are rounded.

use crate::patch::Patch;
use glam::{DVec3, Vec3};
use shading::camera::{look_at, perspective};
use shading::clip::ClipVertex;
use shading::raster::{Culling, FrameBuffer, Rasterizer};
use std::f64::consts::PI;

/// The pixel value where no patch (or the back of one) is seen.
pub const NO_PATCH: u32 = u32::MAX;

/// The near plane's distance as a fraction of the far plane's (twice the scene's radius about the centre).
///
/// Surfaces closer than this to the patch centre are clipped away (only the
/// patch's neighbours come that close, along their common edge, where the
/// cosine weight is almost 0). It cannot be much smaller: a neighbour's edge
/// lies in the eye's plane, near clipping moves it to the near plane, and
/// there it projects `far/near` half-images from the centre; beyond
/// `shading`'s guard band (2²¹ pixels) the rasterizer drops the whole
/// triangle. With 1e-5, N = 256 lost a third of an adjacent wall (a test
/// found it); with 1e-3 the guard band holds up to N = 4096.
pub const NEAR_FRACTION: f64 = 1e-3;

/// A hemicube of resolution N: `N × N` pixels on the top face, `N × N/2` on each side face.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hemicube {
    /// N: pixels along a side of the top face (even, at least 2).
    pub resolution: u32,
}

impl Hemicube {
    /// A hemicube of resolution N.
    ///
    /// # Panics
    /// If `resolution` is odd or 0 (the side faces are N/2 pixels tall).
    pub fn new(resolution: u32) -> Hemicube {
        assert!(
            resolution >= 2 && resolution.is_multiple_of(2),
            "the hemicube resolution must be even and at least 2"
        );
        Hemicube { resolution }
    }

    // ANCHOR: delta_form_factors
    /// ΔA = (2/N)²: the area of one pixel on a face of the cube of side 2.
    fn pixel_area(&self) -> f64 {
        let d = 2.0 / self.resolution as f64;
        d * d
    }

    /// The face coordinate of the centre of pixel column (or row) `i`: `−1 + (i + ½)·2/N`.
    fn centre(&self, i: u32) -> f64 {
        -1.0 + (i as f64 + 0.5) * 2.0 / self.resolution as f64
    }

    /// The delta form factor of top-face pixel `(i, j)`: `ΔA / (π (x² + y² + 1)²)`.
    ///
    /// ```
    /// use radiosity::form_factor::hemicube::Hemicube;
    /// // N = 2: the pixel centres are at (±½, ±½), ΔA = 1: ΔF = 1/(π·1.5²).
    /// let h = Hemicube::new(2);
    /// assert!((h.top_delta(0, 0) - 1.0 / (std::f64::consts::PI * 2.25)).abs() < 1e-15);
    /// ```
    pub fn top_delta(&self, i: u32, j: u32) -> f64 {
        let (x, y) = (self.centre(i), self.centre(j));
        let s = x * x + y * y + 1.0;
        self.pixel_area() / (PI * s * s)
    }

    /// The delta form factor of side-face pixel `(i, j)`, row `j` counted from the top edge (`j < N/2`): `z ΔA / (π (y² + z² + 1)²)`.
    pub fn side_delta(&self, i: u32, j: u32) -> f64 {
        let (y, z) = (self.centre(i), -self.centre(j));
        debug_assert!(z > 0.0, "side faces have rows j < N/2 only");
        let s = y * y + z * z + 1.0;
        z * self.pixel_area() / (PI * s * s)
    }
    // ANCHOR_END: delta_form_factors

    /// The sum of all delta form factors of the five faces; 1 only in the limit N → ∞.
    ///
    /// ```
    /// use radiosity::form_factor::hemicube::Hemicube;
    /// // N = 2: 4/(2.25π) on top and 4·2·½/(2.25π) on the sides.
    /// assert!((Hemicube::new(2).delta_sum() - 8.0 / (2.25 * std::f64::consts::PI)).abs() < 1e-15);
    /// ```
    pub fn delta_sum(&self) -> f64 {
        let n = self.resolution;
        let top: f64 = (0..n)
            .flat_map(|j| (0..n).map(move |i| (i, j)))
            .map(|(i, j)| self.top_delta(i, j))
            .sum();
        let side: f64 = (0..n / 2)
            .flat_map(|j| (0..n).map(move |i| (i, j)))
            .map(|(i, j)| self.side_delta(i, j))
            .sum();
        top + 4.0 * side
    }

    /// The five faces seen from `point` with unit `normal`: for each face a `N × N` frame of patch ids (the side faces use only their top N/2 rows).
    ///
    /// Faces are in the order top, then the sides along `+u`, `+v`, `−u`,
    /// `−v` for a tangent frame `(u, v, normal)`. Patch `skip` (the patch
    /// the hemicube sits on) is not drawn. A patch seen from behind hides
    /// what lies beyond it but shows as [`NO_PATCH`].
    pub fn render(
        &self,
        point: DVec3,
        normal: DVec3,
        patches: &[Patch],
        skip: Option<usize>,
    ) -> [FrameBuffer<u32>; 5] {
        debug_assert!(
            (normal.length() - 1.0).abs() < 1e-9,
            "normal must be unit length"
        );
        let (u, v) = tangent_frame(normal);
        // The scene relative to the eye, in f64, then rounded to f32.
        let mut positions = Vec::new();
        let mut triangles = Vec::new();
        let mut patch_of = Vec::new();
        let mut radius: f64 = 0.0;
        for (id, patch) in patches.iter().enumerate() {
            if Some(id) == skip {
                continue;
            }
            let first = positions.len() as u32;
            for &p in &patch.vertices {
                radius = radius.max((p - point).length());
                positions.push((p - point).as_vec3());
            }
            for k in 1..patch.vertices.len() as u32 - 1 {
                triangles.push([first, first + k, first + k + 1]);
                patch_of.push(id as u32);
            }
        }
        let far = (2.0 * radius).max(1e-30);
        let projection = perspective(
            std::f32::consts::FRAC_PI_2,
            1.0,
            (NEAR_FRACTION * far) as f32,
            far as f32,
        );
        let faces = [
            (normal, u),
            (u, normal),
            (v, normal),
            (-u, normal),
            (-v, normal),
        ];
        let rasterizer = Rasterizer {
            culling: Culling::Off,
            ..Rasterizer::default()
        };
        faces.map(|(direction, up)| {
            let view = look_at(Vec3::ZERO, direction.as_vec3(), up.as_vec3());
            let m = projection * view;
            let vertices: Vec<ClipVertex<()>> = positions
                .iter()
                .map(|&p| ClipVertex {
                    position: m * p.extend(1.0),
                    varying: (),
                })
                .collect();
            let mut frame = FrameBuffer::new(self.resolution, self.resolution, NO_PATCH);
            rasterizer.draw(&mut frame, &vertices, &triangles, |fragment| {
                Some(if fragment.front_facing {
                    patch_of[fragment.triangle]
                } else {
                    NO_PATCH
                })
            });
            frame
        })
    }

    /// F from a differential element at `point` with unit `normal` to every patch: one entry per patch (0 for `skip`).
    ///
    /// ```
    /// use radiosity::form_factor::{analytic, hemicube::Hemicube};
    /// use radiosity::patch::Patch;
    /// use glam::DVec3;
    /// // A unit square 1 above a point below its centre.
    /// let square = Patch::new(vec![DVec3::new(-0.5, -0.5, 1.0), DVec3::new(-0.5, 0.5, 1.0),
    ///     DVec3::new(0.5, 0.5, 1.0), DVec3::new(0.5, -0.5, 1.0)], DVec3::ZERO, DVec3::ZERO);
    /// let f = Hemicube::new(64).from_point(DVec3::ZERO, DVec3::Z, &[square.clone()], None)[0];
    /// let exact = analytic::point_to_polygon(DVec3::ZERO, DVec3::Z, &square.vertices);
    /// assert!((f - exact).abs() < 2e-3, "{f} vs {exact}");
    /// ```
    pub fn from_point(
        &self,
        point: DVec3,
        normal: DVec3,
        patches: &[Patch],
        skip: Option<usize>,
    ) -> Vec<f64> {
        let faces = self.render(point, normal, patches, skip);
        let n = self.resolution;
        let mut row = vec![0.0; patches.len()];
        for (face, frame) in faces.iter().enumerate() {
            let rows = if face == 0 { n } else { n / 2 };
            for j in 0..rows {
                for i in 0..n {
                    let id = frame.pixel(i, j);
                    if id != NO_PATCH {
                        row[id as usize] += if face == 0 {
                            self.top_delta(i, j)
                        } else {
                            self.side_delta(i, j)
                        };
                    }
                }
            }
        }
        row
    }

    /// Row `i` of the form-factor matrix: the hemicube at patch `i`'s centre, the centre standing for the whole patch.
    pub fn patch_row(&self, patches: &[Patch], i: usize) -> Vec<f64> {
        let patch = &patches[i];
        self.from_point(patch.centre(), patch.normal(), patches, Some(i))
    }
}

/// Two unit tangents `u`, `v` with `(u, v, normal)` a right-handed orthonormal frame.
pub fn tangent_frame(normal: DVec3) -> (DVec3, DVec3) {
    let helper = if normal.x.abs() < 0.9 {
        DVec3::X
    } else {
        DVec3::Y
    };
    let u = helper.cross(normal).normalize();
    (u, normal.cross(u))
}
