//! # Section 5.3: ray tracing
//!
//! Not written yet (issues #4 and #5). This crate will hold what the section
//! covers: rays and primitives (sphere, plane, triangle, mesh), ray casting,
//! Whitted's recursive `RayTrace(R, ratio, depth)` with its three exits,
//! reflection and refraction, shadow rays (Eqs. 5.15-5.16) and area lights,
//! super-, adaptive and stochastic sampling (5.3.4), the scene-file reader and
//! the `render` command, and the acceleration structures of 5.3.5: bounding
//! volumes, uniform grids traversed by 3D-DDA, BSP trees and octrees.
