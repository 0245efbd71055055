//! Section 5.3.5: acceleration structures, every one behind one trait, over any bounded primitive.
//!
//! The chapter's estimate of the cost of ray tracing without help is
//! 1280 × 1024 pixels × 5 rays per pixel × 4 levels × 100,000 objects
//! intersection tests for one image. Each structure here removes most of
//! those tests by testing a ray first against cheap bounding volumes or
//! cells, and only then against the primitives inside. They all answer the
//! same two questions (the nearest hit, and whether there is any hit), so
//! they share one trait, [`Accelerator`], and one conformance suite
//! (`tests/accel_conformance.rs`) that checks each of them against brute
//! force, on triangle meshes and on scenes of spheres and triangles mixed.
//!
//! | module | structure | `name()` |
//! |---|---|---|
//! | (this module) | [`BruteForce`]: every primitive, the oracle | `brute_force` |
//! | [`bvh`] | bounding volume hierarchy of boxes, median split or surface area heuristic, 32-byte nodes | `bvh_median`, `bvh_sah` |
//! | [`kdop`] | the chapter's "parallel 2n-hedra": Kay-Kajiya slabs (k-DOPs) with 3, 7 or 13 directions on the SAH tree | `kdop3`, `kdop7`, `kdop13` |
//! | [`grid`] | uniform grid, about 4 cells per primitive, walked by 3D-DDA (Amanatides-Woo) with a per-ray mailbox | `grid` |
//! | [`bsp`] | the BSP tree with arbitrary planes: an auto-partition (each cut is the plane of one of the node's triangles), axis-aligned cuts where none separates | `bsp` |
//! | [`kdtree`] | the BSP tree as a kd-tree: axis-aligned cuts by the surface area heuristic, front-to-back with a stack | `kdtree` |
//! | [`octree`] | octree: cubes cut at their centres down to 8 primitives, children visited in ray order | `octree` |
//! | (`raytrace::figures::primary_rays`) | the benchmark of `shared/bench/primary-rays.md` (its teapot, camera, rays and checksums) is a figure scene, not a structure | |
//!
//! [`AcceleratorKind`] names them all (the scene files' `render.accelerator`
//! and `render --accelerator`) and builds any of them over any primitive.
//!
//! # One family over any primitive
//!
//! Every structure is generic over the primitive it holds, `P:`
//! [`Primitive`]. What a structure needs to know about a primitive is
//! little: its box ([`Bounded`]); the distance `t` at which a ray meets it
//! ([`Primitive::intersect_t`]); and, to sort it into cells or bound it by
//! slabs, whether it overlaps a box and how far it reaches along a
//! direction (both with correct, box-based defaults). The benchmarks trace
//! triangle meshes, `Bvh<Triangle>` (the default type parameter, so
//! `Bvh::sah(&triangles)` reads as it always did); the tracer puts a whole
//! scene into one `Bvh<ScenePrimitive>`, its spheres and the triangles of its
//! meshes side by side ([`crate::objects`]).
//!
//! Why generic, rather than structures of primitive *indices* that call back
//! into the scene for each exact test:
//!
//! - **Speed.** A callback through a trait object costs an indirect call per
//!   primitive test, which the compiler cannot inline; the generic code is
//!   compiled once per primitive type, with the test inlined into the
//!   traversal loop, and the scene's two-variant enum costs a well-predicted
//!   branch per test, not a call. `Bvh<Triangle>` runs 778 instructions per
//!   primary ray of the bunny where the triangle-only hierarchy it replaced
//!   ran 748 (callgrind, `examples/primary_rays.rs` at 512²: the tie rule and
//!   the lazy shear below).
//! - **Memory order.** A structure keeps its own copy of the primitives in
//!   the order it visits them (a BVH's leaves are contiguous runs), instead
//!   of jumping through an index into the scene's list for every test.
//! - **Readability.** Each structure is a self-contained value: build it
//!   from a slice, ask it about a ray. The price is one copy of each
//!   primitive inside the structure.
//!
//! # The same answer, bit for bit
//!
//! Every structure reports the primitive brute force reports: the nearest
//! one with `t_min < t < t_max`, and where two are hit at exactly the same
//! `t` (duplicates, primitives meeting at a point), the one with the lower
//! index. Each structure applies that rule as it finds hits, whatever order
//! it visits them in, so the tracer renders the same image, bit for bit,
//! with any of them.

use crate::aabb::{Aabb, Bounded};
use crate::ray::Ray;
use crate::triangle::{Triangle, WatertightRay};
use glam::Vec3;
use serde::{Deserialize, Serialize};

pub mod bsp;
pub mod bvh;
pub mod grid;
pub mod kdop;
pub mod kdtree;
pub mod octree;

/// What a structure counts while it traces one ray: the two costs of section 5.3.5.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Tests of a ray against a node's bounding volume, or steps into a cell.
    pub node_tests: u64,
    /// Tests of a ray against a primitive (a triangle, a sphere).
    pub primitive_tests: u64,
}

impl std::ops::AddAssign for Stats {
    fn add_assign(&mut self, other: Stats) {
        self.node_tests += other.node_tests;
        self.primitive_tests += other.primitive_tests;
    }
}

/// A ray prepared for many primitive tests: the ray, and what the tests need that depends on the ray alone.
///
/// A structure builds one per query and hands it to every
/// [`Primitive::intersect_t`]: the triangle test's axis permutation and
/// shear ([`WatertightRay`]) are then computed once per ray instead of once
/// per triangle (three divisions each), and only if the ray meets a
/// triangle at all: on `spheres.json` (no triangles) computing them for
/// every query cost 4.6 % of the render's instructions (callgrind: 44 M of
/// 954 M with brute force), which the lazy cell removes.
#[derive(Clone, Debug)]
pub struct PreparedRay {
    /// The ray itself.
    pub ray: Ray,
    /// The per-ray half of the watertight triangle test, computed on first use.
    watertight: std::cell::OnceCell<WatertightRay>,
}

impl PreparedRay {
    /// Prepares `ray`.
    #[inline(always)]
    pub fn new(ray: &Ray) -> PreparedRay {
        PreparedRay {
            ray: *ray,
            watertight: std::cell::OnceCell::new(),
        }
    }

    /// The per-ray half of the watertight triangle test ([`WatertightRay::new`]), computed the first time it is asked for.
    #[inline(always)]
    pub fn watertight(&self) -> &WatertightRay {
        self.watertight
            .get_or_init(|| WatertightRay::new(&self.ray))
    }
}

/// An interval `lo ≤ n·p ≤ hi` of a direction `n` holding a primitive: one slab of a k-DOP ([`kdop`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slab {
    /// The smallest `n·p` over the primitive's points (or a little less).
    pub lo: f32,
    /// The largest `n·p` (or a little more).
    pub hi: f32,
}

/// `n·p` for a slab direction and a bound on its rounding error (0 along an axis, where it is exact).
///
/// The slab directions of [`kdop::SLAB_DIRECTIONS`] have components 0 and
/// ±1, so the products are exact and only the two additions round:
/// `|error| ≤ γ₃·Σ|n_k·p_k|` (pbrt §6.8.1).
pub fn project(n: Vec3, p: Vec3) -> (f32, f32) {
    let s = n.x * p.x + n.y * p.y + n.z * p.z;
    let axis = n.cmpne(Vec3::ZERO).bitmask().count_ones() == 1;
    let error = if axis {
        0.0
    } else {
        crate::aabb::gamma(3) * (n * p).abs().element_sum()
    };
    (s, error)
}

/// A bounded primitive that an acceleration structure can hold: a triangle, a sphere, the scene's [`ScenePrimitive`](crate::objects::ScenePrimitive).
///
/// Only [`intersect_t`](Primitive::intersect_t) (and the box of
/// [`Bounded`]) must be written; the other two have correct defaults
/// computed from the box, which a primitive may tighten.
pub trait Primitive: Bounded + Clone + Send + Sync {
    /// The nearest `t` with `t_min < t < t_max` at which the ray meets the primitive, or `None`.
    ///
    /// Only the distance: the tracer computes the normal and the rest of the
    /// hit record once, for the nearest primitive, not for every primitive a
    /// ray meets on its way.
    fn intersect_t(&self, ray: &PreparedRay, t_min: f32, t_max: f32) -> Option<f32>;

    /// Whether the primitive meets the box `centre ± half` (touching counts): where the grid and the octree list it.
    ///
    /// A `true` for a box it misses costs a useless test there, never a wrong
    /// answer; the default compares the primitive's box with it.
    fn overlaps_box(&self, centre: Vec3, half: Vec3) -> bool {
        let b = self.bounds();
        let cell = Aabb {
            min: centre - half,
            max: centre + half,
        };
        b.min.cmple(cell.max).all() && cell.min.cmple(b.max).all()
    }

    /// An interval of `n·p` that holds every point `p` of the primitive, for the slab direction `n` (a k-DOP's slab).
    ///
    /// The default projects the 8 corners of the box (so a k-DOP over such
    /// primitives is no tighter than their boxes); the interval is widened by
    /// the rounding error of each projection.
    fn slab(&self, n: Vec3) -> Slab {
        let b = self.bounds();
        let mut slab = Slab {
            lo: f32::INFINITY,
            hi: f32::NEG_INFINITY,
        };
        for k in 0..8 {
            let corner = Vec3::select(
                glam::BVec3::new(k & 1 != 0, k & 2 != 0, k & 4 != 0),
                b.max,
                b.min,
            );
            let (s, error) = project(n, corner);
            slab.lo = slab.lo.min(s - error);
            slab.hi = slab.hi.max(s + error);
        }
        slab
    }

    /// The plane the primitive lies in, as a unit normal `n`: the candidate
    /// cut a BSP auto-partition ([`bsp`]) takes from it. `None` (the
    /// default) for a primitive that is not flat, such as a sphere.
    fn supporting_normal(&self) -> Option<Vec3> {
        None
    }
}

/// The nearest primitive a ray hits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrimitiveHit {
    /// Distance along the ray.
    pub t: f32,
    /// Index of the primitive in the slice the structure was built from.
    pub primitive: u32,
}

/// Whether one of the primitives `ids` blocks the ray within `(t_min, t_max)`, stopping at the first.
///
/// The leaf test of every structure's any-hit query: a shadow ray needs a
/// blocker, not the nearest one. Each primitive tested counts in `stats`.
pub(crate) fn leaf_blocks<P: Primitive>(
    primitives: &[P],
    ids: impl IntoIterator<Item = u32>,
    ray: &PreparedRay,
    t_min: f32,
    t_max: f32,
    stats: &mut Stats,
) -> bool {
    ids.into_iter().any(|id| {
        stats.primitive_tests += 1;
        primitives[id as usize]
            .intersect_t(ray, t_min, t_max)
            .is_some()
    })
}

/// The nearest hit found so far while a structure walks, and the one rule by which a new hit replaces it.
///
/// A primitive hit at `t` becomes the nearest if `t` is smaller, or if it is
/// the same and its index is lower. Every structure (brute force included)
/// applies this as it finds hits, so all report the same primitive whatever
/// order they visit them in: where two primitives are hit at exactly the
/// same `t`, the lower index, as brute force finds it.
///
/// Boxes and cells are pruned against [`Nearest::box_limit`], a little
/// beyond the nearest hit: a box's entry `t` is computed with other
/// roundings than a primitive's `t`, and a flat box around a triangle (a
/// leaf of duplicates, or of triangles in one plane) can be "entered" a few
/// ulps after the triangle is hit. Pruning it at the hit's exact `t` would
/// lose a tie or a nearer hit by an ulp (the conformance suite found it).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Nearest {
    /// The nearest hit's `t`, or the query's `t_max` while there is none.
    t: f32,
    /// What primitive tests are given as their `t_max`: see [`Nearest::test_limit`].
    limit: f32,
    /// The nearest hit's `t` plus its rounding slack: see [`Nearest::box_limit`].
    box_limit: f32,
    /// The nearest hit's primitive (`u32::MAX` while there is none).
    primitive: u32,
}

impl Nearest {
    /// No hit yet; hits must have `t < t_max`.
    #[inline(always)]
    pub(crate) fn new(t_max: f32) -> Nearest {
        Nearest {
            t: t_max,
            limit: t_max,
            box_limit: t_max,
            primitive: u32::MAX,
        }
    }

    /// The `t` beyond which no box, cell or primitive can hold the nearest hit, with the slack
    /// `2γ₃·|t|` for the rounding of box and cell entries (pbrt's slab-test bound, §6.8.2).
    #[inline(always)]
    pub(crate) fn box_limit(&self) -> f32 {
        self.box_limit
    }

    /// The `t_max` to pass to a primitive's test: the query's `t_max`, then one ulp above the nearest hit, so a primitive hit at exactly that `t` is still found (and wins if its index is lower).
    #[inline(always)]
    pub(crate) fn test_limit(&self) -> f32 {
        self.limit
    }

    /// Offers primitive `primitive`, hit at `t < test_limit()`.
    #[inline(always)]
    pub(crate) fn offer(&mut self, t: f32, primitive: u32) {
        if t < self.t || (t == self.t && primitive < self.primitive) {
            self.t = t;
            self.limit = t.next_up();
            self.box_limit = t + 2.0 * crate::aabb::gamma(3) * t.abs();
            self.primitive = primitive;
        }
    }

    /// The nearest hit, if any was offered.
    #[inline(always)]
    pub(crate) fn hit(self) -> Option<PrimitiveHit> {
        (self.primitive != u32::MAX).then_some(PrimitiveHit {
            t: self.t,
            primitive: self.primitive,
        })
    }
}

/// An acceleration structure over a fixed list of primitives (triangles unless said otherwise).
///
/// Every implementation must give the same answers as [`BruteForce`]: the
/// nearest *primitive* along the ray (not the nearest box) with `t_min < t
/// < t_max`, the lower index where two are hit at exactly the same `t`.
/// Triangles use the watertight test ([`Triangle::intersect_watertight`]),
/// so all structures agree on shared edges too.
pub trait Accelerator<P: Primitive = Triangle>: Send + Sync {
    /// A short name for charts and tables, e.g. `"bvh_sah"`.
    fn name(&self) -> String;

    /// The nearest primitive hit with `t_min < t < t_max`, counting the tests into `stats`.
    fn closest_hit(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
    ) -> Option<PrimitiveHit>;

    /// Whether any primitive is hit with `t_min < t < t_max`: the shadow-ray
    /// query, which may stop at the first occluder it finds.
    fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32, stats: &mut Stats) -> bool;

    /// The memory the structure holds, in bytes (its nodes and cells, and its copy of the primitives).
    fn memory_bytes(&self) -> usize;
}

/// No structure at all: every ray is tested against every primitive. The oracle.
///
/// ```
/// use raytrace::accel::{Accelerator, BruteForce, Stats};
/// use raytrace::{sphere::Sphere, Ray};
/// use glam::Vec3;
/// let spheres = [Sphere::new(Vec3::new(0.0, 0.0, -5.0), 1.0), Sphere::new(Vec3::new(0.0, 0.0, -3.0), 1.0)];
/// let brute = BruteForce::new(&spheres);
/// let mut stats = Stats::default();
/// let hit = brute.closest_hit(&Ray::new(Vec3::ZERO, -Vec3::Z), 0.0, f32::INFINITY, &mut stats).unwrap();
/// assert_eq!((hit.t, hit.primitive), (2.0, 1));
/// assert_eq!(stats.primitive_tests, 2);
/// ```
#[derive(Clone, Debug)]
pub struct BruteForce<P = Triangle> {
    primitives: Vec<P>,
}

impl<P: Primitive> BruteForce<P> {
    /// "Builds" brute force: keeps a copy of the primitives.
    pub fn new(primitives: &[P]) -> BruteForce<P> {
        BruteForce {
            primitives: primitives.to_vec(),
        }
    }
}

impl<P: Primitive> Accelerator<P> for BruteForce<P> {
    fn name(&self) -> String {
        "brute_force".into()
    }

    fn closest_hit(
        &self,
        ray: &Ray,
        t_min: f32,
        t_max: f32,
        stats: &mut Stats,
    ) -> Option<PrimitiveHit> {
        let prepared = PreparedRay::new(ray);
        let mut nearest = Nearest::new(t_max);
        for (k, primitive) in self.primitives.iter().enumerate() {
            if let Some(t) = primitive.intersect_t(&prepared, t_min, nearest.test_limit()) {
                nearest.offer(t, k as u32);
            }
        }
        stats.primitive_tests += self.primitives.len() as u64;
        nearest.hit()
    }

    fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32, stats: &mut Stats) -> bool {
        let prepared = PreparedRay::new(ray);
        self.primitives.iter().any(|primitive| {
            stats.primitive_tests += 1;
            primitive.intersect_t(&prepared, t_min, t_max).is_some()
        })
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of_val(self.primitives.as_slice())
    }
}

/// Which acceleration structure: the choice of the scene files' `render.accelerator` and of `render --accelerator`.
///
/// The names are the structures' [`Accelerator::name`]s. The default,
/// [`AcceleratorKind::BvhSah`], is the fastest on this crate's scenes
/// (`chart_scene_scale`, the sphereflake and teapot renders).
///
/// ```
/// use raytrace::accel::AcceleratorKind;
/// let kind: AcceleratorKind = "kdop7".parse().unwrap();
/// assert_eq!(kind, AcceleratorKind::Kdop7);
/// assert_eq!(kind.to_string(), "kdop7");
/// assert!("bsp_tree".parse::<AcceleratorKind>().unwrap_err().contains("bvh_sah"));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AcceleratorKind {
    /// [`BruteForce`]: every primitive for every ray.
    BruteForce,
    /// [`bvh::Bvh`] with the median split.
    BvhMedian,
    /// [`bvh::Bvh`] with the surface area heuristic.
    #[default]
    BvhSah,
    /// [`kdop::KDopBvh`] with 3 slab directions (boxes).
    Kdop3,
    /// [`kdop::KDopBvh`] with 7 slab directions (14-DOPs).
    Kdop7,
    /// [`kdop::KDopBvh`] with 13 slab directions (26-DOPs).
    Kdop13,
    /// [`grid::UniformGrid`].
    Grid,
    /// [`kdtree::KdTree`].
    #[serde(rename = "kdtree")]
    KdTree,
    /// [`bsp::BspTree`]: the auto-partition.
    Bsp,
    /// [`octree::Octree`].
    Octree,
}

impl AcceleratorKind {
    /// Every structure, brute force first.
    pub const ALL: [AcceleratorKind; 10] = [
        AcceleratorKind::BruteForce,
        AcceleratorKind::BvhMedian,
        AcceleratorKind::BvhSah,
        AcceleratorKind::Kdop3,
        AcceleratorKind::Kdop7,
        AcceleratorKind::Kdop13,
        AcceleratorKind::Grid,
        AcceleratorKind::KdTree,
        AcceleratorKind::Bsp,
        AcceleratorKind::Octree,
    ];

    /// The structure's name, as in scene files and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            AcceleratorKind::BruteForce => "brute_force",
            AcceleratorKind::BvhMedian => "bvh_median",
            AcceleratorKind::BvhSah => "bvh_sah",
            AcceleratorKind::Kdop3 => "kdop3",
            AcceleratorKind::Kdop7 => "kdop7",
            AcceleratorKind::Kdop13 => "kdop13",
            AcceleratorKind::Grid => "grid",
            AcceleratorKind::KdTree => "kdtree",
            AcceleratorKind::Bsp => "bsp",
            AcceleratorKind::Octree => "octree",
        }
    }

    /// Builds this structure over `primitives`.
    ///
    /// ```
    /// use raytrace::accel::{AcceleratorKind, Stats};
    /// use raytrace::{triangle::Triangle, Ray};
    /// use glam::Vec3;
    /// let tris = [Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y)];
    /// let ray = Ray::new(Vec3::new(0.25, 0.25, 1.0), -Vec3::Z);
    /// for kind in AcceleratorKind::ALL {
    ///     let accel = kind.build(&tris);
    ///     assert_eq!(accel.name(), kind.name());
    ///     assert_eq!(accel.closest_hit(&ray, 0.0, 9.0, &mut Stats::default()).unwrap().t, 1.0);
    /// }
    /// ```
    pub fn build<P: Primitive + 'static>(self, primitives: &[P]) -> Box<dyn Accelerator<P>> {
        match self {
            AcceleratorKind::BruteForce => Box::new(BruteForce::new(primitives)),
            AcceleratorKind::BvhMedian => Box::new(bvh::Bvh::median(primitives)),
            AcceleratorKind::BvhSah => Box::new(bvh::Bvh::sah(primitives)),
            AcceleratorKind::Kdop3 => Box::new(kdop::KDopBvh::<3, P>::new(primitives)),
            AcceleratorKind::Kdop7 => Box::new(kdop::KDopBvh::<7, P>::new(primitives)),
            AcceleratorKind::Kdop13 => Box::new(kdop::KDopBvh::<13, P>::new(primitives)),
            AcceleratorKind::Grid => Box::new(grid::UniformGrid::new(primitives)),
            AcceleratorKind::KdTree => Box::new(kdtree::KdTree::new(primitives)),
            AcceleratorKind::Bsp => Box::new(bsp::BspTree::new(primitives)),
            AcceleratorKind::Octree => Box::new(octree::Octree::new(primitives)),
        }
    }
}

impl std::fmt::Display for AcceleratorKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for AcceleratorKind {
    type Err = String;

    /// A structure by its name; the error lists the names.
    fn from_str(name: &str) -> Result<AcceleratorKind, String> {
        AcceleratorKind::ALL
            .into_iter()
            .find(|kind| kind.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = AcceleratorKind::ALL.iter().map(|k| k.name()).collect();
                format!(
                    "unknown accelerator `{name}` (one of: {})",
                    names.join(", ")
                )
            })
    }
}
