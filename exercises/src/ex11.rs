//! # Exercise 11: POV-Ray
//!
//! The chapter's exercise on POV-Ray: describing a scene in a ray tracer's
//! scene language and rendering it.
//!
//! Not done yet: see issue #4.
