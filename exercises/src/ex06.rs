//! # Exercise 6: the principle of ray tracing
//!
//! The chapter asks for the principle of ray tracing: for every pixel a ray
//! leaves the eye through the pixel, the nearest surface it meets is found
//! and shaded, and from there further rays go towards the lights (shadows)
//! and in the mirror and refraction directions. The worked answer is meant
//! to be a minimal ray caster.
//!
//! Not done yet: see issue #4.
