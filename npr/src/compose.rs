//! A style of our own, composed from the section's parts (exercise 20): shadow-hatched technical illustration.
//!
//! Nothing here is new; it is the parts put together differently, which is
//! the point of exercise 20 (non-photorealistic rendering is not limited to
//! the styles that have names). Gooch's cool-to-warm tone shows the shape
//! ([`crate::gooch`]); the *cast* shadows, which Gooch's tone and the
//! rasterizer know nothing about, are found by the ray tracer of section 5.3
//! (a shadow ray from each pixel's surface point towards the light,
//! [`raytrace::tracer::World::any_hit`], the same test Whitted's tracer makes)
//! and drawn as cross-hatching from the tonal art map ([`crate::tam`]); the
//! object-space lines ([`crate::lines`]) go over it in ink. A realistic
//! computation (shadow rays) serves a drawing.

use crate::gbuffer::GBuffer;
use crate::gooch::Gooch;
use crate::lines::{LineDrawing, ObjectSpaceLines};
use crate::photoreal::world;
use crate::scene::Scene;
use crate::strokes::InkImage;
use crate::tam::TonalArtMap;
use lighting::Color;
use lighting::output::LinearImage;
use raytrace::Ray;

/// The hatching tone drawn in a cast shadow.
pub const SHADOW_TONE: f32 = 0.6;

/// Which pixels of `gbuffer` see a point in a cast shadow: a shadow ray towards the light hits something.
///
/// The ray starts a little off the surface (`10⁻³` of the scene's size along
/// the normal) so it does not hit the surface it leaves; a surface turned
/// away from the light is not counted (its own shading says it is dark).
pub fn cast_shadows(scene: &Scene, gbuffer: &GBuffer) -> Vec<bool> {
    let world = world(scene);
    let offset = 1e-3 * scene.camera.look_from.distance(scene.camera.look_at);
    gbuffer
        .surfels()
        .iter()
        .map(|s| {
            s.is_some_and(|s| {
                s.normal.dot(scene.to_light) > 0.0
                    && world.any_hit(
                        &Ray::new(s.position + offset * s.normal, scene.to_light),
                        0.0,
                        f32::INFINITY,
                    )
            })
        })
        .collect()
}

/// The hatching ink of the cast shadows alone: [`SHADOW_TONE`] from `tam` where [`cast_shadows`] says so, 0 elsewhere.
pub fn shadow_hatching(scene: &Scene, gbuffer: &GBuffer, tam: &TonalArtMap) -> InkImage {
    let shadows = cast_shadows(scene, gbuffer);
    let width = gbuffer.width();
    InkImage::from_fn(width, gbuffer.height(), |x, y| {
        let i = y as usize * width as usize + x as usize;
        match gbuffer.surfel(x, y) {
            Some(s) if shadows[i] => {
                let st = s.uv * scene.objects[s.object as usize].hatch_repeat;
                tam.ink(SHADOW_TONE, st, 1.0)
            }
            _ => 0.0,
        }
    })
}

/// Shadow-hatched technical illustration: Gooch's tone, the tracer's cast shadows hatched, ink lines.
pub fn shadow_hatched_illustration(
    scene: &Scene,
    gbuffer: &GBuffer,
    tam: &TonalArtMap,
    lines: &ObjectSpaceLines,
) -> LinearImage {
    let mut image = Gooch::default().render(scene, gbuffer);
    shadow_hatching(scene, gbuffer, tam).over(&mut image, Color::new(0.1, 0.1, 0.25));
    lines.draw(scene, gbuffer).over(&mut image, Color::ZERO);
    image
}
