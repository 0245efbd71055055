//! Viewing: the chapter's step (2), from world coordinates to pixels.
//!
//! A point of the scene goes through three transformations before the
//! rasterizer sees it:
//!
//! 1. the **view** transformation ([`look_at`]) moves the eye to the origin,
//!    looking down −z with y up (right-handed, as OpenGL);
//! 2. the **perspective projection** ([`perspective`]) maps the view frustum
//!    to *clip space*, homogeneous coordinates `(x, y, z, w)` with `w = −z_eye`.
//!    Dividing by `w` gives normalised device coordinates (NDC), the cube
//!    `[−1, 1]³`; near-plane clipping ([`crate::clip`]) happens before that
//!    divide, where it is a linear test `z ≥ −w`;
//! 3. the **viewport** ([`Viewport`]) maps NDC to pixels: x to the right, y
//!    *down* with row 0 at the top of the image, and the centre of pixel
//!    `(i, j)` at `(i + 0.5, j + 0.5)`. Depth goes to `[0, 1]` (0 at the near
//!    plane, 1 at the far plane), as OpenGL's default depth range.
//!
//! Points, directions and normals transform differently, so they have three
//! functions: [`transform_point`] (translations move it), [`transform_vector`]
//! (translations do not) and [`transform_normal`] (the inverse transpose, so
//! that a normal stays perpendicular to its surface under non-uniform scaling).
//!
//! [`Camera`] holds the knobs (where the eye is, where it looks, the field of
//! view) and builds the matrices.

use crate::mesh::Bounds;
use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};

/// Transforms a *point* by a 4×4 matrix: `p' = (M·(p, 1)).xyz / w`.
///
/// A point has `w = 1`, so translations move it. For an affine matrix
/// (model, view) the last row is `(0, 0, 0, 1)` and `w` stays 1; for a
/// projection the divide by `w` is the perspective divide.
///
/// ```
/// use shading::camera::transform_point;
/// use glam::{Mat4, Vec3};
/// let m = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
/// assert_eq!(transform_point(&m, Vec3::ZERO), Vec3::new(1.0, 2.0, 3.0));
/// ```
#[doc(alias = "transform_point3")]
pub fn transform_point(m: &Mat4, point: Vec3) -> Vec3 {
    let p = *m * point.extend(1.0);
    p.truncate() / p.w
}

/// Transforms a *direction* by a 4×4 matrix: `v' = (M·(v, 0)).xyz`.
///
/// A direction has `w = 0`, so translations do not change it; the upper
/// 3×3 part of `M` (rotation, scale, shear) does. Its length is not kept
/// unless `M` is a rotation.
///
/// ```
/// use shading::camera::transform_vector;
/// use glam::{Mat4, Vec3};
/// let m = Mat4::from_translation(Vec3::new(1.0, 2.0, 3.0));
/// assert_eq!(transform_vector(&m, Vec3::X), Vec3::X);
/// ```
#[doc(alias = "transform_vector3")]
pub fn transform_vector(m: &Mat4, vector: Vec3) -> Vec3 {
    Mat3::from_mat4(*m) * vector
}

/// The matrix that transforms normals for `m`: `N = (M₃ₓ₃⁻¹)ᵀ`, the inverse transpose.
///
/// A tangent `t` of a surface transforms as a vector, `t' = M·t`. A normal
/// must stay perpendicular to every tangent: `n'·t' = 0` whenever `n·t = 0`.
/// With `n' = N·n`, `n'·t' = nᵀ·Nᵀ·M·t`, which is zero for all such `t`
/// when `Nᵀ·M = I`, i.e. `N = (M⁻¹)ᵀ`. For a rotation `N = M`. Compute it
/// once per object and pass it to [`transform_normal`].
///
/// ```
/// use shading::camera::normal_matrix;
/// use glam::{Mat3, Mat4, Vec3};
/// // Stretching x by 2 squeezes normals' x by 2.
/// let n = normal_matrix(&Mat4::from_scale(Vec3::new(2.0, 1.0, 1.0)));
/// assert_eq!(n, Mat3::from_diagonal(Vec3::new(0.5, 1.0, 1.0)));
/// ```
#[doc(alias = "inverse transpose")]
pub fn normal_matrix(m: &Mat4) -> Mat3 {
    Mat3::from_mat4(*m).inverse().transpose()
}

/// Transforms a unit *normal* by `m`: `n' = normalize((M⁻¹)ᵀ·n)`.
///
/// See [`normal_matrix`] for why the inverse transpose keeps the normal
/// perpendicular to its surface; the result is normalised again. `normal`
/// must be unit length (checked with `debug_assert!`); a singular `m` (a
/// scale of 0) has no normal transform and gives NaN.
///
/// ```
/// use shading::camera::{transform_normal, transform_vector};
/// use glam::{Mat4, Vec3};
/// // The plane x = y has normal (1, −1, 0)/√2 and tangent (1, 1, 0).
/// let m = Mat4::from_scale(Vec3::new(2.0, 1.0, 1.0));
/// let n = transform_normal(&m, Vec3::new(1.0, -1.0, 0.0).normalize());
/// let t = transform_vector(&m, Vec3::new(1.0, 1.0, 0.0));
/// assert!(n.dot(t).abs() < 1e-6); // still perpendicular
/// let naive = transform_vector(&m, Vec3::new(1.0, -1.0, 0.0).normalize());
/// assert!(naive.dot(t).abs() > 1.0); // the naive M·n is not
/// ```
pub fn transform_normal(m: &Mat4, normal: Vec3) -> Vec3 {
    debug_assert!(normal.is_normalized(), "normal must be unit length");
    (normal_matrix(m) * normal).normalize()
}

/// The view matrix of an eye at `eye` looking at `target`, with `up` upwards on the screen.
///
/// With `f = normalize(target − eye)` (view direction), `R = normalize(f × up)`
/// (image right) and `V = R × f` (image up), the rows are
/// `(R, −R·eye)`, `(V, −V·eye)`, `(−f, f·eye)`, `(0, 0, 0, 1)`: eye
/// coordinates are right-handed, with the eye at the origin looking down −z
/// and y up. Same as `gluLookAt` and glam's `Mat4::look_at_rh`.
///
/// `up` must not be parallel to the view direction.
///
/// ```
/// use shading::camera::{look_at, transform_point};
/// use glam::Vec3;
/// let view = look_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, Vec3::Y);
/// // The target ends up straight ahead, 5 units down −z.
/// assert_eq!(transform_point(&view, Vec3::ZERO), Vec3::new(0.0, 0.0, -5.0));
/// ```
#[doc(alias = "gluLookAt")]
pub fn look_at(eye: Vec3, target: Vec3, up: Vec3) -> Mat4 {
    let f = (target - eye).normalize();
    let r = f.cross(up).normalize();
    let v = r.cross(f);
    Mat4::from_cols(
        Vec4::new(r.x, v.x, -f.x, 0.0),
        Vec4::new(r.y, v.y, -f.y, 0.0),
        Vec4::new(r.z, v.z, -f.z, 0.0),
        Vec4::new(-r.dot(eye), -v.dot(eye), f.dot(eye), 1.0),
    )
}

/// OpenGL's perspective projection to clip space (`gluPerspective`).
///
/// With `T = tan(vfov/2)` the rows are `(1/(T·aspect), 0, 0, 0)`,
/// `(0, 1/T, 0, 0)`, `(0, 0, (far+near)/(near−far), 2·far·near/(near−far))`,
/// `(0, 0, −1, 0)`. So `w = −z_eye` (the distance in front of the eye), and
/// after the divide by `w` a point on the near plane has NDC `z = −1`, on the
/// far plane `z = +1`; `x/w` and `y/w` are in `[−1, 1]` inside the view.
///
/// - `vfov`: the vertical field of view in *radians*;
/// - `aspect`: width / height of the image;
/// - `near`, `far`: distances of the clipping planes, `0 < near < far`.
///
/// ```
/// use shading::camera::{perspective, transform_point};
/// use glam::Vec3;
/// let p = perspective(90f32.to_radians(), 1.0, 1.0, 10.0);
/// // 90°: a point at height 2 and distance 2 is at the top edge, y = 1.
/// let ndc = transform_point(&p, Vec3::new(0.0, 2.0, -2.0));
/// assert!((ndc.y - 1.0).abs() < 1e-6);
/// assert!((transform_point(&p, Vec3::new(0.0, 0.0, -1.0)).z + 1.0).abs() < 1e-6); // near → −1
/// ```
#[doc(alias = "gluPerspective")]
#[doc(alias = "projection")]
pub fn perspective(vfov: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    debug_assert!(0.0 < near && near < far, "need 0 < near < far");
    let t = (vfov / 2.0).tan();
    Mat4::from_cols(
        Vec4::new(1.0 / (t * aspect), 0.0, 0.0, 0.0),
        Vec4::new(0.0, 1.0 / t, 0.0, 0.0),
        Vec4::new(0.0, 0.0, (far + near) / (near - far), -1.0),
        Vec4::new(0.0, 0.0, 2.0 * far * near / (near - far), 0.0),
    )
}

/// The viewport: how normalised device coordinates map to the pixels of a `width × height` image.
///
/// `x_s = (x_ndc + 1)·W/2`, `y_s = (1 − y_ndc)·H/2`, `depth = (z_ndc + 1)/2`.
/// NDC `(−1, 1)` is the top-left corner of the image, `(1, −1)` the
/// bottom-right; row 0 is the top row; pixel `(i, j)` is the square
/// `[i, i+1) × [j, j+1)` and is sampled at its centre `(i + 0.5, j + 0.5)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Viewport {
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
}

impl Viewport {
    /// A viewport covering a whole `width × height` image.
    pub fn new(width: u32, height: u32) -> Self {
        Self { width, height }
    }

    /// Width over height, the `aspect` of [`perspective`].
    pub fn aspect(self) -> f32 {
        self.width as f32 / self.height as f32
    }

    /// NDC `(x, y, z)` to screen `(x_s, y_s, depth)` as in the type's doc.
    ///
    /// ```
    /// use shading::camera::Viewport;
    /// use glam::Vec3;
    /// let vp = Viewport::new(640, 480);
    /// assert_eq!(vp.to_screen(Vec3::new(-1.0, 1.0, -1.0)), Vec3::ZERO); // top-left, near
    /// assert_eq!(vp.to_screen(Vec3::ZERO), Vec3::new(320.0, 240.0, 0.5));
    /// ```
    pub fn to_screen(self, ndc: Vec3) -> Vec3 {
        Vec3::new(
            (ndc.x + 1.0) * 0.5 * self.width as f32,
            (1.0 - ndc.y) * 0.5 * self.height as f32,
            (ndc.z + 1.0) * 0.5,
        )
    }

    /// Screen `(x_s, y_s)` back to NDC `(x, y)`: the inverse of [`Viewport::to_screen`].
    pub fn to_ndc(self, screen: Vec2) -> Vec2 {
        Vec2::new(
            2.0 * screen.x / self.width as f32 - 1.0,
            1.0 - 2.0 * screen.y / self.height as f32,
        )
    }

    /// The centre `(i + 0.5, j + 0.5)` of pixel `(i, j)`, where the rasterizer samples.
    pub fn pixel_centre(i: u32, j: u32) -> Vec2 {
        Vec2::new(i as f32 + 0.5, j as f32 + 0.5)
    }
}

/// A pinhole camera: where the eye is, where it looks, and how wide it sees.
///
/// The defaults look from `(0, 0, 5)` at the origin with y up, a 40° vertical
/// field of view, 4:3 and depth from 0.1 to 100.
///
/// ```
/// use shading::camera::{Camera, Viewport};
/// use glam::Vec3;
/// let camera = Camera::default();
/// let vp = Viewport::new(640, 480);
/// // The point looked at projects to the centre of the image, half-way in depth or not.
/// let s = vp.to_screen(shading::camera::transform_point(&camera.view_projection(), Vec3::ZERO));
/// assert!((s.x - 320.0).abs() < 1e-3 && (s.y - 240.0).abs() < 1e-3);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// The eye's position in world coordinates.
    pub look_from: Vec3,
    /// The point the eye looks at; it projects to the image centre.
    pub look_at: Vec3,
    /// The world direction that appears upwards on the image (need not be unit or perpendicular).
    pub vup: Vec3,
    /// Vertical field of view in degrees.
    pub vfov: f32,
    /// Image width over height.
    pub aspect: f32,
    /// Distance to the near clipping plane, > 0.
    pub near: f32,
    /// Distance to the far clipping plane, > `near`.
    pub far: f32,
}

impl Default for Camera {
    fn default() -> Self {
        Self {
            look_from: Vec3::new(0.0, 0.0, 5.0),
            look_at: Vec3::ZERO,
            vup: Vec3::Y,
            vfov: 40.0,
            aspect: 4.0 / 3.0,
            near: 0.1,
            far: 100.0,
        }
    }
}

impl Camera {
    /// The view matrix, world to eye coordinates: [`look_at`].
    pub fn view(&self) -> Mat4 {
        look_at(self.look_from, self.look_at, self.vup)
    }

    /// The projection matrix, eye to clip coordinates: [`perspective`].
    pub fn projection(&self) -> Mat4 {
        perspective(self.vfov.to_radians(), self.aspect, self.near, self.far)
    }

    /// `projection · view`, world to clip coordinates: what a vertex is multiplied by.
    pub fn view_projection(&self) -> Mat4 {
        self.projection() * self.view()
    }

    /// A camera that looks at the centre of `bounds` from `direction` and sees all of it, as large as it fits.
    ///
    /// The eye is at `c + d·w`: `c` the box's centre, `w` = `direction`
    /// normalised (from the centre *towards* the eye), with the image axes
    /// `r = normalize(vup × w)` (right) and `u = w × r` (up), y up. A corner
    /// at offset `o` from the centre is at depth `d − o·w` in front of the
    /// eye and is inside the frame when `|o·r| ≤ (d − o·w)·tan(θ_h/2)` and
    /// `|o·u| ≤ (d − o·w)·tan(θ_v/2)`, with `θ_v = vfov` (degrees) and
    /// `tan(θ_h/2) = aspect·tan(θ_v/2)`. So `d` is the smallest distance that
    /// keeps all eight corners inside,
    ///
    /// `d = max over corners of  o·w + max(|o·r|/tan(θ_h/2), |o·u|/tan(θ_v/2))`,
    ///
    /// and `near`, `far` are the nearest and farthest corner's depth, moved
    /// out by 1% so that rounding clips nothing: the box touches the frame on
    /// one side and the depth range hugs it. Nothing inside the box is
    /// clipped. `direction` must not be vertical, and the
    /// box must have some size.
    ///
    /// ```
    /// use shading::camera::Camera;
    /// use shading::mesh::Bounds;
    /// use glam::Vec3;
    /// let unit = Bounds { min: Vec3::splat(-1.0), max: Vec3::splat(1.0) };
    /// let camera = Camera::framing(unit, Vec3::Z, 90.0, 1.0);
    /// // tan 45° = 1: the front face's corners (o·w = 1, |o·u| = 1) need d = 2.
    /// assert!((camera.look_from - Vec3::new(0.0, 0.0, 2.0)).length() < 1e-5);
    /// assert!((camera.near - 0.99).abs() < 1e-5 && (camera.far - 3.03).abs() < 1e-5);
    /// ```
    pub fn framing(bounds: Bounds, direction: Vec3, vfov: f32, aspect: f32) -> Camera {
        let vup = Vec3::Y;
        let w = direction.normalize();
        let r = vup.cross(w).normalize();
        let u = w.cross(r);
        debug_assert!(r.is_finite(), "direction must not be vertical");
        let tan_v = (0.5 * vfov.to_radians()).tan();
        let tan_h = aspect * tan_v;
        let centre = bounds.centre();
        let offsets = (0..8).map(|k| {
            let corner = Vec3::new(
                if k & 1 == 0 {
                    bounds.min.x
                } else {
                    bounds.max.x
                },
                if k & 2 == 0 {
                    bounds.min.y
                } else {
                    bounds.max.y
                },
                if k & 4 == 0 {
                    bounds.min.z
                } else {
                    bounds.max.z
                },
            );
            corner - centre
        });
        let d = offsets
            .clone()
            .map(|o| o.dot(w) + (o.dot(r).abs() / tan_h).max(o.dot(u).abs() / tan_v))
            .fold(0.0, f32::max);
        let depths = offsets.map(|o| d - o.dot(w));
        let near = 0.99 * depths.clone().fold(f32::INFINITY, f32::min);
        let far = 1.01 * depths.fold(0.0, f32::max);
        debug_assert!(0.0 < near && near < far, "the box must have some size");
        Camera {
            look_from: centre + d * w,
            look_at: centre,
            vup,
            vfov,
            aspect,
            near,
            far,
        }
    }

    /// The unit world direction from the eye through the screen point `screen` of `viewport`.
    ///
    /// The inverse of the projection: the ray that the pixel at `screen`
    /// (e.g. a [`Viewport::pixel_centre`]) sees. A ray tracer uses it for its
    /// primary rays, a test for the exact value at a pixel.
    ///
    /// ```
    /// use shading::camera::{Camera, Viewport};
    /// let camera = Camera::default();
    /// let d = camera.direction_through(Viewport::new(640, 480), glam::Vec2::new(320.0, 240.0));
    /// assert!((d - (-glam::Vec3::Z)).length() < 1e-6); // the centre looks straight ahead
    /// ```
    pub fn direction_through(&self, viewport: Viewport, screen: Vec2) -> Vec3 {
        let f = (self.look_at - self.look_from).normalize();
        let r = f.cross(self.vup).normalize();
        let v = r.cross(f);
        let ndc = viewport.to_ndc(screen);
        let t = (self.vfov.to_radians() / 2.0).tan();
        (f + r * (ndc.x * t * self.aspect) + v * (ndc.y * t)).normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn look_at_matches_glam() {
        let eye = Vec3::new(1.0, 2.0, 3.0);
        let m = look_at(eye, Vec3::new(-1.0, 0.5, 0.0), Vec3::Y);
        let g = Mat4::look_at_rh(eye, Vec3::new(-1.0, 0.5, 0.0), Vec3::Y);
        assert!(m.abs_diff_eq(g, 1e-6));
    }

    #[test]
    fn perspective_matches_glam() {
        let m = perspective(0.7, 1.5, 0.5, 20.0);
        let g = Mat4::perspective_rh_gl(0.7, 1.5, 0.5, 20.0);
        assert!(m.abs_diff_eq(g, 1e-6));
    }

    #[test]
    fn the_far_plane_maps_to_depth_one() {
        let camera = Camera::default();
        let p = camera.look_from + (camera.look_at - camera.look_from).normalize() * camera.far;
        let s = Viewport::new(4, 3).to_screen(transform_point(&camera.view_projection(), p));
        assert!((s.z - 1.0).abs() < 1e-5);
    }

    proptest! {
        #[test]
        fn a_point_along_the_pixel_direction_projects_back_to_that_pixel(
            sx in 0.0f32..640.0, sy in 0.0f32..480.0, distance in 0.5f32..50.0,
        ) {
            let camera = Camera { look_from: Vec3::new(1.0, 2.0, 3.0), ..Camera::default() };
            let vp = Viewport::new(640, 480);
            let p = camera.look_from + camera.direction_through(vp, Vec2::new(sx, sy)) * distance;
            let s = vp.to_screen(transform_point(&camera.view_projection(), p));
            prop_assert!((s.x - sx).abs() < 1e-2 && (s.y - sy).abs() < 1e-2, "{s} vs ({sx}, {sy})");
        }

        #[test]
        fn a_framing_camera_sees_every_corner_of_the_box_inside_the_image_and_depth_range(
            sx in 0.1f32..10.0, sy in 0.1f32..10.0, sz in 0.1f32..10.0,
            dx in -1.0f32..1.0, dy in -0.9f32..0.9, vfov in 10.0f32..90.0, aspect in 0.5f32..2.5,
        ) {
            let bounds = crate::mesh::Bounds { min: Vec3::new(-1.0, 2.0, 3.0), max: Vec3::new(-1.0 + sx, 2.0 + sy, 3.0 + sz) };
            let camera = Camera::framing(bounds, Vec3::new(dx, dy, 1.0), vfov, aspect);
            for k in 0..8 {
                let corner = Vec3::select(glam::BVec3::new(k & 1 != 0, k & 2 != 0, k & 4 != 0), bounds.max, bounds.min);
                let ndc = transform_point(&camera.view_projection(), corner);
                prop_assert!(ndc.abs().max_element() <= 1.0 + 1e-4, "corner {corner} at NDC {ndc}");
            }
        }

        #[test]
        fn transformed_normals_stay_perpendicular_to_transformed_tangents(
            sx in 0.2f32..5.0, sy in 0.2f32..5.0, sz in 0.2f32..5.0, angle in 0.0f32..6.3,
            theta in 0.1f32..3.0, phi in 0.0f32..6.3,
        ) {
            let m = Mat4::from_rotation_y(angle) * Mat4::from_scale(Vec3::new(sx, sy, sz));
            let n = Vec3::new(theta.sin() * phi.cos(), theta.cos(), theta.sin() * phi.sin());
            let t = n.any_orthonormal_vector();
            let n2 = transform_normal(&m, n);
            let t2 = transform_vector(&m, t).normalize();
            prop_assert!(n2.dot(t2).abs() < 1e-4);
        }
    }
}
