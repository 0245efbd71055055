//! Chart 5.5.3: wavelet radiosity, the relative L2 error of a floor's radiosity against the
//! number of links, against seconds, and against the element side under uniform refinement,
//! for the Haar basis (which is hierarchical radiosity) and the piecewise-linear basis.
//!
//! The floor is lit by a square lamp, parallel above it (top row: B smooth)
//! or standing on its edge (bottom row: the squares touch); the exact
//! radiosity comes from Lambert's formula at every point. What to look for:
//! above the ceiling lamp the linear basis reaches Haar's best error with a
//! few hundred times fewer links and far less time, and its uniform error
//! falls like h² against Haar's h; beside the wall lamp it still needs far
//! fewer links, but falls only like h, since the radiosity is not smooth
//! where the squares meet.
//!
//! `cargo run --release -p radiosity --example chart_wavelet` writes
//! `out/radiosity/chart_wavelet.svg` and `out/radiosity/chart_wavelet.csv`
//! (columns `method,param,error,seconds,links,couplings,leaves,max_jump`).

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&radiosity::figures::chart_wavelet::FIGURE)
}
