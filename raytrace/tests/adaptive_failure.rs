//! Where adaptive supersampling fails (section 5.3.4): a feature that its first three rays do not see.
//!
//! Adaptive supersampling traces three rays on a pixel's diagonal and
//! divides the pixel only where their colours differ. A feature smaller than
//! the gaps between those rays that none of them hits (a thin pole, a distant
//! sphere) leaves the three in agreement: the pixel is not divided, however
//! low the threshold and however many levels are allowed, and the feature
//! is lost. A regular grid whose rays are close enough finds it. The unit
//! test `sampling::tests::adaptive_sampling_misses_a_pole_that_its_first_three_rays_do_not_see`
//! shows this for a pole in a synthetic pixel; this test shows it through
//! the camera and the tracer, for a small sphere far away.

use glam::Vec3;
use lighting::Material;
use raytrace::camera::ViewingTransform;
use raytrace::sampling::Sampler;
use raytrace::sphere::Sphere;
use raytrace::tracer::{Object, TraceSettings, Tracer, World};
use shading::camera::Camera;

/// The image: 64 × 64 pixels, the default camera (eye at z = 5, 40° field of view).
const SIZE: u32 = 64;
/// The pixel the sphere is in.
const PIXEL: (u32, u32) = (40, 20);
/// Where in the pixel its centre is: right and high, off the diagonal
/// (1/6, 1/6), (1/2, 1/2), (5/6, 5/6) of adaptive sampling's first rays.
const OFFSET: (f32, f32) = (0.8, 0.2);
/// Its radius on the image, in pixels: 0.08, so it covers about 2% of the pixel.
const RADIUS_PIXELS: f32 = 0.08;
/// Its distance from the eye.
const DISTANCE: f32 = 50.0;

#[test]
fn adaptive_sampling_misses_a_distant_sphere_off_the_pixel_diagonal_that_regular_grids_find() {
    let camera = Camera::default();
    let view = ViewingTransform::new(&camera, SIZE, SIZE).unwrap();
    let (i, j) = PIXEL;
    let towards = view.primary_ray(i as f32 + OFFSET.0, j as f32 + OFFSET.1);
    // One pixel spans 2·tan(θ/2)/H radians near the image centre.
    let pixel_at_distance = DISTANCE * 2.0 * (0.5 * camera.vfov.to_radians()).tan() / SIZE as f32;
    let sphere = Sphere::new(
        towards.origin + DISTANCE * towards.direction,
        RADIUS_PIXELS * pixel_at_distance,
    );
    // White by ambient light alone, on a black background: a ray sees 1 or 0.
    let tracer = Tracer {
        world: World {
            objects: vec![Object {
                shape: Box::new(sphere),
                material: Material {
                    k_a: 1.0,
                    k_d: 0.0,
                    ..Material::default()
                },
                hook: None,
            }]
            .into(),
            lights: Vec::new(),
            ambient_light: Vec3::ONE,
            background: Vec3::ZERO,
        },
        settings: TraceSettings::default(),
    };
    let radiance = |x: f32, y: f32| tracer.ray_trace(&view.primary_ray(x, y), 1.0, 1);
    assert_eq!(
        radiance(i as f32 + OFFSET.0, j as f32 + OFFSET.1),
        Vec3::ONE
    );

    // Adaptive: the three rays agree on black, so the pixel is not divided.
    let adaptive = Sampler::Adaptive {
        threshold: 0.0,
        max_level: 3,
    }
    .sample_pixel(i, j, radiance);
    assert_eq!((adaptive.color, adaptive.rays), (Vec3::ZERO, 3));

    // Regular grids see it: 3 × 3 has a ray at (5/6, 1/6), 16 × 16 several.
    let ss3 = Sampler::SS3.sample_pixel(i, j, radiance);
    assert_eq!(ss3.color, Vec3::splat(1.0 / 9.0));
    let fine = Sampler::Regular { n: 16 }.sample_pixel(i, j, radiance);
    let coverage = fine.color.x;
    let expected = std::f32::consts::PI * RADIUS_PIXELS * RADIUS_PIXELS;
    assert!(
        coverage > 0.0 && (coverage - expected).abs() < 0.02,
        "16 x 16 covers {coverage}, the sphere {expected}"
    );
}
