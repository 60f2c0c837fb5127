//! Painting the sorted items with tiny-skia: anti-aliased strokes, fills and markers.
//!
//! tiny-skia blends in the encoded sRGB values (its default "linear" colour space means "no
//! conversion"), which is what browsers do for 2D canvases, so a snapshot and the web app
//! agree on what a translucent colour looks like.

use tiny_skia::{Color, FillRule, LineCap, Mask, Paint, PathBuilder, Pixmap, Stroke, Transform};

use super::primitives::{Item, Shape};
use crate::display::{Marker, Rgba};
use crate::theme::Palette;

/// A disc's outline: its colour mixed this far towards black.
const DISC_OUTLINE_DARKEN: f64 = 0.35;
/// A disc's outline width, CSS px.
const DISC_OUTLINE_WIDTH: f32 = 1.0;
/// A ring's stroke width, CSS px (times the palette's line scale). Its inner fill is the
/// palette's `ring_fill`.
const RING_WIDTH: f32 = 2.5;

/// The tiny-skia colour of an sRGB straight-alpha colour.
#[must_use]
pub(crate) fn color(c: Rgba) -> Color {
    Color::from_rgba8(c.r, c.g, c.b, c.a)
}

/// An anti-aliased solid paint.
#[must_use]
pub(crate) fn solid(c: Rgba) -> Paint<'static> {
    let mut paint = Paint { anti_alias: true, ..Paint::default() };
    paint.set_color(color(c));
    paint
}

/// Paints `items` in order, rings as `palette` has them; `scale` is device px per CSS px (for
/// marker outlines), `mask` the panel's clip.
pub(crate) fn paint_items(pixmap: &mut Pixmap, items: &[Item], palette: &Palette, scale: f32, mask: Option<&Mask>) {
    for item in items {
        match &item.shape {
            Shape::Line { a, b, width, color } => line(pixmap, *a, *b, *width, *color, mask),
            Shape::Fill { polygons, color } => fill(pixmap, polygons, *color, mask),
            Shape::Marker { center, radius, color, marker } => {
                let (x, y) = (center.x as f32, center.y as f32);
                match marker {
                    Marker::Disc => disc(pixmap, x, y, *radius, *color, scale, mask),
                    Marker::Ring => ring(pixmap, x, y, *radius, *color, palette, scale, mask),
                }
            }
        }
    }
}

fn line(pixmap: &mut Pixmap, a: glam::DVec2, b: glam::DVec2, width: f32, c: Rgba, mask: Option<&Mask>) {
    let (a, b) = (a.as_vec2(), b.as_vec2());
    // A zero-length stroke has no direction for its caps: draw the round dot it stands for.
    if a.distance(b) < 1e-3 {
        circle_fill(pixmap, a.x, a.y, 0.5 * width, c, mask);
        return;
    }
    let mut pb = PathBuilder::new();
    pb.move_to(a.x, a.y);
    pb.line_to(b.x, b.y);
    let Some(path) = pb.finish() else { return };
    let stroke = Stroke { width, line_cap: LineCap::Round, ..Stroke::default() };
    pixmap.stroke_path(&path, &solid(c), &stroke, Transform::identity(), mask);
}

fn fill(pixmap: &mut Pixmap, polygons: &[Vec<glam::DVec2>], c: Rgba, mask: Option<&Mask>) {
    let mut pb = PathBuilder::new();
    for polygon in polygons {
        let Some((first, rest)) = polygon.split_first() else { continue };
        pb.move_to(first.x as f32, first.y as f32);
        for p in rest {
            pb.line_to(p.x as f32, p.y as f32);
        }
        pb.close();
    }
    // `None` for an empty or degenerate path (a triangle seen edge-on): nothing to draw.
    let Some(path) = pb.finish() else { return };
    pixmap.fill_path(&path, &solid(c), FillRule::Winding, Transform::identity(), mask);
}

fn circle_fill(pixmap: &mut Pixmap, x: f32, y: f32, r: f32, c: Rgba, mask: Option<&Mask>) {
    if let Some(path) = PathBuilder::from_circle(x, y, r) {
        pixmap.fill_path(&path, &solid(c), FillRule::Winding, Transform::identity(), mask);
    }
}

fn circle_stroke(pixmap: &mut Pixmap, x: f32, y: f32, r: f32, width: f32, c: Rgba, mask: Option<&Mask>) {
    if let Some(path) = PathBuilder::from_circle(x, y, r) {
        let stroke = Stroke { width, ..Stroke::default() };
        pixmap.stroke_path(&path, &solid(c), &stroke, Transform::identity(), mask);
    }
}

/// A filled disc of outer radius `r` with a thin darker outline (inside `r`), so that discs
/// of light colours still read on the light background.
fn disc(pixmap: &mut Pixmap, x: f32, y: f32, r: f32, c: Rgba, scale: f32, mask: Option<&Mask>) {
    let w = (DISC_OUTLINE_WIDTH * scale).min(r);
    circle_fill(pixmap, x, y, r - 0.5 * w, c, mask);
    let outline = c.mix(Rgba::rgb(0, 0, 0).with_alpha(c.a), DISC_OUTLINE_DARKEN);
    circle_stroke(pixmap, x, y, r - 0.5 * w, w, outline, mask);
}

/// A hollow circle of outer radius `r`: a faint veil inside, a thick stroke in the colour.
#[allow(clippy::too_many_arguments)]
fn ring(pixmap: &mut Pixmap, x: f32, y: f32, r: f32, c: Rgba, palette: &Palette, scale: f32, mask: Option<&Mask>) {
    let w = (RING_WIDTH * palette.line_scale * scale).min(r);
    circle_fill(pixmap, x, y, r - 0.5 * w, palette.ring_fill.fade(f64::from(c.a) / 255.0), mask);
    circle_stroke(pixmap, x, y, r - 0.5 * w, w, c, mask);
}
