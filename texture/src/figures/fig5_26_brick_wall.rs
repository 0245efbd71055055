//! Fig. 5.26: a brick wall, grass and sky, eight polygons and three images (section 5.4).
//!
//! The chapter's opening example of texture mapping: the whole scene is eight
//! quadrilaterals, the six faces of a long box for the wall, one for the
//! ground and one for the sky, and all its detail is in images mapped onto
//! them. Here each quadrilateral is a two-triangle mesh whose vertices carry
//! (u, v) in metres along its edges; a [`TextureHook`] maps them to (s, t)
//! with a [`LinearMap`] and modulates the colour C by the image, bilinearly
//! interpolated ([`Bilinear`]).
//!
//! - **The bricks** are an image file, `texture/assets/bricks.png` (4 bricks
//!   by 8 courses, tileable, drawn once by a script), loaded at run time with
//!   [`Texture::load`] from [`lighting::output::assets_dir`] and repeated every
//!   metre on every face of the wall.
//! - **The grass and the sky** are images too, baked at run time from the
//!   procedural [`Grass`](crate::procedural::Grass) and [`Sky`](crate::procedural::Sky) of Fig. 5.26's procedural twin
//!   ([`super::fig5_26_grass_and_sky`]): the grass into a tileable 256² image
//!   (four shifted copies cross-faded, so its repeats every 8 m have no seam),
//!   the sky into one 640 × 128 image stretched over a backdrop 400 m wide and 81 m high.
//!
//! The sun is a point light behind the viewer, so the wall casts its shadow
//! onto the grass; the sky is lit by the ambient term alone (Ka = 1, Kd = 0).
//! 3 × 3 supersampling.
//!
//! What to look for: the courses of bricks converge towards the wall's far
//! end, as straight lines must under perspective on a flat face; the end face
//! carries the same bricks; the grass repeats without a visible seam and fades
//! to its average towards the horizon; eight polygons look like a scene.
//!
//! `cargo run --release -p texture --example fig5_26_brick_wall`
//! writes `out/texture/fig5_26_brick_wall.png`.

use super::{View, ray_traced};
use crate::mapping::{LinearMap, Mapping, TextureHook};
use crate::procedural::ColorTexture;
use crate::texture::Texture;
use glam::{Vec2, Vec3};
use lighting::figure::{Figure, FigureOutput};
use lighting::output::{assets_dir, write_png};
use lighting::{Color, Light, Material};
use raytrace::mesh::TriangleMesh;
use raytrace::sampling::Sampler;
use raytrace::tracer::Object;
use shading::camera::Camera;
use shading::mesh::Mesh;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "texture",
    name: "fig5_26_brick_wall",
    label: "Fig. 5.26",
    caption: "A brick wall, grass and sky: eight quadrilaterals (a box for the wall, one for \
    the ground, one for the sky) and all the detail in images mapped onto them, the bricks \
    loaded from a PNG file; the courses converge under perspective and the wall casts its \
    shadow on the grass.",
    render,
};

/// The image width in pixels.
const WIDTH: u32 = 480;
/// The image height in pixels.
const HEIGHT: u32 = 270;

/// An image texture looked up bilinearly ([`crate::sampler::bilinear`]), not by its nearest texel.
pub struct Bilinear(pub Texture);

impl ColorTexture for Bilinear {
    fn color(&self, s: f32, t: f32) -> Color {
        crate::sampler::bilinear(&self.0, Vec2::new(s, t)).value
    }
}

/// The quadrilateral `corner`, `corner + edge_u`, `corner + edge_u + edge_v`, `corner + edge_v`
/// as a two-triangle mesh, its (u, v) in metres along the two edges.
///
/// Its face normal is `edge_u × edge_v`: the edges are given counter-clockwise seen from
/// the side that faces out.
pub fn quadrilateral(corner: Vec3, edge_u: Vec3, edge_v: Vec3) -> Mesh {
    let (lu, lv) = (edge_u.length(), edge_v.length());
    Mesh {
        positions: vec![
            corner,
            corner + edge_u,
            corner + edge_u + edge_v,
            corner + edge_v,
        ],
        normals: None,
        uvs: Some(vec![
            Vec2::ZERO,
            Vec2::new(lu, 0.0),
            Vec2::new(lu, lv),
            Vec2::new(0.0, lv),
        ]),
        triangles: vec![[0, 1, 2], [0, 2, 3]],
    }
}

/// The six faces of the box with corner `corner` and edges `x`, `y` (up), `z`
/// (a right-handed frame), each face's u along its horizontal edge and v upward
/// where it has one, counter-clockwise seen from outside.
pub fn box_faces(corner: Vec3, x: Vec3, y: Vec3, z: Vec3) -> [Mesh; 6] {
    let far = corner + z;
    [
        quadrilateral(far, x, y),             // the face towards +z
        quadrilateral(corner + x, -x, y),     // the face towards -z
        quadrilateral(corner, z, y),          // the end towards -x
        quadrilateral(corner + x + z, -z, y), // the end towards +x
        quadrilateral(corner + y + z, x, -z), // the top
        quadrilateral(corner, x, z),          // the bottom
    ]
}

/// `f` over the unit square made periodic: four copies shifted by one period,
/// cross-faded with bilinear weights, so that the edges of the square match.
fn tileable(n: u32, f: impl Fn(f32, f32) -> Color) -> Texture {
    Texture::from_fn(n, n, |a, b| {
        let (s, t) = ((a as f32 + 0.5) / n as f32, (b as f32 + 0.5) / n as f32);
        f(s, t) * (1.0 - s) * (1.0 - t)
            + f(s - 1.0, t) * s * (1.0 - t)
            + f(s, t - 1.0) * (1.0 - s) * t
            + f(s - 1.0, t - 1.0) * s * t
    })
}

/// An object of `material` with the image `texture`, one repeat per `tile` metres in (u, v).
fn textured(mesh: Mesh, material: Material, texture: &Texture, tile: Vec2) -> Object {
    Object {
        shape: Box::new(TriangleMesh::new(mesh)),
        material,
        hook: Some(Box::new(TextureHook {
            texture: Bilinear(texture.clone()),
            mapping: Mapping::Parameters(LinearMap {
                scale: tile.recip(),
                offset: Vec2::ZERO,
            }),
        })),
    }
}

/// Renders the figure into `out_dir`.
// ANCHOR: render
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let bricks = Texture::load(assets_dir("texture")?.join("bricks.png"))?;
    let grass = super::fig5_26_grass_and_sky::grass();
    let grass = tileable(256, |s, t| grass.color(s, t));
    let sky = super::fig5_26_grass_and_sky::sky();
    // 6.5 units of noise across and 1 up, the backdrop is 400 m by 81 m.
    let sky = Texture::from_fn(640, 128, |a, b| {
        sky.color(6.5 * (a as f32 + 0.5) / 640.0, (b as f32 + 0.5) / 128.0)
    });

    let lit = Material {
        k_a: 0.3,
        k_d: 0.9,
        k_s: 0.0,
        ..Material::default()
    };
    // The wall: 9 m long, 1.8 m high, 0.4 m thick, turned 40° away from the view.
    let along = Vec3::new(40f32.to_radians().cos(), 0.0, -40f32.to_radians().sin());
    let across = Vec3::Y.cross(along).normalize() * -1.0;
    let wall = box_faces(
        Vec3::new(-4.0, 0.0, -4.5),
        9.0 * along,
        1.8 * Vec3::Y,
        0.4 * across,
    );
    let mut objects: Vec<Object> = wall
        .into_iter()
        .map(|face| textured(face, lit, &bricks, Vec2::ONE))
        .collect();
    // The ground: 400 m by 140 m, the grass repeated every 8 m.
    objects.push(textured(
        quadrilateral(
            Vec3::new(-200.0, 0.0, 20.0),
            400.0 * Vec3::X,
            -140.0 * Vec3::Z,
        ),
        Material { k_a: 0.35, ..lit },
        &grass,
        Vec2::splat(8.0),
    ));
    // The sky: a backdrop 400 m by 81 m at the ground's far edge, shown once.
    let ambient_only = Material {
        k_a: 1.0,
        k_d: 0.0,
        k_s: 0.0,
        ..Material::default()
    };
    objects.push(textured(
        quadrilateral(
            Vec3::new(-200.0, -1.0, -120.0),
            400.0 * Vec3::X,
            81.0 * Vec3::Y,
        ),
        ambient_only,
        &sky,
        Vec2::new(400.0, 81.0),
    ));
    let polygons = objects.len();

    let sun = Light::Point {
        position: Vec3::new(-150.0, 120.0, 200.0),
        intensity: Color::new(1.0, 0.97, 0.9),
    };
    let view = View {
        camera: Camera {
            look_from: Vec3::new(-1.0, 1.6, 2.0),
            look_at: Vec3::new(1.0, 1.5, -10.0),
            vup: Vec3::Y,
            vfov: 55.0,
            ..Camera::default()
        },
        width: WIDTH,
        height: HEIGHT,
        sampler: Sampler::SS3,
    };
    let image = ray_traced(objects, vec![sun], Color::new(0.75, 0.8, 0.9), &view)?;
    let path = out_dir.join(format!("{}.png", FIGURE.name));
    write_png(&image, &path)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "{polygons} polygons; the brick image bricks.png is {} x {} texels, the grass {} x {}, \
             the sky {} x {}.",
            bricks.width(),
            bricks.height(),
            grass.width(),
            grass.height(),
            sky.width(),
            sky.height()
        ),
    })
}
// ANCHOR_END: render

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_face_of_the_box_faces_out() {
        let (corner, x, y, z) = (Vec3::ZERO, Vec3::X, Vec3::Y, Vec3::Z);
        let centre = 0.5 * (x + y + z);
        for face in box_faces(corner, x, y, z) {
            let p = &face.positions;
            let normal = (p[1] - p[0]).cross(p[3] - p[0]);
            let middle = 0.25 * p.iter().sum::<Vec3>();
            assert!(normal.dot(middle - centre) > 0.0, "{p:?}");
        }
    }

    #[test]
    fn the_cross_faded_image_is_periodic() {
        let f = |s: f32, t: f32| Color::new(s.sin() + 2.0 * t, t * t, s * t);
        let n = 64;
        let image = tileable(n, f);
        // Texels on opposite edges differ by one texel's step, not by the jump of f.
        for k in 0..n as i64 {
            let (left, right) = (image.texel(0, k), image.texel(n as i64 - 1, k));
            let (bottom, top) = (image.texel(k, 0), image.texel(k, n as i64 - 1));
            assert!((left - right).abs().max_element() < 0.1, "row {k}");
            assert!((bottom - top).abs().max_element() < 0.1, "column {k}");
        }
    }
}
