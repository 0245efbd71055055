//! Extra 5.5.3: the radiosity across a floor lit by a glowing wall, with the Haar and the linear
//! basis of wavelet radiosity on the same links, beside the exact answer.
//!
//! The scene is the simplest one in which the two bases differ and the
//! exact answer is known at every point ([`lamp_and_floor`]): a unit square
//! of floor (y = 0, reflectance ρ = [`FLOOR_RHO`]) and, standing on its edge
//! x = 0, a unit square wall that glows (E = 1) and reflects nothing. The
//! floor sees nothing but the lamp, so its radiosity is one bounce,
//!
//! ```text
//! B(x) = ρ E F(x → lamp)        (Lambert's formula: exact at every point x)
//! ```
//!
//! and its mean over the floor is ρ E F_floor→lamp, the closed form of two
//! perpendicular squares (Howell C-14, 0.200044). So every error below is
//! measured against the truth, not against a finer approximation; it is the
//! error of representing the light that the links carry, which is where the
//! bases differ. (With a reflecting lamp the floor's light would bounce back
//! and forth: more bounces, each smoother than the first.)
//!
//! The measures ([`floor_error`]): the relative L2 error of B over the
//! floor (each leaf integrated with 3 × 3 Gauss points), and the largest
//! jump of B across the edge between two elements, relative to the floor's
//! exact mean. The exact B is continuous, so every jump is error: the
//! failure of the Haar basis that shows as blocks.
//!
//! The figure draws B along the floor's centre line (z = ½), from the lamp
//! (x = 0) to the far edge, for F_ε = [`FIGURE_F_EPS`] and A_ε =
//! [`FIGURE_MIN_AREA`] (8 × 8 elements at most): the exact curve, the Haar
//! solution (a staircase, one step per element) and the linear one (a line
//! segment per element), in the left panel; their errors in the right.
//!
//! `cargo run --release -p radiosity --example wavelet_floor` writes
//! `out/radiosity/wavelet_floor.svg` and `out/radiosity/wavelet_floor.csv`
//! (columns `x,exact,haar,linear`).

use crate::form_factor::analytic;
use crate::hierarchical::{GAUSS_LEGENDRE, HierarchicalOptions};
use crate::patch::Patch;
use crate::wavelet::{Basis, WaveletRadiosity};
use glam::{DVec2, DVec3};
use lighting::figure::{Figure, FigureOutput};
use plotters::prelude::*;
use std::error::Error;
use std::fmt::Write as _;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "radiosity",
    name: "wavelet_floor",
    label: "Extra 5.5.3",
    caption: "Wavelet radiosity on a unit floor lit by a glowing unit wall standing on its \
        edge: the radiosity along the floor's centre line, from the lamp to the far edge, \
        exact (Lambert's formula) and with the Haar and the linear basis on the same links \
        (left), and the error of each (right). The Haar basis, which is hierarchical \
        radiosity, is constant on each element and jumps at every element edge; the linear \
        basis follows the curve with a segment per element.",
    render,
};

/// ρ of the floor.
pub const FLOOR_RHO: f64 = 0.5;
/// F_ε of the figure's links.
pub const FIGURE_F_EPS: f64 = 0.02;
/// A_ε of the figure's links: 8 × 8 elements at most.
pub const FIGURE_MIN_AREA: f64 = 1.0 / 64.0;

/// Where the lamp of [`lamp_and_floor`] is: on the floor's edge, or above it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lamp {
    /// The wall x = 0 standing on the floor's edge (y, z in [0, 1], facing +x): the two
    /// squares touch, and at the corners of the contact B has no limit.
    Wall,
    /// The ceiling y = 1 (x, z in [0, 1], facing −y): B is smooth everywhere on the floor.
    Ceiling,
}

impl Lamp {
    /// Both, the smooth one first.
    pub const ALL: [Lamp; 2] = [Lamp::Ceiling, Lamp::Wall];

    /// `wall` or `ceiling`.
    pub fn name(self) -> &'static str {
        match self {
            Lamp::Wall => "wall",
            Lamp::Ceiling => "ceiling",
        }
    }
}

/// The floor (input 0: y = 0, x and z in [0, 1], facing +y, ρ = [`FLOOR_RHO`], E = 0) and the
/// lamp (input 1: ρ = 0, E = 1, where `lamp` says).
///
/// On the floor, a node's s runs along z and t along x (the corners go
/// (0, 0, 0), (0, 0, 1), (1, 0, 1), (1, 0, 0)).
pub fn lamp_and_floor(lamp: Lamp) -> [Patch; 2] {
    let floor = Patch::new(
        vec![DVec3::ZERO, DVec3::Z, DVec3::new(1.0, 0.0, 1.0), DVec3::X],
        DVec3::splat(FLOOR_RHO),
        DVec3::ZERO,
    );
    let corners = match lamp {
        Lamp::Wall => vec![DVec3::ZERO, DVec3::Y, DVec3::new(0.0, 1.0, 1.0), DVec3::Z],
        Lamp::Ceiling => vec![
            DVec3::Y,
            DVec3::new(1.0, 1.0, 0.0),
            DVec3::ONE,
            DVec3::new(0.0, 1.0, 1.0),
        ],
    };
    [floor, Patch::new(corners, DVec3::ZERO, DVec3::ONE)]
}

/// The exact radiosity at `point` of the floor, `ρ E F(point → lamp)` (Lambert's formula).
///
/// ```
/// use radiosity::figures::wavelet_floor::{exact_floor_radiosity, Lamp};
/// use glam::DVec3;
/// // At the foot of the wall lamp the floor sees it fill almost half of its hemisphere.
/// let b = exact_floor_radiosity(Lamp::Wall, DVec3::new(1e-9, 0.0, 0.5));
/// assert!(b > 0.2 && b < 0.25);
/// ```
pub fn exact_floor_radiosity(lamp: Lamp, point: DVec3) -> f64 {
    let [_, lamp] = lamp_and_floor(lamp);
    FLOOR_RHO * lamp.emission.x * analytic::point_to_polygon(point, DVec3::Y, &lamp.vertices)
}

/// The exact mean radiosity of the floor, `ρ E F_floor→lamp`, with F from Howell C-14 (wall)
/// or C-11 (ceiling).
pub fn exact_floor_mean(lamp: Lamp) -> f64 {
    FLOOR_RHO
        * match lamp {
            Lamp::Wall => analytic::perpendicular_rectangles(1.0, 1.0, 1.0),
            Lamp::Ceiling => analytic::parallel_rectangles(1.0, 1.0, 1.0),
        }
}

/// How far a solution on the floor is from the exact radiosity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FloorError {
    /// `‖B_h − B‖₂ / ‖B‖₂` over the floor.
    pub l2: f64,
    /// The largest jump of B_h across an edge between two elements, over the exact mean of B.
    pub max_jump: f64,
    /// The floor's mean B_h over the exact mean (1 when the power arriving is right).
    pub mean_ratio: f64,
}

/// Points along each element edge at which the jump is measured.
const JUMP_SAMPLES: usize = 4;

/// The error of `solution` (of [`lamp_and_floor`]) on the floor against [`exact_floor_radiosity`].
pub fn floor_error(lamp: Lamp, solution: &WaveletRadiosity) -> FloorError {
    let h = solution.hierarchy();
    let floor = &h.inputs()[0];
    let (mut error2, mut exact2, mut sum) = (0.0, 0.0, 0.0);
    let mut max_jump: f64 = 0.0;
    let at = |uv: DVec2| {
        let c = &floor.vertices;
        c[0] + (c[1] - c[0]) * uv.x + (c[3] - c[0]) * uv.y
    };
    for (k, node) in h.nodes().iter().enumerate() {
        if node.input != 0 || node.children.is_some() {
            continue;
        }
        let size = node.uv_max - node.uv_min;
        for (s, w_s) in GAUSS_LEGENDRE {
            for (t, w_t) in GAUSS_LEGENDRE {
                let st = DVec2::new(s, t);
                let b_h = solution.radiosity_in(k, st).x;
                let b = exact_floor_radiosity(lamp, at(node.uv_min + size * st));
                let w = w_s * w_t * node.area;
                error2 += w * (b_h - b) * (b_h - b);
                exact2 += w * b * b;
                sum += w * b_h;
            }
        }
        // The jumps across this element's four edges, where a neighbour lies beyond them.
        let nudge = 1e-9;
        for edge in 0..4 {
            for j in 0..JUMP_SAMPLES {
                let along = (j as f64 + 0.5) / JUMP_SAMPLES as f64;
                let (st, outward) = match edge {
                    0 => (DVec2::new(along, 0.0), DVec2::NEG_Y),
                    1 => (DVec2::new(1.0, along), DVec2::X),
                    2 => (DVec2::new(along, 1.0), DVec2::Y),
                    _ => (DVec2::new(0.0, along), DVec2::NEG_X),
                };
                let beyond = node.uv_min + size * st + outward * nudge;
                if beyond.cmplt(DVec2::ZERO).any() || beyond.cmpgt(DVec2::ONE).any() {
                    continue;
                }
                let inside = solution.radiosity_in(k, st).x;
                let outside = solution.radiosity_at(0, at(beyond)).x;
                max_jump = max_jump.max((inside - outside).abs());
            }
        }
    }
    let mean = exact_floor_mean(lamp);
    FloorError {
        l2: (error2 / exact2).sqrt(),
        max_jump: max_jump / mean,
        mean_ratio: sum / floor.area() / mean,
    }
}

/// The largest jump of B_h across the element edges that the floor's centre line z = ½ crosses,
/// over the floor's exact mean B.
///
/// The line is taken just below z = ½ (on the floor, s = ½ − 10⁻⁹), since
/// z = ½ itself is where the root is cut in two.
pub fn centre_line_jump(lamp: Lamp, solution: &WaveletRadiosity) -> f64 {
    let h = solution.hierarchy();
    let c = &h.inputs()[0].vertices;
    let at = |uv: DVec2| c[0] + (c[1] - c[0]) * uv.x + (c[3] - c[0]) * uv.y;
    let s_line = 0.5 - 1e-9;
    let mut jump: f64 = 0.0;
    for (k, node) in h.nodes().iter().enumerate() {
        let crossed = node.uv_min.x <= s_line && s_line <= node.uv_max.x;
        if node.input != 0 || node.children.is_some() || !crossed || node.uv_max.y >= 1.0 {
            continue;
        }
        // The edge t = 1 of this element, and the element beyond it.
        let size = node.uv_max - node.uv_min;
        let inside = solution.radiosity_in(k, DVec2::new((s_line - node.uv_min.x) / size.x, 1.0));
        let outside = solution.radiosity_at(0, at(DVec2::new(s_line, node.uv_max.y + 1e-9)));
        jump = jump.max((inside - outside).abs().x);
    }
    jump / exact_floor_mean(lamp)
}

/// Both bases solved on [`lamp_and_floor`] with the same oracle settings.
pub fn solve_both(lamp: Lamp, f_eps: f64, min_area: f64) -> [WaveletRadiosity; 2] {
    let options = HierarchicalOptions {
        f_eps,
        min_area,
        ..Default::default()
    };
    Basis::ALL.map(|basis| {
        let mut w = WaveletRadiosity::build(&lamp_and_floor(lamp), options, basis);
        w.solve();
        w
    })
}

/// Samples along the floor's centre line in the figure.
const PROFILE_SAMPLES: usize = 1000;

/// The colours of the exact curve (a wide grey band under the others), the Haar and the linear solution.
const COLOURS: [RGBColor; 3] = [
    RGBColor(150, 150, 150),
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
];

/// Draws the profiles `(x, [exact, haar, linear])` and their errors as two panels into `path`.
fn plot_profiles(path: &Path, profile: &[(f64, [f64; 3])]) -> Result<(), Box<dyn Error>> {
    let names = [
        "exact (Lambert's formula)",
        "Haar (hierarchical radiosity)",
        "linear",
    ];
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1240, 500)).into_drawing_area();
        root.fill(&WHITE)?;
        let root = root.titled(
            "Radiosity along the floor's centre line (z = ½), lamp standing at x = 0",
            ("sans-serif", 22),
        )?;
        let [left, right] = [0, 1].map(|k| root.split_evenly((1, 2))[k].clone());
        let b_max = profile.iter().map(|(_, b)| b[0]).fold(0.0, f64::max) * 1.05;
        let mut chart = ChartBuilder::on(&left)
            .caption("B(x): exact and with each basis", ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..1.0, 0.0..b_max)?;
        chart
            .configure_mesh()
            .x_desc("x, distance from the lamp")
            .y_desc("radiosity B")
            .draw()?;
        for (k, name) in names.iter().enumerate() {
            let colour = COLOURS[k];
            // The smooth exact curve from every fifth sample: a wide line of tiny segments frays.
            let step = if k == 0 { 5 } else { 1 };
            chart
                .draw_series(LineSeries::new(
                    profile.iter().step_by(step).map(|&(x, b)| (x, b[k])),
                    colour.stroke_width(if k == 0 { 5 } else { 2 }),
                ))?
                .label(*name)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()?;
        let error_max = profile
            .iter()
            .flat_map(|(_, b)| [(b[1] - b[0]).abs(), (b[2] - b[0]).abs()])
            .fold(0.0, f64::max)
            * 1.1;
        let mut chart = ChartBuilder::on(&right)
            .caption("the error B_h − B", ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..1.0, -error_max..error_max)?;
        chart
            .configure_mesh()
            .x_desc("x, distance from the lamp")
            .y_desc("B_h − B")
            .draw()?;
        chart.draw_series(LineSeries::new([(0.0, 0.0), (1.0, 0.0)], COLOURS[0]))?;
        for k in 1..3 {
            let colour = COLOURS[k];
            chart
                .draw_series(LineSeries::new(
                    profile.iter().map(|&(x, b)| (x, b[k] - b[0])),
                    colour.stroke_width(2),
                ))?
                .label(names[k])
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()?;
        root.present()?;
    }
    lighting::output::write_text(path, &svg)?;
    Ok(())
}

/// Writes the files into `out_dir` and returns their paths (SVG first).
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    let lamp = Lamp::Wall;
    let solutions = solve_both(lamp, FIGURE_F_EPS, FIGURE_MIN_AREA);
    let [haar, linear] = &solutions;
    let profile: Vec<(f64, [f64; 3])> = (0..=PROFILE_SAMPLES)
        .map(|i| {
            // From just off the lamp's foot to the far edge, along the centre line z = ½.
            let x = (i as f64 / PROFILE_SAMPLES as f64).max(1e-6);
            let point = DVec3::new(x, 0.0, 0.5);
            let b = [
                exact_floor_radiosity(lamp, point),
                haar.radiosity_at(0, point).x,
                linear.radiosity_at(0, point).x,
            ];
            (x, b)
        })
        .collect();
    let mut csv = String::from("x,exact,haar,linear\n");
    for (x, [exact, haar, linear]) in &profile {
        writeln!(csv, "{x},{exact},{haar},{linear}")?;
    }
    let svg = out_dir.join("wavelet_floor.svg");
    let csv_path = out_dir.join("wavelet_floor.csv");
    plot_profiles(&svg, &profile)?;
    lighting::output::write_text(&csv_path, &csv)?;
    let [haar_error, linear_error] = solutions.each_ref().map(|s| floor_error(lamp, s));
    let along_line = solutions.each_ref().map(|s| centre_line_jump(lamp, s));
    Ok(FigureOutput {
        files: vec![svg, csv_path],
        measured: format!(
            "Measured: F_ε = {FIGURE_F_EPS}, A_ε = 1/{:.0}: {} links, {} elements on the floor; \
             relative L2 error over the floor {:.1} % (Haar) and {:.1} % (linear); the largest \
             jump along the centre line {:.0} % (Haar) and {:.1} % (linear) of the floor's mean \
             B, and over the whole floor {:.0} % and {:.0} %, the latter at the corners where \
             the lamp meets the floor.",
            1.0 / FIGURE_MIN_AREA,
            haar.link_count(),
            haar.hierarchy()
                .nodes()
                .iter()
                .filter(|n| n.input == 0 && n.children.is_none())
                .count(),
            100.0 * haar_error.l2,
            100.0 * linear_error.l2,
            100.0 * along_line[0],
            100.0 * along_line[1],
            100.0 * haar_error.max_jump,
            100.0 * linear_error.max_jump,
        ),
    })
}
