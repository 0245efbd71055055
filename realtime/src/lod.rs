//! Level of detail (5.6.2, Figs. 5.40, 5.41): a chain of simplified models and the choice among them.
//!
//! A level-of-detail model is one object described at several precisions.
//! Which level to draw depends on how much the object matters on the
//! screen; the measure used here is the one the chapter names first, the
//! size of its projection. Each level carries its geometric error `ε`, the
//! Hausdorff distance to the full model ([`crate::metric`], in model units),
//! and at distance `d` from an eye with vertical field of view `θ` and an
//! image `H` pixels high, one model unit covers
//!
//! `ppu = H / (2·d·tan(θ/2))` pixels ([`pixels_per_unit`]),
//!
//! so the level's error projects to `ε·ppu` pixels. [`LodChain::select`]
//! picks the coarsest level whose projected error stays within a pixel
//! budget (1 px by default): no point of the drawn surface is more than a
//! pixel from where the full model would put it, so the difference is hard
//! to see (Fig. 5.40b), while the triangles drawn fall with the square of
//! the distance.

use crate::collapse::QuadricCollapse;
use crate::metric::{diagonal, hausdorff_distance};
use crate::simplify::{Simplifier, target_triangles};
use glam::Vec3;
use shading::mesh::Mesh;
use shading::vertex_normals::NormalWeighting;

/// The default pixel budget of the selection: a level's error may project to at most 1 pixel.
pub const PIXEL_BUDGET: f32 = 1.0;

/// The fractions of the triangles of the default chain: each level half the one before.
pub const CHAIN_RATIOS: [f64; 6] = [1.0, 0.5, 0.25, 0.125, 0.0625, 0.03125];

/// One level of a chain.
#[derive(Clone, Debug)]
pub struct LodLevel {
    /// The mesh, with vertex normals (angle-weighted).
    pub mesh: Mesh,
    /// Its geometric error: the Hausdorff distance to level 0, in model units, and never less
    /// than a finer level's (so that the selection is monotone in the distance).
    pub error: f32,
    /// A colour per triangle, if the level is coloured that way (Fig. 5.43's strips).
    pub face_colors: Option<Vec<Vec3>>,
}

/// A chain of levels, finest first, and the model's bounding sphere.
#[derive(Clone, Debug)]
pub struct LodChain {
    /// The levels; level 0 is the full model (error 0).
    pub levels: Vec<LodLevel>,
    /// The centre of the bounding sphere (the box's centre), in model units.
    pub centre: Vec3,
    /// The bounding sphere's radius.
    pub radius: f32,
}

/// Pixels per model unit at distance `distance` for a vertical field of view `vfov` (degrees) and an image `height` pixels high.
///
/// ```
/// // 90°: at distance 1 the image spans 2 units vertically.
/// assert!((realtime::lod::pixels_per_unit(1.0, 90.0, 100) - 50.0).abs() < 1e-3);
/// ```
pub fn pixels_per_unit(distance: f32, vfov: f32, height: u32) -> f32 {
    height as f32 / (2.0 * distance * (0.5 * vfov.to_radians()).tan())
}

impl LodChain {
    /// A chain of one level, the mesh itself (no simplification).
    pub fn single(mesh: &Mesh) -> LodChain {
        let mesh = with_normals(mesh.clone());
        let bounds = mesh.bounds().unwrap_or(shading::mesh::Bounds {
            min: Vec3::ZERO,
            max: Vec3::ZERO,
        });
        let centre = bounds.centre();
        let radius = mesh
            .positions
            .iter()
            .map(|p| p.distance(centre))
            .fold(0.0, f32::max);
        LodChain {
            levels: vec![LodLevel {
                mesh,
                error: 0.0,
                face_colors: None,
            }],
            centre,
            radius,
        }
    }

    /// The chain of `mesh` at `ratios` of its triangles (the first should be 1), made by `simplifier`
    /// from the full mesh each time, with each level's Hausdorff error measured.
    pub fn build(mesh: &Mesh, ratios: &[f64], simplifier: &dyn Simplifier) -> LodChain {
        let mut chain = LodChain::single(mesh);
        chain.levels.clear();
        let d = diagonal(mesh) as f32;
        let mut worst = 0.0f32;
        for &ratio in ratios {
            let level = if ratio >= 1.0 {
                mesh.clone()
            } else {
                simplifier
                    .simplify(mesh, target_triangles(mesh.triangle_count(), ratio).max(4))
                    .mesh
            };
            let error = if ratio >= 1.0 {
                0.0
            } else {
                hausdorff_distance(mesh, &level).h as f32 * d
            };
            worst = worst.max(error);
            chain.levels.push(LodLevel {
                mesh: with_normals(level),
                error: worst,
                face_colors: None,
            });
        }
        chain
    }

    /// The default chain: [`CHAIN_RATIOS`] by quadric collapse with optimal placement.
    pub fn standard(mesh: &Mesh) -> LodChain {
        LodChain::build(mesh, &CHAIN_RATIOS, &QuadricCollapse::PLACED)
    }

    /// The coarsest level whose error, at `pixels_per_unit`, projects to at most `budget` pixels.
    ///
    /// ```
    /// let chain = realtime::lod::LodChain::build(&shading::sphere::icosphere(3), &[1.0, 0.25, 0.0625],
    ///     &realtime::collapse::QuadricCollapse::PLACED);
    /// assert_eq!(chain.select(1e6, 1.0), 0); // very close: full detail
    /// assert_eq!(chain.select(1e-3, 1.0), 2); // far away: the coarsest
    /// ```
    pub fn select(&self, pixels_per_unit: f32, budget: f32) -> usize {
        self.levels
            .iter()
            .rposition(|l| l.error * pixels_per_unit <= budget)
            .unwrap_or(0)
    }
}

/// `mesh` with angle-weighted vertex normals.
fn with_normals(mesh: Mesh) -> Mesh {
    mesh.with_vertex_normals(NormalWeighting::Angle)
}
