//! Diagrams as SVG: the chapter's vector drawings, drawn from the vectors the code computes.
//!
//! A [`Diagram`] maps a box of "world" coordinates (x right, y up, as in the
//! chapter's drawings of a plane of incidence) onto an SVG canvas and draws
//! lines, arrows, arcs, polygons and labels there. Nothing is typed in by
//! hand: a figure computes N, L, R, H (or a ray tree, a mipmap pyramid, ...)
//! with the crates' own functions and hands the results to the diagram, so the
//! drawing cannot disagree with the method. The labels are SVG `<text>`
//! (a generic sans-serif font, chosen by the viewer): no font is needed to
//! build or to write the file.

use crate::output::{OutputError, write_text};
use glam::Vec2;
use std::fmt::Write as _;
use std::path::Path;

/// The colours of the diagrams, one per role, the same in every figure.
pub mod colour {
    /// Surface normals N.
    pub const NORMAL: &str = "#1f4e9e";
    /// Directions towards a light, L.
    pub const LIGHT: &str = "#c77800";
    /// Mirror directions R and reflected rays.
    pub const REFLECTED: &str = "#b8322a";
    /// Directions towards the viewer, V.
    pub const VIEWER: &str = "#2a7a3a";
    /// Half vectors H, transmitted rays.
    pub const HALF: &str = "#7a3aa0";
    /// Surfaces, outlines.
    pub const SURFACE: &str = "#333333";
    /// Construction lines and shadow rays.
    pub const CONSTRUCTION: &str = "#888888";
}

/// An SVG drawing of a box of world coordinates.
#[derive(Clone, Debug)]
pub struct Diagram {
    width: f32,
    height: f32,
    scale: f32,
    offset: Vec2,
    body: String,
}

/// Text anchors of [`Diagram::text`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// The text starts at the point.
    Start,
    /// The text is centred on the point.
    Middle,
    /// The text ends at the point.
    End,
}

impl Anchor {
    fn svg(self) -> &'static str {
        match self {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        }
    }
}

/// Escapes the characters XML reserves.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Diagram {
    /// A `width` × `height` pixel canvas showing the world box `min`..`max`
    /// (uniform scale, centred), with `margin` pixels left free around it for labels.
    pub fn new(width: f32, height: f32, min: Vec2, max: Vec2, margin: f32) -> Diagram {
        let size = (max - min).max(Vec2::splat(1e-6));
        let scale = ((width - 2.0 * margin) / size.x).min((height - 2.0 * margin) / size.y);
        let used = size * scale;
        let offset = Vec2::new(
            (width - used.x) / 2.0 - min.x * scale,
            (height - used.y) / 2.0 + max.y * scale,
        );
        Diagram {
            width,
            height,
            scale,
            offset,
            body: String::new(),
        }
    }

    /// Pixels per world unit.
    pub fn scale(&self) -> f32 {
        self.scale
    }

    /// The pixel position of a world point (y grows downwards in SVG).
    pub fn to_px(&self, p: Vec2) -> Vec2 {
        Vec2::new(
            self.offset.x + p.x * self.scale,
            self.offset.y - p.y * self.scale,
        )
    }

    /// A straight line, solid or dashed.
    pub fn line(&mut self, a: Vec2, b: Vec2, stroke: &str, width: f32, dashed: bool) {
        let (a, b) = (self.to_px(a), self.to_px(b));
        self.body_line_px(a, b, stroke, width, dashed);
    }

    /// An arrow from `from` to `to` with a filled head, and `label` just past its tip.
    pub fn arrow(&mut self, from: Vec2, to: Vec2, stroke: &str, label: &str) {
        self.arrow_styled(from, to, stroke, 2.5, false);
        if !label.is_empty() {
            let dir = (to - from).normalize_or_zero();
            let at = self.to_px(to) + Vec2::new(dir.x, -dir.y) * 14.0;
            self.text_px(
                at + Vec2::new(0.0, 6.0),
                label,
                18.0,
                Anchor::Middle,
                stroke,
                true,
            );
        }
    }

    /// An arrow without a label, of a given width, solid or dashed.
    pub fn arrow_styled(&mut self, from: Vec2, to: Vec2, stroke: &str, width: f32, dashed: bool) {
        let (a, b) = (self.to_px(from), self.to_px(to));
        let dir = (b - a).normalize_or_zero();
        let head = 8.0 + 2.0 * width;
        let base = b - dir * head;
        self.body_line_px(a, base, stroke, width, dashed);
        let side = Vec2::new(-dir.y, dir.x) * head * 0.4;
        let _ = writeln!(
            self.body,
            "<polygon points=\"{:.1},{:.1} {:.1},{:.1} {:.1},{:.1}\" fill=\"{stroke}\"/>",
            b.x,
            b.y,
            base.x + side.x,
            base.y + side.y,
            base.x - side.x,
            base.y - side.y
        );
    }

    fn body_line_px(&mut self, a: Vec2, b: Vec2, stroke: &str, width: f32, dashed: bool) {
        let dash = if dashed {
            " stroke-dasharray=\"6 4\""
        } else {
            ""
        };
        let _ = writeln!(
            self.body,
            "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{stroke}\" stroke-width=\"{width}\"{dash}/>",
            a.x, a.y, b.x, b.y
        );
    }

    /// An arc of `radius` (world units) about `centre` from the direction
    /// `from` to the direction `to` (the shorter way round), with `label`
    /// outside it, halfway along.
    pub fn angle(
        &mut self,
        centre: Vec2,
        from: Vec2,
        to: Vec2,
        radius: f32,
        stroke: &str,
        label: &str,
    ) {
        let a0 = from.y.atan2(from.x);
        let mut a1 = to.y.atan2(to.x);
        let mut sweep = a1 - a0;
        if sweep > std::f32::consts::PI {
            sweep -= std::f32::consts::TAU;
        } else if sweep < -std::f32::consts::PI {
            sweep += std::f32::consts::TAU;
        }
        a1 = a0 + sweep;
        let steps = 24;
        let points: Vec<Vec2> = (0..=steps)
            .map(|k| {
                let a = a0 + (a1 - a0) * k as f32 / steps as f32;
                centre + Vec2::new(a.cos(), a.sin()) * radius
            })
            .collect();
        self.polyline(&points, stroke, 1.5, false);
        if !label.is_empty() {
            let mid = 0.5 * (a0 + a1);
            let at = self.to_px(centre + Vec2::new(mid.cos(), mid.sin()) * radius)
                + Vec2::new(mid.cos(), -mid.sin()) * 14.0;
            self.text_px(
                at + Vec2::new(0.0, 6.0),
                label,
                17.0,
                Anchor::Middle,
                stroke,
                false,
            );
        }
    }

    /// A surface seen edge-on: the line from `(x0, y)` to `(x1, y)`, hatched below.
    pub fn surface(&mut self, x0: f32, x1: f32, y: f32) {
        self.line(
            Vec2::new(x0, y),
            Vec2::new(x1, y),
            colour::SURFACE,
            2.5,
            false,
        );
        let step = 18.0 / self.scale;
        let mut x = x0 + step;
        while x < x1 {
            self.line(
                Vec2::new(x, y),
                Vec2::new(x - 0.6 * step, y - 0.6 * step),
                colour::CONSTRUCTION,
                1.0,
                false,
            );
            x += step;
        }
    }

    /// A polyline through world points.
    pub fn polyline(&mut self, points: &[Vec2], stroke: &str, width: f32, dashed: bool) {
        let pts = self.points(points);
        let dash = if dashed {
            " stroke-dasharray=\"6 4\""
        } else {
            ""
        };
        let _ = writeln!(
            self.body,
            "<polyline points=\"{pts}\" fill=\"none\" stroke=\"{stroke}\" stroke-width=\"{width}\"{dash}/>"
        );
    }

    /// A closed polygon through world points, filled (`"none"` for no fill).
    pub fn polygon(&mut self, points: &[Vec2], fill: &str, stroke: &str, width: f32) {
        let pts = self.points(points);
        let _ = writeln!(
            self.body,
            "<polygon points=\"{pts}\" fill=\"{fill}\" stroke=\"{stroke}\" stroke-width=\"{width}\"/>"
        );
    }

    /// A circle of world radius `radius`.
    pub fn circle(&mut self, centre: Vec2, radius: f32, fill: &str, stroke: &str, width: f32) {
        let c = self.to_px(centre);
        let _ = writeln!(
            self.body,
            "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{:.1}\" fill=\"{fill}\" stroke=\"{stroke}\" stroke-width=\"{width}\"/>",
            c.x,
            c.y,
            radius * self.scale
        );
    }

    /// A dot of a few pixels at a world point.
    pub fn dot(&mut self, at: Vec2, fill: &str) {
        let c = self.to_px(at);
        let _ = writeln!(
            self.body,
            "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"4\" fill=\"{fill}\"/>",
            c.x, c.y
        );
    }

    /// Text at a world point, `size` pixels high.
    pub fn text(&mut self, at: Vec2, text: &str, size: f32, anchor: Anchor, fill: &str) {
        let p = self.to_px(at);
        self.text_px(p, text, size, anchor, fill, false);
    }

    /// Text at a pixel position (its baseline), bold or not.
    pub fn text_px(
        &mut self,
        at: Vec2,
        text: &str,
        size: f32,
        anchor: Anchor,
        fill: &str,
        bold: bool,
    ) {
        let weight = if bold { " font-weight=\"bold\"" } else { "" };
        let _ = writeln!(
            self.body,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"{size}\" text-anchor=\"{}\" fill=\"{fill}\"{weight}>{}</text>",
            at.x,
            at.y,
            anchor.svg(),
            escape(text)
        );
    }

    /// A rectangle in pixels (for panels, legends and image frames).
    pub fn rect_px(&mut self, min: Vec2, size: Vec2, fill: &str, stroke: &str) {
        let _ = writeln!(
            self.body,
            "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"{fill}\" stroke=\"{stroke}\"/>",
            min.x, min.y, size.x, size.y
        );
    }

    /// Appends raw SVG elements drawn by the caller (e.g. an embedded image).
    pub fn raw(&mut self, svg: &str) {
        self.body.push_str(svg);
        self.body.push('\n');
    }

    /// The panel label "(a) what it shows" in the top left corner.
    pub fn panel_label(&mut self, label: &str) {
        self.text_px(
            Vec2::new(10.0, 24.0),
            label,
            18.0,
            Anchor::Start,
            "#000000",
            true,
        );
    }

    /// The whole SVG document.
    pub fn finish(&self) -> String {
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n<rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n{}</svg>\n",
            self.body,
            w = self.width,
            h = self.height
        )
    }

    /// Writes the SVG document to `path` (whole or not at all).
    pub fn write(&self, path: &Path) -> Result<(), OutputError> {
        write_text(path, &self.finish())
    }

    /// The body placed side by side with others: panels `(width, body)` in one row.
    pub fn side_by_side(panels: &[Diagram]) -> String {
        let width: f32 = panels.iter().map(|d| d.width).sum();
        let height = panels.iter().map(|d| d.height).fold(0.0, f32::max);
        let mut out = format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\">\n<rect width=\"{width}\" height=\"{height}\" fill=\"white\"/>\n"
        );
        let mut x = 0.0;
        for d in panels {
            let _ = writeln!(out, "<g transform=\"translate({x} 0)\">\n{}</g>", d.body);
            x += d.width;
        }
        out.push_str("</svg>\n");
        out
    }

    fn points(&self, points: &[Vec2]) -> String {
        points
            .iter()
            .map(|&p| {
                let q = self.to_px(p);
                format!("{:.1},{:.1}", q.x, q.y)
            })
            .collect::<Vec<_>>()
            .join(" ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_world_box_fills_the_canvas_inside_the_margin_with_y_up() {
        let d = Diagram::new(
            400.0,
            200.0,
            Vec2::new(-1.0, 0.0),
            Vec2::new(1.0, 1.0),
            20.0,
        );
        // The box is 2 × 1, the free area 360 × 160: the height limits the scale.
        assert_eq!(d.scale(), 160.0);
        let bottom_left = d.to_px(Vec2::new(-1.0, 0.0));
        let top_right = d.to_px(Vec2::new(1.0, 1.0));
        assert!((bottom_left.y - 180.0).abs() < 1e-3 && (top_right.y - 20.0).abs() < 1e-3);
        assert!(
            (bottom_left.x + top_right.x - 400.0).abs() < 1e-3,
            "centred"
        );
    }

    #[test]
    fn labels_are_escaped_and_the_document_is_one_svg() {
        let mut d = Diagram::new(100.0, 100.0, Vec2::ZERO, Vec2::ONE, 10.0);
        d.text(Vec2::ZERO, "a < b & c", 12.0, Anchor::Start, "#000");
        let svg = d.finish();
        assert!(svg.contains("a &lt; b &amp; c"));
        assert_eq!(svg.matches("<svg").count(), 1);
        assert!(svg.trim_end().ends_with("</svg>"));
    }
}
