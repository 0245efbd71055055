//! The graphics pipeline (5.6.1, Fig. 5.39) as five stages you can time and count.
//!
//! The chapter splits the drawing of a 3D scene into five stages, in order:
//!
//! | stage | the chapter's work | here |
//! |---|---|---|
//! | 1 [`Stage::SceneDescription`] | the scene's geometry, object and camera motion, visibility | each object's bounding sphere against the view frustum; its level of detail by projected error ([`crate::lod`]) |
//! | 2 [`Stage::ViewingTransform`] | model, view and perspective transforms, back-face culling, lights, clipping, primitives in screen space | every vertex of the chosen levels to clip space (and to world space for lighting); back faces and triangles wholly outside one side of the frustum dropped |
//! | 3 [`Stage::ScanSetup`] | back-face culling, edge slopes (the Δ increments), scan conversion | shading's rasterizer ([`shading::raster`]): near clipping, set-up, the scan lines, and the z-buffer's test (early, before shading) |
//! | 4 [`Stage::Rasterization`] | per-pixel work into the frame buffer: lighting, texture look-ups, depth and alpha tests, anti-aliasing | lighting every covered pixel from what stage 3 left in the G-buffer (position, normal, triangle) |
//! | 5 [`Stage::Display`] | the frame buffer shown on the monitor | linear colour to 8-bit sRGB pixels, the buffer a window shows |
//!
//! Stage 3 keeps, per pixel, only what stage 4 needs (a *G-buffer*: the
//! nearest surface's position, normal and triangle), so that the two
//! stages can be timed apart; the depth test, which the chapter lists in
//! stage 4, runs inside stage 3's span loop, as early z does on a GPU, and
//! is counted there. Stage 1 is the application's work; stages 2-5 are
//! what a graphics API (OpenGL, Direct3D) manages, which the figure marks.
//!
//! A frame gives a [`FrameReport`]: the stages' counters and times, the
//! frame rate, and which of the chapter's thresholds it reaches
//! ([`THRESHOLDS`]: 1, 6, 15 and 72 frames per second).

use crate::scene::Scene;
use glam::{Mat3, Mat4, Vec3, Vec4};
use rayon::prelude::*;
use shading::camera::Camera;
use shading::clip::ClipVertex;
use shading::raster::{BAND_HEIGHT, Culling, FrameBuffer, Rasterizer};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// The chapter's five stages of the pipeline, in order (5.6.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Stage {
    /// (1) Scene description: geometry, motion, visibility.
    SceneDescription,
    /// (2) Viewing transform: object to screen space, culling, clipping.
    ViewingTransform,
    /// (3) Scan set-up: slopes and scan conversion.
    ScanSetup,
    /// (4) Rendering / rasterization: per-pixel lighting into the frame buffer.
    Rasterization,
    /// (5) Display: the frame buffer on the screen.
    Display,
}

impl Stage {
    /// The five stages in the chapter's order.
    pub const ALL: [Stage; 5] = [
        Stage::SceneDescription,
        Stage::ViewingTransform,
        Stage::ScanSetup,
        Stage::Rasterization,
        Stage::Display,
    ];

    /// The stage's number in the chapter, 1 to 5.
    pub fn number(self) -> usize {
        Stage::ALL.iter().position(|&s| s == self).expect("listed") + 1
    }

    /// The stage's name.
    pub fn name(self) -> &'static str {
        match self {
            Stage::SceneDescription => "scene description",
            Stage::ViewingTransform => "viewing transform",
            Stage::ScanSetup => "scan set-up",
            Stage::Rasterization => "rasterization",
            Stage::Display => "display",
        }
    }

    /// What the chapter puts in the stage, in short.
    pub fn chapter_work(self) -> &'static [&'static str] {
        match self {
            Stage::SceneDescription => &["modelling", "object and camera motion", "visibility"],
            Stage::ViewingTransform => &[
                "model, view, perspective",
                "back-face culling, lights",
                "view-volume clipping",
            ],
            Stage::ScanSetup => &[
                "back-face culling",
                "slopes (Δ increments)",
                "scan conversion",
            ],
            Stage::Rasterization => &[
                "lighting, texture look-up",
                "depth and alpha tests",
                "anti-aliasing",
            ],
            Stage::Display => &["frame buffer", "to the monitor"],
        }
    }

    /// What this crate does in the stage, and where.
    pub fn our_work(self) -> &'static [&'static str] {
        match self {
            Stage::SceneDescription => &[
                "bounding spheres vs frustum",
                "LOD by projected error",
                "realtime::lod",
            ],
            Stage::ViewingTransform => &[
                "vertices to clip space",
                "back faces culled",
                "shading::camera",
            ],
            Stage::ScanSetup => &[
                "near clipping, set-up",
                "scan lines, early z",
                "shading::raster",
            ],
            Stage::Rasterization => &[
                "per-pixel Blinn-Phong",
                "from the G-buffer",
                "realtime::pipeline",
            ],
            Stage::Display => &[
                "linear to sRGB8",
                "window or PNG",
                "minifb / lighting::output",
            ],
        }
    }

    /// Whether a graphics API (OpenGL, Direct3D) manages the stage: all but the first.
    pub fn managed_by_the_api(self) -> bool {
        self != Stage::SceneDescription
    }
}

/// What a stage counted in one frame; a field a stage does not count stays 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counters {
    /// Objects the stage was given.
    pub objects_in: usize,
    /// Objects it passed on (stage 1: inside the view frustum).
    pub objects_out: usize,
    /// Triangles it was given (stage 1: of every object at full detail).
    pub triangles_in: usize,
    /// Triangles it passed on (stage 1: of the chosen levels of the visible objects).
    pub triangles_out: usize,
    /// Vertices transformed (stage 2).
    pub vertices: usize,
    /// Fragments that passed the depth test (stage 3; more than the pixels where surfaces overlap).
    pub depth_tests_passed: usize,
    /// Pixels written: to the G-buffer (stage 3: one per depth pass), lit (stage 4), shown (stage 5).
    pub pixels_written: usize,
    /// Dropped as outside the view frustum: objects (stage 1, by bounding sphere) or
    /// triangles (stage 2, wholly outside one of its planes).
    pub culled_frustum: usize,
    /// Objects stage 1 dropped as hidden by occlusion culling (the cell's potentially
    /// visible set, or the hierarchical z-buffer's occlusion queries: [`Occlusion`]).
    pub culled_occluded: usize,
    /// Triangles stage 2 dropped as back faces.
    pub culled_back_faces: usize,
}

/// One stage's counters and time in one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StageReport {
    /// The stage.
    pub stage: Stage,
    /// What it counted.
    pub counters: Counters,
    /// Its wall-clock time, in seconds.
    pub seconds: f64,
}

/// One of the chapter's frame-rate thresholds (section 5.6) and what the user feels there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Threshold {
    /// Frames per second.
    pub fps: f64,
    /// What the chapter says the user perceives from this rate on.
    pub feeling: &'static str,
}

/// The chapter's four thresholds: 1, 6, 15 and 72 frames per second.
pub const THRESHOLDS: [Threshold; 4] = [
    Threshold {
        fps: 1.0,
        feeling: "jumps between pictures are plain to see",
    },
    Threshold {
        fps: 6.0,
        feeling: "it feels interactive",
    },
    Threshold {
        fps: 15.0,
        feeling: "interaction is smooth",
    },
    Threshold {
        fps: 72.0,
        feeling: "the eye sees no difference in speed",
    },
];

/// The counters and times of the five stages of one frame.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameReport {
    /// The stages in order.
    pub stages: Vec<StageReport>,
    /// What stage 1 chose: `(object, level)` for each visible object, in drawing order.
    pub draws: Vec<(usize, usize)>,
}

impl FrameReport {
    /// The report of `stage`.
    pub fn stage(&self, stage: Stage) -> &StageReport {
        self.stages
            .iter()
            .find(|s| s.stage == stage)
            .expect("every stage reports")
    }

    /// The frame's time: the sum of the stages'.
    pub fn seconds(&self) -> f64 {
        self.stages.iter().map(|s| s.seconds).sum()
    }

    /// Frames per second at this frame's time.
    pub fn fps(&self) -> f64 {
        1.0 / self.seconds().max(1e-9)
    }

    /// The highest of the chapter's thresholds this frame rate reaches, if any.
    ///
    /// ```
    /// use realtime::pipeline::highest_threshold;
    /// assert_eq!(highest_threshold(20.0).unwrap().fps, 15.0);
    /// assert!(highest_threshold(0.5).is_none());
    /// ```
    pub fn threshold(&self) -> Option<Threshold> {
        highest_threshold(self.fps())
    }

    /// The triangles drawn: those stage 2 passed to the rasterizer.
    pub fn triangles_drawn(&self) -> usize {
        self.stage(Stage::ViewingTransform).counters.triangles_out
    }

    /// The objects drawn: those stage 1 passed on.
    pub fn objects_drawn(&self) -> usize {
        self.stage(Stage::SceneDescription).counters.objects_out
    }

    /// One line per stage: its counters and time (for the exercise and the captions).
    pub fn table(&self) -> String {
        let mut text = String::new();
        for s in &self.stages {
            let c = s.counters;
            let counts = match s.stage {
                Stage::SceneDescription => format!(
                    "objects {} -> {}, triangles {} -> {}",
                    c.objects_in, c.objects_out, c.triangles_in, c.triangles_out
                ),
                Stage::ViewingTransform => format!(
                    "vertices {}, triangles {} -> {}",
                    c.vertices, c.triangles_in, c.triangles_out
                ),
                Stage::ScanSetup => format!(
                    "triangles {}, depth tests passed {}",
                    c.triangles_in, c.depth_tests_passed
                ),
                Stage::Rasterization | Stage::Display => format!("pixels {}", c.pixels_written),
            };
            text.push_str(&format!(
                "({}) {}: {counts}; {:.2} ms\n",
                s.stage.number(),
                s.stage.name(),
                s.seconds * 1e3
            ));
        }
        text
    }
}

/// The highest of [`THRESHOLDS`] that `fps` reaches.
pub fn highest_threshold(fps: f64) -> Option<Threshold> {
    THRESHOLDS.iter().rev().find(|t| fps >= t.fps).copied()
}

/// How stage 1 picks each object's level of detail.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LodMode {
    /// Always the full model (level 0).
    Off,
    /// The coarsest level whose error projects to at most this many pixels ([`crate::lod`]).
    PixelBudget(f32),
    /// This level (or the coarsest there is).
    Level(usize),
}

/// The pipeline's switches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// Level of detail.
    pub lod: LodMode,
    /// Drop triangles that face away from the eye in stage 2 (right for closed models).
    pub back_face_culling: bool,
    /// Drop objects outside the view frustum in stage 1.
    pub frustum_culling: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            lod: LodMode::PixelBudget(crate::lod::PIXEL_BUDGET),
            back_face_culling: true,
            frustum_culling: true,
        }
    }
}

/// What stage 3 leaves per pixel for stage 4: the nearest surface.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// World position.
    pub position: Vec3,
    /// Interpolated (not yet normalised) normal.
    pub normal: Vec3,
    /// The triangle (index into the frame's triangle list), `u32::MAX` for the background.
    pub triangle: u32,
}

/// The background sample.
const EMPTY: Sample = Sample {
    position: Vec3::ZERO,
    normal: Vec3::ZERO,
    triangle: u32::MAX,
};

/// A frame's buffers, kept from frame to frame so that nothing is allocated per frame.
pub struct Frame {
    gbuffer: FrameBuffer<Sample>,
    /// The lit image, linear RGB, row by row from the top.
    pub color: Vec<Vec3>,
    /// The shown image: `0x00RRGGBB` 8-bit sRGB per pixel (what a window takes).
    pub display: Vec<u32>,
    vertices: Vec<ClipVertex<(Vec3, Vec3)>>,
    triangles: Vec<[u32; 3]>,
    triangle_colors: Vec<Vec3>,
    srgb: Vec<u8>,
    /// The hierarchical z-buffer's depth pass (the occluders' depths) and its pyramid.
    pub(crate) depth_pass: FrameBuffer<()>,
    pub(crate) pyramid: crate::hierarchical_z::DepthPyramid,
}

/// Entries of the linear-to-sRGB table of stage 5.
///
/// `srgb_encode` has a `powf`, three per pixel; a table of 4096 steps is
/// 8 times faster on a 640×480 frame and never more than one 8-bit step off
/// (the encoding's steepest slope, near 0, is 12.92: 12.92 × 255 / 4095 < 1).
const SRGB_TABLE: usize = 4096;

impl Frame {
    /// Buffers for a `width × height` image.
    pub fn new(width: u32, height: u32) -> Frame {
        let n = width as usize * height as usize;
        Frame {
            gbuffer: FrameBuffer::new(width, height, EMPTY),
            color: vec![Vec3::ZERO; n],
            display: vec![0; n],
            vertices: Vec::new(),
            triangles: Vec::new(),
            triangle_colors: Vec::new(),
            depth_pass: FrameBuffer::new(width, height, ()),
            pyramid: crate::hierarchical_z::DepthPyramid::default(),
            srgb: (0..SRGB_TABLE)
                .map(|i| {
                    let c = i as f32 / (SRGB_TABLE - 1) as f32;
                    (lighting::color::srgb_encode(c) * 255.0).round() as u8
                })
                .collect(),
        }
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.gbuffer.width()
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.gbuffer.height()
    }

    /// The shown image as an 8-bit sRGB image (to write as PNG).
    pub fn to_rgb8(&self) -> image::RgbImage {
        image::RgbImage::from_fn(self.width(), self.height(), |x, y| {
            let p = self.display[(y * self.width() + x) as usize];
            image::Rgb([(p >> 16) as u8, (p >> 8) as u8, p as u8])
        })
    }
}

/// Counters the fragment function adds to, one per band of rows (a band is drawn by one
/// thread at a time), each on its own cache line so that threads do not share one.
#[repr(align(64))]
#[derive(Default)]
struct BandCounter(AtomicU64);

/// The six planes of the view frustum of `view_projection`, `(n, d)` with `n·p + d ≥ 0` inside.
///
/// Gribb and Hartmann's extraction: in clip space the planes are
/// `w ± x ≥ 0`, `w ± y ≥ 0`, `w ± z ≥ 0`, i.e. sums and differences of the
/// matrix's rows; normalised so that `n·p + d` is a distance.
pub fn frustum_planes(view_projection: &Mat4) -> [Vec4; 6] {
    let m = view_projection.transpose(); // rows of the matrix as columns
    let (r0, r1, r2, r3) = (m.x_axis, m.y_axis, m.z_axis, m.w_axis);
    [r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 + r2, r3 - r2]
        .map(|p| p / p.truncate().length().max(f32::MIN_POSITIVE))
}

/// How stage 1 decides, beyond the view frustum, which objects are hidden (5.6.2, Fig. 5.44).
///
/// Occlusion culling drops whole objects that other objects hide, before
/// any of their vertices is transformed. The chapter's method is computed
/// ahead of time; the hierarchical z-buffer is its on-line alternative.
/// Both are *conservative*: an object they drop would not have changed a
/// single pixel (the tests compare the images bit for bit).
#[derive(Clone, Copy, Debug, Default)]
pub enum Occlusion<'a> {
    /// No occlusion culling.
    #[default]
    Off,
    /// Only the objects in the potentially visible set of the cell holding the eye
    /// ([`crate::pvs::Pvs`]); an eye outside every cell draws everything.
    Pvs(&'a crate::pvs::Pvs),
    /// Occlusion queries against a depth pyramid ([`crate::hierarchical_z`]): the listed
    /// objects (the occluders: walls, a housing) are drawn into a depth buffer first, and
    /// every other object whose bounding box is behind that depth everywhere it covers is dropped.
    HierarchicalZ(&'a [usize]),
}

/// Renders one frame of `scene` as `camera` sees it into `frame`, stage by stage, and reports.
///
/// `camera.aspect` should be the frame's width over height. The light is a
/// white directional light from above-left behind the camera, plus the
/// benchmark's ambient term; each pixel is lit Blinn-Phong as in
/// `shared/bench/raster.md`, with the object's colour as `KD`. No occlusion
/// culling: [`render_with`] adds it.
pub fn render(
    scene: &Scene,
    camera: &Camera,
    settings: &Settings,
    frame: &mut Frame,
) -> FrameReport {
    render_with(scene, camera, settings, Occlusion::Off, frame)
}

/// One object's part of stage 2: its vertices in clip space (with world position and normal),
/// the triangles kept, and their colours.
pub(crate) type Part = (Vec<ClipVertex<(Vec3, Vec3)>>, Vec<[u32; 3]>, Vec<Vec3>);

/// Stage 2 for one object at one level: vertices to clip space; back faces (if `cull_back`)
/// and triangles wholly outside one frustum plane dropped; how many of each.
///
/// The hierarchical z-buffer's depth pass calls it too, so the occluders'
/// depths there are bit for bit those of the frame.
fn transform_object(
    scene: &Scene,
    (k, level): (usize, usize),
    view_projection: &Mat4,
    eye: Vec3,
    cull_back: bool,
) -> (Part, usize, usize) {
    let object = &scene.objects[k];
    let lod = &scene.models[object.model].lod.levels[level];
    let mesh = &lod.mesh;
    let normal_matrix = shading::camera::normal_matrix(&object.transform);
    let normals = mesh.normals.as_deref().unwrap_or(&[]);
    let vertices: Vec<ClipVertex<(Vec3, Vec3)>> = mesh
        .positions
        .iter()
        .enumerate()
        .map(|(i, &p)| {
            let world = object.transform.transform_point3(p);
            let normal = normals.get(i).map_or(Vec3::ZERO, |&n| normal_matrix * n);
            ClipVertex {
                position: *view_projection * world.extend(1.0),
                varying: (world, normal),
            }
        })
        .collect();
    let mut triangles = Vec::with_capacity(mesh.triangle_count());
    let mut colors = Vec::with_capacity(mesh.triangle_count());
    let (mut back, mut outside) = (0, 0);
    for (t, tri) in mesh.triangles.iter().enumerate() {
        let [a, b, c] = tri.map(|i| vertices[i as usize]);
        if cull_back {
            let (pa, pb, pc) = (a.varying.0, b.varying.0, c.varying.0);
            if (pa - eye).dot((pb - pa).cross(pc - pa)) >= 0.0 {
                back += 1;
                continue; // faces away (or edge-on)
            }
        }
        if outside_one_plane(a.position, b.position, c.position) {
            outside += 1;
            continue;
        }
        triangles.push(*tri);
        colors.push(
            lod.face_colors
                .as_ref()
                .map_or(object.color, |f| f[t] * object.color),
        );
    }
    ((vertices, triangles, colors), back, outside)
}

/// [`render`] with occlusion culling in stage 1 ([`Occlusion`]).
///
/// Stage 1 counts the objects it drops as outside the frustum
/// (`culled_frustum`) and as hidden (`culled_occluded`); stage 2 the
/// triangles it drops as back faces (`culled_back_faces`) and as outside
/// the frustum (`culled_frustum`). The hierarchical z-buffer's depth pass
/// and queries are stage 1's work and time.
pub fn render_with(
    scene: &Scene,
    camera: &Camera,
    settings: &Settings,
    occlusion: Occlusion,
    frame: &mut Frame,
) -> FrameReport {
    let mut stages = Vec::with_capacity(5);
    let view_projection = camera.view_projection();
    let eye = camera.look_from;
    let height = frame.height();

    // (1) Scene description and visibility.
    let start = Instant::now();
    let planes = frustum_planes(&view_projection);
    let mut c1 = Counters {
        objects_in: scene.objects.len(),
        ..Counters::default()
    };
    let pvs_cell = match occlusion {
        Occlusion::Pvs(pvs) => pvs.cell_of(eye).map(|cell| (pvs, cell)),
        _ => None,
    };
    let mut draws: Vec<(usize, usize)> = Vec::new(); // (object, level)
    for (k, object) in scene.objects.iter().enumerate() {
        let chain = &scene.models[object.model].lod;
        c1.triangles_in += chain.levels[0].mesh.triangle_count();
        if let Some((pvs, cell)) = pvs_cell
            && !pvs.contains(cell, k)
        {
            c1.culled_occluded += 1;
            continue;
        }
        let scale = Mat3::from_mat4(object.transform)
            .to_cols_array_2d()
            .iter()
            .map(|c| Vec3::from_array(*c).length())
            .fold(0.0, f32::max);
        let centre = object.transform.transform_point3(chain.centre);
        let radius = chain.radius * scale;
        let visible = !settings.frustum_culling
            || planes
                .iter()
                .all(|p| p.truncate().dot(centre) + p.w >= -radius);
        if !visible {
            c1.culled_frustum += 1;
            continue;
        }
        let level = match settings.lod {
            LodMode::Off => 0,
            LodMode::Level(l) => l.min(chain.levels.len() - 1),
            LodMode::PixelBudget(budget) => {
                let distance = (centre.distance(eye) - radius).max(camera.near);
                let ppu = crate::lod::pixels_per_unit(distance, camera.vfov, height) * scale;
                chain.select(ppu, budget)
            }
        };
        draws.push((k, level));
    }
    // Stage 2's work for one (object, level); the hierarchical z-buffer's depth pass uses it too.
    let transform = |draw| {
        transform_object(
            scene,
            draw,
            &view_projection,
            eye,
            settings.back_face_culling,
        )
    };
    if let Occlusion::HierarchicalZ(occluders) = occlusion {
        let before = draws.len();
        draws = crate::hierarchical_z::cull(
            scene,
            &draws,
            occluders,
            &view_projection,
            |draw| transform(draw).0,
            frame,
        );
        c1.culled_occluded += before - draws.len();
    }
    for &(k, level) in &draws {
        let chain = &scene.models[scene.objects[k].model].lod;
        c1.objects_out += 1;
        c1.triangles_out += chain.levels[level].mesh.triangle_count();
    }
    stages.push(StageReport {
        stage: Stage::SceneDescription,
        counters: c1,
        seconds: start.elapsed().as_secs_f64(),
    });

    // (2) Viewing transform: vertices to clip space, culling.
    let start = Instant::now();
    let parts: Vec<(Part, usize, usize)> = draws.par_iter().map(|&draw| transform(draw)).collect();
    frame.vertices.clear();
    frame.triangles.clear();
    frame.triangle_colors.clear();
    let mut c2 = Counters {
        triangles_in: c1.triangles_out,
        ..Counters::default()
    };
    for ((vertices, triangles, colors), back, outside) in parts {
        let offset = frame.vertices.len() as u32;
        frame.vertices.extend_from_slice(&vertices);
        frame
            .triangles
            .extend(triangles.iter().map(|t| t.map(|i| i + offset)));
        frame.triangle_colors.extend_from_slice(&colors);
        c2.vertices += vertices.len();
        c2.culled_back_faces += back;
        c2.culled_frustum += outside;
    }
    c2.triangles_out = frame.triangles.len();
    stages.push(StageReport {
        stage: Stage::ViewingTransform,
        counters: c2,
        seconds: start.elapsed().as_secs_f64(),
    });

    // (3) Scan set-up and conversion, with the depth test: into the G-buffer.
    let start = Instant::now();
    frame.gbuffer.clear(EMPTY);
    let bands = frame.height().div_ceil(BAND_HEIGHT) as usize;
    let passed: Vec<BandCounter> = (0..bands).map(|_| BandCounter::default()).collect();
    Rasterizer {
        culling: Culling::Off,
        ..Rasterizer::default()
    }
    .draw(&mut frame.gbuffer, &frame.vertices, &frame.triangles, |f| {
        passed[(f.y / BAND_HEIGHT) as usize]
            .0
            .fetch_add(1, Ordering::Relaxed);
        Some(Sample {
            position: f.varying.0,
            normal: f.varying.1,
            triangle: f.triangle as u32,
        })
    });
    let depth_tests_passed = passed
        .iter()
        .map(|c| c.0.load(Ordering::Relaxed) as usize)
        .sum();
    stages.push(StageReport {
        stage: Stage::ScanSetup,
        counters: Counters {
            triangles_in: c2.triangles_out,
            depth_tests_passed,
            pixels_written: depth_tests_passed,
            ..Counters::default()
        },
        seconds: start.elapsed().as_secs_f64(),
    });

    // (4) Per-pixel lighting into the frame buffer.
    let start = Instant::now();
    let to_light = light_direction(camera);
    let background = scene.background;
    let colors = &frame.triangle_colors;
    let lit: usize = frame
        .color
        .par_iter_mut()
        .zip(frame.gbuffer.pixels().par_iter())
        .map(|(out, s)| {
            if s.triangle == u32::MAX {
                *out = background;
                0
            } else {
                *out = blinn_phong(s, colors[s.triangle as usize], eye, to_light);
                1
            }
        })
        .sum();
    stages.push(StageReport {
        stage: Stage::Rasterization,
        counters: Counters {
            pixels_written: lit,
            ..Counters::default()
        },
        seconds: start.elapsed().as_secs_f64(),
    });

    // (5) Display: linear colour to the 8-bit sRGB pixels a window shows.
    let start = Instant::now();
    let table = &frame.srgb;
    let top = (SRGB_TABLE - 1) as f32;
    let encode = |c: f32| table[(c.clamp(0.0, 1.0) * top + 0.5) as usize] as u32;
    frame
        .display
        .par_iter_mut()
        .zip(frame.color.par_iter())
        .for_each(|(out, c)| *out = (encode(c.x) << 16) | (encode(c.y) << 8) | encode(c.z));
    stages.push(StageReport {
        stage: Stage::Display,
        counters: Counters {
            pixels_written: frame.display.len(),
            ..Counters::default()
        },
        seconds: start.elapsed().as_secs_f64(),
    });
    FrameReport { stages, draws }
}

/// Whether all three clip-space corners are outside the same one of the planes `−w ≤ x, y, z ≤ w`.
fn outside_one_plane(a: Vec4, b: Vec4, c: Vec4) -> bool {
    let out = |f: fn(Vec4) -> bool| f(a) && f(b) && f(c);
    out(|p| p.x > p.w)
        || out(|p| p.x < -p.w)
        || out(|p| p.y > p.w)
        || out(|p| p.y < -p.w)
        || out(|p| p.z > p.w)
        || out(|p| p.z < -p.w)
}

/// The unit direction towards the light: from above and to the left of the camera, behind it.
pub fn light_direction(camera: &Camera) -> Vec3 {
    let f = (camera.look_at - camera.look_from).normalize();
    let r = f.cross(camera.vup).normalize();
    let v = r.cross(f);
    (-f - 0.5 * r + 0.5 * v).normalize()
}

/// The ambient term of stage 4's lighting, added to `n·l`.
///
/// The rasterizer benchmark's 0.15 is meant for images shown without the
/// sRGB encoding; encoded (stage 5), 0.15 lifts every shadow to 42 % grey
/// and washes the colours out, so the section's images use 0.04.
pub const AMBIENT: f32 = 0.04;

/// The benchmark's Blinn-Phong at one pixel, with `k_d` the object's colour:
/// `c = k_d·(AMBIENT + max(n·l, 0)) + K_s·max(n·h, 0)^64` (one-sided).
fn blinn_phong(s: &Sample, k_d: Vec3, eye: Vec3, l: Vec3) -> Vec3 {
    // The rasterizer benchmark's K_s and exponent (shared/bench/raster.md; its harness is
    // shading's `frame_rate` example, no longer part of shading's API).
    const KS: Vec3 = Vec3::new(0.5, 0.5, 0.5);
    const SHININESS: i32 = 64;
    let Some(n) = s.normal.try_normalize() else {
        return k_d * AMBIENT;
    };
    let v = (eye - s.position).normalize_or_zero();
    let h = (l + v).normalize_or_zero();
    let ndl = n.dot(l).max(0.0);
    let spec = if ndl > 0.0 {
        n.dot(h).max(0.0).powi(SHININESS)
    } else {
        0.0
    };
    k_d * (AMBIENT + ndl) + KS * spec
}
