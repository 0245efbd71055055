//! scratch
use raytrace::render::RenderConfig;
use raytrace::scene::Scene;
use raytrace::ray_tree::{RayNode, RayKind};
fn path(n: &RayNode, out: &mut String) {
    if let Some(h) = n.hit { out.push_str(&format!("{:?}:o{} ", n.kind, h.object)); } else if n.kind != RayKind::Shadow { out.push_str(&format!("{:?}:miss ", n.kind)); }
    for c in &n.children { if c.kind != RayKind::Shadow { path(c, out); } else if c.hit.is_some() { out.push_str("S"); } }
}
#[test]
fn scratch() {
    let scene = Scene::load(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/spheres.json")).unwrap();
    let ours = scene.render(&RenderConfig::default()).image;
    let reference = image::open(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference/spheres.png")).unwrap().to_rgb16();
    for ((x, y, p), q) in ours.enumerate_pixels().zip(reference.pixels()) {
        let mut worst = 0.0f64;
        for c in 0..3 { let a = p.0[c].clamp(0.0,1.0) as f64; let b = q.0[c] as f64/65535.0; worst = worst.max((a-b).abs()); }
        if worst > 1.0/255.0 { let t = scene.pixel_ray_tree(x, y).unwrap(); let mut s = String::new(); path(&t, &mut s); println!("({x},{y}) {worst:.3} {s}"); }
    }
}
