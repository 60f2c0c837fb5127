//! Labels: the demo's own font rasterized (`glyphs`: its outlines, ab_glyph's arithmetic) and
//! blended into the pixmap.
//!
//! Where each line goes is the shared layout's (`crate::draw::text`); here its glyphs are
//! outlined at their pen positions and their coverage is blended in. The scale is ab_glyph's,
//! in its operations: a "pixel scale" that is the ascent-to-descent height, `em · height /
//! units_per_em`, divided by that height again (which is not exactly `em / units_per_em` in
//! `f32`, and the pictures were made so).
//!
//! The halo, in the view's background colour behind the text, is the glyph coverage dilated
//! by the halo radius with a soft edge, at [`HALO_ALPHA`]. Labels are drawn last, on top of
//! everything, clipped to the panel.

use ab_glyph_rasterizer::point;
use tiny_skia::{Pixmap, PremultipliedColorU8};

use super::glyphs::{Font, Placed};
use crate::display::Rgba;
use crate::draw::text::HALO_ALPHA;
use crate::draw::{PixelRect, Text};
use crate::font;

/// The demo's font with its height (ascent − descent) and em, in font units.
pub(crate) struct Face {
    font: Font<'static>,
    height: f32,
    units_per_em: f32,
}

/// The demo's font, parsed (cheap: the tables are read as the glyphs are). `None` only if the
/// font were broken or, in the picture module, not installed yet; labels are then skipped
/// rather than panicking (the picture module refuses to draw without it).
#[must_use]
pub(crate) fn load_font() -> Option<Face> {
    let m = font::line_metrics()?;
    Some(Face { font: Font::parse(font::sans()?)?, height: m.ascent - m.descent, units_per_em: m.units_per_em })
}

/// One piece of text with its halo, clipped to `clip` (the panel's pixels).
pub(crate) fn draw_text(pixmap: &mut Pixmap, font: &Face, text: &Text, clip: PixelRect) {
    let glyphs = outlines(font, text);
    if let Some(cov) = Coverage::of(&glyphs, text.halo_radius, clip) {
        cov.blend_halo(pixmap, text.halo, text.halo_radius);
        cov.blend(pixmap, text.color);
    }
}

/// The outlined glyphs of `text`'s lines, at their pen positions.
fn outlines(face: &Face, text: &Text) -> Vec<Placed> {
    let (height, upem) = (face.height, face.units_per_em);
    let px_scale = if upem > 0.0 && height > 0.0 { text.em * height / upem } else { text.em };
    let factor = px_scale / height;
    let mut out = Vec::new();
    for line in &text.lines {
        for (c, &dx) in line.text.chars().zip(&line.pens) {
            // `None` for glyphs without an outline (the space).
            if let Some(outline) = face.font.outline(font::glyph_id(c)) {
                out.push(Placed::new(outline, factor, point(line.x + dx, line.baseline)));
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
    fn of(glyphs: &[Placed], margin: f32, clip: PixelRect) -> Option<Coverage> {
        let (mut lo, mut hi) = (point(f32::MAX, f32::MAX), point(f32::MIN, f32::MIN));
        for g in glyphs {
            lo = point(lo.x.min(g.min.x), lo.y.min(g.min.y));
            hi = point(hi.x.max(g.max.x), hi.y.max(g.max.y));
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
            let (gx, gy) = (g.min.x as i64 - x0, g.min.y as i64 - y0);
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
    use ab_glyph::Font as _;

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
    fn the_shared_layout_advances_as_ab_glyph_does() {
        // The layout sums the advances `font` reads; ab_glyph must read the same ones, for
        // every character of the font and one it lacks.
        let f = ab_glyph::FontRef::try_from_slice(font::SANS).unwrap();
        for c in (0..0x1_0000u32).filter_map(char::from_u32).filter(|&c| font::has_glyph(c)).chain(['\u{10FFFF}']) {
            assert_eq!(f.h_advance_unscaled(f.glyph_id(c)), f32::from(font::advance_units(c)), "{c:?}");
        }
        let m = font::line_metrics().unwrap();
        assert_eq!((m.ascent, m.descent, m.line_gap), (f.ascent_unscaled(), f.descent_unscaled(), f.line_gap_unscaled()));
        assert_eq!(Some(m.units_per_em), f.units_per_em());
    }
}
