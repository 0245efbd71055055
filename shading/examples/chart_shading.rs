//! Chart: how wrong and how fast are flat, Gouraud and Phong shading of a
//! tessellated sphere (section 5.2, Figs. 5.12, 5.14, 5.16).
//!
//! For each method and each tessellation it renders the same lit sphere and
//! measures the image error against the *exact* image of the analytic
//! sphere, against the time per frame.
//!
//! - **Meshes:** the icosphere at levels 0 to 6, 20 to 81 920 triangles,
//!   with its exact vertex normals, turned by a fixed rotation so that its
//!   symmetry axes do not line up with the view or the light.
//! - **Scene:** the unit sphere seen from (0, 0, 4), 32° field of view,
//!   256 × 256 pixels, so that the sphere covers about 64% of the image;
//!   one white directional light from the upper left front, white ambient
//!   light, and a white material `K_a = 0.1, K_d = 0.6, K_s = 0.4, n = 30`
//!   with Phong's lighting model (5.7), (5.12), so there is a highlight to lose.
//! - **Exact image:** at each pixel centre `(i + 0.5, j + 0.5)` the ray
//!   `Camera::direction_through` from the eye meets the true sphere, and
//!   the same `Scene::illuminate` lights the hit point with its true
//!   normal. The ray and the rasterizer use the same camera and the same
//!   pixel centres; the example checks that the covered pixels of the
//!   finest mesh and of the exact sphere have the same centroid to within a
//!   hundredth of a pixel (a half-pixel shift would show as 0.5; they agree
//!   exactly), and Phong shading's error inside the finest mesh, 4e-5,
//!   could not be that small if either image were shifted.
//! - **Error:** the RMSE of the linear RGB values over *all* 256² pixels and
//!   all three channels, background included, so that a silhouette that
//!   misses the true circle counts (the mesh's vertices lie on the sphere,
//!   so its outline lies inside the circle: a ring of background where the
//!   sphere should be). The RMSE over only the pixels that both the mesh and
//!   the true sphere cover, where the shading alone differs, is written
//!   beside it.
//! - **Time:** the median of 31 frames (clear and render), on all cores, in
//!   the build you run (use `--release`).
//!
//! What to look for (errors are deterministic; times were measured on a
//! shared 2-core machine under load and move by up to 2x between runs):
//!
//! - *Per frame, at the same mesh,* flat and Gouraud cost about the same
//!   (0.16 ms at 20 triangles), and Phong shading about 0.7-1.5 ms more: one
//!   evaluation of the lighting model for each of the 42 000 covered pixels.
//! - *Where only the shading differs* ("inside" series), each refinement
//!   (4x the triangles) divides flat shading's error by 2; Gouraud's by
//!   about 2 while its triangles are larger than the highlight, then by 4;
//!   Phong shading's by 3 to 4 from the start, from a far lower start:
//!   Phong at 320 triangles (0.0076) is as close as Gouraud at about 2 500
//!   (0.0131 at 1 280, 0.0035 at 5 120). Gouraud reaches errors down to
//!   about 3e-3 fastest; below about 2e-3 Phong shading does (6e-4 at 5 120
//!   triangles in 1.7-3.5 ms, where Gouraud needs 20 480 triangles and
//!   4-5 ms for 9e-4). Flat shading costs what Gouraud costs for a larger
//!   error at every mesh; where a run puts it on the Pareto front (the
//!   caption's measured sentence), it is by the timing noise between two
//!   equal costs.
//! - *Over all pixels* the polygon's outline, the same for all three
//!   methods, dominates every error below about 0.01: at 5 120 and 20 480
//!   triangles Gouraud and Phong have nearly the same all-pixel error
//!   (0.0092 / 0.0087, 0.0048 / 0.0047), so the cheaper Gouraud gets there
//!   first. Only at 81 920 triangles, when no pixel centre falls between the
//!   outline and the true circle any more, does Phong's 3e-5 pull away from
//!   Gouraud's 2e-4. Phong shading smooths the inside of the silhouette,
//!   never the silhouette itself: that takes triangles.
//! - The exact image, one ray per pixel, costs about 5 ms on one thread
//!   (printed, not charted): for one analytic sphere a ray per pixel is
//!   exact and no slower than a fine mesh.
//!
//! `cargo run --release -p shading --example chart_shading` writes
//! `out/shading/chart_shading.svg`, `out/shading/chart_shading.csv`
//! (columns `method,param,error,seconds`: `param` is the triangle count,
//! `error` the RMSE over all pixels, `seconds` per frame) and
//! `out/shading/chart_shading_inside.csv` (the same, with the RMSE over the
//! pixels both cover).
//!
//! The scene and the rendering are library code: `shading::figures::chart_shading`.

fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&shading::figures::chart_shading::FIGURE)
}
