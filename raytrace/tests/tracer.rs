//! Whitted's tracer: its three exits, refraction and total internal reflection, shadows,
//! the ray tree's size against MAXDEPTH and THRESHOLD, and renders that do not depend on
//! threads or on the acceleration structure.

use glam::Vec3;
use lighting::{Light, Material};
use raytrace::Ray;
use raytrace::accel::AcceleratorKind;
use raytrace::plane::Plane;
use raytrace::ray_tree::{RayKind, RayNode};
use raytrace::render::{RenderConfig, render};
use raytrace::sampling::Sampler;
use raytrace::scene::{
    ObjectSpec, Scene, SceneConfig, SceneFile, Supersampling, TessellationSpec, TransformSpec,
};
use raytrace::sphere::Sphere;
use raytrace::tracer::{AreaLight, Object, TraceSettings, Tracer, World};
use std::path::Path;

const SPHERES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/spheres.json");

fn object(shape: impl raytrace::objects::Shape + 'static, material: Material) -> Object {
    Object {
        shape: Box::new(shape),
        material,
        hook: None,
    }
}

fn glass() -> Material {
    Material {
        k_a: 0.1,
        k_d: 0.05,
        k_s: 0.0,
        k_r: 0.1,
        k_t: 0.9,
        eta: 1.5,
        ..Material::default()
    }
}

/// A unit glass sphere at the origin, no lights, a grey background.
fn glass_ball(max_depth: u32) -> Tracer {
    Tracer {
        world: World {
            objects: vec![object(Sphere::new(Vec3::ZERO, 1.0), glass())].into(),
            lights: Vec::new(),
            ambient_light: Vec3::ONE,
            background: Vec3::splat(0.5),
        },
        settings: TraceSettings {
            max_depth,
            ..TraceSettings::default()
        },
    }
}

/// The rays of the tree that are not shadow rays, depth first.
fn traced(node: &RayNode) -> Vec<&RayNode> {
    let mut out = vec![node];
    for child in node.children.iter().filter(|c| c.kind != RayKind::Shadow) {
        out.extend(traced(child));
    }
    out
}

#[test]
fn a_ray_below_the_threshold_or_too_deep_is_black_and_a_miss_is_the_background() {
    let tracer = glass_ball(8);
    let at_ball = Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::NEG_Z);
    let past_ball = Ray::new(Vec3::new(0.0, 3.0, 5.0), Vec3::NEG_Z);
    // Exit 3: nothing hit.
    assert_eq!(tracer.ray_trace(&past_ball, 1.0, 1), Vec3::splat(0.5));
    // Exit 1: weight below THRESHOLD (0.004), even where the ray would hit.
    assert_eq!(tracer.ray_trace(&at_ball, 0.0039, 1), Vec3::ZERO);
    assert_ne!(tracer.ray_trace(&at_ball, 0.004, 1), Vec3::ZERO);
    // Exit 2: deeper than MAXDEPTH.
    assert_eq!(tracer.ray_trace(&at_ball, 1.0, 9), Vec3::ZERO);
    assert_ne!(tracer.ray_trace(&at_ball, 1.0, 8), Vec3::ZERO);
}

#[test]
fn a_ray_through_the_centre_of_a_glass_ball_passes_straight_through_weighted_by_kt() {
    let tracer = glass_ball(8);
    let tree = tracer
        .ray_tree(&Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::NEG_Z))
        .unwrap();
    let inside = tree
        .children
        .iter()
        .find(|c| c.kind == RayKind::Transmitted)
        .expect("the ray enters the ball");
    assert!((Vec3::from_array(inside.direction) - Vec3::NEG_Z).length() < 1e-6);
    assert_eq!(inside.weight, 0.9);
    assert!(
        inside.hit.is_some_and(|h| !h.entering),
        "it leaves the ball"
    );
    let out = inside
        .children
        .iter()
        .find(|c| c.kind == RayKind::Transmitted)
        .expect("the ray leaves the ball");
    assert!((Vec3::from_array(out.direction) - Vec3::NEG_Z).length() < 1e-6);
    assert!((out.weight - 0.81).abs() < 1e-6);
}

#[test]
fn an_oblique_ray_bends_towards_the_normal_as_it_enters_by_snells_law() {
    let tracer = glass_ball(2);
    // Hit the ball at 30° from the normal: sin θ2 = sin 30° / 1.5.
    let y = 30f32.to_radians().sin();
    let tree = tracer
        .ray_tree(&Ray::new(Vec3::new(0.0, y, 5.0), Vec3::NEG_Z))
        .unwrap();
    let hit = tree.hit.unwrap();
    let n = Vec3::from_array(hit.normal);
    let t = tree
        .children
        .iter()
        .find(|c| c.kind == RayKind::Transmitted)
        .unwrap();
    let sin_2 = Vec3::from_array(t.direction).cross(-n).length();
    assert!((sin_2 - 0.5 / 1.5).abs() < 1e-5, "sin θ2 = {sin_2}");
}

#[test]
fn total_internal_reflection_traces_the_mirror_ray_with_weight_one_and_no_ks_ray() {
    // Inside the ball, travelling along +x at height 0.9: the ray meets the
    // surface 64° from the normal, beyond glass's critical angle of 41.8°, and
    // every bounce inside meets it at the same angle.
    let max_depth = 6;
    let tracer = glass_ball(max_depth);
    let tree = tracer
        .ray_tree(&Ray::new(Vec3::new(0.0, 0.9, 0.0), Vec3::X))
        .unwrap();
    assert!(tree.hit.is_some_and(|h| !h.entering));
    let rays = traced(&tree);
    assert_eq!(rays.len(), max_depth as usize, "one ray per level");
    for (level, ray) in rays.iter().enumerate().skip(1) {
        assert_eq!(ray.kind, RayKind::TotalInternalReflection);
        assert_eq!(ray.weight, 1.0, "level {}", level + 1);
    }
    assert_eq!(tree.count_kind(RayKind::Reflected), 0);
    assert_eq!(tree.count_kind(RayKind::Transmitted), 0);
    // And the colour is the sum of the chain: local + 1·(local + 1·(...)).
    assert_eq!(
        Vec3::from_array(tree.color),
        tracer.ray_trace(&Ray::new(Vec3::new(0.0, 0.9, 0.0), Vec3::X), 1.0, 1)
    );
}

/// Two parallel mirrors (ks = 0.5) at y = 0 and y = 1, a ray bouncing between them.
fn hall_of_mirrors(max_depth: u32, min_weight: f32) -> (Tracer, Ray) {
    let mirror = Material {
        k_r: 0.5,
        ..Material::default()
    };
    let tracer = Tracer {
        world: World {
            objects: vec![
                object(Plane::new(Vec3::ZERO, Vec3::Y), mirror),
                object(Plane::new(Vec3::Y, Vec3::NEG_Y), mirror),
            ]
            .into(),
            lights: vec![Light::Point {
                position: Vec3::new(0.0, 0.5, 0.0),
                intensity: Vec3::ONE,
            }],
            ambient_light: Vec3::ONE,
            background: Vec3::ZERO,
        },
        settings: TraceSettings {
            max_depth,
            min_weight,
            ..TraceSettings::default()
        },
    };
    let ray = Ray::new(
        Vec3::new(0.0, 0.5, 0.0),
        Vec3::new(1.0, -1.0, 0.0).normalize(),
    );
    (tracer, ray)
}

#[test]
fn the_ray_tree_has_one_ray_per_level_up_to_max_depth_between_two_mirrors() {
    for max_depth in [1, 2, 5] {
        let (tracer, ray) = hall_of_mirrors(max_depth, 0.0);
        let tree = tracer.ray_tree(&ray).unwrap();
        assert_eq!(tree.count_kind(RayKind::Primary), 1);
        assert_eq!(tree.count_kind(RayKind::Reflected), max_depth as usize - 1);
        assert_eq!(tree.max_level(), max_depth);
        // One shadow ray per hit: the light sits between the mirrors and every hit sees it.
        assert_eq!(tree.count_kind(RayKind::Shadow), max_depth as usize);
        assert_eq!(tree.count(), 2 * max_depth as usize);
    }
}

#[test]
fn the_threshold_cuts_the_ray_tree_where_the_weight_falls_below_it() {
    // Weights 1, 0.5, 0.25, 0.125, 0.0625, ...: a threshold of 0.1 keeps four levels.
    let (tracer, ray) = hall_of_mirrors(50, 0.1);
    let tree = tracer.ray_tree(&ray).unwrap();
    assert_eq!(traced(&tree).len(), 4);
    assert_eq!(tree.min_weight(), 0.125);
    // A threshold exactly at a weight keeps that ray (weight ≥ min_weight).
    let (tracer, ray) = hall_of_mirrors(50, 0.125);
    assert_eq!(traced(&tracer.ray_tree(&ray).unwrap()).len(), 4);
}

#[test]
fn the_ray_tree_of_a_pixel_is_written_as_json_and_read_back() {
    let scene = Scene::load(SPHERES).unwrap();
    // A pixel on the glass sphere: primary, transmitted, reflected and shadow rays.
    let tree = scene.pixel_ray_tree(500, 280).unwrap();
    assert!(tree.count_kind(RayKind::Transmitted) > 0);
    assert!(tree.count_kind(RayKind::Shadow) > 0);
    let json = tree.to_json();
    assert!(json.contains("\"kind\": \"transmitted\""));
    let back: RayNode = serde_json::from_str(&json).unwrap();
    assert_eq!(back, tree);
    // The root's colour is the pixel's colour.
    let view = scene.view();
    let pixel = scene
        .tracer
        .ray_trace(&view.pixel_centre_ray(500, 280), 1.0, 1);
    assert_eq!(Vec3::from_array(tree.color), pixel);
}

/// A floor and one point light straight above it.
fn lit_floor(shadow_epsilon: f32) -> Tracer {
    Tracer {
        world: World {
            objects: vec![object(Plane::new(Vec3::ZERO, Vec3::Y), Material::default())].into(),
            lights: vec![Light::Point {
                position: Vec3::new(0.3, 4.0, 0.2),
                intensity: Vec3::ONE,
            }],
            ambient_light: Vec3::ONE,
            background: Vec3::ZERO,
        },
        settings: TraceSettings {
            shadow_epsilon,
            ..TraceSettings::default()
        },
    }
}

/// How many of a grid of 40 × 40 rays aimed at the floor from an oblique eye find it in shadow.
fn shadowed_floor_points(tracer: &Tracer) -> usize {
    let eye = Vec3::new(-3.0, 2.7, 5.1);
    let ambient_only = Vec3::splat(0.1);
    (0..40 * 40)
        .filter(|k| {
            let target = Vec3::new((k % 40) as f32 * 0.173, 0.0, (k / 40) as f32 * -0.191);
            let ray = Ray::new(eye, (target - eye).normalize());
            (tracer.ray_trace(&ray, 1.0, 1) - ambient_only).length() < 1e-6
        })
        .count()
}

#[test]
fn without_a_shadow_epsilon_the_floor_shadows_itself_and_with_one_it_does_not() {
    let acne = shadowed_floor_points(&lit_floor(0.0));
    let clean = shadowed_floor_points(&lit_floor(1e-3));
    // The hit point's y, rounded in f32, lands a little below the floor for
    // some points; the shadow ray from there hits the floor at t ≈ 1e-7 > 0.
    println!("shadow acne at {acne} of 1600 floor points without an epsilon");
    assert!(acne >= 10, "shadow acne: {acne} of 1600 points");
    assert_eq!(clean, 0);
}

#[test]
fn a_point_hidden_from_the_light_by_any_object_gets_only_the_ambient_term() {
    let mut tracer = lit_floor(1e-3);
    // A glass ball between the light and the floor still casts a hard shadow (the conventions).
    tracer
        .world
        .objects
        .push(object(Sphere::new(Vec3::new(0.3, 2.0, 0.2), 0.5), glass()));
    let under = Ray::new(
        Vec3::new(0.3, 0.5, 2.0),
        (Vec3::new(0.3, 0.0, 0.2) - Vec3::new(0.3, 0.5, 2.0)).normalize(),
    );
    assert!((tracer.ray_trace(&under, 1.0, 1) - Vec3::splat(0.1)).length() < 1e-6);
}

#[test]
fn an_area_light_casts_an_umbra_a_penumbra_and_leaves_the_rest_lit() {
    let panel = AreaLight {
        corner: Vec3::new(-1.0, 4.0, -1.0),
        edge_u: Vec3::new(2.0, 0.0, 0.0),
        edge_v: Vec3::new(0.0, 0.0, 2.0),
        samples_u: 8,
        samples_v: 8,
        intensity: Vec3::ONE,
    };
    let tracer = Tracer {
        world: World {
            objects: vec![
                object(Plane::new(Vec3::ZERO, Vec3::Y), Material::default()),
                object(
                    Sphere::new(Vec3::new(0.0, 2.0, 0.0), 1.0),
                    Material::default(),
                ),
            ]
            .into(),
            lights: panel.point_lights(),
            ambient_light: Vec3::ONE,
            background: Vec3::ZERO,
        },
        settings: TraceSettings::default(),
    };
    let floor_at = |x: f32| {
        let eye = Vec3::new(x, 1.0, 0.0);
        tracer.ray_trace(&Ray::new(eye, Vec3::NEG_Y), 1.0, 1).x
    };
    // What the floor at x would get with no occluder: Kd·Σ I_i·(N·L_i) + Ka·Ia.
    let unshadowed = |x: f32| -> f32 {
        let lights = panel.point_lights();
        let direct: f32 = lights
            .iter()
            .map(|l| {
                let Light::Point {
                    position,
                    intensity,
                } = *l
                else {
                    unreachable!()
                };
                0.8 * intensity.x * (position - Vec3::new(x, 0.0, 0.0)).normalize().y
            })
            .sum();
        0.1 + direct
    };
    let umbra = floor_at(0.0);
    assert!(
        (umbra - 0.1).abs() < 1e-6,
        "the centre sees none of the panel: {umbra}"
    );
    // Far out the floor sees all 64 lights: they add up to the whole panel.
    assert!((floor_at(8.0) - unshadowed(8.0)).abs() < 1e-5);
    // Between, it sees some of them: the penumbra.
    let penumbra = (0..=40)
        .map(|k| k as f32 * 0.1)
        .filter(|&x| floor_at(x) > umbra + 1e-3 && floor_at(x) < unshadowed(x) - 1e-3)
        .count();
    assert!(penumbra >= 10, "{penumbra} penumbra points");
}

#[test]
fn a_render_is_the_same_bit_for_bit_on_one_thread_and_on_two() {
    let mut scene = Scene::load(SPHERES).unwrap();
    scene.width = 160;
    scene.height = 120;
    for sampler in [
        Sampler::Centre,
        Sampler::Jittered { n: 2, seed: 7 },
        Sampler::Adaptive {
            threshold: 0.05,
            max_level: 2,
        },
    ] {
        let one = render(
            &scene.tracer,
            &scene.view(),
            sampler,
            &RenderConfig {
                threads: Some(1),
                ..RenderConfig::default()
            },
        );
        let two = render(
            &scene.tracer,
            &scene.view(),
            sampler,
            &RenderConfig {
                threads: Some(2),
                ..RenderConfig::default()
            },
        );
        let bits = |img: &lighting::output::LinearImage| -> Vec<u32> {
            img.as_raw().iter().map(|v| v.to_bits()).collect()
        };
        assert_eq!(bits(&one.image), bits(&two.image), "{sampler:?}");
        assert_eq!(one.primary_rays, two.primary_rays);
    }
}

#[test]
fn the_spheres_scene_is_neither_black_nor_noisy() {
    let mut scene = Scene::load(SPHERES).unwrap();
    scene.width = 64;
    scene.height = 48;
    let image = scene.render(&RenderConfig::default()).image;
    let mean: f32 = image.as_raw().iter().sum::<f32>() / image.as_raw().len() as f32;
    assert!(mean > 0.1 && mean < 0.9, "mean {mean}");
    assert!(image.as_raw().iter().all(|v| v.is_finite() && *v >= 0.0));
    // The sky (top rows) is the background everywhere.
    let background = scene.tracer.world.background.to_array();
    for i in 0..64 {
        assert_eq!(image.get_pixel(i, 0).0, background);
    }
}

/// A scene file of this crate's `assets` at `width × height`, one ray per pixel, with every change `edit` makes.
fn small_scene(
    file: &str,
    width: u32,
    height: u32,
    edit: impl FnOnce(&mut SceneFile),
) -> SceneFile {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets")
        .join(file);
    let text = std::fs::read_to_string(&path).unwrap();
    let mut scene = SceneFile::parse(&text, file).unwrap();
    scene.image.width = width;
    scene.image.height = height;
    scene.render.supersampling = Supersampling::None;
    edit(&mut scene);
    scene
}

#[test]
fn every_accelerator_renders_the_same_image_bit_for_bit() {
    let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shading/assets");
    let teapot = |scene: &mut SceneFile| {
        scene.objects.push(ObjectSpec::BezierPatches {
            file: models.join("teapot.bpt"),
            transform_to_world: TransformSpec {
                matrix_rows: [[0.5, 0.0, 0.0], [0.0, 0.0, 0.5], [0.0, -0.5, 0.0]],
                translation: Some([0.3, 0.0, 0.5]),
            },
            tessellation: Some(TessellationSpec {
                u_steps: 2,
                v_steps: 2,
            }),
            material: "mirror".into(),
        });
    };
    let scenes = [
        (
            "spheres.json",
            small_scene("spheres.json", 160, 120, |_| {}),
        ),
        (
            "glass_and_mirror.json",
            small_scene("glass_and_mirror.json", 100, 75, |_| {}),
        ),
        ("shadows.json", small_scene("shadows.json", 64, 48, |_| {})),
        (
            "sphereflake.json",
            small_scene("sphereflake.json", 64, 48, |_| {}),
        ),
        (
            "spheres.json with a teapot",
            small_scene("spheres.json", 80, 60, teapot),
        ),
    ];
    for (name, file) in scenes {
        let render = |kind: AcceleratorKind| {
            let config = SceneConfig {
                accelerator: Some(kind),
                ..SceneConfig::default()
            };
            let scene = file.build(name, Path::new("."), &config).unwrap();
            assert_eq!(scene.tracer.world.objects.accelerator(), kind);
            let image = scene.render(&RenderConfig::default()).image;
            image
                .as_raw()
                .iter()
                .map(|c| c.to_bits())
                .collect::<Vec<u32>>()
        };
        let reference = render(AcceleratorKind::BruteForce);
        for kind in &AcceleratorKind::ALL[1..] {
            assert!(
                render(*kind) == reference,
                "{name}: {kind} renders another image than brute force"
            );
        }
    }
}
