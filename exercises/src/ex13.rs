//! # Exercise 13: colour textures versus geometric textures
//!
//! The chapter asks what separates a texture that changes a surface's
//! *colour* (a colour or image texture) from one that changes its
//! *geometry*, or the appearance of it (bump mapping, which perturbs the
//! normal, and displacement mapping, which moves the surface).
//!
//! Not done yet: see issue #6.
