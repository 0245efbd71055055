//! Chart 5.6.4: visibility culling along a camera path round and through the housing of
//! Fig. 5.44: triangles and objects drawn and the time of each frame, for every method.
//!
//! The path ([`Housing::camera_path`]) orbits the closed housing for its
//! first half and walks through its nine compartments for the second. Each
//! frame is drawn five ways at 640 × 480 (full detail): with no culling at
//! all, with back-face culling, with back-face and view-frustum culling
//! (the pipeline's default, the reference image), and with that plus the
//! PVS of the eye's cell or the hierarchical z-buffer. Every image drawn
//! with the PVS or the hierarchical z-buffer is compared with the
//! reference, pixel by pixel. Times are single frames after a warm-up, on
//! a shared machine: read the ratios, not the milliseconds.
//!
//! `cargo run --release -p realtime --example chart_culling` writes
//! `out/realtime/chart_culling.svg` and `.csv` (columns `method,param,error,seconds` with
//! param = the frame, error = pixels that differ from the reference, seconds = the frame's
//! time; then `objects,triangles,inside`), and `chart_culling.md`, the table of the outside
//! and inside views of Fig. 5.44 by method, with the PVS's build time and memory.

use super::lines::{LinePanel, plot_lines};
use super::median_frame;
use crate::housing::Housing;
use crate::pipeline::{FrameReport, Occlusion, Settings};
use crate::pvs::PvsSettings;
use lighting::chart::Series;
use lighting::figure::{Figure, FigureOutput};
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "realtime",
    name: "chart_culling",
    label: "Chart 5.6.4",
    caption: "Visibility culling along a path that orbits the closed housing of Fig. 5.44 and \
    then walks through its compartments: triangles drawn, objects sent and frame time per \
    frame, with no culling, back-face culling, back-face and view-frustum culling, and that \
    plus the potentially visible set of the eye's cell or the hierarchical z-buffer. Outside, \
    both occlusion methods send the housing alone; inside, the PVS sends the compartment and \
    what its doors show. Every frame drawn with either is compared pixel by pixel with the \
    frame drawn without them.",
    render,
};

/// Frames along the path.
pub const FRAMES: usize = 60;

/// The frame size.
pub const SIZE: (u32, u32) = (640, 480);

/// The five ways a frame is drawn: a name, the pipeline's settings and whether to use the PVS (`Some(true)`) or the hierarchical z-buffer (`Some(false)`).
fn methods() -> [(&'static str, Settings, Option<bool>); 5] {
    let base = super::culling_settings();
    [
        (
            "no culling",
            Settings {
                back_face_culling: false,
                frustum_culling: false,
                ..base
            },
            None,
        ),
        (
            "back faces",
            Settings {
                frustum_culling: false,
                ..base
            },
            None,
        ),
        ("back faces + frustum", base, None),
        ("+ PVS", base, Some(true)),
        ("+ hierarchical z", base, Some(false)),
    ]
}

/// Writes the chart, its CSV and the table into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let housing = super::housing()?;
    let start = Instant::now();
    let pvs = housing.build_pvs(&PvsSettings::default());
    let build_seconds = start.elapsed().as_secs_f64();
    let (w, h) = SIZE;
    let aspect = w as f32 / h as f32;
    let occlusion = |m: Option<bool>| match m {
        None => Occlusion::Off,
        Some(true) => Occlusion::Pvs(&pvs),
        Some(false) => Occlusion::HierarchicalZ(&housing.occluders),
    };
    let methods = methods();
    let cameras = Housing::camera_path(FRAMES, aspect);
    // rows[m][f] = (report, pixels that differ from the reference).
    let mut rows: Vec<Vec<(FrameReport, usize)>> = vec![Vec::new(); methods.len()];
    for camera in &cameras {
        let mut images = Vec::new();
        for (m, (_, settings, occ)) in methods.iter().enumerate() {
            let (report, image) =
                median_frame(&housing.scene, camera, settings, occlusion(*occ), 2, w, h);
            images.push(image);
            rows[m].push((report, 0));
        }
        for m in 3..methods.len() {
            let differ = images[m]
                .pixels()
                .zip(images[2].pixels())
                .filter(|(a, b)| a != b)
                .count();
            rows[m].last_mut().expect("just pushed").1 = differ;
        }
    }
    let inside = |f: usize| f >= FRAMES / 2;

    let csv = out_dir.join("chart_culling.csv");
    let mut text = String::from("method,param,error,seconds,objects,triangles,inside\n");
    for (m, (name, _, _)) in methods.iter().enumerate() {
        for (f, (r, differ)) in rows[m].iter().enumerate() {
            let _ = writeln!(
                text,
                "{name},{f},{differ},{},{},{},{}",
                r.seconds(),
                r.objects_drawn(),
                r.triangles_drawn(),
                inside(f) as u8
            );
        }
    }
    lighting::output::write_text(&csv, &text)?;

    let series = |value: &dyn Fn(&FrameReport) -> f64| {
        methods
            .iter()
            .enumerate()
            .map(|(m, (name, _, _))| Series {
                name: (*name).into(),
                points: rows[m]
                    .iter()
                    .enumerate()
                    .map(|(f, (r, _))| (f as f64, value(r)))
                    .collect(),
            })
            .collect::<Vec<_>>()
    };
    let panel = |title: &str, y_label: &str, y_log: bool, series: Vec<Series>| LinePanel {
        title: title.into(),
        x_label: format!("frame (outside up to {}, then inside)", FRAMES / 2 - 1),
        y_label: y_label.into(),
        x_log: false,
        y_log,
        series,
    };
    let svg = out_dir.join("chart_culling.svg");
    plot_lines(
        &svg,
        "Culling along a path round and through the housing",
        &[
            panel(
                "triangles drawn",
                "triangles",
                true,
                series(&|r| r.triangles_drawn() as f64),
            ),
            panel(
                "objects sent down the pipeline",
                "objects",
                true,
                series(&|r| r.objects_drawn() as f64),
            ),
            panel(
                "frame time",
                "milliseconds",
                true,
                series(&|r| r.seconds() * 1e3),
            ),
        ],
        3,
    )?;

    // The table of the two views of Fig. 5.44.
    let mut table = String::from(
        "| view | method | objects | triangles drawn | ms (median of 9) | same image |\n|---|---|---|---|---|---|\n",
    );
    let mut summary = Vec::new();
    for (view, camera) in [
        ("outside", Housing::outside_camera(aspect)),
        ("inside", Housing::inside_camera(aspect)),
    ] {
        let (_, reference) = median_frame(
            &housing.scene,
            &camera,
            &methods[2].1,
            Occlusion::Off,
            1,
            w,
            h,
        );
        let mut drawn = Vec::new();
        for (name, settings, occ) in &methods {
            let (r, image) =
                median_frame(&housing.scene, &camera, settings, occlusion(*occ), 9, w, h);
            let _ = writeln!(
                table,
                "| {view} | {name} | {} | {} | {:.1} | {} |",
                r.objects_drawn(),
                r.triangles_drawn(),
                r.seconds() * 1e3,
                if image == reference { "yes" } else { "no" }
            );
            drawn.push(r.triangles_drawn());
        }
        summary.push(format!(
            "{view}: {} triangles with no culling, {} with back faces and frustum, {} with the \
             PVS ({:.2} of frustum culling's), {} with the hierarchical z-buffer",
            drawn[0],
            drawn[2],
            drawn[3],
            drawn[3] as f64 / drawn[2].max(1) as f64,
            drawn[4]
        ));
    }
    let _ = writeln!(
        table,
        "\nPVS: {} cells, {} rays, built in {:.2} s, {} bytes.",
        pvs.grid.cell_count(),
        pvs.rays_cast,
        build_seconds,
        pvs.memory_bytes()
    );
    let md = out_dir.join("chart_culling.md");
    lighting::output::write_text(&md, &table)?;

    let same = |m: usize| rows[m].iter().filter(|(_, d)| *d == 0).count();
    let median_ms = |m: usize, inside_part: bool| {
        let mut t: Vec<f64> = rows[m]
            .iter()
            .enumerate()
            .filter(|(f, _)| inside(*f) == inside_part)
            .map(|(_, (r, _))| r.seconds() * 1e3)
            .collect();
        crate::tools::median(&mut t)
    };
    Ok(FigureOutput {
        files: vec![svg, csv, md],
        measured: format!(
            "This run: {}. Along the path, {} of {FRAMES} frames with the PVS and {} with the \
             hierarchical z-buffer are the same image as without them; median frame outside \
             {:.1} ms (frustum) against {:.1} (PVS) and {:.1} (hierarchical z), inside {:.1} \
             against {:.1} and {:.1}. The PVS took {:.1} s to build and takes {} bytes.",
            summary.join("; "),
            same(3),
            same(4),
            median_ms(2, false),
            median_ms(3, false),
            median_ms(4, false),
            median_ms(2, true),
            median_ms(3, true),
            median_ms(4, true),
            build_seconds,
            pvs.memory_bytes()
        ),
    })
}
