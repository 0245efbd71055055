//! Form factors by ray sampling: visibility from `raytrace`'s BVH (Bvh::sah).
//!
//! Two estimators, seeded and deterministic:
//!
//! - **Ray shooting** ([`RayScene::shoot_row`], [`RayScene::shoot_from_point`]):
//!   from stratified points on patch i, rays in cosine-distributed directions
//!   (stratified too); the nearest patch each ray hits gets `1/rays`. This
//!   samples the integrand of F_ij *exactly* (the cosine of patch i is the
//!   density, `cos θ_j/r²` is the Jacobian of the hit), so every sample is
//!   0 or `1/rays`: unbiased, a row sums to at most 1 (to exactly 1 in a
//!   closed scene), and the variance is binomial, `F(1 − F)/rays`, whatever
//!   the patches' distance. This is the `rays` method of the examples.
//! - **Point pairs** ([`RayScene::point_pairs`]): stratified points `x_k` on
//!   patch i and `y_k` on patch j, and
//!   `F_ij ≈ (A_j / M) Σ_k cos θ_i cos θ_j / (π r²) · V(x_k, y_k)`, the
//!   visibility `V` by a shadow ray (`any_hit`). Only safe for patches that
//!   are far apart compared with their size: the summand grows like `1/r²`,
//!   and for adjacent patches (sharing an edge) `r → 0` along the edge; the
//!   integral converges but the estimator's variance is infinite (the
//!   summand's square integrates `1/r⁴` over a region where `r` reaches 0),
//!   so the estimate converges erratically, dominated by the rare pair that
//!   lands next to the edge. `tests/form_factors.rs` measures it.
//!
//! Rays are `f32` (the tracer's); points are computed in `f64` and start a
//! small [`RAY_OFFSET`] (relative to the scene size) off their patch.

use crate::patch::Patch;
use glam::DVec3;
use lighting::random::SplitMix64;
use raytrace::Ray;
use raytrace::accel::bvh::Bvh;
use raytrace::accel::{Accelerator, Stats};
use raytrace::triangle::Triangle;
use std::f64::consts::PI;

/// How far rays start off their patch, as a fraction of the scene's size,
/// so that `f32` rounding does not make a ray hit the patch it leaves
/// (self-intersection, the radiosity form of shadow acne).
pub const RAY_OFFSET: f64 = 1e-6;

/// A uniform number in `[0, 1)` with 53 random bits.
fn uniform(rng: &mut SplitMix64) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// `m` points of `[0,1)²`, stratified, in a random order.
///
/// The first `k²` (`k = ⌊√m⌋`) are jittered in the cells of a `k × k` grid,
/// the remaining `m − k²` are uniform: every point is uniform on the
/// square, so estimates stay unbiased for any `m` (a grid with a partly
/// filled last row would under-sample that row's part of the patch).
fn stratified(m: u32, rng: &mut SplitMix64) -> Vec<(f64, f64)> {
    let k = ((m as f64).sqrt().floor() as u32).max(1);
    let mut points: Vec<(f64, f64)> = (0..m)
        .map(|s| {
            if s < k * k {
                let (i, j) = (s % k, s / k);
                (
                    (i as f64 + uniform(rng)) / k as f64,
                    (j as f64 + uniform(rng)) / k as f64,
                )
            } else {
                (uniform(rng), uniform(rng))
            }
        })
        .collect();
    // Fisher–Yates, so that pairing two stratified sets does not correlate them.
    for s in (1..points.len()).rev() {
        let t = (uniform(rng) * (s + 1) as f64) as usize;
        points.swap(s, t.min(s));
    }
    points
}

/// The point of a convex polygon for `(s, t) ∈ [0,1)²`, uniform in area.
///
/// `s` picks the fan triangle from vertex 0 by its share of the area and
/// is rescaled within it; `(s', t)` then maps to the triangle by the
/// square-root warp `b1 = √s' (1 − t)`, `b2 = √s' t`. Strata of `[0,1)²` map to
/// regions of equal area.
///
/// ```
/// use radiosity::form_factor::rays::sample_polygon;
/// use glam::DVec3;
/// let square = [DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y];
/// let p = sample_polygon(&square, 0.25, 0.5);
/// assert!(p.x >= 0.0 && p.x <= 1.0 && p.y >= 0.0 && p.y <= 1.0 && p.z == 0.0);
/// ```
pub fn sample_polygon(vertices: &[DVec3], s: f64, t: f64) -> DVec3 {
    PolygonSampler::new(vertices).sample(s, t)
}

/// A convex polygon's fan triangles from vertex 0 and their areas, for sampling it many times.
#[derive(Clone, Debug)]
struct PolygonSampler {
    vertices: Vec<DVec3>,
    /// Twice the area of fan triangle k (`v0, v_{k+1}, v_{k+2}`).
    areas: Vec<f64>,
    total: f64,
}

impl PolygonSampler {
    fn new(vertices: &[DVec3]) -> PolygonSampler {
        let v0 = vertices[0];
        let areas: Vec<f64> = (1..vertices.len() - 1)
            .map(|k| (vertices[k] - v0).cross(vertices[k + 1] - v0).length())
            .collect();
        PolygonSampler {
            vertices: vertices.to_vec(),
            total: areas.iter().sum(),
            areas,
        }
    }

    fn sample(&self, s: f64, t: f64) -> DVec3 {
        let mut target = s * self.total;
        let mut k = 0;
        while k + 1 < self.areas.len() && target >= self.areas[k] {
            target -= self.areas[k];
            k += 1;
        }
        let s = (target / self.areas[k]).clamp(0.0, 1.0);
        let v = &self.vertices;
        let r = s.sqrt();
        v[0] * (1.0 - r) + v[k + 1] * (r * (1.0 - t)) + v[k + 2] * (r * t)
    }
}

/// A cosine-distributed direction about `normal` for `(s, t) ∈ [0,1)²` (Malley's method: uniform on the disk, lifted).
///
/// PDF `cos θ / π` per steradian.
pub fn sample_cosine(normal: DVec3, s: f64, t: f64) -> DVec3 {
    let (u, v) = super::hemicube::tangent_frame(normal);
    let (r, phi) = (s.sqrt(), 2.0 * PI * t);
    let z = (1.0 - s).max(0.0).sqrt();
    (u * (r * phi.cos()) + v * (r * phi.sin()) + normal * z).normalize()
}

/// The patches as triangles in a BVH, for shooting rays at them.
pub struct RayScene {
    patches: Vec<Patch>,
    normals: Vec<DVec3>,
    samplers: Vec<PolygonSampler>,
    bvh: Bvh,
    patch_of: Vec<u32>,
    size: f64,
}

impl RayScene {
    /// Fan-triangulates the patches and builds a SAH BVH over them.
    pub fn new(patches: &[Patch]) -> RayScene {
        let mut triangles = Vec::new();
        let mut patch_of = Vec::new();
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for (id, patch) in patches.iter().enumerate() {
            let v = &patch.vertices;
            for p in v {
                lo = lo.min(*p);
                hi = hi.max(*p);
            }
            for k in 1..v.len() - 1 {
                triangles.push(Triangle::new(
                    v[0].as_vec3(),
                    v[k].as_vec3(),
                    v[k + 1].as_vec3(),
                ));
                patch_of.push(id as u32);
            }
        }
        RayScene {
            patches: patches.to_vec(),
            normals: patches.iter().map(Patch::normal).collect(),
            samplers: patches
                .iter()
                .map(|p| PolygonSampler::new(&p.vertices))
                .collect(),
            bvh: Bvh::sah(&triangles),
            patch_of,
            size: (hi - lo).length().max(f64::MIN_POSITIVE),
        }
    }

    /// The patch the ray from `origin` along unit `direction` reaches first on its front side, if any.
    fn first_patch(&self, origin: DVec3, direction: DVec3, stats: &mut Stats) -> Option<usize> {
        let ray = Ray::new(origin.as_vec3(), direction.as_vec3());
        let hit = self.bvh.closest_hit(&ray, 0.0, f32::INFINITY, stats)?;
        let id = self.patch_of[hit.primitive as usize] as usize;
        (self.normals[id].dot(direction) < 0.0).then_some(id)
    }

    /// F from a differential element at `point` with unit `normal` to every patch, by `rays` cosine-distributed rays.
    pub fn shoot_from_point(&self, point: DVec3, normal: DVec3, rays: u32, seed: u64) -> Vec<f64> {
        let mut rng = SplitMix64::new(seed);
        let mut row = vec![0.0; self.patches.len()];
        let mut stats = Stats::default();
        let origin = point + normal * (RAY_OFFSET * self.size);
        for (s, t) in stratified(rays, &mut rng) {
            if let Some(j) = self.first_patch(origin, sample_cosine(normal, s, t), &mut stats) {
                row[j] += 1.0 / rays as f64;
            }
        }
        row
    }

    /// Row `i` of the form-factor matrix by `rays` rays from stratified points of patch `i` in stratified cosine directions.
    ///
    /// ```
    /// use radiosity::form_factor::rays::RayScene;
    /// use radiosity::patch::Patch;
    /// use glam::DVec3;
    /// let q = |v: [DVec3; 4]| Patch::new(v.to_vec(), DVec3::ZERO, DVec3::ZERO);
    /// let floor = q([DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y]);
    /// let ceiling = q([DVec3::Z, DVec3::new(0.0, 1.0, 1.0), DVec3::ONE, DVec3::new(1.0, 0.0, 1.0)]);
    /// let f = RayScene::new(&[floor, ceiling]).shoot_row(0, 40_000, 1)[1];
    /// assert!((f - 0.199825).abs() < 0.01, "{f}"); // 5 σ = 0.01
    /// ```
    pub fn shoot_row(&self, i: usize, rays: u32, seed: u64) -> Vec<f64> {
        let normal = self.normals[i];
        let mut rng = SplitMix64::new(seed ^ (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
        let points = stratified(rays, &mut rng);
        let directions = stratified(rays, &mut rng);
        let mut row = vec![0.0; self.patches.len()];
        let mut stats = Stats::default();
        for (&(s, t), &(a, b)) in points.iter().zip(&directions) {
            let origin = self.samplers[i].sample(s, t) + normal * (RAY_OFFSET * self.size);
            if let Some(j) = self.first_patch(origin, sample_cosine(normal, a, b), &mut stats)
                && j != i
            {
                row[j] += 1.0 / rays as f64;
            }
        }
        row
    }

    /// F_ij by `samples` point pairs, `(A_j / M) Σ cos θ_i cos θ_j / (π r²) · V`: only safe for patches far apart (see the module doc).
    ///
    /// ```
    /// use radiosity::form_factor::rays::RayScene;
    /// use radiosity::patch::Patch;
    /// use glam::DVec3;
    /// let q = |v: [DVec3; 4]| Patch::new(v.to_vec(), DVec3::ZERO, DVec3::ZERO);
    /// let floor = q([DVec3::ZERO, DVec3::X, DVec3::new(1.0, 1.0, 0.0), DVec3::Y]);
    /// let ceiling = q([DVec3::Z, DVec3::new(0.0, 1.0, 1.0), DVec3::ONE, DVec3::new(1.0, 0.0, 1.0)]);
    /// let f = RayScene::new(&[floor, ceiling]).point_pairs(0, 1, 10_000, 1);
    /// assert!((f - 0.199825).abs() < 0.005, "{f}");
    /// ```
    pub fn point_pairs(&self, i: usize, j: usize, samples: u32, seed: u64) -> f64 {
        let (n_i, n_j) = (self.normals[i], self.normals[j]);
        let mut rng = SplitMix64::new(seed);
        let xs = stratified(samples, &mut rng);
        let ys = stratified(samples, &mut rng);
        let mut stats = Stats::default();
        let offset = RAY_OFFSET * self.size;
        let mut sum = 0.0;
        for (&(s, t), &(u, v)) in xs.iter().zip(&ys) {
            let x = self.samplers[i].sample(s, t);
            let y = self.samplers[j].sample(u, v);
            let d = y - x;
            let r2 = d.length_squared();
            let r = r2.sqrt();
            let w = d / r;
            let (cos_i, cos_j) = (n_i.dot(w), -n_j.dot(w));
            if cos_i <= 0.0 || cos_j <= 0.0 {
                continue;
            }
            let ray = Ray::new(x.as_vec3(), w.as_vec3());
            let blocked = self
                .bvh
                .any_hit(&ray, offset as f32, (r - offset) as f32, &mut stats);
            if !blocked {
                sum += cos_i * cos_j / (PI * r2);
            }
        }
        self.samplers[j].total / 2.0 * sum / samples as f64
    }
}
