//! The uniform grid: space cut into equal cells, walked cell by cell along the ray (3D-DDA).
//!
//! The scene's bounding box is divided into `n_x × n_y × n_z` equal boxes,
//! the *cells*, and each cell lists the primitives (triangles, spheres) that
//! overlap it. A ray
//! visits the cells it passes through in order, front to back, with the
//! 3D digital differential analyser of Amanatides and Woo (1987, "A fast
//! voxel traversal algorithm for ray tracing"): from the current cell it
//! steps into the neighbour across whichever of the three next cell walls
//! (x, y or z) it reaches first, at the smallest of
//! `t_next_x, t_next_y, t_next_z`, where `t_next_a = (wall_a − O_a)/D_a`.
//!
//! Three details make it correct and cheap:
//!
//! - **Hits outside the current cell.** A triangle listed in the current
//!   cell may be hit *beyond* it, in a later cell, where a nearer triangle
//!   may still be waiting. So the nearest hit found so far is kept across
//!   cells, and the walk stops only when it lies inside the cells walked so
//!   far: `t_hit ≤ t_exit` of the current cell.
//! - **Mailboxing.** A triangle that spans several cells would be tested
//!   again in each. Each ray keeps a *mailbox* of the triangles it has
//!   already tested and skips them. The mailbox is per-ray state, and
//!   [`Accelerator`] is shared between threads (`Sync`), so it cannot live
//!   in the grid: it is a small fixed-size array on the ray's stack,
//!   [`MAILBOX_SLOTS`] triangle ids, direct-mapped by the id's low bits (a
//!   one-way cache: a collision evicts the older id, which at worst costs a
//!   second test of it, never a wrong answer). Neighbouring triangles of a
//!   mesh have neighbouring ids, so they do not collide. No allocation, no
//!   lock, no thread-local, and no per-triangle stamp array to clear. With
//!   the nearest hit kept across cells (above), skipping a triangle tested
//!   before can never lose a hit.
//! - **Resolution.** `λ·N` cells for `N` triangles ([`DEFAULT_DENSITY`]
//!   λ = 4), shaped like the box: `n_a = round(e_a · (λN / V)^(1/3))` for
//!   the box's edges `e_a` and volume `V`, at least 1, and at most
//!   [`MAX_CELLS_PER_AXIS`]. A flat axis (a scene in one plane) gets one
//!   cell and the others share the `λN` between them.
//!
//! Triangles go into the cells they really overlap (the separating-axis
//! test [`triangle_overlaps_box`]), not every cell of their bounding box,
//! which matters for long diagonal triangles. Cells are padded by a small
//! fraction of their size ([`CELL_PAD`]) when they are filled, so that a
//! ray walking within rounding of a cell's edge or corner finds the
//! triangle in whichever neighbour it steps into.
//!
//! Where it fails: a grid has one cell size for the whole scene. A small
//! detailed object in a large empty scene (the *teapot in a stadium*) falls
//! into a few cells holding thousands of triangles each, and a point where
//! many triangles meet (the apex of a fan) fills its cell with all of them.
//! Hierarchies (BVHs, kd-trees, octrees) adapt their cells to the geometry;
//! the grid does not.

use crate::aabb::Aabb;
use crate::accel::{
    Accelerator, Nearest, PreparedRay, Primitive, PrimitiveHit, Stats, leaf_blocks,
};
use crate::ray::Ray;
use crate::triangle::Triangle;
use glam::{UVec3, Vec3};

/// λ, the default number of cells per primitive, `4` (the brief's 3-5; Cleary and Wyvill, pbrt use similar).
pub const DEFAULT_DENSITY: f32 = 4.0;

/// The most cells along any axis, `1024`, so a huge primitive count cannot ask for gigabytes.
pub const MAX_CELLS_PER_AXIS: u32 = 1024;

/// How many primitive ids a ray's mailbox remembers, `32` (a power of two).
pub const MAILBOX_SLOTS: usize = 32;

/// Cells are enlarged by this fraction of their size on each side when primitives are put into them, `1e-3`.
///
/// A triangle that passes within rounding of a cell's wall or corner is
/// listed in the cells on both sides, so the walk, whose steps at a corner
/// are decided by rounded `t`s, finds it whichever way it steps.
pub const CELL_PAD: f32 = 1e-3;

/// Whether a triangle overlaps an axis-aligned box: the separating-axis test of Akenine-Möller (2001).
///
/// Two convex bodies are disjoint exactly when some axis separates their
/// projections. For a triangle and a box, 13 axes suffice: the box's three
/// face normals (the triangle's bounding box against the box), the
/// triangle's normal `n = e0 × e1` (its plane against the box: the box's
/// projection on `n` has radius `r = h·|n|`), and the nine cross products
/// `x̂ × e_i, ŷ × e_i, ẑ × e_i` of the box's axes and the triangle's edges.
/// The box is given by its `centre` and its half-extents `half`; touching
/// counts as overlapping, and a degenerate triangle is tested as the
/// segment or point it is.
///
/// ```
/// use raytrace::accel::grid::triangle_overlaps_box;
/// use glam::Vec3;
/// let tri = [Vec3::new(0.0, 0.0, 0.0), Vec3::new(4.0, 0.0, 0.0), Vec3::new(0.0, 4.0, 0.0)];
/// assert!(triangle_overlaps_box(&tri, Vec3::new(1.0, 1.0, 0.0), Vec3::splat(0.5)));
/// // Inside the triangle's bounding box, but beyond its long edge x + y = 4.
/// assert!(!triangle_overlaps_box(&tri, Vec3::new(3.5, 3.5, 0.0), Vec3::splat(0.5)));
/// ```
#[doc(alias = "SAT")]
#[doc(alias = "separating axis")]
pub fn triangle_overlaps_box(vertices: &[Vec3; 3], centre: Vec3, half: Vec3) -> bool {
    let v = vertices.map(|p| p - centre);
    // The box's three face normals: the bounding boxes must overlap.
    let lo = v[0].min(v[1]).min(v[2]);
    let hi = v[0].max(v[1]).max(v[2]);
    if lo.cmpgt(half).any() || hi.cmplt(-half).any() {
        return false;
    }
    let e = [v[1] - v[0], v[2] - v[1], v[0] - v[2]];
    // The triangle's plane.
    let n = e[0].cross(e[1]);
    if n.dot(v[0]).abs() > half.dot(n.abs()) {
        return false;
    }
    // The nine edge cross products.
    for edge in e {
        for axis in [Vec3::X, Vec3::Y, Vec3::Z] {
            let a = axis.cross(edge);
            let p = [a.dot(v[0]), a.dot(v[1]), a.dot(v[2])];
            let r = half.dot(a.abs());
            if p[0].min(p[1]).min(p[2]) > r || p[0].max(p[1]).max(p[2]) < -r {
                return false;
            }
        }
    }
    true
}

/// A uniform grid of cells over primitives (triangles by default), traversed by 3D-DDA with mailboxing.
///
/// Primitives go into the cells they overlap by [`Primitive::overlaps_box`]:
/// for a triangle the separating-axis test [`triangle_overlaps_box`], for a
/// sphere its distance to the cell.
///
/// ```
/// use raytrace::accel::{grid::UniformGrid, Accelerator, Stats};
/// use raytrace::{triangle::Triangle, Ray};
/// use glam::Vec3;
/// let tris = [Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y)];
/// let grid = UniformGrid::new(&tris);
/// let mut stats = Stats::default();
/// let ray = Ray::new(Vec3::new(0.25, 0.25, 1.0), -Vec3::Z);
/// assert_eq!(grid.closest_hit(&ray, 0.0, f32::INFINITY, &mut stats).unwrap().t, 1.0);
/// assert_eq!(stats.primitive_tests, 1);
/// ```
#[doc(alias = "3D-DDA")]
#[doc(alias = "Amanatides-Woo")]
#[doc(alias = "voxel grid")]
#[derive(Clone, Debug)]
pub struct UniformGrid<P = Triangle> {
    primitives: Vec<P>,
    /// The box the cells divide (the primitives' bounds).
    bounds: Aabb,
    /// Cells per axis, `n_x, n_y, n_z`.
    resolution: UVec3,
    /// Edge lengths of one cell (0 on a flat axis).
    cell_size: Vec3,
    /// `1/cell_size`, 0 on a flat axis (every point falls in cell 0).
    inv_cell_size: Vec3,
    /// Cell `c` (x fastest, then y, then z) lists `cell_primitives[cell_start[c]..cell_start[c + 1]]`.
    cell_start: Vec<u32>,
    /// The primitive ids of all cells, one cell after the other.
    cell_primitives: Vec<u32>,
}

/// The ray's record of the primitives it has tested: a direct-mapped cache of ids (see the module doc).
struct Mailbox {
    slots: [u32; MAILBOX_SLOTS],
}

impl Mailbox {
    fn new() -> Mailbox {
        Mailbox {
            slots: [u32::MAX; MAILBOX_SLOTS],
        }
    }

    /// True if `id` was tested already; otherwise records it and returns false.
    fn seen(&mut self, id: u32) -> bool {
        let slot = &mut self.slots[id as usize % MAILBOX_SLOTS];
        if *slot == id {
            true
        } else {
            *slot = id;
            false
        }
    }
}

/// What the walk does with each cell: look at its primitives, given the `t` at which the ray leaves the cell.
enum Visit {
    /// Go on to the next cell.
    Continue,
    /// Stop the walk.
    Stop,
}

impl<P: Primitive> UniformGrid<P> {
    /// Builds a grid of about `λN` cells with λ = [`DEFAULT_DENSITY`].
    pub fn new(primitives: &[P]) -> UniformGrid<P> {
        UniformGrid::with_density(primitives, DEFAULT_DENSITY)
    }

    /// Builds a grid of about `density · N` cells (λ = `density` > 0), shaped like the scene's box.
    pub fn with_density(primitives: &[P], density: f32) -> UniformGrid<P> {
        debug_assert!(density > 0.0, "the grid needs a positive density");
        let bounds = primitives
            .iter()
            .fold(Aabb::EMPTY, |b, t| b.union(t.bounds()));
        let resolution = if primitives.is_empty() {
            UVec3::ONE
        } else {
            grid_resolution(bounds.extent(), density * primitives.len() as f32)
        };
        let extent = if primitives.is_empty() {
            Vec3::ZERO
        } else {
            bounds.extent()
        };
        let cell_size = extent / resolution.as_vec3();
        let inv_cell_size =
            Vec3::select(cell_size.cmpgt(Vec3::ZERO), cell_size.recip(), Vec3::ZERO);
        let mut grid = UniformGrid {
            primitives: primitives.to_vec(),
            bounds,
            resolution,
            cell_size,
            inv_cell_size,
            cell_start: Vec::new(),
            cell_primitives: Vec::new(),
        };
        grid.fill_cells();
        grid
    }

    /// Puts every primitive into the cells it overlaps, as one array per cell (counting sort).
    fn fill_cells(&mut self) {
        let cell_count = self.cell_count();
        let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(self.primitives.len() * 2);
        // Rounding pad, relative to the cell and to the coordinates' magnitude.
        let magnitude = self.bounds.min.abs().max(self.bounds.max.abs());
        let pad = CELL_PAD * self.cell_size + 1e-6 * magnitude;
        for (id, primitive) in self.primitives.iter().enumerate() {
            let b = primitive.bounds();
            let lo = self.cell_of(b.min - pad);
            let hi = self.cell_of(b.max + pad);
            self.insert(primitive, id as u32, lo, hi, pad, &mut pairs);
        }
        let mut count = vec![0u32; cell_count + 1];
        for &(cell, _) in &pairs {
            count[cell as usize + 1] += 1;
        }
        for c in 0..cell_count {
            count[c + 1] += count[c];
        }
        let mut next = count.clone();
        let mut cell_primitives = vec![0u32; pairs.len()];
        for &(cell, id) in &pairs {
            let slot = &mut next[cell as usize];
            cell_primitives[*slot as usize] = id;
            *slot += 1;
        }
        self.cell_start = count;
        self.cell_primitives = cell_primitives;
    }

    /// Adds `(cell, id)` for each cell of the block `lo..=hi` that the primitive overlaps.
    ///
    /// The block is halved along its longest side until it is one cell,
    /// and a half the primitive misses is dropped whole: a long thin
    /// triangle costs about the cells it touches, not its bounding box's.
    fn insert(
        &self,
        primitive: &P,
        id: u32,
        lo: UVec3,
        hi: UVec3,
        pad: Vec3,
        pairs: &mut Vec<(u32, u32)>,
    ) {
        let box_min = self.bounds.min + lo.as_vec3() * self.cell_size - pad;
        let box_max = self.bounds.min + (hi + 1).as_vec3() * self.cell_size + pad;
        let centre = 0.5 * (box_min + box_max);
        let half = 0.5 * (box_max - box_min);
        if !primitive.overlaps_box(centre, half) {
            return;
        }
        let size = hi - lo;
        if size == UVec3::ZERO {
            pairs.push((self.cell_index(lo), id));
            return;
        }
        let axis = if size.x >= size.y && size.x >= size.z {
            0
        } else if size.y >= size.z {
            1
        } else {
            2
        };
        let mid = lo[axis] + size[axis] / 2;
        let mut left_hi = hi;
        left_hi[axis] = mid;
        let mut right_lo = lo;
        right_lo[axis] = mid + 1;
        self.insert(primitive, id, lo, left_hi, pad, pairs);
        self.insert(primitive, id, right_lo, hi, pad, pairs);
    }

    /// The number of cells, `n_x·n_y·n_z`.
    pub fn cell_count(&self) -> usize {
        (self.resolution.x as usize) * (self.resolution.y as usize) * (self.resolution.z as usize)
    }

    /// Cells per axis, `(n_x, n_y, n_z)`.
    pub fn resolution(&self) -> UVec3 {
        self.resolution
    }

    /// The cell that contains point `p`, clamped to the grid.
    fn cell_of(&self, p: Vec3) -> UVec3 {
        let f = ((p - self.bounds.min) * self.inv_cell_size).floor();
        let max = (self.resolution - 1).as_vec3();
        f.clamp(Vec3::ZERO, max).as_uvec3()
    }

    /// The index of cell `(i, j, k)` in `cell_start`: x fastest.
    fn cell_index(&self, cell: UVec3) -> u32 {
        (cell.z * self.resolution.y + cell.y) * self.resolution.x + cell.x
    }

    /// The primitives listed in cell `index`.
    fn cell(&self, index: u32) -> &[u32] {
        let start = self.cell_start[index as usize] as usize;
        let end = self.cell_start[index as usize + 1] as usize;
        &self.cell_primitives[start..end]
    }

    /// Walks the cells the ray passes through within `(t_min, t_max)`, front to back (3D-DDA).
    ///
    /// `visit(cell primitives, t_exit)` is called for each cell with the `t`
    /// at which the ray leaves it; it returns whether to go on. `t_max` is
    /// re-read through `limit` before each step, so a hit found ends the
    /// walk at the hit's cell.
    fn walk(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
        mut visit: impl FnMut(&[u32], f32, &mut Stats) -> Visit,
    ) {
        if self.primitives.is_empty() {
            return;
        }
        let o = ray.origin;
        let d = ray.direction;
        let inv_d = d.recip();
        let Some(t_enter) = self.bounds.slab_test(o, inv_d, t_min, t_max) else {
            return;
        };
        let mut cell = self.cell_of(ray.at(t_enter));
        // Per axis: the step (+1 or −1), and the t of the next wall (∞ if D_a = 0).
        let mut step = [0i32; 3];
        let mut t_next = [f32::INFINITY; 3];
        let wall_t = |axis: usize, index: u32| {
            (self.bounds.min[axis] + index as f32 * self.cell_size[axis] - o[axis]) * inv_d[axis]
        };
        for axis in 0..3 {
            if d[axis] > 0.0 {
                step[axis] = 1;
                t_next[axis] = wall_t(axis, cell[axis] + 1);
            } else if d[axis] < 0.0 {
                step[axis] = -1;
                t_next[axis] = wall_t(axis, cell[axis]);
            }
        }
        loop {
            stats.node_tests += 1;
            let axis = if t_next[0] < t_next[1] && t_next[0] < t_next[2] {
                0
            } else if t_next[1] < t_next[2] {
                1
            } else {
                2
            };
            let t_exit = t_next[axis];
            if let Visit::Stop = visit(self.cell(self.cell_index(cell)), t_exit, stats) {
                return;
            }
            if t_exit > t_max {
                return;
            }
            // Step into the neighbour across the wall of `axis`.
            let next = cell[axis] as i32 + step[axis];
            if next < 0 || next >= self.resolution[axis] as i32 {
                return;
            }
            cell[axis] = next as u32;
            let wall = if step[axis] > 0 {
                next as u32 + 1
            } else {
                next as u32
            };
            t_next[axis] = wall_t(axis, wall);
        }
    }
}

/// Cells per axis for about `cells` cells shaped like a box of edges `extent`.
///
/// `n_a = round(e_a·k)` with `k = (cells/Π e_a)^(1/d)` over the `d` axes
/// that are not flat (an axis shorter than 10⁻⁶ of the longest is flat and
/// gets one cell); each `n_a` is clamped to `1..=MAX_CELLS_PER_AXIS`.
fn grid_resolution(extent: Vec3, cells: f32) -> UVec3 {
    let longest = extent.max_element();
    if longest.is_nan() || longest <= 0.0 {
        return UVec3::ONE;
    }
    let active: Vec<usize> = (0..3).filter(|&a| extent[a] > 1e-6 * longest).collect();
    let volume: f32 = active.iter().map(|&a| extent[a] / longest).product();
    // k in units of the longest edge, so the product cannot underflow.
    let k = (cells / volume).powf(1.0 / active.len() as f32);
    let mut resolution = UVec3::ONE;
    for a in active {
        let n = (extent[a] / longest * k).round();
        resolution[a] = n.clamp(1.0, MAX_CELLS_PER_AXIS as f32) as u32;
    }
    resolution
}

impl<P: Primitive> Accelerator<P> for UniformGrid<P> {
    fn name(&self) -> String {
        "grid".into()
    }

    fn closest_hit(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
    ) -> Option<PrimitiveHit> {
        let prepared = PreparedRay::new(ray);
        let mut mailbox = Mailbox::new();
        let mut nearest = Nearest::new(t_max);
        self.walk(ray, t_min, t_max, stats, |ids, t_exit, stats| {
            for &id in ids {
                if mailbox.seen(id) {
                    continue;
                }
                stats.primitive_tests += 1;
                let limit = nearest.test_limit();
                if let Some(t) = self.primitives[id as usize].intersect_t(&prepared, t_min, limit) {
                    nearest.offer(t, id);
                }
            }
            // Only a hit inside the cells walked so far is surely the nearest.
            if nearest.box_limit() <= t_exit {
                Visit::Stop
            } else {
                Visit::Continue
            }
        });
        nearest.hit()
    }

    fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32, stats: &mut Stats) -> bool {
        let prepared = PreparedRay::new(ray);
        let mut mailbox = Mailbox::new();
        let mut found = false;
        self.walk(ray, t_min, t_max, stats, |ids, _, stats| {
            // The mailbox skips a primitive already tested in an earlier cell.
            let untested = ids.iter().copied().filter(|&id| !mailbox.seen(id));
            if leaf_blocks(&self.primitives, untested, &prepared, t_min, t_max, stats) {
                found = true;
                return Visit::Stop;
            }
            Visit::Continue
        });
        found
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of_val(self.cell_start.as_slice())
            + std::mem::size_of_val(self.cell_primitives.as_slice())
            + std::mem::size_of_val(self.primitives.as_slice())
            + std::mem::size_of::<Self>()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flat_scene_gets_one_cell_across_its_thickness() {
        let r = grid_resolution(Vec3::new(2.0, 0.0, 1.0), 800.0);
        assert_eq!(r.y, 1);
        assert_eq!((r.x, r.z), (40, 20));
    }

    #[test]
    fn a_cubic_scene_gets_about_lambda_n_cells() {
        let r = grid_resolution(Vec3::splat(3.0), 4.0 * 1000.0);
        assert_eq!(r, UVec3::splat(16));
    }

    #[test]
    fn the_mailbox_skips_a_triangle_it_has_seen_and_forgets_on_collision() {
        let mut m = Mailbox::new();
        assert!(!m.seen(7));
        assert!(m.seen(7));
        assert!(!m.seen(7 + MAILBOX_SLOTS as u32));
        assert!(!m.seen(7));
    }

    #[test]
    fn a_triangle_spanning_many_cells_is_tested_once_per_ray() {
        // One long triangle along x, and many small ones to make many cells.
        let mut tris = vec![Triangle::new(
            Vec3::new(0.0, 0.0, -1.0),
            Vec3::new(10.0, 0.0, -1.0),
            Vec3::new(10.0, 0.1, -1.0),
        )];
        for k in 0..200 {
            let x = k as f32 * 0.05;
            tris.push(Triangle::new(
                Vec3::new(x, 1.0, 1.0),
                Vec3::new(x + 0.01, 1.0, 1.0),
                Vec3::new(x, 1.01, 1.0),
            ));
        }
        let grid = UniformGrid::new(&tris);
        assert!(grid.resolution().x > 10);
        // Along the long triangle, just above it: it is in every cell walked.
        let ray = Ray::new(Vec3::new(-1.0, 0.01, -0.999), Vec3::X);
        let mut stats = Stats::default();
        assert!(
            grid.closest_hit(&ray, 0.0, f32::INFINITY, &mut stats)
                .is_none()
        );
        assert!(stats.node_tests > 10);
        assert_eq!(stats.primitive_tests, 1);
    }

    #[test]
    fn a_hit_beyond_the_current_cell_does_not_hide_a_nearer_one() {
        // A long tilted triangle listed in the first cells is hit far away;
        // a small triangle in a later cell is nearer than that hit.
        // In the plane z = 0.95 − 0.01·x: within 0.05 of the ray from x = 0, met at x = 5.
        let long = Triangle::new(
            Vec3::new(0.0, -1.0, 0.95),
            Vec3::new(0.0, 1.0, 0.95),
            Vec3::new(10.0, 0.0, 0.85),
        );
        let near = Triangle::new(
            Vec3::new(3.0, -0.5, -1.0),
            Vec3::new(3.0, 0.5, -1.0),
            Vec3::new(3.0, 0.0, 1.0),
        );
        let mut tris = vec![long, near];
        for k in 0..100 {
            let x = k as f32 * 0.1;
            tris.push(Triangle::new(
                Vec3::new(x, 3.0, 0.0),
                Vec3::new(x + 0.01, 3.0, 0.0),
                Vec3::new(x, 3.01, 0.0),
            ));
        }
        let grid = UniformGrid::new(&tris);
        let ray = Ray::new(Vec3::new(-1.0, 0.0, 0.05), Vec3::X);
        let mut stats = Stats::default();
        let hit = grid
            .closest_hit(&ray, 0.0, f32::INFINITY, &mut stats)
            .unwrap();
        assert_eq!(hit.primitive, 1);
        assert!((hit.t - 4.0).abs() < 1e-5);
    }
}
