//! # Exercise 1: local versus global illumination
//!
//! The chapter asks what separates a *local* lighting model, which shades a
//! point from the lights alone (Eq. (5.13)), from a *global* one, which also
//! lets light arrive from the other surfaces of the scene (Whitted's model,
//! Eq. (5.14), and radiosity). The answer is meant to be shown, not only
//! told: the same scene rendered once with each model, and the difference of
//! the two images, which holds exactly what the local model leaves out
//! (shadows, mirror reflections, refraction, light passed on between
//! surfaces).
//!
//! Not done yet: see issue #4.
