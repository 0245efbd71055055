//! # Section 5.5: radiosity
//!
//! Radiosity computes the light that diffuse surfaces exchange with each
//! other, independently of the viewer: the scene is cut into patches, the
//! form factor F_ij says what fraction of the light leaving patch i arrives
//! at patch j, and the radiosities B solve a linear system (Eqs. 5.19-5.23).
//!
//! | module | what it holds | equations | figures (examples) |
//! |---|---|---|---|
//! | [`patch`] | patches with reflectance ρ and emission E | (5.19) | |

pub mod patch;

pub use patch::Patch;
