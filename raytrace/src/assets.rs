//! Where the crate keeps its scene files: `raytrace/assets/`.
//!
//! The figure examples load their scenes from there. They are also compiled
//! into the `exercises` crate's gallery as modules, where
//! `env!("CARGO_MANIFEST_DIR")` names the `exercises` folder, not this one;
//! [`assets_dir`] is evaluated here, in the `raytrace` crate, so it is right
//! from wherever it is called.

use std::path::{Path, PathBuf};

/// The folder of this crate's scene files (`spheres.json`, ...), an absolute path.
///
/// ```
/// let spheres = raytrace::assets::assets_dir().join("spheres.json");
/// assert!(spheres.is_file());
/// ```
pub fn assets_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets")
}
