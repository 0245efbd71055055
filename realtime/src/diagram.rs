//! Fig. 5.39 drawn from the pipeline's own stage list (and exercise 17's answer).
//!
//! [`pipeline_svg`] lays out [`Stage::ALL`] as boxes joined by arrows, each
//! with the chapter's work for the stage and what this crate does there,
//! marks the stages a graphics API manages, and, given a
//! [`FrameReport`], writes under each box what it counted and how long it
//! took in that frame. Nothing is drawn by hand: a stage added to the list
//! appears in the figure.

use crate::pipeline::{FrameReport, Stage};
use std::fmt::Write;

/// Escapes text for SVG.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The pipeline diagram as SVG text; with `frame`, each stage's counters and time under its box.
///
/// ```
/// let svg = realtime::diagram::pipeline_svg(None);
/// for stage in realtime::pipeline::Stage::ALL {
///     assert!(svg.contains(stage.name()));
/// }
/// ```
pub fn pipeline_svg(frame: Option<&FrameReport>) -> String {
    let (box_w, box_h, gap, margin) = (190.0, 150.0, 40.0, 20.0);
    let n = Stage::ALL.len() as f64;
    let width = 2.0 * margin + n * box_w + (n - 1.0) * gap;
    let top = 70.0;
    let height = top + box_h + if frame.is_some() { 130.0 } else { 40.0 };
    let x_of = |k: usize| margin + k as f64 * (box_w + gap);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" viewBox="0 0 {width} {height}" font-family="sans-serif">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r##"<defs><marker id="arrow" markerWidth="10" markerHeight="8" refX="9" refY="4" orient="auto"><path d="M0,0 L10,4 L0,8 z" fill="#333"/></marker></defs>"##
    );
    // The bracket over the stages the API manages.
    let api: Vec<usize> = (0..Stage::ALL.len())
        .filter(|&k| Stage::ALL[k].managed_by_the_api())
        .collect();
    if let (Some(&first), Some(&last)) = (api.first(), api.last()) {
        let (x0, x1) = (x_of(first), x_of(last) + box_w);
        let _ = writeln!(
            s,
            r##"<path d="M{x0},{y1} L{x0},{y0} L{x1},{y0} L{x1},{y1}" fill="none" stroke="#2c6fbb" stroke-width="2"/>"##,
            y0 = top - 25.0,
            y1 = top - 8.0
        );
        let _ = writeln!(
            s,
            r##"<text x="{}" y="{}" text-anchor="middle" font-size="14" fill="#2c6fbb">managed by the graphics API (OpenGL, Direct3D): here shading's rasterizer and realtime::pipeline</text>"##,
            0.5 * (x0 + x1),
            top - 32.0
        );
    }
    for (k, stage) in Stage::ALL.iter().enumerate() {
        let x = x_of(k);
        let fill = if stage.managed_by_the_api() {
            "#eaf2fb"
        } else {
            "#fdf0e0"
        };
        let _ = writeln!(
            s,
            r##"<rect x="{x}" y="{top}" width="{box_w}" height="{box_h}" rx="8" fill="{fill}" stroke="#333" stroke-width="1.5"/>"##
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle" font-size="15" font-weight="bold">({}) {}</text>"#,
            x + box_w / 2.0,
            top + 22.0,
            stage.number(),
            escape(stage.name())
        );
        let mut y = top + 42.0;
        for line in stage.chapter_work() {
            let _ = writeln!(
                s,
                r#"<text x="{}" y="{y}" font-size="12">{}</text>"#,
                x + 8.0,
                escape(line)
            );
            y += 15.0;
        }
        y += 4.0;
        for line in stage.our_work() {
            let _ = writeln!(
                s,
                r##"<text x="{}" y="{y}" font-size="12" fill="#1a5e1a">{}</text>"##,
                x + 8.0,
                escape(line)
            );
            y += 15.0;
        }
        if k + 1 < Stage::ALL.len() {
            let _ = writeln!(
                s,
                r##"<line x1="{}" y1="{ym}" x2="{}" y2="{ym}" stroke="#333" stroke-width="2" marker-end="url(#arrow)"/>"##,
                x + box_w + 2.0,
                x + box_w + gap - 2.0,
                ym = top + box_h / 2.0
            );
        }
        let label = if stage.managed_by_the_api() {
            "API + hardware"
        } else {
            "application (CPU)"
        };
        let _ = writeln!(
            s,
            r##"<text x="{}" y="{}" text-anchor="middle" font-size="11" fill="#555">{label}</text>"##,
            x + box_w / 2.0,
            top + box_h + 16.0
        );
        if let Some(frame) = frame {
            let r = frame.stage(*stage);
            let c = r.counters;
            let lines: Vec<String> = match stage {
                Stage::SceneDescription => vec![
                    format!("objects {} → {}", c.objects_in, c.objects_out),
                    format!("triangles {} →", c.triangles_in),
                    format!("  {} (LOD)", c.triangles_out),
                ],
                Stage::ViewingTransform => vec![
                    format!("vertices {}", c.vertices),
                    format!("triangles {} →", c.triangles_in),
                    format!("  {} (culled)", c.triangles_out),
                ],
                Stage::ScanSetup => vec![
                    format!("triangles {}", c.triangles_in),
                    format!("depth tests passed {}", c.depth_tests_passed),
                ],
                Stage::Rasterization => vec![format!("pixels lit {}", c.pixels_written)],
                Stage::Display => vec![format!("pixels shown {}", c.pixels_written)],
            };
            let mut y = top + box_h + 40.0;
            for line in lines
                .iter()
                .chain(std::iter::once(&format!("{:.2} ms", r.seconds * 1e3)))
            {
                let _ = writeln!(
                    s,
                    r##"<text x="{}" y="{y}" font-size="12" fill="#8a1c1c">{}</text>"##,
                    x + 8.0,
                    escape(line)
                );
                y += 15.0;
            }
        }
    }
    if let Some(frame) = frame {
        let _ = writeln!(
            s,
            r##"<text x="{margin}" y="{}" font-size="13" fill="#8a1c1c">one measured frame: {:.2} ms, {:.1} frames per second{}</text>"##,
            height - 10.0,
            frame.seconds() * 1e3,
            frame.fps(),
            frame
                .threshold()
                .map_or(String::from(" (below the chapter's 1 fps)"), |t| format!(
                    ", at or above the chapter's {} fps: {}",
                    t.fps, t.feeling
                ))
        );
    }
    s.push_str("</svg>\n");
    s
}
