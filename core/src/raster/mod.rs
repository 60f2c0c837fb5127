//! The tiny-skia renderer: display lists to pixels, natively (snapshots, the CLI).
//!
//! What is drawn, where and in which order is the shared walk's (`crate::draw`: the
//! depth-sorted shapes, the label and caption layout, the panels' clips and borders); this
//! module paints it, in two files:
//! - `paint`: the sorted shapes are filled and stroked, anti-aliased, clipped to the panel by
//!   a mask;
//! - `text`: labels go on top, the demo's font rasterized (`glyphs`: its outlines, read as
//!   ab_glyph read them), with their halos.
//!
//! The output is deterministic: the same panels give byte-identical pixels (tiny-skia is
//! deterministic, and so is the walk).

use tiny_skia::{Mask, Pixmap, Stroke, Transform};

use crate::display::Rgba;
use crate::draw::{self, Canvas, PixelRect, Shape, Text};
use crate::scene::{Card, Panel, View};
use crate::theme::Palette;
use crate::viewport::Rect;

// The CLI's animations (`render --animate`); the web app builds the raster without them.
#[cfg(feature = "animation")]
pub mod animated_gif;
#[cfg(feature = "animation")]
pub mod animation;
#[cfg(feature = "animation")]
pub mod apng;
mod glyphs;
mod paint;
mod png;
mod png_writer;
mod text;

#[cfg(test)]
mod demo;
#[cfg(test)]
mod tests;

pub use crate::draw::RenderError;

/// The base scales a picture may be drawn at, device px per CSS px: the CLI's `--scale` and
/// the page's `png({scale})` take the same (a quarter for a thumbnail, 16 for a poster).
pub const SCALES: std::ops::RangeInclusive<f64> = 0.25..=16.0;
#[cfg(feature = "png-decode")]
pub use png::decode_png;
pub use png::diff_image;
pub use png_writer::encode_png;

/// A `width` x `height` picture of `panels` in `palette` (the state's): the shared walk
/// (`crate::draw`) painted into a pixmap: the palette's background, then each panel's view
/// clipped to its rectangle, then its border. `scale` is device px per CSS px; rectangles
/// are device px.
pub fn render_panels(panels: &[Panel], palette: &Palette, width: u32, height: u32, scale: f32) -> Result<Pixmap, RenderError> {
    draw::check_scale(scale)?;
    let mut pixmap = Pixmap::new(width, height).ok_or(RenderError::InvalidSize { width, height })?;
    draw::panels(&mut Raster::new(&mut pixmap), panels, palette, width, height, scale);
    Ok(pixmap)
}

/// The picture of `state` at `width` x `height` device px, drawn at `base_scale` device px per
/// CSS px (the size's [`scene::default_scale`] when `None`) times the state's `scale=`, with its
/// exercise's `card` below the views (`exercises::card` makes it; `None` without an exercise):
/// what `hypercam render` writes and the snapshots compare.
///
/// [`scene::default_scale`]: crate::scene::default_scale
pub fn render_state(
    state: &crate::state::State,
    card: Option<&Card>,
    width: u32,
    height: u32,
    base_scale: Option<f64>,
) -> Result<Pixmap, RenderError> {
    let (panels, palette, scale) = draw::state_panels(state, card, width, height, base_scale);
    render_panels(&panels, palette, width, height, scale)
}

/// Draws `view` into `rect` (device px) of `pixmap`: its background, then its display list
/// clipped to the rectangle. Nothing is drawn for an empty or non-finite rectangle or an
/// invalid `scale`.
pub fn render_view(pixmap: &mut Pixmap, view: &View, rect: Rect, scale: f32) {
    let (width, height) = (pixmap.width(), pixmap.height());
    draw::view(&mut Raster::new(pixmap), view, rect, width, height, scale);
}

/// The pixmap backend of the walk.
struct Raster<'p> {
    pixmap: &'p mut Pixmap,
    /// `None` only if the embedded font were broken; labels are then skipped, not a panic.
    font: Option<text::Face>,
    /// The current panel's pixels and their mask (`None` for the whole pixmap).
    clip: Option<(PixelRect, Option<Mask>)>,
}

impl Raster<'_> {
    fn new(pixmap: &mut Pixmap) -> Raster<'_> {
        Raster { pixmap, font: text::load_font(), clip: None }
    }
}

impl Canvas for Raster<'_> {
    fn clear(&mut self, color: Rgba) {
        self.pixmap.fill(paint::color(color));
    }

    fn begin_panel(&mut self, pixels: PixelRect, background: Rgba) {
        let mask = pixel_mask(pixels, self.pixmap.width(), self.pixmap.height());
        if let Some(r) = tiny_skia::Rect::from_ltrb(pixels.x0 as f32, pixels.y0 as f32, pixels.x1 as f32, pixels.y1 as f32) {
            let mut paint = paint::solid(background);
            paint.anti_alias = false;
            self.pixmap.fill_rect(r, &paint, Transform::identity(), None);
        }
        self.clip = Some((pixels, mask));
    }

    fn shape(&mut self, shape: &Shape) {
        let mask = self.clip.as_ref().and_then(|(_, m)| m.as_ref());
        paint::shape(self.pixmap, shape, mask);
    }

    fn text(&mut self, t: &Text) {
        if let (Some(font), Some((pixels, _))) = (&self.font, &self.clip) {
            text::draw_text(self.pixmap, font, t, *pixels);
        }
    }

    fn end_panel(&mut self) {
        self.clip = None;
    }

    /// Drawn after the panel, unclipped.
    fn border(&mut self, [l, t, r, b]: [f32; 4], width: f32, color: Rgba) {
        if let Some(path) = tiny_skia::Rect::from_ltrb(l, t, r, b).map(tiny_skia::PathBuilder::from_rect) {
            let stroke = Stroke { width, ..Stroke::default() };
            self.pixmap.stroke_path(&path, &paint::solid(color), &stroke, Transform::identity(), None);
        }
    }
}

/// A mask of exactly `pixels`, or `None` when they are the whole pixmap (no clip needed, and
/// masked drawing is slower).
fn pixel_mask(pixels: PixelRect, width: u32, height: u32) -> Option<Mask> {
    if pixels == (PixelRect { x0: 0, y0: 0, x1: width, y1: height }) {
        return None;
    }
    let mut mask = Mask::new(width, height)?;
    let stride = width as usize;
    let data = mask.data_mut();
    for y in pixels.y0..pixels.y1 {
        let row = y as usize * stride;
        data[row + pixels.x0 as usize..row + pixels.x1 as usize].fill(255);
    }
    Some(mask)
}
