//! The pixels a panel covers, which both backends clip to.

use crate::viewport::Rect;

/// The picture's pixels whose centres lie inside a rectangle: `[x0, x1) × [y0, y1)`.
///
/// Used for the background, the geometry clip and the label clip alike, so the three agree
/// to the pixel even for fractional rectangles, in the raster and in the SVG.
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
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixel_rect_takes_the_pixels_whose_centres_are_inside() {
        assert_eq!(PixelRect::of(Rect::new(0.0, 0.0, 10.0, 5.0), 100, 100), Some(PixelRect { x0: 0, y0: 0, x1: 10, y1: 5 }));
        assert_eq!(PixelRect::of(Rect::new(0.4, 0.6, 1.2, 2.0), 100, 100), Some(PixelRect { x0: 0, y0: 1, x1: 2, y1: 3 }));
        assert_eq!(PixelRect::of(Rect::new(-5.0, 90.0, 200.0, 50.0), 100, 100), Some(PixelRect { x0: 0, y0: 90, x1: 100, y1: 100 }));
        assert_eq!(PixelRect::of(Rect::new(0.6, 0.0, 0.2, 5.0), 100, 100), None);
        assert_eq!(PixelRect::of(Rect::new(200.0, 0.0, 10.0, 5.0), 100, 100), None);
        assert_eq!(PixelRect::of(Rect::new(0.0, 0.0, f64::INFINITY, 5.0), 100, 100), None);
    }
}
