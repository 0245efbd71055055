//! Chart 5.6.5: the environment map's failure measured. PSNR of a mirror ball's reflection
//! looked up in a map against the traced reflection, as a function of how far the room is,
//! and as a function of the map's size; and the time of each way.
//!
//! The room of [`crate::environment_map::room`] is scaled from 2.6 to 1000
//! ball radii (the ball fixed, radius 1; the camera fixed, 2.4 from its
//! centre). The cube map is right where the room is far and fails as it
//! comes near (the map assumes it infinitely far); the sphere map made from
//! it loses a little more at the rim; the cube map corrected against the
//! room's walls keeps the walls right even near, but not the pillars in
//! the room. At a far room the error that is left is the map's resolution:
//! the second panel gives it against the cube face's size, with the time
//! to render the map. Times are single runs on a shared machine.
//!
//! `cargo run --release -p realtime --example chart_environment_map` writes
//! `out/realtime/chart_environment_map.svg` and `.csv` (columns
//! `method,param,error,seconds`: param = the room's distance or the face size, error = RMS
//! difference in 8-bit levels over the ball, seconds = shading the view (and, for the sizes,
//! rendering the map); then `psnr_db`).

use super::lines::{LinePanel, plot_lines};
use crate::environment_map::{MapKind, compare};
use lighting::chart::Series;
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "chart_environment_map",
    label: "Chart 5.6.5",
    caption: "The environment map's failure: PSNR of a mirror ball's reflection looked up in \
    a cube map, a sphere map and a cube map corrected against the room's walls, against the \
    traced reflection, as the room goes from 2.6 to 1000 ball radii away, with the 30 dB \
    target; and, for a far room, PSNR against the cube face's size with the time to render \
    the map. The plain maps are right only for a far room; the corrected map keeps the walls \
    right near, and fails on the pillars inside the room.",
    render,
};

/// The cube face's size of the distance series (texels).
pub const CUBE_SIZE: u32 = 256;

/// The view's size.
pub const VIEW: (u32, u32) = (400, 300);

/// The room's distances, in ball radii.
pub const DISTANCES: [f32; 11] = [
    2.6, 3.0, 4.0, 6.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0,
];

/// Writes the chart and its CSV into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let (w, h) = VIEW;
    let methods = [
        ("cube map", MapKind::Cube),
        ("sphere map", MapKind::Sphere),
        ("cube map, corrected", MapKind::LocalCube),
    ];
    let mut csv = String::from("method,param,error,seconds,psnr_db\n");
    let rms = |psnr: f64| 255.0 * 10f64.powf(-psnr / 20.0);
    let mut by_distance = Vec::new();
    let mut traced_seconds = Vec::new();
    for (name, kind) in methods {
        let mut points = Vec::new();
        for d in DISTANCES {
            let c = compare(d, kind, CUBE_SIZE, w, h);
            let _ = writeln!(
                csv,
                "{name},{d},{},{},{}",
                rms(c.psnr),
                c.seconds_map,
                c.psnr
            );
            if kind == MapKind::Cube {
                traced_seconds.push(c.seconds_traced);
            }
            points.push((d as f64, c.psnr));
        }
        by_distance.push(Series {
            name: name.into(),
            points,
        });
    }
    for (d, s) in DISTANCES.iter().zip(&traced_seconds) {
        let _ = writeln!(csv, "traced,{d},0,{s},inf");
    }
    let far = 300.0;
    let mut by_size = Vec::new();
    let mut build = Vec::new();
    for size in [32u32, 64, 128, 256, 512, 1024] {
        let c = compare(far, MapKind::Cube, size, w, h);
        let _ = writeln!(
            csv,
            "cube map at {far},{size},{},{},{}",
            rms(c.psnr),
            c.seconds_build + c.seconds_map,
            c.psnr
        );
        by_size.push((size as f64, c.psnr));
        build.push((size as f64, c.seconds_build * 1e3));
    }
    let path_csv = out_dir.join("chart_environment_map.csv");
    lighting::output::write_text(&path_csv, &csv)?;
    let target = |x0: f64, x1: f64| Series {
        name: "30 dB target".into(),
        points: vec![(x0, 30.0), (x1, 30.0)],
    };
    let mut distance_series = by_distance.clone();
    distance_series.push(target(
        DISTANCES[0] as f64,
        DISTANCES[DISTANCES.len() - 1] as f64,
    ));
    let svg = out_dir.join("chart_environment_map.svg");
    plot_lines(
        &svg,
        "Environment maps: reflection error against the room's distance",
        &[
            LinePanel {
                title: format!("PSNR against the traced reflection (faces {CUBE_SIZE}²)"),
                x_label: "distance of the room (ball radii)".into(),
                y_label: "PSNR over the ball (dB)".into(),
                x_log: true,
                y_log: false,
                series: distance_series,
            },
            LinePanel {
                title: format!("room {far} radii away: the map's resolution"),
                x_label: "cube face (texels)".into(),
                y_label: "PSNR (dB)".into(),
                x_log: true,
                y_log: false,
                series: vec![
                    Series {
                        name: "cube map".into(),
                        points: by_size.clone(),
                    },
                    target(32.0, 1024.0),
                ],
            },
            LinePanel {
                title: "time to render the cube map".into(),
                x_label: "cube face (texels)".into(),
                y_label: "milliseconds".into(),
                x_log: true,
                y_log: true,
                series: vec![Series {
                    name: "cube map".into(),
                    points: build,
                }],
            },
        ],
        3,
    )?;
    let psnr_at = |series: &Series, d: f64| {
        series
            .points
            .iter()
            .find(|p| p.0 == d)
            .map_or(f64::NAN, |p| p.1)
    };
    let crossing = by_distance[0]
        .points
        .iter()
        .find(|p| p.1 >= 30.0)
        .map_or("never".to_owned(), |p| format!("from {} radii", p.0));
    Ok(FigureOutput {
        files: vec![svg, path_csv],
        measured: format!(
            "This run: the cube map reaches 30 dB {crossing}; at 3 radii cube {:.1} dB, sphere \
             {:.1}, corrected {:.1}; at 500 radii cube {:.1}, sphere {:.1}, corrected {:.1}. \
             Faces of 32 to 1024 texels at 300 radii: {:.1} to {:.1} dB.",
            psnr_at(&by_distance[0], 3.0),
            psnr_at(&by_distance[1], 3.0),
            psnr_at(&by_distance[2], 3.0),
            psnr_at(&by_distance[0], 500.0),
            psnr_at(&by_distance[1], 500.0),
            psnr_at(&by_distance[2], 500.0),
            by_size[0].1,
            by_size[by_size.len() - 1].1
        ),
    })
}
