//! Procedural textures: a colour computed from (s, t) by a formula, not read from an image.
//!
//! The chapter's textures are of two kinds: an image looked up at (s, t)
//! (a [`Texture`]), and a *procedural* texture, a function that computes the
//! colour from the coordinates. A procedural texture has no texels, so it
//! has unlimited resolution and costs no memory, but it must be evaluated
//! at every look-up (and it aliases like any other signal when it has more
//! detail than a pixel can show). Both kinds answer the same question, "the
//! colour at (s, t)", the one-method trait [`ColorTexture`].
//!
//! - [`Checker`] and [`Bricks`]: regular patterns, with a [`WrapMode`]: with
//!   `Repeat` the pattern tiles the plane, with `Clamp` (s, t) is first
//!   clamped to `[0, 1]`, so the edge cells stretch out to infinity.
//! - [`Perlin`]: Perlin's gradient noise (Perlin 1985; the "improved" 2002
//!   version with the quintic fade `6t⁵ − 15t⁴ + 10t³`), a smooth random
//!   function whose features are about one lattice cell wide; its
//!   permutation is shuffled by a seeded [`SplitMix64`], so the same seed
//!   always gives the same noise. [`Perlin::fbm`] (fractional Brownian
//!   motion) and [`Perlin::turbulence`] add octaves of it at doubling
//!   frequency and halving amplitude: the grass, sky and granite of
//!   Figs. 5.26 and 5.28 ([`Grass`], [`Sky`], [`Granite`]).
//!
//! Noise is the odd one out for wrap modes: it is defined on the whole
//! plane and never repeats, so it has none.

use crate::texture::{Texture, WrapMode};
use glam::{Vec2, Vec3};
use lighting::Color;
use lighting::random::SplitMix64;
use raytrace::checker::is_even_cell;

/// Anything that has a colour at each texture coordinate (s, t): image and procedural textures alike.
///
/// `s` runs to the right and `t` up, `(0, 0)` at the bottom-left (the
/// convention of [`crate::texture`]); a texture decides itself what happens
/// outside `[0, 1]²` (its wrap mode).
pub trait ColorTexture: Send + Sync {
    /// The linear RGB colour at `(s, t)`.
    fn color(&self, s: f32, t: f32) -> Color;
}

impl ColorTexture for Texture {
    /// Point sampling ([`Texture::nearest`]): the texel whose cell holds (s, t).
    fn color(&self, s: f32, t: f32) -> Color {
        self.nearest(s, t)
    }
}

impl<T: ColorTexture + ?Sized> ColorTexture for &T {
    fn color(&self, s: f32, t: f32) -> Color {
        (**self).color(s, t)
    }
}

impl<T: ColorTexture + ?Sized> ColorTexture for Box<T> {
    fn color(&self, s: f32, t: f32) -> Color {
        (**self).color(s, t)
    }
}

/// A coordinate brought back into `[0, 1]` by a wrap mode: its fractional part, or clamped.
///
/// ```
/// use texture::procedural::wrap;
/// use texture::WrapMode;
/// assert_eq!(wrap(1.25, WrapMode::Repeat), 0.25);
/// assert_eq!(wrap(-0.25, WrapMode::Repeat), 0.75);
/// assert_eq!(wrap(1.25, WrapMode::Clamp), 1.0);
/// ```
pub fn wrap(x: f32, mode: WrapMode) -> f32 {
    match mode {
        WrapMode::Repeat => x - x.floor(),
        WrapMode::Clamp => x.clamp(0.0, 1.0),
    }
}

/// The checkerboard: `checks_s × checks_t` squares over the unit square, alternating two colours.
///
/// `k = floor(s'·checks_s) + floor(t'·checks_t)` with `(s', t')` the
/// wrapped coordinates; `color_a` where `k` is even (so the bottom-left
/// square is `color_a`), `color_b` where it is odd: the workspace's one
/// checker, [`raytrace::checker::is_even_cell`], on `(s'·checks_s, t'·checks_t)`. With `Clamp`, `s' = 1`
/// (everything right of the square) belongs to the last column.
///
/// ```
/// use texture::procedural::{Checker, ColorTexture};
/// use glam::Vec3;
/// let c = Checker::new(Vec3::ONE, Vec3::ZERO, 2, 2);
/// assert_eq!(c.color(0.25, 0.25), Vec3::ONE);  // bottom-left square
/// assert_eq!(c.color(0.75, 0.25), Vec3::ZERO); // its right neighbour
/// assert_eq!(c.color(1.25, 0.25), Vec3::ONE);  // repeat: the next tile
/// ```
#[doc(alias = "checkerboard")]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Checker {
    /// The colour of the even squares (the bottom-left one among them).
    pub color_a: Color,
    /// The colour of the odd squares.
    pub color_b: Color,
    /// Squares across the unit square in s, ≥ 1.
    pub checks_s: u32,
    /// Squares across the unit square in t, ≥ 1.
    pub checks_t: u32,
    /// Repeat (tile) or clamp (stretch the edge squares).
    pub wrap: WrapMode,
}

impl Checker {
    /// A repeating checker of `checks_s × checks_t` squares per unit square.
    pub fn new(color_a: Color, color_b: Color, checks_s: u32, checks_t: u32) -> Checker {
        Checker {
            color_a,
            color_b,
            checks_s,
            checks_t,
            wrap: WrapMode::Repeat,
        }
    }
}

impl ColorTexture for Checker {
    fn color(&self, s: f32, t: f32) -> Color {
        let (ns, nt) = (self.checks_s.max(1), self.checks_t.max(1));
        // The wrapped coordinate in units of squares, kept inside the unit square's
        // squares (s' = 1 belongs to the last column, not to a column beyond it).
        let cells = |x: f32, n: u32| f64::from((wrap(x, self.wrap) * n as f32).min((n - 1) as f32));
        if is_even_cell([cells(s, ns), cells(t, nt)]) {
            self.color_a
        } else {
            self.color_b
        }
    }
}

/// A brick wall: `rows` courses of `bricks_per_row` bricks over the unit square, every other course shifted by half a brick.
///
/// In the unit square (after wrapping) course `r = floor(t'·rows)` is
/// shifted by `½` brick when `r` is odd; a point is mortar when it lies
/// within `mortar/2` (a fraction of a brick's height, measured in the
/// brick's own units) of a brick's edge, brick otherwise.
///
/// ```
/// use texture::procedural::{Bricks, ColorTexture};
/// use glam::Vec3;
/// let wall = Bricks::new(Vec3::X, Vec3::ONE);
/// assert_eq!(wall.color(0.125, 0.0625), Vec3::X);  // inside the first brick
/// assert_eq!(wall.color(0.0, 0.0625), Vec3::ONE);  // on its left edge: mortar
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bricks {
    /// The bricks' colour.
    pub brick: Color,
    /// The mortar's colour.
    pub mortar_color: Color,
    /// Bricks per course across the unit square, ≥ 1.
    pub bricks_per_row: u32,
    /// Courses across the unit square, ≥ 1.
    pub rows: u32,
    /// The mortar's width as a fraction of a course's height, in `[0, 1)`.
    pub mortar: f32,
    /// Repeat (tile) or clamp (stretch the edge bricks).
    pub wrap: WrapMode,
}

impl Bricks {
    /// A repeating wall of 4 bricks by 8 courses per unit square (bricks twice as wide as high
    /// on a square), mortar 10% of a course.
    pub fn new(brick: Color, mortar_color: Color) -> Bricks {
        Bricks {
            brick,
            mortar_color,
            bricks_per_row: 4,
            rows: 8,
            mortar: 0.1,
            wrap: WrapMode::Repeat,
        }
    }
}

impl ColorTexture for Bricks {
    fn color(&self, s: f32, t: f32) -> Color {
        let (nb, nr) = (self.bricks_per_row.max(1) as f32, self.rows.max(1) as f32);
        let y = wrap(t, self.wrap) * nr;
        let course = y.floor();
        let shift = if course.rem_euclid(2.0) == 1.0 {
            0.5
        } else {
            0.0
        };
        let x = wrap(s, self.wrap) * nb + shift;
        // Distances to the nearest brick edge, in units of a course's height.
        let course_height_in_brick_widths = nb / nr;
        let dx = (x - x.round()).abs() / course_height_in_brick_widths;
        let dy = (y - y.round()).abs();
        if dx.min(dy) < self.mortar / 2.0 {
            self.mortar_color
        } else {
            self.brick
        }
    }
}

/// Perlin's gradient noise in 3D, with a permutation shuffled from a seed.
///
/// At every integer lattice point a pseudo-random gradient `g` is chosen (one
/// of the 12 directions to the edges' midpoints of a cube, `(±1, ±1, 0)` and
/// permutations, picked by hashing the point through the permutation table).
/// The noise at `p` blends the eight corners' linear functions
/// `g_corner·(p − corner)` with the fade `f(t) = 6t⁵ − 15t⁴ + 10t³` of each
/// fractional coordinate (Perlin, "Improving noise", 2002), so it is
///
/// - zero at every lattice point (each corner's linear function is zero there, and
///   the fade gives the other corners weight 0),
/// - smooth (C², the fade has zero first and second derivatives at 0 and 1),
/// - in about `[−1, 1]` (the tests measure `|n| < 1.05`),
/// - the same for the same seed, on every platform.
///
/// ```
/// use texture::procedural::Perlin;
/// let noise = Perlin::new(7);
/// assert_eq!(noise.noise3(2.0, -3.0, 5.0), 0.0); // a lattice point
/// assert_eq!(noise.noise2(0.3, 0.7), Perlin::new(7).noise2(0.3, 0.7)); // same seed, same noise
/// ```
#[doc(alias = "gradient noise")]
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Perlin {
    /// The permutation of 0..255, written twice so that `perm[perm[x] + y]` never overflows.
    perm: [u8; 512],
}

/// The twelve gradient directions of improved noise: the midpoints of a cube's edges.
const GRADIENTS: [Vec3; 12] = [
    Vec3::new(1.0, 1.0, 0.0),
    Vec3::new(-1.0, 1.0, 0.0),
    Vec3::new(1.0, -1.0, 0.0),
    Vec3::new(-1.0, -1.0, 0.0),
    Vec3::new(1.0, 0.0, 1.0),
    Vec3::new(-1.0, 0.0, 1.0),
    Vec3::new(1.0, 0.0, -1.0),
    Vec3::new(-1.0, 0.0, -1.0),
    Vec3::new(0.0, 1.0, 1.0),
    Vec3::new(0.0, -1.0, 1.0),
    Vec3::new(0.0, 1.0, -1.0),
    Vec3::new(0.0, -1.0, -1.0),
];

/// Perlin's fade curve `6t⁵ − 15t⁴ + 10t³`: 0 at 0, 1 at 1, first and second derivatives 0 at both.
fn fade(t: f32) -> f32 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

impl Perlin {
    /// The noise whose permutation is a Fisher-Yates shuffle of 0..255 driven by `SplitMix64::new(seed)`.
    pub fn new(seed: u64) -> Perlin {
        let mut rng = SplitMix64::new(seed);
        let mut p: [u8; 256] = std::array::from_fn(|i| i as u8);
        for i in (1..256).rev() {
            let j = (rng.next_u64() % (i as u64 + 1)) as usize;
            p.swap(i, j);
        }
        Perlin {
            perm: std::array::from_fn(|i| p[i % 256]),
        }
    }

    /// The gradient at lattice point `(i, j, k)` (integer coordinates taken modulo 256).
    fn gradient(&self, i: i32, j: i32, k: i32) -> Vec3 {
        let p = &self.perm;
        let h =
            p[p[p[(i & 255) as usize] as usize + (j & 255) as usize] as usize + (k & 255) as usize];
        GRADIENTS[h as usize % 12]
    }

    /// The noise at `(x, y, z)`, in about `[−1, 1]`, zero at integer points.
    pub fn noise3(&self, x: f32, y: f32, z: f32) -> f32 {
        let (xi, yi, zi) = (x.floor(), y.floor(), z.floor());
        let d = Vec3::new(x - xi, y - yi, z - zi);
        let (i, j, k) = (xi as i32, yi as i32, zi as i32);
        let corner = |a: i32, b: i32, c: i32| {
            self.gradient(i + a, j + b, k + c)
                .dot(d - Vec3::new(a as f32, b as f32, c as f32))
        };
        let (u, v, w) = (fade(d.x), fade(d.y), fade(d.z));
        let lerp = |t: f32, a: f32, b: f32| a + t * (b - a);
        let x00 = lerp(u, corner(0, 0, 0), corner(1, 0, 0));
        let x10 = lerp(u, corner(0, 1, 0), corner(1, 1, 0));
        let x01 = lerp(u, corner(0, 0, 1), corner(1, 0, 1));
        let x11 = lerp(u, corner(0, 1, 1), corner(1, 1, 1));
        lerp(w, lerp(v, x00, x10), lerp(v, x01, x11))
    }

    /// The noise on the plane `z = 0`: `noise3(x, y, 0)`.
    pub fn noise2(&self, x: f32, y: f32) -> f32 {
        self.noise3(x, y, 0.0)
    }

    /// Fractional Brownian motion: `Σ_{i<octaves} 2^{−i}·noise(2^i·p)`, normalised by `Σ 2^{−i}`.
    ///
    /// Each octave doubles the frequency (lacunarity 2) and halves the
    /// amplitude (gain ½), so the sum has detail at every scale from one
    /// lattice cell down to `2^{1−octaves}` of one. Dividing by the sum of the
    /// amplitudes keeps it in about `[−1, 1]`.
    #[doc(alias = "fBm")]
    pub fn fbm(&self, p: Vec3, octaves: u32) -> f32 {
        let (mut sum, mut norm, mut amplitude, mut frequency) = (0.0, 0.0, 1.0, 1.0);
        for octave in 0..octaves {
            // Each octave is shifted, so the lattice points (where every octave is 0) do not line up.
            let q = p * frequency + Vec3::splat(octave as f32 * 17.31);
            sum += amplitude * self.noise3(q.x, q.y, q.z);
            norm += amplitude;
            amplitude *= 0.5;
            frequency *= 2.0;
        }
        if norm > 0.0 { sum / norm } else { 0.0 }
    }

    /// Perlin's turbulence: `Σ_{i<octaves} 2^{−i}·|noise(2^i·p)|`, normalised by `Σ 2^{−i}`: in `[0, ~1]`.
    ///
    /// The absolute value folds each octave at its zeros into sharp creases:
    /// the veins of marble, the cracks of granite, the streaks of clouds.
    pub fn turbulence(&self, p: Vec3, octaves: u32) -> f32 {
        let (mut sum, mut norm, mut amplitude, mut frequency) = (0.0, 0.0, 1.0, 1.0);
        for octave in 0..octaves {
            let q = p * frequency + Vec3::splat(octave as f32 * 17.31);
            sum += amplitude * self.noise3(q.x, q.y, q.z).abs();
            norm += amplitude;
            amplitude *= 0.5;
            frequency *= 2.0;
        }
        if norm > 0.0 { sum / norm } else { 0.0 }
    }
}

/// Linear interpolation of two colours, `a + t·(b − a)`, `t` clamped to `[0, 1]`.
fn mix(a: Color, b: Color, t: f32) -> Color {
    a.lerp(b, t.clamp(0.0, 1.0))
}

/// Grass (Fig. 5.26): two greens mixed by fBm, darkened and lightened by fine turbulence (the blades).
///
/// `scale` lattice cells of the coarse noise per unit of (s, t); the blades'
/// turbulence is twelve times finer. (Stretching it along one axis, for
/// blades lying one way, looks like motion blur once perspective fans the
/// streaks out towards the eye.)
#[derive(Clone, Debug, PartialEq)]
pub struct Grass {
    /// The noise.
    pub noise: Perlin,
    /// Noise cells per unit of (s, t).
    pub scale: f32,
}

impl ColorTexture for Grass {
    fn color(&self, s: f32, t: f32) -> Color {
        let p = Vec2::new(s, t) * self.scale;
        let patches = 0.5 + 0.5 * self.noise.fbm(p.extend(0.0), 4);
        let blades = self
            .noise
            .turbulence(Vec3::new(p.x * 12.0, p.y * 12.0, 3.7), 3);
        let dry = Color::new(0.30, 0.32, 0.08);
        let lush = Color::new(0.06, 0.22, 0.03);
        let base = mix(lush, dry, 1.6 * patches - 0.3);
        base * (0.6 + 0.8 * blades)
    }
}

/// The sky (Fig. 5.26): blue, with white clouds where fBm rises above a threshold.
///
/// `cover` in `[0, 1]` shifts the threshold: 0 a clear sky, 1 overcast.
#[derive(Clone, Debug, PartialEq)]
pub struct Sky {
    /// The noise.
    pub noise: Perlin,
    /// Noise cells per unit of (s, t).
    pub scale: f32,
    /// How much of the sky the clouds cover, in `[0, 1]`.
    pub cover: f32,
}

impl ColorTexture for Sky {
    fn color(&self, s: f32, t: f32) -> Color {
        let p = Vec2::new(s, t) * self.scale;
        let density = 0.5 + 0.5 * self.noise.fbm(p.extend(11.5), 6);
        // Clouds where the density exceeds 1 − cover, fading in over 0.25.
        let cloud = ((density - (1.0 - self.cover)) / 0.25).clamp(0.0, 1.0);
        let blue = Color::new(0.12, 0.30, 0.75);
        let white = Color::new(0.95, 0.95, 0.97);
        mix(blue, white, cloud * cloud * (3.0 - 2.0 * cloud))
    }
}

/// Granite (Fig. 5.28): grains of dark mica and pink feldspar (thresholded fBm) in grey quartz.
///
/// [`Granite::height`], the turbulence of the same noise, is its relief for a
/// bump map ([`crate::bump`]) and also shades the quartz, so the colour and
/// the relief of Fig. 5.28 come from one pattern.
#[derive(Clone, Debug, PartialEq)]
pub struct Granite {
    /// The noise.
    pub noise: Perlin,
    /// Noise cells per unit of (s, t).
    pub scale: f32,
}

impl Granite {
    /// The granite's pattern at `(s, t)` in `[0, ~1]`: turbulence of 4 octaves.
    pub fn height(&self, s: f32, t: f32) -> f32 {
        self.noise
            .turbulence(Vec3::new(s * self.scale, t * self.scale, 0.5), 4)
    }
}

impl ColorTexture for Granite {
    fn color(&self, s: f32, t: f32) -> Color {
        let p = Vec3::new(s * self.scale, t * self.scale, 0.5);
        // Two independent grain fields: dark mica where one rises, pink feldspar where the other does.
        let mica = self.noise.fbm(2.0 * p, 3);
        let feldspar = self.noise.fbm(1.5 * p + Vec3::new(31.7, 7.3, 2.9), 3);
        let quartz = Color::new(0.62, 0.61, 0.60) * (0.85 + 0.3 * self.height(s, t));
        let pink = Color::new(0.72, 0.45, 0.40);
        let dark = Color::new(0.06, 0.06, 0.07);
        let grain = |x: f32| ((x - 0.15) / 0.1).clamp(0.0, 1.0);
        mix(mix(quartz, pink, grain(feldspar)), dark, grain(mica))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_checker_alternates_between_neighbouring_squares() {
        let c = Checker::new(Vec3::ONE, Vec3::ZERO, 8, 4);
        for a in 0..8u32 {
            for b in 0..4 {
                let (s, t) = ((a as f32 + 0.5) / 8.0, (b as f32 + 0.5) / 4.0);
                let expected = if (a + b).is_multiple_of(2) {
                    Vec3::ONE
                } else {
                    Vec3::ZERO
                };
                assert_eq!(c.color(s, t), expected, "square ({a}, {b})");
                assert_ne!(c.color(s, t), c.color(s + 1.0 / 8.0, t));
                assert_ne!(c.color(s, t), c.color(s, t + 1.0 / 4.0));
            }
        }
    }

    #[test]
    fn the_clamped_checker_stretches_its_edge_squares() {
        let mut c = Checker::new(Vec3::ONE, Vec3::ZERO, 2, 2);
        c.wrap = WrapMode::Clamp;
        assert_eq!(c.color(5.0, 0.25), c.color(0.75, 0.25));
        assert_eq!(c.color(-5.0, -5.0), c.color(0.25, 0.25));
        c.wrap = WrapMode::Repeat;
        assert_eq!(c.color(1.25, 0.25), c.color(0.25, 0.25));
    }

    #[test]
    fn alternate_courses_of_bricks_are_offset_by_half_a_brick() {
        let wall = Bricks::new(Vec3::X, Vec3::ONE);
        // s = 0 is a joint in the even course, the middle of a brick in the odd course.
        assert_eq!(wall.color(0.0, 0.5 / 8.0), Vec3::ONE);
        assert_eq!(wall.color(0.0, 1.5 / 8.0), Vec3::X);
        // Between courses: mortar.
        assert_eq!(wall.color(0.3, 1.0 / 8.0), Vec3::ONE);
    }

    #[test]
    fn perlin_noise_is_zero_at_every_lattice_point() {
        let noise = Perlin::new(1);
        for i in -5..5 {
            for j in -5..5 {
                for k in -2..2 {
                    assert_eq!(noise.noise3(i as f32, j as f32, k as f32), 0.0);
                }
            }
        }
    }

    /// A fixed cloud of sample points, from a seeded generator.
    fn sample_points(count: usize, seed: u64, extent: f32) -> Vec<Vec3> {
        let mut rng = SplitMix64::new(seed);
        (0..count)
            .map(|_| {
                Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * 2.0 * extent
                    - Vec3::splat(extent)
            })
            .collect()
    }

    #[test]
    fn perlin_noise_stays_within_its_range_and_uses_most_of_it() {
        let noise = Perlin::new(42);
        let values: Vec<f32> = sample_points(20_000, 3, 20.0)
            .iter()
            .map(|p| noise.noise3(p.x, p.y, p.z))
            .collect();
        let max = values.iter().fold(0.0f32, |m, v| m.max(v.abs()));
        assert!(max < 1.05, "|noise| reached {max}");
        assert!(max > 0.6, "the noise should use most of [-1, 1], max {max}");
        let mean = values.iter().sum::<f32>() / values.len() as f32;
        assert!(mean.abs() < 0.02, "mean {mean}");
        for p in sample_points(2_000, 4, 20.0) {
            let f = noise.fbm(p, 5);
            let t = noise.turbulence(p, 5);
            assert!(
                f.abs() < 1.05 && (0.0..1.05).contains(&t),
                "fbm {f}, turbulence {t}"
            );
        }
    }

    #[test]
    fn perlin_noise_is_lipschitz_continuous() {
        // Each corner term g·d has gradient ≤ |g| = √2 plus the fade's slope
        // (≤ 15/8) times |g·d| ≤ √2·√3: a crude bound of about 12 per unit.
        // The measured slope stays far below it; the test allows 4.
        let noise = Perlin::new(9);
        let h = 1e-3;
        let mut steepest = 0.0f32;
        for p in sample_points(5_000, 5, 10.0) {
            for dir in [Vec3::X, Vec3::Y, Vec3::Z, Vec3::ONE.normalize()] {
                let q = p + dir * h;
                let slope = (noise.noise3(q.x, q.y, q.z) - noise.noise3(p.x, p.y, p.z)).abs() / h;
                steepest = steepest.max(slope);
            }
        }
        assert!(steepest < 4.0, "steepest slope {steepest}");
    }

    #[test]
    fn the_same_seed_gives_the_same_noise_and_another_seed_another() {
        let (a, b, c) = (Perlin::new(5), Perlin::new(5), Perlin::new(6));
        assert_eq!(a, b);
        let p = Vec3::new(0.37, 1.61, -2.2);
        assert_eq!(a.fbm(p, 6), b.fbm(p, 6));
        assert_ne!(a.noise3(p.x, p.y, p.z), c.noise3(p.x, p.y, p.z));
    }

    #[test]
    fn an_image_texture_is_a_colour_texture_by_point_sampling() {
        let t = Texture::from_fn(2, 2, |a, b| Vec3::new(a as f32, b as f32, 0.0));
        let as_trait: &dyn ColorTexture = &t;
        assert_eq!(as_trait.color(0.9, 0.1), Vec3::new(1.0, 0.0, 0.0));
    }

    #[test]
    fn grass_sky_and_granite_are_finite_and_not_flat() {
        let grass = Grass {
            noise: Perlin::new(1),
            scale: 4.0,
        };
        let sky = Sky {
            noise: Perlin::new(2),
            scale: 4.0,
            cover: 0.5,
        };
        let granite = Granite {
            noise: Perlin::new(3),
            scale: 20.0,
        };
        let textures: [&dyn ColorTexture; 3] = [&grass, &sky, &granite];
        for texture in textures {
            let colors: Vec<Color> = (0..400)
                .map(|k| texture.color((k % 20) as f32 / 20.0, (k / 20) as f32 / 20.0))
                .collect();
            assert!(
                colors
                    .iter()
                    .all(|c| c.is_finite() && c.min_element() >= 0.0)
            );
            let (lo, hi) = colors.iter().fold((f32::MAX, 0.0f32), |(lo, hi), c| {
                (lo.min(c.length()), hi.max(c.length()))
            });
            assert!(hi - lo > 0.1, "a flat texture: {lo}..{hi}");
        }
    }
}
