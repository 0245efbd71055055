//! The error of an image against the true one: PSNR on the 8-bit sRGB images that are written.
//!
//! The image-based methods of 5.6.2 (environment maps, panoramas, view
//! interpolation) are judged by how far their picture is from the one the
//! geometry would give. The measure is the peak signal-to-noise ratio of
//! the 8-bit sRGB images, over the three channels of the pixels compared:
//!
//! `MSE = Σ (a − b)² / (3·N)`,  `PSNR = 10·log₁₀(255² / MSE)` dB,
//!
//! infinite for identical images. 30 dB is an RMS error of 8 of 255 levels,
//! 40 dB of 2.6.

/// The mean squared difference (in 8-bit levels²) of `a` and `b` over the pixels where `mask` is true (all if `None`).
///
/// The images must be the same size; `mask` has one entry per pixel, row
/// by row. `None` for an empty mask.
pub fn mean_squared_error(
    a: &image::RgbImage,
    b: &image::RgbImage,
    mask: Option<&[bool]>,
) -> Option<f64> {
    assert_eq!(a.dimensions(), b.dimensions(), "images of different sizes");
    let mut sum = 0.0f64;
    let mut n = 0usize;
    for (k, (p, q)) in a.pixels().zip(b.pixels()).enumerate() {
        if mask.is_some_and(|m| !m[k]) {
            continue;
        }
        for c in 0..3 {
            let d = p.0[c] as f64 - q.0[c] as f64;
            sum += d * d;
        }
        n += 1;
    }
    (n > 0).then(|| sum / (3 * n) as f64)
}

/// The PSNR in dB of `a` against `b` over the pixels of `mask` (all if `None`); infinite if they agree.
///
/// ```
/// use realtime::image_error::psnr;
/// let a = image::RgbImage::from_pixel(4, 4, image::Rgb([100, 100, 100]));
/// let mut b = a.clone();
/// assert_eq!(psnr(&a, &b, None), f64::INFINITY);
/// b.put_pixel(0, 0, image::Rgb([110, 110, 110])); // one pixel of 16 off by 10: MSE 100/16
/// assert!((psnr(&a, &b, None) - 10.0 * (255.0f64 * 255.0 * 16.0 / 100.0).log10()).abs() < 1e-9);
/// ```
pub fn psnr(a: &image::RgbImage, b: &image::RgbImage, mask: Option<&[bool]>) -> f64 {
    match mean_squared_error(a, b, mask) {
        Some(mse) if mse > 0.0 => 10.0 * (255.0 * 255.0 / mse).log10(),
        _ => f64::INFINITY,
    }
}
