//! The checker: the one checkerboard of the workspace.
//!
//! A checkerboard is the parity of the cell a point falls in on the unit
//! grid: `k = ⌊x₀⌋ + ⌊x₁⌋ + …`, one colour where `k` is even and the other
//! where it is odd ([`is_even_cell`]). The scene files' checker ([`Checker`])
//! applies it to world coordinates in 3-D; section 5.4's textures apply it to
//! texture coordinates (s, t) scaled to their number of checks, and the
//! texture-filtering benchmark to (u, v) scaled to its check size.

use crate::hit::Hit;
use crate::tracer::{HitHook, SurfaceAttributes};
use glam::Vec3;
use lighting::Color;

/// Whether the unit-grid cell holding `coords` is even: `⌊x₀⌋ + ⌊x₁⌋ + …` is even.
///
/// Works for negative coordinates too (`⌊−0.5⌋ = −1`, an odd cell).
///
/// ```
/// use raytrace::checker::is_even_cell;
/// assert!(is_even_cell([0.5, 0.5]));
/// assert!(!is_even_cell([1.5, 0.5]));
/// assert!(!is_even_cell([-0.5, 0.5]));
/// assert!(is_even_cell([-0.5, -0.5, 0.2]));
/// ```
pub fn is_even_cell<const N: usize>(coords: [f64; N]) -> bool {
    // Integer floors where they are exact (|x| < 2⁵²): `floor` and `rem_euclid` are
    // calls into libm on x86-64's baseline SSE2, which has no rounding instruction;
    // they were 4 % of rendering spheres.json (callgrind: 40 M of 1,103 M), the
    // integer parity a few instructions. Same cells: a test compares both ways.
    if coords.iter().all(|x| x.abs() < 4.5e15) {
        let floor = |x: f64| {
            let i = x as i64; // truncated towards zero
            if (i as f64) > x { i - 1 } else { i }
        };
        return coords.iter().map(|&x| floor(x)).sum::<i64>() & 1 == 0;
    }
    let k: f64 = coords.iter().map(|x| x.floor()).sum();
    k.rem_euclid(2.0) == 0.0
}

/// The scene files' checker: the unit-cube checker in world coordinates.
///
/// `k = floor(x) + floor(y) + floor(z)`, each coordinate first increased by
/// 10⁻¹⁰ as POV-Ray does (in f64); `color_a` where `k` is even, `color_b`
/// where it is odd. On the plane `y = 0` it is the xz checker, and the cell
/// `[0, 1) × [0, 1)` is `color_a`.
///
/// **Precision.** On an axis-aligned plane the coordinate across the plane
/// is taken from the plane's definition, not from the hit point: the hit
/// point's y on `y = 0`, computed in f32, is only accurate to about 10⁻⁷, so
/// `floor(y)` would flip between 0 and −1 from pixel to pixel (a
/// salt-and-pepper checker). The remaining difference from POV-Ray is at the
/// cells' edges, where the f32 hit point's x or z lands on the other side of
/// an integer than POV-Ray's f64 one (a pixel here and there, most at the
/// horizon where one pixel covers many cells).
///
/// ```
/// use raytrace::checker::Checker;
/// use glam::Vec3;
/// let c = Checker { color_a: Vec3::ONE, color_b: Vec3::ZERO, plane_axis: Some((1, 0.0)) };
/// assert_eq!(c.color_at(Vec3::new(0.5, -1e-7, 0.5)), Vec3::ONE); // the y below 0 does not count
/// assert_eq!(c.color_at(Vec3::new(1.5, 0.0, 0.5)), Vec3::ZERO);
/// assert_eq!(c.color_at(Vec3::new(-0.5, 0.0, -0.5)), Vec3::ONE);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Checker {
    /// The colour of the even cells.
    pub color_a: Color,
    /// The colour of the odd cells.
    pub color_b: Color,
    /// For a plane perpendicular to a world axis: that axis (0, 1, 2) and the
    /// plane's coordinate along it, used in place of the hit point's.
    pub plane_axis: Option<(usize, f32)>,
}

impl Checker {
    /// The axis a plane through `point` with unit `normal` is perpendicular to, if any.
    pub fn plane_axis(point: Vec3, normal: Vec3) -> Option<(usize, f32)> {
        (0..3)
            .find(|&k| normal[k].abs() == 1.0)
            .map(|k| (k, point[k]))
    }

    /// The checker's colour at `point`.
    pub fn color_at(&self, point: Vec3) -> Color {
        let mut p = point.as_dvec3();
        if let Some((axis, value)) = self.plane_axis {
            p[axis] = f64::from(value);
        }
        if is_even_cell([p.x + 1e-10, p.y + 1e-10, p.z + 1e-10]) {
            self.color_a
        } else {
            self.color_b
        }
    }
}

impl HitHook for Checker {
    fn attributes(&self, hit: &Hit, base: SurfaceAttributes) -> SurfaceAttributes {
        SurfaceAttributes {
            color: self.color_at(hit.point),
            ..base
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_integer_parity_finds_the_cells_floor_and_rem_euclid_find() {
        let by_floats = |c: [f64; 3]| {
            let k: f64 = c.iter().map(|x| x.floor()).sum();
            k.rem_euclid(2.0) == 0.0
        };
        let mut rng = lighting::random::SplitMix64::new(3);
        for _ in 0..100_000 {
            let scale = [1.0, 10.0, 1e6, 1e14][rng.below(4) as usize];
            let c = [0; 3].map(|_| (rng.next_f64() - 0.5) * 2.0 * scale);
            assert_eq!(is_even_cell(c), by_floats(c), "{c:?}");
        }
        for c in [
            [-0.0, 0.0, -1.0],
            [-1e-300, 2.0, 3.0],
            [1e300, 0.5, 0.5],
            [f64::NAN, 0.0, 0.0],
        ] {
            assert_eq!(is_even_cell(c), by_floats(c), "{c:?}");
        }
    }
}
