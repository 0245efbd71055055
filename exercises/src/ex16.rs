//! # Exercise 16: the principle of radiosity
//!
//! The chapter asks for the principle of the radiosity method (surfaces
//! split into patches that exchange diffuse light, the exchange weighted by
//! form factors) and for the derivation of its equations (5.19)-(5.23),
//! from the energy balance of one patch to the linear system for all of
//! them.
//!
//! Not done yet: see issue #7.
