//! Labels: the demo's own font rasterized with ab_glyph and blended into the pixmap.
//!
//! A label's `size` is the font's em in CSS px (what CSS `font-size` means), so it matches
//! the web app; ab_glyph's [`PxScale`] is the ascent-to-descent height instead, hence the
//! conversion by `height / units_per_em`. Lines are vertically centred on the anchor (plus
//! offset) by the font's ascent and descent, each line aligned on its own; the baseline and
//! the start of each line are snapped to whole pixels so horizontal stems stay crisp.
//!
//! A halo in the view's background colour goes behind the text: the glyph coverage dilated
//! by [`HALO_RADIUS`] with a soft edge, at [`HALO_ALPHA`]. It follows the letter shapes, so
//! a label over a grid line keeps the line visible around it (a rounded box would hide
//! more of the picture) while the letters stay readable. Labels are drawn last, on top of
//! everything, clipped to the panel.

use ab_glyph::{Font, FontRef, GlyphId, OutlinedGlyph, PxScale, ScaleFont, point};
use glam::DVec2;
use tiny_skia::{Pixmap, PremultipliedColorU8};

use super::PixelRect;
use crate::display::{Align, Label, Rgba};
use crate::font;
use crate::scene::{Corner, caption};
use crate::viewport::Viewport;

/// The halo's radius, CSS px.
const HALO_RADIUS: f32 = 1.5;
/// The halo's opacity (0 to 255) where it is fully covered.
const HALO_ALPHA: f32 = 200.0;
/// The largest em drawn, device px: larger labels are drawn at this size, so that an absurd
/// size cannot make ab_glyph allocate a gigantic glyph bitmap.
const MAX_EM_PX: f32 = 1024.0;

/// The demo's font, parsed (cheap: ab_glyph reads the tables lazily). `None` only if the
/// embedded font were broken; labels are then skipped rather than panicking.
#[must_use]
pub(crate) fn load_font() -> Option<FontRef<'static>> {
    FontRef::try_from_slice(font::SANS).ok()
}

/// Draws every label of a view. `scale` is device px per CSS px, `halo` the view's
/// background, `clip` the panel's pixels.
pub(crate) fn draw_labels(pixmap: &mut Pixmap, labels: &[Label], vp: &Viewport, scale: f32, font: &FontRef<'_>, halo: Rgba, clip: PixelRect) {
    for label in labels {
        let em = label.size * scale;
        let offset = DVec2::new(f64::from(label.offset[0]), f64::from(label.offset[1])) * f64::from(scale);
        if !(em.is_finite() && em > 0.0 && offset.is_finite() && label.anchor.is_finite()) || label.color.a == 0 {
            continue;
        }
        let Some(anchor) = vp.project(label.anchor) else { continue };
        let centre = anchor.px + offset;
        if !centre.is_finite() {
            continue;
        }
        draw_text(pixmap, font, &label.text, em, label.align, centre, label.color, halo, scale, clip);
    }
}

/// The caption of a view: lines of text at one of its corners, in screen space (they say
/// what the view is and the numbers it shows, for a slide). The first line is the title, in
/// the palette's text colour, the others in its muted text colour.
#[allow(clippy::too_many_arguments)]
pub(crate) fn draw_caption(
    pixmap: &mut Pixmap,
    lines: &[String],
    corner: Corner,
    rect: crate::viewport::Rect,
    scale: f32,
    font: &FontRef<'_>,
    palette: &crate::theme::Palette,
    halo: Rgba,
    clip: PixelRect,
) {
    let em = caption::EM * scale;
    for (i, text) in lines.iter().enumerate() {
        let color = if i == 0 { palette.text } else { palette.text_muted };
        let centre = caption::line_anchor(corner, rect, lines.len(), i, f64::from(scale));
        draw_text(pixmap, font, text, em, Align::Left, centre, color, halo, scale, clip);
    }
}

/// One piece of text centred (vertically) on `centre`, with its halo.
#[allow(clippy::too_many_arguments)]
fn draw_text(
    pixmap: &mut Pixmap,
    font: &FontRef<'_>,
    text: &str,
    em: f32,
    align: Align,
    centre: DVec2,
    color: Rgba,
    halo: Rgba,
    scale: f32,
    clip: PixelRect,
) {
    let glyphs = layout(font, text, em.min(MAX_EM_PX), align, centre);
    if let Some(cov) = Coverage::of(&glyphs, HALO_RADIUS * scale, clip) {
        cov.blend_halo(pixmap, halo, HALO_RADIUS * scale);
        cov.blend(pixmap, color);
    }
}

/// The outlined glyphs of `text` at em size `em` px, placed around `centre`.
fn layout(font: &FontRef<'_>, text: &str, em: f32, align: Align, centre: DVec2) -> Vec<OutlinedGlyph> {
    let height = font.height_unscaled();
    let px_scale = match font.units_per_em() {
        Some(upem) if upem > 0.0 && height > 0.0 => PxScale::from(em * height / upem),
        _ => PxScale::from(em),
    };
    let sf = font.as_scaled(px_scale);
    let (ascent, descent, line_height) = (sf.ascent(), sf.descent(), sf.height() + sf.line_gap());
    let lines: Vec<&str> = text.split('\n').collect();
    // The block from the first line's ascent to the last line's descent is centred.
    let block = (ascent - descent) + (lines.len() - 1) as f32 * line_height;
    let top = centre.y as f32 - 0.5 * block;
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let ids: Vec<GlyphId> = line.chars().filter(|c| !c.is_control()).map(|c| sf.glyph_id(c)).collect();
        let mut pens = Vec::with_capacity(ids.len());
        let mut pen = 0.0f32;
        for (k, &id) in ids.iter().enumerate() {
            if k > 0 {
                pen += sf.kern(ids[k - 1], id);
            }
            pens.push(pen);
            pen += sf.h_advance(id);
        }
        let x0 = match align {
            Align::Left => centre.x as f32,
            Align::Center => centre.x as f32 - 0.5 * pen,
            Align::Right => centre.x as f32 - pen,
        }
        .round();
        let baseline = (top + ascent + i as f32 * line_height).round();
        for (&id, &dx) in ids.iter().zip(&pens) {
            let glyph = id.with_scale_and_position(px_scale, point(x0 + dx, baseline));
            // `None` for glyphs without an outline (the space).
            if let Some(outlined) = font.outline_glyph(glyph) {
                out.push(outlined);
            }
        }
    }
    out
}

/// The coverage of a label's glyphs in a pixel box around them (device px).
struct Coverage {
    /// The pixmap position of the box's top-left pixel (may be off the pixmap: the halo
    /// margin of a label at the edge).
    ox: i64,
    oy: i64,
    w: usize,
    h: usize,
    /// Coverage in `[0, 1]`, row-major.
    cov: Vec<f32>,
    /// The part of the box inside the panel, in box coordinates: x0, y0, x1, y1 (exclusive).
    inner: [usize; 4],
}

impl Coverage {
    /// Rasterizes `glyphs` into a box grown by `margin` px for the halo; `None` when the box
    /// misses `clip`.
    fn of(glyphs: &[OutlinedGlyph], margin: f32, clip: PixelRect) -> Option<Coverage> {
        let (mut lo, mut hi) = (point(f32::MAX, f32::MAX), point(f32::MIN, f32::MIN));
        for g in glyphs {
            let b = g.px_bounds();
            lo = point(lo.x.min(b.min.x), lo.y.min(b.min.y));
            hi = point(hi.x.max(b.max.x), hi.y.max(b.max.y));
        }
        if glyphs.is_empty() || !(lo.x.is_finite() && lo.y.is_finite() && hi.x.is_finite() && hi.y.is_finite()) {
            return None;
        }
        let m = (margin.ceil() + 1.0) as i64;
        let (c0x, c0y, c1x, c1y) = (i64::from(clip.x0), i64::from(clip.y0), i64::from(clip.x1), i64::from(clip.y1));
        // The glyph box grown by the margin, but no further than the margin beyond the panel:
        // pixels there only feed the halo of pixels inside it.
        let x0 = (lo.x.floor() as i64 - m).max(c0x - m);
        let y0 = (lo.y.floor() as i64 - m).max(c0y - m);
        let x1 = (hi.x.ceil() as i64 + m).min(c1x + m);
        let y1 = (hi.y.ceil() as i64 + m).min(c1y + m);
        let inner = [x0.max(c0x), y0.max(c0y), x1.min(c1x), y1.min(c1y)];
        if inner[0] >= inner[2] || inner[1] >= inner[3] {
            return None;
        }
        let (w, h) = ((x1 - x0) as usize, (y1 - y0) as usize);
        let mut cov = vec![0.0f32; w * h];
        for g in glyphs {
            let b = g.px_bounds();
            let (gx, gy) = (b.min.x as i64 - x0, b.min.y as i64 - y0);
            g.draw(|x, y, c| {
                let (px, py) = (gx + i64::from(x), gy + i64::from(y));
                if px >= 0 && py >= 0 && (px as usize) < w && (py as usize) < h {
                    let v = &mut cov[py as usize * w + px as usize];
                    *v = (*v + c).min(1.0);
                }
            });
        }
        let inner = [inner[0] - x0, inner[1] - y0, inner[2] - x0, inner[3] - y0].map(|v| v as usize);
        Some(Coverage { ox: x0, oy: y0, w, h, cov, inner })
    }

    /// The coverage dilated by a disc of `radius` px with a one-pixel soft edge.
    ///
    /// Scattered from each covered pixel; a fully covered pixel whose four neighbours are
    /// fully covered too is skipped, since their discs already contain its disc with at
    /// least its weights, which makes solid stems cheap.
    fn dilated(&self, radius: f32) -> Vec<f32> {
        let r = radius.max(0.0);
        let k = r.ceil() as i64 + 1;
        let mut kernel = Vec::new();
        for dy in -k..=k {
            for dx in -k..=k {
                let weight = (r + 0.5 - ((dx * dx + dy * dy) as f32).sqrt()).clamp(0.0, 1.0);
                if weight > 0.0 {
                    kernel.push((dx, dy, weight));
                }
            }
        }
        let (w, h) = (self.w as i64, self.h as i64);
        let at = |x: i64, y: i64| if x >= 0 && y >= 0 && x < w && y < h { self.cov[(y * w + x) as usize] } else { 0.0 };
        let mut out = vec![0.0f32; self.cov.len()];
        for y in 0..h {
            for x in 0..w {
                let c = at(x, y);
                if c <= 0.0 || (c >= 1.0 && at(x - 1, y) >= 1.0 && at(x + 1, y) >= 1.0 && at(x, y - 1) >= 1.0 && at(x, y + 1) >= 1.0) {
                    continue;
                }
                for &(dx, dy, weight) in &kernel {
                    let (qx, qy) = (x + dx, y + dy);
                    if qx >= 0 && qy >= 0 && qx < w && qy < h {
                        let v = &mut out[(qy * w + qx) as usize];
                        *v = v.max(c * weight);
                    }
                }
            }
        }
        out
    }

    /// Blends `color` with opacity `amount[i] * scale` over the panel part of the box.
    fn blend_with(&self, pixmap: &mut Pixmap, amount: &[f32], color: Rgba, opacity: f32) {
        let pw = i64::from(pixmap.width());
        let pixels = pixmap.pixels_mut();
        let [ix0, iy0, ix1, iy1] = self.inner;
        for y in iy0..iy1 {
            for x in ix0..ix1 {
                let a = (amount[y * self.w + x] * opacity).round().clamp(0.0, 255.0) as u8;
                if a == 0 {
                    continue;
                }
                // Inside the panel, hence inside the pixmap.
                let (px, py) = (self.ox + x as i64, self.oy + y as i64);
                let dst = &mut pixels[(py * pw + px) as usize];
                *dst = blend(*dst, color, a);
            }
        }
    }

    fn blend_halo(&self, pixmap: &mut Pixmap, background: Rgba, radius: f32) {
        let halo = self.dilated(radius);
        self.blend_with(pixmap, &halo, background, HALO_ALPHA * f32::from(background.a) / 255.0);
    }

    fn blend(&self, pixmap: &mut Pixmap, color: Rgba) {
        self.blend_with(pixmap, &self.cov, color, f32::from(color.a));
    }
}

/// Source-over of the straight colour `c` at opacity `a` onto a premultiplied pixel, in
/// integers with rounding. Every channel stays `<=` alpha, so the result is a valid
/// premultiplied colour (the fallback keeps the pixel should that ever fail).
#[must_use]
fn blend(dst: PremultipliedColorU8, c: Rgba, a: u8) -> PremultipliedColorU8 {
    let a = u32::from(a);
    let inv = 255 - a;
    let over = |s: u8, d: u8| ((u32::from(s) * a + 127) / 255 + (u32::from(d) * inv + 127) / 255) as u8;
    let alpha = (a + (u32::from(dst.alpha()) * inv + 127) / 255) as u8;
    PremultipliedColorU8::from_rgba(over(c.r, dst.red()), over(c.g, dst.green()), over(c.b, dst.blue()), alpha).unwrap_or(dst)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blending_stays_premultiplied_and_is_exact_at_the_ends() {
        let dst = PremultipliedColorU8::from_rgba(10, 20, 30, 40).unwrap();
        let c = Rgba::rgb(200, 100, 50);
        assert_eq!(blend(dst, c, 0), dst);
        assert_eq!(blend(dst, c, 255), PremultipliedColorU8::from_rgba(200, 100, 50, 255).unwrap());
        for a in 0..=255u8 {
            let out = blend(dst, Rgba::rgb(255, 255, 255), a);
            assert!(out.red() <= out.alpha());
        }
    }

    #[test]
    fn layout_aligns_and_centres() {
        let font = load_font().unwrap();
        let bounds = |align| {
            let glyphs = layout(&font, "Hello", 20.0, align, DVec2::new(100.0, 50.0));
            let x0 = glyphs.iter().map(|g| g.px_bounds().min.x).fold(f32::MAX, f32::min);
            let x1 = glyphs.iter().map(|g| g.px_bounds().max.x).fold(f32::MIN, f32::max);
            let y0 = glyphs.iter().map(|g| g.px_bounds().min.y).fold(f32::MAX, f32::min);
            let y1 = glyphs.iter().map(|g| g.px_bounds().max.y).fold(f32::MIN, f32::max);
            (x0, x1, y0, y1)
        };
        let (l, c, r) = (bounds(Align::Left), bounds(Align::Center), bounds(Align::Right));
        assert!(l.0 >= 99.0 && l.0 < 103.0, "left starts at the anchor: {l:?}");
        assert!(r.1 > 96.0 && r.1 <= 101.0, "right ends at the anchor: {r:?}");
        assert!((0.5 * (c.0 + c.1) - 100.0).abs() < 2.0, "centre: {c:?}");
        // Capitals sit about centred on y = 50 (cap height ~0.73 em).
        assert!((0.5 * (l.2 + l.3) - 50.0).abs() < 2.0, "{l:?}");
        // Two lines: the block is centred, so the first line moves up.
        let two = layout(&font, "A\nB", 20.0, Align::Left, DVec2::new(100.0, 50.0));
        assert_eq!(two.len(), 2);
        assert!(two[0].px_bounds().max.y < 50.0 && two[1].px_bounds().min.y > 50.0);
        // Missing glyphs are the notdef box, not a panic; controls are skipped.
        let _ = layout(&font, "\u{10FFFF}\t\r", 20.0, Align::Left, DVec2::ZERO);
    }
}
