//! # Section 5.3: ray tracing
//!
//! Ray casting sends one ray from the eye through each pixel and shades the
//! nearest surface it hits; Whitted's ray tracing follows the rays on from
//! there, to the lights (shadows), along the mirror direction (reflection)
//! and through the surface (refraction), recursively. The modules follow the
//! section in order.
//!
//! | module | what it holds | equations | figures (examples) |
//! |---|---|---|---|
//! | [`ray`] | rays P(t) = O + t·D | | |
//! | [`hit`] | the hit record and the `Intersect` trait every shape implements | | |

pub mod hit;
pub mod ray;

pub use hit::{Hit, Intersect};
pub use ray::Ray;
