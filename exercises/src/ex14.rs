//! # Exercise 14: the principle of mipmapping
//!
//! The chapter asks for the principle of a mipmap: a pyramid of ever
//! smaller, pre-filtered copies of a texture, each half the size of the one
//! before, from which a level is chosen by the size of the pixel's footprint
//! in the texture, so that distant texture does not alias.
//!
//! Not done yet: see issue #6.
