//! Extra 5.5.2: radiosity and ray tracing together: a mirror and a glass sphere in the Cornell box.
//!
//! The chapter ends by combining the two methods: radiosity for the light
//! that diffuse surfaces exchange (it does not depend on the viewer),
//! ray tracing for the mirror reflection and refraction that radiosity
//! cannot carry (they do). This example runs both passes.
//!
//! 1. *Diffuse pass.* The box's patches (45 mm, as `fig5_36_cornell_box`)
//!    plus the two spheres, each an icosphere of 320 triangles. The spheres
//!    take part only as black bodies (ρ = 0): they block light and cast
//!    soft shadows, but the light they would send on by mirror reflection
//!    or refraction (caustics) is left out, as in the simplest two-pass
//!    method. Form factors by the hemicube at N = 64, Gauss-Seidel.
//! 2. *View pass.* Whitted's tracer (`raytrace::tracer`) from the file's
//!    camera. A ray that hits a wall, the floor, the ceiling, a block or the
//!    light takes the radiosity there as its colour: a [`HitHook`] asks the
//!    [`RadiosityField`] for the radiance `B/π` interpolated from the vertex
//!    radiosities at the hit point, and the material (`Ka = 1`, no lights,
//!    ambient 1) returns it unchanged. A ray that hits a sphere is reflected
//!    (the mirror, `k_r = 0.9`) or refracted (the glass, `η = 1.5`,
//!    `k_t = 0.9`, `k_r = 0.1`) and continues, so the spheres show the
//!    radiosity-lit box reflected and refracted, and no shadow rays are
//!    traced at all.
//!
//! `cargo run --release -p radiosity --example cornell_with_tracer` writes
//! `out/radiosity/cornell_with_tracer.png` and prints the time of each stage.

use crate::Patch;
use crate::cornell::CornellBox;
use crate::display::{RadiosityField, Tone, camera};
use crate::form_factor::{Method, form_factor_matrix};
use crate::solve::{SolveOptions, gauss_seidel};
use crate::system::RadiositySystem;
use glam::{DVec3, Vec3};
use lighting::figure::{Figure, FigureOutput};
use lighting::output::write_png;
use lighting::{Color, Material};
use raytrace::Hit;
use raytrace::camera::ViewingTransform;
use raytrace::mesh::TriangleMesh;
use raytrace::render::{RenderConfig, render as trace_image};
use raytrace::sampling::Sampler;
use raytrace::sphere::Sphere;
use raytrace::tracer::{HitHook, Object, SurfaceAttributes, TraceSettings, Tracer, World};
use std::error::Error;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "radiosity",
    name: "cornell_with_tracer",
    label: "Extra 5.5.2",
    caption: "Radiosity and ray tracing combined (the chapter's last paragraph): \
    the diffuse light of the Cornell box by radiosity (45 mm patches, hemicube N = 64; the \
    spheres take part as black occluders, so they cast soft shadows), the view by Whitted's \
    tracer, which takes each wall hit's colour from the interpolated radiosity and follows \
    mirror and refracted rays: a mirror sphere on the floor (left) and a glass sphere on the \
    short block.",
    render,
};

/// The mirror sphere: on the floor in front of the tall block.
const MIRROR: (DVec3, f64) = (DVec3::new(420.0, 80.0, 150.0), 80.0);
/// The glass sphere: on top of the short block.
const GLASS: (DVec3, f64) = (DVec3::new(185.5, 245.0, 169.0), 80.0);

/// The hook that colours a box surface by the radiosity solution.
struct RadiosityHook(RadiosityField);

impl HitHook for RadiosityHook {
    fn attributes(&self, hit: &Hit, base: SurfaceAttributes) -> SurfaceAttributes {
        let radiance = self
            .0
            .radiance_at(hit.point.as_dvec3(), hit.normal.as_dvec3(), 0.5)
            .map_or(Color::ZERO, |l| l.as_vec3());
        SurfaceAttributes {
            color: radiance,
            ..base
        }
    }
}

/// An icosphere of 320 triangles as black patches (ρ = 0, E = 0), facing out.
fn sphere_patches((centre, radius): (DVec3, f64)) -> Vec<Patch> {
    let mesh = shading::sphere::icosphere(2);
    mesh.triangles
        .iter()
        .map(|t| {
            let v = t
                .iter()
                .map(|&i| centre + radius * mesh.positions[i as usize].as_dvec3())
                .collect();
            Patch::new(v, DVec3::ZERO, DVec3::ZERO)
        })
        .collect()
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let cornell = CornellBox::load()?;
    let mesh = cornell.mesh(45.0);
    let mut patches = mesh.patches.clone();
    patches.extend(sphere_patches(MIRROR));
    patches.extend(sphere_patches(GLASS));

    let start = Instant::now();
    let f = form_factor_matrix(&patches, Method::Hemicube { resolution: 64 });
    let ff_seconds = start.elapsed().as_secs_f64();
    let start = Instant::now();
    let options = SolveOptions {
        tolerance: 1e-6 * cornell.light_radiance.max_element(),
        ..SolveOptions::default()
    };
    let system = RadiositySystem::from_patches(&patches, f);
    let b = gauss_seidel(&system, &options)?.radiosity;
    let solve_seconds = start.elapsed().as_secs_f64();

    let start = Instant::now();
    let box_patches = mesh.patches.len();
    let field = RadiosityField::new(&mesh, &b[..box_patches]);
    let triangles: Vec<[u32; 3]> = mesh
        .corners
        .iter()
        .flat_map(|c| {
            let c = c.map(|i| i as u32);
            [[c[0], c[1], c[2]], [c[0], c[2], c[3]]]
        })
        .collect();
    let positions: Vec<Vec3> = mesh.vertices.iter().map(|v| v.as_vec3()).collect();
    let walls = TriangleMesh::new(shading::mesh::Mesh::from_triangles(positions, triangles));
    let emit_radiosity = Material {
        color: Color::ONE,
        k_a: 1.0,
        k_d: 0.0,
        k_s: 0.0,
        ..Material::default()
    };
    let mirror = Material {
        color: Color::ZERO,
        k_a: 0.0,
        k_d: 0.0,
        k_s: 0.0,
        k_r: 0.9,
        ..Material::default()
    };
    let glass = Material {
        color: Color::ZERO,
        k_a: 0.0,
        k_d: 0.0,
        k_s: 0.0,
        k_r: 0.1,
        k_t: 0.9,
        eta: 1.5,
        ..Material::default()
    };
    let sphere =
        |(centre, radius): (DVec3, f64)| Box::new(Sphere::new(centre.as_vec3(), radius as f32));
    let tracer = Tracer {
        world: World {
            objects: vec![
                Object {
                    shape: Box::new(walls),
                    material: emit_radiosity,
                    hook: Some(Box::new(RadiosityHook(field))),
                },
                Object {
                    shape: sphere(MIRROR),
                    material: mirror,
                    hook: None,
                },
                Object {
                    shape: sphere(GLASS),
                    material: glass,
                    hook: None,
                },
            ]
            .into(),
            lights: Vec::new(),
            ambient_light: Color::ONE,
            background: Color::ZERO,
        },
        settings: TraceSettings {
            // Millimetres: epsilons of a hundredth of a millimetre.
            ray_epsilon: 0.01,
            shadow_epsilon: 0.01,
            ..TraceSettings::default()
        },
    };
    let size = 480;
    let view = ViewingTransform::new(&camera(&cornell, 1.0), size, size)?;
    let image = trace_image(
        &tracer,
        &view,
        Sampler::Regular { n: 2 },
        &RenderConfig::default(),
    )
    .image;
    let trace_seconds = start.elapsed().as_secs_f64();
    let path = out_dir.join("cornell_with_tracer.png");
    write_png(&Tone::for_box(&cornell, 2.0).apply_image(&image), &path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "Measured: {} patches ({box_patches} of the box); form factors {ff_seconds:.2} s, \
             solve {solve_seconds:.2} s, trace {trace_seconds:.2} s.",
            patches.len()
        ),
    })
}
