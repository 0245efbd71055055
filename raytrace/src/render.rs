//! Rendering a whole image: every pixel through its sampler, on all cores.
//!
//! The rows of the image are shared out among threads (rayon); each pixel
//! depends only on its own coordinates (the jittered sampler seeds its
//! random numbers from them), so the image is the same, bit for bit, for any
//! number of threads. A progress bar on stderr counts the rows.

use crate::camera::ViewingTransform;
use crate::sampling::Sampler;
use crate::tracer::Tracer;
use indicatif::{ProgressBar, ProgressStyle};
use lighting::output::LinearImage;
use rayon::prelude::*;

/// The render knobs a scene file does not set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderConfig {
    /// Threads to render with; `None` = all cores (rayon's global pool).
    pub threads: Option<usize>,
    /// Show a progress bar on stderr.
    pub progress: bool,
}

impl Default for RenderConfig {
    /// All cores, no progress bar (the `render` command turns it on).
    fn default() -> Self {
        RenderConfig {
            threads: None,
            progress: false,
        }
    }
}

/// What a render produced: the image and how many primary rays it took.
#[derive(Clone, Debug)]
pub struct Rendered {
    /// Linear RGB, not clamped (the PNG writers clamp).
    pub image: LinearImage,
    /// Primary rays traced, over all pixels (secondary and shadow rays not counted).
    pub primary_rays: u64,
}

/// Renders `view.width × view.height` pixels: each pixel's rays placed by
/// `sampler`, each ray traced by `tracer` as a primary ray
/// (`ray_trace(ray, 1, 1)`).
///
/// # Panics
/// If `config.threads` is `Some(0)` or the thread pool cannot be built.
pub fn render(
    tracer: &Tracer,
    view: &ViewingTransform,
    sampler: Sampler,
    config: &RenderConfig,
) -> Rendered {
    match config.threads {
        None => render_rows(tracer, view, sampler, config.progress),
        Some(threads) => {
            assert!(threads > 0, "a render needs at least one thread");
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .expect("the thread pool can be built")
                .install(|| render_rows(tracer, view, sampler, config.progress))
        }
    }
}

/// The parallel loop over rows, in the current rayon pool.
fn render_rows(
    tracer: &Tracer,
    view: &ViewingTransform,
    sampler: Sampler,
    progress: bool,
) -> Rendered {
    let (width, height) = (view.width, view.height);
    let bar = if progress {
        ProgressBar::new(u64::from(height)).with_style(
            ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} rows")
                .expect("the template is valid")
                .progress_chars("=> "),
        )
    } else {
        ProgressBar::hidden()
    };
    let rows: Vec<(Vec<f32>, u64)> = (0..height)
        .into_par_iter()
        .map(|j| {
            let mut row = Vec::with_capacity(3 * width as usize);
            let mut rays = 0;
            for i in 0..width {
                let pixel = sampler.sample_pixel(i, j, |x, y| {
                    tracer.ray_trace(&view.primary_ray(x, y), 1.0, 1)
                });
                rays += u64::from(pixel.rays);
                row.extend_from_slice(&pixel.color.to_array());
            }
            bar.inc(1);
            (row, rays)
        })
        .collect();
    bar.finish_and_clear();
    let primary_rays = rows.iter().map(|(_, rays)| rays).sum();
    let pixels = rows.into_iter().flat_map(|(row, _)| row).collect();
    Rendered {
        image: LinearImage::from_raw(width, height, pixels).expect("one RGB triple per pixel"),
        primary_rays,
    }
}
