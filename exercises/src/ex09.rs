//! # Exercise 9: intersecting a ray with a triangle
//!
//! The chapter asks how a ray is intersected with a triangle in two steps:
//! first with the plane of the triangle (which gives the ray parameter t and
//! the hit point), then a test of whether that point lies inside the
//! triangle.
//!
//! Not done yet: see issue #4.
