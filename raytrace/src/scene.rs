//! Scene files: the JSON format of `shared/scenes/README.md`, read into a [`Tracer`].
//!
//! A scene file holds the image size, the camera, the render settings
//! (MAXDEPTH, THRESHOLD, the epsilons, supersampling), the ambient light and
//! the background, the lights, the materials in the chapter's terms
//! (`color, Ka, Kd, Ks, n, ks, kt, eta`) and the objects (planes with an
//! optional checker texture, spheres, OBJ meshes, Bezier patches). Its
//! `conventions` block states every rule the renderer follows; this crate's
//! [`crate::camera`], [`crate::tracer`] and [`crate::sampling`] implement
//! them, and `tests/povray_reference.rs` checks the result against POV-Ray.
//!
//! Reading is strict, so that a typo cannot silently change the picture:
//!
//! - a key the reader does not know is an error naming it (`objects[2]:
//!   unknown field `radus``), and so is a missing key, an unknown material
//!   name, a number that is not finite, or a value out of range (a negative
//!   radius, a zero normal, a field of view of 180°);
//! - `description`, `conventions`, `meaning`, `surface` and any key ending
//!   in `_note` or `definition` are documentation, allowed at any level
//!   and ignored ([`is_documentation`]);
//! - every error names the file and the field, as `file: field: problem`
//!   (a JSON syntax error names the line and column instead).
//!
//! Bezier patches are cut into triangles by their `tessellation: { u_steps,
//! v_steps }` as POV-Ray's `bicubic_patch { type 1 u_steps a v_steps b }`
//! does ([`crate::mesh::tessellate_patches`]; 4 and 4 when absent).
//!
//! Extensions beyond the README, all optional (this crate's scene files use
//! them; the table below is the README's table completed with them):
//!
//! | field | meaning |
//! |---|---|
//! | `render.accelerator` | the acceleration structure the tracer finds its hits with (section 5.3.5): `brute_force`, `bvh_median`, `bvh_sah` (the default), `kdop3`, `kdop7`, `kdop13`, `grid`, `kdtree`, `bsp` or `octree` ([`AcceleratorKind`]); every one gives the same image |
//! | `lights`: `{ "type": "area", corner, edge_u, edge_v, samples_u, samples_v, intensity }` | a rectangle of `samples_u × samples_v` point lights ([`AreaLight`]) |
//! | `objects`: `{ "type": "sphereflake", center, radius, levels, material }` | Haines' sphereflake of `levels` levels below its root sphere ([`crate::sphereflake`]; `levels` ≤ 6) |
//! | `transform_to_world.translation` | a translation after `matrix_rows` |
//!
//! `transform_to_world` maps the *file's* coordinates to the world:
//! `world = M·p + translation`, with `M` given by its rows. For a `.bpt` file
//! these are the file's z-up coordinates (shading's loader turns them y up;
//! the reader undoes that first), so `matrix_rows: [[1,0,0],[0,0,1],[0,-1,0]]`
//! stands a z-up teapot upright in the y-up world.

use crate::accel::AcceleratorKind;
use crate::camera::ViewingTransform;
use crate::checker::Checker;
use crate::objects::Objects;
use crate::plane::Plane;
use crate::ray_tree::RayNode;
use crate::render::{RenderConfig, Rendered, render};
use crate::sampling::Sampler;
use crate::sphere::Sphere;
use crate::sphereflake::Sphereflake;
use crate::tracer::{AreaLight, HitHook, Object, TraceSettings, Tracer, World};
use glam::{Mat3, Mat4, Vec3};
use lighting::{Color, Light, Material};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};
use shading::camera::Camera;
use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};

/// A scene file could not be read: which file, which field, and what is wrong.
///
/// Displayed as `file: field: problem`, or `file:line:column: problem` for a
/// JSON syntax error.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneError {
    /// The scene file (or the name given for a string).
    pub file: String,
    /// Where in the JSON, e.g. `objects[2].radius` (empty for the whole file).
    pub field: String,
    /// The line and column of a syntax error, when known.
    pub position: Option<(usize, usize)>,
    /// What is wrong.
    pub problem: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.position, self.field.is_empty()) {
            (Some((line, column)), _) => {
                write!(f, "{}:{line}:{column}: {}", self.file, self.problem)
            }
            (None, true) => write!(f, "{}: {}", self.file, self.problem),
            (None, false) => write!(f, "{}: {}: {}", self.file, self.field, self.problem),
        }
    }
}

impl std::error::Error for SceneError {}

/// `image`: the size of the picture.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImageSpec {
    /// W, pixels.
    pub width: u32,
    /// H, pixels.
    pub height: u32,
}

/// `camera.type`: the only projection the scene files use.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CameraKind {
    /// A pinhole camera (see [`crate::camera`]).
    Perspective,
}

/// `camera`: the viewing transform's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraSpec {
    /// Always `"perspective"`.
    #[serde(rename = "type")]
    pub kind: CameraKind,
    /// E.
    pub eye: [f32; 3],
    /// The point at the image centre.
    pub look_at: [f32; 3],
    /// The world's up.
    pub up: [f32; 3],
    /// Vertical field of view, degrees.
    pub vfov_deg: f32,
}

/// `render.supersampling`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Supersampling {
    /// One ray through each pixel centre.
    None,
    /// The 3 × 3 regular grid, box-averaged.
    Ss3,
}

impl Supersampling {
    /// The sampler that implements this setting.
    pub fn sampler(self) -> Sampler {
        match self {
            Supersampling::None => Sampler::Centre,
            Supersampling::Ss3 => Sampler::SS3,
        }
    }
}

/// `render`: the recursion's limits, the epsilons and the supersampling.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RenderSpec {
    /// MAXDEPTH (the primary ray is level 1).
    pub max_depth: u32,
    /// THRESHOLD on the product of ks / kt along a path.
    pub min_weight: f32,
    /// Primary and secondary rays ignore hits closer than this.
    pub ray_epsilon: f32,
    /// Shadow rays ignore hits this close to either end.
    pub shadow_epsilon: f32,
    /// `"none"` or `"ss3"`.
    pub supersampling: Supersampling,
    /// The acceleration structure (an extension of the README; [`AcceleratorKind::default`] if absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub accelerator: Option<AcceleratorKind>,
}

/// A Bezier patch object's `tessellation`: each patch cut into `2^u_steps × 2^v_steps` sub-patches.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TessellationSpec {
    /// POV-Ray's `u_steps`: `2^u_steps` sub-patches along u.
    pub u_steps: u32,
    /// POV-Ray's `v_steps`: `2^v_steps` sub-patches along v.
    pub v_steps: u32,
}

impl Default for TessellationSpec {
    /// 4 and 4 (16 × 16 sub-patches, 512 triangles per patch): the README's value when the field is absent.
    fn default() -> Self {
        TessellationSpec {
            u_steps: 4,
            v_steps: 4,
        }
    }
}

/// The most `u_steps` or `v_steps` a scene may ask for, `8` (256 sub-patches a side: 4 million triangles for the teapot).
pub const MAX_TESSELLATION_STEPS: u32 = 8;

/// One entry of `lights`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum LightSpec {
    /// A point light; no attenuation with distance.
    Point {
        /// Where it is.
        position: [f32; 3],
        /// I_i, linear RGB.
        intensity: [f32; 3],
    },
    /// A rectangle of `samples_u × samples_v` point lights ([`AreaLight`]).
    Area {
        /// One corner.
        corner: [f32; 3],
        /// The first edge from the corner.
        edge_u: [f32; 3],
        /// The second edge from the corner.
        edge_v: [f32; 3],
        /// Point lights along `edge_u`.
        samples_u: u32,
        /// Point lights along `edge_v`.
        samples_v: u32,
        /// The whole light's intensity.
        intensity: [f32; 3],
    },
}

/// One entry of `materials`, in the chapter's terms.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// C.
    pub color: [f32; 3],
    /// Ka.
    #[serde(rename = "Ka")]
    pub k_a: f32,
    /// Kd.
    #[serde(rename = "Kd")]
    pub k_d: f32,
    /// Ks (the highlight).
    #[serde(rename = "Ks")]
    pub k_s: f32,
    /// n (the highlight's exponent).
    pub n: f32,
    /// ks (the reflected ray's weight; `Material::k_r`).
    #[serde(rename = "ks")]
    pub k_r: f32,
    /// kt (the transmitted ray's weight).
    #[serde(rename = "kt")]
    pub k_t: f32,
    /// η (index of refraction).
    pub eta: f32,
}

impl MaterialSpec {
    /// The lighting crate's material.
    pub fn material(&self) -> Material {
        Material {
            color: Vec3::from_array(self.color),
            k_a: self.k_a,
            k_d: self.k_d,
            k_s: self.k_s,
            shininess: self.n,
            k_r: self.k_r,
            k_t: self.k_t,
            eta: self.eta,
        }
    }
}

/// A plane's `texture`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum TextureSpec {
    /// The unit-cube checker ([`Checker`]).
    Checker {
        /// The colour where `floor(x) + floor(y) + floor(z)` is even.
        color_a: [f32; 3],
        /// The colour where it is odd.
        color_b: [f32; 3],
    },
}

/// `transform_to_world`: `world = M·p + translation` for the file's points `p`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TransformSpec {
    /// The 3 × 3 matrix M, row by row.
    pub matrix_rows: [[f32; 3]; 3],
    /// A translation after M (an extension of the README; default zero).
    #[serde(default)]
    pub translation: Option<[f32; 3]>,
}

impl TransformSpec {
    /// The affine matrix `p ↦ M·p + translation`.
    pub fn matrix(&self) -> Mat4 {
        let m = Mat3::from_cols_array_2d(&self.matrix_rows).transpose();
        let t = Vec3::from_array(self.translation.unwrap_or([0.0; 3]));
        Mat4::from_cols(
            m.x_axis.extend(0.0),
            m.y_axis.extend(0.0),
            m.z_axis.extend(0.0),
            t.extend(1.0),
        )
    }
}

/// One entry of `objects`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum ObjectSpec {
    /// An infinite plane through `point` with `normal` (need not be unit length).
    Plane {
        /// A point of the plane.
        point: [f32; 3],
        /// Its normal, the side called "out".
        normal: [f32; 3],
        /// A key of `materials`.
        material: String,
        /// An optional checker replacing the material's colour.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        texture: Option<TextureSpec>,
    },
    /// A sphere.
    Sphere {
        /// Its centre.
        center: [f32; 3],
        /// Its radius, > 0.
        radius: f32,
        /// A key of `materials`.
        material: String,
    },
    /// A triangle mesh from an OBJ file (path relative to the scene file).
    Mesh {
        /// The OBJ file.
        file: PathBuf,
        /// From the file's coordinates to the world; identity if absent.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        transform_to_world: Option<TransformSpec>,
        /// A key of `materials`.
        material: String,
    },
    /// Bicubic Bezier patches from a `.bpt` file, tessellated (path relative to the scene file).
    BezierPatches {
        /// The `.bpt` file.
        file: PathBuf,
        /// From the file's (z-up) coordinates to the world.
        transform_to_world: TransformSpec,
        /// How finely each patch is cut; [`TessellationSpec::default`] if absent.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        tessellation: Option<TessellationSpec>,
        /// A key of `materials`.
        material: String,
    },
    /// Haines' sphereflake ([`crate::sphereflake`]; an extension of the README).
    Sphereflake {
        /// The root sphere's centre.
        center: [f32; 3],
        /// The root sphere's radius, > 0.
        radius: f32,
        /// Levels of children below the root, at most [`crate::sphereflake::MAX_LEVELS`].
        levels: u32,
        /// A key of `materials`.
        material: String,
    },
}

impl ObjectSpec {
    /// The name of the object's material.
    pub fn material(&self) -> &str {
        match self {
            ObjectSpec::Plane { material, .. }
            | ObjectSpec::Sphere { material, .. }
            | ObjectSpec::Mesh { material, .. }
            | ObjectSpec::BezierPatches { material, .. }
            | ObjectSpec::Sphereflake { material, .. } => material,
        }
    }
}

/// A whole scene file, as written (before it is checked and built).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// The scene's name (optional).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The image size.
    pub image: ImageSpec,
    /// The camera.
    pub camera: CameraSpec,
    /// The render settings.
    pub render: RenderSpec,
    /// I_a.
    pub ambient_light: [f32; 3],
    /// The colour of rays that hit nothing.
    pub background: [f32; 3],
    /// The light sources.
    pub lights: Vec<LightSpec>,
    /// The materials by name.
    pub materials: BTreeMap<String, MaterialSpec>,
    /// The objects.
    pub objects: Vec<ObjectSpec>,
}

/// Whether `key` is documentation: `description`, `conventions`, `meaning`, `surface`, `…_note` or `…definition`.
///
/// The scene README's rule: at any level of the file, such keys are read
/// past (`strip_documentation` removes them before the fields are checked).
///
/// ```
/// use raytrace::scene::is_documentation;
/// assert!(is_documentation("precision_note") && is_documentation("definition"));
/// assert!(is_documentation("meaning") && is_documentation("surface"));
/// assert!(!is_documentation("radius") && !is_documentation("surfaces"));
/// ```
pub fn is_documentation(key: &str) -> bool {
    matches!(key, "description" | "conventions" | "meaning" | "surface")
        || key.ends_with("_note")
        || key.ends_with("definition")
}

/// Removes documentation keys from every JSON object in `value` (the keys of `materials` are names, not fields).
fn strip_documentation(value: &mut Value, keys_are_names: bool) {
    match value {
        Value::Object(map) => {
            if !keys_are_names {
                map.retain(|key, _| !is_documentation(key));
            }
            for (key, v) in map.iter_mut() {
                strip_documentation(v, !keys_are_names && key == "materials");
            }
        }
        Value::Array(items) => items.iter_mut().for_each(|v| strip_documentation(v, false)),
        _ => {}
    }
}

/// The knobs of reading a scene that override the file (`render --accelerator`, `render --limit-…`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SceneConfig {
    /// The acceleration structure, in place of the file's `render.accelerator` (`None`: the file's, or the default).
    pub accelerator: Option<AcceleratorKind>,
    /// The largest scene [`SceneFile::build`] accepts ([`Limits::default`] unless raised).
    pub limits: Limits,
}

/// The largest scene a file may ask for: a value above a limit is refused
/// before anything is allocated for it, with a message saying how to raise it.
///
/// Each limit guards against a typo or a hostile file that would exhaust the
/// memory or the stack instead of giving an error: an image of 200,000 ×
/// 200,000 pixels would need 480 GB for its linear pixels alone. The
/// defaults are well above every scene of the workspace; the `render`
/// command raises them with `--limit-pixels`, `--limit-depth`,
/// `--limit-light-samples` and `--limit-triangles`.
///
/// ```
/// use raytrace::scene::{Limits, Scene, SceneConfig, SceneFile};
/// let text = std::fs::read_to_string(lighting::output::assets_dir("raytrace").unwrap().join("spheres.json")).unwrap();
/// let mut file = SceneFile::parse(&text, "spheres.json").unwrap();
/// file.image.width = 200_000;
/// file.image.height = 200_000;
/// let e = file.build("spheres.json", ".".as_ref(), &SceneConfig::default()).unwrap_err();
/// assert_eq!(e.field, "image");
/// assert!(e.problem.contains("--limit-pixels"), "{e}");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// The most pixels, `width × height` ([`Limits::PIXELS`] by default).
    pub pixels: u64,
    /// The largest `render.max_depth` ([`Limits::DEPTH`] by default).
    pub depth: u32,
    /// The most point lights one area light may be cut into, `samples_u × samples_v` ([`Limits::LIGHT_SAMPLES`]).
    pub light_samples: u32,
    /// The most triangles of all meshes and patches together ([`Limits::TRIANGLES`] by default).
    pub triangles: usize,
}

impl Limits {
    /// 4096 × 4096 pixels: 201 MB of linear pixels (12 bytes each), about 16 times a 1080p frame.
    pub const PIXELS: u64 = 4096 * 4096;
    /// MAXDEPTH at most 64: a ray tree of 64 levels is far past what any weight
    /// threshold leaves visible, and the recursion (one stack frame a level) stays
    /// small on every thread's stack.
    pub const DEPTH: u32 = 64;
    /// 64 × 64 point lights per area light: every shadow ray costs a trace per pixel.
    pub const LIGHT_SAMPLES: u32 = 64 * 64;
    /// 4,000,000 triangles: a 1,000,000-triangle mesh renders at 640 × 480 in
    /// a peak of 214 MiB (measured with `/usr/bin/time -v`, `docs/src/reliability.md`),
    /// so this stays under about 0.9 GB.
    pub const TRIANGLES: usize = 4_000_000;
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            pixels: Limits::PIXELS,
            depth: Limits::DEPTH,
            light_samples: Limits::LIGHT_SAMPLES,
            triangles: Limits::TRIANGLES,
        }
    }
}

/// A scene ready to render: the image size, the camera, the sampler and the tracer.
#[derive(Debug)]
pub struct Scene {
    /// The scene's name, if the file gives one.
    pub name: Option<String>,
    /// W, pixels.
    pub width: u32,
    /// H, pixels.
    pub height: u32,
    /// The camera.
    pub camera: Camera,
    /// How each pixel's rays are placed (from `render.supersampling`).
    pub sampler: Sampler,
    /// The world and the recursion's settings.
    pub tracer: Tracer,
}

impl Scene {
    /// Reads and builds the scene file at `path`; see the module doc for the rules.
    pub fn load(path: impl AsRef<Path>) -> Result<Scene, SceneError> {
        Scene::load_with(path, &SceneConfig::default())
    }

    /// [`Scene::load`] with explicit [`SceneConfig`] knobs.
    pub fn load_with(path: impl AsRef<Path>, config: &SceneConfig) -> Result<Scene, SceneError> {
        let path = path.as_ref();
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| SceneError {
            file: name.clone(),
            field: String::new(),
            position: None,
            problem: format!("cannot read the scene file: {e}"),
        })?;
        let base = path.parent().unwrap_or(Path::new("."));
        SceneFile::parse(&text, &name)?.build(&name, base, config)
    }

    /// Parses and builds scene text; `name` stands for the file in errors, `base` is the folder mesh paths are relative to.
    ///
    /// ```
    /// use raytrace::scene::Scene;
    /// let text = std::fs::read_to_string(lighting::output::assets_dir("raytrace").unwrap().join("spheres.json")).unwrap();
    /// let bad = text.replacen("\"radius\"", "\"radus\"", 1);
    /// let e = Scene::from_json_str(&bad, "spheres.json", ".".as_ref()).unwrap_err();
    /// assert_eq!(e.field, "objects[1].radus");
    /// assert!(e.problem.contains("unknown field `radus`"), "{e}");
    /// ```
    pub fn from_json_str(text: &str, name: &str, base: &Path) -> Result<Scene, SceneError> {
        SceneFile::parse(text, name)?.build(name, base, &SceneConfig::default())
    }

    /// The camera's frame for this scene's image size.
    pub fn view(&self) -> ViewingTransform {
        ViewingTransform::new(&self.camera, self.width, self.height)
            .expect("the camera was checked when the scene was built")
    }

    /// Renders the scene with its own sampler.
    pub fn render(&self, config: &RenderConfig) -> Rendered {
        render(&self.tracer, &self.view(), self.sampler, config)
    }

    /// The ray tree (Fig. 5.20) of the primary ray through the centre of pixel `(i, j)`.
    pub fn pixel_ray_tree(&self, i: u32, j: u32) -> Option<RayNode> {
        self.tracer.ray_tree(&self.view().pixel_centre_ray(i, j))
    }
}

/// Builds a [`SceneError`] for `field`.
fn error(file: &str, field: impl Into<String>, problem: impl Into<String>) -> SceneError {
    SceneError {
        file: file.to_owned(),
        field: field.into(),
        position: None,
        problem: problem.into(),
    }
}

impl SceneFile {
    /// Parses scene text (JSON); `name` stands for the file in errors.
    ///
    /// Checks the keys (unknown, missing, documentation) and the types; the
    /// values are checked by [`SceneFile::build`].
    pub fn parse(text: &str, name: &str) -> Result<SceneFile, SceneError> {
        let mut value: Value = serde_json::from_str(text).map_err(|e| SceneError {
            file: name.to_owned(),
            field: String::new(),
            position: Some((e.line(), e.column())),
            problem: format!("not valid JSON: {e}"),
        })?;
        strip_documentation(&mut value, false);
        let Value::Object(mut top) = value else {
            return Err(error(name, "", "a scene file is a JSON object"));
        };
        // Each part on its own, so that an error can name where it is.
        let scene = SceneFile {
            name: take_optional(&mut top, "name", name)?,
            image: take(&mut top, "image", name)?,
            camera: take(&mut top, "camera", name)?,
            render: take(&mut top, "render", name)?,
            ambient_light: take(&mut top, "ambient_light", name)?,
            background: take(&mut top, "background", name)?,
            lights: take_list(&mut top, "lights", name)?,
            materials: take_map(&mut top, "materials", name)?,
            objects: take_list(&mut top, "objects", name)?,
        };
        if let Some(key) = top.keys().next() {
            return Err(error(name, key.clone(), format!("unknown field `{key}`")));
        }
        Ok(scene)
    }

    /// Checks every value (finite, in range, materials that exist) and builds the scene.
    ///
    /// `name` stands for the file in errors; `base` is the folder that mesh
    /// files are relative to.
    pub fn build(
        &self,
        name: &str,
        base: &Path,
        config: &SceneConfig,
    ) -> Result<Scene, SceneError> {
        let check = Validate::new(name);
        let image = &self.image;
        if image.width == 0 {
            return Err(error(name, "image.width", "must be at least 1"));
        }
        if image.height == 0 {
            return Err(error(name, "image.height", "must be at least 1"));
        }
        let limits = &config.limits;
        let pixels = u64::from(image.width) * u64::from(image.height);
        if pixels > limits.pixels {
            return Err(error(
                name,
                "image",
                format!(
                    "{}x{} is {pixels} pixels, more than the limit of {} ({} MB of linear pixels \
                     at 12 bytes each); to render it anyway, raise the limit with \
                     `render --limit-pixels {pixels}`",
                    image.width,
                    image.height,
                    limits.pixels,
                    pixels.saturating_mul(12) / 1_000_000,
                ),
            ));
        }

        let c = &self.camera;
        let camera = Camera {
            look_from: check.vec3("camera.eye", c.eye)?,
            look_at: check.vec3("camera.look_at", c.look_at)?,
            vup: check.vec3("camera.up", c.up)?,
            vfov: check.range("camera.vfov_deg", c.vfov_deg, 0.0, 180.0, false)?,
            aspect: image.width as f32 / image.height as f32,
            ..Camera::default()
        };
        ViewingTransform::new(&camera, image.width, image.height)
            .map_err(|p| error(name, "camera", p.to_string()))?;

        let r = &self.render;
        if r.max_depth == 0 {
            return Err(error(
                name,
                "render.max_depth",
                "must be at least 1 (the primary ray)",
            ));
        }
        if r.max_depth > limits.depth {
            return Err(error(
                name,
                "render.max_depth",
                format!(
                    "{} is more than the limit of {}; to trace deeper anyway, raise it with \
                     `render --limit-depth {}`",
                    r.max_depth, limits.depth, r.max_depth
                ),
            ));
        }
        let settings = TraceSettings {
            max_depth: r.max_depth,
            min_weight: check.non_negative("render.min_weight", r.min_weight)?,
            ray_epsilon: check.non_negative("render.ray_epsilon", r.ray_epsilon)?,
            shadow_epsilon: check.non_negative("render.shadow_epsilon", r.shadow_epsilon)?,
        };

        let mut lights = Vec::new();
        for (k, light) in self.lights.iter().enumerate() {
            let field = |f: &str| format!("lights[{k}].{f}");
            match *light {
                LightSpec::Point {
                    position,
                    intensity,
                } => lights.push(Light::Point {
                    position: check.vec3(&field("position"), position)?,
                    intensity: check.color(&field("intensity"), intensity)?,
                }),
                LightSpec::Area {
                    corner,
                    edge_u,
                    edge_v,
                    samples_u,
                    samples_v,
                    intensity,
                } => {
                    for (f, n) in [("samples_u", samples_u), ("samples_v", samples_v)] {
                        if n == 0 {
                            return Err(error(name, field(f), "must be at least 1"));
                        }
                    }
                    let samples = u64::from(samples_u) * u64::from(samples_v);
                    if samples > u64::from(limits.light_samples) {
                        return Err(error(
                            name,
                            field("samples_u"),
                            format!(
                                "samples_u × samples_v = {samples} point lights, more than the \
                                 limit of {}; raise it with `render --limit-light-samples {samples}`",
                                limits.light_samples
                            ),
                        ));
                    }
                    let area = AreaLight {
                        corner: check.vec3(&field("corner"), corner)?,
                        edge_u: check.vec3(&field("edge_u"), edge_u)?,
                        edge_v: check.vec3(&field("edge_v"), edge_v)?,
                        samples_u,
                        samples_v,
                        intensity: check.color(&field("intensity"), intensity)?,
                    };
                    // A rectangle of no area would stack its point lights in one point
                    // (or along a line): refused, as a point light says that plainly.
                    if area.edge_u.cross(area.edge_v).length_squared() == 0.0 {
                        return Err(error(
                            name,
                            field("edge_u"),
                            "edge_u and edge_v span no area (one is zero or they are parallel); \
                             for a light of no size use a point light",
                        ));
                    }
                    lights.extend(area.point_lights());
                }
            }
        }

        let mut materials = BTreeMap::new();
        for (key, m) in &self.materials {
            let field = |f: &str| format!("materials.{key}.{f}");
            check.color(&field("color"), m.color)?;
            for (f, v) in [
                ("Ka", m.k_a),
                ("Kd", m.k_d),
                ("Ks", m.k_s),
                ("n", m.n),
                ("ks", m.k_r),
                ("kt", m.k_t),
            ] {
                check.non_negative(&field(f), v)?;
            }
            check.range(&field("eta"), m.eta, 0.0, f32::INFINITY, false)?;
            materials.insert(key.as_str(), m.material());
        }

        let mut objects = Vec::new();
        // The triangles of the meshes and patches so far, against `limits.triangles`.
        let mut triangles = 0usize;
        for (k, spec) in self.objects.iter().enumerate() {
            let field = |f: &str| format!("objects[{k}].{f}");
            let material = *materials.get(spec.material()).ok_or_else(|| {
                let known: Vec<&str> = materials.keys().copied().collect();
                error(
                    name,
                    field("material"),
                    format!(
                        "unknown material `{}` (the scene defines: {})",
                        spec.material(),
                        known.join(", ")
                    ),
                )
            })?;
            let object = match spec {
                ObjectSpec::Plane {
                    point,
                    normal,
                    texture,
                    ..
                } => {
                    let point = check.vec3(&field("point"), *point)?;
                    let normal = check.vec3(&field("normal"), *normal)?;
                    let unit = normal
                        .try_normalize()
                        .ok_or_else(|| error(name, field("normal"), "must not be zero"))?;
                    let hook = match texture {
                        Some(TextureSpec::Checker { color_a, color_b }) => {
                            let checker = Checker {
                                color_a: check.color(&field("texture.color_a"), *color_a)?,
                                color_b: check.color(&field("texture.color_b"), *color_b)?,
                                plane_axis: Checker::plane_axis(point, unit),
                            };
                            Some(Box::new(checker) as Box<dyn HitHook>)
                        }
                        None => None,
                    };
                    Object {
                        shape: Box::new(Plane::new(point, unit)),
                        material,
                        hook,
                    }
                }
                ObjectSpec::Sphere { center, radius, .. } => {
                    let center = check.vec3(&field("center"), *center)?;
                    let radius =
                        check.range(&field("radius"), *radius, 0.0, f32::INFINITY, false)?;
                    Object {
                        shape: Box::new(Sphere::new(center, radius)),
                        material,
                        hook: None,
                    }
                }
                ObjectSpec::Mesh {
                    file,
                    transform_to_world,
                    ..
                } => {
                    let path = base.join(file);
                    let mesh = shading::Mesh::load_obj(&path)
                        .map_err(|e| error(name, field("file"), e.to_string()))?;
                    check_mesh_size(name, &field("file"), &path, &mesh, &mut triangles, limits)?;
                    let mesh = match transform_to_world {
                        Some(t) => {
                            mesh.transform(check.transform(&field("transform_to_world"), t)?)
                        }
                        None => mesh,
                    };
                    mesh_object(mesh, material)
                }
                ObjectSpec::BezierPatches {
                    file,
                    transform_to_world,
                    tessellation,
                    ..
                } => {
                    let TessellationSpec { u_steps, v_steps } = tessellation.unwrap_or_default();
                    for (f, steps) in [("u_steps", u_steps), ("v_steps", v_steps)] {
                        if steps > MAX_TESSELLATION_STEPS {
                            return Err(error(
                                name,
                                field(&format!("tessellation.{f}")),
                                format!("must be at most {MAX_TESSELLATION_STEPS}, got {steps}"),
                            ));
                        }
                    }
                    let path = base.join(file);
                    let patches = shading::teapot::load_bpt(&path)
                        .map_err(|e| error(name, field("file"), e.to_string()))?;
                    // Each patch is cut into 2 · 2^u_steps · 2^v_steps triangles: counted before they are made.
                    let planned = (patches.len() * 2) << (u_steps + v_steps);
                    if triangles + planned > limits.triangles {
                        return Err(too_many_triangles(
                            name,
                            &field("file"),
                            &path,
                            triangles + planned,
                            limits,
                        ));
                    }
                    let mesh = crate::mesh::tessellate_patches(&patches, u_steps, v_steps);
                    check_mesh_size(name, &field("file"), &path, &mesh, &mut triangles, limits)?;
                    let to_world =
                        check.transform(&field("transform_to_world"), transform_to_world)?;
                    mesh_object(mesh.transform(to_world * bpt_y_up_to_file()), material)
                }
                ObjectSpec::Sphereflake {
                    center,
                    radius,
                    levels,
                    ..
                } => {
                    let center = check.vec3(&field("center"), *center)?;
                    let radius =
                        check.range(&field("radius"), *radius, 0.0, f32::INFINITY, false)?;
                    if *levels > crate::sphereflake::MAX_LEVELS {
                        return Err(error(
                            name,
                            field("levels"),
                            format!(
                                "must be at most {}, got {levels}",
                                crate::sphereflake::MAX_LEVELS
                            ),
                        ));
                    }
                    Object {
                        shape: Box::new(Sphereflake::new(center, radius, *levels)),
                        material,
                        hook: None,
                    }
                }
            };
            objects.push(object);
        }

        Ok(Scene {
            name: self.name.clone(),
            width: image.width,
            height: image.height,
            camera,
            sampler: r.supersampling.sampler(),
            tracer: Tracer {
                world: World {
                    objects: Objects::with_accelerator(
                        objects,
                        config.accelerator.or(r.accelerator).unwrap_or_default(),
                    ),
                    lights,
                    ambient_light: check.color("ambient_light", self.ambient_light)?,
                    background: check.color("background", self.background)?,
                },
                settings,
            },
        })
    }
}

/// Refuses a mesh with no triangles (it would render as nothing, silently) and
/// counts its triangles against `limits.triangles`.
fn check_mesh_size(
    name: &str,
    field: &str,
    path: &Path,
    mesh: &shading::Mesh,
    triangles: &mut usize,
    limits: &Limits,
) -> Result<(), SceneError> {
    if mesh.triangle_count() == 0 {
        return Err(error(
            name,
            field,
            format!(
                "{}: the mesh has no triangles, so it would not be seen; \
                 remove the object from the scene if that is meant",
                path.display()
            ),
        ));
    }
    *triangles += mesh.triangle_count();
    if *triangles > limits.triangles {
        return Err(too_many_triangles(name, field, path, *triangles, limits));
    }
    Ok(())
}

/// The error of a scene whose meshes, up to `path`, hold `count` triangles, more than the limit.
fn too_many_triangles(
    name: &str,
    field: &str,
    path: &Path,
    count: usize,
    limits: &Limits,
) -> SceneError {
    error(
        name,
        field,
        format!(
            "{}: the scene's meshes reach {count} triangles, more than the limit of {}; \
             raise it with `render --limit-triangles {count}`",
            path.display(),
            limits.triangles
        ),
    )
}

/// The rotation that undoes shading's `.bpt` loader turning the file y up: `(x, y, z) → (x, −z, y)`.
fn bpt_y_up_to_file() -> Mat4 {
    Mat4::from_mat3(Mat3::from_cols(Vec3::X, Vec3::Z, Vec3::NEG_Y))
}

/// A mesh as a traceable object, with vertex normals computed if the file has none.
fn mesh_object(mesh: shading::Mesh, material: Material) -> Object {
    let mesh = if mesh.normals.is_some() {
        mesh
    } else {
        mesh.with_vertex_normals(shading::vertex_normals::NormalWeighting::Angle)
    };
    Object {
        shape: Box::new(crate::mesh::TriangleMesh::new(mesh)),
        material,
        hook: None,
    }
}

/// Deserializes `value`, the part of the file at `field`; an error names the
/// field path down to the value that is wrong, e.g. `render.max_depth`.
///
/// [`serde_path_to_error`] follows the path through structs, lists and maps.
/// It loses it inside an internally tagged enum (a light or an object, whose
/// `type` picks the variant: serde reads such a value whole before it looks
/// at its fields), so there [`culprit_field`] finds the field by trying them
/// one at a time.
fn deserialize_at<T: DeserializeOwned>(
    value: &Value,
    field: &str,
    file: &str,
) -> Result<T, SceneError> {
    serde_path_to_error::deserialize::<_, T>(value).map_err(|e| {
        let mut path = field.to_owned();
        for segment in e.path().iter() {
            use serde_path_to_error::Segment;
            match segment {
                Segment::Seq { index } => path.push_str(&format!("[{index}]")),
                Segment::Map { key } => push_key(&mut path, key),
                Segment::Enum { variant } => push_key(&mut path, variant),
                Segment::Unknown => {}
            }
        }
        let problem = e.into_inner().to_string();
        if path == field
            && let Some(key) = culprit_field::<T>(value, &problem)
        {
            push_key(&mut path, &key);
        }
        error(file, path, problem)
    })
}

/// Appends `.key` to a field path (or `key` to an empty one).
fn push_key(path: &mut String, key: &str) {
    if !path.is_empty() {
        path.push('.');
    }
    path.push_str(key);
}

/// The field of a tagged object (`{ "type": …, … }`) whose value alone makes
/// it fail to deserialize as `T` with `problem`, if there is one.
///
/// The tag is tried alone first (an unknown `type`), then each field with the
/// tag: the field that gives the same error is the one to blame. A missing
/// field is blamed on no field of this object, only on a nested object that
/// lacks a field of its own.
fn culprit_field<T: DeserializeOwned>(value: &Value, problem: &str) -> Option<String> {
    let Value::Object(map) = value else {
        return None;
    };
    let tag = ("type".to_owned(), map.get("type")?.clone());
    let fails_alike = |entries: Vec<(String, Value)>| {
        serde_json::from_value::<T>(Value::Object(Map::from_iter(entries)))
            .is_err_and(|e| e.to_string() == problem)
    };
    if problem.starts_with("missing field") {
        // A field missing from a nested object (`tessellation` without `v_steps`) is that
        // object's: the one without which the error goes away or changes.
        return map
            .iter()
            .filter(|(_, v)| v.is_object())
            .find(|(key, _)| {
                let mut without = map.clone();
                without.remove(key.as_str());
                !fails_alike(without.into_iter().collect())
            })
            .map(|(key, _)| key.clone());
    }
    if fails_alike(vec![tag.clone()]) {
        return Some("type".into());
    }
    map.iter()
        .filter(|(key, _)| key.as_str() != "type")
        .find(|(key, v)| fails_alike(vec![tag.clone(), ((*key).clone(), (*v).clone())]))
        .map(|(key, _)| key.clone())
}

/// Takes the required `key` out of `map` and deserializes it, naming it in errors.
fn take<T: DeserializeOwned>(
    map: &mut Map<String, Value>,
    key: &str,
    file: &str,
) -> Result<T, SceneError> {
    let value = map
        .remove(key)
        .ok_or_else(|| error(file, key, format!("missing field `{key}`")))?;
    deserialize_at(&value, key, file)
}

/// Takes the optional `key` out of `map`.
fn take_optional<T: DeserializeOwned>(
    map: &mut Map<String, Value>,
    key: &str,
    file: &str,
) -> Result<Option<T>, SceneError> {
    match map.remove(key) {
        None => Ok(None),
        Some(value) => deserialize_at(&value, key, file).map(Some),
    }
}

/// Takes the list `key` out of `map`, each item deserialized on its own so errors name `key[k]`.
fn take_list<T: DeserializeOwned>(
    map: &mut Map<String, Value>,
    key: &str,
    file: &str,
) -> Result<Vec<T>, SceneError> {
    let Value::Array(items) = take::<Value>(map, key, file)? else {
        return Err(error(file, key, "must be a list"));
    };
    items
        .iter()
        .enumerate()
        .map(|(k, item)| deserialize_at(item, &format!("{key}[{k}]"), file))
        .collect()
}

/// Takes the map `key` out of `map`, each entry deserialized on its own so errors name `key.entry`.
fn take_map<T: DeserializeOwned>(
    map: &mut Map<String, Value>,
    key: &str,
    file: &str,
) -> Result<BTreeMap<String, T>, SceneError> {
    let Value::Object(entries) = take::<Value>(map, key, file)? else {
        return Err(error(file, key, "must be an object of named entries"));
    };
    entries
        .iter()
        .map(|(name, item)| {
            deserialize_at(item, &format!("{key}.{name}"), file).map(|v| (name.clone(), v))
        })
        .collect()
}

/// Checks of values, each naming its field in the error.
struct Validate<'a> {
    file: &'a str,
}

impl<'a> Validate<'a> {
    fn new(file: &'a str) -> Self {
        Validate { file }
    }

    fn finite(&self, field: &str, v: f32) -> Result<f32, SceneError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(error(
                self.file,
                field,
                format!("is not a finite number ({v})"),
            ))
        }
    }

    fn vec3(&self, field: &str, v: [f32; 3]) -> Result<Vec3, SceneError> {
        for (k, &c) in v.iter().enumerate() {
            self.finite(&format!("{field}[{k}]"), c)?;
        }
        Ok(Vec3::from_array(v))
    }

    fn color(&self, field: &str, v: [f32; 3]) -> Result<Color, SceneError> {
        let c = self.vec3(field, v)?;
        if c.min_element() < 0.0 {
            return Err(error(self.file, field, "a colour must not be negative"));
        }
        Ok(c)
    }

    fn non_negative(&self, field: &str, v: f32) -> Result<f32, SceneError> {
        self.range(field, v, 0.0, f32::INFINITY, true)
    }

    /// `v` in `(low, high)`, or `[low, high)` when `include_low`.
    fn range(
        &self,
        field: &str,
        v: f32,
        low: f32,
        high: f32,
        include_low: bool,
    ) -> Result<f32, SceneError> {
        let v = self.finite(field, v)?;
        let above = if include_low { v >= low } else { v > low };
        if above && v < high {
            Ok(v)
        } else {
            let (open, high) = (
                if include_low { "[" } else { "(" },
                if high.is_finite() {
                    high.to_string()
                } else {
                    "∞".into()
                },
            );
            Err(error(
                self.file,
                field,
                format!("must be in {open}{low}, {high}), got {v}"),
            ))
        }
    }

    fn transform(&self, field: &str, t: &TransformSpec) -> Result<Mat4, SceneError> {
        for (r, row) in t.matrix_rows.iter().enumerate() {
            self.vec3(&format!("{field}.matrix_rows[{r}]"), *row)?;
        }
        if let Some(tr) = t.translation {
            self.vec3(&format!("{field}.translation"), tr)?;
        }
        let m = t.matrix();
        let det = Mat3::from_mat4(m).determinant();
        if det == 0.0 || !det.is_finite() {
            return Err(error(
                self.file,
                format!("{field}.matrix_rows"),
                "the matrix is not invertible",
            ));
        }
        Ok(m)
    }
}
