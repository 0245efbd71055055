//! # Exercise 11: POV-Ray
//!
//! **The question** (习题 11). Get POV-Ray, the free ray tracer with a
//! scene description language, install it and learn to use it. Here that
//! means: describe one of our JSON scenes (`spheres.json`) in POV-Ray's
//! language so that POV-Ray computes *our* lighting model
//! ([`export_spheres`]), render it with both programs and compare the two
//! images ([`compare`], [`render_both`], [`spheres_against_povray`]).
//! Which parts of the model carry over as they are, and which need care?
//!
//! **The answer.**
// ANSWER: ex11
//! [`raytrace::povray::to_pov`] writes the export; its module
//! doc has the whole table of what becomes what. Most of the chapter's model
//! maps one to one onto POV-Ray's keywords:
//!
//! ```text
//! I = Ka·Ia·C                      finish { ambient Ka }, global_settings { ambient_light Ia }
//!   + Σ f_i·I_i·Kd·C·(N·L_i)       finish { diffuse Kd }, light_source { P color I_i }
//!   + Σ f_i·I_i·Ks·(N·H_i)^n       finish { specular Ks roughness 1/n }   (Blinn's half vector)
//!   + ks·I_reflected               finish { reflection { ks } }           (no fresnel, no metallic)
//!   + kt·I_transmitted             pigment { rgbt <C, kt> }, interior { ior eta }
//! MAXDEPTH, THRESHOLD              global_settings { max_trace_level, adc_bailout }
//! ```
//!
//! with `assumed_gamma 1.0` (linear values throughout) and the image written
//! as a linear 16-bit PNG (`+FN16 File_Gamma=1.0`, one ray per pixel centre:
//! `-A`). Three places need care, and each was found by rendering:
//!
//! 1. *The camera.* POV-Ray's `angle` is the **horizontal** field of view:
//!    for our `vfov = 38°` at 4:3 it is `2·atan(tan 19°·4/3) = 49.32°`.
//!    POV-Ray's world is left-handed, ours right-handed; `right -x*4/3` (a
//!    right vector pointing to −x in POV-Ray's frame) makes `look_at` build
//!    our frame, so the image is not mirrored. With this camera the export
//!    of `spheres.json` renders as the shared reference
//!    `shared/scenes/spheres.png` to within one 16-bit step (140 dB): it is
//!    the setup that made the reference.
//! 2. *Transparency dims the local colour.* POV-Ray scales a surface's
//!    ambient and diffuse terms by its opacity `1 − transmit`; the chapter
//!    does not. Writing the glass's `diffuse 0.05` as it stands renders it
//!    10 times too dim in its diffuse term: against our tracer
//!    43.0 dB, 7.9 % of the pixels more than 1/255 apart. The export writes
//!    `diffuse Kd/(1 − kt)` (here 0.5) instead.
//! 3. *Transparent objects cast filtered shadows.* A POV-Ray shadow ray
//!    passes a transparent surface with the light times `transmit`; the
//!    chapter's shadow rays stop at any object (5.16), glass included. Left
//!    alone, the glass sphere's shadow is nearly white and the floor behind
//!    it is lit: 27.4 dB, 15.2 % of the pixels apart (the test
//!    `without_the_shadow_twin_povray_lets_light_through_the_glass`
//!    measures it again at 160×120). The export gives the glass `no_shadow`
//!    and adds an opaque twin with `no_image no_reflection`, which POV-Ray
//!    hides from every ray except shadow rays.
//!
//! The epsilons are not in POV-Ray's language: the scene files use POV-Ray's
//! fixed values (10⁻⁴ for secondary rays, 10⁻³ for shadow rays).
//!
//! **The comparison** (PSNR over the linear values, and the share of pixels
//! more than 1/255 apart in some channel):
//!
//! | image | PSNR | pixels > 1/255 apart |
//! |---|---|---|
//! | POV-Ray's render of the export vs the shared reference, 640×480 | 140 dB (one 16-bit step at most) | 0 |
//! | our tracer vs POV-Ray's render of the export, 640×480 | 63.8 dB | 47 (0.015 %) |
//! | the same with [`CameraForm::ExactFrame`], 640×480 | 67.2 dB | 35 (0.011 %) |
//! | our tracer vs POV-Ray, 160×120 (the test) | 64.2 dB | 2 (0.010 %) |
//!
//! What is left is f32 against f64: checker edges at the horizon and seen in
//! the mirror and through the glass, where a far floor hit lands in the
//! other cell (see `raytrace/tests/povray_reference.rs`). With
//! [`CameraForm::ExactFrame`] both programs shoot the very same primary rays
//! and the horizon pixels agree too.
// ANSWER_END: ex11
//!
//! ## Activity
//!
//! - Run `cargo test -p exercises ex11 -- --nocapture` and open
//!   `out/exercises/ex11/` : `spheres.pov` is the export, `spheres.png`
//!   POV-Ray's image, `spheres_ours.png` ours.
// ANSWER: ex11
//! - Delete the `/ (1 − kt)` in the export (edit the `.pov`: `diffuse 0.05`
//!   on the glass) and render it with `povray`: where does the glass change?
//! - Replace `right -x*4/3` by `right x*4/3`: what happens to the image, and
//!   why does POV-Ray's default camera not need the minus sign?
// ANSWER_END: ex11
//! - Render the scene of your own choosing with `povray` and with our
//!   tracer (`cargo run -p raytrace --bin render`): where do the two differ?
//! - Add `fresnel on` to the glass's `reflection { }` and `conserve_energy`:
//!   POV-Ray's more physical glass. How far from the chapter's model is it?
//!
//! ## See also
//!
//! - [`raytrace::povray`]: the exporter and the runner.
//! - `raytrace/tests/povray_reference.rs`: our tracer against the shared
//!   reference at full size.
//! - [`raytrace::scene`] and `shared/scenes/README.md`: the scene format and
//!   its conventions.

use lighting::output::LinearImage;
use raytrace::povray::{CameraForm, PovrayError, render_with_povray, to_pov_with};
use raytrace::render::RenderConfig;
use raytrace::scene::{SceneConfig, SceneError, SceneFile};
use std::path::{Path, PathBuf};

/// The scene the exercise exports: `raytrace/assets/spheres.json` of the
/// workspace the program runs in, found at run time.
///
/// # Panics
/// Outside the workspace, or if the file is missing: the exercise needs it.
pub fn scene_path() -> PathBuf {
    let assets =
        lighting::output::assets_dir("raytrace").expect("raytrace/assets of the workspace");
    assets.join("spheres.json")
}

/// How far apart two linear images are: the judge's numbers, [`raytrace::povray::ImageComparison`].
pub use raytrace::povray::ImageComparison;

/// Compares two images of the same size: PSNR and the pixels more than 1/255 apart ([`raytrace::povray::compare`]).
///
/// # Panics
/// If the sizes differ.
///
/// ```
/// use exercises::ex11::compare;
/// use lighting::output::LinearImage;
/// let a = LinearImage::from_pixel(2, 1, image::Rgb([0.5; 3]));
/// let mut b = a.clone();
/// b.put_pixel(0, 0, image::Rgb([0.6, 0.5, 0.5]));
/// let c = compare(&a, &b);
/// assert_eq!(c.far_apart, 1);
/// assert!((c.psnr_db - 27.78).abs() < 0.01); // MSE = 0.01 / 6
/// ```
pub fn compare(a: &LinearImage, b: &LinearImage) -> ImageComparison {
    // ANSWER: ex11
    raytrace::povray::compare(a, b).expect("the images differ in size")
    // ANSWER_END: ex11
}

/// Reads the scene file at `path` and sets its image size to `width × height`.
pub fn scene_at_size(path: &Path, width: u32, height: u32) -> Result<SceneFile, SceneError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| SceneError {
        file: name.clone(),
        field: String::new(),
        position: None,
        problem: e.to_string(),
    })?;
    let mut scene = SceneFile::parse(&text, &name)?;
    scene.image.width = width;
    scene.image.height = height;
    Ok(scene)
}

/// The scene rendered by our tracer and by POV-Ray (from `pov`, its export), side by side.
#[derive(Clone, Debug)]
pub struct TwoRenders {
    /// Our tracer's image.
    pub ours: LinearImage,
    /// POV-Ray's image of the export.
    pub povray: LinearImage,
    /// How far apart they are.
    pub comparison: ImageComparison,
}

/// Renders `scene` with our tracer and POV-Ray's rendering of the POV-Ray text `pov`, in `dir`.
///
/// `base` is the folder the scene's mesh files are relative to. Writes
/// `<stem>.pov`, POV-Ray's `<stem>.png` and our `<stem>_ours.png` (16-bit linear)
/// into `dir`. Fails with [`PovrayError::NotInstalled`] when there is no
/// `povray`.
///
/// # Panics
/// If the scene does not build (check it with [`SceneFile::build`] first).
pub fn render_both(
    scene: &SceneFile,
    base: &Path,
    pov: &str,
    dir: &Path,
    stem: &str,
) -> Result<TwoRenders, PovrayError> {
    // ANSWER: ex11
    let povray = render_with_povray(pov, scene.image.width, scene.image.height, dir, stem)?;
    let built = scene
        .build(stem, base, &SceneConfig::default())
        .expect("the scene builds");
    let ours = built.render(&RenderConfig::default()).image;
    lighting::output::write_png_linear16(&ours, &dir.join(format!("{stem}_ours.png")))
        .map_err(|e| PovrayError::Io(e.to_string()))?;
    let comparison = compare(&ours, &povray);
    Ok(TwoRenders {
        ours,
        povray,
        comparison,
    })
    // ANSWER_END: ex11
}

/// The exercise's scene, `spheres.json` at `width × height`, in POV-Ray's language, with the camera written in `form`.
///
/// # Panics
/// If the bundled scene does not load or export.
pub fn export_spheres(width: u32, height: u32, form: CameraForm) -> String {
    // ANSWER: ex11
    let path = &scene_path();
    let scene = scene_at_size(path, width, height).expect("spheres.json parses");
    let base = path.parent().expect("the scene is in a folder");
    to_pov_with(&scene, base, form).expect("spheres.json exports")
    // ANSWER_END: ex11
}

/// The exercise: `spheres.json` at `width × height`, exported with `form`, rendered by both programs into `out/exercises/ex11`.
pub fn spheres_against_povray(
    width: u32,
    height: u32,
    form: CameraForm,
) -> Result<TwoRenders, PovrayError> {
    // ANSWER: ex11
    let path = &scene_path();
    let scene = scene_at_size(path, width, height).expect("spheres.json parses");
    let base = path.parent().expect("the scene is in a folder");
    let pov = export_spheres(width, height, form);
    let dir = lighting::output::out_dir("exercises")
        .expect("out/ of the workspace")
        .join("ex11");
    render_both(&scene, base, &pov, &dir, "spheres")
    // ANSWER_END: ex11
}

#[cfg(test)]
mod tests {
    use super::*;
    use raytrace::povray::povray_for_test;

    fn spheres_pov() -> String {
        export_spheres(160, 120, CameraForm::LookAtAngle)
    }

    #[test]
    fn the_export_sets_up_the_chapters_model_and_nothing_else() {
        let pov = spheres_pov();
        for wanted in [
            "assumed_gamma 1.0",
            "max_trace_level 8",
            "adc_bailout 0.004",
            "ambient_light rgb <1, 1, 1>",
            // The plastic: Blinn's highlight with n = 60.
            "ambient 0.1 diffuse 0.75 specular 0.6 roughness 0.016666668",
            // The mirror: constant reflection.
            "reflection { 0.8 }",
            // The glass: diffuse 0.05 / (1 − 0.9), transmit 0.9, ior 1.5.
            "diffuse 0.49999988",
            "rgbt <1, 1, 1, 0.9>",
            "ior 1.5",
            "checker rgbt <0.85, 0.85, 0.8, 0>, rgbt <0.12, 0.12, 0.14, 0>",
            "no_shadow",
            "no_image no_reflection",
        ] {
            assert!(pov.contains(wanted), "missing `{wanted}` in\n{pov}");
        }
        for unwanted in [
            "fresnel",
            "phong",
            "metallic",
            "fade_",
            "brilliance",
            "area_light",
        ] {
            assert!(!pov.contains(unwanted), "`{unwanted}` in\n{pov}");
        }
        assert_eq!(pov.matches("light_source").count(), 2);
    }

    #[test]
    fn the_cameras_angle_is_the_horizontal_field_of_view() {
        let pov = spheres_pov();
        let angle: f64 = pov
            .lines()
            .find_map(|l| l.trim().strip_prefix("angle "))
            .expect("an angle")
            .parse()
            .unwrap();
        let vertical = 38.0f64.to_radians();
        let horizontal = angle.to_radians();
        assert!(((0.5 * horizontal).tan() - (0.5 * vertical).tan() * 160.0 / 120.0).abs() < 1e-12);
        assert!(pov.contains("right -x*160/120"));
    }

    #[test]
    fn povray_renders_the_export_as_our_tracer_does() {
        if !povray_for_test("povray_renders_the_export_as_our_tracer_does") {
            return;
        }
        let two = spheres_against_povray(160, 120, CameraForm::LookAtAngle).unwrap();
        let c = two.comparison;
        println!(
            "ours vs POV-Ray (160x120): PSNR {:.2} dB, {} of {} pixels more than 1/255 apart",
            c.psnr_db, c.far_apart, c.pixels
        );
        // Measured: 64.2 dB, 2 pixels (checker edges seen in the mirror).
        assert!(c.psnr_db >= 58.0, "PSNR {:.2} dB", c.psnr_db);
        assert!(c.far_apart_share() <= 0.002, "{} pixels apart", c.far_apart);
    }

    #[test]
    fn without_the_shadow_twin_povray_lets_light_through_the_glass() {
        if !povray_for_test("without_the_shadow_twin_povray_lets_light_through_the_glass") {
            return;
        }
        // Drop the twin and the glass's `no_shadow`: POV-Ray's own filtered shadows.
        let pov = spheres_pov();
        let start = pov
            .find("// objects[3]'s shadow")
            .expect("the glass's twin");
        let naive = pov[..start].replace("  no_shadow\n", "");
        let path = &scene_path();
        let scene = scene_at_size(path, 160, 120).unwrap();
        let dir = lighting::output::out_dir("exercises")
            .expect("out/ of the workspace")
            .join("ex11");
        let two = render_both(
            &scene,
            path.parent().unwrap(),
            &naive,
            &dir,
            "filtered_shadows",
        )
        .unwrap();
        let c = two.comparison;
        println!(
            "filtered shadows: PSNR {:.2} dB, {:.1} % of the pixels apart",
            c.psnr_db,
            100.0 * c.far_apart_share()
        );
        // Measured: 27.4 dB, 15 % (the glass's shadow and what is seen through it).
        assert!(c.psnr_db < 35.0 && c.far_apart_share() > 0.05);
        // And the floor in the glass's shadow is brighter in POV-Ray's image.
        let sum = |img: &LinearImage| img.pixels().map(|p| f64::from(p.0[1])).sum::<f64>();
        assert!(sum(&two.povray) > sum(&two.ours));
    }
}
