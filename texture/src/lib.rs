//! # Section 5.4: textures
//!
//! Not written yet (issue #6). This crate will hold what the section covers:
//! colour textures mapped onto parametric surfaces, f(u,v) -> T(s,t); bump
//! mapping by Blinn's method (Eqs. 5.17-5.18); texture aliasing and its
//! remedies: prefiltering, supersampling and mipmaps (Figs. 5.29-5.34); and
//! the OpenGL texturing steps of 5.4.4.
