//! An animated PNG (APNG) with the `png` crate's encoder, looping forever.
//!
//! Every frame is a whole RGB picture (no palette: the frames are exact, the still PNG's pixels;
//! no alpha: the renderer's pictures are opaque, and a quarter less to compress), shown for
//! exactly `1 / fps` s (APNG writes a delay as a fraction). The first frame is the file's
//! default image too, so a viewer that does not know APNG shows frame 1. Compression is the png
//! crate's `High`: an animation is written once and played many times (it costs a few ms a
//! frame over `Balanced` at 1080p, see the bench, for files some 10% smaller).

use std::io::Write;

use tiny_skia::Pixmap;

use super::RenderError;

fn encode_error(e: impl std::fmt::Display) -> RenderError {
    RenderError::Encode(format!("APNG: {e}"))
}

/// Writes `frames` frames of one size into an APNG as they come.
pub struct ApngWriter<W: Write> {
    writer: png::Writer<W>,
    width: u32,
    height: u32,
    /// Announced, and written so far.
    frames: u32,
    written: u32,
}

impl<W: Write> ApngWriter<W> {
    /// The header for `frames` frames of `width` x `height` at `fps` (the count is written
    /// first: `push` must then be called exactly `frames` times).
    pub fn new(out: W, width: u32, height: u32, frames: u32, fps: u32) -> Result<ApngWriter<W>, RenderError> {
        if width == 0 || height == 0 {
            return Err(RenderError::InvalidSize { width, height });
        }
        let mut encoder = png::Encoder::new(out, width, height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_compression(png::Compression::High);
        encoder.set_depth(png::BitDepth::Eight);
        // 0 plays: forever.
        encoder.set_animated(frames, 0).map_err(encode_error)?;
        encoder.set_frame_delay(1, u16::try_from(fps.max(1)).unwrap_or(u16::MAX)).map_err(encode_error)?;
        let writer = encoder.write_header().map_err(encode_error)?;
        Ok(ApngWriter { writer, width, height, frames, written: 0 })
    }

    /// Appends one frame (the writer's size; the renderer's pictures are opaque, so their
    /// premultiplied RGBA is straight RGBA, and the alpha is left out).
    pub fn push(&mut self, pixmap: &Pixmap) -> Result<(), RenderError> {
        if (pixmap.width(), pixmap.height()) != (self.width, self.height) {
            return Err(RenderError::InvalidSize { width: pixmap.width(), height: pixmap.height() });
        }
        if self.written == self.frames {
            return Err(RenderError::Encode(format!("APNG: more than the {} frames announced", self.frames)));
        }
        let rgb: Vec<u8> = pixmap.data().chunks_exact(4).flat_map(|p| [p[0], p[1], p[2]]).collect();
        self.writer.write_image_data(&rgb).map_err(encode_error)?;
        self.written += 1;
        Ok(())
    }

    /// Ends the file (an error if fewer frames came than announced).
    pub fn finish(self) -> Result<(), RenderError> {
        if self.written != self.frames {
            return Err(RenderError::Encode(format!("APNG: {} frames of the {} announced", self.written, self.frames)));
        }
        self.writer.finish().map_err(encode_error)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_announced_frames_must_all_come() {
        let mut out = Vec::new();
        let mut w = ApngWriter::new(&mut out, 3, 2, 2, 30).unwrap();
        w.push(&Pixmap::new(3, 2).unwrap()).unwrap();
        assert!(w.push(&Pixmap::new(2, 2).unwrap()).is_err(), "another size");
        assert_eq!(w.finish().unwrap_err().to_string(), "encoding failed: APNG: 1 frames of the 2 announced");
        let mut w = ApngWriter::new(Vec::new(), 3, 2, 1, 30).unwrap();
        w.push(&Pixmap::new(3, 2).unwrap()).unwrap();
        assert!(w.push(&Pixmap::new(3, 2).unwrap()).is_err(), "a frame too many");
        w.finish().unwrap();
        assert!(ApngWriter::new(Vec::new(), 0, 2, 2, 30).is_err());
    }
}
