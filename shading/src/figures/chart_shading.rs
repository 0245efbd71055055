//! Chart: how wrong and how fast are flat, Gouraud and Phong shading of a
//! tessellated sphere (section 5.2, Figs. 5.12, 5.14, 5.16).
//!
//! For each method and each tessellation it renders the same lit sphere and
//! measures the image error against the *exact* image of the analytic
//! sphere, against the time per frame.
//!
//! - **Meshes:** the icosphere at levels 0 to 6, 20 to 81 920 triangles,
//!   with its exact vertex normals, turned by a fixed rotation so that its
//!   symmetry axes do not line up with the view or the light.
//! - **Scene:** the unit sphere seen from (0, 0, 4), 32° field of view,
//!   256 × 256 pixels, so that the sphere covers about 64% of the image;
//!   one white directional light from the upper left front, white ambient
//!   light, and a white material `K_a = 0.1, K_d = 0.6, K_s = 0.4, n = 30`
//!   with Phong's lighting model (5.7), (5.12), so there is a highlight to lose.
//! - **Exact image:** at each pixel centre `(i + 0.5, j + 0.5)` the ray
//!   [`Camera::direction_through`] from the eye meets the true sphere, and
//!   the same [`Scene::illuminate`] lights the hit point with its true
//!   normal. The ray and the rasterizer use the same camera and the same
//!   pixel centres; the example checks that the covered pixels of the
//!   finest mesh and of the exact sphere have the same centroid to within a
//!   hundredth of a pixel (a half-pixel shift would show as 0.5; they agree
//!   exactly), and Phong shading's error inside the finest mesh, 4e-5,
//!   could not be that small if either image were shifted.
//! - **Error:** the RMSE of the linear RGB values over *all* 256² pixels and
//!   all three channels, background included, so that a silhouette that
//!   misses the true circle counts (the mesh's vertices lie on the sphere,
//!   so its outline lies inside the circle: a ring of background where the
//!   sphere should be). The RMSE over only the pixels that both the mesh and
//!   the true sphere cover, where the shading alone differs, is written
//!   beside it.
//! - **Time:** the median of 31 frames (clear and render), on all cores, in
//!   the build you run (use `--release`).
//!
//! What to look for (errors are deterministic; times were measured on a
//! shared 2-core machine under load and move by up to 2x between runs):
//!
//! - *Per frame, at the same mesh,* flat and Gouraud cost about the same
//!   (0.16 ms at 20 triangles), and Phong shading about 0.7-1.5 ms more: one
//!   evaluation of the lighting model for each of the 42 000 covered pixels.
//! - *Where only the shading differs* ("inside" series), each refinement
//!   (4x the triangles) divides flat shading's error by 2; Gouraud's by
//!   about 2 while its triangles are larger than the highlight, then by 4;
//!   Phong shading's by 3 to 4 from the start, from a far lower start:
//!   Phong at 320 triangles (0.0076) is as close as Gouraud at about 2 500
//!   (0.0131 at 1 280, 0.0035 at 5 120). Gouraud reaches errors down to
//!   about 3e-3 fastest; below about 2e-3 Phong shading does (6e-4 at 5 120
//!   triangles in 1.7-3.5 ms, where Gouraud needs 20 480 triangles and
//!   4-5 ms for 9e-4). Flat shading costs what Gouraud costs for a larger
//!   error at every mesh; where a run puts it on the Pareto front (the
//!   caption's measured sentence), it is by the timing noise between two
//!   equal costs.
//! - *Over all pixels* the polygon's outline, the same for all three
//!   methods, dominates every error below about 0.01: at 5 120 and 20 480
//!   triangles Gouraud and Phong have nearly the same all-pixel error
//!   (0.0092 / 0.0087, 0.0048 / 0.0047), so the cheaper Gouraud gets there
//!   first. Only at 81 920 triangles, when no pixel centre falls between the
//!   outline and the true circle any more, does Phong's 3e-5 pull away from
//!   Gouraud's 2e-4. Phong shading smooths the inside of the silhouette,
//!   never the silhouette itself: that takes triangles.
//! - The exact image, one ray per pixel, costs about 5 ms on one thread
//!   (printed, not charted): for one analytic sphere a ray per pixel is
//!   exact and no slower than a fine mesh.
//!
//! `cargo run --release -p shading --example chart_shading` writes
//! `out/shading/chart_shading.svg`, `out/shading/chart_shading.csv`
//! (columns `method,param,error,seconds`: `param` is the triangle count,
//! `error` the RMSE over all pixels, `seconds` per frame) and
//! `out/shading/chart_shading_inside.csv` (the same, with the RMSE over the
//! pixels both cover).

use crate::camera::{Camera, Viewport};
use crate::raster::FrameBuffer;
use crate::shade::{self, Scene, ShadingMode};
use crate::sphere::icosphere;
use glam::{Mat4, Vec3};
use lighting::chart::{Measurement, describe_pareto_front, plot_error_vs_seconds, write_csv};
use lighting::figure::{Figure, FigureOutput};
use lighting::{Color, Light, LightingModel, Material};
use std::error::Error;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "shading",
    name: "chart_shading",
    label: "Chart 5.2.1",
    caption: "Image RMSE against the exact analytic sphere against time per \
    frame, for flat, Gouraud and Phong shading of icospheres of 20 to 81 920 triangles (point \
    labels), 256 x 256, log-log; over all pixels, and (\"inside\") over the pixels both cover. \
    Phong shading costs more per frame but is the only one to reach the smallest shading \
    errors; over all pixels the polygonal silhouette, the same for all three, dominates until \
    the finest mesh.",
    render,
};

/// Image width and height in pixels.
const SIZE: u32 = 256;
/// Icosphere levels: 20·4^level triangles.
const LEVELS: std::ops::RangeInclusive<u32> = 0..=6;
/// Frames timed per point; the median is reported.
const FRAMES: usize = 31;

/// The camera: the unit sphere fills about 90% of the image height.
fn camera() -> Camera {
    Camera {
        look_from: Vec3::new(0.0, 0.0, 4.0),
        vfov: 32.0,
        aspect: 1.0,
        near: 1.0,
        far: 10.0,
        ..Camera::default()
    }
}

/// The material: white, with a highlight.
fn material() -> Material {
    Material {
        color: Color::ONE,
        k_a: 0.1,
        k_d: 0.6,
        k_s: 0.4,
        shininess: 30.0,
        ..Material::default()
    }
}

/// The light: white, from the upper left front.
fn lights() -> [Light; 1] {
    [Light::Directional {
        to_light: Vec3::new(-1.0, 1.0, 1.5).normalize(),
        intensity: Color::ONE,
    }]
}

/// Where the unit sphere at the origin is first hit by the ray from `origin` along unit `direction`.
fn hit_unit_sphere(origin: Vec3, direction: Vec3) -> Option<Vec3> {
    // |o + t·d|² = 1: t² + 2(o·d)·t + |o|² − 1 = 0, the nearer root.
    let b = origin.dot(direction);
    let disc = b * b - (origin.length_squared() - 1.0);
    (disc >= 0.0).then(|| origin + (-b - disc.sqrt()) * direction)
}

/// The exact image, row by row from the top: one ray per pixel centre, the
/// true sphere, its true normal, the same lighting; `None` where the ray misses.
fn exact_image(scene: &Scene, camera: &Camera) -> Vec<Option<Color>> {
    let viewport = Viewport::new(SIZE, SIZE);
    (0..SIZE * SIZE)
        .map(|k| {
            let centre = Viewport::pixel_centre(k % SIZE, k / SIZE);
            let d = camera.direction_through(viewport, centre);
            hit_unit_sphere(camera.look_from, d).map(|p| scene.illuminate(p, p, camera.look_from))
        })
        .collect()
}

/// The RMSE of `image` against `exact` over all pixels, and over the pixels both cover.
///
/// A pixel is covered by the mesh when its depth is below 1 (the cleared
/// value), by the sphere when its ray hits; uncovered pixels are black.
fn rmse(image: &FrameBuffer<Color>, exact: &[Option<Color>]) -> (f64, f64) {
    let (mut all, mut inside, mut n_inside) = (0.0f64, 0.0f64, 0usize);
    for ((c, &depth), e) in image.pixels().iter().zip(image.depths()).zip(exact) {
        let d = (*c - e.unwrap_or(Color::ZERO)).as_dvec3().length_squared();
        all += d;
        if depth < 1.0 && e.is_some() {
            inside += d;
            n_inside += 1;
        }
    }
    let channels = 3.0;
    (
        (all / (channels * exact.len() as f64)).sqrt(),
        (inside / (channels * n_inside.max(1) as f64)).sqrt(),
    )
}

/// The centroid (in pixels) of the pixels for which `covered` holds.
fn centroid(covered: impl Iterator<Item = bool>) -> (f64, f64) {
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0.0);
    for (k, _) in covered.enumerate().filter(|(_, c)| *c) {
        sx += (k as u32 % SIZE) as f64 + 0.5;
        sy += (k as u32 / SIZE) as f64 + 0.5;
        n += 1.0;
    }
    (sx / n, sy / n)
}

/// The median time of [`FRAMES`] frames of `mode`, clearing and rendering into `target`.
fn seconds_per_frame(
    scene: &Scene,
    camera: &Camera,
    mode: ShadingMode,
    target: &mut FrameBuffer<Color>,
) -> f64 {
    let mut times: Vec<f64> = (0..FRAMES)
        .map(|_| {
            let start = Instant::now();
            target.clear(Color::ZERO);
            shade::render(scene, camera, mode, target);
            start.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[FRAMES / 2]
}

/// Writes the files into `out_dir` and returns their paths (SVG first).
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let camera = camera();
    let lights = lights();
    // A fixed turn, so that the icosphere's symmetry axes line up with neither the view nor the light.
    let turn = Mat4::from_rotation_y(0.3) * Mat4::from_rotation_x(0.2);
    let meshes: Vec<_> = LEVELS
        .map(|level| icosphere(level).transform(turn))
        .collect();
    let scene = |mesh| Scene {
        mesh,
        material: material(),
        model: LightingModel::Phong,
        ambient_light: Color::ONE,
        lights: &lights,
    };

    let start = Instant::now();
    let exact = exact_image(&scene(&meshes[0]), &camera);
    let exact_seconds = start.elapsed().as_secs_f64();

    // The rasterizer and the rays must agree on where the sphere is.
    let finest = meshes.last().expect("at least one level");
    let mut image = FrameBuffer::new(SIZE, SIZE, Color::ZERO);
    shade::render(&scene(finest), &camera, ShadingMode::Phong, &mut image);
    let (mx, my) = centroid(image.depths().iter().map(|&d| d < 1.0));
    let (ex, ey) = centroid(exact.iter().map(Option::is_some));
    if (mx - ex).abs() > 0.01 || (my - ey).abs() > 0.01 {
        return Err(format!(
            "the mesh ({mx:.3}, {my:.3}) and the exact sphere ({ex:.3}, {ey:.3}) are not centred alike"
        )
        .into());
    }

    let mut all_pixels = Vec::new();
    let mut inside_both = Vec::new();
    println!("method   triangles  RMSE(all)  RMSE(inside)  ms/frame");
    for mode in ShadingMode::ALL {
        for mesh in &meshes {
            let scene = scene(mesh);
            let seconds = seconds_per_frame(&scene, &camera, mode, &mut image);
            let (all, inside) = rmse(&image, &exact);
            let param = mesh.triangle_count().to_string();
            println!(
                "{:8} {:>9}  {all:9.5}  {inside:12.5}  {:8.3}",
                mode.name(),
                param,
                seconds * 1e3
            );
            all_pixels.push(Measurement::new(mode.name(), param.clone(), all, seconds));
            inside_both.push(Measurement::new(mode.name(), param, inside, seconds));
        }
    }
    println!(
        "(the exact image itself, one ray per pixel on one thread: {:.3} ms)",
        exact_seconds * 1e3
    );

    // The claim the chart rests on, checked: where only the shading differs,
    // Phong shading is closer than Gouraud, and Gouraud than flat, at every level.
    for level in 0..meshes.len() {
        let [flat, gouraud, phong] = [0, 1, 2].map(|m| inside_both[m * meshes.len() + level].error);
        if !(phong < gouraud && gouraud < flat) {
            return Err(format!(
                "level {level}: inside RMSE flat {flat}, Gouraud {gouraud}, Phong {phong} out of order"
            )
            .into());
        }
    }

    let svg = out_dir.join("chart_shading.svg");
    let csv = out_dir.join("chart_shading.csv");
    let csv_inside = out_dir.join("chart_shading_inside.csv");
    // One chart, both measures, each method's two series next to each other
    // in the legend: the inside-both series are named "…, inside".
    let chart_rows: Vec<Measurement> = ShadingMode::ALL
        .iter()
        .flat_map(|mode| {
            let all = all_pixels
                .iter()
                .filter(|m| m.method == mode.name())
                .cloned();
            let inside = inside_both
                .iter()
                .filter(|m| m.method == mode.name())
                .map(|m| Measurement {
                    method: format!("{}, inside", m.method),
                    ..m.clone()
                });
            all.chain(inside).collect::<Vec<_>>()
        })
        .collect();
    plot_error_vs_seconds(
        &svg,
        "Shading a sphere: RMSE against time per frame (labels: triangles)",
        "time per frame, 256 x 256 pixels",
        "RMSE against the exact sphere",
        &chart_rows,
    )?;
    write_csv(&csv, &all_pixels)?;
    write_csv(&csv_inside, &inside_both)?;
    Ok(FigureOutput {
        files: vec![svg, csv, csv_inside],
        measured: measured(&all_pixels, &inside_both, meshes.len()),
    })
}

/// The caption's numbers from this run: Phong's extra cost per frame, and
/// the Pareto front (the lower left edge of the chart), inside and over all pixels.
///
/// `all` and `inside` hold `levels` rows per method, in the order of
/// [`ShadingMode::ALL`].
fn measured(all: &[Measurement], inside: &[Measurement], levels: usize) -> String {
    let seconds = |mode: usize, level: usize| inside[mode * levels + level].seconds;
    let mut extra: Vec<f64> = (0..levels).map(|l| seconds(2, l) - seconds(1, l)).collect();
    extra.sort_by(f64::total_cmp);
    let last = levels - 1;
    let error = |rows: &[Measurement], mode: usize| rows[mode * levels + last].error;
    format!(
        "Measured: Phong shading costs {:.2} ms per frame more than Gouraud (median over the \
         meshes). The Pareto front, fastest first (method, triangles, RMSE), inside: {}; \
         over all pixels: {}. At {} triangles the all-pixel RMSE is {:.1e} for Gouraud and \
         {:.1e} for Phong.",
        extra[levels / 2] * 1e3,
        describe_pareto_front(inside),
        describe_pareto_front(all),
        all[last].param,
        error(all, 1),
        error(all, 2),
    )
}
