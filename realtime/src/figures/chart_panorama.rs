//! Chart 5.6.6: what a panorama viewer gets wrong and what it costs. PSNR of views
//! re-projected from a cylindrical panorama against the true renders, as the viewer zooms in,
//! for panoramas of four sizes; and the time of a view, re-projected or rendered, against the
//! triangles in the scene.
//!
//! Views from node 0 of the hall ([`crate::panorama::hall`]) at 320 × 240, level, at eight
//! pans a turn apart; for each field of view (90° down to 7.5°) the MSE of the eight is
//! averaged. Zooming in magnifies the panorama's texels (a view of `θ` degrees over 240 rows
//! puts `240/θ` pixels on a degree, the panorama `W/360`), which blurs the edges: from 90° to 20°
//! the error grows at every size. But a PSNR over the whole view also follows how many edges
//! the view holds, and the views of 10° and below hold mostly flat wall, so there it rises
//! again (the test `a_reprojected_view_matches_the_true_render_and_zooming_past_the_panorama_blurs_it`
//! checks it on one view). The second panel is the chapter's point
//! about image-based rendering: re-projecting costs the same whatever the scene holds, while
//! rasterizing grows with its triangles (here the hall plus up to a million triangles of
//! spheres; timing only). Single runs on a shared machine.
//!
//! `cargo run --release -p realtime --example chart_panorama` writes
//! `out/realtime/chart_panorama.svg` and `.csv` (columns `method,param,error,seconds`: param =
//! the field of view in degrees (or the scene's triangles, for the times), error = RMS in 8-bit
//! levels, seconds = the view's time; then `psnr_db`).

use super::lines::{LinePanel, plot_lines};
use crate::image_error::mean_squared_error;
use crate::panorama::{HALL_NODES, Panorama, PanoramaSettings, ViewDirection, hall};
use lighting::chart::Series;
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::f32::consts::TAU;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "chart_panorama",
    label: "Chart 5.6.6",
    caption: "Panoramas: PSNR of perspective views re-projected from a cylindrical panorama \
    against the true renders, as the view zooms in from 90° to 7.5°, for panoramas 512 to 4096 \
    texels round; and the time of one view re-projected and rasterized, against the triangles \
    in the scene. Each doubling of the panorama gains a few dB at every zoom. From 90° to 20° \
    the error grows as the view zooms in, at every size; at 10° and below the eight views hold \
    mostly flat patches of wall, and a PSNR over the whole view rises again: it follows what \
    the view holds as well as the zoom. \
    Re-projection costs about the same whatever the scene holds; rasterizing grows with its \
    triangles and falls behind past a few tens of thousands.",
    render,
};

/// The view's size.
pub const VIEW: (u32, u32) = (320, 240);

/// The fields of view, in degrees.
pub const FIELDS_OF_VIEW: [f32; 6] = [90.0, 60.0, 40.0, 20.0, 10.0, 7.5];

/// Writes the chart and its CSV into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let scene = hall();
    let (w, h) = VIEW;
    let aspect = w as f32 / h as f32;
    let mut csv = String::from("method,param,error,seconds,psnr_db\n");
    let mut zoom_series = Vec::new();
    let mut reproject_seconds = Vec::new();
    for width in [512u32, 1024, 2048, 4096] {
        let p = Panorama::render(
            &scene,
            HALL_NODES[0],
            &PanoramaSettings {
                width,
                ..PanoramaSettings::default()
            },
        );
        let mut points = Vec::new();
        for vfov in FIELDS_OF_VIEW {
            let (mut mse, mut seconds) = (0.0, 0.0);
            for k in 0..8 {
                let view = ViewDirection {
                    pan: TAU * k as f32 / 8.0,
                    tilt: 0.0,
                    vfov,
                };
                let start = Instant::now();
                let image = lighting::output::to_srgb8(&p.reproject(&view, w, h));
                seconds += start.elapsed().as_secs_f64() / 8.0;
                let truth = scene.render(&view.camera(p.centre, aspect), w, h).to_rgb8();
                mse += mean_squared_error(&image, &truth, None).unwrap_or(0.0) / 8.0;
            }
            let psnr = 10.0 * (255.0f64 * 255.0 / mse.max(1e-12)).log10();
            let _ = writeln!(
                csv,
                "panorama {width},{vfov},{},{seconds},{psnr}",
                mse.sqrt()
            );
            points.push((vfov as f64, psnr));
            reproject_seconds.push(seconds);
        }
        zoom_series.push(Series {
            name: format!("panorama {width} × {}", p.height),
            points,
        });
    }
    // The time of a view against the scene's triangles: the hall plus spheres, rasterized;
    // re-projection does not look at the scene at all.
    let view = ViewDirection {
        pan: 0.0,
        tilt: 0.0,
        vfov: 60.0,
    };
    let camera = view.camera(HALL_NODES[0], aspect);
    let p = Panorama::render(&scene, HALL_NODES[0], &PanoramaSettings::default());
    let mut raster = Vec::new();
    let mut reproject = Vec::new();
    for extra in [0usize, 1, 4, 16, 64] {
        // `extra` icospheres of 20,480 triangles in a row in front of the node.
        let spheres: Vec<shading::mesh::Mesh> = (0..extra)
            .map(|k| {
                shading::sphere::icosphere(5).transform(
                    glam::Mat4::from_translation(glam::Vec3::new(
                        -3.0 + 6.0 * (k as f32 + 0.5) / extra.max(1) as f32,
                        0.4,
                        -4.0,
                    )) * glam::Mat4::from_scale(glam::Vec3::splat(0.2)),
                )
            })
            .collect();
        let refs: Vec<&shading::mesh::Mesh> = spheres.iter().collect();
        let triangles =
            12 * scene.boxes.len() + spheres.iter().map(|s| s.triangle_count()).sum::<usize>();
        let start = Instant::now();
        let g = scene.gbuffer(&camera, w, h, &refs);
        let _colors: Vec<glam::Vec3> = g.pixels().iter().map(|s| scene.radiance(s)).collect();
        let raster_seconds = start.elapsed().as_secs_f64();
        let start = Instant::now();
        let _ = p.reproject(&view, w, h);
        let reproject_seconds = start.elapsed().as_secs_f64();
        let _ = writeln!(csv, "rasterized,{triangles},0,{raster_seconds},inf");
        let _ = writeln!(csv, "re-projected,{triangles},0,{reproject_seconds},inf");
        raster.push((triangles as f64, raster_seconds * 1e3));
        reproject.push((triangles as f64, reproject_seconds * 1e3));
    }
    let path_csv = out_dir.join("chart_panorama.csv");
    lighting::output::write_text(&path_csv, &csv)?;
    let svg = out_dir.join("chart_panorama.svg");
    plot_lines(
        &svg,
        "Panoramas: re-projection error against zoom, and cost against scene size",
        &[
            LinePanel {
                title: "PSNR of re-projected views (mean of 8 pans)".into(),
                x_label: "vertical field of view (degrees; smaller is zoomed in)".into(),
                y_label: "PSNR against the render (dB)".into(),
                x_log: true,
                y_log: false,
                series: zoom_series.clone(),
            },
            LinePanel {
                title: format!("one view, {w} × {h}"),
                x_label: "triangles in the scene".into(),
                y_label: "milliseconds".into(),
                x_log: true,
                y_log: true,
                series: vec![
                    Series {
                        name: "rasterized".into(),
                        points: raster.clone(),
                    },
                    Series {
                        name: "re-projected from the panorama".into(),
                        points: reproject.clone(),
                    },
                ],
            },
        ],
        2,
    )?;
    let at = |s: &Series, vfov: f32| {
        s.points
            .iter()
            .find(|p| p.0 == vfov as f64)
            .map_or(f64::NAN, |p| p.1)
    };
    Ok(FigureOutput {
        files: vec![svg, path_csv],
        measured: format!(
            "This run: at 60° the panoramas of 512, 1024, 2048 and 4096 texels give {:.1}, {:.1}, \
             {:.1} and {:.1} dB; zoomed to 7.5°, {:.1}, {:.1}, {:.1} and {:.1} dB. One view \
             rasterized in {:.1} ms with {} triangles and {:.1} ms with {}; re-projected in {:.1} \
             to {:.1} ms.",
            at(&zoom_series[0], 60.0),
            at(&zoom_series[1], 60.0),
            at(&zoom_series[2], 60.0),
            at(&zoom_series[3], 60.0),
            at(&zoom_series[0], 7.5),
            at(&zoom_series[1], 7.5),
            at(&zoom_series[2], 7.5),
            at(&zoom_series[3], 7.5),
            raster[0].1,
            raster[0].0,
            raster[raster.len() - 1].1,
            raster[raster.len() - 1].0,
            reproject.iter().map(|p| p.1).fold(f64::INFINITY, f64::min),
            reproject.iter().map(|p| p.1).fold(0.0, f64::max),
        ),
    })
}
