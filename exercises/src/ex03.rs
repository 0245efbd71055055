//! # Exercise 3: vertex normals by averaging
//!
//! **The question** (习题 3). Take a sphere made of triangles, give each
//! vertex a normal by the averaging of Fig. 5.13 (the normals of the faces
//! around the vertex, summed), and compare the result with the sphere's
//! exact normals. A mesh read from a file has positions and triangles but no
//! normals, and Gouraud and Phong shading need one at every vertex. How close
//! does the average come to the true normal, does it matter how the faces are
//! weighted (equally, by area, by the angle at the vertex), and how fast does
//! the error fall as the mesh is refined?
//!
//! **Activity.** On a unit sphere the true normal at `p` is `p`, so
//! [`measure`] tessellates it ever finer (two ways: [`Tessellation`]),
//! averages the face normals with each [`NormalWeighting`], and measures the
//! angle between each averaged normal and the exact one; [`convergence_order`]
//! fits `error ∝ h^p` (`h` = the mean edge length) over the three finest
//! levels. The tests below recompute every number in these tables.
//!
//! **The answer.**
// ANSWER: ex03
//! Errors in degrees (max / mean over the vertices):
//!
//! Latitude/longitude sphere, `n` stacks × `2n` slices:
//!
//! | level | n | h | plain max | area max | angle max | plain mean | area mean | angle mean |
//! |---|---|---|---|---|---|---|---|---|
//! | 0 | 4 | 0.768 | 6.17 | 8.70 | 3.47 | 3.80 | 5.35 | 2.14 |
//! | 1 | 8 | 0.383 | 2.59 | 4.13 | 1.27 | 0.954 | 2.06 | 0.771 |
//! | 2 | 16 | 0.190 | 1.17 | 1.93 | 0.344 | 0.244 | 0.664 | 0.212 |
//! | 3 | 32 | 0.0942 | 0.569 | 0.945 | 0.0874 | 0.0624 | 0.203 | 0.0547 |
//! | 4 | 64 | 0.0469 | 0.282 | 0.470 | 0.0220 | 0.0158 | 0.0604 | 0.0139 |
//! | 5 | 128 | 0.0234 | 0.141 | 0.235 | 0.00553 | 0.00400 | 0.0175 | 0.00348 |
//! | order p | | | 1.00 | 1.00 | 1.98 | 1.97 | 1.76 | 1.98 |
//!
//! Icosphere, the icosahedron subdivided `s` times (`20·4^s` triangles):
//!
//! | level | s | h | plain max | area max | angle max | plain mean | area mean | angle mean |
//! |---|---|---|---|---|---|---|---|---|
//! | 0 | 2 | 0.299 | 0.760 | 1.35 | 0.596 | 0.560 | 0.781 | 0.264 |
//! | 1 | 3 | 0.151 | 0.474 | 0.677 | 0.299 | 0.248 | 0.358 | 0.127 |
//! | 2 | 4 | 0.0755 | 0.249 | 0.338 | 0.149 | 0.0803 | 0.118 | 0.0428 |
//! | 3 | 5 | 0.0378 | 0.126 | 0.169 | 0.0747 | 0.0230 | 0.0340 | 0.0125 |
//! | 4 | 6 | 0.0189 | 0.0633 | 0.0848 | 0.0375 | 0.00619 | 0.00919 | 0.00344 |
//! | 5 | 7 | 0.00944 | 0.0320 | 0.0423 | 0.0189 | 0.00170 | 0.00248 | 0.00100 |
//! | order p | | | 0.99 | 1.00 | 0.99 | 1.88 | 1.89 | 1.82 |
//!
//! What the numbers say:
//!
//! - **Angle weighting is the most accurate, area weighting the least**, at
//!   every level of both spheres, in the maximum and in the mean
//!   (angle < plain < area). Area weighting suffers most, presumably
//!   because the triangles around a vertex of these meshes differ in size
//!   systematically (shrinking towards the poles; stretched unevenly across
//!   each face of the icosahedron when it is projected onto the sphere).
//! - **The error falls as h¹ or h².** Averaging cancels the first-order
//!   error wherever the ring of faces around a vertex is symmetric, leaving
//!   O(h²); where it is not, the error is O(h). On the icosphere the
//!   projection onto the sphere leaves some rings of faces lopsided at every
//!   level, so the
//!   *maximum* error is first order (p ≈ 1) for every weighting, while the
//!   *mean* is close to second order (p ≈ 1.8-1.9, rising with the level:
//!   the first-order vertices are a vanishing fraction).
//! - **On the latitude/longitude sphere the worst vertex is on the first
//!   ring around a pole.** Each quad is cut along one diagonal, so a vertex
//!   gets both triangles of the quads whose diagonal it is on and one of the
//!   others; on the first ring, with the pole's fan of thin triangles above
//!   and quads below, that imbalance is not cancelled by the opposite side.
//!   Plain and area weighting see it: their maximum error is first order
//!   (p ≈ 1.0). Angle weighting does not (the two halves of a cut quad have the same angles
//!   at the vertex as the uncut quad), and its maximum is second order
//!   (p ≈ 2.0): at 128 × 256 it is 25 times smaller than plain averaging's.
//!   At the equator the neighbourhood is symmetric and all three are exact to
//!   `f32` rounding (below 10⁻⁴ degrees).
//! - Symmetry can make averaging exact: on the octahedron (2 × 4 lat-long)
//!   and on the icosahedron and its first subdivision every weighting gives
//!   the exact normal (hence the icosphere table starts at `s = 2`).
//!
//! So for a smooth surface, averaging is accurate to a fraction of a degree
//! once the edges are about a tenth of the radius, and angle weighting is
//! the one to use: it does not care how a polygon was cut into triangles.
// ANSWER_END: ex03
//!
//! See also: [`shading::vertex_normals`] (the averaging, Fig. 5.13a),
//! [`shading::sphere`] (the meshes and their exact normals).

use glam::DVec3;
use shading::mesh::Mesh;
use shading::sphere::{icosphere, lat_long_sphere};
use shading::vertex_normals::{NormalWeighting, vertex_normals};

/// The two tessellations of the unit sphere the exercise compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tessellation {
    /// [`lat_long_sphere`] with `n = 4·2^level` stacks and `2n` slices.
    LatLong,
    /// [`icosphere`] subdivided `level + 2` times (the icosahedron and its first
    /// subdivision are so symmetric that averaging is exact on them).
    Icosphere,
}

impl Tessellation {
    /// Both tessellations.
    pub const ALL: [Tessellation; 2] = [Tessellation::LatLong, Tessellation::Icosphere];

    /// The sphere at refinement `level` (0 the coarsest); each level halves the edges.
    ///
    /// ```
    /// use exercises::ex03::Tessellation;
    /// assert_eq!(Tessellation::LatLong.sphere(0).triangle_count(), 2 * 8 * 3);
    /// assert_eq!(Tessellation::Icosphere.sphere(0).triangle_count(), 320);
    /// ```
    pub fn sphere(self, level: u32) -> Mesh {
        match self {
            Tessellation::LatLong => {
                let stacks = 4 << level;
                lat_long_sphere(stacks, 2 * stacks)
            }
            Tessellation::Icosphere => icosphere(level + 2),
        }
    }

    /// The tessellation's name (`lat-long`, `icosphere`), for tables.
    pub fn name(self) -> &'static str {
        match self {
            Tessellation::LatLong => "lat-long",
            Tessellation::Icosphere => "icosphere",
        }
    }
}

/// The angle between two directions in degrees, `atan2(|a × b|, a·b)`, in double precision.
///
/// ```
/// use glam::DVec3;
/// let e = exercises::ex03::angle_degrees(DVec3::X, DVec3::new(1.0, 1.0, 0.0));
/// assert!((e - 45.0).abs() < 1e-12);
/// ```
pub fn angle_degrees(a: DVec3, b: DVec3) -> f64 {
    // ANSWER: ex03
    a.cross(b).length().atan2(a.dot(b)).to_degrees()
    // ANSWER_END: ex03
}

/// The maximum and mean angular error of one set of normals, in degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AngularError {
    /// The largest angle between a computed and the exact normal.
    pub max_degrees: f64,
    /// The mean over all vertices.
    pub mean_degrees: f64,
}

/// The error of the averaged normals of `sphere` (a unit sphere whose [`Mesh::normals`] are exact).
///
/// ```
/// use exercises::ex03::angular_error;
/// use shading::vertex_normals::NormalWeighting;
/// let e = angular_error(&shading::sphere::icosphere(2), NormalWeighting::Angle);
/// assert!(e.mean_degrees < e.max_degrees && e.max_degrees < 1.0);
/// ```
pub fn angular_error(sphere: &Mesh, weighting: NormalWeighting) -> AngularError {
    // ANSWER: ex03
    let exact = sphere
        .normals
        .as_ref()
        .expect("the sphere carries its exact normals");
    let averaged = vertex_normals(sphere, weighting);
    let errors: Vec<f64> = averaged
        .iter()
        .zip(exact)
        .map(|(a, e)| angle_degrees(a.as_dvec3(), e.as_dvec3()))
        .collect();
    AngularError {
        max_degrees: errors.iter().copied().fold(0.0, f64::max),
        mean_degrees: errors.iter().sum::<f64>() / errors.len() as f64,
    }
    // ANSWER_END: ex03
}

/// The mean edge length `h` of a mesh: the tessellation's spacing.
pub fn mean_edge_length(mesh: &Mesh) -> f64 {
    let total: f64 = (0..mesh.triangle_count())
        .map(|t| {
            let [a, b, c] = mesh.triangle_positions(t).map(|p| p.as_dvec3());
            (b - a).length() + (c - b).length() + (a - c).length()
        })
        .sum();
    total / (3 * mesh.triangle_count()) as f64
}

/// One row of the exercise's table: a tessellation, a level, a weighting, and the errors.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement {
    /// Which sphere.
    pub tessellation: Tessellation,
    /// Its refinement level.
    pub level: u32,
    /// Its mean edge length.
    pub h: f64,
    /// How the face normals were averaged.
    pub weighting: NormalWeighting,
    /// The errors against the exact normals.
    pub error: AngularError,
}

/// The number of refinement levels the tables above measure.
pub const LEVELS: u32 = 6;

/// How many of the finest levels [`convergence_order`] fits `p` over.
pub const FIT_LEVELS: usize = 3;

/// Measures every weighting on `tessellation` at levels `0..levels`.
pub fn measure(tessellation: Tessellation, levels: u32) -> Vec<Measurement> {
    // ANSWER: ex03
    let mut rows = vec![];
    for level in 0..levels {
        let sphere = tessellation.sphere(level);
        let h = mean_edge_length(&sphere);
        for weighting in NormalWeighting::ALL {
            rows.push(Measurement {
                tessellation,
                level,
                h,
                weighting,
                error: angular_error(&sphere, weighting),
            });
        }
    }
    rows
    // ANSWER_END: ex03
}

/// The order `p` of `error ∝ h^p`: the least-squares slope of `log error` against `log h`.
///
/// ```
/// let p = exercises::ex03::convergence_order(&[(0.1, 0.02), (0.05, 0.005), (0.025, 0.00125)]);
/// assert!((p - 2.0).abs() < 1e-9);
/// ```
pub fn convergence_order(points: &[(f64, f64)]) -> f64 {
    // ANSWER: ex03
    let n = points.len() as f64;
    let (xs, ys): (Vec<f64>, Vec<f64>) = points.iter().map(|(h, e)| (h.ln(), e.ln())).unzip();
    let mx = xs.iter().sum::<f64>() / n;
    let my = ys.iter().sum::<f64>() / n;
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
    // ANSWER_END: ex03
}

/// The convergence orders `p` of the maximum and mean errors of one weighting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConvergenceOrder {
    /// `p` for the maximum error.
    pub max: f64,
    /// `p` for the mean error.
    pub mean: f64,
}

/// Fits `error ∝ h^p` to the [`FIT_LEVELS`] finest rows of `rows` with `weighting`.
pub fn orders(rows: &[Measurement], weighting: NormalWeighting) -> ConvergenceOrder {
    // ANSWER: ex03
    let mine: Vec<&Measurement> = rows.iter().filter(|r| r.weighting == weighting).collect();
    let finest = &mine[mine.len().saturating_sub(FIT_LEVELS)..];
    let fit = |error: fn(&AngularError) -> f64| {
        convergence_order(
            &finest
                .iter()
                .map(|r| (r.h, error(&r.error)))
                .collect::<Vec<_>>(),
        )
    };
    ConvergenceOrder {
        max: fit(|e| e.max_degrees),
        mean: fit(|e| e.mean_degrees),
    }
    // ANSWER_END: ex03
}

#[cfg(test)]
mod tests {
    use super::*;
    use NormalWeighting::{Angle, Area, Plain};

    /// The tables of the module doc: per level `h`, then the max errors
    /// (plain, area, angle) and the mean errors (plain, area, angle), degrees.
    const LAT_LONG: [[f64; 7]; 6] = [
        [0.768, 6.17, 8.70, 3.47, 3.80, 5.35, 2.14],
        [0.383, 2.59, 4.13, 1.27, 0.954, 2.06, 0.771],
        [0.190, 1.17, 1.93, 0.344, 0.244, 0.664, 0.212],
        [0.0942, 0.569, 0.945, 0.0874, 0.0624, 0.203, 0.0547],
        [0.0469, 0.282, 0.470, 0.0220, 0.0158, 0.0604, 0.0139],
        [0.0234, 0.141, 0.235, 0.00553, 0.00400, 0.0175, 0.00348],
    ];
    const ICOSPHERE: [[f64; 7]; 6] = [
        [0.299, 0.760, 1.35, 0.596, 0.560, 0.781, 0.264],
        [0.151, 0.474, 0.677, 0.299, 0.248, 0.358, 0.127],
        [0.0755, 0.249, 0.338, 0.149, 0.0803, 0.118, 0.0428],
        [0.0378, 0.126, 0.169, 0.0747, 0.0230, 0.0340, 0.0125],
        [0.0189, 0.0633, 0.0848, 0.0375, 0.00619, 0.00919, 0.00344],
        [0.00944, 0.0320, 0.0423, 0.0189, 0.00170, 0.00248, 0.00100],
    ];
    /// The order rows: p of the max (plain, area, angle), then of the mean.
    const LAT_LONG_ORDERS: [f64; 6] = [1.00, 1.00, 1.98, 1.97, 1.76, 1.98];
    const ICOSPHERE_ORDERS: [f64; 6] = [0.99, 1.00, 0.99, 1.88, 1.89, 1.82];

    fn assert_close(what: &str, measured: f64, documented: f64) {
        // The doc rounds to three digits: 1 % is the rounding and nothing more.
        assert!(
            (measured - documented).abs() <= 0.01 * documented.abs(),
            "{what}: measured {measured:.5}, the doc says {documented}"
        );
    }

    fn check_table(tessellation: Tessellation, table: &[[f64; 7]; 6], documented_orders: [f64; 6]) {
        let rows = measure(tessellation, LEVELS);
        for (level, expected) in table.iter().enumerate() {
            let at = |w| {
                rows.iter()
                    .find(|r| r.level == level as u32 && r.weighting == w)
                    .unwrap()
            };
            let name = format!("{} level {level}", tessellation.name());
            assert_close(&format!("{name} h"), at(Plain).h, expected[0]);
            for (k, w) in [Plain, Area, Angle].into_iter().enumerate() {
                assert_close(
                    &format!("{name} {} max", w.name()),
                    at(w).error.max_degrees,
                    expected[1 + k],
                );
                assert_close(
                    &format!("{name} {} mean", w.name()),
                    at(w).error.mean_degrees,
                    expected[4 + k],
                );
            }
        }
        for (k, w) in [Plain, Area, Angle].into_iter().enumerate() {
            let p = orders(&rows, w);
            let name = format!("{} {} order", tessellation.name(), w.name());
            assert!(
                (p.max - documented_orders[k]).abs() < 0.01,
                "{name} (max): {:.3}",
                p.max
            );
            assert!(
                (p.mean - documented_orders[3 + k]).abs() < 0.01,
                "{name} (mean): {:.3}",
                p.mean
            );
        }
    }

    #[test]
    fn the_lat_long_table_in_the_doc_is_what_the_code_measures() {
        check_table(Tessellation::LatLong, &LAT_LONG, LAT_LONG_ORDERS);
    }

    #[test]
    fn the_icosphere_table_in_the_doc_is_what_the_code_measures() {
        check_table(Tessellation::Icosphere, &ICOSPHERE, ICOSPHERE_ORDERS);
    }

    #[test]
    fn angle_weighting_beats_plain_which_beats_area_at_every_level() {
        for tessellation in Tessellation::ALL {
            let rows = measure(tessellation, LEVELS);
            for level in 0..LEVELS {
                let e = |w| {
                    rows.iter()
                        .find(|r| r.level == level && r.weighting == w)
                        .unwrap()
                        .error
                };
                let (plain, area, angle) = (e(Plain), e(Area), e(Angle));
                let name = format!("{} level {level}", tessellation.name());
                assert!(
                    angle.max_degrees < plain.max_degrees && plain.max_degrees < area.max_degrees,
                    "{name}"
                );
                assert!(
                    angle.mean_degrees < plain.mean_degrees
                        && plain.mean_degrees < area.mean_degrees,
                    "{name}"
                );
            }
        }
    }

    #[test]
    fn the_error_falls_as_h_or_h_squared_and_angle_weighting_is_second_order_on_the_lat_long_sphere()
     {
        let lat_long = measure(Tessellation::LatLong, LEVELS);
        assert!((orders(&lat_long, Angle).max - 2.0).abs() < 0.1);
        assert!((orders(&lat_long, Plain).max - 1.0).abs() < 0.1);
        assert!((orders(&lat_long, Area).max - 1.0).abs() < 0.1);
        assert!((orders(&lat_long, Plain).mean - 2.0).abs() < 0.1);
        let icosphere = measure(Tessellation::Icosphere, LEVELS);
        for w in NormalWeighting::ALL {
            let p = orders(&icosphere, w);
            assert!((p.max - 1.0).abs() < 0.1, "{w:?} {p:?}");
            assert!(p.mean > 1.7 && p.mean < 2.1, "{w:?} {p:?}");
        }
    }

    #[test]
    fn the_worst_lat_long_vertex_is_on_the_first_ring_around_a_pole_and_the_equator_is_exact() {
        let stacks = 32;
        let sphere = Tessellation::LatLong.sphere(3);
        for w in [Plain, Area] {
            let averaged = vertex_normals(&sphere, w);
            let errors: Vec<f64> = averaged
                .iter()
                .zip(&sphere.positions)
                .map(|(n, p)| angle_degrees(n.as_dvec3(), p.as_dvec3()))
                .collect();
            let worst = (0..errors.len())
                .max_by(|&a, &b| errors[a].total_cmp(&errors[b]))
                .unwrap();
            let polar = f64::from(sphere.positions[worst].y).acos().to_degrees();
            let first_ring = 180.0 / f64::from(stacks);
            assert!(
                (polar - first_ring).abs() < 1e-3 || (polar - (180.0 - first_ring)).abs() < 1e-3,
                "{polar}"
            );
            for (p, e) in sphere.positions.iter().zip(&errors) {
                if p.y.abs() < 1e-6 {
                    assert!(*e < 1e-4, "equator error {e}");
                }
            }
        }
    }

    #[test]
    fn on_the_most_symmetric_meshes_every_weighting_is_exact() {
        for mesh in [lat_long_sphere(2, 4), icosphere(0), icosphere(1)] {
            for w in NormalWeighting::ALL {
                assert!(angular_error(&mesh, w).max_degrees < 1e-3, "{w:?}");
            }
        }
    }
}
