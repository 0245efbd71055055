//! # Section 5.2: shading polygon meshes
//!
//! Not written yet (issue #3). This crate will hold what the section covers:
//! indexed triangle meshes (OBJ files, Newell's Bezier teapot, tessellated
//! spheres), vertex normals by averaging the face normals around a vertex
//! (Fig. 5.13a), a camera with perspective projection, back-face culling and
//! near-plane clipping, a z-buffered scan-line rasterizer that walks the edges
//! as Fig. 5.13b does and calls a per-fragment function, and the three ways of
//! shading a mesh: flat (Fig. 5.12), Gouraud (Fig. 5.14) and Phong shading
//! (Fig. 5.16), with the Mach bands they show or hide.
