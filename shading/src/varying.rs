//! What the rasterizer interpolates across a triangle: [`Varying`].
//!
//! A vertex carries values besides its position: a colour or intensity
//! (Gouraud), a normal and a world position (Phong shading), texture
//! coordinates, a patch id turned into a colour. The rasterizer does not need
//! to know what they mean, only how to add them and scale them, because every
//! interpolation it does is a weighted sum: along an edge
//! `a = a_1 + (a_2 − a_1)·t` and along a span `a += Δa`.
//!
//! [`Varying`] is that small contract, implemented for `f32`, `Vec2`, `Vec3`,
//! `Vec4`, fixed arrays `[T; N]`, tuples of up to four varyings and `()`
//! (nothing to interpolate). The name is OpenGL's: a value that *varies*
//! across the primitive.

use glam::{Vec2, Vec3, Vec4};

/// A value that can be interpolated linearly: added, subtracted and scaled.
///
/// Implementations must be plain componentwise arithmetic, so that
/// interpolating is exact for values that are linear across the triangle.
///
/// ```
/// use shading::varying::Varying;
/// use glam::Vec3;
/// // Half-way between black and white is mid grey, as Gouraud interpolates I.
/// assert_eq!(Vec3::ZERO.lerp_to(Vec3::ONE, 0.5), Vec3::splat(0.5));
/// assert_eq!((1.0f32, Vec3::X).lerp_to((3.0, Vec3::Y), 0.5), (2.0, Vec3::new(0.5, 0.5, 0.0)));
/// ```
#[doc(alias = "attribute")]
#[doc(alias = "interpolant")]
pub trait Varying: Copy + Send + Sync {
    /// The componentwise sum `self + other`.
    fn add(self, other: Self) -> Self;
    /// The componentwise difference `self − other`.
    fn sub(self, other: Self) -> Self;
    /// Every component multiplied by `s`.
    fn scale(self, s: f32) -> Self;
    /// `self + (other − self)·t`: `self` at `t = 0`, `other` at `t = 1`.
    fn lerp_to(self, other: Self, t: f32) -> Self {
        self.add(other.sub(self).scale(t))
    }
}

impl Varying for () {
    fn add(self, _: Self) -> Self {}
    fn sub(self, _: Self) -> Self {}
    fn scale(self, _: f32) -> Self {}
}

macro_rules! impl_varying_for_vector {
    ($($t:ty),*) => {$(
        impl Varying for $t {
            #[inline]
            fn add(self, other: Self) -> Self {
                self + other
            }
            #[inline]
            fn sub(self, other: Self) -> Self {
                self - other
            }
            #[inline]
            fn scale(self, s: f32) -> Self {
                self * s
            }
        }
    )*};
}
impl_varying_for_vector!(f32, Vec2, Vec3, Vec4);

impl<T: Varying, const N: usize> Varying for [T; N] {
    #[inline]
    fn add(self, other: Self) -> Self {
        std::array::from_fn(|i| self[i].add(other[i]))
    }
    #[inline]
    fn sub(self, other: Self) -> Self {
        std::array::from_fn(|i| self[i].sub(other[i]))
    }
    #[inline]
    fn scale(self, s: f32) -> Self {
        self.map(|x| x.scale(s))
    }
}

macro_rules! impl_varying_for_tuple {
    ($(($($name:ident $idx:tt),+)),*) => {$(
        impl<$($name: Varying),+> Varying for ($($name,)+) {
            #[inline]
            fn add(self, other: Self) -> Self {
                ($(self.$idx.add(other.$idx),)+)
            }
            #[inline]
            fn sub(self, other: Self) -> Self {
                ($(self.$idx.sub(other.$idx),)+)
            }
            #[inline]
            fn scale(self, s: f32) -> Self {
                ($(self.$idx.scale(s),)+)
            }
        }
    )*};
}
impl_varying_for_tuple!((A 0), (A 0, B 1), (A 0, B 1, C 2), (A 0, B 1, C 2, D 3));

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lerp_to_gives_the_end_points_at_zero_and_one() {
        let a = [Vec2::new(1.0, 2.0), Vec2::new(-3.0, 4.0)];
        let b = [Vec2::new(5.0, -2.0), Vec2::new(0.0, 8.0)];
        assert_eq!(a.lerp_to(b, 0.0), a);
        assert_eq!(a.lerp_to(b, 1.0), b);
    }

    #[test]
    fn tuples_interpolate_each_member_on_its_own() {
        let a = (1.0f32, Vec3::ZERO, Vec4::ONE);
        let b = (3.0f32, Vec3::splat(2.0), Vec4::ZERO);
        assert_eq!(
            a.lerp_to(b, 0.25),
            (1.5, Vec3::splat(0.5), Vec4::splat(0.75))
        );
    }
}
