//! # Exercise 10: intersecting a ray with a sphere, the geometric method
//!
//! The chapter asks for the geometric way of intersecting a ray with a
//! sphere: project the centre onto the ray, compare the distance from the
//! centre to the ray with the radius (which decides hit or miss early), and
//! find the hit points with Pythagoras, rather than solving the quadratic
//! equation directly.
//!
//! Not done yet: see issue #4.
