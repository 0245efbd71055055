//! # Exercise 5: Table 5.1, three shading methods by three lighting models
//!
//! The chapter asks to fill in Table 5.1: a sphere shaded with each of the
//! three shading methods (flat, Gouraud, Phong) under each of three lighting
//! models, nine images in all, and what each combination keeps or loses
//! (for example the highlight that Gouraud shading can miss).
//!
//! Not done yet: see issue #3.
