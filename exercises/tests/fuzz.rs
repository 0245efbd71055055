//! Fuzzing on stable Rust: the four parsers of the workspace (OBJ, `.bpt`, scene JSON, strips) fed
//! arbitrary bytes and structured mutations of valid files, and random valid scenes rendered.
//!
//! Each property asserts: no panic, an error or a value, and for accepted input the invariants
//! the rest of the code relies on (finite positions, indices in range, unit normals, every pixel
//! finite). The cases are drawn from the fixed seed of `.cargo/config.toml`
//! (`PROPTEST_RNG_SEED`), so `cargo test` checks the same cases everywhere, in seconds.
//!
//! A long campaign, run locally: more cases with `FUZZ_CASES` and a seed of your own, e.g.
//!
//! ```text
//! FUZZ_CASES=100000 PROPTEST_RNG_SEED=$RANDOM cargo test --release -p exercises --test fuzz
//! ```
//!
//! A failure prints the smallest input proptest could shrink it to; add it to the crate's tests.

use glam::Vec3;
use proptest::prelude::*;
use raytrace::render::RenderConfig;
use raytrace::scene::{Limits, SceneConfig, SceneFile};
use serde_json::{Value, json};
use shading::mesh::Mesh;
use std::path::Path;

/// The cases of one property: `default`, or `FUZZ_CASES` for a long campaign.
fn cases(default: u32) -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(default)
}

fn config(default: u32) -> ProptestConfig {
    ProptestConfig {
        cases: cases(default),
        // A parser that is wrong is wrong at once: no need to shrink for minutes.
        max_shrink_iters: 256,
        ..ProptestConfig::default()
    }
}

const WORKSPACE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

fn read(path: &str) -> String {
    std::fs::read_to_string(Path::new(WORKSPACE).join(path)).unwrap()
}

/// Words put in place of a number: not numbers, NaN, infinities, huge, tiny, negative, empty.
const BAD_NUMBERS: &[&str] = &[
    "NaN",
    "nan",
    "inf",
    "-inf",
    "1e39",
    "-1e39",
    "1e-45",
    "0",
    "-0",
    "-1",
    "-7",
    "4294967296",
    "99999999999999999999",
    "3.5",
    "",
    "x",
    "1/2/3",
    "#",
    "0x10",
];

/// One structured mutation of a line-based text file.
#[derive(Clone, Debug)]
enum Edit {
    DropLine(usize),
    DuplicateLine(usize),
    SwapLines(usize, usize),
    /// The `word`-th word of line `line` replaced by `BAD_NUMBERS[k]`.
    ReplaceWord(usize, usize, usize),
    SwapWords(usize, usize, usize),
    Truncate(usize),
    Insert(usize, Vec<u8>),
}

fn edit() -> impl Strategy<Value = Edit> {
    let n = 1usize << 20;
    prop_oneof![
        (0..n).prop_map(Edit::DropLine),
        (0..n).prop_map(Edit::DuplicateLine),
        (0..n, 0..n).prop_map(|(a, b)| Edit::SwapLines(a, b)),
        (0..n, 0..8usize, 0..BAD_NUMBERS.len()).prop_map(|(l, w, k)| Edit::ReplaceWord(l, w, k)),
        (0..n, 0..8usize, 0..8usize).prop_map(|(l, a, b)| Edit::SwapWords(l, a, b)),
        (0..n).prop_map(Edit::Truncate),
        (0..n, proptest::collection::vec(any::<u8>(), 1..16))
            .prop_map(|(at, b)| Edit::Insert(at, b)),
    ]
}

/// `text` with `edits` applied in turn (indices taken modulo the sizes).
fn mutate(text: &str, edits: &[Edit]) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    for e in edits {
        if lines.is_empty() {
            lines.push(String::new());
        }
        let len = lines.len();
        match e {
            Edit::DropLine(l) => {
                lines.remove(l % len);
            }
            Edit::DuplicateLine(l) => {
                let line = lines[l % len].clone();
                lines.insert(l % len, line);
            }
            Edit::SwapLines(a, b) => lines.swap(a % len, b % len),
            Edit::ReplaceWord(l, w, k) => {
                let mut words: Vec<&str> = lines[l % len].split_whitespace().collect();
                if !words.is_empty() {
                    let w = w % words.len();
                    words[w] = BAD_NUMBERS[*k];
                }
                lines[l % len] = words.join(" ");
            }
            Edit::SwapWords(l, a, b) => {
                let mut words: Vec<String> = lines[l % len]
                    .split_whitespace()
                    .map(str::to_owned)
                    .collect();
                if !words.is_empty() {
                    let n = words.len();
                    words.swap(a % n, b % n);
                }
                lines[l % len] = words.join(" ");
            }
            Edit::Truncate(at) => {
                let mut joined = lines.join("\n");
                let mut cut = at % (joined.len() + 1);
                while !joined.is_char_boundary(cut) {
                    cut -= 1;
                }
                joined.truncate(cut);
                lines = joined.lines().map(str::to_owned).collect();
            }
            Edit::Insert(l, bytes) => {
                let text = String::from_utf8_lossy(bytes).into_owned();
                lines.insert(l % (len + 1), text);
            }
        }
    }
    lines.join("\n")
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    proptest::collection::vec(edit(), 1..4)
}

/// A small OBJ with every kind of line: positions, uvs, normals, a quad and triangles.
const SMALL_OBJ: &str = "# a square pyramid\nv 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nv 0.5 1 0.5\n\
vt 0 0\nvt 1 0\nvt 0.5 1\nvn 0 -1 0\nvn 0 2 0\n\
f 1/1/1 2/2/1 3/3/1 4/1/1\nf 1/1/2 2/2/2 5/3/2\nf 2/1/2 3/2/2 5/3/2\nf 3/1/2 4/2/2 5/3/2\nf 4/1/2 1/2/2 -1/3/-1\n";

/// The invariants of an accepted mesh: finite, indices in range, unit normals.
fn check_mesh(mesh: &Mesh) -> Result<(), TestCaseError> {
    let n = mesh.positions.len();
    prop_assert!(mesh.positions.iter().all(|p| p.is_finite()));
    prop_assert!(mesh.triangles.iter().flatten().all(|&i| (i as usize) < n));
    if let Some(normals) = &mesh.normals {
        prop_assert_eq!(normals.len(), n);
        for v in normals {
            // Unit, or zero where a degenerate patch has no normal (shading::teapot documents it).
            prop_assert!(
                v.is_finite() && (v.length() == 0.0 || (v.length() - 1.0).abs() < 1e-4),
                "{v}"
            );
        }
    }
    if let Some(uvs) = &mesh.uvs {
        prop_assert_eq!(uvs.len(), n);
        prop_assert!(uvs.iter().all(|t| t.is_finite()));
    }
    Ok(())
}

fn check_obj(text: &str) -> Result<(), TestCaseError> {
    if let Ok(mesh) = Mesh::from_obj_str(text, "fuzz.obj") {
        check_mesh(&mesh)?;
    }
    Ok(())
}

fn check_bpt(text: &str) -> Result<(), TestCaseError> {
    if let Ok(patches) = shading::teapot::parse_bpt(text, "fuzz.bpt") {
        for p in &patches {
            prop_assert!(p.control_points.iter().flatten().all(|c| c.is_finite()));
        }
        check_mesh(&shading::teapot::tessellate(&patches, 2))?;
    }
    Ok(())
}

fn check_strips(text: &str) -> Result<(), TestCaseError> {
    if let Ok(strips) = realtime::strips::parse(text) {
        prop_assert!(strips.strips.iter().all(|s| s.indices.len() >= 3));
        let triangles: usize = strips.strips.iter().map(|s| s.indices.len() - 2).sum();
        prop_assert_eq!(strips.triangles().len(), triangles);
        // Written back (with the file's own numbering) it reads the same.
        let highest = strips
            .strips
            .iter()
            .flat_map(|s| s.indices.iter().copied())
            .max()
            .unwrap_or(0);
        let identity: Vec<u32> = (0..=highest).collect();
        let again =
            realtime::strips::parse(&realtime::strips::to_text(&strips, &identity, "again"));
        prop_assert_eq!(again.as_ref().ok(), Some(&strips));
    }
    Ok(())
}

/// Scene text: parsed and built; if accepted, the invariants, and a tiny render with every pixel finite.
fn check_scene(text: &str, base: &Path) -> Result<(), TestCaseError> {
    let Ok(mut file) = SceneFile::parse(text, "fuzz.json") else {
        return Ok(());
    };
    let limits = Limits::default();
    let Ok(scene) = file.build("fuzz.json", base, &SceneConfig::default()) else {
        return Ok(());
    };
    prop_assert!(u64::from(scene.width) * u64::from(scene.height) <= limits.pixels);
    prop_assert!(scene.tracer.settings.max_depth <= limits.depth);
    for light in &scene.tracer.world.lights {
        let lighting::Light::Point {
            position,
            intensity,
        } = light
        else {
            continue;
        };
        prop_assert!(position.is_finite() && intensity.is_finite());
    }
    // Rendered small, and shallow enough that a glass-in-mirror tree stays small.
    file.image.width = 4;
    file.image.height = 3;
    file.render.max_depth = file.render.max_depth.min(6);
    let scene = file
        .build("fuzz.json", base, &SceneConfig::default())
        .unwrap();
    let rendered = scene.render(&RenderConfig {
        threads: Some(1),
        progress: false,
    });
    prop_assert!(
        rendered.image.as_raw().iter().all(|c| c.is_finite()),
        "a pixel is not finite"
    );
    Ok(())
}

/// Every path to a value in `v`, as a list of keys and indices.
fn paths(v: &Value, here: &mut Vec<Value>, out: &mut Vec<Vec<Value>>) {
    out.push(here.clone());
    match v {
        Value::Object(map) => {
            for (k, item) in map {
                here.push(json!(k));
                paths(item, here, out);
                here.pop();
            }
        }
        Value::Array(items) => {
            for (k, item) in items.iter().enumerate() {
                here.push(json!(k));
                paths(item, here, out);
                here.pop();
            }
        }
        _ => {}
    }
}

fn at<'a>(v: &'a mut Value, path: &[Value]) -> &'a mut Value {
    path.iter().fold(v, |v, key| match key {
        Value::String(k) => &mut v[k.as_str()],
        _ => &mut v[key.as_u64().unwrap() as usize],
    })
}

/// Values put in place of one in a scene: NaN-like, infinite once read as f32, huge, negative, wrong types.
fn bad_values() -> Vec<Value> {
    vec![
        json!(1e39),
        json!(-1e39),
        json!(1e-45),
        json!(-1),
        json!(0),
        json!(-3),
        json!(4294967296u64),
        json!(1e300),
        json!("NaN"),
        json!(null),
        json!([]),
        json!({}),
        json!(true),
        json!(0.5),
        json!([1e39, 0, 0]),
        json!([0, 0, 0]),
        json!("sphere"),
    ]
}

/// One structured mutation of a scene: replace, remove or swap values found by their path.
#[derive(Clone, Debug)]
enum SceneEdit {
    Replace(usize, usize),
    Remove(usize),
    Swap(usize, usize),
}

fn scene_edits() -> impl Strategy<Value = Vec<SceneEdit>> {
    let n = 1usize << 20;
    let edit = prop_oneof![
        (0..n, 0..bad_values().len()).prop_map(|(p, k)| SceneEdit::Replace(p, k)),
        (0..n).prop_map(SceneEdit::Remove),
        (0..n, 0..n).prop_map(|(a, b)| SceneEdit::Swap(a, b)),
    ];
    proptest::collection::vec(edit, 1..4)
}

fn mutate_scene(text: &str, edits: &[SceneEdit]) -> String {
    let mut value: Value = serde_json::from_str(text).unwrap();
    for e in edits {
        let mut all = Vec::new();
        paths(&value, &mut Vec::new(), &mut all);
        let pick = |k: usize| all[k % all.len()].clone();
        match *e {
            SceneEdit::Replace(p, k) => *at(&mut value, &pick(p)) = bad_values()[k].clone(),
            SceneEdit::Remove(p) => {
                let path = pick(p);
                if let Some((last, parent)) = path.split_last() {
                    match (at(&mut value, parent), last) {
                        (Value::Object(map), Value::String(k)) => {
                            map.remove(k);
                        }
                        (Value::Array(items), k) => {
                            items.remove(k.as_u64().unwrap() as usize);
                        }
                        _ => {}
                    }
                }
            }
            SceneEdit::Swap(a, b) => {
                let (a, b) = (pick(a), pick(b));
                // Not a value with one inside the other.
                if !a.starts_with(&b) && !b.starts_with(&a) {
                    let x = at(&mut value, &a).take();
                    let y = std::mem::replace(at(&mut value, &b), x);
                    *at(&mut value, &a) = y;
                }
            }
        }
    }
    value.to_string()
}

fn corpus() -> &'static Path {
    Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../raytrace/tests/broken"
    ))
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn the_obj_reader_never_panics_on_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        check_obj(&String::from_utf8_lossy(&bytes))?;
    }

    #[test]
    fn the_obj_reader_refuses_or_gives_a_valid_mesh_for_mutated_files(edits in edits(), teapot in any::<bool>()) {
        let text = if teapot { read("shading/assets/teapot-lowpoly.obj") } else { SMALL_OBJ.to_owned() };
        check_obj(&mutate(&text, &edits))?;
    }

    #[test]
    fn the_bpt_reader_never_panics_on_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        check_bpt(&String::from_utf8_lossy(&bytes))?;
    }

    #[test]
    fn the_bpt_reader_refuses_or_gives_finite_patches_for_mutated_files(edits in edits()) {
        check_bpt(&mutate(shading::teapot::TEAPOT_BPT, &edits))?;
    }

    #[test]
    fn the_strips_reader_never_panics_on_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        check_strips(&String::from_utf8_lossy(&bytes))?;
    }

    #[test]
    fn the_strips_reader_refuses_or_reads_back_what_it_writes_for_mutated_files(edits in edits()) {
        let mesh = Mesh::from_obj_str(SMALL_OBJ, "pyramid.obj").unwrap();
        let strips = realtime::strips::stripify(&mesh);
        let identity: Vec<u32> = (0..mesh.positions.len() as u32).collect();
        let text = realtime::strips::to_text(&strips, &identity, "the pyramid");
        check_strips(&mutate(&text, &edits))?;
    }
}

proptest! {
    #![proptest_config(config(128))]

    #[test]
    fn the_scene_reader_never_panics_on_arbitrary_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        check_scene(&String::from_utf8_lossy(&bytes), corpus())?;
    }

    #[test]
    fn the_scene_reader_refuses_or_renders_finite_pixels_for_mutated_values(edits in scene_edits(), spheres in any::<bool>()) {
        let text = if spheres { read("raytrace/assets/spheres.json") } else { read("raytrace/tests/broken/valid.json") };
        check_scene(&mutate_scene(&text, &edits), corpus())?;
    }

    #[test]
    fn the_scene_reader_refuses_or_renders_finite_pixels_for_mutated_text(edits in edits()) {
        check_scene(&mutate(&read("raytrace/tests/broken/valid.json"), &edits), corpus())?;
    }
}

/// A random valid scene: spheres and maybe a plane, point and area lights, any materials in range.
fn random_scene() -> impl Strategy<Value = Value> {
    let v3 = |r: f32| [-r..r, -r..r, -r..r];
    let material = (
        [0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0],
        [0.0f32..1.0, 0.0f32..1.0, 0.0f32..1.0, 0.0f32..200.0, 0.0f32..1.0, 0.0f32..1.0],
        1.0f32..2.5,
    )
        .prop_map(|(color, [ka, kd, ks, n, kr, kt], eta)| {
            json!({"color": color, "Ka": ka, "Kd": kd, "Ks": ks, "n": n, "ks": kr, "kt": kt, "eta": eta})
        });
    let sphere = (v3(3.0), 0.01f32..2.0, 0..3usize)
        .prop_map(|(c, r, m)| json!({"type": "sphere", "center": c, "radius": r, "material": format!("m{m}")}));
    let light = prop_oneof![
        (v3(6.0), [0.0f32..2.0, 0.0f32..2.0, 0.0f32..2.0])
            .prop_map(|(p, i)| json!({"type": "point", "position": p, "intensity": i})),
        (v3(6.0), v3(1.0), v3(1.0), 1..4u32, 1..4u32).prop_map(|(c, u, v, su, sv)| {
            json!({"type": "area", "corner": c, "edge_u": u, "edge_v": v, "samples_u": su, "samples_v": sv, "intensity": [1, 1, 1]})
        }),
    ];
    (
        (v3(8.0), v3(2.0), v3(1.0), 1.0f32..170.0),
        (1..6u32, 0.0f32..0.1, any::<bool>()),
        proptest::collection::vec(material, 3),
        proptest::collection::vec(sphere, 0..5),
        proptest::option::of((v3(2.0), v3(1.0))),
        proptest::collection::vec(light, 0..3),
    )
        .prop_map(|((eye, look_at, up, vfov), (depth, min_weight, ss3), materials, mut objects, plane, lights)| {
            if let Some((point, normal)) = plane {
                objects.push(json!({"type": "plane", "point": point, "normal": normal, "material": "m0",
                    "texture": {"type": "checker", "color_a": [1, 1, 1], "color_b": [0, 0, 0]}}));
            }
            json!({
                "image": {"width": 6, "height": 4},
                "camera": {"type": "perspective", "eye": eye, "look_at": look_at, "up": up, "vfov_deg": vfov},
                "render": {"max_depth": depth, "min_weight": min_weight, "ray_epsilon": 1e-4,
                    "shadow_epsilon": 1e-3, "supersampling": if ss3 { "ss3" } else { "none" }},
                "ambient_light": [0.2, 0.2, 0.2],
                "background": [0.1, 0.1, 0.3],
                "lights": lights,
                "materials": {"m0": materials[0], "m1": materials[1], "m2": materials[2]},
                "objects": objects,
            })
        })
}

proptest! {
    #![proptest_config(config(48))]

    /// Section 5.3's tracer, on any scene the reader accepts: no NaN or infinity reaches a pixel.
    #[test]
    fn no_pixel_of_a_random_valid_scene_is_nan_or_infinite(scene in random_scene()) {
        let text = scene.to_string();
        let file = SceneFile::parse(&text, "random.json").unwrap();
        match file.build("random.json", Path::new("."), &SceneConfig::default()) {
            Ok(scene) => {
                let rendered = scene.render(&RenderConfig { threads: Some(1), progress: false });
                prop_assert!(rendered.image.as_raw().iter().all(|c| c.is_finite()), "{text}");
            }
            // Only a degenerate camera (eye at look_at, up along the view), a zero normal or a
            // zero-area light may be refused: the values are otherwise in range.
            Err(e) => prop_assert!(
                e.field == "camera" || e.field.ends_with(".normal") || e.field.ends_with(".edge_u"),
                "{e}"
            ),
        }
    }
}

#[test]
fn a_zero_length_normal_in_an_obj_is_an_error_and_a_long_one_is_made_unit() {
    let e = Mesh::from_obj_str(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n",
        "z.obj",
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "z.obj:4: a normal `vn x y z` of length zero has no direction"
    );
    let mesh = Mesh::from_obj_str(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1e30\nf 1//1 2//1 3//1\n",
        "z.obj",
    )
    .unwrap();
    assert_eq!(mesh.normals.unwrap(), vec![Vec3::Z; 3]);
}
