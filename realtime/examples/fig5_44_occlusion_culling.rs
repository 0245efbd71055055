//! Fig. 5.44: occlusion culling with potentially visible sets. A closed housing (nine
//! compartments, 36 bunnies and teapots inside) seen from outside and from inside, drawn with
//! the PVS of the eye's cell; the parts the outside view never sent; and the plan of the
//! inside view's set. Look for: (a) and (c) are the images drawn with every object sent.
//!
//! `cargo run --release -p realtime --example fig5_44_occlusion_culling` writes
//! `out/realtime/fig5_44_occlusion_culling.png`.
fn main() -> std::process::ExitCode {
    lighting::figure::run_example(&realtime::figures::fig5_44_occlusion_culling::FIGURE)
}
