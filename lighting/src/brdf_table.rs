//! # 5.1.5 A data-driven BRDF: a table over half and difference angles
//!
//! The last family of section 5.1.5 stores a BRDF as data. Matusik et al.
//! (2003), whose stainless-steel teapot is Fig. 5.11, measured 100 materials
//! and kept each one as a table of about 1.5 million values, indexed by
//! Rusinkiewicz's (1998) *half and difference angles*:
//!
//! ```text
//! h = (l + v)/|l + v|            θ_h = angle(n, h)              (how far h tilts from n)
//! d = l seen from a frame whose pole is h:
//!     θ_d = angle(h, l),  φ_d = azimuth of l about h, from the plane of n and h
//! ```
//!
//! Why these angles: for an isotropic BRDF the fourth angle `φ_h` does not
//! matter, so the table is 3-D; a highlight lies along `θ_h ≈ 0` whatever
//! the directions, so it is an axis of the table instead of a diagonal; and
//! the laws of a BRDF become symmetries of the table. Reciprocity swaps `l`
//! and `v`, which turns `d` by half a turn about `h` (`φ_d → φ_d + π`), and
//! the mirror symmetry of an isotropic surface about the plane of `n` and
//! `h` flips `φ_d → −φ_d`; so `φ_d` is folded into `[0, π/2]`, and a table
//! BRDF is reciprocal by construction.
//!
//! No measured data comes with this project, so [`BrdfTable::from_brdf`]
//! fills the table from an analytic model at its nodes; the error of the
//! table is then the error of its resolution and interpolation alone, which
//! `chart_brdf` measures against the model. Between nodes [`BrdfTable`]
//! interpolates trilinearly.
//!
//! **Where it fails, and the remedy.** A sharp highlight lives in a thin
//! slice `θ_h < α` of the table; a table uniform in `θ_h` puts few nodes
//! there and blurs the highlight away at low resolution. Matusik et al.
//! index `θ_h` by `√(θ_h/(π/2))` instead ([`Parameterization::HalfDifferenceSqrt`]),
//! which puts half the nodes within `θ_h < 22.5°`; at the same size (16³)
//! the error falls from 9.9 % to 4.7 % for the model of Fig. 5.11
//! (`tests/brdf_representations.rs`). The
//! chapter's own parameterisation by incident and outgoing angles
//! ([`Parameterization::IncidentOutgoing`]) is the case the separable
//! approximation of [`crate::separable`] shows failing.

use crate::brdf::Brdf;
use glam::Vec3;
use std::f32::consts::{FRAC_PI_2, PI};

/// How a table indexes the directions `(l, v)` of an isotropic BRDF: three
/// coordinates, each mapped to `[0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Parameterization {
    /// The chapter's `(θ_i, θ_o, |φ_o − φ_i|)`: light and view elevation and
    /// the azimuth between them, as `(θ_i/(π/2), θ_o/(π/2), Δφ/π)`.
    IncidentOutgoing,
    /// Rusinkiewicz's `(θ_h, θ_d, φ_d)`, each uniform: `(θ_h/(π/2), θ_d/(π/2), φ_d/(π/2))`.
    HalfDifference,
    /// As `HalfDifference` but `θ_h` indexed by `√(θ_h/(π/2))` (Matusik et al.), which
    /// crowds the nodes towards the highlight at `θ_h = 0`.
    HalfDifferenceSqrt,
}

impl Parameterization {
    /// The table coordinates `u ∈ [0, 1]³` of the directions `(l, v)` above
    /// a surface with `normal` (all unit length, `n·l > 0`, `n·v > 0`).
    ///
    /// For the half-difference forms `φ_d` is folded into `[0, π/2]` by
    /// reciprocity and mirror symmetry (module doc); no tangent is needed,
    /// because the BRDF is assumed isotropic.
    ///
    /// ```
    /// use lighting::brdf_table::Parameterization;
    /// use lighting::Vec3;
    /// // The mirror configuration l = v = n: h = n, θ_h = 0, θ_d = 0.
    /// let u = Parameterization::HalfDifference.coordinates(Vec3::Z, Vec3::Z, Vec3::Z);
    /// assert_eq!([u[0], u[1]], [0.0, 0.0]);
    /// ```
    pub fn coordinates(self, normal: Vec3, to_light: Vec3, to_viewer: Vec3) -> [f32; 3] {
        let (n, l, v) = (normal, to_light, to_viewer);
        let angle = |cos: f32| cos.clamp(-1.0, 1.0).acos();
        match self {
            Parameterization::IncidentOutgoing => {
                let (l_t, v_t) = (l - n.dot(l) * n, v - n.dot(v) * n);
                let norms = (l_t.length_squared() * v_t.length_squared()).sqrt();
                let delta_phi = if norms > 1e-12 {
                    angle(l_t.dot(v_t) / norms)
                } else {
                    0.0 // straight above: the azimuth does not exist
                };
                [
                    angle(n.dot(l)) / FRAC_PI_2,
                    angle(n.dot(v)) / FRAC_PI_2,
                    delta_phi / PI,
                ]
            }
            // ANCHOR: half_difference
            Parameterization::HalfDifference | Parameterization::HalfDifferenceSqrt => {
                let h = (l + v).normalize();
                let theta_h = angle(n.dot(h));
                // The frame of d: pole h, y axis b = n × h (the axis that tilts n onto h).
                let b = n.cross(h);
                let b = if b.length_squared() > 1e-12 {
                    b.normalize()
                } else {
                    n.any_orthonormal_vector() // h = n: φ_d does not matter
                };
                let x = b.cross(h);
                let phi_d = l.dot(b).atan2(l.dot(x)).rem_euclid(PI);
                let phi_d = phi_d.min(PI - phi_d); // fold [0, π) onto [0, π/2]
                let u_h = theta_h / FRAC_PI_2;
                let u_h = if self == Parameterization::HalfDifferenceSqrt {
                    u_h.sqrt()
                } else {
                    u_h
                };
                [u_h, angle(l.dot(h)) / FRAC_PI_2, phi_d / FRAC_PI_2]
            } // ANCHOR_END: half_difference
        }
    }

    /// [`Parameterization::coordinates`] of `(l, v)`, or `None` when either
    /// is on or below the horizon (`n·l ≤ 0` or `n·v ≤ 0`), where a BRDF is 0:
    /// the first step of every tabulated BRDF's `eval`.
    pub fn coordinates_above_horizon(
        self,
        normal: Vec3,
        to_light: Vec3,
        to_viewer: Vec3,
    ) -> Option<[f32; 3]> {
        crate::brdf::debug_assert_unit(normal, to_light, to_viewer);
        if normal.dot(to_light) <= 0.0 || normal.dot(to_viewer) <= 0.0 {
            return None;
        }
        Some(self.coordinates(normal, to_light, to_viewer))
    }

    /// The directions `(l, v)`, above the surface `+z` (the tangent `+x`),
    /// whose coordinates are `u` (the inverse of [`Parameterization::coordinates`]).
    ///
    /// Either direction may come out below the horizon (a half-difference
    /// pair with a large `θ_h` and `θ_d`); a BRDF is 0 there.
    pub fn directions(self, u: [f32; 3]) -> (Vec3, Vec3) {
        let spherical = |theta: f32, phi: f32| {
            Vec3::new(
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            )
        };
        match self {
            Parameterization::IncidentOutgoing => (
                spherical(u[0] * FRAC_PI_2, 0.0),
                spherical(u[1] * FRAC_PI_2, u[2] * PI),
            ),
            Parameterization::HalfDifference | Parameterization::HalfDifferenceSqrt => {
                let u_h = if self == Parameterization::HalfDifferenceSqrt {
                    u[0] * u[0]
                } else {
                    u[0]
                };
                let theta_h = u_h * FRAC_PI_2;
                let h = spherical(theta_h, 0.0);
                let (b, x) = (Vec3::Y, Vec3::new(theta_h.cos(), 0.0, -theta_h.sin()));
                let d = spherical(u[1] * FRAC_PI_2, u[2] * FRAC_PI_2);
                let l = (d.x * x + d.y * b + d.z * h).normalize();
                let v = (2.0 * h.dot(l) * h - l).normalize();
                (l, v)
            }
        }
    }
}

/// A tabulated isotropic BRDF: values at the nodes of a 3-D grid over a
/// [`Parameterization`], trilinearly interpolated in between.
///
/// Node `(i₀, i₁, i₂)` of a table with resolution `[r₀, r₁, r₂]` sits at
/// `u = (i₀/(r₀−1), i₁/(r₁−1), i₂/(r₂−1))`, so the grid covers the closed
/// cube `[0, 1]³`. A Matusik et al. table is `HalfDifferenceSqrt` at
/// `[90, 90, 180]` over `φ_d ∈ [0, π)`; folding by mirror symmetry as well
/// halves the last axis. Zero when `n·l ≤ 0` or `n·v ≤ 0`.
///
/// ```
/// use lighting::brdf::{Brdf, CookTorrance};
/// use lighting::brdf_table::{BrdfTable, Parameterization};
/// use lighting::Vec3;
/// let model = CookTorrance { k_d: 0.3, k_s: 0.7, roughness: 0.3, f0: 0.9 };
/// let table = BrdfTable::from_brdf(&model, Parameterization::HalfDifferenceSqrt, [16, 16, 16]);
/// assert_eq!(table.values().len(), 16 * 16 * 16);
/// // At a node (here the mirror configuration) the table is the model.
/// let (f_table, f_model) = (table.eval(Vec3::Z, Vec3::Z, Vec3::Z), model.eval(Vec3::Z, Vec3::Z, Vec3::Z));
/// assert!((f_table - f_model).abs() < 1e-6 * f_model);
/// ```
#[doc(alias = "measured BRDF")]
#[doc(alias = "MERL")]
#[doc(alias = "Rusinkiewicz")]
#[derive(Clone, Debug, PartialEq)]
pub struct BrdfTable {
    parameterization: Parameterization,
    resolution: [usize; 3],
    values: Vec<f32>,
}

impl BrdfTable {
    /// Samples `brdf` (normal `+z`) at every node of a grid of `resolution`
    /// over `parameterization`.
    ///
    /// # Panics
    /// If a resolution is below 2 (a grid needs both ends of each axis).
    pub fn from_brdf<B: Brdf + ?Sized>(
        brdf: &B,
        parameterization: Parameterization,
        resolution: [usize; 3],
    ) -> BrdfTable {
        assert!(
            resolution.iter().all(|&r| r >= 2),
            "every axis needs at least 2 nodes: {resolution:?}"
        );
        let node = |i: usize, axis: usize| i as f32 / (resolution[axis] - 1) as f32;
        let mut values = Vec::with_capacity(resolution.iter().product());
        for i0 in 0..resolution[0] {
            for i1 in 0..resolution[1] {
                for i2 in 0..resolution[2] {
                    let u = [node(i0, 0), node(i1, 1), node(i2, 2)];
                    let (l, v) = parameterization.directions(u);
                    values.push(brdf.eval(Vec3::Z, l, v));
                }
            }
        }
        BrdfTable {
            parameterization,
            resolution,
            values,
        }
    }

    /// How the table indexes directions.
    pub fn parameterization(&self) -> Parameterization {
        self.parameterization
    }

    /// The number of nodes along each axis.
    pub fn resolution(&self) -> [usize; 3] {
        self.resolution
    }

    /// The node values, the last axis fastest: node `(i₀, i₁, i₂)` is at
    /// `(i₀·r₁ + i₁)·r₂ + i₂`.
    pub fn values(&self) -> &[f32] {
        &self.values
    }

    /// The table's value at coordinates `u ∈ [0, 1]³`, trilinearly
    /// interpolated between the 8 surrounding nodes (clamped at the edges).
    pub fn interpolate(&self, u: [f32; 3]) -> f32 {
        let [r0, r1, r2] = self.resolution;
        let (i0, t0) = grid_cell(u[0], r0);
        let (i1, t1) = grid_cell(u[1], r1);
        let (i2, t2) = grid_cell(u[2], r2);
        let at = |a: usize, b: usize| {
            let row = &self.values[((i0 + a) * r1 + i1 + b) * r2 + i2..][..2];
            row[0] + t2 * (row[1] - row[0])
        };
        let lerp = |a: f32, b: f32, t: f32| a + t * (b - a);
        lerp(
            lerp(at(0, 0), at(0, 1), t1),
            lerp(at(1, 0), at(1, 1), t1),
            t0,
        )
    }
}

/// The cell `i` (with `i + 1 < r`) holding coordinate `u ∈ [0, 1]` on an
/// axis of `r ≥ 2` nodes, and the position `t ∈ [0, 1]` within it.
pub(crate) fn grid_cell(u: f32, r: usize) -> (usize, f32) {
    let s = u.clamp(0.0, 1.0) * (r - 1) as f32;
    let i = (s as usize).min(r - 2);
    (i, s - i as f32)
}

impl Brdf for BrdfTable {
    fn eval(&self, normal: Vec3, to_light: Vec3, to_viewer: Vec3) -> f32 {
        self.parameterization
            .coordinates_above_horizon(normal, to_light, to_viewer)
            .map_or(0.0, |u| self.interpolate(u))
    }
}
