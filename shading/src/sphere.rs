//! Tessellated unit spheres, whose exact normals are known: the test meshes of exercises 3 and 5.
//!
//! On the unit sphere centred at the origin the outward normal at a point
//! `p` is `p` itself, so each mesh here carries the *exact* normals in
//! [`Mesh::normals`], and any normal computed from the triangles alone
//! (vertex averaging, [`crate::vertex_normals`]) can be measured against
//! them.
//!
//! - [`lat_long_sphere`]: rings of latitude and meridians of longitude, the
//!   "UV sphere". Its triangles crowd together and thin out near the poles.
//! - [`icosphere`]: an icosahedron whose triangles are split in four `level`
//!   times, the new vertices pushed out onto the sphere. Its triangles are
//!   all nearly the same size.
//!
//! Both are closed, share every vertex between the triangles that meet
//! there (no seam is cut, so they carry no `(u, v)`), and are wound
//! counter-clockwise seen from outside. Scale or move them with
//! [`Mesh::transform`].

use crate::mesh::Mesh;
use glam::Vec3;
use std::collections::HashMap;
use std::f32::consts::{PI, TAU};

/// The latitude/longitude ("UV") unit sphere with `stacks` bands of latitude and `slices` of longitude.
///
/// Vertices: a north pole `+y`, `stacks − 1` rings at polar angles
/// `θ_k = kπ/stacks` from +y, each of `slices` vertices at longitudes
/// `φ_s = 2πs/slices`, `p = (sin θ cos φ, cos θ, −sin θ sin φ)`, and a south
/// pole `−y`. Triangles: a fan around each pole and two per quad between
/// neighbouring rings, `2·slices·(stacks − 1)` in all. The normals are the
/// exact ones, `N = p`.
///
/// `stacks` is raised to at least 2 and `slices` to at least 3 (the fewest
/// that close the surface).
///
/// ```
/// use shading::sphere::lat_long_sphere;
/// let s = lat_long_sphere(4, 8);
/// assert_eq!(s.vertex_count(), 2 + 3 * 8);
/// assert_eq!(s.triangle_count(), 2 * 8 * 3);
/// assert_eq!(s.normals.as_ref().unwrap()[0], glam::Vec3::Y); // the north pole
/// ```
#[doc(alias = "UV sphere")]
#[doc(alias = "latitude-longitude sphere")]
pub fn lat_long_sphere(stacks: u32, slices: u32) -> Mesh {
    let stacks = stacks.max(2);
    let slices = slices.max(3);
    let mut positions = vec![Vec3::Y];
    for k in 1..stacks {
        let theta = PI * k as f32 / stacks as f32;
        for s in 0..slices {
            let phi = TAU * s as f32 / slices as f32;
            positions.push(Vec3::new(
                theta.sin() * phi.cos(),
                theta.cos(),
                -theta.sin() * phi.sin(),
            ));
        }
    }
    positions.push(-Vec3::Y);
    let south = positions.len() as u32 - 1;
    // Vertex s of ring k (k = 1 .. stacks-1), longitude wrapping around.
    let ring = |k: u32, s: u32| 1 + (k - 1) * slices + s % slices;
    let mut triangles = Vec::with_capacity((2 * slices * (stacks - 1)) as usize);
    for s in 0..slices {
        triangles.push([0, ring(1, s), ring(1, s + 1)]);
    }
    for k in 1..stacks - 1 {
        for s in 0..slices {
            let (a, b, c, d) = (
                ring(k, s),
                ring(k + 1, s),
                ring(k + 1, s + 1),
                ring(k, s + 1),
            );
            triangles.push([a, b, c]);
            triangles.push([a, c, d]);
        }
    }
    for s in 0..slices {
        triangles.push([south, ring(stacks - 1, s + 1), ring(stacks - 1, s)]);
    }
    with_exact_normals(positions, triangles)
}

/// The icosphere: the unit icosahedron with each triangle split in four `level` times, projected onto the sphere.
///
/// `20·4^level` triangles and `10·4^level + 2` vertices; the normals are
/// the exact ones, `N = p`. Each split puts a vertex at the middle of every
/// edge (shared by the edge's two triangles) and pushes it out to radius 1.
///
/// ```
/// use shading::sphere::icosphere;
/// let s = icosphere(2);
/// assert_eq!(s.triangle_count(), 20 * 16);
/// assert_eq!(s.vertex_count(), 10 * 16 + 2);
/// ```
#[doc(alias = "geodesic sphere")]
pub fn icosphere(level: u32) -> Mesh {
    // The 12 vertices (0, ±1, ±t), (±1, ±t, 0), (±t, 0, ±1), t the golden ratio.
    let t = (1.0 + 5f32.sqrt()) / 2.0;
    let mut positions: Vec<Vec3> = [
        (-1.0, t, 0.0),
        (1.0, t, 0.0),
        (-1.0, -t, 0.0),
        (1.0, -t, 0.0),
        (0.0, -1.0, t),
        (0.0, 1.0, t),
        (0.0, -1.0, -t),
        (0.0, 1.0, -t),
        (t, 0.0, -1.0),
        (t, 0.0, 1.0),
        (-t, 0.0, -1.0),
        (-t, 0.0, 1.0),
    ]
    .map(|(x, y, z)| Vec3::new(x, y, z).normalize())
    .to_vec();
    let mut triangles: Vec<[u32; 3]> = vec![
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    for _ in 0..level {
        let mut midpoints: HashMap<(u32, u32), u32> = HashMap::new();
        let mut midpoint = |a: u32, b: u32, positions: &mut Vec<Vec3>| {
            *midpoints.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let m = (positions[a as usize] + positions[b as usize]).normalize();
                positions.push(m);
                positions.len() as u32 - 1
            })
        };
        let mut finer = Vec::with_capacity(4 * triangles.len());
        for &[a, b, c] in &triangles {
            let ab = midpoint(a, b, &mut positions);
            let bc = midpoint(b, c, &mut positions);
            let ca = midpoint(c, a, &mut positions);
            finer.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        triangles = finer;
    }
    with_exact_normals(positions, triangles)
}

/// A unit-sphere mesh with its exact normals `N = p`.
fn with_exact_normals(positions: Vec<Vec3>, triangles: Vec<[u32; 3]>) -> Mesh {
    Mesh {
        normals: Some(positions.clone()),
        positions,
        uvs: None,
        triangles,
    }
}
