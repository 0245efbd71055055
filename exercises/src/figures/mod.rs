//! The figures of the chapter's exercises (Figs. 5.52-5.54), drawn from the exercises' own answers.
//!
//! Each module draws the vectors its exercise's function returns, so the
//! figure is the answer at work: `ex07::reflect` for Fig. 5.52,
//! `ex08::refract` for Fig. 5.53, `ex10::ray_sphere` for Fig. 5.54.

use lighting::figure::Figure;

pub mod fig5_52_reflection;
pub mod fig5_53_refraction;
pub mod fig5_54_ray_sphere;

/// Every figure of the exercises, in chapter order.
pub const ALL: &[Figure] = &[
    fig5_52_reflection::FIGURE,
    fig5_53_refraction::FIGURE,
    fig5_54_ray_sphere::FIGURE,
];

/// The crate's examples that are tools rather than figures (none).
pub const TOOLS: &[&str] = &[];
