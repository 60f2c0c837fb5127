//! The tiny-skia renderer: display lists to pixels, natively (snapshots, the CLI).
//!
//! One view is drawn in three steps, each in its own file:
//! 1. `primitives`: segments, triangles and points are clipped against the near plane in
//!    clip space (`clip`), projected through the view's [`Viewport`] (the one world-to-pixel
//!    mapping of the project) and sorted back to front: a 2D rasterizer has no depth buffer,
//!    so the painter's algorithm decides what covers what;
//! 2. `paint`: the sorted shapes are filled and stroked, anti-aliased, clipped to the
//!    panel by a mask;
//! 3. `text`: labels go on top, with the demo's font, never occluded.
//!
//! Sizes in display lists are CSS px; `scale` is device px per CSS px. Panel rectangles
//! and the pixmap are in device px. The output is deterministic: the same panels give
//! byte-identical pixels (tiny-skia is deterministic, and so is the sort).
//!
//! [`Viewport`]: crate::viewport::Viewport

use tiny_skia::{Mask, Pixmap, Stroke, Transform};

use crate::scene::{Panel, View};
use crate::theme::Palette;
use crate::viewport::Rect;

pub mod animated_gif;
pub mod animation;
pub mod apng;
mod clip;
mod error;
mod paint;
mod png;
mod primitives;
mod text;

#[cfg(test)]
mod demo;
#[cfg(test)]
mod tests;

pub use error::RenderError;
pub use png::{decode_png, diff_image, encode_png};

/// The panel border's width, CSS px (times the palette's line scale).
const BORDER_WIDTH: f32 = 1.0;

/// A `width` x `height` picture of `panels` in `palette` (the state's): the picture is first
/// filled with the palette's background (for any area no panel covers), then each panel in
/// order gets its view (background, geometry, labels) clipped to its rectangle and a 1 CSS px
/// border in the palette's panel border colour. The border is drawn after the view so that
/// nothing covers the frame. `scale` is device px per CSS px; rectangles are device px.
pub fn render_panels(panels: &[Panel], palette: &Palette, width: u32, height: u32, scale: f32) -> Result<Pixmap, RenderError> {
    if !(scale.is_finite() && scale > 0.0) {
        return Err(RenderError::InvalidScale(scale));
    }
    let mut pixmap = Pixmap::new(width, height).ok_or(RenderError::InvalidSize { width, height })?;
    pixmap.fill(paint::color(palette.background));
    let font = text::load_font();
    for panel in panels {
        draw_view(&mut pixmap, &panel.view, panel.rect, scale, font.as_ref());
        border(&mut pixmap, palette, panel.rect, scale);
    }
    Ok(pixmap)
}

/// The picture of `state` at `width` x `height` device px, drawn at `base_scale` device px per
/// CSS px (the size's [`scene::default_scale`] when `None`) times the state's `scale=`: what
/// `hypercam render` writes and the snapshots compare.
///
/// [`scene::default_scale`]: crate::scene::default_scale
pub fn render_state(state: &crate::state::State, width: u32, height: u32, base_scale: Option<f64>) -> Result<Pixmap, RenderError> {
    let base = base_scale.unwrap_or_else(|| crate::scene::default_scale(width, height));
    let scale = crate::scene::pixel_scale(state, base);
    let panels = crate::scene::panels(state, width, height, scale);
    render_panels(&panels, state.presentation.theme.palette(), width, height, scale as f32)
}

/// Draws `view` into `rect` (device px) of `pixmap`: its background, then its display list
/// clipped to the rectangle. Nothing is drawn for an empty or non-finite rectangle or an
/// invalid `scale`.
pub fn render_view(pixmap: &mut Pixmap, view: &View, rect: Rect, scale: f32) {
    draw_view(pixmap, view, rect, scale, text::load_font().as_ref());
}

fn draw_view(pixmap: &mut Pixmap, view: &View, rect: Rect, scale: f32, font: Option<&ab_glyph::FontRef<'_>>) {
    if !(scale.is_finite() && scale > 0.0) {
        return;
    }
    let Some(pixels) = PixelRect::of(rect, pixmap.width(), pixmap.height()) else {
        return;
    };
    let mask = pixels.mask(pixmap.width(), pixmap.height());
    if let Some(r) = pixels.to_skia() {
        let mut background = paint::solid(view.background);
        background.anti_alias = false;
        pixmap.fill_rect(r, &background, Transform::identity(), None);
    }
    let vp = view.viewport(rect);
    let items = primitives::sorted_items(&view.list, &vp, f64::from(scale));
    paint::paint_items(pixmap, &items, view.palette, scale, mask.as_ref());
    if let Some(font) = font {
        text::draw_labels(pixmap, &view.list.labels, &vp, scale, font, view.background, pixels);
        text::draw_caption(pixmap, &view.caption, view.caption_corner, rect, scale, font, view.palette, view.background, pixels);
    }
}

/// A 1 CSS px frame (times the palette's line scale) just inside the panel's pixels.
fn border(pixmap: &mut Pixmap, palette: &Palette, rect: Rect, scale: f32) {
    let Some(pixels) = PixelRect::of(rect, pixmap.width(), pixmap.height()) else {
        return;
    };
    let w = (BORDER_WIDTH * palette.line_scale * scale).min(0.5 * (pixels.x1 - pixels.x0).min(pixels.y1 - pixels.y0) as f32);
    let inset = 0.5 * w;
    let r = tiny_skia::Rect::from_ltrb(pixels.x0 as f32 + inset, pixels.y0 as f32 + inset, pixels.x1 as f32 - inset, pixels.y1 as f32 - inset);
    if let Some(path) = r.map(tiny_skia::PathBuilder::from_rect) {
        let stroke = Stroke { width: w, ..Stroke::default() };
        pixmap.stroke_path(&path, &paint::solid(palette.panel_border), &stroke, Transform::identity(), None);
    }
}

/// The pixmap pixels whose centres lie inside a rectangle: `[x0, x1) × [y0, y1)`.
///
/// Used for the background, the geometry mask and the label clip alike, so the three agree
/// to the pixel even for fractional rectangles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct PixelRect {
    pub x0: u32,
    pub y0: u32,
    pub x1: u32,
    pub y1: u32,
}

impl PixelRect {
    /// `None` when no pixel centre is inside (or the rectangle is not finite).
    #[must_use]
    pub(crate) fn of(rect: Rect, width: u32, height: u32) -> Option<PixelRect> {
        if !(rect.x.is_finite() && rect.y.is_finite() && rect.w.is_finite() && rect.h.is_finite()) {
            return None;
        }
        let span = |lo: f64, len: f64, max: u32| {
            let a = (lo - 0.5).ceil().clamp(0.0, f64::from(max));
            let b = ((lo + len - 0.5).floor() + 1.0).clamp(0.0, f64::from(max));
            (a as u32, b as u32)
        };
        let (x0, x1) = span(rect.x, rect.w, width);
        let (y0, y1) = span(rect.y, rect.h, height);
        (x0 < x1 && y0 < y1).then_some(PixelRect { x0, y0, x1, y1 })
    }

    fn to_skia(self) -> Option<tiny_skia::Rect> {
        tiny_skia::Rect::from_ltrb(self.x0 as f32, self.y0 as f32, self.x1 as f32, self.y1 as f32)
    }

    /// A mask of exactly these pixels, or `None` when they are the whole pixmap (no clip
    /// needed, and masked drawing is slower).
    fn mask(self, width: u32, height: u32) -> Option<Mask> {
        if self == (PixelRect { x0: 0, y0: 0, x1: width, y1: height }) {
            return None;
        }
        let mut mask = Mask::new(width, height)?;
        let stride = width as usize;
        let data = mask.data_mut();
        for y in self.y0..self.y1 {
            let row = y as usize * stride;
            data[row + self.x0 as usize..row + self.x1 as usize].fill(255);
        }
        Some(mask)
    }
}
