//! The one walk of a picture, for both backends: what is drawn, where, in which order, decided
//! once; the tiny-skia raster (PNG) and the SVG writer only paint what it hands them.
//!
//! A picture of panels is, in order:
//! 1. the whole picture in the palette's background (for any area no panel covers);
//! 2. for each panel, clipped to its pixels ([`PixelRect`]): its view's background; its
//!    segments, triangles and points, clipped against the near plane (`clip`), projected
//!    through the view's [`Viewport`] (the one world-to-pixel mapping of the project) and
//!    sorted back to front (`items`: a 2D backend has no depth buffer, so the painter's
//!    algorithm decides what covers what), markers already the circles they are (`markers`);
//!    then its labels and its caption on top, never occluded, laid out by `text`;
//! 3. then the panel's border, 1 CSS px (times the palette's line scale) just inside its pixels,
//!    after the view so that nothing covers the frame.
//!
//! Sizes in display lists are CSS px; `scale` is device px per CSS px. Panel rectangles and
//! everything handed to a [`Canvas`] are device px. The walk is deterministic (the sort's key
//! is total), so each backend's output is too.
//!
//! [`Viewport`]: crate::viewport::Viewport

use crate::display::Rgba;
use crate::scene::{Card, Panel, View};
use crate::state::State;
use crate::theme::Palette;
use crate::viewport::Rect;

pub(crate) mod clip;
mod error;
pub(crate) mod items;
mod markers;
mod pixels;
pub(crate) mod text;

pub use error::RenderError;
pub(crate) use items::Shape;
pub(crate) use pixels::PixelRect;
pub(crate) use text::Text;

/// The panel border's width, CSS px (times the palette's line scale).
const BORDER_WIDTH: f32 = 1.0;

/// A backend: what the walk asks it to paint, in painting order (device px).
pub(crate) trait Canvas {
    /// Fills the whole picture.
    fn clear(&mut self, color: Rgba);
    /// Starts a panel: everything until [`Canvas::end_panel`] is clipped to `pixels`, which are
    /// first filled with `background` (crisp, not anti-aliased; nothing when transparent).
    fn begin_panel(&mut self, pixels: PixelRect, background: Rgba);
    /// One sorted shape, anti-aliased.
    fn shape(&mut self, shape: &Shape);
    /// A label or caption line: its halo, then its letters.
    fn text(&mut self, text: &Text);
    fn end_panel(&mut self);
    /// A stroked rectangle (left, top, right, bottom: the stroke's centre line), mitred corners.
    fn border(&mut self, ltrb: [f32; 4], width: f32, color: Rgba);
}

/// `Err` unless `scale` (device px per CSS px) is finite and positive.
pub(crate) fn check_scale(scale: f32) -> Result<(), RenderError> {
    if scale.is_finite() && scale > 0.0 { Ok(()) } else { Err(RenderError::InvalidScale(scale)) }
}

/// The panels of `state` (and its exercise's `card`) on a `width` x `height` picture, its
/// theme's palette and the pixel scale they are drawn at: `base_scale` device px per CSS px
/// (the size's [`scene::default_scale`] when `None`) times the state's `scale=`. Both
/// backends' `render_state` start here.
///
/// [`scene::default_scale`]: crate::scene::default_scale
#[must_use]
pub(crate) fn state_panels(
    state: &State,
    card: Option<&Card>,
    width: u32,
    height: u32,
    base_scale: Option<f64>,
) -> (Vec<Panel>, &'static Palette, f32) {
    let base = base_scale.unwrap_or_else(|| crate::scene::default_scale(width, height));
    let scale = crate::scene::pixel_scale(state, base);
    (crate::scene::panels(state, card, width, height, scale), state.presentation.theme.palette(), scale as f32)
}

/// The picture of `panels` in `palette` on a `width` x `height` canvas (the walk above).
pub(crate) fn panels(canvas: &mut impl Canvas, panels: &[Panel], palette: &Palette, width: u32, height: u32, scale: f32) {
    canvas.clear(palette.background);
    for panel in panels {
        view(canvas, &panel.view, panel.rect, width, height, scale);
        border(canvas, palette, panel.rect, width, height, scale);
    }
}

/// `view` in `rect` of a `width` x `height` canvas: its background, its display list and its
/// caption, clipped to the rectangle. Nothing is drawn for an empty or non-finite rectangle or
/// an invalid `scale`.
pub(crate) fn view(canvas: &mut impl Canvas, view: &View, rect: Rect, width: u32, height: u32, scale: f32) {
    if check_scale(scale).is_err() {
        return;
    }
    let Some(pixels) = PixelRect::of(rect, width, height) else {
        return;
    };
    canvas.begin_panel(pixels, view.background);
    let vp = view.viewport(rect);
    for item in items::sorted_items(&view.list, &vp, view.palette, f64::from(scale)) {
        canvas.shape(&item.shape);
    }
    for label in &view.list.labels {
        if let Some(t) = text::label(label, &vp, scale, view.background) {
            canvas.text(&t);
        }
    }
    for t in text::caption(&view.caption, view.caption_corner, rect, scale, view.palette, view.background) {
        canvas.text(&t);
    }
    canvas.end_panel();
}

/// The frame of a panel: 1 CSS px (times the palette's line scale) just inside its pixels, no
/// wider than half the panel.
fn border(canvas: &mut impl Canvas, palette: &Palette, rect: Rect, width: u32, height: u32, scale: f32) {
    let Some(p) = PixelRect::of(rect, width, height) else {
        return;
    };
    let w = (BORDER_WIDTH * palette.line_scale * scale).min(0.5 * (p.x1 - p.x0).min(p.y1 - p.y0) as f32);
    let inset = 0.5 * w;
    let ltrb = [p.x0 as f32 + inset, p.y0 as f32 + inset, p.x1 as f32 - inset, p.y1 as f32 - inset];
    canvas.border(ltrb, w, palette.panel_border);
}
