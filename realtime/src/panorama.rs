//! QuickTime VR in small (5.6.2, Fig. 5.45): cylindrical panoramas at nodes, linked by hot spots.
//!
//! QuickTime VR walks through a scene by images alone. At each of a few
//! fixed viewpoints (*nodes*) it keeps a cylindrical panorama, everything
//! seen from there all the way round; a viewer turns the viewing direction
//! (pan), raises or lowers it (tilt, within the cylinder's height) and
//! changes the field of view (zoom) by *re-projecting* the panorama into a
//! perspective image; clicking a *hot spot* moves to the node it links to.
//! Its cost is one look-up per pixel, whatever the scene holds.
//!
//! - [`Panorama`]: the unit cylinder round a node, column `u` at azimuth
//!   `θ = 2π(u + ½)/W` (from −z towards +x), row `v` at height
//!   `y = y_max·(1 − 2(v + ½)/H)`, so texel `(u, v)` records the direction
//!   `(sin θ, y, −cos θ)`. [`Panorama::render`] renders it with the
//!   rasterizer as a panorama camera builds it from photographs: a ring of
//!   perspective views (here exactly placed, so no stitching error),
//!   resampled onto the cylinder.
//! - [`ViewDirection`] and [`Panorama::reproject`]: a pixel's ray
//!   `d` goes to azimuth `atan2(d_x, −d_z)` and height
//!   `d_y / √(d_x² + d_z²)` on the cylinder, read bilinearly.
//!   [`Panorama::max_tilt`] keeps every ray of the view within
//!   `|y| ≤ y_max` (the cylinder has no top or bottom).
//! - [`Tour`]: the nodes, their panoramas and their [`HotSpot`]s;
//!   [`Tour::pick`] says which node a click on a view links to.
//!
//! The error of a re-projected view is measured against the true
//! perspective render of the same view from the same node: the panorama is
//! resampled twice (from the ring of views, then into the view), which
//! blurs it, and zooming in magnifies its texels (`chart_panorama`).

use crate::boxes::{BoxScene, SolidBox};
use glam::Vec3;
use lighting::output::LinearImage;
use shading::camera::{Camera, Viewport};
use std::f32::consts::{PI, TAU};

/// A cylindrical panorama: `width × height` texels round `centre`, heights `−y_max..y_max` on the unit cylinder.
#[derive(Clone, Debug, PartialEq)]
pub struct Panorama {
    /// The node it was rendered from.
    pub centre: Vec3,
    /// Texels round the cylinder (360°).
    pub width: u32,
    /// Texels up the cylinder.
    pub height: u32,
    /// The top of the cylinder: rays up to `atan(y_max)` above the horizon are recorded.
    pub y_max: f32,
    /// The texels, row by row from the top, linear RGB.
    pub texels: Vec<Vec3>,
}

/// How a panorama is rendered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PanoramaSettings {
    /// Texels round the cylinder; its height follows from `y_max` (square texels at the horizon).
    pub width: u32,
    /// The top of the cylinder (1: 45° above and below the horizon).
    pub y_max: f32,
    /// Perspective views in the ring it is resampled from.
    pub views: u32,
    /// Their pixels per panorama texel at the horizon.
    pub oversampling: f32,
}

impl Default for PanoramaSettings {
    /// 2048 texels round (652 high), ±45°, from a ring of 8 views rendered at twice the density.
    fn default() -> Self {
        PanoramaSettings {
            width: 2048,
            y_max: 1.0,
            views: 8,
            oversampling: 2.0,
        }
    }
}

/// Where a viewer looks: pan (azimuth), tilt (above the horizon) and the vertical field of view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewDirection {
    /// Azimuth in radians, from −z towards +x.
    pub pan: f32,
    /// Radians above the horizon.
    pub tilt: f32,
    /// Vertical field of view in degrees: smaller is zoomed in.
    pub vfov: f32,
}

impl ViewDirection {
    /// The perspective camera of this view at `centre` for an image of `aspect` (width / height).
    pub fn camera(&self, centre: Vec3, aspect: f32) -> Camera {
        let forward = Vec3::new(
            self.pan.sin() * self.tilt.cos(),
            self.tilt.sin(),
            -self.pan.cos() * self.tilt.cos(),
        );
        Camera {
            look_from: centre,
            look_at: centre + forward,
            vup: Vec3::Y,
            vfov: self.vfov,
            aspect,
            near: 0.05,
            far: 100.0,
        }
    }
}

/// The cylinder coordinates of a direction: azimuth in `[0, 2π)` and height on the unit cylinder.
///
/// ```
/// use realtime::panorama::cylinder_coordinates;
/// let (theta, y) = cylinder_coordinates(glam::Vec3::new(1.0, 1.0, 0.0));
/// assert!((theta - std::f32::consts::FRAC_PI_2).abs() < 1e-6 && (y - 1.0).abs() < 1e-6);
/// ```
pub fn cylinder_coordinates(direction: Vec3) -> (f32, f32) {
    let theta = direction.x.atan2(-direction.z).rem_euclid(TAU);
    let horizontal = (direction.x * direction.x + direction.z * direction.z).sqrt();
    (theta, direction.y / horizontal.max(f32::MIN_POSITIVE))
}

impl Panorama {
    /// The height in texels of a panorama `width` round with square texels at the horizon up to `y_max`.
    pub fn height_for(width: u32, y_max: f32) -> u32 {
        ((width as f32 * y_max / PI).round() as u32).max(1)
    }

    /// Renders the panorama of `scene` round `centre` with the rasterizer: a ring of `views`
    /// perspective views, each texel read (bilinearly) from the view whose axis is nearest in azimuth.
    pub fn render(scene: &BoxScene, centre: Vec3, settings: &PanoramaSettings) -> Panorama {
        let width = settings.width;
        let height = Panorama::height_for(width, settings.y_max);
        let k = settings.views.max(3);
        let half_step = PI / k as f32;
        // A view must see azimuths ±π/k about its axis and heights up to y_max there, plus a texel.
        let tan_h = half_step.tan() * 1.05;
        let tan_v = settings.y_max / half_step.cos() * 1.05;
        let density = width as f32 / TAU * settings.oversampling; // pixels per radian at the axis
        let (vw, vh) = (
            (2.0 * tan_h * density).ceil() as u32,
            (2.0 * tan_v * density).ceil() as u32,
        );
        let ring: Vec<(Camera, Vec<Vec3>)> = (0..k)
            .map(|i| {
                let camera = Camera {
                    vfov: 2.0 * tan_v.atan().to_degrees(),
                    ..ViewDirection {
                        pan: TAU * i as f32 / k as f32,
                        tilt: 0.0,
                        vfov: 0.0,
                    }
                    .camera(centre, tan_h / tan_v)
                };
                let view = scene.render(&camera, vw, vh);
                (camera, view.color)
            })
            .collect();
        let mut texels = Vec::with_capacity((width * height) as usize);
        for v in 0..height {
            for u in 0..width {
                let theta = TAU * (u as f32 + 0.5) / width as f32;
                let y = settings.y_max * (1.0 - 2.0 * (v as f32 + 0.5) / height as f32);
                let direction = Vec3::new(theta.sin(), y, -theta.cos());
                let i = ((theta / (2.0 * half_step)).round() as u32) % k;
                let (camera, color) = &ring[i as usize];
                texels.push(sample_view(camera, color, vw, vh, direction));
            }
        }
        Panorama {
            centre,
            width,
            height,
            y_max: settings.y_max,
            texels,
        }
    }

    /// The panorama's value in `direction` (bilinear, wrapping round the cylinder); `None` above or below it.
    pub fn look_up(&self, direction: Vec3) -> Option<Vec3> {
        let (theta, y) = cylinder_coordinates(direction);
        if y.abs() > self.y_max {
            return None;
        }
        let u = theta / TAU * self.width as f32 - 0.5;
        let v = (1.0 - y / self.y_max) * 0.5 * self.height as f32 - 0.5;
        let (u0, v0) = (u.floor(), v.floor());
        let (fu, fv) = (u - u0, v - v0);
        let at = |i: f32, j: f32| {
            let i = (i as i64).rem_euclid(self.width as i64) as u32;
            let j = j.clamp(0.0, (self.height - 1) as f32) as u32;
            self.texels[(j * self.width + i) as usize]
        };
        let top = at(u0, v0).lerp(at(u0 + 1.0, v0), fu);
        let bottom = at(u0, v0 + 1.0).lerp(at(u0 + 1.0, v0 + 1.0), fu);
        Some(top.lerp(bottom, fv))
    }

    /// The perspective view `view` re-projected from the panorama at `width × height`
    /// (black where a ray leaves the cylinder, which [`Panorama::max_tilt`] prevents).
    pub fn reproject(&self, view: &ViewDirection, width: u32, height: u32) -> LinearImage {
        let camera = view.camera(self.centre, width as f32 / height as f32);
        let viewport = Viewport::new(width, height);
        LinearImage::from_fn(width, height, |x, y| {
            let d = camera.direction_through(viewport, Viewport::pixel_centre(x, y));
            image::Rgb(self.look_up(d).unwrap_or(Vec3::ZERO).to_array())
        })
    }

    /// The largest height on the cylinder that any ray of `view` reaches, for an image of `aspect`.
    ///
    /// The top (or bottom) edge of the view is where it peaks; it is sampled at 65 points.
    pub fn reach(view: &ViewDirection, aspect: f32) -> f32 {
        let camera = view.camera(Vec3::ZERO, aspect);
        let viewport = Viewport::new(1000, (1000.0 / aspect).round().max(1.0) as u32);
        let (w, h) = (viewport.width as f32, viewport.height as f32);
        (0..=64)
            .flat_map(|k| {
                let x = w * k as f32 / 64.0;
                [glam::Vec2::new(x, 0.0), glam::Vec2::new(x, h)]
            })
            .map(|p| {
                cylinder_coordinates(camera.direction_through(viewport, p))
                    .1
                    .abs()
            })
            .fold(0.0, f32::max)
    }

    /// The largest tilt (radians) at which every ray of a view of `vfov` and `aspect` stays on the cylinder.
    ///
    /// 0 if even the level view does not fit (zoom in first: [`Panorama::max_vfov`]).
    pub fn max_tilt(&self, vfov: f32, aspect: f32) -> f32 {
        let fits = |tilt: f32| {
            Panorama::reach(
                &ViewDirection {
                    pan: 0.0,
                    tilt,
                    vfov,
                },
                aspect,
            ) <= self.y_max
        };
        if !fits(0.0) {
            return 0.0;
        }
        let (mut lo, mut hi) = (0.0f32, PI / 2.0 - 1e-3);
        for _ in 0..30 {
            let mid = 0.5 * (lo + hi);
            if fits(mid) { lo = mid } else { hi = mid }
        }
        lo
    }

    /// The widest vertical field of view (degrees) of a level view that stays on the cylinder: `2·atan(y_max)`.
    pub fn max_vfov(&self) -> f32 {
        2.0 * self.y_max.atan().to_degrees()
    }

    /// `view` with its field of view and tilt brought within the cylinder's limits (what the viewer does after each move).
    pub fn clamp(&self, view: ViewDirection, aspect: f32) -> ViewDirection {
        let vfov = view.vfov.clamp(5.0, self.max_vfov());
        let limit = self.max_tilt(vfov, aspect);
        ViewDirection {
            pan: view.pan.rem_euclid(TAU),
            tilt: view.tilt.clamp(-limit, limit),
            vfov,
        }
    }
}

/// Bilinear sample of a rendered perspective view in `direction` (clamped at its edges).
fn sample_view(camera: &Camera, color: &[Vec3], width: u32, height: u32, direction: Vec3) -> Vec3 {
    let p = camera.view_projection() * (camera.look_from + direction).extend(1.0);
    let screen = Viewport::new(width, height).to_screen(p.truncate() / p.w);
    crate::environment_map::bilinear(color, width, height, screen.x, screen.y)
}

/// A hot spot on a node's panorama: a window of azimuths and heights that links to another node.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HotSpot {
    /// Its azimuths, `from` to `to` radians (wrapping through 0 if `from > to`).
    pub azimuth: (f32, f32),
    /// Its heights on the unit cylinder, low to high.
    pub height: (f32, f32),
    /// The node it links to.
    pub target: usize,
}

impl HotSpot {
    /// Whether the cylinder point `(theta, y)` is inside it.
    pub fn contains(&self, theta: f32, y: f32) -> bool {
        let (a, b) = self.azimuth;
        let in_azimuth = if a <= b {
            (a..=b).contains(&theta)
        } else {
            theta >= a || theta <= b
        };
        in_azimuth && (self.height.0..=self.height.1).contains(&y)
    }
}

/// One node of a tour: where it is, its panorama and its hot spots.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    /// Its panorama (rendered at the node).
    pub panorama: Panorama,
    /// Its links to other nodes.
    pub hot_spots: Vec<HotSpot>,
}

/// A tour: nodes whose hot spots link them (QuickTime VR's scene).
#[derive(Clone, Debug, PartialEq)]
pub struct Tour {
    /// The nodes.
    pub nodes: Vec<Node>,
}

impl Tour {
    /// Renders a panorama at each of `positions` and links every pair of nodes that see each
    /// other: node `b` gets a hot spot on `a`'s panorama where `b` appears (a window a metre wide
    /// from the floor to head height at `b`, seen from `a`), if nothing in `scene` stands between.
    pub fn build(scene: &BoxScene, positions: &[Vec3], settings: &PanoramaSettings) -> Tour {
        let nodes = positions
            .iter()
            .enumerate()
            .map(|(a, &pa)| {
                let hot_spots = positions
                    .iter()
                    .enumerate()
                    .filter(|&(b, &pb)| {
                        let to = pb - pa;
                        b != a && scene.cast(pa, to.normalize(), 1e-4, to.length()).is_none()
                    })
                    .map(|(b, &pb)| {
                        let to = pb - pa;
                        let (theta, _) = cylinder_coordinates(to);
                        let horizontal = Vec3::new(to.x, 0.0, to.z).length();
                        let half = (0.5 / horizontal).atan();
                        HotSpot {
                            azimuth: (
                                (theta - half).rem_euclid(TAU),
                                (theta + half).rem_euclid(TAU),
                            ),
                            height: (-pa.y / horizontal, (1.8 - pa.y) / horizontal),
                            target: b,
                        }
                    })
                    .collect();
                Node {
                    panorama: Panorama::render(scene, pa, settings),
                    hot_spots,
                }
            })
            .collect();
        Tour { nodes }
    }

    /// The node a click at pixel `(x, y)` of the `width × height` view `view` from node `node` links to, if it hits a hot spot.
    pub fn pick(
        &self,
        node: usize,
        view: &ViewDirection,
        (x, y): (u32, u32),
        (width, height): (u32, u32),
    ) -> Option<usize> {
        let n = &self.nodes[node];
        let camera = view.camera(n.panorama.centre, width as f32 / height as f32);
        let d =
            camera.direction_through(Viewport::new(width, height), Viewport::pixel_centre(x, y));
        let (theta, h) = cylinder_coordinates(d);
        n.hot_spots
            .iter()
            .find(|s| s.contains(theta, h))
            .map(|s| s.target)
    }
}

/// The hall of Fig. 5.45: 16 × 10 units, 3 high, a checkered floor, coloured walls, pillars and blocks.
pub fn hall() -> BoxScene {
    let (x, z, h, t) = (8.0, 5.0, 3.0, 0.2);
    let mut boxes = vec![
        SolidBox {
            checker: 1.0,
            ..SolidBox::plain(
                Vec3::new(-x - t, -t, -z - t),
                Vec3::new(x + t, 0.0, z + t),
                Vec3::new(0.7, 0.65, 0.55),
            )
        },
        SolidBox::plain(
            Vec3::new(-x - t, h, -z - t),
            Vec3::new(x + t, h + t, z + t),
            Vec3::splat(0.8),
        ),
        SolidBox {
            checker: 0.75,
            ..SolidBox::plain(
                Vec3::new(-x - t, 0.0, -z - t),
                Vec3::new(x + t, h, -z),
                Vec3::new(0.3, 0.4, 0.75),
            )
        },
        SolidBox::plain(
            Vec3::new(-x - t, 0.0, z),
            Vec3::new(x + t, h, z + t),
            Vec3::new(0.75, 0.55, 0.25),
        ),
        SolidBox {
            checker: 0.75,
            ..SolidBox::plain(
                Vec3::new(-x - t, 0.0, -z),
                Vec3::new(-x, h, z),
                Vec3::new(0.7, 0.3, 0.3),
            )
        },
        SolidBox::plain(
            Vec3::new(x, 0.0, -z),
            Vec3::new(x + t, h, z),
            Vec3::new(0.35, 0.65, 0.35),
        ),
    ];
    for (px, pz) in [(-2.0, -2.5), (2.0, 2.5), (6.0, -2.0), (-6.0, 2.5)] {
        boxes.push(SolidBox::plain(
            Vec3::new(px - 0.3, 0.0, pz - 0.3),
            Vec3::new(px + 0.3, h, pz + 0.3),
            Vec3::splat(0.9),
        ));
    }
    for (min, max, color) in [
        (
            Vec3::new(-5.0, 0.0, -4.5),
            Vec3::new(-3.5, 0.9, -3.5),
            Vec3::new(0.8, 0.3, 0.6),
        ),
        (
            Vec3::new(3.0, 0.0, 3.2),
            Vec3::new(4.5, 1.4, 4.4),
            Vec3::new(0.3, 0.7, 0.8),
        ),
        (
            Vec3::new(-1.0, 0.0, 3.5),
            Vec3::new(0.0, 0.6, 4.5),
            Vec3::new(0.9, 0.8, 0.3),
        ),
        (
            Vec3::new(5.0, 0.0, -4.6),
            Vec3::new(7.5, 2.0, -3.8),
            Vec3::new(0.6, 0.5, 0.9),
        ),
    ] {
        boxes.push(SolidBox::plain(min, max, color));
    }
    BoxScene {
        boxes,
        to_light: Vec3::new(0.3, 1.0, 0.5).normalize(),
        background: Vec3::ZERO,
    }
}

/// The three nodes of the hall's tour, at eye height.
pub const HALL_NODES: [Vec3; 3] = [
    Vec3::new(-4.5, 1.5, 0.0),
    Vec3::new(0.0, 1.5, 0.5),
    Vec3::new(4.5, 1.5, 0.0),
];
