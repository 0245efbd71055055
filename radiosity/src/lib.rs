//! # Section 5.5: radiosity
//!
//! Radiosity computes the light that diffuse surfaces exchange with each
//! other, independently of the viewer: the scene is cut into patches, the
//! form factor F_ij says what fraction of the light leaving patch i arrives
//! at patch j, and the radiosities B solve a linear system (Eqs. 5.19-5.23).
//!
//! | module | what it holds | equations | figures (examples) |
//! |---|---|---|---|
//! | [`patch`] | patches with reflectance ρ and emission E; patches from a triangle mesh cut to a target size | (5.19) | |
//! | [`form_factor`] | form factors F_ij: closed forms, the hemicube at the centre and k × k hemicubes over the patch, ray sampling | F_ij of (5.19) | `chart_form_factors` (Chart 5.5.1) |
//! | [`system`] | the matrix (I − P F) B = E for one channel or RGB with F stored once, printed and solved directly | (5.19)-(5.23) | `empty_cube` (Extra 5.5.1) |
//! | [`solve`] | Jacobi and Gauss-Seidel as solvers you can step, the residual on demand, `SolveError` | (5.23) | `empty_cube`, `chart_solvers` (Chart 5.5.2) |
//! | [`progressive`] | progressive refinement (shooting) with the ambient term, stepped one shot at a time | (5.23) | `empty_cube`, `chart_solvers` |
//! | [`cornell`] | the Cornell box from its measured data: patches, the light cut out of the ceiling | (5.19) | `fig5_36_cornell_box`, `fig5_38_colour_bleeding` |
//! | [`display`] | vertex radiosities averaged from the patches, Gouraud display, tone to sRGB | | `fig5_36_cornell_box`, `cornell_with_tracer` (Extra 5.5.2) |
//! | [`hierarchical`] | hierarchical radiosity: quadtrees, links by a refinement oracle, push-pull | (5.23) | `chart_solvers` |
//! | [`wavelet`] | wavelet radiosity: the same links with a basis on every node, Haar (hierarchical radiosity) or piecewise linear | (5.22) as an integral equation | `chart_wavelet` (Chart 5.5.3), `wavelet_floor` (Extra 5.5.3) |
//! | [`figures`] | every figure and chart of the section as library code, in chapter order | | all of them |

pub mod cornell;
pub mod display;
pub mod form_factor;
pub mod hierarchical;
pub mod patch;
pub mod progressive;
pub mod solve;
pub mod system;
pub mod wavelet;

pub mod figures;

pub use patch::Patch;
