//! Text layout: where the lines of a label or a caption go, for both backends.
//!
//! A label's `size` is the font's em in CSS px (what CSS `font-size` means), so it matches
//! the web app. Lines are vertically centred on the anchor (plus offset) by the font's
//! ascent and descent, each line aligned on its own; the baseline and the start of each
//! line are snapped to whole pixels so horizontal stems stay crisp. Glyphs follow at the
//! font's advance widths, without kerning (the font has neither a `kern` nor a `GPOS` table;
//! the SVG still asks the browser not to kern, in case it falls back to another font).
//!
//! The arithmetic is ab_glyph's, in `f32` and in its order (its `PxScale` is the
//! ascent-to-descent height, hence `em * height / units_per_em`), so the raster, which
//! outlines the glyphs as ab_glyph does (`raster::glyphs`), and the SVG, which has no font machinery, place every
//! line at the same pixel.
//!
//! A halo in the view's background colour goes behind the text, [`HALO_RADIUS`] wide at
//! [`HALO_ALPHA`]: it follows the letter shapes, so a label over a grid line keeps the line
//! visible around it (a rounded box would hide more of the picture) while the letters stay
//! readable.

use glam::DVec2;

use crate::display::{Align, Label, Rgba};
use crate::font;
use crate::scene::{Corner, caption};
use crate::theme::Palette;
use crate::viewport::{Rect, Viewport};

/// The halo's radius, CSS px.
pub(crate) const HALO_RADIUS: f32 = 1.5;
/// The halo's opacity (0 to 255) where it is fully covered, times the background's alpha.
pub(crate) const HALO_ALPHA: f32 = 200.0;
/// The largest em drawn, device px: larger labels are drawn at this size, so that an absurd
/// size cannot make a backend allocate a gigantic glyph bitmap.
const MAX_EM_PX: f32 = 1024.0;

/// A piece of text placed on the picture (device px).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Text {
    pub lines: Vec<Line>,
    /// The em, px.
    pub em: f32,
    pub color: Rgba,
    /// The halo's colour (the view's background; its alpha scales [`HALO_ALPHA`]) and radius, px.
    pub halo: Rgba,
    pub halo_radius: f32,
}

/// One line: its characters (control characters left out) and where it starts.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Line {
    pub text: String,
    /// The pen position of the first glyph, a whole pixel.
    pub x: f32,
    /// The baseline, a whole pixel.
    pub baseline: f32,
    /// Each character's pen position relative to `x`.
    pub pens: Vec<f32>,
}

/// A label of a view seen through `vp`, or `None` when it is not drawn (invisible, behind the
/// camera, not finite). `scale` is device px per CSS px, `halo` the view's background.
#[must_use]
pub(crate) fn label(label: &Label, vp: &Viewport, scale: f32, halo: Rgba) -> Option<Text> {
    let em = label.size * scale;
    let offset = DVec2::new(f64::from(label.offset[0]), f64::from(label.offset[1])) * f64::from(scale);
    if !(em.is_finite() && em > 0.0 && offset.is_finite() && label.anchor.is_finite()) || label.color.a == 0 {
        return None;
    }
    let centre = vp.project(label.anchor)?.px + offset;
    centre.is_finite().then(|| text(&label.text, em, label.align, centre, label.color, halo, scale))
}

/// The caption of a view: lines of text at one of its corners, in screen space (they say
/// what the view is and the numbers it shows, for a slide), one [`Text`] a line. The first line
/// is the title, in the palette's text colour, the others in its muted text colour.
#[must_use]
pub(crate) fn caption(lines: &[String], corner: Corner, rect: Rect, scale: f32, palette: &Palette, halo: Rgba) -> Vec<Text> {
    let em = caption::EM * scale;
    let mut out = Vec::with_capacity(lines.len());
    for (i, line) in lines.iter().enumerate() {
        let color = if i == 0 { palette.text } else { palette.text_muted };
        let centre = caption::line_anchor(corner, rect, lines.len(), i, f64::from(scale));
        out.push(text(line, em, Align::Left, centre, color, halo, scale));
    }
    out
}

/// `s` at em `em` px, vertically centred on `centre`.
fn text(s: &str, em: f32, align: Align, centre: DVec2, color: Rgba, halo: Rgba, scale: f32) -> Text {
    let em = em.min(MAX_EM_PX);
    Text { lines: layout(s, em, align, centre), em, color, halo, halo_radius: HALO_RADIUS * scale }
}

/// The lines of `s` at em size `em` px, placed around `centre`.
fn layout(s: &str, em: f32, align: Align, centre: DVec2) -> Vec<Line> {
    // The bundled font always has its metrics; were it broken, nothing would be drawn.
    let Some(m) = font::line_metrics() else { return Vec::new() };
    let height = m.ascent - m.descent;
    let px_scale = if m.units_per_em > 0.0 && height > 0.0 { em * height / m.units_per_em } else { em };
    let factor = px_scale / height;
    let (ascent, descent, line_height) = (factor * m.ascent, factor * m.descent, px_scale + factor * m.line_gap);
    let lines: Vec<&str> = s.split('\n').collect();
    // The block from the first line's ascent to the last line's descent is centred.
    let block = (ascent - descent) + (lines.len() - 1) as f32 * line_height;
    let top = centre.y as f32 - 0.5 * block;
    let mut out = Vec::with_capacity(lines.len());
    for (i, line) in lines.iter().enumerate() {
        let text: String = line.chars().filter(|c| !c.is_control()).collect();
        let mut pens = Vec::with_capacity(text.len());
        let mut pen = 0.0f32;
        for c in text.chars() {
            pens.push(pen);
            pen += factor * f32::from(font::advance_units(c));
        }
        let x = match align {
            Align::Left => centre.x as f32,
            Align::Center => centre.x as f32 - 0.5 * pen,
            Align::Right => centre.x as f32 - pen,
        }
        .round();
        let baseline = (top + ascent + i as f32 * line_height).round();
        out.push(Line { text, x, baseline, pens });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_aligns_and_centres() {
        let at = DVec2::new(100.0, 50.0);
        let width = font::text_width("Hello", 20.0) as f32;
        let [l, c, r] = [Align::Left, Align::Center, Align::Right].map(|a| layout("Hello", 20.0, a, at).remove(0));
        assert_eq!(l.x, 100.0, "left starts at the anchor");
        assert!((r.x + width - 100.0).abs() <= 0.5, "right ends at the anchor: {}", r.x);
        assert!((c.x + 0.5 * width - 100.0).abs() <= 0.5, "centre: {}", c.x);
        assert_eq!(l.pens.len(), 5);
        assert!((l.pens[4] - font::text_width("Hell", 20.0) as f32).abs() < 1e-3);
        // One line: the baseline sits about 0.35 em below the centre (capitals ~0.73 em high).
        assert!((l.baseline - 57.0).abs() <= 1.0, "{}", l.baseline);
        // Two lines: the block is centred, so the first line moves up, the second down.
        let two = layout("A\nB", 20.0, Align::Left, at);
        assert_eq!(two.len(), 2);
        assert!(two[0].baseline < l.baseline && two[1].baseline > l.baseline);
        // Controls are left out; a character the font lacks still advances (.notdef).
        let odd = layout("\u{10FFFF}\t\r", 20.0, Align::Left, DVec2::ZERO);
        assert_eq!(odd[0].text, "\u{10FFFF}");
    }
}
