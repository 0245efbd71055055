//! Chart 5.3.4: the shadow methods of section 5.3.3 (Eqs. (5.15)-(5.16)), error against time.
//!
//! The chapter lists three ways to decide `f_i(P)`, whether the point `P`
//! a pixel sees is lit by light `i`: the ray tracer's shadow rays (Fig.
//! 5.21), the shadow-polygon method and the z-buffer method. The last two
//! run on the rasterizer ([`shading::shadow`]); this chart puts all three
//! on one scene and measures each against the exact answer.
//!
//! - **Scene:** a floor 8 units square, a unit box standing on it and an
//!   icosphere (320 triangles, radius 0.6) floating beside it, one point
//!   light above and to the side; 256 × 256 pixels.
//! - **Exact answer:** for the point each pixel of the rasterizer's camera
//!   pass sees, a shadow ray through the SAH BVH (moved 10⁻⁴ off the
//!   surface, towards the light): `f = 1` if it reaches the light.
//! - **Error:** the mean over the covered pixels of `|f − f_exact|`: the
//!   fraction of pixels whose shadow is wrong, for the methods that answer
//!   0 or 1.
//! - **Methods:** `ray_tracer` (primary rays and shadow rays through the
//!   BVH, its build included: its error is where its primary rays and the
//!   rasterizer's pixels see different surfaces, at silhouettes);
//!   `shadow_map` (nearest texel, slope-scaled bias, resolution 64 to 2048;
//!   labelled by resolution), `shadow_map_pcf` (the same with 3 × 3
//!   percentage-closer filtering); two failures at 1024²: `map_no_bias`
//!   (acne) and `map_bias_1.5` (a constant bias of 1.5, more than the box is thick: peter-panning);
//!   `volume_z_pass`, `volume_z_fail` (shadow volumes of the box and the
//!   sphere, closed by caps).
//! - **Time:** the fastest of 5 runs, on all cores, of everything a method
//!   needs for the shadow factors of the image: the camera pass for the
//!   rasterizer's methods (the visible points and the depths), then the
//!   light's pass and the look-ups, or the volumes and their counting.
//!
//! `cargo run --release -p raytrace --example chart_shadows` writes
//! `out/raytrace/chart_shadows.svg` and `.csv` (`method,param,error,seconds`;
//! seconds per image) and `chart_shadows.png`: the floor lit by `f`, left
//! to right and top to bottom: exact, shadow map 128² nearest, shadow map
//! 128² PCF, no bias (acne), bias 1.5 (peter-panning), shadow volume z-fail.

use crate::accel::bvh::Bvh;
use crate::accel::{Accelerator, Stats};
use crate::camera::ViewingTransform;
use crate::ray::Ray;
use crate::triangle::Triangle;
use glam::{Mat4, Vec3};
use lighting::chart::{Measurement, plot_error_vs_seconds, write_csv};
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{LinearImage, grid, write_png};
use rayon::prelude::*;
use shading::camera::Camera;
use shading::mesh::Mesh;
use shading::raster::FrameBuffer;
use shading::shadow::{
    Bias, Counting, Filter, ShadowMap, ShadowVolume, Silhouette, SurfacePoint, view_surfaces,
};
use std::error::Error;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "chart_shadows",
    label: "Chart 5.3.4",
    caption: "Shadows three ways (section 5.3.3): the error of the shadow factor f(P) of \
    Eq. (5.16) against the time per image for shadow maps (z-buffer method) by resolution, with \
    and without PCF, their two bias failures, shadow volumes (shadow-polygon method) counted \
    z-pass and z-fail, and the ray tracer's shadow rays. The image: exact, map 128² nearest, \
    map 128² PCF, no bias (acne), bias 1.5 (peter-panning), volume z-fail.",
    render,
};

/// Image width and height.
pub const SIZE: u32 = 256;
/// The point light.
pub const LIGHT: Vec3 = Vec3::new(3.0, 5.0, -3.0);
/// How far the volumes are drawn out: beyond the floor, inside the far plane.
pub const VOLUME_LENGTH: f32 = 30.0;
/// The slope-scaled bias of the working shadow maps.
pub const SLOPE_SCALED: Bias = Bias::SlopeScaled {
    constant: 0.0,
    slope: 1.5,
};

/// The floor, and the occluders (the box and the sphere) as one closed mesh with shared vertices.
pub fn scene() -> (Mesh, Mesh) {
    let mut floor = Mesh::from_triangles(
        vec![
            Vec3::new(-4.0, 0.0, -4.0),
            Vec3::new(-4.0, 0.0, 4.0),
            Vec3::new(4.0, 0.0, 4.0),
            Vec3::new(4.0, 0.0, -4.0),
        ],
        vec![[0, 1, 2], [0, 2, 3]],
    );
    let mut occluders = Mesh::axis_box(Vec3::new(-0.5, 0.0, -0.5), Vec3::new(0.5, 1.0, 0.5));
    let sphere = shading::sphere::icosphere(2).transform(
        Mat4::from_translation(Vec3::new(-1.2, 1.4, 1.0)) * Mat4::from_scale(Vec3::splat(0.6)),
    );
    occluders.append(&sphere);
    floor.append(&occluders);
    (floor, occluders)
}

/// The camera, looking down at the floor.
pub fn camera() -> Camera {
    Camera {
        look_from: Vec3::new(-2.0, 6.0, 7.0),
        look_at: Vec3::new(-1.0, 0.0, -0.5),
        vup: Vec3::Y,
        vfov: 55.0,
        aspect: 1.0,
        near: 0.1,
        far: 100.0,
    }
}

/// The light's camera for the shadow maps: from the light, towards the occluders, wide enough for their shadows.
pub fn light_camera() -> Camera {
    Camera {
        look_from: LIGHT,
        look_at: Vec3::new(-1.5, 0.0, 1.5),
        vup: Vec3::Y,
        vfov: 70.0,
        aspect: 1.0,
        near: 1.0,
        far: 30.0,
    }
}

fn triangles_of(mesh: &Mesh) -> Vec<Triangle> {
    (0..mesh.triangle_count())
        .map(|t| {
            let [a, b, c] = mesh.triangle_positions(t);
            Triangle::new(a, b, c)
        })
        .collect()
}

/// Whether the shadow ray from the surface point `p` reaches the light.
fn sees_light(bvh: &Bvh, p: Vec3, normal: Vec3) -> f32 {
    let to_light = LIGHT - p;
    let side = if normal.dot(to_light) < 0.0 {
        -normal
    } else {
        normal
    };
    let distance = to_light.length();
    let ray = Ray::new(p + 1e-4 * side, to_light / distance);
    let blocked = bvh.any_hit(&ray, 0.0, distance, &mut Stats::default());
    if blocked { 0.0 } else { 1.0 }
}

/// The shadow factors of a rasterizer's method: one per pixel, `None` where no surface is seen.
type Factors = Vec<Option<f32>>;

fn map_factors(
    mesh: &Mesh,
    view: &FrameBuffer<Option<SurfacePoint>>,
    resolution: u32,
    bias: Bias,
    filter: Filter,
) -> Factors {
    let map = ShadowMap::render(mesh, &light_camera(), resolution);
    view.pixels()
        .par_iter()
        .map(|p| p.map(|p| map.lit(p.position, p.normal, bias, filter)))
        .collect()
}

fn volume_factors(
    occluders: &Mesh,
    view: &FrameBuffer<Option<SurfacePoint>>,
    counting: Counting,
) -> Factors {
    let volume = ShadowVolume::new(occluders, LIGHT, VOLUME_LENGTH, Silhouette::WithBoundary);
    let stencil = volume.stencil(&camera(), view, counting);
    view.pixels()
        .iter()
        .zip(stencil)
        .map(|(p, count)| p.map(|_| if count == 0 { 1.0 } else { 0.0 }))
        .collect()
}

/// The ray tracer's factors: a primary ray per pixel centre, a shadow ray from its hit.
fn traced_factors(all: &Mesh) -> Factors {
    let triangles = triangles_of(all);
    let bvh = Bvh::sah(&triangles);
    let view = ViewingTransform::new(&camera(), SIZE, SIZE).expect("a valid camera");
    (0..SIZE * SIZE)
        .into_par_iter()
        .map(|k| {
            let ray = view.pixel_centre_ray(k % SIZE, k / SIZE);
            let hit = bvh.closest_hit(&ray, 0.0, f32::INFINITY, &mut Stats::default())?;
            let triangle = &triangles[hit.primitive as usize];
            let normal = triangle.normal().unwrap_or(Vec3::Y);
            Some(sees_light(&bvh, ray.at(hit.t), normal))
        })
        .collect()
}

/// The mean of `|f − f_exact|` over the pixels both see.
fn error(factors: &Factors, exact: &Factors) -> f64 {
    let (mut sum, mut n) = (0.0, 0usize);
    for (f, e) in factors.iter().zip(exact) {
        if let (Some(f), Some(e)) = (f, e) {
            sum += f64::from((f - e).abs());
            n += 1;
        }
    }
    sum / n.max(1) as f64
}

/// The fastest of 5 runs of `work`, and its last result.
fn timed<T>(mut work: impl FnMut() -> T) -> (T, f64) {
    let mut best = f64::INFINITY;
    let mut result = None;
    for _ in 0..5 {
        let start = Instant::now();
        result = Some(work());
        best = best.min(start.elapsed().as_secs_f64());
    }
    (result.expect("three runs"), best)
}

/// The floor and objects lit by the factors: grey `0.15 + 0.85·f·max(N·L, 0)`, black background.
fn picture(view: &FrameBuffer<Option<SurfacePoint>>, factors: &Factors) -> LinearImage {
    let mut image = LinearImage::new(SIZE, SIZE);
    for (k, (p, f)) in view.pixels().iter().zip(factors).enumerate() {
        if let (Some(p), Some(f)) = (p, f) {
            let lambert = p.normal.dot((LIGHT - p.position).normalize()).max(0.0);
            let v = 0.15 + 0.85 * f * lambert;
            image.put_pixel(k as u32 % SIZE, k as u32 / SIZE, image::Rgb([v, v, v]));
        }
    }
    image
}

/// Renders the chart, its CSV and the picture of six methods into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let (all, occluders) = scene();
    let cam = camera();
    let view = view_surfaces(&all, &cam, SIZE, SIZE);
    let bvh = Bvh::sah(&triangles_of(&all));
    let exact: Factors = view
        .pixels()
        .par_iter()
        .map(|p| p.map(|p| sees_light(&bvh, p.position, p.normal)))
        .collect();

    let mut rows = Vec::new();
    let mut pictures = vec![picture(&view, &exact)];
    let (traced, seconds) = timed(|| traced_factors(&all));
    rows.push(Measurement::new(
        "ray_tracer",
        "",
        error(&traced, &exact),
        seconds,
    ));
    for (method, filter) in [
        ("shadow_map", Filter::Nearest),
        ("shadow_map_pcf", Filter::Pcf { radius: 1 }),
    ] {
        for resolution in [64, 128, 256, 512, 1024, 2048] {
            let (factors, seconds) = timed(|| {
                let view = view_surfaces(&all, &cam, SIZE, SIZE);
                map_factors(&all, &view, resolution, SLOPE_SCALED, filter)
            });
            if resolution == 128 {
                pictures.push(picture(&view, &factors));
            }
            rows.push(Measurement::new(
                method,
                resolution.to_string(),
                error(&factors, &exact),
                seconds,
            ));
        }
    }
    for (method, bias) in [
        ("map_no_bias", Bias::Constant(0.0)),
        ("map_bias_1.5", Bias::Constant(1.5)),
    ] {
        let (factors, seconds) = timed(|| {
            let view = view_surfaces(&all, &cam, SIZE, SIZE);
            map_factors(&all, &view, 1024, bias, Filter::Nearest)
        });
        pictures.push(picture(&view, &factors));
        rows.push(Measurement::new(
            method,
            "1024",
            error(&factors, &exact),
            seconds,
        ));
    }
    for (method, counting) in [
        ("volume_z_pass", Counting::ZPass),
        ("volume_z_fail", Counting::ZFail),
    ] {
        let (factors, seconds) = timed(|| {
            let view = view_surfaces(&all, &cam, SIZE, SIZE);
            volume_factors(&occluders, &view, counting)
        });
        if counting == Counting::ZFail {
            pictures.push(picture(&view, &factors));
        }
        rows.push(Measurement::new(
            method,
            "",
            error(&factors, &exact),
            seconds,
        ));
    }

    let csv = out_dir.join("chart_shadows.csv");
    let svg = out_dir.join("chart_shadows.svg");
    let png = out_dir.join("chart_shadows.png");
    write_csv(&csv, &rows)?;
    plot_error_vs_seconds(
        &svg,
        "Shadows (5.3.3): shadow maps, shadow volumes, shadow rays",
        "seconds per 256² image (2 cores, shared)",
        "mean |f - f_exact| per pixel",
        &rows,
    )?;
    write_png(&grid(&pictures, 3, 4, [1.0, 1.0, 1.0]), &png)?;
    let find = |method: &str, param: &str| {
        rows.iter()
            .find(|r| r.method == method && r.param == param)
            .map_or(f64::NAN, |r| r.error)
    };
    let measured = format!(
        "Fraction of pixels wrong: shadow map 64² {:.4}, 2048² {:.4}; PCF 64² {:.4}; no bias {:.3}; \
         bias 1.5 {:.3}; volumes z-pass {:.4}, z-fail {:.4}; ray tracer {:.4}.",
        find("shadow_map", "64"),
        find("shadow_map", "2048"),
        find("shadow_map_pcf", "64"),
        find("map_no_bias", "1024"),
        find("map_bias_1.5", "1024"),
        find("volume_z_pass", ""),
        find("volume_z_fail", ""),
        find("ray_tracer", ""),
    );
    Ok(FigureOutput {
        files: vec![svg, csv, png],
        measured,
    })
}
