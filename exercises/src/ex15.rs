//! # Exercise 15: the steps of texturing in OpenGL
//!
//! The chapter asks for the steps by which OpenGL applies a texture: create
//! and bind a texture object, load the image, set the wrap and filter
//! modes, give texture coordinates with the vertices, and enable texturing
//! when drawing.
//!
//! Not done yet: see issue #6.
