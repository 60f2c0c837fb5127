//! Painting the sorted shapes with tiny-skia: anti-aliased strokes, fills and circles.
//!
//! tiny-skia blends in the encoded sRGB values (its default "linear" colour space means "no
//! conversion"), which is what browsers do for 2D canvases and SVG, so a snapshot, the SVG
//! and the web app agree on what a translucent colour looks like.

use tiny_skia::{Color, FillRule, LineCap, Mask, Paint, PathBuilder, Pixmap, Stroke, Transform};

use crate::display::Rgba;
use crate::draw::Shape;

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

/// Paints one shape, clipped by `mask` (the panel's).
pub(crate) fn shape(pixmap: &mut Pixmap, shape: &Shape, mask: Option<&Mask>) {
    match shape {
        Shape::Line { a, b, width, color } => line(pixmap, *a, *b, *width, *color, mask),
        Shape::Fill { polygons, color } => fill(pixmap, polygons, *color, mask),
        Shape::Circle { center, r, fill, stroke } => {
            let Some(path) = PathBuilder::from_circle(center.x as f32, center.y as f32, *r) else { return };
            if let Some(c) = fill {
                pixmap.fill_path(&path, &solid(*c), FillRule::Winding, Transform::identity(), mask);
            }
            if let Some((width, c)) = stroke {
                let stroke = Stroke { width: *width, ..Stroke::default() };
                pixmap.stroke_path(&path, &solid(*c), &stroke, Transform::identity(), mask);
            }
        }
    }
}

fn line(pixmap: &mut Pixmap, a: glam::DVec2, b: glam::DVec2, width: f32, c: Rgba, mask: Option<&Mask>) {
    let (a, b) = (a.as_vec2(), b.as_vec2());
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
