//! The scene of Fig. 5.44: a closed housing with many parts inside, and the cells of its PVS.
//!
//! The chapter's example of occlusion culling is a machine: from outside
//! only its housing need be drawn, and the many parts inside can be culled
//! before they reach the pipeline. Here the housing is a closed box of
//! walls, 12 × 12 units and 3 high (floor, roof and four outer walls,
//! [`Housing::shell`]), divided by inner walls into 3 × 3 compartments of
//! 4 × 4 units; eight doors join the compartments in a snake, so each sees
//! its neighbours through a door and little beyond. Four parts stand in
//! each compartment (the meshes given to [`Housing::new`]: the bunny and
//! the teapot in the figures, icospheres in the tests). Every wall is a
//! box, a separate object and an occluder.
//!
//! The cells of the PVS follow the walls: 5 × 3 × 5 boxes whose inner 3 × 1
//! × 3 are the compartments (walls on their faces), the rest the space
//! around, above and below the housing ([`Housing::grid`]).
//!
//! [`Housing::camera_path`] orbits the housing, then walks through it from
//! compartment to compartment through the doors.

use crate::boxes::box_mesh;
use crate::lod::LodChain;
use crate::pvs::{CellGrid, Occluders, Pvs, PvsSettings};
use crate::scene::{BACKGROUND, Model, Object, Scene, normalised, tint};
use glam::{Mat4, Vec3};
use lighting::random::SplitMix64;
use shading::camera::Camera;
use shading::mesh::{Bounds, Mesh};

/// Half the outer width of the housing (x and z from −6 to 6, wall centres).
pub const HALF: f32 = 6.0;
/// The height of the rooms (floor top at 0, roof underside at 3).
pub const HEIGHT: f32 = 3.0;
/// The thickness of every wall, floor and roof.
pub const WALL: f32 = 0.2;
/// The side of a compartment (3 × 3 of them).
pub const ROOM: f32 = 4.0;
/// A door's width and height.
pub const DOOR: (f32, f32) = (1.0, 2.2);
/// The bounding-box diagonal of every part.
pub const PART_SIZE: f32 = 1.3;
/// The height of the eye on the walk through the housing.
pub const EYE_HEIGHT: f32 = 1.6;

/// A door between two compartments `(i, j)` (i along x, j along z, each 0..3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Door {
    /// The two compartments it joins.
    pub between: [(usize, usize); 2],
    /// The centre of its opening, at the floor.
    pub centre: Vec3,
}

/// The housing: its scene for the pipeline, which objects are walls, its doors and its cells.
#[derive(Clone, Debug)]
pub struct Housing {
    /// Models (0: the unit cube of the walls, then the parts) and objects (the walls first).
    pub scene: Scene,
    /// The objects that are walls, floor or roof: the occluders.
    pub occluders: Vec<usize>,
    /// The objects of the outer shell (floor, roof, four outer walls): all that is seen from outside.
    pub shell: Vec<usize>,
    /// The parts inside: `(object, compartment)`.
    pub parts: Vec<(usize, (usize, usize))>,
    /// The doors, in the order of the walk.
    pub doors: Vec<Door>,
    /// The cells of the PVS.
    pub grid: CellGrid,
}

/// The centre of compartment `(i, j)` at the floor.
pub fn compartment_centre((i, j): (usize, usize)) -> Vec3 {
    Vec3::new(
        -HALF + ROOM * (i as f32 + 0.5),
        0.0,
        -HALF + ROOM * (j as f32 + 0.5),
    )
}

/// The compartments in the order of the walk (a snake through the doors).
pub const WALK: [(usize, usize); 9] = [
    (0, 0),
    (1, 0),
    (2, 0),
    (2, 1),
    (1, 1),
    (0, 1),
    (0, 2),
    (1, 2),
    (2, 2),
];

impl Housing {
    /// The housing with `parts` (each normalised to a bounding-box diagonal of [`PART_SIZE`]) standing four to a compartment, near its corners.
    pub fn new(parts: &[Mesh]) -> Housing {
        let cube = Bounds {
            min: Vec3::ZERO,
            max: Vec3::ONE,
        };
        let mut models = vec![Model {
            name: "wall".into(),
            lod: LodChain::single(&box_mesh(&cube)),
        }];
        for (k, mesh) in parts.iter().enumerate() {
            models.push(Model {
                name: format!("part{k}"),
                lod: LodChain::single(&normalised(mesh)),
            });
        }
        let mut objects = Vec::new();
        let mut wall = |min: Vec3, max: Vec3, color: Vec3| {
            objects.push(Object {
                model: 0,
                transform: Mat4::from_translation(min) * Mat4::from_scale(max - min),
                color,
            });
            objects.len() - 1
        };
        let (h, t) = (HALF + 0.5 * WALL, 0.5 * WALL);
        let shell_color = Vec3::new(0.35, 0.45, 0.6);
        let inner_color = Vec3::splat(0.7);
        // The shell: floor, roof, and the walls at x = ±6 and z = ±6.
        let mut shell = vec![
            wall(
                Vec3::new(-h, -WALL, -h),
                Vec3::new(h, 0.0, h),
                Vec3::splat(0.45),
            ),
            wall(
                Vec3::new(-h, HEIGHT, -h),
                Vec3::new(h, HEIGHT + WALL, h),
                shell_color,
            ),
        ];
        for s in [-HALF, HALF] {
            shell.push(wall(
                Vec3::new(s - t, 0.0, -h),
                Vec3::new(s + t, HEIGHT, h),
                shell_color,
            ));
            shell.push(wall(
                Vec3::new(-h, 0.0, s - t),
                Vec3::new(h, HEIGHT, s + t),
                shell_color,
            ));
        }
        // The inner walls, one segment per pair of neighbouring compartments, with a door
        // where the walk passes. `along` is the axis the segment runs along (0: x, 2: z).
        let doors = walk_doors();
        let mut segment = |along: usize, at: f32, from: f32, door: Option<f32>| {
            let across = 2 - along;
            let piece = |a0: f32, a1: f32, y0: f32| {
                let mut min = Vec3::new(0.0, y0, 0.0);
                let mut max = Vec3::new(0.0, HEIGHT, 0.0);
                min[along] = a0;
                max[along] = a1;
                min[across] = at - t;
                max[across] = at + t;
                (min, max)
            };
            let to = from + ROOM;
            let pieces = match door {
                None => vec![piece(from, to, 0.0)],
                Some(c) => vec![
                    piece(from, c - 0.5 * DOOR.0, 0.0),
                    piece(c + 0.5 * DOOR.0, to, 0.0),
                    piece(c - 0.5 * DOOR.0, c + 0.5 * DOOR.0, DOOR.1),
                ],
            };
            for (min, max) in pieces {
                wall(min, max, inner_color);
            }
        };
        for (wall_index, at) in [-HALF + ROOM, HALF - ROOM].into_iter().enumerate() {
            for cell in 0..3 {
                let from = -HALF + ROOM * cell as f32;
                // The wall x = at between compartments (wall_index, cell) and (wall_index + 1, cell).
                let door = doors.iter().find(|d| {
                    d.between.contains(&(wall_index, cell))
                        && d.between.contains(&(wall_index + 1, cell))
                });
                segment(2, at, from, door.map(|d| d.centre.z));
                // The wall z = at between compartments (cell, wall_index) and (cell, wall_index + 1).
                let door = doors.iter().find(|d| {
                    d.between.contains(&(cell, wall_index))
                        && d.between.contains(&(cell, wall_index + 1))
                });
                segment(0, at, from, door.map(|d| d.centre.x));
            }
        }
        let walls = objects.len();
        // Four parts in each compartment, near its corners, turned and tinted at random.
        let mut random = SplitMix64::new(44);
        let mut placed = Vec::new();
        for j in 0..3 {
            for i in 0..3 {
                let c = compartment_centre((i, j));
                for (k, (dx, dz)) in [(-1.25, -1.25), (1.25, -1.25), (1.25, 1.25), (-1.25, 1.25)]
                    .into_iter()
                    .enumerate()
                {
                    let model = 1 + (i + j + k) % parts.len().max(1);
                    if parts.is_empty() {
                        continue;
                    }
                    let angle = random.next_f32() * std::f32::consts::TAU;
                    objects.push(Object {
                        model,
                        transform: Mat4::from_translation(c + Vec3::new(dx, 0.0, dz))
                            * Mat4::from_rotation_y(angle)
                            * Mat4::from_scale(Vec3::splat(PART_SIZE)),
                        color: tint(random.next_f32()),
                    });
                    placed.push((objects.len() - 1, (i, j)));
                }
            }
        }
        let outer = [
            -HALF - 10.0,
            -HALF,
            -HALF + ROOM,
            HALF - ROOM,
            HALF,
            HALF + 10.0,
        ];
        Housing {
            scene: Scene {
                models,
                objects,
                background: BACKGROUND,
            },
            occluders: (0..walls).collect(),
            shell,
            parts: placed,
            doors,
            grid: CellGrid {
                xs: outer.to_vec(),
                ys: vec![-4.0, 0.0, HEIGHT, HEIGHT + 10.0],
                zs: outer.to_vec(),
            },
        }
    }

    /// Whether each object is an occluder (a wall, the floor or the roof).
    pub fn occluder_flags(&self) -> Vec<bool> {
        let mut flags = vec![false; self.scene.objects.len()];
        for &k in &self.occluders {
            flags[k] = true;
        }
        flags
    }

    /// The world box of every object.
    pub fn object_bounds(&self) -> Vec<Bounds> {
        (0..self.scene.objects.len())
            .map(|k| self.scene.object_bounds(k))
            .collect()
    }

    /// The potentially visible sets of all cells, sampled as `settings` say.
    pub fn build_pvs(&self, settings: &PvsSettings) -> Pvs {
        let bounds = self.object_bounds();
        let occluder = self.occluder_flags();
        Pvs::build(
            &Occluders {
                bounds: &bounds,
                occluder: &occluder,
            },
            self.grid.clone(),
            settings,
        )
    }

    /// The potentially visible sets of the cells holding `eyes` only (the others cull nothing).
    pub fn build_pvs_for(&self, settings: &PvsSettings, eyes: &[Vec3]) -> Pvs {
        let bounds = self.object_bounds();
        let occluder = self.occluder_flags();
        let cells: Vec<usize> = eyes.iter().filter_map(|&e| self.grid.cell_of(e)).collect();
        Pvs::build_cells(
            &Occluders {
                bounds: &bounds,
                occluder: &occluder,
            },
            self.grid.clone(),
            settings,
            |c| cells.contains(&c),
        )
    }

    /// The triangles of all the parts together.
    pub fn part_triangles(&self) -> usize {
        self.parts
            .iter()
            .map(|&(k, _)| {
                self.scene.models[self.scene.objects[k].model].lod.levels[0]
                    .mesh
                    .triangle_count()
            })
            .sum()
    }

    /// The view from outside: above one corner, looking at the middle.
    pub fn outside_camera(aspect: f32) -> Camera {
        Camera {
            look_from: Vec3::new(13.0, 8.5, 10.0),
            look_at: Vec3::new(0.0, 0.5, 0.0),
            vup: Vec3::Y,
            vfov: 45.0,
            aspect,
            near: 0.1,
            far: 60.0,
        }
    }

    /// The view from inside: from a corner of compartment (0, 0), looking across the housing
    /// towards its door into (1, 0).
    pub fn inside_camera(aspect: f32) -> Camera {
        Camera {
            look_from: Vec3::new(-5.3, EYE_HEIGHT, -5.4),
            look_at: Vec3::new(0.0, 0.8, -2.5),
            vup: Vec3::Y,
            vfov: 60.0,
            aspect,
            near: 0.05,
            far: 40.0,
        }
    }

    /// `frames` cameras: the first half orbits the housing from outside, the second walks
    /// through it, compartment by compartment through the doors (the path jumps inside at
    /// frame `frames / 2`).
    pub fn camera_path(frames: usize, aspect: f32) -> Vec<Camera> {
        let outside = frames / 2;
        let mut cameras = Vec::with_capacity(frames);
        for f in 0..outside {
            let a = 0.6 + std::f32::consts::PI * f as f32 / outside.max(1) as f32;
            cameras.push(Camera {
                look_from: Vec3::new(14.0 * a.cos(), 7.0, 14.0 * a.sin()),
                look_at: Vec3::new(0.0, 0.5, 0.0),
                ..Housing::outside_camera(aspect)
            });
        }
        let walk = walk_polyline();
        let length = polyline_length(&walk);
        let inside = frames - outside;
        for f in 0..inside {
            let s = length * f as f32 / inside.max(1) as f32;
            let eye = point_along(&walk, s);
            let ahead = point_along(&walk, (s + 2.0).min(length));
            let ahead = if (ahead - eye).length() < 1e-3 {
                eye + (walk[walk.len() - 1] - walk[walk.len() - 2]).normalize()
            } else {
                ahead
            };
            cameras.push(Camera {
                look_from: eye,
                look_at: Vec3::new(ahead.x, EYE_HEIGHT - 0.4, ahead.z),
                ..Housing::inside_camera(aspect)
            });
        }
        cameras
    }
}

/// The doors of the walk: between each pair of compartments that follow each other in [`WALK`].
fn walk_doors() -> Vec<Door> {
    WALK.windows(2)
        .enumerate()
        .map(|(n, pair)| {
            let (a, b) = (pair[0], pair[1]);
            let (ca, cb) = (compartment_centre(a), compartment_centre(b));
            let mid = 0.5 * (ca + cb);
            // Off the middle of the wall, alternately to one side and the other, so that two
            // doors in a row do not line up.
            let side = if n % 2 == 0 { -1.0 } else { 1.0 };
            let offset = if a.1 == b.1 {
                Vec3::new(0.0, 0.0, side * 1.0)
            } else {
                Vec3::new(side * 0.5, 0.0, 0.0)
            };
            Door {
                between: [a, b],
                centre: mid + offset,
            }
        })
        .collect()
}

/// The walk as a polyline at eye height: compartment centre, door, centre, door, ...
fn walk_polyline() -> Vec<Vec3> {
    let doors = walk_doors();
    let mut points = vec![compartment_centre(WALK[0])];
    for (d, &c) in doors.iter().zip(&WALK[1..]) {
        points.push(d.centre);
        points.push(compartment_centre(c));
    }
    points
        .into_iter()
        .map(|p| Vec3::new(p.x, EYE_HEIGHT, p.z))
        .collect()
}

fn polyline_length(points: &[Vec3]) -> f32 {
    points.windows(2).map(|w| w[0].distance(w[1])).sum()
}

/// The point at arc length `s` along the polyline (clamped to its ends).
fn point_along(points: &[Vec3], mut s: f32) -> Vec3 {
    for w in points.windows(2) {
        let l = w[0].distance(w[1]);
        if s <= l {
            return w[0] + (w[1] - w[0]) * (s / l.max(f32::MIN_POSITIVE));
        }
        s -= l;
    }
    points[points.len() - 1]
}
