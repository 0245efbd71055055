//! Rays aimed exactly at the shared edges and vertices of a closed mesh: which triangle tests let them through.
//!
//! A closed mesh has no holes, so every ray from inside it, and every ray
//! from outside aimed at a point of its surface, must hit at least one
//! triangle. A ray aimed at a point of a shared edge is the hard case: in
//! exact arithmetic it hits both triangles on their common boundary; in
//! `f32` each triangle decides "inside" from its own rounded numbers, and
//! a test that can let both say "outside" leaks. These tests count the
//! leaks of the chapter's two steps, Möller-Trumbore and the watertight test
//! on the same rays.

use glam::Vec3;
use raytrace::Ray;
use raytrace::triangle::{Triangle, TriangleHit};
use shading::mesh::Mesh;

/// SplitMix64: the test's seeded random numbers.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn next_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32
    }
    /// A uniformly distributed unit vector.
    fn unit_vector(&mut self) -> Vec3 {
        let z = 2.0 * self.next_f32() - 1.0;
        let phi = std::f32::consts::TAU * self.next_f32();
        let s = (1.0 - z * z).max(0.0).sqrt();
        Vec3::new(s * phi.cos(), s * phi.sin(), z)
    }
}

type Method = fn(&Triangle, &Ray, f32, f32) -> Option<TriangleHit>;

const METHODS: [(&str, Method); 3] = [
    ("two steps", Triangle::intersect_two_step),
    ("Moller-Trumbore", Triangle::intersect_moller_trumbore),
    ("watertight", Triangle::intersect_watertight),
];

/// The mesh's unique edges, each as its two vertex indices.
fn edges(mesh: &Mesh) -> Vec<[u32; 2]> {
    let mut edges: Vec<[u32; 2]> = mesh
        .triangles
        .iter()
        .flat_map(|&[a, b, c]| [[a, b], [b, c], [c, a]])
        .map(|[a, b]| [a.min(b), a.max(b)])
        .collect();
    edges.sort_unstable();
    edges.dedup();
    edges
}

/// Does the ray hit any triangle of the mesh (brute force)?
fn hits_any(triangles: &[Triangle], method: Method, ray: &Ray) -> bool {
    triangles
        .iter()
        .any(|tri| method(tri, ray, 0.0, f32::INFINITY).is_some())
}

fn leaks(triangles: &[Triangle], method: Method, rays: &[Ray]) -> usize {
    rays.iter()
        .filter(|r| !hits_any(triangles, method, r))
        .count()
}

fn triangles_of(mesh: &Mesh) -> Vec<Triangle> {
    (0..mesh.triangle_count())
        .map(|t| {
            let [a, b, c] = mesh.triangle_positions(t);
            Triangle::new(a, b, c)
        })
        .collect()
}

/// Points on every edge, `lerp(a, b, s)` in f32 for `per_edge` random s, plus every vertex.
fn edge_points(mesh: &Mesh, per_edge: usize, rng: &mut SplitMix64) -> Vec<Vec3> {
    let mut points = mesh.positions.clone();
    for [a, b] in edges(mesh) {
        let (a, b) = (mesh.positions[a as usize], mesh.positions[b as usize]);
        points.push(a.lerp(b, 0.5));
        for _ in 0..per_edge {
            points.push(a.lerp(b, rng.next_f32()));
        }
    }
    points
}

/// The rays of one experiment: from the centre of an icosphere through every
/// vertex, every edge midpoint and `per_edge` random points per edge.
fn rays_from_the_centre(mesh: &Mesh, per_edge: usize, seed: u64) -> Vec<Ray> {
    let mut rng = SplitMix64(seed);
    edge_points(mesh, per_edge, &mut rng)
        .into_iter()
        .map(|p| Ray::new(Vec3::ZERO, p.normalize()))
        .collect()
}

/// Rays from far outside (3 to 50 radii away) towards the same kind of edge points,
/// kept only where the ray goes on into the (convex) mesh's interior, so it must hit.
fn rays_from_outside(mesh: &Mesh, per_edge: usize, seed: u64) -> Vec<Ray> {
    let mut rng = SplitMix64(seed);
    let triangles = triangles_of(mesh);
    let enters = |p: Vec3, d: Vec3| {
        let q = p + 1e-3 * d;
        triangles
            .iter()
            .all(|t| (q - t.vertices[0]).dot(t.normal().unwrap()) < 0.0)
    };
    edge_points(mesh, per_edge, &mut rng)
        .into_iter()
        .filter_map(|p| {
            let origin = p + (3.0 + 47.0 * rng.next_f32()) * rng.unit_vector();
            let d = (p - origin).normalize();
            enters(p, d).then(|| Ray::new(origin, d))
        })
        .collect()
}

/// The leak counts of the three methods on `rays`, printed and returned in METHODS order.
fn count_leaks(what: &str, mesh: &Mesh, rays: &[Ray]) -> [usize; 3] {
    let triangles = triangles_of(mesh);
    let counts = METHODS.map(|(_, method)| leaks(&triangles, method, rays));
    for ((name, _), n) in METHODS.iter().zip(counts) {
        println!("{what}: {name} lets {n} of {} rays through", rays.len());
    }
    counts
}

#[test]
fn rays_from_the_centre_through_shared_edges_leak_through_two_steps_and_moller_trumbore_but_not_watertight()
 {
    // Icosphere level 2: 320 triangles, 162 vertices, 480 edges;
    // 162 + 480·(1 + 4) = 2562 rays.
    let mesh = shading::sphere::icosphere(2);
    let rays = rays_from_the_centre(&mesh, 4, 1);
    assert_eq!(rays.len(), 2562);
    let [two_steps, moller_trumbore, watertight] =
        count_leaks("from the centre, level 2", &mesh, &rays);
    // Measured: 292 (11.4%) and 119 (4.6%) leaks, and none.
    assert!(two_steps > rays.len() / 20, "two steps: {two_steps}");
    assert!(
        moller_trumbore > rays.len() / 50,
        "Moller-Trumbore: {moller_trumbore}"
    );
    assert_eq!(watertight, 0);
}

#[test]
fn rays_from_the_centre_through_the_vertices_of_a_finer_sphere_leak_too() {
    // Icosphere level 3: 1280 triangles, 642 vertices; only the vertices,
    // where five or six triangles meet.
    let mesh = shading::sphere::icosphere(3);
    let rays: Vec<Ray> = mesh
        .positions
        .iter()
        .map(|p| Ray::new(Vec3::ZERO, p.normalize()))
        .collect();
    let [two_steps, moller_trumbore, watertight] = count_leaks(
        "from the centre through the vertices, level 3",
        &mesh,
        &rays,
    );
    // Measured: 24 and 64 of 642 vertices let the ray through, and none.
    assert!(
        two_steps >= 1 && moller_trumbore >= 1,
        "{two_steps}, {moller_trumbore}"
    );
    assert_eq!(watertight, 0);
}

#[test]
fn rays_from_outside_aimed_at_shared_edges_never_leak_through_the_watertight_test() {
    let mesh = shading::sphere::icosphere(2);
    let rays = rays_from_outside(&mesh, 4, 2);
    assert!(rays.len() > 1000, "only {} rays enter the mesh", rays.len());
    let [_, _, watertight] = count_leaks("from outside, level 2", &mesh, &rays);
    assert_eq!(watertight, 0);
}

#[test]
fn every_hit_of_the_watertight_test_lies_on_the_sphere_it_approximates() {
    let mesh = shading::sphere::icosphere(2);
    let triangles = triangles_of(&mesh);
    for ray in rays_from_the_centre(&mesh, 1, 3) {
        let t = triangles
            .iter()
            .filter_map(|tri| tri.intersect_watertight(&ray, 0.0, f32::INFINITY))
            .map(|h| h.t)
            .fold(f32::INFINITY, f32::min);
        // The level-2 polyhedron lies between radius 0.98 and 1.
        assert!((0.97..=1.0 + 1e-6).contains(&t), "t = {t}");
    }
}
