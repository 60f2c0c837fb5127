//! An animation's frames (see [`crate::animate`]) drawn and written: an animated GIF, an APNG,
//! or a folder of numbered PNGs. Each frame is drawn by [`super::render_state`], the still
//! picture's one path, so a frame is the picture `hypercam render` makes of its state: in the
//! folder byte for byte (the same PNG encoder), in the APNG pixel for pixel, in the GIF up to
//! its palette.

use std::io::{BufWriter, Write};
use std::path::Path;

use tiny_skia::Pixmap;

use super::RenderError;
use super::animated_gif::GifWriter;
use super::apng::ApngWriter;
use crate::state::State;

/// What `-o` names for an animation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `NAME.gif`.
    Gif,
    /// `NAME.png`: an APNG.
    Apng,
    /// `DIR/` (or an existing folder): `frame-0001.png`, `frame-0002.png`, ….
    Frames,
}

impl Kind {
    /// The kind `out` names: a path ending in `/` or an existing folder is a folder of frames,
    /// else its extension decides. The error is the CLI's message.
    pub fn of(out: &str) -> Result<Kind, String> {
        if out.ends_with('/') || out.ends_with(std::path::MAIN_SEPARATOR) || Path::new(out).is_dir() {
            return Ok(Kind::Frames);
        }
        let extension = Path::new(out).extension().and_then(|e| e.to_str()).unwrap_or("");
        if extension.eq_ignore_ascii_case("gif") {
            Ok(Kind::Gif)
        } else if extension.eq_ignore_ascii_case("png") {
            Ok(Kind::Apng)
        } else {
            let named = if extension.is_empty() { "no extension".to_owned() } else { format!("'.{extension}'") };
            Err(format!("-o {out}: cannot write {named} as an animation: write NAME.gif, NAME.png (APNG) or a folder DIR/"))
        }
    }
}

/// The name of frame `k` (from 0) in a folder: four digits from 1, so that the names sort (there
/// are at most 1000 frames) and `ffmpeg -i DIR/frame-%04d.png` reads them.
#[must_use]
pub fn frame_name(k: usize) -> String {
    format!("frame-{:04}.png", k + 1)
}

/// Why an animation was not written: a frame could not be drawn or encoded, or a file not written.
#[derive(Clone, Debug, PartialEq)]
pub enum WriteError {
    Render(RenderError),
    Io { path: String, error: String },
}

impl std::fmt::Display for WriteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            WriteError::Render(e) => write!(f, "{e}"),
            WriteError::Io { path, error } => write!(f, "cannot write {path}: {error}"),
        }
    }
}

impl std::error::Error for WriteError {}

impl From<RenderError> for WriteError {
    fn from(e: RenderError) -> WriteError {
        WriteError::Render(e)
    }
}

/// The picture of one frame: exactly the still's, its exercise's card included.
fn draw(state: &State, width: u32, height: u32, scale: Option<f64>) -> Result<Pixmap, RenderError> {
    let card = crate::exercises::card::of(state).map_err(RenderError::Exercise)?;
    super::render_state(state, card.as_ref(), width, height, scale)
}

/// The GIF of `frames` at `fps` (see [`super::animated_gif`]).
pub fn gif(frames: &[State], width: u32, height: u32, scale: Option<f64>, fps: u32) -> Result<Vec<u8>, RenderError> {
    gif_into(Vec::new(), frames, width, height, scale, fps)
}

/// The GIF into `out`, a frame at a time (a 1000-frame 4K animation is never all in memory).
fn gif_into<W: Write>(out: W, frames: &[State], width: u32, height: u32, scale: Option<f64>, fps: u32) -> Result<W, RenderError> {
    let mut out = GifWriter::new(out, width, height, fps)?;
    for state in frames {
        out.push(&draw(state, width, height, scale)?)?;
    }
    out.finish()
}

/// The APNG of `frames` at `fps` (see [`super::apng`]).
pub fn apng(frames: &[State], width: u32, height: u32, scale: Option<f64>, fps: u32) -> Result<Vec<u8>, RenderError> {
    let mut bytes = Vec::new();
    apng_into(&mut bytes, frames, width, height, scale, fps)?;
    Ok(bytes)
}

/// The APNG into `out`, a frame at a time.
fn apng_into<W: Write>(out: W, frames: &[State], width: u32, height: u32, scale: Option<f64>, fps: u32) -> Result<(), RenderError> {
    let count = u32::try_from(frames.len()).map_err(|_| RenderError::Encode("APNG: too many frames".to_owned()))?;
    let mut out = ApngWriter::new(out, width, height, count, fps)?;
    for state in frames {
        out.push(&draw(state, width, height, scale)?)?;
    }
    out.finish()
}

/// Writes the animation of `frames` to `out` as `kind`: a file, or the folder (made if need be)
/// with one PNG a frame ([`frame_name`]), each the bytes `hypercam render` writes for it.
/// `fps` is the GIF's and APNG's rate (a folder of frames has none).
pub fn write(frames: &[State], kind: Kind, out: &str, width: u32, height: u32, scale: Option<f64>, fps: u32) -> Result<(), WriteError> {
    let io = |path: &Path, e: std::io::Error| WriteError::Io { path: path.display().to_string(), error: e.to_string() };
    let file = Path::new(out);
    match kind {
        Kind::Gif => {
            let mut created = BufWriter::new(std::fs::File::create(file).map_err(|e| io(file, e))?);
            gif_into(&mut created, frames, width, height, scale, fps)?;
            created.flush().map_err(|e| io(file, e))
        }
        Kind::Apng => {
            let mut created = BufWriter::new(std::fs::File::create(file).map_err(|e| io(file, e))?);
            apng_into(&mut created, frames, width, height, scale, fps)?;
            created.flush().map_err(|e| io(file, e))
        }
        Kind::Frames => {
            std::fs::create_dir_all(file).map_err(|e| io(file, e))?;
            for (k, state) in frames.iter().enumerate() {
                let path = file.join(frame_name(k));
                let png = super::encode_png(&draw(state, width, height, scale)?);
                std::fs::write(&path, png).map_err(|e| io(&path, e))?;
            }
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_output_names_its_kind() {
        assert_eq!(Kind::of("out.gif"), Ok(Kind::Gif));
        assert_eq!(Kind::of("a/b/OUT.GIF"), Ok(Kind::Gif));
        assert_eq!(Kind::of("out.png"), Ok(Kind::Apng));
        assert_eq!(Kind::of("frames/"), Ok(Kind::Frames));
        assert_eq!(Kind::of(&std::env::temp_dir().display().to_string()), Ok(Kind::Frames), "an existing folder");
        assert_eq!(
            Kind::of("out.svg").unwrap_err(),
            "-o out.svg: cannot write '.svg' as an animation: write NAME.gif, NAME.png (APNG) or a folder DIR/"
        );
        assert!(Kind::of("out").unwrap_err().contains("cannot write no extension"));
        assert_eq!((frame_name(0), frame_name(999)), ("frame-0001.png".to_owned(), "frame-1000.png".to_owned()));
    }
}
