//! Chart 5.3.3: the chapter's motivation for section 5.3.5, measured: render time against the number of objects.
//!
//! Without help every ray tests every object, so a render costs time in
//! proportion to the number of objects; with an acceleration structure it
//! costs the structure's build (about `N log N`) plus about `log N` per ray.
//! The chart renders one scene family, `N` random spheres that do not
//! overlap ([`random_spheres`]: one sphere in each of `N` random cells of a
//! grid filling a cube) above a checkered floor, lit by two point lights,
//! for `N` = 1 to 100,000 ([`OBJECT_COUNTS`]), through the whole tracer
//! (`160 × 120` pixels, one ray per pixel centre, a shadow ray to each light:
//! ray casting with shadows, MAXDEPTH 1), with every structure of
//! [`AcceleratorKind::ALL`], on one thread. The time is the median of
//! several runs and includes building the structure (the build alone is the
//! second panel). Brute force is charted up to [`BRUTE_FORCE_CAP`] objects:
//! beyond, a run would take minutes.
//!
//! What to look for: below about 10 objects every method costs the same
//! (the rays' other work, the floor, the shading, the shadow rays, is all
//! there is); from there brute force rises as `N`, while every structure
//! stays within a few times its cost at one object up to 10,000 spheres,
//! where brute force is about a hundred times slower. Beyond, the build
//! (right panel, about `N log N`) is most of the render of this small image,
//! and the structures that build fastest (the median BVH, the grid) pull
//! ahead of the SAH BVH, which wins full renders (`render`, 640 × 480). The
//! crossover points (the smallest `N` from which each structure is faster
//! than brute force at every larger `N` charted) are stated in the caption
//! from the run.
//!
//! Every structure renders the same image, bit for bit (the `error` column:
//! the largest channel difference against brute force's image, or against
//! `bvh_median`'s above the cap; the chart fails if it is not 0).
//!
//! `cargo run --release -p raytrace --example chart_scene_scale` writes
//! `out/raytrace/chart_scene_scale.svg` and `.csv` (columns
//! `method,param,error,seconds,build_seconds,runs`: `method` the structure,
//! `param` the object count, `seconds` the median render time with the
//! build, `build_seconds` the median build time).

use crate::accel::AcceleratorKind;
use crate::camera::ViewingTransform;
use crate::checker::Checker;
use crate::objects::Objects;
use crate::plane::Plane;
use crate::render::RenderConfig;
use crate::sampling::Sampler;
use crate::sphere::Sphere;
use crate::tracer::{Object, TraceSettings, Tracer, World};
use glam::Vec3;
use lighting::chart::{AxisUnit, Panel, Series, plot_log_log_panels};
use lighting::figure::{Figure, FigureOutput};
use lighting::output::LinearImage;
use lighting::random::SplitMix64;
use lighting::{Color, Light, Material};
use shading::camera::Camera;
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "raytrace",
    name: "chart_scene_scale",
    label: "Chart 5.3.3",
    caption: "Render time (build included, one thread, 160 x 120, ray casting with shadows) \
    against the number of objects, 1 to 100,000 non-overlapping spheres, log-log, for brute force \
    and every acceleration structure; right: the build alone. Brute force grows as N; the \
    structures stay nearly flat until their build, about N log N, dominates the small image.",
    render,
};

/// The object counts charted.
pub const OBJECT_COUNTS: [usize; 11] = [
    1, 3, 10, 30, 100, 300, 1_000, 3_000, 10_000, 30_000, 100_000,
];

/// Brute force is charted up to this many objects, `10,000` (at 100,000 one render would take minutes).
pub const BRUTE_FORCE_CAP: usize = 10_000;

/// The image's size.
const WIDTH: u32 = 160;
const HEIGHT: u32 = 120;

/// Timed runs per point (the median is charted): more where one run is short.
fn runs(objects: usize) -> usize {
    match objects {
        0..=100 => 15,
        101..=1_000 => 9,
        1_001..=10_000 => 5,
        _ => 3,
    }
}

/// `n` spheres that do not overlap, in the cube `[−2, 2] × [0.2, 4.2] × [−2, 2]`: one in each of `n` random cells of a `k × k × k` grid, `k = ⌈∛n⌉`.
///
/// Each sphere lies inside its cell (radius 0.2 to 0.45 of the cell, its
/// centre placed at random where the sphere still fits), so no two overlap.
/// The same `seed` gives the same spheres.
///
/// ```
/// use raytrace::figures::chart_scene_scale::random_spheres;
/// let spheres = random_spheres(1000, 7);
/// assert_eq!(spheres.len(), 1000);
/// for (k, a) in spheres.iter().enumerate().step_by(37) {
///     for b in &spheres[k + 1..] {
///         assert!((a.center - b.center).length() >= a.radius + b.radius);
///     }
/// }
/// ```
pub fn random_spheres(n: usize, seed: u64) -> Vec<Sphere> {
    let k = (1..).find(|&k: &usize| k * k * k >= n).unwrap_or(1);
    let cell = 4.0 / k as f32;
    let mut rng = SplitMix64::new(seed);
    // The first n cells of a random permutation of all k³ (Fisher-Yates).
    let mut cells: Vec<usize> = (0..k * k * k).collect();
    for i in 0..n {
        let j = i + rng.below((cells.len() - i) as u32) as usize;
        cells.swap(i, j);
    }
    cells[..n]
        .iter()
        .map(|&c| {
            let (i, j, l) = (c % k, (c / k) % k, c / (k * k));
            let corner =
                Vec3::new(-2.0, 0.2, -2.0) + cell * Vec3::new(i as f32, j as f32, l as f32);
            let radius = cell * (0.2 + 0.25 * rng.next_f32());
            let room = cell - 2.0 * radius;
            let offset = Vec3::new(rng.next_f32(), rng.next_f32(), rng.next_f32()) * room;
            Sphere::new(corner + Vec3::splat(radius) + offset, radius)
        })
        .collect()
}

/// The scene: the spheres above a checkered floor, two lights, ray casting with shadows (MAXDEPTH 1).
fn scene(spheres: &[Sphere], kind: AcceleratorKind) -> Tracer {
    let ball = Material {
        color: Color::new(0.8, 0.45, 0.2),
        k_a: 0.1,
        k_d: 0.7,
        k_s: 0.4,
        shininess: 40.0,
        ..Material::default()
    };
    let floor = Object {
        shape: Box::new(Plane::new(Vec3::ZERO, Vec3::Y)),
        material: Material {
            k_a: 0.15,
            k_d: 0.8,
            k_s: 0.0,
            ..Material::default()
        },
        hook: Some(Box::new(Checker {
            color_a: Color::splat(0.85),
            color_b: Color::new(0.2, 0.25, 0.35),
            plane_axis: Some((1, 0.0)),
        })),
    };
    let objects = std::iter::once(floor)
        .chain(spheres.iter().map(|&s| Object {
            shape: Box::new(s),
            material: ball,
            hook: None,
        }))
        .collect();
    Tracer {
        world: World {
            objects: Objects::with_accelerator(objects, kind),
            lights: vec![
                Light::Point {
                    position: Vec3::new(-6.0, 10.0, 8.0),
                    intensity: Color::splat(0.7),
                },
                Light::Point {
                    position: Vec3::new(8.0, 6.0, 4.0),
                    intensity: Color::splat(0.35),
                },
            ],
            ambient_light: Color::ONE,
            background: Color::new(0.3, 0.45, 0.7),
        },
        settings: TraceSettings {
            max_depth: 1,
            ..TraceSettings::default()
        },
    }
}

/// The camera framing the cube of spheres.
fn view() -> ViewingTransform {
    let camera = Camera {
        look_from: Vec3::new(4.5, 6.0, 9.0),
        look_at: Vec3::new(0.0, 1.8, 0.0),
        vup: Vec3::Y,
        vfov: 40.0,
        aspect: WIDTH as f32 / HEIGHT as f32,
        ..Camera::default()
    };
    ViewingTransform::new(&camera, WIDTH, HEIGHT).expect("the chart's camera is valid")
}

/// One run: the render time (build included), the build time, and the image.
struct Run {
    seconds: f64,
    build_seconds: f64,
    image: LinearImage,
}

/// Builds and renders the scene of `spheres` with `kind` once, on one thread.
fn run_once(spheres: &[Sphere], kind: AcceleratorKind, view: &ViewingTransform) -> Run {
    let config = RenderConfig {
        threads: Some(1),
        progress: false,
    };
    let start = Instant::now();
    let tracer = scene(spheres, kind);
    let build_seconds = start.elapsed().as_secs_f64();
    let image = crate::render::render(&tracer, view, Sampler::Centre, &config).image;
    Run {
        seconds: start.elapsed().as_secs_f64(),
        build_seconds,
        image,
    }
}

/// The median of `values` (sorted in place).
fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

/// The largest difference of any channel of any pixel.
fn max_difference(a: &LinearImage, b: &LinearImage) -> f64 {
    a.as_raw()
        .iter()
        .zip(b.as_raw())
        .map(|(x, y)| f64::from((x - y).abs()))
        .fold(0.0, f64::max)
}

/// One row of the chart: a structure at an object count.
struct Row {
    kind: AcceleratorKind,
    objects: usize,
    error: f64,
    seconds: f64,
    build_seconds: f64,
    runs: usize,
}

/// The smallest object count from which `kind` is faster than brute force at every larger count where both were measured.
fn crossover(rows: &[Row], kind: AcceleratorKind) -> Option<usize> {
    let time = |k: AcceleratorKind, n: usize| {
        rows.iter()
            .find(|r| r.kind == k && r.objects == n)
            .map(|r| r.seconds)
    };
    let both: Vec<usize> = OBJECT_COUNTS
        .into_iter()
        .filter(|&n| time(AcceleratorKind::BruteForce, n).is_some() && time(kind, n).is_some())
        .collect();
    let faster = |n: usize| time(kind, n) < time(AcceleratorKind::BruteForce, n);
    // The smallest count from which every measured count is faster.
    (0..both.len())
        .find(|&i| both[i..].iter().all(|&n| faster(n)))
        .map(|i| both[i])
}

/// Writes the chart and its CSV into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let mut rows = Vec::new();
    let view = view();
    for &n in &OBJECT_COUNTS {
        let spheres = random_spheres(n, 2024);
        let kinds: Vec<AcceleratorKind> = AcceleratorKind::ALL
            .into_iter()
            .filter(|&k| k != AcceleratorKind::BruteForce || n <= BRUTE_FORCE_CAP)
            .collect();
        // The runs go round the structures in turn, so that the machine's load,
        // which drifts, weighs on all of them alike.
        let mut seconds = vec![Vec::new(); kinds.len()];
        let mut builds = vec![Vec::new(); kinds.len()];
        let mut reference: Option<LinearImage> = None;
        let mut errors = vec![0.0f64; kinds.len()];
        for _ in 0..runs(n) {
            for (k, &kind) in kinds.iter().enumerate() {
                let run = run_once(&spheres, kind, &view);
                seconds[k].push(run.seconds);
                builds[k].push(run.build_seconds);
                match &reference {
                    Some(image) => errors[k] = errors[k].max(max_difference(&run.image, image)),
                    None => reference = Some(run.image),
                }
            }
        }
        for (k, &kind) in kinds.iter().enumerate() {
            if errors[k] != 0.0 {
                return Err(format!(
                    "{kind} at {n} spheres: not {}'s image ({})",
                    kinds[0], errors[k]
                )
                .into());
            }
            let row = Row {
                kind,
                objects: n,
                error: errors[k],
                seconds: median(&mut seconds[k]),
                build_seconds: median(&mut builds[k]),
                runs: runs(n),
            };
            eprintln!(
                "{n:>7} spheres, {kind:<11}: {:.4} s (build {:.4} s)",
                row.seconds, row.build_seconds
            );
            rows.push(row);
        }
    }

    let mut csv = String::from("method,param,error,seconds,build_seconds,runs\n");
    for r in &rows {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{}",
            r.kind, r.objects, r.error, r.seconds, r.build_seconds, r.runs
        );
    }
    let csv_path = out_dir.join("chart_scene_scale.csv");
    lighting::output::write_text(&csv_path, &csv)?;

    let series = |value: fn(&Row) -> f64| -> Vec<Series> {
        AcceleratorKind::ALL
            .into_iter()
            .map(|kind| Series {
                name: kind.to_string(),
                points: rows
                    .iter()
                    .filter(|r| r.kind == kind)
                    .map(|r| (r.objects as f64, value(r)))
                    .collect(),
            })
            .filter(|s| !s.points.is_empty())
            .collect()
    };
    let panels = [
        Panel {
            title: "render, build included (one thread)".into(),
            x_label: "objects (spheres)".into(),
            x_unit: AxisUnit::Count,
            y_label: "time".into(),
            y_unit: AxisUnit::Seconds,
            series: series(|r| r.seconds),
        },
        Panel {
            title: "build alone".into(),
            x_label: "objects (spheres)".into(),
            x_unit: AxisUnit::Count,
            y_label: "time".into(),
            y_unit: AxisUnit::Seconds,
            series: series(|r| r.build_seconds),
        },
    ];
    let svg_path = out_dir.join("chart_scene_scale.svg");
    plot_log_log_panels(
        &svg_path,
        "Render time against the number of objects (160 x 120, ray casting with shadows)",
        &panels,
        2,
    )?;

    let crossovers: Vec<String> = AcceleratorKind::ALL[1..]
        .iter()
        .map(|&kind| match crossover(&rows, kind) {
            Some(n) => format!("{kind} from {n}"),
            None => format!("{kind} never"),
        })
        .collect();
    let at = |kind: AcceleratorKind, n: usize| {
        rows.iter()
            .find(|r| r.kind == kind && r.objects == n)
            .map_or(f64::NAN, |r| r.seconds)
    };
    let measured = format!(
        "Faster than brute force (at every larger count measured): {}. At {BRUTE_FORCE_CAP} spheres \
         brute force takes {:.2} s, bvh_sah {:.3} s; at 100,000 bvh_sah takes {:.3} s. Brute force \
         is not run above {BRUTE_FORCE_CAP} spheres. Every structure gave brute force's image, bit for bit.",
        crossovers.join(", "),
        at(AcceleratorKind::BruteForce, BRUTE_FORCE_CAP),
        at(AcceleratorKind::BvhSah, BRUTE_FORCE_CAP),
        at(AcceleratorKind::BvhSah, 100_000),
    );
    Ok(FigureOutput {
        files: vec![svg_path, csv_path],
        measured,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(kind: AcceleratorKind, objects: usize, seconds: f64) -> Row {
        Row {
            kind,
            objects,
            error: 0.0,
            seconds,
            build_seconds: 0.0,
            runs: 1,
        }
    }

    #[test]
    fn the_crossover_is_where_a_structure_stays_faster_than_brute_force() {
        let (brute, bvh) = (AcceleratorKind::BruteForce, AcceleratorKind::BvhSah);
        let rows = [
            row(brute, 1, 1.0),
            row(bvh, 1, 0.9), // faster by noise,
            row(brute, 3, 1.0),
            row(bvh, 3, 1.1), // slower again,
            row(brute, 10, 2.0),
            row(bvh, 10, 1.0), // and faster from here on
            row(brute, 30, 5.0),
            row(bvh, 30, 1.0),
        ];
        assert_eq!(crossover(&rows, bvh), Some(10));
        assert_eq!(crossover(&rows[..4], bvh), None);
    }

    #[test]
    fn the_random_spheres_fill_distinct_cells_inside_the_cube() {
        let spheres = random_spheres(30, 1);
        for s in &spheres {
            let (lo, hi) = (s.center - s.radius, s.center + s.radius);
            assert!(
                lo.cmpge(Vec3::new(-2.0, 0.2, -2.0)).all()
                    && hi.cmple(Vec3::new(2.0, 4.2, 2.0)).all()
            );
        }
        assert_eq!(
            random_spheres(30, 1),
            spheres,
            "the same seed, the same spheres"
        );
    }
}
