//! Extra 5.6.1: environment maps. A cube map and a sphere map of a room rendered round a
//! point, and a mirror ball's reflection looked up in them, beside the traced reflection, for
//! a far room and a near one.
//!
//! The room ([`crate::environment_map::room`]) scales with its distance, so
//! seen from the ball's centre it is the same at every distance and so are
//! its maps; only the parallax changes. Rows, top to bottom:
//!
//! - the cube map as an unfolded cross (+y on top, then −x, −z, +x, +z
//!   round the middle, −y below) and the sphere map made from it for the
//!   viewer's direction;
//! - the room 300 ball radii away: the traced reflection, the cube map's,
//!   the sphere map's (hard to tell apart);
//! - the room 3 radii away: the traced reflection, the cube map's (the
//!   walls and pillars in the wrong place: the map assumed them infinitely
//!   far), and the cube map with parallax correction against the walls
//!   (walls right, pillars still wrong).
//!
//! `cargo run --release -p realtime --example environment_maps` writes
//! `out/realtime/environment_maps.png`.

use super::side_by_side;
use crate::environment_map::{CubeMap, MapKind, SphereMap, compare, mirror_camera, room};
use glam::Vec3;
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "environment_maps",
    label: "Extra 5.6.1",
    caption: "Environment maps. Top: a room's cube map, unfolded, and the sphere map made from \
    it. Middle: a mirror ball in the room 300 ball radii away, its reflection traced, looked up \
    in the cube map, and in the sphere map. Bottom: the room 3 radii away, traced, by the cube \
    map (walls and pillars misplaced: the map assumes its surroundings infinitely far), and by \
    the cube map corrected against the room's walls (walls right, pillars still wrong).",
    render,
};

/// The size of a view panel.
const VIEW: (u32, u32) = (320, 240);

/// The cube map unfolded as a cross on white: −x, −z, +x, +z in the middle row, +y above −z, −y below it.
fn cross(map: &CubeMap) -> image::RgbImage {
    let n = map.size;
    let mut out = image::RgbImage::from_pixel(4 * n, 3 * n, image::Rgb([255, 255, 255]));
    // (face, column, row) of the cross; faces in the order of `FACES`: +x −x +y −y +z −z.
    for (face, column, row) in [
        (1, 0, 1),
        (5, 1, 1),
        (0, 2, 1),
        (4, 3, 1),
        (2, 1, 0),
        (3, 1, 2),
    ] {
        let texels = &map.faces[face];
        let image =
            lighting::output::to_srgb8(&lighting::output::LinearImage::from_fn(n, n, |x, y| {
                image::Rgb(texels[(y * n + x) as usize].to_array())
            }));
        image::imageops::overlay(&mut out, &image, (column * n) as i64, (row * n) as i64);
    }
    out
}

/// The sphere map as an image.
fn sphere_image(map: &SphereMap) -> image::RgbImage {
    lighting::output::to_srgb8(&lighting::output::LinearImage::from_fn(
        map.size,
        map.size,
        |x, y| image::Rgb(map.texels[(y * map.size + x) as usize].to_array()),
    ))
}

/// Writes the PNG into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let (w, h) = VIEW;
    let distance = 300.0;
    let scene = room(distance);
    let cube = CubeMap::render(&scene, Vec3::ZERO, 128, 0.25 * distance, 4.0 * distance);
    let camera = mirror_camera(distance, w as f32 / h as f32);
    let sphere = SphereMap::from_cube_map(&cube, camera.look_at - camera.look_from, 384);
    let maps_row = side_by_side(&[cross(&cube), sphere_image(&sphere)], 2, 6);
    let size = super::chart_environment_map::CUBE_SIZE;
    let far_cube = compare(distance, MapKind::Cube, size, w, h);
    let far_sphere = compare(distance, MapKind::Sphere, size, w, h);
    let near = 3.0;
    let near_cube = compare(near, MapKind::Cube, size, w, h);
    let near_local = compare(near, MapKind::LocalCube, size, w, h);
    let views = [
        far_cube.traced_image.clone(),
        far_cube.map_image.clone(),
        far_sphere.map_image.clone(),
        near_cube.traced_image.clone(),
        near_cube.map_image.clone(),
        near_local.map_image.clone(),
    ];
    let figure = side_by_side(&[maps_row, side_by_side(&views, 3, 6)], 1, 0);
    let path = super::write_png(out_dir, "environment_maps.png", &figure)?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!(
            "This run (PSNR over the ball's pixels against the traced reflection, cube faces \
             {size} texels): room {distance} radii away, cube map {:.1} dB, sphere map {:.1} dB; \
             room {near} radii away, cube map {:.1} dB, corrected against the walls {:.1} dB.",
            far_cube.psnr, far_sphere.psnr, near_cube.psnr, near_local.psnr
        ),
    })
}
