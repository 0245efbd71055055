//! Exporting a scene file to POV-Ray's scene description language, and running POV-Ray on it.
//!
//! POV-Ray 3.7 is the external judge of this crate (`tests/povray_reference.rs`):
//! the same scene, rendered by both, must give the same image. [`to_pov`]
//! writes a [`SceneFile`] as a `.pov` file set up to compute the chapter's
//! model and nothing else, and [`render_with_povray`] runs the `povray`
//! program on it and reads its image back as linear values.
//!
//! How each part of the scene file is written, and why:
//!
//! | scene file | POV-Ray | note |
//! |---|---|---|
//! | `camera` | `location`, `look_at`, `sky`, `right -x*W/H`, `angle` | POV-Ray's `angle` is the *horizontal* field of view, `2·atan(tan(vfov/2)·W/H)`; POV-Ray's frame is left-handed, and `right -x` (a negative right vector) makes it our right-handed one, so the image is not mirrored. [`CameraForm::ExactFrame`] writes our f64 frame instead |
//! | `render.max_depth`, `min_weight` | `max_trace_level`, `adc_bailout` | POV-Ray counts the primary ray as level 1 and compares the product of the weights with `adc_bailout`, as we do |
//! | `render.ray_epsilon`, `shadow_epsilon` | none | fixed inside POV-Ray; the scene files use POV-Ray's values (10⁻⁴ and 10⁻³) |
//! | `ambient_light`, `background` | `ambient_light`, `background` | `assumed_gamma 1.0`: linear values throughout |
//! | a point light | `light_source` | no `fade_distance`, so no attenuation; shadows on |
//! | Ka, Kd | `ambient`, `diffuse` | divided by `1 − kt` for a transparent material (see below) |
//! | Ks, n | `specular Ks roughness 1/n` | POV-Ray's `specular` is Blinn's `(N·H)^(1/roughness)` in the light's colour; no `phong`, `brilliance 1`, no `metallic` |
//! | ks | `reflection { ks }` | constant: no `fresnel`, no `metallic`, `conserve_energy` off |
//! | kt, eta | `pigment { rgbt <C, kt> }`, `interior { ior eta }` | the transmitted ray weighted by `transmit` = kt, not filtered by C |
//! | checker | `pigment { checker rgb a, rgb b }` | POV-Ray's checker is the unit-cube checker of the conventions, first colour on the even cells |
//! | a mesh, Bezier patches | `mesh2` with `normal_vectors` | the triangles and vertex normals this crate traces, written out; Bezier patches cut by the object's `tessellation` ([`crate::mesh::tessellate_patches`], the triangles of POV-Ray's own `bicubic_patch { type 1 u_steps a v_steps b }`) |
//! | a sphereflake | `union` of its `sphere`s | one texture for all; POV-Ray splits the union into its own bounding hierarchy |
//! | `render.accelerator` | none | POV-Ray has its own (a bounding volume hierarchy); every structure of ours gives the same image |
//!
//! Two places where POV-Ray's model is not the chapter's, and how the export
//! makes them agree:
//!
//! - **Transparency dims the local colour.** POV-Ray scales a surface's
//!   ambient and diffuse terms by its opacity, `1 − transmit`, so that a
//!   fully transparent pigment has no colour of its own; the chapter adds
//!   `Ka·Ia·C + Kd·…` unscaled beside `kt·I_t`. The export writes
//!   `ambient Ka/(1 − kt)` and `diffuse Kd/(1 − kt)`, which POV-Ray scales
//!   back to Ka and Kd. (For kt ≥ 1 with Ka or Kd > 0 there is no such
//!   setting; the export then keeps Ka and Kd and POV-Ray's image is darker
//!   there.) The highlight and the reflection are not scaled by POV-Ray.
//! - **Transparent objects cast filtered shadows.** POV-Ray lets a shadow
//!   ray through a transparent surface with the light multiplied by
//!   `transmit`; the chapter's shadow rays stop at any object (5.16). The
//!   export gives a transparent object `no_shadow` and adds a copy of it,
//!   opaque and `no_image no_reflection`, that only casts the shadow (POV-Ray
//!   hides a `no_image` object from primary and refracted rays and a
//!   `no_reflection` one from every ray that has been reflected).

use crate::camera::ViewingTransform;
use crate::scene::{LightSpec, ObjectSpec, SceneError, SceneFile, TextureSpec};
use glam::{DVec3, Mat3, Mat4, Vec3};
use lighting::output::LinearImage;
use shading::camera::Camera;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The POV-Ray program [`render_with_povray`] runs: `povray`, looked up on `PATH`.
pub const POVRAY: &str = "povray";

/// A vector as POV-Ray writes it: `<x, y, z>`.
fn v3(v: [f32; 3]) -> String {
    format!("<{}, {}, {}>", v[0], v[1], v[2])
}

/// A double-precision vector, with every digit (the camera's frame).
fn dv3(v: DVec3) -> String {
    format!("<{:?}, {:?}, {:?}>", v.x, v.y, v.z)
}

/// Writes `scene` in POV-Ray's scene description language, set up to compute the chapter's model and nothing else.
///
/// See the module doc for how each part is written. `base` is the folder
/// that the scene's mesh files are relative to (the scene file's folder).
/// Fails, naming the field, if the camera is degenerate or a mesh file
/// cannot be read. Meshes are written triangle by triangle, so a `.pov` of
/// the teapot is a few megabytes.
///
/// ```
/// use raytrace::povray::to_pov;
/// use raytrace::scene::SceneFile;
/// // The assets are found when the program runs, from the current folder up to the workspace.
/// let path = lighting::output::assets_dir("raytrace").unwrap().join("spheres.json");
/// let scene = SceneFile::parse(&std::fs::read_to_string(&path).unwrap(), "spheres.json").unwrap();
/// let pov = to_pov(&scene, ".".as_ref()).unwrap();
/// assert!(pov.contains("max_trace_level 8"));
/// assert!(pov.contains("specular 0.6 roughness 0.016666"));
/// assert!(pov.contains("rgbt <1, 1, 1, 0.9>")); // the glass: kt = 0.9
/// ```
#[doc(alias = "POV-Ray")]
pub fn to_pov(scene: &SceneFile, base: &Path) -> Result<String, SceneError> {
    to_pov_with(scene, base, CameraForm::LookAtAngle)
}

/// How [`to_pov_with`] writes the camera.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum CameraForm {
    /// `location`, `look_at`, `sky`, `right -x*W/H` and the horizontal `angle`:
    /// how a POV-Ray user writes it, and how `shared/scenes/spheres.png` was
    /// made (this form reproduces that image to within one 16-bit step). POV-Ray builds
    /// the frame itself, in f64 from the decimal inputs.
    #[default]
    LookAtAngle,
    /// `location`, `direction`, `right`, `up`: the frame of
    /// [`crate::camera::ViewingTransform`] written to every digit, so both
    /// renderers shoot the same primary rays (from the f32 inputs our tracer
    /// reads). It removes the few horizon pixels where the two frames' last
    /// bits put a far floor hit in another checker cell.
    ExactFrame,
}

/// [`to_pov`] with the camera written in the given [`CameraForm`].
pub fn to_pov_with(scene: &SceneFile, base: &Path, form: CameraForm) -> Result<String, SceneError> {
    let name = scene.name.as_deref().unwrap_or("scene");
    let error = |field: String, problem: String| SceneError {
        file: name.to_owned(),
        field,
        position: None,
        problem,
    };
    let mut pov = String::new();
    let w = &mut pov;
    let _ = writeln!(
        w,
        "// {name}: exported by raytrace::povray::to_pov, for POV-Ray 3.7.\n\
         // Render with one ray through each pixel centre and linear 16-bit output:\n\
         //   povray +I{name}.pov +O{name}.png +W{} +H{} -A +FN16 File_Gamma=1.0 Display=off\n\
         #version 3.7;\n",
        scene.image.width, scene.image.height
    );

    let r = &scene.render;
    let _ = writeln!(
        w,
        "global_settings {{\n  assumed_gamma 1.0\n  max_trace_level {}\n  adc_bailout {}\n  ambient_light rgb {}\n}}\n",
        r.max_depth,
        r.min_weight,
        v3(scene.ambient_light)
    );
    let _ = writeln!(w, "background {{ rgb {} }}\n", v3(scene.background));

    // The camera: the exact frame of our viewing transform.
    let c = &scene.camera;
    let camera = Camera {
        look_from: Vec3::from_array(c.eye),
        look_at: Vec3::from_array(c.look_at),
        vup: Vec3::from_array(c.up),
        vfov: c.vfov_deg,
        ..Camera::default()
    };
    let view = ViewingTransform::new(&camera, scene.image.width, scene.image.height)
        .map_err(|p| error("camera".into(), p.to_string()))?;
    let aspect = f64::from(scene.image.width) / f64::from(scene.image.height);
    let hfov = 2.0
        * ((0.5 * f64::from(c.vfov_deg).to_radians()).tan() * aspect)
            .atan()
            .to_degrees();
    let _ = match form {
        CameraForm::LookAtAngle => writeln!(
            w,
            "// POV-Ray's angle is the horizontal field of view, 2·atan(tan(vfov/2)·W/H) for vfov = {}°;\n\
             // `right -x*W/H` turns POV-Ray's left-handed frame into our right-handed one (not mirrored).\n\
             camera {{\n  perspective\n  location {}\n  look_at {}\n  sky {}\n  up y\n  right -x*{}/{}\n  angle {hfov:?}\n}}\n",
            c.vfov_deg,
            v3(c.eye),
            v3(c.look_at),
            v3(c.up),
            scene.image.width,
            scene.image.height,
        ),
        CameraForm::ExactFrame => writeln!(
            w,
            "// The frame of raytrace's viewing transform, to every digit: the same camera as\n\
             // location {} look_at {} sky {} right -x*{}/{} angle {hfov:?}\n\
             camera {{\n  perspective\n  location {}\n  direction {}\n  right {}\n  up {}\n}}\n",
            v3(c.eye),
            v3(c.look_at),
            v3(c.up),
            scene.image.width,
            scene.image.height,
            dv3(view.eye),
            dv3(view.w),
            dv3(view.right_span),
            dv3(view.up_span),
        ),
    };

    let mut lights = Vec::new();
    for light in &scene.lights {
        match *light {
            LightSpec::Point {
                position,
                intensity,
            } => lights.push((Vec3::from_array(position), Vec3::from_array(intensity))),
            LightSpec::Area {
                corner,
                edge_u,
                edge_v,
                samples_u,
                samples_v,
                intensity,
            } => {
                let area = crate::tracer::AreaLight {
                    corner: Vec3::from_array(corner),
                    edge_u: Vec3::from_array(edge_u),
                    edge_v: Vec3::from_array(edge_v),
                    samples_u,
                    samples_v,
                    intensity: Vec3::from_array(intensity),
                };
                for l in area.point_lights() {
                    if let lighting::Light::Point {
                        position,
                        intensity,
                    } = l
                    {
                        lights.push((position, intensity));
                    }
                }
            }
        }
    }
    for (position, intensity) in lights {
        let _ = writeln!(
            w,
            "light_source {{ {} color rgb {} }}",
            v3(position.to_array()),
            v3(intensity.to_array())
        );
    }
    let _ = writeln!(w);

    // One texture per material.
    for (key, m) in &scene.materials {
        // POV-Ray scales ambient and diffuse by 1 − transmit: undo it where possible.
        let opacity = if m.k_t < 1.0 { 1.0 - m.k_t } else { 1.0 };
        let mut finish = format!(
            "ambient {} diffuse {} specular {}",
            m.k_a / opacity,
            m.k_d / opacity,
            m.k_s
        );
        if m.k_s > 0.0 && m.n > 0.0 {
            let _ = write!(finish, " roughness {}", 1.0 / m.n);
        }
        if m.k_r > 0.0 {
            let _ = write!(finish, " reflection {{ {} }}", m.k_r);
        }
        let _ = writeln!(
            w,
            "#declare Finish_{key} = finish {{ {finish} }}\n\
             #declare Interior_{key} = interior {{ ior {} }}",
            m.eta
        );
    }
    let _ = writeln!(w);

    for (k, object) in scene.objects.iter().enumerate() {
        let key = object.material();
        let m = scene.materials.get(key).ok_or_else(|| {
            error(
                format!("objects[{k}].material"),
                format!("unknown material `{key}`"),
            )
        })?;
        let transparent = m.k_t > 0.0;
        let pigment = match object {
            ObjectSpec::Plane {
                texture: Some(TextureSpec::Checker { color_a, color_b }),
                ..
            } => format!(
                "checker rgbt {}, rgbt {}",
                rgbt(*color_a, m.k_t),
                rgbt(*color_b, m.k_t)
            ),
            _ => format!("rgbt {}", rgbt(m.color, m.k_t)),
        };
        let shape = match object {
            ObjectSpec::Plane { point, normal, .. } => {
                let n = Vec3::from_array(*normal).normalize();
                let d = Vec3::from_array(*point).dot(n);
                format!("plane {{ {}, {d}", v3(n.to_array()))
            }
            ObjectSpec::Sphere { center, radius, .. } => {
                format!("sphere {{ {}, {radius}", v3(*center))
            }
            ObjectSpec::Mesh {
                file,
                transform_to_world,
                ..
            } => {
                let mesh = shading::Mesh::load_obj(base.join(file))
                    .map_err(|e| error(format!("objects[{k}].file"), e.to_string()))?;
                let mesh = match transform_to_world {
                    Some(t) => mesh.transform(t.matrix()),
                    None => mesh,
                };
                mesh2(mesh)
            }
            ObjectSpec::BezierPatches {
                file,
                transform_to_world,
                tessellation,
                ..
            } => {
                let steps = tessellation.unwrap_or_default();
                let patches = shading::teapot::load_bpt(base.join(file))
                    .map_err(|e| error(format!("objects[{k}].file"), e.to_string()))?;
                let mesh = crate::mesh::tessellate_patches(&patches, steps.u_steps, steps.v_steps);
                // shading's loader turns the file y up; the scene's transform expects the file's z up.
                let y_up_to_file = Mat4::from_mat3(Mat3::from_cols(Vec3::X, Vec3::Z, Vec3::NEG_Y));
                mesh2(mesh.transform(transform_to_world.matrix() * y_up_to_file))
            }
            ObjectSpec::Sphereflake {
                center,
                radius,
                levels,
                ..
            } => {
                let spheres = crate::sphereflake::sphereflake(
                    Vec3::from_array(*center),
                    *radius,
                    (*levels).min(crate::sphereflake::MAX_LEVELS),
                );
                let mut union = String::from("union {");
                for sphere in spheres {
                    let _ = write!(
                        union,
                        "\n  sphere {{ {}, {} }}",
                        v3(sphere.center.to_array()),
                        sphere.radius
                    );
                }
                union
            }
        };
        let _ = writeln!(
            w,
            "// objects[{k}]: {key}\n{shape}\n  texture {{ pigment {{ {pigment} }} finish {{ Finish_{key} }} }}\n  interior {{ Interior_{key} }}{}\n}}",
            if transparent { "\n  no_shadow" } else { "" }
        );
        if transparent {
            // The opaque twin that casts the chapter's hard shadow, seen by shadow rays only.
            let _ = writeln!(
                w,
                "// objects[{k}]'s shadow: opaque, seen by shadow rays only\n{shape}\n  pigment {{ rgb 0 }}\n  no_image no_reflection\n}}"
            );
        }
    }
    Ok(pov)
}

/// `<r, g, b, t>` for a colour and a transmit value.
fn rgbt(c: [f32; 3], t: f32) -> String {
    format!("<{}, {}, {}, {t}>", c[0], c[1], c[2])
}

/// A mesh as an open `mesh2 { ... ` block (vertex normals computed if it has none).
fn mesh2(mesh: shading::Mesh) -> String {
    let mesh = if mesh.normals.is_some() {
        mesh
    } else {
        mesh.with_vertex_normals(shading::vertex_normals::NormalWeighting::Angle)
    };
    let mut s = String::from("mesh2 {\n  vertex_vectors {\n    ");
    let _ = write!(s, "{}", mesh.positions.len());
    for p in &mesh.positions {
        let _ = write!(s, ",\n    {}", v3(p.to_array()));
    }
    let normals = mesh.normals.as_deref().unwrap_or(&[]);
    let _ = write!(s, "\n  }}\n  normal_vectors {{\n    {}", normals.len());
    for n in normals {
        let _ = write!(s, ",\n    {}", v3(n.to_array()));
    }
    let _ = write!(s, "\n  }}\n  face_indices {{\n    {}", mesh.triangles.len());
    for [a, b, c] in &mesh.triangles {
        let _ = write!(s, ",\n    <{a}, {b}, {c}>");
    }
    s.push_str("\n  }");
    s
}

/// Why POV-Ray produced no image.
#[derive(Debug)]
pub enum PovrayError {
    /// The `povray` program is not installed (not found on `PATH`).
    NotInstalled,
    /// A file could not be written or read; the operating system's message.
    Io(String),
    /// POV-Ray ran but failed: its exit status and the end of its messages.
    Failed {
        /// The exit status.
        status: String,
        /// The last lines POV-Ray wrote on stderr.
        messages: String,
    },
    /// POV-Ray's PNG could not be decoded.
    Image(String),
}

impl std::fmt::Display for PovrayError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PovrayError::NotInstalled => write!(f, "{POVRAY} is not installed"),
            PovrayError::Io(e) => write!(f, "{e}"),
            PovrayError::Failed { status, messages } => {
                write!(f, "{POVRAY} failed ({status}):\n{messages}")
            }
            PovrayError::Image(e) => write!(f, "cannot read POV-Ray's image: {e}"),
        }
    }
}

impl std::error::Error for PovrayError {}

/// Whether the `povray` program can be run (it answers `povray --version`).
pub fn povray_installed() -> bool {
    Command::new(POVRAY)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success() || !o.stdout.is_empty() || !o.stderr.is_empty())
}

/// Whether a test that needs `povray` can run; `test` names it in the message.
///
/// `true` where `povray` is installed. Where it is missing the test must say
/// so and stop, never pass as if it had compared: it prints `skipped: …`,
/// unless the environment variable `CI` is `true` (`.ci/run` installs
/// povray, so there a missing one is a broken machine), where it panics so
/// that the test fails. See [`skip_or_fail`] for the rule itself.
pub fn povray_for_test(test: &str) -> bool {
    let ci = std::env::var("CI").ok();
    match skip_or_fail(povray_installed(), ci.as_deref(), POVRAY, test) {
        Ok(run) => run,
        Err(message) => panic!("{message}"),
    }
}

/// The rule of a test that needs an external `program`: run it (`Ok(true)`)
/// where the program is `installed`, else skip it with a printed message
/// (`Ok(false)`), except under `CI=true`, where it is an error.
///
/// ```
/// use raytrace::povray::skip_or_fail;
/// assert_eq!(skip_or_fail(true, Some("true"), "povray", "t"), Ok(true));
/// assert_eq!(skip_or_fail(false, None, "povray", "t"), Ok(false));
/// assert!(skip_or_fail(false, Some("true"), "povray", "t").unwrap_err().contains("CI=true"));
/// ```
pub fn skip_or_fail(
    installed: bool,
    ci: Option<&str>,
    program: &str,
    test: &str,
) -> Result<bool, String> {
    if installed {
        Ok(true)
    } else if ci == Some("true") {
        Err(format!(
            "{test} needs `{program}`, which is not installed, and CI=true: \
             install it (.ci/run does) rather than skip the comparison"
        ))
    } else {
        println!("skipped: {test} needs `{program}`, which is not installed (.ci/run installs it)");
        Ok(false)
    }
}

/// Renders POV-Ray scene text at `width × height` with the `povray` program and returns the image as linear values.
///
/// Writes `<stem>.pov` and `<stem>.png` into `dir` and runs, in `dir` (so
/// that POV-Ray's file-access rules allow it),
/// `povray +I<stem>.pov +O<stem>.png +W<width> +H<height> -A +FN16 File_Gamma=1.0 -D`
/// on one thread (`+WT1`, so that the run is the same on any machine): one
/// ray through each pixel centre, no anti-aliasing, a 16-bit PNG of
/// linear values.
///
/// Fails with [`PovrayError::NotInstalled`] when there is no `povray`.
pub fn render_with_povray(
    pov: &str,
    width: u32,
    height: u32,
    dir: &Path,
    stem: &str,
) -> Result<LinearImage, PovrayError> {
    let io = |e: std::io::Error| PovrayError::Io(format!("{}: {e}", dir.display()));
    std::fs::create_dir_all(dir).map_err(io)?;
    let input: PathBuf = dir.join(format!("{stem}.pov"));
    let output: PathBuf = dir.join(format!("{stem}.png"));
    std::fs::write(&input, pov).map_err(io)?;
    let _ = std::fs::remove_file(&output);
    let run = Command::new(POVRAY)
        .current_dir(dir)
        .arg(format!("+I{stem}.pov"))
        .arg(format!("+O{stem}.png"))
        .arg(format!("+W{width}"))
        .arg(format!("+H{height}"))
        .args(["-A", "+FN16", "File_Gamma=1.0", "-D", "+WT1"])
        .output();
    let run = match run {
        Ok(run) => run,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(PovrayError::NotInstalled);
        }
        Err(e) => return Err(io(e)),
    };
    if !run.status.success() || !output.exists() {
        let messages = String::from_utf8_lossy(&run.stderr);
        let tail: Vec<&str> = messages.lines().rev().take(20).collect();
        return Err(PovrayError::Failed {
            status: run.status.to_string(),
            messages: tail.into_iter().rev().collect::<Vec<_>>().join("\n"),
        });
    }
    read_linear_png(&output).map_err(PovrayError::Image)
}

/// Reads a PNG as linear values in `[0, 1]`: a 16-bit linear PNG (POV-Ray's with `+FN16
/// File_Gamma=1.0`, ours with `--linear`) as it is, each sample divided by 65535.
pub fn read_linear_png(path: &Path) -> Result<LinearImage, String> {
    let png = image::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let rgb16 = png.to_rgb16();
    Ok(LinearImage::from_fn(
        rgb16.width(),
        rgb16.height(),
        |x, y| image::Rgb(rgb16.get_pixel(x, y).0.map(|c| f32::from(c) / 65535.0)),
    ))
}

/// How far apart two linear images are: the judge's two numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImageComparison {
    /// `10·log10(1 / MSE)` over every channel of every pixel, values clamped to `[0, 1]`
    /// (infinite for identical images).
    pub psnr_db: f64,
    /// Pixels more than 1/255 apart in some channel.
    pub far_apart: usize,
    /// All pixels.
    pub pixels: usize,
}

impl ImageComparison {
    /// `far_apart / pixels`.
    pub fn far_apart_share(&self) -> f64 {
        self.far_apart as f64 / self.pixels as f64
    }
}

/// Compares two linear images of the same size (ours against POV-Ray's): PSNR and the pixels more than 1/255 apart.
///
/// Returns `None` if the sizes differ.
///
/// ```
/// use raytrace::povray::compare;
/// use lighting::output::LinearImage;
/// let a = LinearImage::from_pixel(2, 1, image::Rgb([0.5; 3]));
/// let mut b = a.clone();
/// b.put_pixel(0, 0, image::Rgb([0.6, 0.5, 0.5]));
/// let c = compare(&a, &b).unwrap();
/// assert_eq!(c.far_apart, 1);
/// assert!((c.psnr_db - 27.78).abs() < 0.01); // MSE = 0.01 / 6
/// ```
#[doc(alias = "PSNR")]
pub fn compare(a: &LinearImage, b: &LinearImage) -> Option<ImageComparison> {
    if a.dimensions() != b.dimensions() {
        return None;
    }
    let (mut squared, mut far_apart) = (0.0f64, 0);
    for (p, q) in a.pixels().zip(b.pixels()) {
        let mut worst = 0.0f64;
        for c in 0..3 {
            let d = f64::from(p.0[c].clamp(0.0, 1.0)) - f64::from(q.0[c].clamp(0.0, 1.0));
            squared += d * d;
            worst = worst.max(d.abs());
        }
        if worst > 1.0 / 255.0 {
            far_apart += 1;
        }
    }
    let pixels = (a.width() * a.height()) as usize;
    Some(ImageComparison {
        psnr_db: 10.0 * (3.0 * pixels as f64 / squared).log10(),
        far_apart,
        pixels,
    })
}
