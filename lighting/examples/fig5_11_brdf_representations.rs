//! Fig. 5.11 in its spirit: one BRDF stored three ways, each beside the model.
//!
//! The chapter's Fig. 5.11 is Matusik et al.'s teapot rendered from a
//! measured, tabulated BRDF. Here the "measurement" is an analytic
//! Cook-Torrance BRDF (GGX, α = 0.15, over a diffuse base), so each
//! representation of 5.1.5 can be compared with the exact answer. Every row
//! is one representation at one small budget: the model (left), the
//! representation as it fails (middle), and the same budget with the remedy
//! (right). Each sphere is lit by one light from the upper left.
//!
//! - Row 1, the data-driven BRDF (`brdf_table`), tables of 16³ = 4096
//!   values over Rusinkiewicz's angles: `θ_h` indexed uniformly, which
//!   blurs the small highlight, then by `√θ_h` as Matusik et al. do.
//! - Row 2, Kautz and McCool's separable approximation (`separable`), one
//!   term of the SVD of a 32³ table (1056 values): in the chapter's angles
//!   `(θ_i | θ_o, Δφ)`, where one product cannot hold the highlight, then in
//!   the half and difference angles `(√θ_h | θ_d, φ_d)`.
//! - Row 3, spherical harmonics of the lobe (`sh_lobe`), the GGX `D` to
//!   order 16 (17 coefficients): truncated, which rings into bright and
//!   dark circles all over the sphere, then with Hann's window: no rings, a
//!   blurrier highlight.
//!
//! The caption gives each panel's relative RMS error against the model's
//! sphere, measured by the run.
//!
//! `cargo run --release -p lighting --example fig5_11_brdf_representations`
//! writes `out/lighting/fig5_11_brdf_representations.png`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&lighting::figures::fig5_11_brdf_representations::FIGURE)
}
