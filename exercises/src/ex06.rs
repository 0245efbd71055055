//! # Exercise 6: the principle of ray tracing
//!
//! **The question** (习题 6). Explain in a few sentences how ray tracing
//! works, and show it with the smallest program that does: a ray caster
//! ([`ray_cast`], with [`nearest_hit`]) that draws the same image as the
//! section's tracer when the tracer's further rays are switched off.
//!
//! **The answer.**
// ANSWER: ex06
//! Ray tracing turns the projection of rasterisation around:
//! instead of sending each object to the pixels it covers, it sends each
//! pixel into the scene and asks which object it sees. Its first step, *ray
//! casting*, is the whole idea in three lines per pixel, and
//! [`ray_cast`] is it, in about 30 lines:
//!
//! 1. *A ray from the eye through the pixel*: `P(t) = E + t·D` with
//!    `D = normalize(w + s·R + t·U)` for the pixel centre
//!    ([`ViewingTransform::pixel_centre_ray`]).
//! 2. *The nearest hit*: intersect the ray with every object and keep the
//!    smallest `t > 0` ([`nearest_hit`]); no hit means the background.
//! 3. *Shade it with the local model* (5.13) at the hit point, with the
//!    normal turned towards the eye: `I = Ka·Ia·C + Σ I_i·(Kd·C·(N·L_i) +
//!    Ks·(N·H_i)^n)`.
//!
//! Whitted's ray tracing ([`raytrace::tracer`]) adds the *further* rays at
//! step 3: a shadow ray to each light, which decides `f_i` in (5.15), and
//! the reflected and transmitted rays, traced by the same three steps
//! recursively and added with the weights ks and kt (5.14). With those
//! switched off (depth 1, no shadow rays) it is this caster: the tests check
//! that the two images are the same, pixel for pixel.
//!
//! The cost is plain from the loop: `W·H` rays, each tested against all `m`
//! objects, `W·H·m` intersection tests (here 160·120·3 = 57,600); a tracer
//! adds one shadow ray per light and hit and a binary tree of secondary rays
//! per pixel, which is why section 5.3.5 speeds up the nearest-hit search.
// ANSWER_END: ex06
//!
//! ## Activity
//!
//! - Run `cargo test -p exercises ex06` and look at
//!   `out/exercises/ex06_ray_caster.png`.
//! - Add a shadow ray to [`ray_cast`]: for each light, skip its terms when
//!   [`nearest_hit`] finds something between the point and the light. Which
//!   test now fails, and what do you have to change in the tracer's
//!   settings to make it pass again?
//! - Make [`nearest_hit`] return the *first* hit in the list instead of the
//!   nearest. What goes wrong where the spheres overlap on the image?
//!
//! ## See also
//!
//! - [`raytrace::tracer::Tracer::ray_trace`]: the whole recursion.
//! - [`raytrace::camera`]: the viewing transform and the primary rays.
//! - [`lighting::local`]: the local model.
//! - [Exercise 1](crate::ex01): what the further rays add.

use glam::Vec3;
use lighting::local::{ShadingPoint, local_illumination};
use lighting::output::LinearImage;
use lighting::{Color, Light, LightingModel, Material};
use raytrace::camera::ViewingTransform;
use raytrace::sphere::Sphere;
use raytrace::{Hit, Intersect, Ray};
use shading::camera::Camera;

/// A sphere and what it is made of.
pub type Ball = (Sphere, Material);

/// Hits closer than this along a ray are ignored (a ray does not start inside its own surface): the tracer's own.
pub use raytrace::offset::RAY_EPSILON;

/// The nearest hit of `ray` with `t > RAY_EPSILON` among `balls`, and the index of the ball hit.
pub fn nearest_hit(ray: &Ray, balls: &[Ball]) -> Option<(Hit, usize)> {
    // ANSWER: ex06
    balls
        .iter()
        .enumerate()
        .filter_map(|(k, (sphere, _))| {
            sphere
                .intersect(ray, RAY_EPSILON, f32::INFINITY)
                .map(|h| (h, k))
        })
        .min_by(|a, b| a.0.t.total_cmp(&b.0.t))
    // ANSWER_END: ex06
}

/// Ray casting: one ray through each pixel centre, the nearest hit shaded by the local model (5.13), no shadows.
///
/// `view` gives the image size and the primary rays; `ambient_light` is I_a;
/// a ray that hits nothing takes `background`.
// ANCHOR: ray_cast
pub fn ray_cast(
    view: &ViewingTransform,
    balls: &[Ball],
    lights: &[Light],
    ambient_light: Color,
    background: Color,
) -> LinearImage {
    // ANSWER: ex06
    LinearImage::from_fn(view.width, view.height, |i, j| {
        // 1. A ray from the eye through the pixel.
        let ray = view.pixel_centre_ray(i, j);
        // 2. The nearest surface it meets.
        let Some((hit, k)) = nearest_hit(&ray, balls) else {
            return image::Rgb(background.to_array());
        };
        // 3. Shade it with the local model, the normal turned towards the eye.
        let material = &balls[k].1;
        let normal = if hit.normal.dot(ray.direction) < 0.0 {
            hit.normal
        } else {
            -hit.normal
        };
        let at = ShadingPoint {
            position: hit.point,
            normal,
            to_viewer: -ray.direction,
        };
        let i = local_illumination(
            LightingModel::BlinnPhong,
            material,
            material.color,
            ambient_light,
            lights,
            &at,
        );
        image::Rgb(i.to_array())
    })
    // ANSWER_END: ex06
}
// ANCHOR_END: ray_cast

/// The exercise's scene: a red sphere in front of a larger white one, one light, seen from `(0, 0, 6)`.
///
/// Returns the camera, the balls (the red one first) and the lights.
pub fn two_spheres() -> (Camera, Vec<Ball>, Vec<Light>) {
    let camera = Camera {
        look_from: Vec3::new(0.0, 0.0, 6.0),
        look_at: Vec3::ZERO,
        vup: Vec3::Y,
        vfov: 40.0,
        ..Camera::default()
    };
    let red = Material {
        color: Vec3::new(0.85, 0.2, 0.15),
        k_a: 0.1,
        k_d: 0.7,
        k_s: 0.5,
        shininess: 40.0,
        ..Material::default()
    };
    let white = Material {
        color: Vec3::splat(0.9),
        k_s: 0.0,
        ..red
    };
    let balls = vec![
        (Sphere::new(Vec3::new(0.0, 0.0, 1.0), 0.8), red),
        (Sphere::new(Vec3::new(0.9, 0.4, -1.5), 1.6), white),
        (Sphere::new(Vec3::new(-1.6, -0.9, -0.5), 0.6), white),
    ];
    let lights = vec![Light::Point {
        position: Vec3::new(-4.0, 5.0, 6.0),
        intensity: Vec3::splat(0.9),
    }];
    (camera, balls, lights)
}

#[cfg(test)]
mod tests {
    use super::*;
    use raytrace::tracer::{Object, TraceSettings, Tracer, World};

    const BACKGROUND: Color = Vec3::new(0.1, 0.1, 0.2);

    fn view() -> ViewingTransform {
        ViewingTransform::new(&two_spheres().0, 160, 120).unwrap()
    }

    /// The section's tracer on the same balls, lights and background, with `settings`.
    fn tracer(balls: &[Ball], lights: Vec<Light>, settings: TraceSettings) -> Tracer {
        Tracer {
            world: World {
                objects: balls
                    .iter()
                    .map(|&(sphere, material)| Object {
                        shape: Box::new(sphere),
                        material,
                        hook: None,
                    })
                    .collect(),
                lights,
                ambient_light: Vec3::ONE,
                background: BACKGROUND,
            },
            settings,
        }
    }

    #[test]
    fn a_ray_through_the_centre_pixel_hits_the_sphere_in_front() {
        let (_, balls, _) = two_spheres();
        let ray = view().pixel_centre_ray(80, 60);
        let (hit, k) = nearest_hit(&ray, &balls).expect("the centre sees a sphere");
        assert_eq!(k, 0, "the red sphere is in front");
        // It hits the near side, 6 − 1 − 0.8 = 4.2 away.
        assert!((hit.t - 4.2).abs() < 1e-3, "{}", hit.t);
    }

    #[test]
    fn a_pixel_that_sees_nothing_takes_the_background() {
        let (_, balls, lights) = two_spheres();
        let image = ray_cast(&view(), &balls, &lights, Vec3::ONE, BACKGROUND);
        assert_eq!(image.get_pixel(0, 0).0, BACKGROUND.to_array());
        assert_eq!(image.get_pixel(159, 119).0, BACKGROUND.to_array());
        assert_ne!(image.get_pixel(80, 60).0, BACKGROUND.to_array());
    }

    #[test]
    fn the_minimal_caster_equals_the_tracer_at_depth_one_without_shadows() {
        let (_, balls, lights) = two_spheres();
        let view = view();
        let image = ray_cast(&view, &balls, &lights, Vec3::ONE, BACKGROUND);
        let _ = lighting::output::write_png(
            &image,
            &lighting::output::out_dir("exercises")
                .expect("out/ of the workspace")
                .join("ex06_ray_caster.png"),
        );
        let tracer = tracer(
            &balls,
            lights,
            TraceSettings {
                max_depth: 1,
                // An empty shadow interval (ε < t < distance − ε): no shadow rays block.
                shadow_epsilon: f32::MAX,
                ray_epsilon: RAY_EPSILON,
                ..TraceSettings::default()
            },
        );
        for (i, j, p) in image.enumerate_pixels() {
            let traced = tracer.ray_trace(&view.pixel_centre_ray(i, j), 1.0, 1);
            let d = (Vec3::from_array(p.0) - traced).abs().max_element();
            assert!(d <= 1e-6, "pixel ({i}, {j}): {:?} vs {traced}", p.0);
        }
    }

    #[test]
    fn with_shadow_rays_the_tracer_darkens_what_the_caster_lights() {
        // The red sphere shadows the big white one: the further rays matter.
        let (_, balls, lights) = two_spheres();
        let view = view();
        let image = ray_cast(&view, &balls, &lights, Vec3::ONE, BACKGROUND);
        let tracer = tracer(
            &balls,
            lights,
            TraceSettings {
                max_depth: 1,
                ..TraceSettings::default()
            },
        );
        let mut darker = 0;
        for (i, j, p) in image.enumerate_pixels() {
            let traced = tracer.ray_trace(&view.pixel_centre_ray(i, j), 1.0, 1);
            assert!(traced.cmple(Vec3::from_array(p.0) + 1e-6).all());
            darker += usize::from(traced.x < p.0[0] - 1e-3);
        }
        assert!(darker > 100, "{darker} pixels in shadow");
    }
}
