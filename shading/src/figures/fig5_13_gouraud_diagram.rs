//! Fig. 5.13: Gouraud shading: (a) vertex normals as the average of the faces around each vertex, (b) intensities interpolated along a scan line.
//!
//! (a) A cross-section of a real mesh: a profile extruded into a strip of
//! triangles, whose vertex normals are [`vertex_normals`] with
//! [`NormalWeighting::Angle`] (both faces beside a vertex of the profile
//! count the same); the grey arrows are the face normals it averages.
//! (b) The polygon ABCDE with an intensity at each vertex, from the Lambert
//! term of [`lighting::lambert`] at its vertex normal. The scan line e
//! through I meets AB at I1 and DC at I2: I1 is interpolated from A and B,
//! I2 from D and C, and I from I1 and I2. The polygon is filled the same
//! way (each scan line between the two edges it crosses), and the numbers
//! are printed.
//!
//! `cargo run -p shading --example fig5_13_gouraud_diagram` writes
//! `out/shading/fig5_13_gouraud_diagram.svg`.

use crate::mesh::Mesh;
use crate::vertex_normals::{NormalWeighting, vertex_normals};
use glam::{Vec2, Vec3};
use lighting::diagram::{Anchor, Diagram, colour};
use lighting::figure::{Figure, FigureOutput};
use lighting::lambert::lambert;
use std::error::Error;
use std::path::Path;

/// The figure's entry in the gallery.
pub const FIGURE: Figure = Figure {
    section: "shading",
    name: "fig5_13_gouraud_diagram",
    label: "Fig. 5.13",
    caption: "Gouraud shading. (a) Vertex normals (blue) of a mesh's cross-section, as \
    shading::vertex_normals averages the face normals (grey) around each vertex. (b) The \
    polygon ABCDE with Lambert intensities at its vertices: along the scan line e, I1 is \
    interpolated from A and B, I2 from D and C, and I from I1 and I2; the fill is the same \
    interpolation on every scan line.",
    render,
};

/// The profile of the strip: (x, y) points of a bumpy surface, seen edge-on.
pub const PROFILE: [(f32, f32); 6] = [
    (-2.0, 0.2),
    (-1.2, 0.7),
    (-0.3, 0.95),
    (0.5, 0.75),
    (1.2, 0.25),
    (2.0, 0.05),
];

/// The strip mesh: the profile at z = 0 and z = −1, two triangles per segment, facing +y.
pub fn strip() -> Mesh {
    let mut positions = Vec::new();
    for &(x, y) in &PROFILE {
        positions.push(Vec3::new(x, y, 0.0));
        positions.push(Vec3::new(x, y, -1.0));
    }
    let mut triangles = Vec::new();
    for k in 0..PROFILE.len() as u32 - 1 {
        let (a, b, c, d) = (2 * k, 2 * k + 1, 2 * k + 2, 2 * k + 3);
        triangles.push([a, c, b]);
        triangles.push([b, c, d]);
    }
    Mesh::from_triangles(positions, triangles)
}

/// The vertex normals of the profile's points (those at z = 0), from [`vertex_normals`].
pub fn profile_normals() -> Vec<Vec3> {
    let mesh = strip();
    let normals = vertex_normals(&mesh, NormalWeighting::Angle);
    (0..PROFILE.len()).map(|k| normals[2 * k]).collect()
}

fn grey(i: f32) -> String {
    let v = (lighting::output::srgb8(i.clamp(0.0, 1.0))).min(250);
    format!("rgb({v},{v},{v})")
}

/// Renders the figure into `out_dir`.
pub fn render(out_dir: &Path) -> Result<FigureOutput, Box<dyn Error>> {
    // (a)
    let mesh = strip();
    let normals = profile_normals();
    let mut a = Diagram::new(
        440.0,
        340.0,
        Vec2::new(-2.2, -0.2),
        Vec2::new(2.2, 2.0),
        30.0,
    );
    a.panel_label("(a) vertex normals by averaging");
    let pts: Vec<Vec2> = PROFILE.iter().map(|&(x, y)| Vec2::new(x, y)).collect();
    a.polyline(&pts, colour::SURFACE, 2.5, false);
    // Each segment's face normal, from its midpoint (its two triangles share it).
    for (k, w) in pts.windows(2).enumerate() {
        let n = mesh.face_normal(2 * k).ok_or("a strip face has an area")?;
        let mid = 0.5 * (w[0] + w[1]);
        a.arrow_styled(
            mid,
            mid + 0.55 * Vec2::new(n.x, n.y),
            colour::CONSTRUCTION,
            1.5,
            false,
        );
    }
    for (k, (p, n)) in pts.iter().zip(&normals).enumerate() {
        let label = if k == 2 { "N_v" } else { "" };
        a.arrow(*p, *p + 0.8 * Vec2::new(n.x, n.y), colour::NORMAL, label);
        a.dot(*p, colour::SURFACE);
    }

    // (b)
    let light = Vec3::new(-0.5, 0.6, 0.62).normalize();
    let corners: [(&str, Vec2); 5] = [
        ("A", Vec2::new(-1.2, 1.2)),
        ("B", Vec2::new(-1.5, -0.9)),
        ("C", Vec2::new(1.3, -1.3)),
        ("D", Vec2::new(1.7, 0.9)),
        ("E", Vec2::new(0.2, 1.8)),
    ];
    // Each vertex's normal: that of a sphere of radius 3 behind the polygon's centre.
    let intensity = |p: Vec2| {
        let n = Vec3::new(p.x, p.y, 2.4).normalize();
        lambert(Vec3::ONE, Vec3::ONE, n, light).x
    };
    let i_of: Vec<f32> = corners.iter().map(|(_, p)| intensity(*p)).collect();
    // Where the scan line at height y crosses the edge from vertex k to k + 1, and the intensity there.
    let crossing = |k: usize, y: f32| {
        let (p, q) = (corners[k].1, corners[(k + 1) % 5].1);
        let (ip, iq) = (i_of[k], i_of[(k + 1) % 5]);
        let s = (y - p.y) / (q.y - p.y);
        (0.0..=1.0)
            .contains(&s)
            .then_some((p.x + s * (q.x - p.x), ip + s * (iq - ip)))
    };
    // The two crossings of a scan line, left then right.
    let span = |y: f32| {
        let mut xs: Vec<(f32, f32)> = (0..5).filter_map(|k| crossing(k, y)).collect();
        xs.sort_by(|a, b| a.0.total_cmp(&b.0));
        (xs.len() >= 2).then(|| (xs[0], xs[xs.len() - 1]))
    };
    let mut b = Diagram::new(
        440.0,
        340.0,
        Vec2::new(-2.0, -1.6),
        Vec2::new(2.1, 2.1),
        30.0,
    );
    b.panel_label("(b) interpolation along a scan line");
    // Fill: the same interpolation on a scan line every 0.05.
    let mut y = -1.3 + 0.025;
    while y < 1.8 {
        if let Some(((x1, i1), (x2, i2))) = span(y) {
            for k in 0..24 {
                let (f0, f1) = (k as f32 / 24.0, (k + 1) as f32 / 24.0);
                let i = i1 + 0.5 * (f0 + f1) * (i2 - i1);
                b.line(
                    Vec2::new(x1 + f0 * (x2 - x1), y),
                    Vec2::new(x1 + f1 * (x2 - x1), y),
                    &grey(i),
                    4.5,
                    false,
                );
            }
        }
        y += 0.05;
    }
    let outline: Vec<Vec2> = corners.iter().map(|(_, p)| *p).collect();
    b.polygon(&outline, "none", colour::SURFACE, 2.0);
    // The scan line e: it crosses AB at I1 and DC at I2.
    let y_scan = 0.2;
    let (x1, i1) = crossing(0, y_scan).ok_or("e crosses AB")?;
    let (x2, i2) = crossing(2, y_scan).ok_or("e crosses CD")?;
    let f = 0.45;
    let (p1, p2) = (Vec2::new(x1, y_scan), Vec2::new(x2, y_scan));
    let pi = p1 + f * (p2 - p1);
    let ii = i1 + f * (i2 - i1);
    b.line(
        Vec2::new(-2.0, y_scan),
        Vec2::new(2.1, y_scan),
        colour::REFLECTED,
        1.5,
        true,
    );
    b.text(
        Vec2::new(2.05, y_scan + 0.08),
        "e",
        17.0,
        Anchor::End,
        colour::REFLECTED,
    );
    let centroid = outline.iter().sum::<Vec2>() / 5.0;
    for ((name, p), i) in corners.iter().zip(&i_of) {
        b.dot(*p, colour::SURFACE);
        let out = (*p - centroid).normalize() * 0.3 - Vec2::new(0.0, 0.06);
        b.text(
            *p + out,
            &format!("{name} {i:.2}"),
            15.0,
            Anchor::Middle,
            "#000000",
        );
    }
    for (name, p, i, anchor, dx) in [
        ("I1", p1, i1, Anchor::Start, 0.08),
        ("I2", p2, i2, Anchor::End, -0.08),
        ("I", pi, ii, Anchor::Middle, 0.0),
    ] {
        b.dot(p, colour::REFLECTED);
        b.text(
            p + Vec2::new(dx, 0.1),
            &format!("{name} {i:.2}"),
            15.0,
            anchor,
            colour::REFLECTED,
        );
    }
    let path = out_dir.join("fig5_13_gouraud_diagram.svg");
    lighting::output::write_text(&path, &Diagram::side_by_side(&[a, b]))?;
    Ok(FigureOutput {
        files: vec![path],
        measured: format!("On the scan line: I1 = {i1:.3}, I2 = {i2:.3}, I = {ii:.3}."),
    })
}
