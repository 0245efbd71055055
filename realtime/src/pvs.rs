//! Potentially visible sets (5.6.2, Fig. 5.44): visibility computed ahead of time, per cell of space.
//!
//! The chapter's method of occlusion culling: cut the space of the scene
//! into cells ([`CellGrid`]); for each cell, work out once, before anything
//! is drawn, which objects could be seen from *any* point in it, in any
//! direction (its *potentially visible set*); at draw time, send down the
//! pipeline only the set of the cell the eye is in
//! ([`crate::pipeline::Occlusion::Pvs`]). Seen from outside a closed
//! housing, that is the housing alone; the parts inside are never sent.
//!
//! The sets here are found by **casting rays from sample points** in each
//! cell ([`Pvs::build`]): an `n × n × n` grid of points inside the cell and
//! an `m × m` grid on each of its faces (points inside an occluder are
//! skipped; [`sample_points`] says why the faces matter: everything a cell
//! sees outside itself is seen from the free points of its faces, its
//! doors), and from each point one ray through the centre of every texel
//! of a cube of `d × d` directions per face. A ray stops at the first
//! *occluder* (the housing's walls: big, opaque objects); every object
//! whose box (widened by a `margin`) it enters before that is potentially
//! visible, the stopping wall too. Other objects never stop a ray, so one
//! part hiding another does not count: the sets are larger than they need
//! be, never smaller because of it.
//!
//! **The failure.** Sampling is not a proof. A part seen through a narrow
//! door only from a corner of the cell, or only between two sampled
//! directions, is missed by a coarse sampling, and the frame drawn with
//! the set lacks it: the tests find the pixel. The remedy is denser
//! sampling, above all points on the cell's faces (a point in a doorway
//! sees through the next door too), and the margin, which lets a ray that
//! passes near an object count it; the tests then find the frames of the
//! camera path the same, bit for bit, as without culling. Denser sampling
//! makes a miss rarer, not impossible: a proof needs the portals' exact
//! lines of sight (Teller's stabbing lines), which this crate does not do.
//!
//! Cost: the build is `cells × (n³ + 6m²) × 6d²` rays at most
//! ([`Pvs::rays_cast`], timed in the figure and the chart); the sets are
//! one bit per object per cell ([`Pvs::memory_bytes`]).

use crate::boxes::ray_box;
use glam::Vec3;
use rayon::prelude::*;
use shading::mesh::Bounds;

/// Cells that cut space along planes of constant x, y and z: the boxes between consecutive boundaries.
///
/// Boundaries need not be evenly spaced, so cells can follow a building's
/// rooms (walls on cell faces). Cell `(i, j, k)` is
/// `[xs[i], xs[i+1]] × [ys[j], ys[j+1]] × [zs[k], zs[k+1]]`, numbered
/// `i + nx·(j + ny·k)`.
#[derive(Clone, Debug, PartialEq)]
pub struct CellGrid {
    /// The x boundaries, increasing (at least two).
    pub xs: Vec<f32>,
    /// The y boundaries, increasing (at least two).
    pub ys: Vec<f32>,
    /// The z boundaries, increasing (at least two).
    pub zs: Vec<f32>,
}

impl CellGrid {
    /// The number of cells along x, y and z.
    pub fn dimensions(&self) -> [usize; 3] {
        [self.xs.len() - 1, self.ys.len() - 1, self.zs.len() - 1]
    }

    /// The number of cells.
    pub fn cell_count(&self) -> usize {
        self.dimensions().iter().product()
    }

    /// The cell holding `point` (a point on a shared face goes to the higher cell), or `None` outside the grid.
    ///
    /// ```
    /// let grid = realtime::pvs::CellGrid { xs: vec![0.0, 1.0, 3.0], ys: vec![0.0, 1.0], zs: vec![0.0, 1.0] };
    /// assert_eq!(grid.cell_of(glam::Vec3::new(2.0, 0.5, 0.5)), Some(1));
    /// assert_eq!(grid.cell_of(glam::Vec3::new(4.0, 0.5, 0.5)), None);
    /// ```
    pub fn cell_of(&self, point: Vec3) -> Option<usize> {
        let index = |bounds: &[f32], v: f32| {
            if v < bounds[0] || v > bounds[bounds.len() - 1] || v.is_nan() {
                return None;
            }
            Some(
                bounds[1..bounds.len() - 1]
                    .iter()
                    .take_while(|&&b| b <= v)
                    .count(),
            )
        };
        let [nx, ny, _] = self.dimensions();
        let i = index(&self.xs, point.x)?;
        let j = index(&self.ys, point.y)?;
        let k = index(&self.zs, point.z)?;
        Some(i + nx * (j + ny * k))
    }

    /// The box of the whole grid.
    pub fn hull(&self) -> Bounds {
        Bounds {
            min: Vec3::new(self.xs[0], self.ys[0], self.zs[0]),
            max: Vec3::new(
                self.xs[self.xs.len() - 1],
                self.ys[self.ys.len() - 1],
                self.zs[self.zs.len() - 1],
            ),
        }
    }

    /// The box of cell `cell`.
    pub fn cell_bounds(&self, cell: usize) -> Bounds {
        let [nx, ny, _] = self.dimensions();
        let (i, j, k) = (cell % nx, (cell / nx) % ny, cell / (nx * ny));
        Bounds {
            min: Vec3::new(self.xs[i], self.ys[j], self.zs[k]),
            max: Vec3::new(self.xs[i + 1], self.ys[j + 1], self.zs[k + 1]),
        }
    }
}

/// How densely a cell is sampled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PvsSettings {
    /// `n`: sample points per axis inside a cell (`n³` points at the centres of an `n × n × n` grid).
    pub points_per_axis: u32,
    /// `m`: sample points per axis on each of the cell's six faces (`6m²` points, a hair inside the cell).
    pub face_points: u32,
    /// `d`: directions per axis of each of the six faces of the cube of directions (`6d²` rays per point).
    pub directions_per_face: u32,
    /// How far (world units) each object's box is widened before rays are tested against it.
    pub margin: f32,
}

impl PvsSettings {
    /// The coarse sampling whose failure the tests show: the cell's centre only, 8 × 8 directions a face, no margin.
    pub const COARSE: PvsSettings = PvsSettings {
        points_per_axis: 1,
        face_points: 0,
        directions_per_face: 8,
        margin: 0.0,
    };
}

impl Default for PvsSettings {
    /// The sampling the figure uses: 2³ points inside, 6 × 6 on each face, 24 × 24 directions a face, a margin of 0.05.
    fn default() -> Self {
        PvsSettings {
            points_per_axis: 2,
            face_points: 6,
            directions_per_face: 24,
            margin: 0.05,
        }
    }
}

/// The objects a PVS is built over: each one's world box, and whether it stops rays.
#[derive(Clone, Debug, PartialEq)]
pub struct Occluders<'a> {
    /// The world box of every object.
    pub bounds: &'a [Bounds],
    /// Whether object `k` is an occluder (opaque and big: a wall): rays stop at the first one.
    pub occluder: &'a [bool],
}

/// Potentially visible sets: one set of objects per cell of a grid, as bits.
#[derive(Clone, Debug, PartialEq)]
pub struct Pvs {
    /// The cells.
    pub grid: CellGrid,
    /// The number of objects the sets are over.
    pub objects: usize,
    /// 64-bit words per cell.
    words: usize,
    /// The sets, `words` per cell: bit `k` of cell `c` is object `k`.
    bits: Vec<u64>,
    /// How many rays the build cast.
    pub rays_cast: u64,
}

/// The unit direction through the centre of texel `(a, b)` of face `face` of a cube of `d × d` texels a face.
///
/// Face `f` looks along `+axis` (`f < 3`) or `−axis`; the directions of
/// all six faces together cover the sphere, denser near the cube's edges.
pub fn cube_direction(face: usize, a: u32, b: u32, d: u32) -> Vec3 {
    let axis = face % 3;
    let sign = if face < 3 { 1.0 } else { -1.0 };
    let s = 2.0 * (a as f32 + 0.5) / d as f32 - 1.0;
    let t = 2.0 * (b as f32 + 0.5) / d as f32 - 1.0;
    let mut v = Vec3::ZERO;
    v[axis] = sign;
    v[(axis + 1) % 3] = s;
    v[(axis + 2) % 3] = t;
    v.normalize()
}

impl Pvs {
    /// Builds the set of every cell of `grid` by casting rays from sample points (see the module doc).
    pub fn build(scene: &Occluders, grid: CellGrid, settings: &PvsSettings) -> Pvs {
        Pvs::build_cells(scene, grid, settings, |_| true)
    }

    /// Builds the sets of the cells `wanted` picks; every other cell gets the set of all objects
    /// (which is always right, and culls nothing). Tests use it to sample only the cells they look from.
    pub fn build_cells(
        scene: &Occluders,
        grid: CellGrid,
        settings: &PvsSettings,
        wanted: impl Fn(usize) -> bool + Sync,
    ) -> Pvs {
        let objects = scene.bounds.len();
        let words = objects.div_ceil(64).max(1);
        let everything: Vec<u64> = (0..words)
            .map(|w| {
                let bits = (objects - 64 * w).min(64);
                if bits == 64 {
                    u64::MAX
                } else {
                    (1u64 << bits) - 1
                }
            })
            .collect();
        let per_cell: Vec<(Vec<u64>, u64)> = (0..grid.cell_count())
            .into_par_iter()
            .map(|c| {
                if wanted(c) {
                    cell_set(scene, &grid.cell_bounds(c), &grid.hull(), settings)
                } else {
                    (everything.clone(), 0)
                }
            })
            .collect();
        let rays_cast = per_cell.iter().map(|c| c.1).sum();
        Pvs {
            grid,
            objects,
            words,
            bits: per_cell.into_iter().flat_map(|c| c.0).collect(),
            rays_cast,
        }
    }

    /// The cell holding `eye`, if it is in the grid.
    pub fn cell_of(&self, eye: Vec3) -> Option<usize> {
        self.grid.cell_of(eye)
    }

    /// Whether object `object` is in the set of cell `cell`.
    pub fn contains(&self, cell: usize, object: usize) -> bool {
        object < self.objects
            && self.bits[cell * self.words + object / 64] & (1u64 << (object % 64)) != 0
    }

    /// The objects in the set of cell `cell`, in order.
    pub fn visible(&self, cell: usize) -> Vec<usize> {
        (0..self.objects)
            .filter(|&k| self.contains(cell, k))
            .collect()
    }

    /// The bytes the sets take: one bit per object per cell, in 64-bit words.
    pub fn memory_bytes(&self) -> usize {
        self.bits.len() * std::mem::size_of::<u64>()
    }
}

/// The distance from `point` to the box `b` (0 inside it).
fn distance_to_box(point: Vec3, b: &Bounds) -> f32 {
    (b.min - point).max(point - b.max).max(Vec3::ZERO).length()
}

/// How far inside its cell a face sample point is put, as a fraction of the cell's size.
const FACE_INSET: f32 = 1e-4;

/// The sample points of `cell`: the `n³` interior grid and the `m × m` grid on each face that is
/// not on the boundary of `hull` (the whole grid), less those inside an occluder.
///
/// Why the faces: an object outside the cell seen from a point inside it
/// is seen along a segment that leaves the cell through a face, and from
/// the point where it crosses the face the object is seen in the same
/// direction, along a part of the same segment. So the free points of the
/// faces (a room's doors, open space) see everything outside the cell that
/// the cell sees, and a sampling of the faces catches views through a door
/// that points in the middle of the room miss. A face on the hull of the
/// grid needs no points: every object is inside the grid, which is convex,
/// so no such segment crosses it.
pub fn sample_points(
    scene: &Occluders,
    cell: &Bounds,
    hull: &Bounds,
    settings: &PvsSettings,
) -> Vec<Vec3> {
    let size = cell.max - cell.min;
    let mut fractions = Vec::new();
    let n = settings.points_per_axis;
    for (i, j, k) in (0..n).flat_map(|i| (0..n).flat_map(move |j| (0..n).map(move |k| (i, j, k)))) {
        fractions.push((Vec3::new(i as f32, j as f32, k as f32) + 0.5) / n as f32);
    }
    let m = settings.face_points;
    for axis in 0..3 {
        for (side, on_hull) in [
            (FACE_INSET, cell.min[axis] <= hull.min[axis]),
            (1.0 - FACE_INSET, cell.max[axis] >= hull.max[axis]),
        ] {
            if on_hull {
                continue;
            }
            for a in 0..m {
                for b in 0..m {
                    let mut f = Vec3::ZERO;
                    f[axis] = side;
                    f[(axis + 1) % 3] = (a as f32 + 0.5) / m as f32;
                    f[(axis + 2) % 3] = (b as f32 + 0.5) / m as f32;
                    fractions.push(f);
                }
            }
        }
    }
    fractions
        .into_iter()
        .map(|f| cell.min + f * size)
        .filter(|&p| {
            !scene
                .bounds
                .iter()
                .zip(scene.occluder)
                .any(|(b, &o)| o && b.min.cmplt(p).all() && p.cmplt(b.max).all())
        })
        .collect()
}

/// The `6d²` directions of the cube of directions.
fn directions(d: u32) -> Vec<Vec3> {
    (0..6)
        .flat_map(|face| {
            (0..d).flat_map(move |a| (0..d).map(move |b| cube_direction(face, a, b, d)))
        })
        .collect()
}

/// A box as seen from a sample point: how far it is, and the cone of directions that can reach it.
#[derive(Clone, Copy, Debug)]
struct Seen {
    /// The box.
    index: usize,
    /// Its distance from the point: no ray enters it sooner.
    distance: f32,
    /// The unit direction to the centre of its bounding sphere.
    axis: Vec3,
    /// The cosine of the cone round `axis` that holds the sphere (−1: the point is inside it).
    cos_cone: f32,
}

/// The boxes `keep` selects, as seen from `origin`, nearest first.
fn seen_from(origin: Vec3, boxes: &[Bounds], keep: impl Fn(usize) -> bool) -> Vec<Seen> {
    let mut seen: Vec<Seen> = boxes
        .iter()
        .enumerate()
        .filter(|&(k, _)| keep(k))
        .map(|(index, b)| {
            let to = b.centre() - origin;
            let radius = 0.5 * b.diagonal();
            let d = to.length();
            let (axis, cos_cone) = if d <= radius * 1.001 {
                (Vec3::X, -1.0)
            } else {
                (to / d, (1.0 - (radius / d).powi(2)).sqrt() * 0.999)
            };
            Seen {
                index,
                distance: distance_to_box(origin, b),
                axis,
                cos_cone,
            }
        })
        .collect();
    seen.sort_by(|a, b| a.distance.total_cmp(&b.distance));
    seen
}

/// The set of one cell and the number of rays cast for it.
///
/// Two shortcuts that change no answer (a test compares with
/// [`cell_set_brute_force`]): a ray cannot enter a box sooner than the
/// box's distance from the ray's origin, so with the boxes sorted by that
/// distance a ray stops testing them once it is past the occluder it
/// stopped at (a ray that meets its own room's wall two units away tests
/// only the boxes within two units); and a ray whose direction is outside
/// the cone that holds a box's bounding sphere cannot hit the box, which
/// three multiplications tell before the slab test.
fn cell_set(
    scene: &Occluders,
    cell: &Bounds,
    hull: &Bounds,
    settings: &PvsSettings,
) -> (Vec<u64>, u64) {
    let objects = scene.bounds.len();
    let mut bits = vec![0u64; objects.div_ceil(64).max(1)];
    let widened: Vec<Bounds> = scene
        .bounds
        .iter()
        .map(|b| Bounds {
            min: b.min - Vec3::splat(settings.margin),
            max: b.max + Vec3::splat(settings.margin),
        })
        .collect();
    let directions = directions(settings.directions_per_face.max(1));
    let mut rays = 0u64;
    for origin in sample_points(scene, cell, hull, settings) {
        let occluders = seen_from(origin, scene.bounds, |k| scene.occluder[k]);
        let candidates = seen_from(origin, &widened, |_| true);
        for &direction in &directions {
            let inv = direction.recip();
            rays += 1;
            // The first occluder along the ray ...
            let mut t_stop = f32::INFINITY;
            for o in &occluders {
                if o.distance > t_stop {
                    break;
                }
                if direction.dot(o.axis) < o.cos_cone {
                    continue;
                }
                if let Some((t, _)) = ray_box(&scene.bounds[o.index], origin, inv, 0.0, t_stop) {
                    t_stop = t_stop.min(t);
                }
            }
            // ... and every object entered before it (or at it).
            let reach = t_stop * (1.0 + 1e-5);
            for c in &candidates {
                if c.distance > reach {
                    break;
                }
                let (word, bit) = (c.index / 64, 1u64 << (c.index % 64));
                if bits[word] & bit == 0
                    && direction.dot(c.axis) >= c.cos_cone
                    && ray_box(&widened[c.index], origin, inv, 0.0, reach).is_some()
                {
                    bits[word] |= bit;
                }
            }
        }
    }
    (bits, rays)
}

/// The objects potentially visible from `cell`, sampled as `settings` say: one cell of [`Pvs::build`].
pub fn visible_from(
    scene: &Occluders,
    cell: &Bounds,
    hull: &Bounds,
    settings: &PvsSettings,
) -> Vec<usize> {
    let (bits, _) = cell_set(scene, cell, hull, settings);
    (0..scene.bounds.len())
        .filter(|&k| bits[k / 64] & (1u64 << (k % 64)) != 0)
        .collect()
}

/// The same set by brute force: every ray tested against every box (the check of [`cell_set`]'s shortcuts).
pub fn cell_set_brute_force(
    scene: &Occluders,
    cell: &Bounds,
    hull: &Bounds,
    settings: &PvsSettings,
) -> Vec<usize> {
    let widen = Vec3::splat(settings.margin);
    let mut seen = vec![false; scene.bounds.len()];
    for origin in sample_points(scene, cell, hull, settings) {
        for direction in directions(settings.directions_per_face.max(1)) {
            let inv = direction.recip();
            let t_stop = scene
                .bounds
                .iter()
                .zip(scene.occluder)
                .filter(|(_, o)| **o)
                .filter_map(|(b, _)| ray_box(b, origin, inv, 0.0, f32::INFINITY))
                .map(|(t, _)| t)
                .fold(f32::INFINITY, f32::min);
            for (object, b) in scene.bounds.iter().enumerate() {
                let wide = Bounds {
                    min: b.min - widen,
                    max: b.max + widen,
                };
                if ray_box(&wide, origin, inv, 0.0, t_stop * (1.0 + 1e-5)).is_some() {
                    seen[object] = true;
                }
            }
        }
    }
    (0..seen.len()).filter(|&k| seen[k]).collect()
}
