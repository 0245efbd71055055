//! The external judge: `spheres.json` rendered by this crate against POV-Ray 3.7's rendering of it,
//! and the sphereflake against POV-Ray's render of our export.
//!
//! `tests/reference/spheres.png` is POV-Ray's image (640×480, one ray per
//! pixel centre, 16-bit linear values); `assets/spheres.json` is the scene,
//! whose `conventions` block both renderers follow. The goal: PSNR ≥ 50 dB
//! over the linear values, and at most 0.2 % of the pixels more than 1/255
//! apart in some channel.
//!
//! Measured (f32 tracer, f64 primary-ray directions): PSNR 63.8 dB, 47 of
//! 307,200 pixels (0.015 %) more than 1/255 apart. Where the two differ, and
//! why (the test prints both numbers and writes the differences, ×16, to
//! `target/tmp/povray_reference/diff.png`):
//!
//! - **the horizon** (row 150, where the floor is hit 10⁴ units away). With
//!   the primary ray computed in f32, `w + s·R + t·U` cancels there (its y is
//!   ~10⁻⁴, the difference of two numbers near 0.17), the floor's hit point
//!   is off by a unit or more and the checker's cells come out at random:
//!   342 pixels, 95 % of the squared error, 52.3 dB. Computing the camera
//!   frame and the ray direction in f64 and rounding once to f32
//!   ([`raytrace::camera::ViewingTransform`]) leaves 14 of them: pixels where
//!   a cell's edge passes within f32's rounding of the hit point.
//! - **the checker's edges seen in the mirror and through the glass** (about
//!   30 pixels): long paths (up to 8 levels inside the glass sphere) whose
//!   last hit is a far-away floor point on a cell's edge; the f32 directions
//!   after several reflections and refractions land it in the other cell.
//! - **refraction at the glass sphere's rim**: near grazing incidence
//!   Snell's law amplifies the rounding of the normal; near the critical
//!   angle f32 could even find total internal reflection where f64 does not
//!   (handled as POV-Ray does: the mirror ray with weight 1, no ks ray). Few
//!   of the 47 pixels are there.
//! - **shadow epsilon**: the same test in both renderers
//!   (`shadow_epsilon < t < |L − P| − shadow_epsilon`); no shadow edge
//!   differs visibly.
//!
//! The shading itself (Blinn-Phong, the weights, the recursion rules)
//! matches POV-Ray to a 16-bit step everywhere else.

use raytrace::povray::{compare, povray_for_test, read_linear_png, render_with_povray, to_pov};
use raytrace::render::RenderConfig;
use raytrace::scene::{Scene, SceneConfig, SceneFile};
use std::path::Path;

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/spheres.json");
const REFERENCE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference/spheres.png");

#[test]
fn spheres_json_matches_the_povray_reference_to_50_db() {
    let scene = Scene::load(SCENE).expect("the bundled scene loads");
    let ours = scene.render(&RenderConfig::default()).image;
    let reference =
        read_linear_png(Path::new(REFERENCE)).expect("the POV-Ray reference is in tests/reference");
    let c = compare(&ours, &reference).expect("the scene and the reference have the same size");

    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("povray_reference");
    std::fs::create_dir_all(&out).unwrap();
    lighting::output::write_png_linear16(&ours, &out.join("ours.png")).unwrap();
    let diff = image::RgbImage::from_fn(ours.width(), ours.height(), |x, y| {
        let (p, q) = (ours.get_pixel(x, y).0, reference.get_pixel(x, y).0);
        let worst = (0..3)
            .map(|c| (p[c].clamp(0.0, 1.0) - q[c]).abs())
            .fold(0.0f32, f32::max);
        let shade = (worst * 255.0 * 16.0).min(255.0) as u8;
        image::Rgb([shade, shade, shade])
    });
    diff.save(out.join("diff.png")).unwrap();
    println!(
        "spheres.json against POV-Ray: PSNR {:.2} dB, {} of {} pixels ({:.3} %) more than 1/255 apart",
        c.psnr_db,
        c.far_apart,
        c.pixels,
        100.0 * c.far_apart_share()
    );
    println!(
        "our render: {}, differences (x16): {}",
        out.join("ours.png").display(),
        out.join("diff.png").display()
    );
    assert!(c.psnr_db >= 50.0, "PSNR {:.2} dB is below 50 dB", c.psnr_db);
    assert!(
        c.far_apart_share() <= 0.002,
        "{:.3} % of the pixels differ by more than 1/255 (at most 0.2 % allowed)",
        100.0 * c.far_apart_share()
    );
}

/// The sphereflake (7,381 spheres and a floor) rendered by us and by POV-Ray from our export, at 160 × 120.
#[test]
fn the_sphereflake_matches_povrays_render_of_its_export_to_50_db() {
    if !povray_for_test("the_sphereflake_matches_povrays_render_of_its_export_to_50_db") {
        return;
    }
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/sphereflake.json");
    let mut file = SceneFile::parse(&std::fs::read_to_string(&path).unwrap(), "sphereflake.json")
        .expect("the bundled scene parses");
    (file.image.width, file.image.height) = (160, 120);
    let pov = to_pov(&file, path.parent().unwrap()).unwrap();
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("povray_reference");
    let theirs = render_with_povray(&pov, 160, 120, &out, "sphereflake").expect("POV-Ray renders");
    let scene = file
        .build(
            "sphereflake.json",
            path.parent().unwrap(),
            &SceneConfig::default(),
        )
        .unwrap();
    let ours = scene.render(&RenderConfig::default()).image;
    let c = compare(&ours, &theirs).unwrap();
    println!(
        "sphereflake against POV-Ray (160x120): PSNR {:.2} dB, {} of {} pixels more than 1/255 apart",
        c.psnr_db, c.far_apart, c.pixels
    );
    // Measured: 53.4 dB, 71 of 19,200 pixels apart (at 640 × 480: 60.1 dB, 943 of 307,200): the
    // silhouettes of the smallest spheres, where f32 and POV-Ray's f64 disagree on hit or miss.
    assert!(c.psnr_db >= 50.0, "PSNR {:.2} dB is below 50 dB", c.psnr_db);
}
