//! # Exercise 3: vertex normals by averaging
//!
//! The chapter asks how a mesh that carries no normals gets one per vertex:
//! by averaging the normals of the faces that meet at the vertex. For a
//! tessellated sphere the exact normal is known (the direction from the
//! centre to the vertex), so the averaged normals can be compared with it,
//! and the error measured as the tessellation gets finer.
//!
//! Not done yet: see issue #3.
