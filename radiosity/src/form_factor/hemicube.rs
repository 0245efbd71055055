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
//!    against 0.827). However fine the hemicube, [`Hemicube::patch_row`]
//!    converges to the centre's value. The remedy is what the definition of
//!    F_ij says, the mean over the patch: [`Hemicube::patch_row_k`] places
//!    `k × k` hemicubes over the patch ([`points_over_patch`]) and averages
//!    their delta form factors, and converges to F_ij as k and N grow;
//! 2. the delta form factors, a midpoint rule, sum to 1.132 at N = 2 and
//!    approach 1 only as N grows ([`Hemicube::delta_sum`]);
//! 3. a patch is seen only where it covers pixel *centres*: a small distant
//!    patch falls between them and vanishes, or one a little larger than a
//!    pixel covers four centres and counts about three times too much;
//! 4. visibility is decided from the centre only: a small occluder just
//!    above the centre hides a patch that the rest of the patch sees freely
//!    (the `k × k` hemicubes see past it from their other points).
//!
//! `shading`'s rasterizer works in `f32` clip coordinates; the scene is moved
//! to the eye in `f64` first, so only distances relative to the patch centre
//! are rounded.

use crate::patch::Patch;
use glam::{DVec2, DVec3, Vec3};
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

    /// Row `i` of the form-factor matrix from `k × k` hemicubes placed over patch `i`, their delta form factors averaged.
    ///
    /// ```text
    /// F_ij ≈ Σ_c w_c F(x_c → j),    w_c = A_c / A_i
    /// ```
    ///
    /// F_ij is the *mean over patch i* of the point-to-patch factor
    /// F(x → j) (the definition's outer integral `(1/A_i) ∫_{A_i} … dA_i`),
    /// and this is that mean by the midpoint rule: the points x_c and weights
    /// w_c of [`points_over_patch`], a hemicube at each. The centre alone
    /// ([`Hemicube::patch_row`], `k = 1` for a rectangle) converges to
    /// F(centre → j) instead, which is what makes it stall for large patches
    /// close together; with k × k points the error falls with both k and N.
    /// The cost is k² hemicubes.
    ///
    /// # Panics
    /// If `k == 0`.
    ///
    /// ```
    /// use radiosity::form_factor::{analytic, hemicube::Hemicube};
    /// use radiosity::patch::Patch;
    /// use glam::DVec3;
    /// // Parallel unit squares 0.1 apart.
    /// let square = |z: f64, v: [[f64; 2]; 4]| {
    ///     Patch::new(v.iter().map(|&[x, y]| DVec3::new(x, y, z)).collect(), DVec3::ZERO, DVec3::ZERO)
    /// };
    /// let floor = square(0.0, [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
    /// let ceiling = square(0.1, [[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]]);
    /// let exact = analytic::parallel_rectangles(1.0, 1.0, 0.1);
    /// let hemicube = Hemicube::new(32);
    /// let centre = hemicube.patch_row(&[floor.clone(), ceiling.clone()], 0)[1];
    /// let over_patch = hemicube.patch_row_k(&[floor, ceiling], 0, 8)[1];
    /// assert!((centre - exact) / exact > 0.15); // the centre sees more than the corners do
    /// assert!((over_patch - exact).abs() / exact < 0.02);
    /// ```
    #[doc(alias = "hemicube_k")]
    pub fn patch_row_k(&self, patches: &[Patch], i: usize, k: u32) -> Vec<f64> {
        let patch = &patches[i];
        let normal = patch.normal();
        // ANCHOR: hemicubes_over_patch
        let mut row = vec![0.0; patches.len()];
        for PatchPoint { point, weight } in points_over_patch(patch, k) {
            let seen = self.from_point(point, normal, patches, Some(i));
            for (f, s) in row.iter_mut().zip(seen) {
                *f += weight * s;
            }
        }
        // ANCHOR_END: hemicubes_over_patch
        row
    }
}

/// A point on a patch and the share of the patch's area it stands for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatchPoint {
    /// The point, in the patch's plane.
    pub point: DVec3,
    /// Its weight: the area it stands for over the patch's area (the weights sum to 1).
    pub weight: f64,
}

/// `k × k` points over a patch for [`Hemicube::patch_row_k`]: a grid of `k × k` cells laid over the
/// patch in its plane, each cell clipped to the patch, a point at the centroid of each piece,
/// weighted by the piece's share of the area.
///
/// The grid runs along the patch's first edge (`v_0 → v_1`) and spans the
/// patch's bounding rectangle in that frame, so a rectangle (or a Cornell
/// box quad) gets the `k²` centres of its `k × k` sub-rectangles with equal
/// weights, and a disk or a triangle the pieces of the cells that cover it
/// (fewer than `k²`, each weighted by its area). The midpoint rule with the
/// centroids is exact for any F(x → j) that is linear over a piece. The
/// points lie in the plane through the patch's centre with its normal.
///
/// # Panics
/// If `k == 0`.
///
/// ```
/// use radiosity::form_factor::hemicube::points_over_patch;
/// use radiosity::patch::Patch;
/// use glam::DVec3;
/// let square = Patch::new(vec![DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y], DVec3::ZERO, DVec3::ZERO);
/// let points = points_over_patch(&square, 2);
/// assert_eq!(points.len(), 4);
/// assert!(points.iter().all(|p| (p.weight - 0.25).abs() < 1e-15));
/// assert!(points.iter().any(|p| (p.point - DVec3::new(0.25, 0.75, 0.0)).length() < 1e-15));
/// ```
pub fn points_over_patch(patch: &Patch, k: u32) -> Vec<PatchPoint> {
    assert!(k > 0, "at least one point per side");
    let (origin, normal) = (patch.centre(), patch.normal());
    let edge = patch.vertices[1] - patch.vertices[0];
    let u = (edge - normal * normal.dot(edge)).normalize();
    let v = normal.cross(u);
    let polygon: Vec<DVec2> = patch
        .vertices
        .iter()
        .map(|&p| DVec2::new(u.dot(p - origin), v.dot(p - origin)))
        .collect();
    let lo = polygon.iter().fold(polygon[0], |m, &p| m.min(p));
    let hi = polygon.iter().fold(polygon[0], |m, &p| m.max(p));
    let cell = (hi - lo) / k as f64;
    let mut pieces = Vec::with_capacity((k * k) as usize);
    for b in 0..k {
        for a in 0..k {
            let min = lo + cell * DVec2::new(a as f64, b as f64);
            let piece = clip_to_box(&polygon, min, min + cell);
            let (area, centroid) = area_and_centroid(&piece);
            if area > 0.0 {
                pieces.push((area, centroid));
            }
        }
    }
    let total: f64 = pieces.iter().map(|(area, _)| area).sum();
    pieces
        .into_iter()
        .map(|(area, c)| PatchPoint {
            point: origin + u * c.x + v * c.y,
            weight: area / total,
        })
        .collect()
}

/// A convex polygon clipped to the box `[min, max]` (Sutherland–Hodgman, four half-planes).
fn clip_to_box(polygon: &[DVec2], min: DVec2, max: DVec2) -> Vec<DVec2> {
    // Each half-plane as "coordinate `axis` times `sign` is at most `limit`".
    let planes = [
        (0, -1.0, -min.x),
        (0, 1.0, max.x),
        (1, -1.0, -min.y),
        (1, 1.0, max.y),
    ];
    let mut out = polygon.to_vec();
    for (axis, sign, limit) in planes {
        let inside = |p: DVec2| limit - sign * p[axis];
        let input = std::mem::take(&mut out);
        for (k, &a) in input.iter().enumerate() {
            let b = input[(k + 1) % input.len()];
            let (da, db) = (inside(a), inside(b));
            if da >= 0.0 {
                out.push(a);
            }
            if (da >= 0.0) != (db >= 0.0) {
                out.push(a + (b - a) * (da / (da - db)));
            }
        }
        if out.is_empty() {
            break;
        }
    }
    out
}

/// The area and centroid of a simple polygon (the shoelace formula); `(0, 0)` for fewer than 3 corners.
fn area_and_centroid(polygon: &[DVec2]) -> (f64, DVec2) {
    if polygon.len() < 3 {
        return (0.0, DVec2::ZERO);
    }
    let (mut twice_area, mut moment) = (0.0, DVec2::ZERO);
    for (k, &a) in polygon.iter().enumerate() {
        let b = polygon[(k + 1) % polygon.len()];
        let cross = a.perp_dot(b);
        twice_area += cross;
        moment += (a + b) * cross;
    }
    if twice_area.abs() <= f64::MIN_POSITIVE {
        return (0.0, DVec2::ZERO);
    }
    (twice_area.abs() / 2.0, moment / (3.0 * twice_area))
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
