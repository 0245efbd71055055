//! Times the shadow methods of section 5.3.3 on Chart 5.3.4's scene (a box and a sphere on a
//! floor, 256 × 256): the camera's pass, the z-buffer method (a shadow map rendered from the light
//! and read at every pixel, nearest and PCF) and the shadow-polygon method (the volume built and
//! counted into a stencil, z-pass and z-fail). Chart 5.3.4 sets these times against each method's
//! error; the tracer's shadow rays, the exact answer, are timed by the `render` bench.

use criterion::{Criterion, criterion_main};
use raytrace::figures::chart_shadows::{
    LIGHT, SIZE, SLOPE_SCALED, VOLUME_LENGTH, camera, light_camera, scene,
};
use shading::shadow::{Counting, Filter, ShadowMap, ShadowVolume, Silhouette, view_surfaces};
use std::hint::black_box;

fn shadows(c: &mut Criterion) {
    let (all, occluders) = scene();
    let view = view_surfaces(&all, &camera(), SIZE, SIZE);
    let mut group = c.benchmark_group("shadows");
    group.bench_function("camera pass", |b| {
        b.iter(|| black_box(view_surfaces(&all, &camera(), SIZE, SIZE)))
    });
    for (resolution, filter, name) in [
        (64, Filter::Nearest, "shadow map/64"),
        (1024, Filter::Nearest, "shadow map/1024"),
        (2048, Filter::Nearest, "shadow map/2048"),
        (64, Filter::Pcf { radius: 1 }, "shadow map pcf/64"),
        (1024, Filter::Pcf { radius: 1 }, "shadow map pcf/1024"),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                let map = ShadowMap::render(&all, &light_camera(), resolution);
                let lit: f32 = view
                    .pixels()
                    .iter()
                    .flatten()
                    .map(|p| map.lit(p.position, p.normal, SLOPE_SCALED, filter))
                    .sum();
                black_box(lit)
            })
        });
    }
    for (counting, name) in [
        (Counting::ZPass, "shadow volume/z-pass"),
        (Counting::ZFail, "shadow volume/z-fail"),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                let volume =
                    ShadowVolume::new(&occluders, LIGHT, VOLUME_LENGTH, Silhouette::WithBoundary);
                black_box(volume.stencil(&camera(), &view, counting))
            })
        });
    }
    group.finish();
}

/// `criterion_group!` writes an undocumented `pub fn`; a private module keeps
/// it out of the `missing_docs` lint.
mod groups {
    use super::shadows;
    criterion::criterion_group!(benches, shadows);
}
criterion_main!(groups::benches);
