//! Occupancy images (PNG, and PGM P2/P5 with 8- or 16-bit samples and header comments) read
//! through the `image` crate, and plain images as worlds.
//!
//! [`read_grey`] reads the header alone first and refuses an image wider or taller than
//! [`MAX_IMAGE_SIDE`] or larger than [`MAX_IMAGE_PIXELS`] before a pixel is decoded, so a header
//! claiming 100000 x 100000 pixels costs nothing. Each pixel becomes one brightness in `[0, 1]`:
//! the mean of its colour channels over the largest sample value (ROS map_server's rule for
//! colour images), alpha kept apart.
//!
//! A plain image ([`import_plain`]) is a world whose pixels darker than
//! [`ImportOptions::threshold`] are occupied, each pixel `--resolution` units wide (1 when not
//! given).

use std::io::BufReader;
use std::path::Path;

use ::image::error::ImageError;
use ::image::io::{Limits, Reader};
use ::image::{DynamicImage, ImageFormat};
use serde_json::json;

use super::{ImportOptions, Imported, MAX_IMAGE_PIXELS, MAX_IMAGE_SIDE, map_name, raster_world};
use crate::load_error::LoadError;
use crate::world::Metadata;

/// An image as brightness values, row-major, row 0 at the top.
#[derive(Debug, Clone, PartialEq)]
pub struct GreyImage {
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// Brightness in `[0, 1]` (0 black), `width * height` values.
    pub brightness: Vec<f32>,
    /// True where the pixel has an alpha channel that is not fully opaque; empty when the image
    /// has no alpha channel.
    pub translucent: Vec<bool>,
}

/// Reads the image at `path` as brightness values; errors name the file and the field
/// (`width`, `height`, `format`, `pixels`).
pub fn read_grey(path: &Path) -> Result<GreyImage, LoadError> {
    let file = path.display().to_string();
    let bad = |field: &str, message: String| LoadError::Invalid {
        file: file.clone(),
        path: field.into(),
        message,
    };
    let (width, height) = open(path)?
        .into_dimensions()
        .map_err(|e| bad(field_of(&e), e.to_string()))?;
    for (field, side) in [("width", width), ("height", height)] {
        if side > MAX_IMAGE_SIDE {
            return Err(bad(
                field,
                format!("{side} pixels is more than the limit of {MAX_IMAGE_SIDE}"),
            ));
        }
    }
    if u64::from(width) * u64::from(height) > MAX_IMAGE_PIXELS {
        let msg = format!("{width} x {height} pixels is more than the limit of {MAX_IMAGE_PIXELS}");
        return Err(bad("width", msg));
    }
    if width == 0 || height == 0 {
        return Err(bad(
            "width",
            format!("the image is {width} x {height} pixels"),
        ));
    }
    let mut reader = open(path)?;
    let mut limits = Limits::default();
    limits.max_image_width = Some(MAX_IMAGE_SIDE);
    limits.max_image_height = Some(MAX_IMAGE_SIDE);
    limits.max_alloc = Some(MAX_IMAGE_PIXELS * 8);
    reader.limits(limits);
    let img = reader
        .decode()
        .map_err(|e| bad(field_of(&e), e.to_string()))?;
    Ok(grey(img))
}

/// A reader of `path` with its format guessed from its first bytes (then its extension).
fn open(path: &Path) -> Result<Reader<BufReader<std::fs::File>>, LoadError> {
    let io = |e: std::io::Error| LoadError::io(path.display(), &e);
    let mut reader = Reader::open(path).map_err(io)?;
    if let Some(format) = path.extension().and_then(ImageFormat::from_extension) {
        reader.set_format(format);
    }
    reader.with_guessed_format().map_err(io)
}

/// The field an image error is about: the header for format errors, else the pixel data.
fn field_of(e: &ImageError) -> &'static str {
    match e {
        ImageError::Unsupported(_) => "format",
        ImageError::Limits(_) => "width",
        ImageError::Decoding(_) | ImageError::Parameter(_) => "pixels",
        ImageError::IoError(_) | ImageError::Encoding(_) => "pixels",
    }
}

/// The brightness of every pixel of `img` (the mean of its colour channels over the sample
/// maximum) and, when it has alpha, which pixels are not opaque.
fn grey(img: DynamicImage) -> GreyImage {
    let (width, height) = (img.width() as usize, img.height() as usize);
    let alpha = img.color().has_alpha();
    let colours = img.color().channel_count() as usize - usize::from(alpha);
    let (brightness, translucent) = match img {
        DynamicImage::ImageLuma8(b) => samples(b.as_raw(), colours, alpha, 255.0),
        DynamicImage::ImageLumaA8(b) => samples(b.as_raw(), colours, alpha, 255.0),
        DynamicImage::ImageRgb8(b) => samples(b.as_raw(), colours, alpha, 255.0),
        DynamicImage::ImageRgba8(b) => samples(b.as_raw(), colours, alpha, 255.0),
        DynamicImage::ImageLuma16(b) => samples(b.as_raw(), colours, alpha, 65535.0),
        DynamicImage::ImageLumaA16(b) => samples(b.as_raw(), colours, alpha, 65535.0),
        DynamicImage::ImageRgb16(b) => samples(b.as_raw(), colours, alpha, 65535.0),
        DynamicImage::ImageRgba16(b) => samples(b.as_raw(), colours, alpha, 65535.0),
        other => {
            let b = other.into_rgba16();
            samples(b.as_raw(), 3, true, 65535.0)
        }
    };
    GreyImage {
        width,
        height,
        brightness,
        translucent,
    }
}

/// Brightness and translucency of interleaved samples: `colours` colour channels then, when
/// `alpha`, one alpha channel per pixel; `max` is the largest sample value.
fn samples<T: Copy + Into<f64>>(
    raw: &[T],
    colours: usize,
    alpha: bool,
    max: f64,
) -> (Vec<f32>, Vec<bool>) {
    let stride = colours + usize::from(alpha);
    let mut brightness = Vec::with_capacity(raw.len() / stride);
    let mut translucent = Vec::with_capacity(if alpha { raw.len() / stride } else { 0 });
    for px in raw.chunks_exact(stride) {
        let sum: f64 = px[..colours].iter().map(|&v| v.into()).sum();
        brightness.push((sum / colours as f64 / max) as f32);
        if alpha {
            translucent.push(px[colours].into() < max);
        }
    }
    (brightness, translucent)
}

/// Imports a plain image: pixels darker than `opts.threshold` are occupied; each pixel is
/// `opts.resolution` units wide (1 when `None`).
pub fn import_plain(path: &Path, opts: &ImportOptions) -> Result<Imported, LoadError> {
    let file = path.display().to_string();
    let bad = |field: &str, message: String| LoadError::Invalid {
        file: file.clone(),
        path: field.into(),
        message,
    };
    if !(0.0..=1.0).contains(&opts.threshold) {
        return Err(bad(
            "--threshold",
            format!("{} is not in [0, 1]", opts.threshold),
        ));
    }
    let resolution = opts.resolution.unwrap_or(1.0);
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(bad(
            "--resolution",
            format!("{resolution} is not a positive number"),
        ));
    }
    let img = read_grey(path)?;
    let occupied: Vec<bool> = img
        .brightness
        .iter()
        .map(|&b| f64::from(b) < opts.threshold)
        .collect();
    let world = raster_world(&occupied, img.width, img.height, resolution, &file)?;
    let mut metadata = Metadata::new();
    metadata.insert("resolution".into(), json!(resolution));
    metadata.insert("threshold".into(), json!(opts.threshold));
    metadata.insert("pixels".into(), json!([img.width, img.height]));
    Ok(Imported {
        name: map_name(path),
        format: "image",
        world,
        offset: [0.0, 0.0],
        metadata,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &Path, name: &str, bytes: &[u8]) -> std::path::PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    }

    #[test]
    fn ascii_pgm_with_comments_and_16_bit_samples() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(
            dir.path(),
            "a.pgm",
            b"P2\n# a comment\n3 2\n# another\n65535\n0 65535 32768\n65535 0 0\n",
        );
        let img = read_grey(&p).unwrap();
        assert_eq!((img.width, img.height), (3, 2));
        assert_eq!(img.brightness[0], 0.0);
        assert_eq!(img.brightness[1], 1.0);
        assert!((img.brightness[2] - 0.5).abs() < 1e-4);
        assert_eq!(img.brightness[3], 1.0);
    }

    #[test]
    fn binary_pgm_8_and_16_bit() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(dir.path(), "b.pgm", b"P5 2 1 255\n\x00\xff");
        assert_eq!(read_grey(&p).unwrap().brightness, vec![0.0, 1.0]);
        let p = write(
            dir.path(),
            "c.pgm",
            b"P5\n# c\n2 1\n65535\n\x00\x00\xff\xff",
        );
        assert_eq!(read_grey(&p).unwrap().brightness, vec![0.0, 1.0]);
    }

    #[test]
    fn a_huge_header_is_refused_before_decoding() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(dir.path(), "h.pgm", b"P5\n100000 100000\n255\n\x00");
        let err = read_grey(&p).unwrap_err().to_string();
        assert!(
            err.contains("h.pgm: width: 100000 pixels is more than"),
            "{err}"
        );
    }

    #[test]
    fn a_truncated_pgm_names_its_pixels() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(dir.path(), "t.pgm", b"P5\n4 4\n255\n\x00\x00\x00");
        let err = read_grey(&p).unwrap_err().to_string();
        assert!(err.contains("t.pgm: pixels: "), "{err}");
    }

    #[test]
    fn plain_image_dark_pixels_are_obstacles() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(dir.path(), "p.pgm", b"P2 2 2 255\n0 255\n255 255\n");
        let opts = ImportOptions {
            resolution: Some(0.5),
            ..ImportOptions::default()
        };
        let imp = import_plain(&p, &opts).unwrap();
        assert_eq!((imp.world.width(), imp.world.height()), (1.0, 1.0));
        assert_eq!(imp.world.obstacles().len(), 1);
        assert_eq!(
            imp.world.obstacles()[0].bbox().0,
            crate::Point::new(0.0, 0.5)
        );
    }
}
