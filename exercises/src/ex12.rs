//! # Exercise 12: mirrors and transparency in the framework scene
//!
//! The chapter asks to add mirror reflection and transparency to the scene
//! of the chapter's ray-tracing framework: the secondary rays in the
//! reflection direction (Exercise 7) and the refraction direction
//! (Exercise 8), weighted by the material's coefficients.
//!
//! Not done yet: see issue #4.
