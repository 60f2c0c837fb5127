//! An animated GIF with the `gif` crate's encoder, looping forever.
//!
//! The palette: each frame gets its own (a local colour table) from
//! [`gif::Frame::from_rgba_speed`], which keeps every colour exactly when the frame has at most
//! 256 (a small flat picture: the background, the lines, the text) and otherwise quantizes with
//! NeuQuant, which gives its 256 entries to the colours that cover the most pixels: the flat
//! backgrounds and panels come out exact or within a step, the anti-aliased edges and text take
//! the rest. A palette per frame follows what each frame shows (a turning camera brings
//! different faces and lines into view), and it is deterministic: both paths are pure functions
//! of the pixels (NeuQuant has no random seed), so the same frames give the same bytes, run to
//! run, and a golden can be compared byte for byte.
//!
//! Only what changed: a pixel equal to the previous frame's is written transparent, and every
//! frame is kept under the next (disposal "keep"), so it shows the colour it had. The flat
//! backgrounds and the still parts of a view become long runs of one index, which LZW packs
//! into almost nothing, and NeuQuant's 256 entries go to what moves. NeuQuant could in principle
//! give a visible colour the transparent entry; a frame where it does is written whole instead
//! (checked pixel by pixel), so no pixel is ever lost.
//!
//! The delays: GIF counts them in hundredths of a second, so 30 frames a second (3⅓ cs) cannot
//! be written exactly. Frame k is shown from `round(100 k / fps)` cs to `round(100 (k+1) / fps)`
//! cs: delays of 3, 4, 3 cs at 30 fps, and N frames last exactly `N / fps` seconds (rounded to
//! the hundredth), so 300 frames at 30 fps play in 10 s, not the 9 s that 3 cs each would give.

use std::io::Write;

use tiny_skia::Pixmap;

use super::RenderError;

/// NeuQuant's sampling factor (1: every pixel, best and slowest; 30: fastest). 10 is the gif
/// crate's own choice for `Frame::from_rgba`: at 1080p it is a fraction of the render time.
const SPEED: i32 = 10;

/// The delay of frame `k` (from 0) at `fps`, hundredths of a second (see the module docs).
#[must_use]
pub fn delay_cs(k: u32, fps: u32) -> u16 {
    let fps = u64::from(fps.max(1));
    // round(100 k / fps), halves up, in integers.
    let at = |k: u64| (200 * k + fps) / (2 * fps);
    u16::try_from(at(u64::from(k) + 1) - at(u64::from(k))).unwrap_or(u16::MAX)
}

/// Writes frames of one size into a GIF as they come.
pub struct GifWriter<W: Write> {
    encoder: gif::Encoder<W>,
    width: u16,
    height: u16,
    fps: u32,
    count: u32,
    /// The previous frame's RGBA, to write only what changed.
    previous: Option<Vec<u8>>,
}

fn encode_error(e: impl std::fmt::Display) -> RenderError {
    RenderError::Encode(format!("GIF: {e}"))
}

impl<W: Write> GifWriter<W> {
    /// The file's header for `width` x `height` frames shown at `fps`, looping forever.
    pub fn new(out: W, width: u32, height: u32, fps: u32) -> Result<GifWriter<W>, RenderError> {
        let (Ok(w), Ok(h)) = (u16::try_from(width), u16::try_from(height)) else {
            return Err(RenderError::InvalidSize { width, height });
        };
        if w == 0 || h == 0 {
            return Err(RenderError::InvalidSize { width, height });
        }
        // No global colour table: every frame brings its own.
        let mut encoder = gif::Encoder::new(out, w, h, &[]).map_err(encode_error)?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(encode_error)?;
        Ok(GifWriter { encoder, width: w, height: h, fps, count: 0, previous: None })
    }

    /// Appends one frame (the writer's size; the renderer's pictures are opaque).
    pub fn push(&mut self, pixmap: &Pixmap) -> Result<(), RenderError> {
        if (pixmap.width(), pixmap.height()) != (u32::from(self.width), u32::from(self.height)) {
            return Err(RenderError::InvalidSize { width: pixmap.width(), height: pixmap.height() });
        }
        // Opaque pixels: premultiplied RGBA is straight RGBA.
        let current = pixmap.data();
        let mut frame = match &self.previous {
            Some(previous) => self.changes(current, previous).unwrap_or_else(|| self.whole(current)),
            None => self.whole(current),
        };
        frame.delay = delay_cs(self.count, self.fps);
        self.encoder.write_frame(&frame).map_err(encode_error)?;
        self.count += 1;
        self.previous = Some(current.to_vec());
        Ok(())
    }

    /// Every pixel of the frame.
    fn whole(&self, rgba: &[u8]) -> gif::Frame<'static> {
        gif::Frame::from_rgba_speed(self.width, self.height, &mut rgba.to_vec(), SPEED)
    }

    /// The pixels that differ from `previous`, the others transparent; `None` when the palette
    /// gave a changed pixel the transparent index (then the frame is written whole).
    fn changes(&self, rgba: &[u8], previous: &[u8]) -> Option<gif::Frame<'static>> {
        let mut pixels = rgba.to_vec();
        for (p, q) in pixels.chunks_exact_mut(4).zip(previous.chunks_exact(4)) {
            if p == q {
                p.copy_from_slice(&[0, 0, 0, 0]);
            }
        }
        let frame = gif::Frame::from_rgba_speed(self.width, self.height, &mut pixels.clone(), SPEED);
        let Some(clear) = frame.transparent else {
            // Nothing is unchanged: every pixel is its own.
            return Some(frame);
        };
        let lost = frame.buffer.iter().zip(pixels.chunks_exact(4)).any(|(i, p)| *i == clear && p[3] != 0);
        (!lost).then_some(frame)
    }

    /// The trailer written; the output back.
    pub fn finish(self) -> Result<W, RenderError> {
        self.encoder.into_inner().map_err(encode_error)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_add_up_to_the_frames_over_the_rate() {
        let at30: Vec<u16> = (0..6).map(|k| delay_cs(k, 30)).collect();
        assert_eq!(at30, [3, 4, 3, 3, 4, 3]);
        let total: u32 = (0..300).map(|k| u32::from(delay_cs(k, 30))).sum();
        assert_eq!(total, 1000, "300 frames at 30 fps are 10 s");
        assert!((0..100).all(|k| delay_cs(k, 25) == 4 && delay_cs(k, 50) == 2 && delay_cs(k, 1) == 100));
    }

    #[test]
    fn a_frame_of_another_size_or_a_huge_gif_is_an_error() {
        assert!(matches!(GifWriter::new(Vec::new(), 70000, 10, 30), Err(RenderError::InvalidSize { .. })));
        let mut w = GifWriter::new(Vec::new(), 4, 4, 30).unwrap();
        assert!(w.push(&Pixmap::new(5, 4).unwrap()).is_err());
        w.push(&Pixmap::new(4, 4).unwrap()).unwrap();
        w.push(&Pixmap::new(4, 4).unwrap()).unwrap();
        let bytes = w.finish().unwrap();
        assert_eq!(&bytes[..6], b"GIF89a");
    }
}
