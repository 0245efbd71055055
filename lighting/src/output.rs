//! Files out: where they go, how they are written, and images as PNG.
//!
//! - **Where.** Every program finds the workspace when it runs
//!   ([`workspace_root`]: the current folder or the nearest parent whose
//!   `Cargo.toml` has a `[workspace]` table) and writes under its `out/`
//!   ([`out_dir`]), or into a folder given on its command line. No path is
//!   compiled in, so a checkout that moves, or two checkouts that share one
//!   `CARGO_TARGET_DIR`, each write into their own `out/`.
//! - **How.** Every file is written whole or not at all
//!   ([`write_atomically`]: a temporary file beside it, then a rename), so a
//!   failed or interrupted run leaves the previous good file, never half of one.
//! - **Images.** Every crate renders into a [`LinearImage`] (32-bit float
//!   linear RGB, the `image` crate's `Rgb32FImage`) and writes it here. The
//!   values are encoded to sRGB only at this last step ([`crate::color`]). For
//!   comparisons with other renderers, [`write_png_linear16`] writes 16-bit
//!   linear values instead.

use crate::color::{saturate, srgb_encode};
use std::fmt;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// A linear RGB image with `f32` channels.
pub type LinearImage = image::Rgb32FImage;

/// A file or folder could not be found or written; names it.
#[derive(Debug)]
pub struct OutputError {
    /// The file or folder concerned.
    pub path: PathBuf,
    /// Why.
    pub source: io::Error,
}

impl OutputError {
    fn new(path: &Path, source: io::Error) -> OutputError {
        OutputError {
            path: path.to_owned(),
            source,
        }
    }
}

impl fmt::Display for OutputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.path.display(), self.source)
    }
}

impl std::error::Error for OutputError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.source)
    }
}

// ANCHOR: workspace_root
/// The top of the workspace that holds `start`: the nearest folder, `start`
/// itself or one of its parents, whose `Cargo.toml` has a `[workspace]` table.
///
/// Found when the program runs, never compiled in, so a checkout that moves,
/// or two checkouts sharing one `CARGO_TARGET_DIR`, each find their own.
/// `None` outside any workspace.
///
/// ```
/// use lighting::output::find_workspace_root;
/// let here = std::env::current_dir().unwrap(); // `cargo test` runs in the crate's folder
/// let root = find_workspace_root(&here).unwrap();
/// assert!(root.join("lighting").join("Cargo.toml").is_file());
/// ```
pub fn find_workspace_root(start: &Path) -> Option<PathBuf> {
    start.ancestors().find_map(|dir| {
        let manifest = std::fs::read_to_string(dir.join("Cargo.toml")).ok()?;
        let is_workspace = manifest.lines().any(|line| line.trim() == "[workspace]");
        is_workspace.then(|| dir.to_owned())
    })
}
// ANCHOR_END: workspace_root

/// The workspace that holds the current working directory ([`find_workspace_root`]).
///
/// Fails, naming the folder, when the program is started outside the
/// workspace: run it from inside the checkout, or give the program an
/// explicit output folder (`--out-dir`).
pub fn workspace_root() -> Result<PathBuf, OutputError> {
    let here = std::env::current_dir().map_err(|e| OutputError::new(Path::new("."), e))?;
    find_workspace_root(&here).ok_or_else(|| {
        OutputError::new(
            &here,
            io::Error::new(
                io::ErrorKind::NotFound,
                "not inside the workspace (no Cargo.toml with [workspace] here or above): \
                 run from the checkout, or pass --out-dir",
            ),
        )
    })
}

/// A folder of the crate `krate` of the workspace found at run time, e.g.
/// `assets_dir("raytrace")` is `<workspace>/raytrace/assets`.
pub fn assets_dir(krate: &str) -> Result<PathBuf, OutputError> {
    let dir = workspace_root()?.join(krate).join("assets");
    if dir.is_dir() {
        Ok(dir)
    } else {
        Err(OutputError::new(
            &dir,
            io::Error::new(
                io::ErrorKind::NotFound,
                "the crate's assets folder is missing",
            ),
        ))
    }
}

/// The folder `out/<section>` under the workspace found at run time, created if it is missing.
///
/// `section` may be empty for `out/` itself. Fails, naming the folder, when
/// the program runs outside the workspace or the folder cannot be created.
pub fn out_dir(section: &str) -> Result<PathBuf, OutputError> {
    let dir = workspace_root()?.join("out").join(section);
    std::fs::create_dir_all(&dir).map_err(|e| OutputError::new(&dir, e))?;
    Ok(dir)
}

// ANCHOR: write_atomically
/// Writes a file whole or not at all: into a temporary file beside `path`,
/// then renamed over it.
///
/// A rename within one folder replaces the file in one step, so a reader,
/// or a run that fails or is interrupted half-way, sees either the previous
/// file or the new one, never a half-written one. The parent folders are
/// created. If `write` fails, the temporary file is removed and `path` is
/// left as it was.
///
/// ```
/// use lighting::output::write_atomically;
/// use std::io::Write;
/// let path = std::env::temp_dir().join("lighting_doc_atomic/hello.txt");
/// write_atomically(&path, |w| w.write_all(b"hello")).unwrap();
/// // A failing writer leaves the good file in place.
/// let failed = write_atomically(&path, |w| {
///     w.write_all(b"half")?;
///     Err(std::io::Error::other("interrupted"))
/// });
/// assert!(failed.is_err());
/// assert_eq!(std::fs::read_to_string(&path).unwrap(), "hello");
/// ```
pub fn write_atomically(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> Result<(), OutputError> {
    let fail = |e| OutputError::new(path, e);
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_owned(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).map_err(fail)?;
    let name = path.file_name().ok_or_else(|| {
        fail(io::Error::new(
            io::ErrorKind::InvalidInput,
            "not a file name",
        ))
    })?;
    // A name of our own in the same folder (a rename across file systems is not atomic):
    // hidden, with the process id so two programs writing the same file do not meet.
    let mut temp_name = std::ffi::OsString::from(".");
    temp_name.push(name);
    temp_name.push(format!(".{}.tmp", std::process::id()));
    let temp = TempFile(parent.join(temp_name));
    let result = (|| {
        let mut file = io::BufWriter::new(std::fs::File::create(&temp.0)?);
        write(&mut file)?;
        file.into_inner().map_err(|e| e.into_error())?.sync_all()?;
        std::fs::rename(&temp.0, path)
    })();
    // On an error, and on a panic in `write` too, `temp` is removed as it is dropped
    // (after the rename there is nothing left to remove).
    drop(temp);
    result.map_err(fail)
}

/// The temporary file of [`write_atomically`], removed when dropped, whether
/// the write returned an error or panicked half-way.
struct TempFile(PathBuf);

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}
// ANCHOR_END: write_atomically

/// Writes `text` to `path` whole or not at all ([`write_atomically`]).
pub fn write_text(path: &Path, text: &str) -> Result<(), OutputError> {
    write_atomically(path, |w| w.write_all(text.as_bytes()))
}

/// Encodes a linear image to 8-bit sRGB: each channel clamped to `[0, 1]`, encoded, rounded ([`srgb8`]).
///
/// ```
/// use lighting::output::{to_srgb8, LinearImage};
/// let img = LinearImage::from_pixel(1, 1, image::Rgb([0.0, 0.18, 1.0]));
/// assert_eq!(to_srgb8(&img).get_pixel(0, 0).0, [0, 118, 255]);
/// ```
pub fn to_srgb8(image: &LinearImage) -> image::RgbImage {
    let raw: Vec<u8> = image.as_raw().iter().map(|&c| srgb8(c)).collect();
    image::RgbImage::from_raw(image.width(), image.height(), raw)
        .expect("one byte per channel of every pixel")
}

/// The 8-bit sRGB code of a linear value, `round(255·srgb_encode(c))`, looked up in [`srgb8_steps`].
///
/// Why a table: `srgb_encode` calls `powf`, and encoding a 640×480 image
/// called it 921,600 times, 12 % of the instructions of rendering
/// `spheres.json` (callgrind: 130 M of 1,103 M in `write_png`). The code is
/// a non-decreasing step function of `c`, so the 255 linear values at which
/// it steps up fix it, and the code of `c` is the number of steps at or
/// below it (a binary search, 8 comparisons). NaN and negative values give 0,
/// values above 1 give 255, as `srgb_encode` clamps them.
///
/// ```
/// use lighting::color::srgb_encode;
/// use lighting::output::srgb8;
/// for c in [0.0, 0.001, 0.18, 0.5, 0.999, 1.0, 7.0, -1.0] {
///     assert_eq!(srgb8(c), (srgb_encode(c) * 255.0).round() as u8);
/// }
/// ```
pub fn srgb8(c: f32) -> u8 {
    srgb8_steps().partition_point(|&step| step <= c) as u8
}

/// `steps[k − 1]`: the smallest linear value whose 8-bit sRGB code is `k` or more, `k = 1..=255`.
///
/// Found once, by bisection over the bit patterns of the floats in `[0, 1]`
/// (ordered as their values are) with `srgb_encode` itself, so the table
/// reproduces its codes exactly (tested around every step).
pub fn srgb8_steps() -> &'static [f32; 255] {
    static STEPS: std::sync::OnceLock<[f32; 255]> = std::sync::OnceLock::new();
    STEPS.get_or_init(|| {
        let code = |bits: u32| (srgb_encode(f32::from_bits(bits)) * 255.0).round() as u32;
        let mut steps = [0.0f32; 255];
        for (k, step) in steps.iter_mut().enumerate() {
            // The first bit pattern in [0, 1] whose code is above k.
            let (mut lo, mut hi) = (0u32, 1.0f32.to_bits());
            while lo < hi {
                let mid = lo + (hi - lo) / 2;
                if code(mid) > k as u32 {
                    hi = mid;
                } else {
                    lo = mid + 1;
                }
            }
            *step = f32::from_bits(lo);
        }
        steps
    })
}

/// Writes `image` as an 8-bit sRGB PNG, the format for looking at; whole or not at all.
pub fn write_png(image: &LinearImage, path: &Path) -> Result<(), OutputError> {
    write_srgb8_png(&to_srgb8(image), path)
}

/// Writes an 8-bit sRGB image as PNG, whole or not at all ([`write_atomically`]).
pub fn write_srgb8_png(image: &image::RgbImage, path: &Path) -> Result<(), OutputError> {
    use image::ImageEncoder;
    write_atomically(path, |w| {
        image::codecs::png::PngEncoder::new(w)
            .write_image(
                image.as_raw(),
                image.width(),
                image.height(),
                image::ExtendedColorType::Rgb8,
            )
            .map_err(io::Error::other)
    })
}

/// Writes `image` as a 16-bit PNG of linear values (no gamma), clamped to `[0, 1]`.
///
/// This is the format of the POV-Ray reference images: compare linear values
/// with linear values. The file carries a `gAMA` chunk of 1.0, so a viewer
/// that honours it shows the values as linear light rather than as sRGB.
pub fn write_png_linear16(image: &LinearImage, path: &Path) -> Result<(), OutputError> {
    // PNG stores 16-bit samples big-endian.
    let data: Vec<u8> = image
        .as_raw()
        .iter()
        .flat_map(|&c| ((saturate(c) * 65535.0).round() as u16).to_be_bytes())
        .collect();
    write_atomically(path, |w| {
        let mut encoder = png::Encoder::new(w, image.width(), image.height());
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Sixteen);
        encoder.set_source_gamma(png::ScaledFloat::new(1.0));
        let mut writer = encoder.write_header().map_err(io::Error::other)?;
        writer.write_image_data(&data).map_err(io::Error::other)?;
        writer.finish().map_err(io::Error::other)
    })
}

/// Places images side by side in a grid of `columns`, `gap` pixels apart on a `background`.
///
/// Used by figures that compare variants (the terms of one model, several
/// exponents). Cells are as large as the largest image.
///
/// ```
/// use lighting::output::{grid, LinearImage};
/// let a = LinearImage::new(4, 4);
/// let g = grid(&[a.clone(), a.clone(), a], 2, 1, [1.0; 3]);
/// assert_eq!((g.width(), g.height()), (9, 9));
/// ```
pub fn grid(images: &[LinearImage], columns: usize, gap: u32, background: [f32; 3]) -> LinearImage {
    let columns = columns.max(1);
    let rows = images.len().div_ceil(columns);
    let cell_w = images.iter().map(|i| i.width()).max().unwrap_or(0);
    let cell_h = images.iter().map(|i| i.height()).max().unwrap_or(0);
    let width = columns as u32 * cell_w + (columns as u32).saturating_sub(1) * gap;
    let height = rows as u32 * cell_h + (rows as u32).saturating_sub(1) * gap;
    let mut out = LinearImage::from_pixel(width, height, image::Rgb(background));
    for (k, img) in images.iter().enumerate() {
        let x0 = (k % columns) as u32 * (cell_w + gap);
        let y0 = (k / columns) as u32 * (cell_h + gap);
        for (x, y, p) in img.enumerate_pixels() {
            out.put_pixel(x0 + x, y0 + y, *p);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    /// The files left in `dir`, sorted.
    fn files_in(dir: &std::path::Path) -> Vec<String> {
        let mut names: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn an_interrupted_write_leaves_the_previous_file_intact_and_no_temporary_file() {
        let dir = std::env::temp_dir().join(format!("lighting_interrupted_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let path = dir.join("image.csv");
        super::write_text(&path, "method,param,error,seconds\ngood,1,0.5,2\n").unwrap();
        let before = std::fs::read(&path).unwrap();

        // The writer fails midway, after 64 KiB: more than the buffer, so bytes reached the disk.
        let failed = super::write_atomically(&path, |w| {
            w.write_all(&[b'x'; 65536])?;
            Err(std::io::Error::other("the disk is full"))
        });
        let e = failed.unwrap_err();
        assert!(e.to_string().contains("the disk is full"), "{e}");
        assert_eq!(std::fs::read(&path).unwrap(), before);
        assert_eq!(files_in(&dir), ["image.csv"]);

        // The writer panics midway (a bug, or an interrupted render): the same.
        let panicked = std::panic::catch_unwind(|| {
            super::write_atomically(&path, |w| {
                w.write_all(&[b'y'; 65536])?;
                panic!("interrupted");
            })
        });
        assert!(panicked.is_err());
        assert_eq!(std::fs::read(&path).unwrap(), before);
        assert_eq!(files_in(&dir), ["image.csv"]);

        // And a good write still replaces it whole.
        super::write_text(&path, "new").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
        assert_eq!(files_in(&dir), ["image.csv"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_srgb8_table_gives_srgb_encodes_codes_around_every_step_and_between() {
        use crate::color::srgb_encode;
        let exact = |c: f32| (srgb_encode(c) * 255.0).round() as u8;
        for &step in super::srgb8_steps() {
            for d in -2000i32..2000 {
                let c = f32::from_bits(step.to_bits().wrapping_add_signed(d));
                assert_eq!(super::srgb8(c), exact(c), "{c:e}");
            }
        }
        let mut rng = crate::random::SplitMix64::new(255);
        for _ in 0..200_000 {
            let c = 1.2 * rng.next_f32() - 0.1;
            assert_eq!(super::srgb8(c), exact(c), "{c:e}");
        }
        assert_eq!(
            (super::srgb8(f32::NAN), super::srgb8(f32::INFINITY)),
            (0, 255)
        );
    }

    #[test]
    // All 1.07e9 floats of [0, 1]: about 14 s in the test profile, so it runs with the rest.
    fn every_float_in_the_unit_interval_gets_srgb_encodes_code() {
        use crate::color::srgb_encode;
        let wrong = (0..=1.0f32.to_bits())
            .map(f32::from_bits)
            .filter(|&c| super::srgb8(c) != (srgb_encode(c) * 255.0).round() as u8)
            .count();
        assert_eq!(wrong, 0);
    }
}
