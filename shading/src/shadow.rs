//! Section 5.3.3 on the rasterizer: the shadow factor `f_i(P)` of Eqs. (5.15)-(5.16) without shadow rays.
//!
//! The chapter names, beside the ray tracer's shadow rays (Fig. 5.21), the
//! shadow-polygon method and the z-buffer method. Both decide, for the
//! surface point `P` each pixel sees, whether `P` sees the point light:
//! `f(P) = 1` lit, `0` in shadow, as in Eq. (5.16) (a filtered shadow map
//! returns fractions in between).
//!
//! - [`ShadowMap`], the **z-buffer method** (Williams): the scene is
//!   rasterized once from the light, keeping in each texel the depth of the
//!   nearest surface along the light's axis; `P` is in shadow when it lies
//!   farther from the light than the depth stored where it projects.
//!   Its failures come from the map being sampled: **acne** (a lit surface
//!   shadows itself, because the texel's depth was taken at the texel's
//!   centre, not at `P`), cured by a **bias**; **peter-panning** (too much
//!   bias and the shadow comes loose from the object that casts it); and
//!   **blocky edges** (one texel covers many pixels), cured by a higher
//!   resolution or softened by **percentage-closer filtering** ([`Filter::Pcf`]).
//!   A [`Bias::SlopeScaled`] bias grows with the surface's tilt to the light,
//!   the depth change across one texel: enough where acne needs it, little
//!   where the contact needs it.
//! - [`ShadowVolume`], the **shadow-polygon method** (Crow): the region an
//!   occluder hides from the light is closed by polygons (its silhouette
//!   edges drawn out away from the light, and caps), and a pixel is in
//!   shadow when the eye ray to `P` enters that region more often than it
//!   leaves it. The polygons are rasterized against the scene's depth buffer
//!   and counted into a stencil per pixel. **z-pass** counts the polygons in
//!   front of `P` (+1 for one that faces the eye, −1 for one that faces away);
//!   it fails when the eye is *inside* a volume, whose front polygons then
//!   lie behind the eye and are clipped. **z-fail** counts those behind `P`
//!   the other way round, which needs the volume closed by caps, and works
//!   wherever the eye is. A volume also fails if its silhouette is open: a
//!   mesh that is not closed has edges with one triangle, which the rule
//!   "an edge between a lit and an unlit face" never finds
//!   ([`Silhouette::FacePairs`]); [`Silhouette::WithBoundary`] adds them.

use crate::camera::{Camera, Viewport, transform_point};
use crate::clip::ClipVertex;
use crate::mesh::Mesh;
use crate::raster::{FrameBuffer, Rasterizer};
use glam::{Mat4, Vec3, Vec4};
use std::collections::HashMap;
use std::sync::atomic::{AtomicI32, Ordering};

/// What a pixel sees: the world position and the face normal of the surface point `P`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfacePoint {
    /// `P` in world coordinates (interpolated perspective-correct).
    pub position: Vec3,
    /// The unit normal of the triangle `P` lies on.
    pub normal: Vec3,
}

/// The surfaces the camera sees: one [`SurfacePoint`] per pixel (`None` for the background), and their depths.
pub fn view_surfaces(
    mesh: &Mesh,
    camera: &Camera,
    width: u32,
    height: u32,
) -> FrameBuffer<Option<SurfacePoint>> {
    let view_projection = camera.view_projection();
    let vertices: Vec<ClipVertex<Vec3>> = mesh
        .positions
        .iter()
        .map(|&p| ClipVertex {
            position: view_projection * p.extend(1.0),
            varying: p,
        })
        .collect();
    let mut frame = FrameBuffer::new(width, height, None);
    Rasterizer::default().draw(&mut frame, &vertices, &mesh.triangles, |f| {
        Some(Some(SurfacePoint {
            position: f.varying,
            normal: mesh.face_normal(f.triangle).unwrap_or(Vec3::Y),
        }))
    });
    frame
}

/// How much nearer than the map's depth a point must be to count as lit, in world units along the light's axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bias {
    /// The same offset everywhere.
    Constant(f32),
    /// `constant + slope · texel · tan θ · (1 + r)`: `texel` the width one
    /// texel covers at the point's distance, `θ` the angle between the
    /// surface normal and the direction to the light (`tan θ` at most 10),
    /// `r` the PCF radius (0 for [`Filter::Nearest`]). A surface tilted by
    /// `θ` changes depth by `texel · tan θ` across one texel: the error the
    /// bias must cover, and `r` texels more for the farthest texel PCF reads.
    SlopeScaled {
        /// The offset for a surface facing the light.
        constant: f32,
        /// The multiple of the depth change across one texel.
        slope: f32,
    },
}

/// How the map is read at a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    /// The one texel the point projects into: `f` is 0 or 1.
    Nearest,
    /// Percentage-closer filtering: the depth test done in each texel of the
    /// `(2r + 1)²` around it, and the results averaged: `f` in `[0, 1]`.
    Pcf {
        /// The radius `r` in texels.
        radius: u32,
    },
}

/// The z-buffer method's depth map, rendered from a point light.
#[derive(Clone, Debug)]
pub struct ShadowMap {
    light: Camera,
    view: Mat4,
    view_projection: Mat4,
    resolution: u32,
    /// Per texel, the depth `−z_eye` (along the light's axis) of the nearest surface; ∞ where nothing is.
    depth: FrameBuffer<f32>,
}

impl ShadowMap {
    /// Rasterizes `mesh` from `light` (a square camera at the light's position) into a `resolution²` map.
    pub fn render(mesh: &Mesh, light: &Camera, resolution: u32) -> ShadowMap {
        let light = Camera {
            aspect: 1.0,
            ..*light
        };
        let view = light.view();
        let view_projection = light.view_projection();
        let vertices: Vec<ClipVertex<f32>> = mesh
            .positions
            .iter()
            .map(|&p| ClipVertex {
                position: view_projection * p.extend(1.0),
                varying: -transform_point(&view, p).z,
            })
            .collect();
        let mut depth = FrameBuffer::new(resolution, resolution, f32::INFINITY);
        Rasterizer::default().draw(&mut depth, &vertices, &mesh.triangles, |f| Some(f.varying));
        ShadowMap {
            light,
            view,
            view_projection,
            resolution,
            depth,
        }
    }

    /// The map's resolution (texels per side).
    pub fn resolution(&self) -> u32 {
        self.resolution
    }

    /// `f(P)` of Eq. (5.16) for the point `position` with unit `normal`: 1 lit, 0 in shadow (fractions with PCF).
    ///
    /// A point outside the light's frustum counts as lit.
    pub fn lit(&self, position: Vec3, normal: Vec3, bias: Bias, filter: Filter) -> f32 {
        let clip: Vec4 = self.view_projection * position.extend(1.0);
        if clip.w <= 0.0 {
            return 1.0;
        }
        let screen =
            Viewport::new(self.resolution, self.resolution).to_screen(clip.truncate() / clip.w);
        let depth = -transform_point(&self.view, position).z;
        let radius = match filter {
            Filter::Nearest => 0,
            Filter::Pcf { radius } => radius as i64,
        };
        let offset = match bias {
            Bias::Constant(c) => c,
            // PCF compares texels up to r away too, whose depth differs by r·texel·tan θ more.
            Bias::SlopeScaled { constant, slope } => {
                let to_light = (self.light.look_from - position).normalize_or_zero();
                let cos = normal.dot(to_light).abs().max(0.0995); // tan θ ≤ 10
                let tan = (1.0 - cos * cos).sqrt() / cos;
                let texel = 2.0 * depth * (0.5 * self.light.vfov.to_radians()).tan()
                    / self.resolution as f32;
                constant + slope * texel * tan * (1 + radius) as f32
            }
        };
        let (i, j) = (screen.x.floor() as i64, screen.y.floor() as i64);
        let n = self.resolution as i64;
        let mut lit = 0u32;
        for dj in -radius..=radius {
            for di in -radius..=radius {
                let (x, y) = (i + di, j + dj);
                let stored = if (0..n).contains(&x) && (0..n).contains(&y) {
                    self.depth.pixel(x as u32, y as u32)
                } else {
                    f32::INFINITY
                };
                lit += u32::from(depth - offset <= stored);
            }
        }
        lit as f32 / ((2 * radius + 1) * (2 * radius + 1)) as f32
    }
}

/// Which edges of the occluder are drawn out into the volume's sides.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Silhouette {
    /// The edges between a face that faces the light and one that does not:
    /// right for a closed mesh, open where a mesh has a boundary.
    FacePairs,
    /// Those, and every edge of a light-facing face that has no face across it:
    /// the volume of the light-facing faces is closed for any mesh.
    WithBoundary,
}

/// How the volume's polygons are counted into the stencil.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Counting {
    /// The polygons in front of the visible point: +1 facing the eye, −1 facing away.
    ZPass,
    /// The polygons behind (or at) the visible point: +1 facing away, −1 facing the eye.
    ZFail,
}

/// The shadow-polygon method's closed region behind an occluder, as triangles facing outward.
#[derive(Clone, Debug)]
pub struct ShadowVolume {
    /// The volume's polygons: the near cap (the light-facing faces), the far
    /// cap (them, drawn out by `length` and turned round) and the sides.
    pub polygons: Mesh,
    /// How many of the polygons' triangles are sides (two per silhouette edge).
    pub side_triangles: usize,
}

impl ShadowVolume {
    /// The volume that `occluder` (with shared vertices) casts from a point light at `light`, drawn out by `length`.
    pub fn new(occluder: &Mesh, light: Vec3, length: f32, silhouette: Silhouette) -> ShadowVolume {
        let p = &occluder.positions;
        let faces_light: Vec<bool> = (0..occluder.triangle_count())
            .map(|t| {
                let [a, _, _] = occluder.triangle_positions(t);
                occluder.face_cross(t).dot(light - a) > 0.0
            })
            .collect();
        // Which faces lie on each edge (unordered vertex pair).
        let mut across: HashMap<(u32, u32), Vec<usize>> = HashMap::new();
        for (t, tri) in occluder.triangles.iter().enumerate() {
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                across.entry((a.min(b), a.max(b))).or_default().push(t);
            }
        }
        let far = |v: u32| {
            let x = p[v as usize];
            x + (x - light).normalize_or_zero() * length
        };
        let mut positions = Vec::new();
        let mut triangles = Vec::new();
        let mut push = |corners: [Vec3; 3]| {
            let base = positions.len() as u32;
            positions.extend_from_slice(&corners);
            triangles.push([base, base + 1, base + 2]);
        };
        let mut sides = 0;
        for (t, tri) in occluder.triangles.iter().enumerate() {
            if !faces_light[t] {
                continue;
            }
            let [a, b, c] = *tri;
            push([p[a as usize], p[b as usize], p[c as usize]]); // near cap, as the face
            push([far(a), far(c), far(b)]); // far cap, turned round
            for k in 0..3 {
                let (a, b) = (tri[k], tri[(k + 1) % 3]);
                let others = &across[&(a.min(b), a.max(b))];
                let neighbour_faces_light = others.iter().any(|&o| o != t && faces_light[o]);
                let open = others.len() == 1;
                let is_silhouette =
                    !neighbour_faces_light && (!open || silhouette == Silhouette::WithBoundary);
                if is_silhouette {
                    // The quad a, a', b', b faces away from the face's interior.
                    let (pa, pb) = (p[a as usize], p[b as usize]);
                    push([pa, far(a), far(b)]);
                    push([pa, far(b), pb]);
                    sides += 2;
                }
            }
        }
        ShadowVolume {
            polygons: Mesh::from_triangles(positions, triangles),
            side_triangles: sides,
        }
    }

    /// The stencil count of every pixel of `scene` (the depths the camera's pass left), row by row.
    ///
    /// A pixel is in shadow where its count is not 0. The polygons are
    /// rasterized into a buffer of their own (depth 1, never written), and the
    /// fragment function compares each fragment's depth with the scene's.
    pub fn stencil<P: Copy>(
        &self,
        camera: &Camera,
        scene: &FrameBuffer<P>,
        counting: Counting,
    ) -> Vec<i32> {
        let view_projection = camera.view_projection();
        let vertices: Vec<ClipVertex<()>> = self
            .polygons
            .positions
            .iter()
            .map(|&p| ClipVertex {
                position: view_projection * p.extend(1.0),
                varying: (),
            })
            .collect();
        let (width, height) = (scene.width(), scene.height());
        let stencil: Vec<AtomicI32> = (0..width as usize * height as usize)
            .map(|_| AtomicI32::new(0))
            .collect();
        let depths = scene.depths();
        let mut target = FrameBuffer::new(width, height, ());
        Rasterizer::default().draw(&mut target, &vertices, &self.polygons.triangles, |f| {
            let index = f.y as usize * width as usize + f.x as usize;
            let in_front = f.depth < depths[index];
            let step = match (counting, in_front) {
                (Counting::ZPass, true) => Some(if f.front_facing { 1 } else { -1 }),
                (Counting::ZFail, false) => Some(if f.front_facing { -1 } else { 1 }),
                _ => None,
            };
            if let Some(step) = step {
                stencil[index].fetch_add(step, Ordering::Relaxed);
            }
            None
        });
        stencil.into_iter().map(AtomicI32::into_inner).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A floor square of side 8 at y = 0 and a floating square plate of side 1 at y = 1, both facing up.
    fn floor_and_plate(plate: Mesh) -> Mesh {
        let mut mesh = Mesh::from_triangles(
            vec![
                Vec3::new(-4.0, 0.0, -4.0),
                Vec3::new(-4.0, 0.0, 4.0),
                Vec3::new(4.0, 0.0, 4.0),
                Vec3::new(4.0, 0.0, -4.0),
            ],
            vec![[0, 1, 2], [0, 2, 3]],
        );
        mesh.append(&plate);
        mesh
    }

    fn plate() -> Mesh {
        Mesh::from_triangles(
            vec![
                Vec3::new(-0.5, 1.0, -0.5),
                Vec3::new(-0.5, 1.0, 0.5),
                Vec3::new(0.5, 1.0, 0.5),
                Vec3::new(0.5, 1.0, -0.5),
            ],
            vec![[0, 1, 2], [0, 2, 3]],
        )
    }

    /// A camera looking down at the floor from above and to the side.
    fn camera(look_from: Vec3) -> Camera {
        Camera {
            look_from,
            look_at: Vec3::ZERO,
            vup: Vec3::Y,
            vfov: 60.0,
            aspect: 1.0,
            near: 0.05,
            far: 100.0,
        }
    }

    const LIGHT: Vec3 = Vec3::new(0.0, 4.0, 0.0);

    /// Whether the floor point `x` is truly in the plate's shadow (the plate is at y = 1, the light at y = 4).
    fn truly_shadowed(x: Vec3) -> bool {
        let on_plate = LIGHT + (x - LIGHT) * (3.0 / 4.0);
        on_plate.x.abs() < 0.5 && on_plate.z.abs() < 0.5
    }

    /// The floor pixels whose stencil says otherwise than the exact answer, as a fraction of the true shadow's pixels.
    fn volume_error(eye: Vec3, silhouette: Silhouette, counting: Counting) -> f64 {
        let scene = floor_and_plate(plate());
        let cam = camera(eye);
        let view = view_surfaces(&scene, &cam, 64, 64);
        let volume = ShadowVolume::new(&plate(), LIGHT, 20.0, silhouette);
        let stencil = volume.stencil(&cam, &view, counting);
        let (mut wrong, mut shadow) = (0, 0);
        for (point, count) in view.pixels().iter().zip(&stencil) {
            if let Some(point) = point.filter(|p| p.position.y < 0.5) {
                shadow += usize::from(truly_shadowed(point.position));
                wrong += usize::from((*count != 0) != truly_shadowed(point.position));
            }
        }
        wrong as f64 / shadow as f64
    }

    #[test]
    fn an_open_mesh_casts_no_shadow_volume_unless_its_boundary_edges_are_silhouette_edges() {
        let eye = Vec3::new(0.0, 6.0, 6.0);
        // Failure: the plate's edges each have one face, so no face pair is a silhouette: no sides.
        let open = ShadowVolume::new(&plate(), LIGHT, 20.0, Silhouette::FacePairs);
        assert_eq!(open.side_triangles, 0);
        let failed = volume_error(eye, Silhouette::FacePairs, Counting::ZPass);
        assert!(failed > 0.95, "{failed}"); // the whole shadow is lost
        // Remedy: its four boundary edges become the sides; the shadow is exact up to edge pixels.
        let closed = ShadowVolume::new(&plate(), LIGHT, 20.0, Silhouette::WithBoundary);
        assert_eq!(closed.side_triangles, 8);
        let fixed = volume_error(eye, Silhouette::WithBoundary, Counting::ZPass);
        assert!(fixed < 0.1, "{fixed}");
    }

    #[test]
    fn z_pass_fails_with_the_eye_inside_the_volume_and_z_fail_does_not() {
        // The eye under the plate, in its shadow, looking down at the floor.
        let eye = Vec3::new(0.05, 0.6, 0.1);
        let z_pass = volume_error(eye, Silhouette::WithBoundary, Counting::ZPass);
        let z_fail = volume_error(eye, Silhouette::WithBoundary, Counting::ZFail);
        assert!(z_pass > 0.9, "z-pass {z_pass}"); // every count is off by one: lit and shadow swap
        assert!(z_fail < 0.05, "z-fail {z_fail}");
        // Outside the volume the two agree.
        let outside = Vec3::new(0.0, 6.0, 6.0);
        let (a, b) = (
            volume_error(outside, Silhouette::WithBoundary, Counting::ZPass),
            volume_error(outside, Silhouette::WithBoundary, Counting::ZFail),
        );
        assert!(a < 0.1 && b < 0.1, "{a} {b}");
    }

    #[test]
    fn the_volume_counts_plus_one_inside_and_zero_outside() {
        let scene = floor_and_plate(plate());
        let cam = camera(Vec3::new(0.0, 6.0, 6.0));
        let view = view_surfaces(&scene, &cam, 48, 48);
        let volume = ShadowVolume::new(&plate(), LIGHT, 20.0, Silhouette::WithBoundary);
        let stencil = volume.stencil(&cam, &view, Counting::ZPass);
        assert!(stencil.iter().all(|&c| c == 0 || c == 1), "{stencil:?}");
        assert!(stencil.contains(&1));
    }

    /// The floor and a unit box standing on it, [-0.5, 0.5] × [0, 1] × [-0.5, 0.5] (closed, shared vertices).
    fn floor_and_box() -> Mesh {
        floor_and_plate(Mesh::axis_box(
            Vec3::new(-0.5, 0.0, -0.5),
            Vec3::new(0.5, 1.0, 0.5),
        ))
    }

    const SUN: Vec3 = Vec3::new(4.0, 5.0, 1.5);

    /// Whether the segment from the floor point `x` to [`SUN`] passes through the box (slab test).
    fn behind_the_box(x: Vec3) -> bool {
        let d = SUN - x;
        let (mut t0, mut t1) = (1e-4f32, 1.0f32);
        for axis in 0..3 {
            let (lo, hi) = if axis == 1 { (0.0, 1.0) } else { (-0.5, 0.5) };
            let (a, b) = ((lo - x[axis]) / d[axis], (hi - x[axis]) / d[axis]);
            t0 = t0.max(a.min(b));
            t1 = t1.min(a.max(b));
        }
        t0 <= t1
    }

    /// Against the exact answer on the floor: (lit points shadowed, shadowed points lit, mean |f − exact|),
    /// the first two as fractions of the lit and of the shadowed floor points.
    fn map_errors(resolution: u32, bias: Bias, filter: Filter) -> (f64, f64, f64) {
        let (acne, loose, mean, _) = map_errors_and_soft(resolution, bias, filter);
        (acne, loose, mean)
    }

    /// [`map_errors`], and the fraction of floor points with `0 < f < 1`.
    fn map_errors_and_soft(resolution: u32, bias: Bias, filter: Filter) -> (f64, f64, f64, f64) {
        let scene = floor_and_box();
        let cam = camera(Vec3::new(-1.0, 5.0, 5.0));
        let view = view_surfaces(&scene, &cam, 128, 128);
        let light = Camera {
            look_from: SUN,
            look_at: Vec3::new(-0.5, 0.0, 0.0),
            vfov: 60.0,
            near: 1.0,
            far: 20.0,
            ..Camera::default()
        };
        let map = ShadowMap::render(&scene, &light, resolution);
        let (mut lit, mut shadowed, mut acne, mut loose, mut total, mut soft) =
            (0, 0, 0, 0, 0.0, 0);
        for point in view.pixels().iter().flatten() {
            if point.position.y > 1e-3 {
                continue; // the floor only
            }
            let f = map.lit(point.position, point.normal, bias, filter);
            let exact = if behind_the_box(point.position) {
                0.0
            } else {
                1.0
            };
            total += f64::from((f - exact).abs());
            soft += usize::from(f > 0.0 && f < 1.0);
            if exact == 1.0 {
                lit += 1;
                acne += usize::from(f < 0.5);
            } else {
                shadowed += 1;
                loose += usize::from(f >= 0.5);
            }
        }
        let n = (lit + shadowed) as f64;
        (
            acne as f64 / lit as f64,
            loose as f64 / shadowed as f64,
            total / n,
            soft as f64 / n,
        )
    }

    const SLOPE_SCALED: Bias = Bias::SlopeScaled {
        constant: 0.0,
        slope: 1.5,
    };

    #[test]
    fn without_bias_a_lit_floor_shadows_itself_and_a_slope_scaled_bias_cures_the_acne() {
        let (acne, _, _) = map_errors(256, Bias::Constant(0.0), Filter::Nearest);
        assert!(acne > 0.2, "acne on {acne} of the lit floor");
        let (cured, loose, _) = map_errors(256, SLOPE_SCALED, Filter::Nearest);
        assert!(cured < 0.005, "acne left on {cured}");
        assert!(loose < 0.05, "{loose} of the shadow lost");
    }

    #[test]
    fn too_much_bias_detaches_the_shadow_from_the_box_and_a_slope_scaled_bias_does_not() {
        // A constant bias of 1.5 world units, more than the box is thick along the light's
        // rays: free of acne, but the shadow is lost where the floor is less than 1.5
        // behind the box's lit faces, from the box's foot on (peter-panning).
        let (acne, loose, _) = map_errors(256, Bias::Constant(1.5), Filter::Nearest);
        assert!(acne < 0.005, "{acne}");
        assert!(loose > 0.5, "only {loose} of the shadow lost");
        let (_, kept, _) = map_errors(256, SLOPE_SCALED, Filter::Nearest);
        assert!(kept < 0.05, "{kept}");
    }

    #[test]
    fn a_low_resolution_map_gives_blocky_edges_that_a_higher_resolution_reduces_and_pcf_softens() {
        let (_, _, coarse, steps) = map_errors_and_soft(32, SLOPE_SCALED, Filter::Nearest);
        let (_, _, fine) = map_errors(512, SLOPE_SCALED, Filter::Nearest);
        // Failure and remedy: the error is the staircase along the shadow's edge, a texel wide.
        assert!(coarse > 5.0 * fine, "32²: {coarse}, 512²: {fine}");
        // PCF turns the steps into a ramp (fractions of f) three texels wide: softer to
        // look at, but against the exact hard shadow its error is larger, not smaller.
        let (_, _, filtered, ramp) =
            map_errors_and_soft(32, SLOPE_SCALED, Filter::Pcf { radius: 1 });
        assert_eq!(steps, 0.0);
        assert!(ramp > 0.01, "{ramp}");
        assert!(filtered > coarse, "PCF {filtered} against {coarse}");
        let (_, _, filtered_fine) = map_errors(512, SLOPE_SCALED, Filter::Pcf { radius: 1 });
        assert!(filtered > 5.0 * filtered_fine, "{filtered} {filtered_fine}");
    }
}
