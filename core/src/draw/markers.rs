//! Markers as the circles they are painted as, decided once for both backends (the web app's
//! mesh, `web/src/gpu/mesh.rs`, draws the same shapes with the same constants).

use glam::DVec2;

use super::items::Shape;
use crate::display::{Marker, Rgba};
use crate::theme::Palette;

/// A disc's outline: its colour mixed this far towards black.
const DISC_OUTLINE_DARKEN: f64 = 0.35;
/// A disc's outline width, CSS px.
const DISC_OUTLINE_WIDTH: f32 = 1.0;
/// A ring's stroke width, CSS px (times the palette's line scale). Its inner fill is the
/// palette's `ring_fill`.
const RING_WIDTH: f32 = 2.5;

/// The circle of a marker of outer radius `r` device px at `center`; `scale` is device px per
/// CSS px. Both kinds are stroked inside `r`, so a marker never grows past its radius:
/// - a disc is filled and gets a thin darker outline, so that discs of light colours still read
///   on the light background;
/// - a ring is a hollow circle: a faint veil inside, a thick stroke in the colour.
#[must_use]
pub(crate) fn circle(center: DVec2, r: f32, c: Rgba, marker: Marker, palette: &Palette, scale: f32) -> Shape {
    match marker {
        Marker::Disc => {
            let w = (DISC_OUTLINE_WIDTH * scale).min(r);
            let outline = c.mix(Rgba::rgb(0, 0, 0).with_alpha(c.a), DISC_OUTLINE_DARKEN);
            Shape::Circle { center, r: r - 0.5 * w, fill: Some(c), stroke: Some((w, outline)) }
        }
        Marker::Ring => {
            let w = (RING_WIDTH * palette.line_scale * scale).min(r);
            let veil = palette.ring_fill.fade(f64::from(c.a) / 255.0);
            Shape::Circle { center, r: r - 0.5 * w, fill: Some(veil), stroke: Some((w, c)) }
        }
    }
}
