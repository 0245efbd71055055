//! Extra 5.5.3: the radiosity along the centre line of a floor lit by a glowing wall, exact
//! (Lambert's formula) and by wavelet radiosity in the Haar and the linear basis on the same
//! links, with the error of each.
//!
//! What to look for: the Haar solution (hierarchical radiosity) is a
//! staircase, constant on each element and jumping at each element edge,
//! and its error a sawtooth; the linear basis draws a segment per element
//! and stays close to the curve, worst on the element next to the lamp,
//! where the radiosity bends fastest.
//!
//! `cargo run --release -p radiosity --example wavelet_floor` writes
//! `out/radiosity/wavelet_floor.svg` and `out/radiosity/wavelet_floor.csv`
//! (columns `x,exact,haar,linear`).

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&radiosity::figures::wavelet_floor::FIGURE)
}
