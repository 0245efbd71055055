//! # Exercise 2: shading a mesh
//!
//! The chapter asks how a polygon mesh is shaded and what the three usual
//! methods trade: *flat* shading (one colour per polygon, from its face
//! normal), *Gouraud* shading (the lighting model evaluated at the vertices
//! and the colours interpolated across the polygon) and *Phong* shading (the
//! normals interpolated and the lighting model evaluated at every pixel).
//!
//! Not done yet: see issue #3.
