//! The renderers' one error type (the raster's and the SVG's: they fail for the same reasons).
//!
//! tiny-skia reports an impossible pixmap (zero or too large) as `None`, and the PNG, APNG and
//! GIF encoders report their crates' errors; all are turned into [`RenderError`] here, so that
//! callers (the CLI, the snapshot tests) handle one typed error and nothing in a renderer panics.

use std::fmt;

/// Why a picture could not be made, encoded or decoded.
#[derive(Clone, Debug, PartialEq)]
pub enum RenderError {
    /// The picture's size is zero, or too large for tiny-skia (it needs `4 * width * height`
    /// bytes addressable by `i32` rows).
    InvalidSize { width: u32, height: u32 },
    /// The pixel scale (device pixels per CSS pixel) is not a finite positive number.
    InvalidScale(f32),
    /// An encoder failed; the text starts with the format (`PNG: `, `APNG: `, `GIF: `).
    Encode(String),
    /// The bytes are not a PNG tiny-skia can read.
    Decode(String),
    /// The state's exercise cannot be posed, so its card cannot be drawn (the text names the key).
    Exercise(String),
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::InvalidSize { width, height } => {
                write!(f, "cannot make a {width}x{height} picture (zero or too large)")
            }
            RenderError::InvalidScale(s) => write!(f, "invalid pixel scale {s} (must be finite and > 0)"),
            RenderError::Encode(e) => write!(f, "encoding failed: {e}"),
            RenderError::Decode(e) => write!(f, "PNG decoding failed: {e}"),
            RenderError::Exercise(e) => write!(f, "the exercise cannot be drawn: {e}"),
        }
    }
}

impl std::error::Error for RenderError {}
