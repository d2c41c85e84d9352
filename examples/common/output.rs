//! What the examples write, shared by every example that writes files:
//! the output folder from the command line, and 8-bit RGB PNGs.
//!
//! Used from an example as
//!
//! ```ignore
//! #[path = "common/output.rs"]
//! mod output;
//! ```
//!
//! (from a file in `examples/common/` itself, `#[path = "output.rs"]`).
#![allow(dead_code)] // each example uses its own part

use std::error::Error;
use std::fs::{self, File};
use std::io::{self, BufWriter};
use std::path::{Path, PathBuf};

pub use png::Compression;

/// The output folder when none is given on the command line.
pub const DEFAULT_OUT_DIR: &str = "figures";

/// The folder named by the first command-line argument, or
/// [`DEFAULT_OUT_DIR`], created if it does not exist yet.
pub fn out_dir() -> io::Result<PathBuf> {
    let dir = PathBuf::from(
        std::env::args_os()
            .nth(1)
            .unwrap_or_else(|| DEFAULT_OUT_DIR.into()),
    );
    fs::create_dir_all(&dir)?;
    Ok(dir)
}

/// Writes `rgb` (8-bit red, green, blue per pixel, row by row from the top
/// left, `width × height` pixels) as a PNG at `path`, compressed at
/// `compression` (the committed figures were each written at one level,
/// and stay byte-identical only at that level).
pub fn write_png(
    path: &Path,
    width: usize,
    height: usize,
    rgb: &[u8],
    compression: Compression,
) -> Result<(), Box<dyn Error>> {
    assert_eq!(rgb.len(), 3 * width * height, "three bytes per pixel");
    let mut encoder = png::Encoder::new(
        BufWriter::new(File::create(path)?),
        width as u32,
        height as u32,
    );
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_compression(compression);
    let mut writer = encoder.write_header()?;
    writer.write_image_data(rgb)?;
    writer.finish()?;
    Ok(())
}
