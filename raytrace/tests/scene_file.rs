//! Scene files: a malformed or inconsistent scene is an error that names the field.

use raytrace::accel::AcceleratorKind;
use raytrace::scene::{Scene, SceneConfig, SceneError, SceneFile};
use serde_json::{Value, json};
use std::path::Path;

const SPHERES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/spheres.json");
/// Where the workspace keeps its meshes (the OBJ teapot, the Bezier teapot).
const MODELS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../shading/assets");

fn spheres() -> Value {
    serde_json::from_str(&std::fs::read_to_string(SPHERES).unwrap()).unwrap()
}

fn load(value: &Value) -> Result<Scene, SceneError> {
    Scene::from_json_str(&value.to_string(), "test.json", Path::new(MODELS))
}

fn error_of(value: &Value) -> SceneError {
    load(value).expect_err("the scene should be rejected")
}

#[test]
fn the_bundled_spheres_scene_loads_with_its_objects_lights_and_settings() {
    let scene = Scene::load(SPHERES).unwrap();
    assert_eq!((scene.width, scene.height), (640, 480));
    assert_eq!(scene.tracer.world.objects.len(), 4);
    assert_eq!(scene.tracer.world.lights.len(), 2);
    assert_eq!(scene.tracer.settings.max_depth, 8);
    assert_eq!(scene.tracer.settings.min_weight, 0.004);
    assert_eq!(scene.tracer.world.objects[3].material.k_t, 0.9);
    assert_eq!(scene.tracer.world.objects[3].material.eta, 1.5);
    assert_eq!(scene.name.as_deref(), Some("spheres"));
}

#[test]
fn a_scene_file_survives_being_written_back_and_read_again() {
    let text = std::fs::read_to_string(SPHERES).unwrap();
    let file = SceneFile::parse(&text, "spheres.json").unwrap();
    let again = SceneFile::parse(&serde_json::to_string(&file).unwrap(), "again.json").unwrap();
    assert_eq!(file, again);
}

#[test]
fn an_unknown_key_is_an_error_that_names_it() {
    let mut top = spheres();
    top["lens"] = json!(1.0);
    let e = error_of(&top);
    assert_eq!(e.field, "lens");
    assert!(e.to_string().contains("unknown field `lens`"), "{e}");

    let mut camera = spheres();
    camera["camera"]["fov"] = json!(40.0);
    let e = error_of(&camera);
    assert_eq!(e.field, "camera.fov");
    assert!(e.problem.contains("unknown field `fov`"), "{e}");

    let mut object = spheres();
    object["objects"][2]["radus"] = json!(1.0);
    let e = error_of(&object);
    assert_eq!(e.field, "objects[2].radus");
    assert!(e.problem.contains("unknown field `radus`"), "{e}");

    let mut material = spheres();
    material["materials"]["glass"]["ior"] = json!(1.5);
    let e = error_of(&material);
    assert_eq!(e.field, "materials.glass.ior");
    assert!(e.problem.contains("unknown field `ior`"), "{e}");
}

#[test]
fn a_missing_key_is_an_error_that_names_it() {
    let mut no_camera = spheres();
    no_camera.as_object_mut().unwrap().remove("camera");
    let e = error_of(&no_camera);
    assert_eq!(e.field, "camera");
    assert!(e.problem.contains("missing field `camera`"), "{e}");

    let mut no_fov = spheres();
    no_fov["camera"].as_object_mut().unwrap().remove("vfov_deg");
    assert!(
        error_of(&no_fov)
            .problem
            .contains("missing field `vfov_deg`")
    );

    let mut no_radius = spheres();
    no_radius["objects"][1]
        .as_object_mut()
        .unwrap()
        .remove("radius");
    let e = error_of(&no_radius);
    assert_eq!(e.field, "objects[1]");
    assert!(e.problem.contains("missing field `radius`"), "{e}");

    let mut no_kt = spheres();
    no_kt["materials"]["mirror"]
        .as_object_mut()
        .unwrap()
        .remove("kt");
    let e = error_of(&no_kt);
    assert_eq!(e.field, "materials.mirror");
    assert!(e.problem.contains("missing field `kt`"), "{e}");
}

#[test]
fn an_unknown_material_name_is_an_error_that_lists_the_known_ones() {
    let mut scene = spheres();
    scene["objects"][1]["material"] = json!("plasic");
    let e = error_of(&scene);
    assert_eq!(e.field, "objects[1].material");
    assert!(e.problem.contains("`plasic`"), "{e}");
    assert!(e.problem.contains("glass, ground, mirror, plastic"), "{e}");
}

#[test]
fn a_number_that_is_not_finite_is_an_error_that_names_the_field() {
    // JSON has no NaN or infinity; 1e39 is finite in JSON but infinite as f32.
    let mut scene = spheres();
    scene["objects"][2]["center"][1] = json!(1e39);
    let e = error_of(&scene);
    assert_eq!(e.field, "objects[2].center[1]");
    assert!(e.problem.contains("not a finite number"), "{e}");

    let mut light = spheres();
    light["lights"][0]["intensity"][0] = json!(-1e39);
    assert_eq!(error_of(&light).field, "lights[0].intensity[0]");
}

/// A change that makes a scene invalid.
type Breakage = fn(&mut Value);

#[test]
fn values_out_of_range_are_errors_that_name_the_field() {
    let cases: [(&str, Breakage); 7] = [
        ("objects[1].radius", |s| {
            s["objects"][1]["radius"] = json!(-0.8)
        }),
        ("objects[0].normal", |s| {
            s["objects"][0]["normal"] = json!([0, 0, 0])
        }),
        ("camera.vfov_deg", |s| {
            s["camera"]["vfov_deg"] = json!(180.0)
        }),
        ("camera", |s| s["camera"]["up"] = json!([0.0, -0.9, -7.0])),
        ("render.max_depth", |s| s["render"]["max_depth"] = json!(0)),
        ("materials.glass.eta", |s| {
            s["materials"]["glass"]["eta"] = json!(0.0)
        }),
        ("image.width", |s| s["image"]["width"] = json!(0)),
    ];
    for (field, break_it) in cases {
        let mut scene = spheres();
        break_it(&mut scene);
        assert_eq!(error_of(&scene).field, field);
    }
}

#[test]
fn a_value_of_the_wrong_type_or_an_unknown_object_type_is_an_error() {
    let mut cube = spheres();
    cube["objects"][1]["type"] = json!("cube");
    let e = error_of(&cube);
    assert_eq!(e.field, "objects[1].type");
    assert!(e.problem.contains("unknown variant `cube`"), "{e}");

    let mut sampling = spheres();
    sampling["render"]["supersampling"] = json!("ss4");
    assert_eq!(error_of(&sampling).field, "render.supersampling");

    let mut text = spheres();
    text["image"]["width"] = json!("640");
    assert_eq!(error_of(&text).field, "image.width");
}

#[test]
fn a_json_syntax_error_names_the_line_and_column() {
    let text = "{\n  \"image\": { \"width\": 640,, }\n}";
    let e = Scene::from_json_str(text, "broken.json", Path::new(".")).unwrap_err();
    assert_eq!(e.position.map(|(line, _)| line), Some(2));
    assert!(e.to_string().starts_with("broken.json:2:"), "{e}");
}

#[test]
fn documentation_keys_are_allowed_anywhere() {
    let mut scene = spheres();
    scene["camera"]["lens_note"] = json!("a pinhole");
    scene["objects"][1]["description"] = json!("the red one");
    scene["materials"]["glass"]["definition"] = json!("crown glass");
    scene["render"]["conventions"] = json!({"anything": 1});
    // The README's newer two, at the top, in a light, in a texture and in a material.
    scene["meaning"] = json!("three spheres on a checkered ground");
    scene["lights"][0]["surface"] = json!("a point: no surface");
    scene["objects"][0]["texture"]["meaning"] = json!({"k": "floor(x) + floor(z)"});
    scene["materials"]["mirror"]["surface"] = json!("polished");
    let documented = load(&scene).unwrap();
    let plain = load(&spheres()).unwrap();
    assert_eq!(documented.tracer.settings, plain.tracer.settings);
    assert_eq!(documented.tracer.world.objects.len(), 4);
    // A key that only looks like one is not documentation.
    let mut typo = spheres();
    typo["objects"][1]["surfaces"] = json!("shiny");
    assert!(error_of(&typo).problem.contains("unknown field `surfaces`"));
}

/// The spheres scene with the Bezier teapot beside them, cut by `tessellation` (absent if `None`).
fn with_a_teapot(tessellation: Option<Value>) -> Value {
    let mut scene = spheres();
    let mut teapot = json!({
        "type": "bezier_patches", "file": "teapot.bpt", "material": "mirror",
        "transform_to_world": {"matrix_rows": [[1, 0, 0], [0, 0, 1], [0, -1, 0]], "translation": [10, 0, 0]}
    });
    if let Some(t) = tessellation {
        teapot["tessellation"] = t;
    }
    scene["objects"].as_array_mut().unwrap().push(teapot);
    scene
}

#[test]
fn bezier_patches_are_cut_into_2_to_the_u_steps_by_2_to_the_v_steps_sub_patches() {
    for (tessellation, triangles) in [
        (None, 32 * 2 * 16 * 16),
        (Some(json!({"u_steps": 4, "v_steps": 4})), 32 * 2 * 16 * 16),
        (Some(json!({"u_steps": 1, "v_steps": 3})), 32 * 2 * 2 * 8),
        (Some(json!({"u_steps": 0, "v_steps": 0})), 32 * 2),
    ] {
        let scene = load(&with_a_teapot(tessellation.clone())).unwrap();
        // Three spheres, then the teapot's triangles; the plane stays beside the structure.
        assert_eq!(
            scene.tracer.world.objects.primitive_count(),
            3 + triangles,
            "{tessellation:?}"
        );
    }
    let e = error_of(&with_a_teapot(Some(json!({"u_steps": 9, "v_steps": 2}))));
    assert_eq!(e.field, "objects[4].tessellation.u_steps");
    let e = error_of(&with_a_teapot(Some(json!({"u_steps": 2}))));
    assert_eq!(e.field, "objects[4].tessellation");
    assert!(e.problem.contains("missing field `v_steps`"), "{e}");
}

#[test]
fn the_povray_export_writes_the_triangles_the_tracer_traces() {
    let scene = SceneFile::parse(
        &with_a_teapot(Some(json!({"u_steps": 1, "v_steps": 2}))).to_string(),
        "teapot.json",
    )
    .unwrap();
    let pov = raytrace::povray::to_pov(&scene, Path::new(MODELS)).unwrap();
    // 32 patches of 2 × 4 sub-patches: 32·8·2 = 512 triangles and 32·3·5 = 480 vertices.
    assert!(
        pov.contains("face_indices {\n    512,"),
        "{}",
        &pov[pov.len() - 500..]
    );
    assert!(pov.contains("vertex_vectors {\n    480,"));
}

#[test]
fn the_accelerator_is_the_files_choice_or_the_default_and_an_unknown_name_is_an_error() {
    assert_eq!(
        load(&spheres()).unwrap().tracer.world.objects.accelerator(),
        AcceleratorKind::BvhSah
    );
    let mut grid = spheres();
    grid["render"]["accelerator"] = json!("grid");
    let scene = load(&grid).unwrap();
    assert_eq!(
        scene.tracer.world.objects.accelerator(),
        AcceleratorKind::Grid
    );
    // The reader's override (`render --accelerator`) wins over the file.
    let file = SceneFile::parse(&grid.to_string(), "grid.json").unwrap();
    let config = SceneConfig {
        accelerator: Some(AcceleratorKind::Octree),
        ..SceneConfig::default()
    };
    let overridden = file.build("grid.json", Path::new(MODELS), &config).unwrap();
    assert_eq!(
        overridden.tracer.world.objects.accelerator(),
        AcceleratorKind::Octree
    );

    let mut unknown = spheres();
    unknown["render"]["accelerator"] = json!("quadtree");
    let e = error_of(&unknown);
    assert_eq!(e.field, "render.accelerator");
    assert!(e.problem.contains("unknown variant `quadtree`"), "{e}");
    assert!(e.problem.contains("bvh_sah"), "{e}");
}

#[test]
fn the_sphereflake_scene_is_a_level_four_flake_of_7381_spheres_on_a_floor() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/sphereflake.json");
    let scene = Scene::load(&path).unwrap();
    let objects = &scene.tracer.world.objects;
    assert_eq!(objects.len(), 2, "the floor and the flake");
    assert_eq!(objects.primitive_count(), 7_381);
    assert_eq!(scene.tracer.world.lights.len(), 2);
    assert_eq!((scene.width, scene.height), (640, 480));
    let mut deep = spheres();
    deep["objects"].as_array_mut().unwrap().push(json!({
        "type": "sphereflake", "center": [0, 1, 0], "radius": 1, "levels": 7, "material": "mirror"
    }));
    assert_eq!(error_of(&deep).field, "objects[4].levels");
}

#[test]
fn a_missing_mesh_file_is_an_error_that_names_the_field_and_the_file() {
    let mut scene = spheres();
    scene["objects"]
        .as_array_mut()
        .unwrap()
        .push(json!({"type": "mesh", "file": "no-such.obj", "material": "plastic"}));
    let e = error_of(&scene);
    assert_eq!(e.field, "objects[4].file");
    assert!(e.problem.contains("no-such.obj"), "{e}");
}

#[test]
fn an_obj_mesh_and_bezier_patches_load_and_are_hit_where_they_were_placed() {
    let mut scene = spheres();
    let objects = scene["objects"].as_array_mut().unwrap();
    objects.truncate(1);
    // The low-poly teapot (y up), moved 10 units along -x; the Bezier teapot
    // (z up in its file) stood upright by the matrix and moved along +x.
    objects.push(json!({
        "type": "mesh", "file": "teapot-lowpoly.obj", "material": "plastic",
        "transform_to_world": {"matrix_rows": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "translation": [-10, 0, 0]}
    }));
    objects.push(json!({
        "type": "bezier_patches", "file": "teapot.bpt", "material": "mirror",
        "transform_to_world": {"matrix_rows": [[1, 0, 0], [0, 0, 1], [0, -1, 0]], "translation": [10, 0, 0]}
    }));
    let scene = load(&scene).unwrap();
    let world = &scene.tracer.world;
    let down = glam::Vec3::NEG_Y;
    for (x, object) in [(-10.0, 1), (10.0, 2)] {
        let ray = raytrace::Ray::new(glam::Vec3::new(x, 50.0, 0.0), down);
        let (hit, index) = world.closest_hit(&ray, 1e-4, f32::INFINITY).unwrap();
        assert_eq!(index, object, "the teapot at x = {x}");
        assert!(hit.point.y > 1.0, "the lid is above the floor: {hit:?}");
    }
}
