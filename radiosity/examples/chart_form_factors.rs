//! Chart 5.5.1: form factors, speed against accuracy (Section 5.5.1, Fig. 5.37).
//!
//! Every configuration has a closed form (`crate::form_factor::analytic`,
//! from `shared/bench/radiosity.md`), and each estimator is run at several
//! costs against it:
//!
//! - `parallel_squares_c`: directly opposed unit squares at distance c =
//!   0.1, 0.5, 1, 2, 10 (Howell C-11);
//! - `perpendicular_WxH`: rectangles with a common edge of length 1, from
//!   the side of width w to the side of height h (C-14), 1x1, 1x2, 2x1;
//! - `disks_h`: coaxial disks of radius 1 at distance h = 0.5, 1, 3 (C-41);
//! - `point_disk_h`: a differential element to a coaxial disk of radius 1
//!   at height h = 0.5, 1, 2;
//! - `point_square_1`: a differential element to a centred unit square at
//!   height 1 (Lambert's formula).
//!
//! Methods: `analytic` (error 0; its time is the formula's); `hemicube`,
//! the chapter's hemicube at the patch centre, N = 8 ... 256; `hemicube_k<k>`,
//! k × k hemicubes placed over the source patch with their delta form factors
//! averaged (`Hemicube::patch_row_k`), k = 2, 4, 8, 16, at the same N (the
//! CSV's `param` is N; only for the area-to-area pairs, since from a point
//! there is nothing to average); `rays` (cosine-distributed rays from
//! stratified points, the nearest hit by a BVH) at 125 ... 512 000 rays
//! (×8 each step); and `point_pairs` (stratified point pairs with a shadow
//! ray each) at the same counts, only for the pairs where it is safe: not
//! for the perpendicular rectangles, which share an edge (the estimator's
//! 1/r² has infinite variance there), and not from a point. The disks are
//! regular polygons of `DISK_SIDES` sides for the hemicubes and the rays:
//! an inscribed 256-gon lacks `1 − sin(2π/n)·n/(2π)` ≈ 1.0e-4 of the disk's
//! area, so those rows carry a bias of about 1e-4 relative that the closed
//! form does not have.
//!
//! What to look for: the centre hemicube converges like 1/N² for the
//! points, but to the wrong value (the centre's) for the area pairs:
//! however fine the hemicube, its error stays at the error of taking the
//! centre for the whole patch (the `hemicube` curves of the first file fall
//! flat), and for small distant patches (squares 10 apart) it jumps with the
//! way the patch falls between pixel centres. The hemicubes over the patch
//! converge to the closed form as k and N grow, for k² times the cost; their
//! points also see a distant patch from k² positions against the pixel
//! grid, which averages away the centre hemicube's jumps. The rays' error
//! falls like 1/√rays (a little faster, stratified) for every
//! configuration. The point pairs are much better than the rays for
//! patches far apart (the integrand is almost constant there) but erratic
//! for near ones (0.1 apart). The counts are not squares on purpose: from
//! a point, `k²` rays hit a disk *exactly* whenever `F·k` is whole, because
//! the stratified `s = sin²θ` of the cosine sampling puts exactly `F·k` of
//! the `k` rows inside the disk; a lucky zero that says nothing about the
//! method.
//!
//! `cargo run --release -p radiosity --example chart_form_factors` writes
//! into `out/radiosity/`: `chart_form_factors.csv` (columns
//! `config,method,param,value,error,seconds`: the estimate, its error
//! relative to the closed form, and the seconds one estimate takes on one
//! thread for the rays, with the rasterizer's threads for the hemicubes),
//! and four charts of legible size: `chart_form_factors_hemicube.svg`
//! (relative error against N for the centre hemicube and the hemicubes over
//! the patch, four configurations), then relative error against seconds per
//! estimate for every method, `chart_form_factors_parallel.svg` (the
//! parallel squares), `chart_form_factors_perpendicular_disks.svg` and
//! `chart_form_factors_points.svg`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&radiosity::figures::chart_form_factors::FIGURE)
}
