//! The Cornell box from its published measurements (Figs. 5.36 and 5.38).
//!
//! [`CornellBox::load`] reads `assets/cornell_box.json` (a copy of
//! `shared/scenes/cornell_box.json`, embedded in the library with
//! `include_str!`): the Cornell University Program of Computer Graphics'
//! geometry in millimetres, the RGB reflectances derived from the measured
//! spectra, and the light's emission. [`CornellBox::patches`] cuts it into
//! patches for the radiosity system; [`CornellBox::mesh`] also keeps which
//! surface each patch belongs to and which corners patches share, for the
//! Gouraud display of [`crate::display`].
//!
//! The file is read with `serde_json`, as the tracer reads its scene files;
//! reading it rather than copying its numbers into constants keeps one
//! source of truth, and a missing field is an error that names it.
//!
//! **The data's traps, and what the loader does about each.**
//! - *+x points to the viewer's left.* The data is right-handed, y up, and
//!   the camera looks along +z, so its right is `z × y = −x`: the red wall
//!   (x ≈ 550) is on the left of the picture, the green one (x = 0) on the
//!   right. Nothing is mirrored: a camera built with
//!   [`shading::camera::look_at`] from the file's camera block sees it so.
//! - *The box is not exactly rectangular* (the floor is 552.8 mm wide at the
//!   front and 549.6 mm at the back, the ceiling 556.0 mm). Every quad is
//!   subdivided bilinearly between its own four corners, so the patches tile
//!   each published quad exactly, whatever its shape.
//! - *The red wall's quad is 3.2 mm out of plane.* Bilinear subdivision into
//!   `m × n` pieces leaves each piece about `3.2 / (m·n)` mm out of plane
//!   (under 0.02 mm at 10 cm patches); [`Patch::normal`] and
//!   [`Patch::area`] use the vector area, which is well defined for such a
//!   nearly planar quad.
//! - *The light lies in the ceiling's plane* (y = 548.8, inside the ceiling
//!   quad). Kept as published, the ceiling patches behind the light would
//!   overlap it and both would count the same area twice. The loader cuts
//!   the light's rectangle out of the ceiling: the ceiling becomes the eight
//!   rectangles around the hole, and its area the published one minus the
//!   light's 13 650 mm².
//!
//! **Colours.** Reflectances are the file's `reflectance_under_the_box_light`
//! (linear sRGB of reflectance × light spectrum, divided by the light's
//! linear sRGB), the right ones for a box lit by its own lamp. The light's
//! radiance `L` is `light_radiance_linear_srgb` (relative units); a
//! Lambertian emitter of radiance `L` has exitance `E = π·L`, which is the
//! emission given to the light's patches. The light's own reflectance is not
//! recorded; it is taken as 0.

use crate::patch::Patch;
use glam::DVec3;
use serde_json::Value;
use std::collections::HashMap;

/// The file `assets/cornell_box.json`, embedded in the library.
pub const CORNELL_BOX_JSON: &str = include_str!("../assets/cornell_box.json");

/// The camera block of the file: a pinhole looking along `direction`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CornellCamera {
    /// The eye, in millimetres.
    pub position: DVec3,
    /// The viewing direction (unit).
    pub direction: DVec3,
    /// The world direction that is up on the image.
    pub up: DVec3,
    /// The vertical field of view in degrees, from the film height and focal length.
    pub vfov_deg: f64,
}

/// One named surface of the box (a wall, the floor, a block, the light) and its quads.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    /// The name in the file: `floor`, `ceiling`, `back_wall`, `left_wall` (red),
    /// `right_wall` (green), `short_block`, `tall_block`, `light`.
    pub name: String,
    /// The material's name in the file: `white`, `red`, `green` or `light`.
    pub material: String,
    /// The quads, each counter-clockwise seen from the side it faces (into the
    /// box for walls, out of the blocks for the blocks). The ceiling's is
    /// already cut around the light (see the module doc).
    pub quads: Vec<[DVec3; 4]>,
    /// ρ, linear sRGB.
    pub reflectance: DVec3,
    /// E = π·L, linear sRGB (zero except for the light).
    pub emission: DVec3,
}

impl Surface {
    /// The total area of the quads (vector area of each), in mm².
    pub fn area(&self) -> f64 {
        self.quads
            .iter()
            .map(|q| quad_vector_area(q).length())
            .sum()
    }
}

/// The Cornell box: its surfaces, its camera and its light.
#[derive(Clone, Debug, PartialEq)]
pub struct CornellBox {
    /// The surfaces in the file's order.
    pub surfaces: Vec<Surface>,
    /// The camera of the file.
    pub camera: CornellCamera,
    /// L: the light's radiance, linear sRGB, relative units.
    pub light_radiance: DVec3,
}

/// A patch subdivision of the box, with what a display needs.
#[derive(Clone, Debug, PartialEq)]
pub struct PatchMesh {
    /// The patches, each a quad.
    pub patches: Vec<Patch>,
    /// For each patch, the index of its surface in [`CornellBox::surfaces`].
    pub surface: Vec<usize>,
    /// The distinct corners. Patches of the same surface and the same plane
    /// share a corner where they meet; different surfaces (or block faces
    /// at an edge) never do, so averaging does not blur across creases.
    pub vertices: Vec<DVec3>,
    /// For each patch, its four corners as indices into `vertices`, in the patch's order.
    pub corners: Vec<[usize; 4]>,
    /// For each quad of the box, how it was cut: to find the patch at a point.
    pub grids: Vec<QuadGrid>,
    /// For each patch, whether its centre lies inside a block (a floor patch
    /// that a block stands on, wholly or in part). Its radiosity is that of
    /// the block's inside, about 0: a display leaves it out of the vertex
    /// averages, or its part outside the block would show a black notch.
    pub hidden: Vec<bool>,
}

/// How one quad was cut into `m × n` patches.
///
/// The quad's point at `(u, v) ∈ [0, 1]²` is the bilinear
/// `(1−u)(1−v)·c_0 + u(1−v)·c_1 + u·v·c_2 + (1−u)·v·c_3`; the patch in column
/// `a < m` (along `c_0 → c_1`) and row `b < n` (along `c_0 → c_3`) is
/// `first_patch + b·m + a`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuadGrid {
    /// The quad's corners c_0 … c_3 as in [`Surface::quads`].
    pub corners: [DVec3; 4],
    /// The index of its surface in [`CornellBox::surfaces`].
    pub surface: usize,
    /// m: patches along `c_0 → c_1`.
    pub m: usize,
    /// n: patches along `c_0 → c_3`.
    pub n: usize,
    /// The index of its first patch in [`PatchMesh::patches`].
    pub first_patch: usize,
}

impl QuadGrid {
    /// The bilinear point at `(u, v)`.
    pub fn point(&self, u: f64, v: f64) -> DVec3 {
        let c = &self.corners;
        (1.0 - u) * (1.0 - v) * c[0] + u * (1.0 - v) * c[1] + u * v * c[2] + (1.0 - u) * v * c[3]
    }

    /// The `(u, v)` of the quad's point nearest `point`, by Gauss-Newton on
    /// `|P(u, v) − point|²`, and that distance; `(u, v)` may lie outside `[0, 1]²`.
    pub fn invert(&self, point: DVec3) -> ((f64, f64), f64) {
        let c = &self.corners;
        let (mut u, mut v) = (0.5, 0.5);
        for _ in 0..8 {
            let r = self.point(u, v) - point;
            let p_u = (1.0 - v) * (c[1] - c[0]) + v * (c[2] - c[3]);
            let p_v = (1.0 - u) * (c[3] - c[0]) + u * (c[2] - c[1]);
            let (a, b, d) = (p_u.dot(p_u), p_u.dot(p_v), p_v.dot(p_v));
            let det = a * d - b * b;
            if det.abs() < 1e-300 {
                break;
            }
            let (g_u, g_v) = (p_u.dot(r), p_v.dot(r));
            u -= (d * g_u - b * g_v) / det;
            v -= (a * g_v - b * g_u) / det;
        }
        ((u, v), (self.point(u, v) - point).length())
    }
}

impl PatchMesh {
    /// The indices of the patches of the surface called `name`.
    pub fn patches_of(&self, surfaces: &[Surface], name: &str) -> Vec<usize> {
        (0..self.patches.len())
            .filter(|&p| surfaces[self.surface[p]].name == name)
            .collect()
    }
}

impl CornellBox {
    /// The box from the embedded copy of `shared/scenes/cornell_box.json`.
    ///
    /// # Errors
    /// A message if the file does not parse or lacks a field (see [`CornellBox::parse`]).
    ///
    /// ```
    /// let cornell = radiosity::cornell::CornellBox::load().unwrap();
    /// assert_eq!(cornell.surfaces.len(), 8);
    /// ```
    pub fn load() -> Result<CornellBox, String> {
        CornellBox::parse(CORNELL_BOX_JSON)
    }

    /// The box from the text of a file laid out as `cornell_box.json`.
    ///
    /// # Errors
    /// A message naming what is wrong: bad JSON, a missing field, a quad
    /// without four corners, or a light that is not an axis-aligned
    /// rectangle inside an axis-aligned ceiling of the same plane.
    pub fn parse(text: &str) -> Result<CornellBox, String> {
        let json: Value = serde_json::from_str(text).map_err(|e| format!("JSON: {e}"))?;
        let rgb = &json.field("derived_linear_srgb")?;
        let reflectances = rgb.field("reflectance_under_the_box_light")?;
        let light_radiance = vec3(rgb.field("light_radiance_linear_srgb")?)?;
        let camera = json.field("camera")?;
        let film = camera.field("film_width_height_m")?.items()?;
        let focal = camera.field("focal_length_m")?.number()?;
        let film_height = film
            .get(1)
            .ok_or("film_width_height_m has two numbers")?
            .number()?;
        let camera = CornellCamera {
            position: vec3(camera.field("position")?)?,
            direction: vec3(camera.field("direction")?)?.normalize(),
            up: vec3(camera.field("up")?)?,
            vfov_deg: (2.0 * (film_height / 2.0 / focal).atan()).to_degrees(),
        };
        let mut surfaces = Vec::new();
        for s in json.field("surfaces")?.items()? {
            let name = s.field("name")?.text()?.to_owned();
            let material = s.field("material")?.text()?.to_owned();
            let mut quads = Vec::new();
            for q in s.field("quads")?.items()? {
                let v = q.field("vertices")?.items()?;
                if v.len() != 4 {
                    return Err(format!("a quad of {name} has {} corners, not 4", v.len()));
                }
                quads.push([vec3(&v[0])?, vec3(&v[1])?, vec3(&v[2])?, vec3(&v[3])?]);
            }
            let (reflectance, emission) = if material == "light" {
                (DVec3::ZERO, std::f64::consts::PI * light_radiance)
            } else {
                (vec3(reflectances.field(&material)?)?, DVec3::ZERO)
            };
            surfaces.push(Surface {
                name,
                material,
                quads,
                reflectance,
                emission,
            });
        }
        let mut cornell = CornellBox {
            surfaces,
            camera,
            light_radiance,
        };
        cornell.cut_light_out_of_ceiling()?;
        Ok(cornell)
    }

    /// The surface called `name`.
    pub fn surface(&self, name: &str) -> Option<&Surface> {
        self.surfaces.iter().find(|s| s.name == name)
    }

    /// Replaces the ceiling's quad by the eight rectangles around the light.
    fn cut_light_out_of_ceiling(&mut self) -> Result<(), String> {
        let index = |name: &str| {
            self.surfaces
                .iter()
                .position(|s| s.name == name)
                .ok_or(format!("no surface called {name}"))
        };
        let (ceiling, light) = (index("ceiling")?, index("light")?);
        let ([c], [l]) = (
            self.surfaces[ceiling].quads.as_slice(),
            self.surfaces[light].quads.as_slice(),
        ) else {
            return Err("the ceiling and the light are one quad each".into());
        };
        let (c_lo, c_hi) = (
            c.iter().fold(c[0], |a, &v| a.min(v)),
            c.iter().fold(c[0], |a, &v| a.max(v)),
        );
        let (l_lo, l_hi) = (
            l.iter().fold(l[0], |a, &v| a.min(v)),
            l.iter().fold(l[0], |a, &v| a.max(v)),
        );
        let y = c_lo.y;
        let flat = |lo: DVec3, hi: DVec3| hi.y - lo.y < 1e-9;
        if !flat(c_lo, c_hi) || !flat(l_lo, l_hi) || (l_lo.y - y).abs() > 1e-9 {
            return Err("the light and the ceiling must lie in one plane y = const".into());
        }
        if l_lo.x <= c_lo.x || l_hi.x >= c_hi.x || l_lo.z <= c_lo.z || l_hi.z >= c_hi.z {
            return Err("the light must lie inside the ceiling".into());
        }
        // The ceiling is published as (x_hi, z_lo), (x_hi, z_hi), (x_lo, z_hi),
        // (x_lo, z_lo): counter-clockwise seen from below (normal −y). Every
        // piece keeps that order.
        let xs = [c_lo.x, l_lo.x, l_hi.x, c_hi.x];
        let zs = [c_lo.z, l_lo.z, l_hi.z, c_hi.z];
        let mut pieces = Vec::new();
        for i in 0..3 {
            for k in 0..3 {
                if i == 1 && k == 1 {
                    continue; // the light's hole
                }
                let (x0, x1, z0, z1) = (xs[i], xs[i + 1], zs[k], zs[k + 1]);
                pieces.push([
                    DVec3::new(x1, y, z0),
                    DVec3::new(x1, y, z1),
                    DVec3::new(x0, y, z1),
                    DVec3::new(x0, y, z0),
                ]);
            }
        }
        self.surfaces[ceiling].quads = pieces;
        Ok(())
    }

    /// The patches: every quad cut bilinearly into `m × n` pieces, no side
    /// longer than `target_size_mm`, with its surface's reflectance and emission.
    ///
    /// The same as `self.mesh(target_size_mm).patches`.
    ///
    /// # Panics
    /// If `target_size_mm` is not positive.
    ///
    /// ```
    /// let cornell = radiosity::cornell::CornellBox::load().unwrap();
    /// let patches = cornell.patches(100.0);
    /// let area: f64 = patches.iter().map(|p| p.area()).sum();
    /// let published: f64 = cornell.surfaces.iter().map(|s| s.area()).sum();
    /// assert!((area - published).abs() < 1e-6 * published);
    /// ```
    pub fn patches(&self, target_size_mm: f64) -> Vec<Patch> {
        self.mesh(target_size_mm).patches
    }

    /// The patches with their surfaces and shared corners (see [`PatchMesh`]).
    ///
    /// # Panics
    /// If `target_size_mm` is not positive.
    pub fn mesh(&self, target_size_mm: f64) -> PatchMesh {
        assert!(target_size_mm > 0.0, "the patch size must be positive");
        let mut mesh = PatchMesh {
            patches: Vec::new(),
            surface: Vec::new(),
            vertices: Vec::new(),
            corners: Vec::new(),
            grids: Vec::new(),
            hidden: Vec::new(),
        };
        // Corners are shared by (surface, plane, position); the position is
        // rounded to a micrometre so that equal corners computed from two
        // quads meet.
        let mut index: HashMap<(usize, usize, [i64; 3]), usize> = HashMap::new();
        for (s, surface) in self.surfaces.iter().enumerate() {
            let normals: Vec<DVec3> = surface
                .quads
                .iter()
                .map(|q| quad_vector_area(q).normalize())
                .collect();
            for (q, quad) in surface.quads.iter().enumerate() {
                let plane = (0..q)
                    .find(|&o| normals[o].dot(normals[q]) > 0.9999)
                    .unwrap_or(q);
                let side = |a: DVec3, b: DVec3| (b - a).length();
                let m = ((side(quad[0], quad[1]).max(side(quad[3], quad[2]))) / target_size_mm)
                    .ceil()
                    .max(1.0) as usize;
                let n = ((side(quad[0], quad[3]).max(side(quad[1], quad[2]))) / target_size_mm)
                    .ceil()
                    .max(1.0) as usize;
                let grid = QuadGrid {
                    corners: *quad,
                    surface: s,
                    m,
                    n,
                    first_patch: mesh.patches.len(),
                };
                mesh.grids.push(grid);
                let point =
                    |a: usize, b: usize| grid.point(a as f64 / m as f64, b as f64 / n as f64);
                let mut corner = |a: usize, b: usize| {
                    let p = point(a, b);
                    let key = (s, plane, (p * 1000.0).round().as_i64vec3().to_array());
                    *index.entry(key).or_insert_with(|| {
                        mesh.vertices.push(p);
                        mesh.vertices.len() - 1
                    })
                };
                for b in 0..n {
                    for a in 0..m {
                        let c = [
                            corner(a, b),
                            corner(a + 1, b),
                            corner(a + 1, b + 1),
                            corner(a, b + 1),
                        ];
                        mesh.patches.push(Patch::new(
                            vec![
                                point(a, b),
                                point(a + 1, b),
                                point(a + 1, b + 1),
                                point(a, b + 1),
                            ],
                            surface.reflectance,
                            surface.emission,
                        ));
                        mesh.surface.push(s);
                        mesh.corners.push(c);
                    }
                }
            }
        }
        let blocks: Vec<&Surface> = self
            .surfaces
            .iter()
            .filter(|s| s.name.ends_with("block"))
            .collect();
        mesh.hidden = mesh
            .patches
            .iter()
            .map(|p| blocks.iter().any(|b| inside_block(b, p.centre())))
            .collect();
        mesh
    }
}

/// Whether `point` is strictly inside a convex block whose quads face out
/// (behind every quad's plane; the block's open bottom is the floor).
fn inside_block(block: &Surface, point: DVec3) -> bool {
    block.quads.iter().all(|q| {
        let n = quad_vector_area(q).normalize();
        (point - q[0]).dot(n) < -1e-6
    }) && point.y >= 0.0
}

/// The vector area `½ Σ v_i × v_{i+1}` of a quad.
fn quad_vector_area(q: &[DVec3; 4]) -> DVec3 {
    (0..4).map(|i| q[i].cross(q[(i + 1) % 4])).sum::<DVec3>() / 2.0
}

/// A three-number array as a vector.
fn vec3(json: &Value) -> Result<DVec3, String> {
    match json.items()? {
        [x, y, z] => Ok(DVec3::new(x.number()?, y.number()?, z.number()?)),
        other => Err(format!("expected three numbers, found {}", other.len())),
    }
}

/// Reads the file's fields with errors that name them; the JSON itself is parsed by `serde_json`.
trait Field {
    /// The member `key` of an object.
    fn field(&self, key: &str) -> Result<&Value, String>;
    /// The elements of an array.
    fn items(&self) -> Result<&[Value], String>;
    /// The value of a number.
    fn number(&self) -> Result<f64, String>;
    /// The text of a string.
    fn text(&self) -> Result<&str, String>;
}

impl Field for Value {
    fn field(&self, key: &str) -> Result<&Value, String> {
        match self {
            Value::Object(members) => members
                .get(key)
                .ok_or_else(|| format!("no field \"{key}\"")),
            _ => Err(format!(
                "looked for \"{key}\" in something that is not an object"
            )),
        }
    }

    fn items(&self) -> Result<&[Value], String> {
        self.as_array()
            .map(Vec::as_slice)
            .ok_or_else(|| "expected an array".into())
    }

    fn number(&self) -> Result<f64, String> {
        self.as_f64().ok_or_else(|| "expected a number".into())
    }

    fn text(&self) -> Result<&str, String> {
        self.as_str().ok_or_else(|| "expected a string".into())
    }
}
