//! Error quadrics (Garland and Heckbert 1997): the squared distance to a set of planes as one 4×4 matrix.
//!
//! A plane `n·p + d = 0` with unit normal `n` has squared distance
//! `(n·p + d)²` from a point `p`. Written with `p̄ = (p, 1)`, that is
//! `p̄ᵀ K p̄` with the *fundamental quadric* `K = (n, d)(n, d)ᵀ`. Sums of
//! quadrics are quadrics, so a vertex that stands for many original
//! triangles carries the sum `Q` of their planes' quadrics (each weighted by
//! its triangle's area), and `Q(p) = p̄ᵀ Q p̄` is the sum of the squared
//! distances from `p` to all of those planes. This is the error that level
//! of detail (5.6.2, Figs. 5.40 and 5.41) trades against triangles.
//!
//! `Q` is symmetric, so it is stored as its 10 distinct entries, in `f64`:
//! the entries are sums of many products and cancel when `Q(p)` is small.
//! Write `Q = [A b; bᵀ c]` with the 3×3 block `A`; `Q(p) = pᵀAp + 2bᵀp + c`
//! is smallest where its gradient vanishes, `A p = −b`
//! ([`Quadric::minimiser`]), when `A` is invertible (the planes are not all
//! parallel to one line).

use glam::{DMat3, DVec3};

/// A symmetric 4×4 error quadric `Q = [A b; bᵀ c]`: `Q(p) = pᵀAp + 2bᵀp + c`.
///
/// ```
/// use realtime::quadric::Quadric;
/// use glam::DVec3;
/// // The plane z = 1 (n = +z, d = −1), weight 1.
/// let q = Quadric::from_plane(DVec3::Z, -1.0, 1.0);
/// assert_eq!(q.error(DVec3::new(5.0, 7.0, 3.0)), 4.0); // distance 2, squared
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Quadric {
    /// `A`: xx, xy, xz, yy, yz, zz.
    a: [f64; 6],
    /// `b`.
    b: DVec3,
    /// `c`.
    c: f64,
}

impl Quadric {
    /// `weight · K` for the plane `n·p + d = 0` (`n` unit length): `weight × (n·p + d)²`.
    pub fn from_plane(n: DVec3, d: f64, weight: f64) -> Quadric {
        Quadric {
            a: [
                n.x * n.x * weight,
                n.x * n.y * weight,
                n.x * n.z * weight,
                n.y * n.y * weight,
                n.y * n.z * weight,
                n.z * n.z * weight,
            ],
            b: n * (d * weight),
            c: d * d * weight,
        }
    }

    /// The quadric of triangle `(p0, p1, p2)`'s plane, weighted by its area; zero for a degenerate triangle.
    pub fn from_triangle(p0: DVec3, p1: DVec3, p2: DVec3) -> Quadric {
        let cross = (p1 - p0).cross(p2 - p0);
        let twice_area = cross.length();
        if twice_area == 0.0 {
            return Quadric::default();
        }
        let n = cross / twice_area;
        Quadric::from_plane(n, -n.dot(p0), 0.5 * twice_area)
    }

    /// `Q(p) = pᵀAp + 2bᵀp + c`, the weighted sum of squared distances; never negative (rounding is clamped).
    pub fn error(&self, p: DVec3) -> f64 {
        let [xx, xy, xz, yy, yz, zz] = self.a;
        let ap = DVec3::new(
            xx * p.x + xy * p.y + xz * p.z,
            xy * p.x + yy * p.y + yz * p.z,
            xz * p.x + yz * p.y + zz * p.z,
        );
        (p.dot(ap) + 2.0 * self.b.dot(p) + self.c).max(0.0)
    }

    /// The block `A` as a matrix.
    pub fn a(&self) -> DMat3 {
        let [xx, xy, xz, yy, yz, zz] = self.a;
        DMat3::from_cols(
            DVec3::new(xx, xy, xz),
            DVec3::new(xy, yy, yz),
            DVec3::new(xz, yz, zz),
        )
    }

    /// The point where `Q` is smallest, solving `A p = −b`, or `None` when `A` is (nearly) singular.
    ///
    /// Singular means the planes leave a line or a plane of equally good
    /// points (a flat region, a straight crease): then any of them is a
    /// minimum and the caller picks one ([`crate::simplify`] tries the edge's
    /// ends and midpoint). "Nearly" is judged scale-free, by
    /// `det A / (trace A / 3)³` against [`MIN_CONDITION`].
    ///
    /// ```
    /// use realtime::quadric::Quadric;
    /// use glam::DVec3;
    /// // Three perpendicular planes x = 1, y = 2, z = 3 meet in one point.
    /// let q = Quadric::from_plane(DVec3::X, -1.0, 1.0)
    ///     + Quadric::from_plane(DVec3::Y, -2.0, 1.0)
    ///     + Quadric::from_plane(DVec3::Z, -3.0, 1.0);
    /// let p = q.minimiser().unwrap();
    /// assert!((p - DVec3::new(1.0, 2.0, 3.0)).length() < 1e-12);
    /// // One plane alone has no single best point.
    /// assert_eq!(Quadric::from_plane(DVec3::Z, 0.0, 1.0).minimiser(), None);
    /// ```
    pub fn minimiser(&self) -> Option<DVec3> {
        let a = self.a();
        let det = a.determinant();
        let scale = (self.a[0] + self.a[3] + self.a[5]) / 3.0;
        if scale.is_nan() || scale <= 0.0 || det / (scale * scale * scale) < MIN_CONDITION {
            return None;
        }
        let p = a.inverse() * -self.b;
        p.is_finite().then_some(p)
    }
}

/// The smallest `det A / (trace A / 3)³` for which [`Quadric::minimiser`] solves `A p = −b`.
///
/// The ratio is 1 for three perpendicular planes of equal weight and 0 for
/// planes through one line. Below 1e-6 the solution moves by more than a
/// thousand times any rounding in `b` and lands far off the surface, so the
/// caller falls back to a point of the edge.
pub const MIN_CONDITION: f64 = 1e-6;

impl std::ops::Add for Quadric {
    type Output = Quadric;
    fn add(self, o: Quadric) -> Quadric {
        let mut a = self.a;
        for (x, y) in a.iter_mut().zip(o.a) {
            *x += y;
        }
        Quadric {
            a,
            b: self.b + o.b,
            c: self.c + o.c,
        }
    }
}

impl std::ops::AddAssign for Quadric {
    fn add_assign(&mut self, o: Quadric) {
        *self = *self + o;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_triangles_quadric_is_its_area_times_the_squared_distance_to_its_plane() {
        let q = Quadric::from_triangle(DVec3::ZERO, DVec3::X * 2.0, DVec3::Y * 2.0);
        // Area 2, the plane z = 0: Q(p) = 2 z².
        assert!((q.error(DVec3::new(0.3, -4.0, 0.5)) - 0.5).abs() < 1e-12);
        assert_eq!(q.error(DVec3::new(7.0, 1.0, 0.0)), 0.0);
    }
}
