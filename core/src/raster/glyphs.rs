//! The glyphs' outlines, read from the font's `loca` and `glyf` tables, and their coverage.
//!
//! This is what ab_glyph did for us with ttf-parser, kept to what our one font needs (TrueType
//! quadratic outlines, simple and composite glyphs, no variations, no hinting) and done in the
//! same `f32` operations in the same order, so that the coverage, and the picture, are the same
//! to the bit: ttf-parser's contour walk (an off-curve point after an off-curve point implies the
//! on-curve point half way between them), its bounding box of every point it emits, its
//! composite transforms; ab_glyph's pixel bounds and scaling into `ab_glyph_rasterizer`. The
//! tests check every glyph of the font against ab_glyph itself. The parser was some 13 KB of the
//! picture module's brotli (issue 20).

use ab_glyph_rasterizer::{Point, Rasterizer, point};

/// A piece of an outline, in font units (y up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Curve {
    Line(Point, Point),
    Quad(Point, Point, Point),
}

/// A glyph's outline in font units and its bounding box, stored as ab_glyph stores it: `min`
/// is (x min, y max) and `max` is (x max, y min), the corners that go to the top left and the
/// bottom right once y points down.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Outline {
    pub min: Point,
    pub max: Point,
    pub curves: Vec<Curve>,
}

/// The tables of a TrueType font the outlines need.
pub(crate) struct Font<'a> {
    glyf: &'a [u8],
    loca: &'a [u8],
    /// `head.indexToLocFormat`: 32-bit offsets, or 16-bit ones stored halved.
    long_offsets: bool,
    glyph_count: u16,
}

/// Composites nest at most this deep (ttf-parser's limit: a loop in a broken font stops).
const MAX_DEPTH: u8 = 32;

use crate::font::{table, u16_at, u32_at};

fn i16_at(data: &[u8], at: usize) -> Option<i16> {
    u16_at(data, at).map(u16::cast_signed)
}

impl<'a> Font<'a> {
    /// The font's `glyf`, `loca`, `head` and `maxp` tables; `None` when one is missing or short.
    pub(crate) fn parse(data: &'a [u8]) -> Option<Font<'a>> {
        let table = |tag: &[u8; 4]| table(data, tag);
        let head = table(b"head")?;
        Some(Font { glyf: table(b"glyf")?, loca: table(b"loca")?, long_offsets: i16_at(head, 50)? != 0, glyph_count: u16_at(table(b"maxp")?, 4)? })
    }

    /// The bytes of glyph `id` in `glyf`; `None` for an empty glyph (the space) or a bad id.
    fn glyph(&self, id: u16) -> Option<&'a [u8]> {
        if id == u16::MAX || id >= self.glyph_count {
            return None;
        }
        let (i, j) = (usize::from(id), usize::from(id) + 1);
        let (start, end) = if self.long_offsets {
            (u32_at(self.loca, 4 * i)?, u32_at(self.loca, 4 * j)?)
        } else {
            (usize::from(u16_at(self.loca, 2 * i)?) * 2, usize::from(u16_at(self.loca, 2 * j)?) * 2)
        };
        if start >= end {
            return None;
        }
        self.glyf.get(start..end)
    }

    /// The outline of glyph `id`; `None` when it has none (the space) or its box is empty.
    pub(crate) fn outline(&self, id: u16) -> Option<Outline> {
        let mut sink = Sink::default();
        let mut walk = Contour::new(Transform::IDENTITY, Bounds::EMPTY);
        self.walk(self.glyph(id)?, 0, &mut walk, &mut sink)?;
        let b = walk.bbox;
        if b.is_empty() {
            return None;
        }
        // To whole font units (toward zero, through i32), as ttf-parser's `Rect` of i16.
        let whole = |v: f32| (i32::MIN as f32..i32::MAX as f32).contains(&v).then_some(v as i32).and_then(|i| i16::try_from(i).ok()).map(f32::from);
        let (x0, y0, x1, y1) = (whole(b.x0)?, whole(b.y0)?, whole(b.x1)?, whole(b.y1)?);
        if !(x0 < x1 && y0 < y1) {
            return None;
        }
        sink.close();
        Some(Outline { min: point(x0, y1), max: point(x1, y0), curves: sink.curves })
    }

    /// Emits the contours of the glyph `data` (simple or composite) through `walk`.
    fn walk(&self, data: &[u8], depth: u8, walk: &mut Contour, sink: &mut Sink) -> Option<()> {
        if depth >= MAX_DEPTH {
            return None;
        }
        let contours = i16_at(data, 0)?;
        // The header's box (bytes 2-9) is not used: the box is of the points emitted.
        let body = data.get(10..)?;
        if contours > 0 {
            for p in simple_points(body, contours.cast_unsigned())? {
                walk.push(p.x, p.y, p.on_curve, p.last, sink);
            }
        } else if contours < 0 {
            for (id, t) in components(body) {
                if let Some(child) = self.glyph(id) {
                    let mut inner = Contour::new(Transform::combine(walk.transform, t), walk.bbox);
                    self.walk(child, depth + 1, &mut inner, sink)?;
                    walk.bbox = inner.bbox;
                }
            }
        }
        Some(())
    }
}

/// A point of a simple glyph: font units, whether it is on the curve, whether it ends a contour.
struct GlyphPoint {
    x: f32,
    y: f32,
    on_curve: bool,
    last: bool,
}

/// The points of a simple glyph (`body`: the glyph after its header), decoded from its flags and
/// delta coordinates (OpenType `glyf`, simple glyph description).
fn simple_points(body: &[u8], contours: u16) -> Option<Vec<GlyphPoint>> {
    let ends: Vec<u16> = (0..usize::from(contours)).map(|i| u16_at(body, 2 * i)).collect::<Option<_>>()?;
    let total = ends.last()?.checked_add(1)?;
    if total == 1 {
        // ttf-parser draws nothing for a glyph of one point.
        return Some(Vec::new());
    }
    let instructions = usize::from(u16_at(body, 2 * usize::from(contours))?);
    let mut at = 2 * usize::from(contours) + 2 + instructions;
    // The flags, one per point, a repeat count after a flag with bit 3.
    let mut flags = Vec::with_capacity(usize::from(total));
    while flags.len() < usize::from(total) {
        let f = *body.get(at)?;
        at += 1;
        let repeats = if f & 0x08 != 0 {
            at += 1;
            usize::from(*body.get(at - 1)?) + 1
        } else {
            1
        };
        if flags.len() + repeats > usize::from(total) {
            return None;
        }
        flags.extend(std::iter::repeat_n(f, repeats));
    }
    // The x deltas, then the y deltas: a byte with its sign in the flags (short), the same as the
    // point before (no bytes), or an i16. Bits 1 and 4 for x, 2 and 5 for y.
    let deltas = |at: &mut usize, short: u8, same: u8| -> Option<Vec<i16>> {
        let mut v = 0i16;
        flags
            .iter()
            .map(|&f| {
                let d = if f & short != 0 {
                    let b = i16::from(*body.get(*at)?);
                    *at += 1;
                    if f & same != 0 { b } else { -b }
                } else if f & same != 0 {
                    0
                } else {
                    *at += 2;
                    i16_at(body, *at - 2)?
                };
                v = v.wrapping_add(d);
                Some(v)
            })
            .collect()
    };
    let xs = deltas(&mut at, 0x02, 0x10)?;
    let ys = deltas(&mut at, 0x04, 0x20)?;
    let mut end = ends.iter().peekable();
    Some(
        (0..usize::from(total))
            .map(|i| {
                // A contour ends at its end point; repeated or decreasing end points close empty
                // contours where ttf-parser's walk does (a valid font has none).
                let last = end.peek().is_some_and(|&&e| usize::from(e) == i);
                while end.peek().is_some_and(|&&e| usize::from(e) <= i) {
                    end.next();
                }
                GlyphPoint { x: f32::from(xs[i]), y: f32::from(ys[i]), on_curve: flags[i] & 0x01 != 0, last }
            })
            .collect(),
    )
}

/// The components of a composite glyph: each one's glyph id and the transform it is placed
/// with (an offset, and a scale or a 2×2 matrix in F2Dot14).
fn components(body: &[u8]) -> Vec<(u16, Transform)> {
    let mut out = Vec::new();
    let mut at = 0;
    let f2dot14 = |at: usize| i16_at(body, at).map(|v| f32::from(v) / 16384.0);
    while let Some((flags, id)) = u16_at(body, at).zip(u16_at(body, at + 2)) {
        at += 4;
        let mut t = Transform::IDENTITY;
        let words = flags & 0x0001 != 0;
        if flags & 0x0002 != 0 {
            // Offsets (x, y), as words or bytes; point-matching arguments are not supported
            // (ttf-parser ignores them too).
            let (e, f) = if words {
                (i16_at(body, at).map(f32::from), i16_at(body, at + 2).map(f32::from))
            } else {
                (body.get(at).map(|&b| f32::from(b.cast_signed())), body.get(at + 1).map(|&b| f32::from(b.cast_signed())))
            };
            let (Some(e), Some(f)) = (e, f) else { break };
            (t.e, t.f) = (e, f);
        }
        at += if words { 4 } else { 2 };
        let scale = if flags & 0x0080 != 0 {
            (0..4).map(|k| f2dot14(at + 2 * k)).collect::<Option<Vec<f32>>>().map(|m| {
                (t.a, t.b, t.c, t.d) = (m[0], m[1], m[2], m[3]);
                8
            })
        } else if flags & 0x0040 != 0 {
            f2dot14(at).zip(f2dot14(at + 2)).map(|(a, d)| {
                (t.a, t.d) = (a, d);
                4
            })
        } else if flags & 0x0008 != 0 {
            f2dot14(at).map(|a| {
                (t.a, t.d) = (a, a);
                2
            })
        } else {
            Some(0)
        };
        let Some(skip) = scale else { break };
        at += skip;
        out.push((id, t));
        if flags & 0x0020 == 0 {
            break;
        }
    }
    out
}

/// An affine map of font units: x' = a x + c y + e, y' = b x + d y + f.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Transform {
    a: f32,
    b: f32,
    c: f32,
    d: f32,
    e: f32,
    f: f32,
}

impl Transform {
    const IDENTITY: Transform = Transform { a: 1.0, b: 0.0, c: 0.0, d: 1.0, e: 0.0, f: 0.0 };

    /// `outer` after `inner` (a component inside a component).
    fn combine(outer: Transform, inner: Transform) -> Transform {
        let (p, q) = (outer, inner);
        Transform {
            a: p.a * q.a + p.c * q.b,
            b: p.b * q.a + p.d * q.b,
            c: p.a * q.c + p.c * q.d,
            d: p.b * q.c + p.d * q.d,
            e: p.a * q.e + p.c * q.f + p.e,
            f: p.b * q.e + p.d * q.f + p.f,
        }
    }

    fn apply(&self, x: f32, y: f32) -> (f32, f32) {
        if *self == Transform::IDENTITY {
            return (x, y);
        }
        (self.a * x + self.c * y + self.e, self.b * x + self.d * y + self.f)
    }
}

/// A box grown by each point emitted; empty until the first.
#[derive(Clone, Copy)]
struct Bounds {
    x0: f32,
    y0: f32,
    x1: f32,
    y1: f32,
}

impl Bounds {
    const EMPTY: Bounds = Bounds { x0: f32::MAX, y0: f32::MAX, x1: f32::MIN, y1: f32::MIN };

    fn is_empty(&self) -> bool {
        self.x0 == f32::MAX && self.y0 == f32::MAX && self.x1 == f32::MIN && self.y1 == f32::MIN
    }

    fn grow(&mut self, x: f32, y: f32) {
        (self.x0, self.y0, self.x1, self.y1) = (self.x0.min(x), self.y0.min(y), self.x1.max(x), self.y1.max(y));
    }
}

/// The curves as they are emitted, closing each contour with a line back to where it started
/// (ab_glyph's outline builder: after a closed contour that line has no length).
#[derive(Default)]
struct Sink {
    last: Point,
    start: Option<Point>,
    curves: Vec<Curve>,
}

impl Sink {
    fn move_to(&mut self, p: Point) {
        self.last = p;
        self.start = Some(p);
    }

    fn line_to(&mut self, p: Point) {
        self.curves.push(Curve::Line(self.last, p));
        self.last = p;
    }

    fn quad_to(&mut self, c: Point, p: Point) {
        self.curves.push(Curve::Quad(self.last, c, p));
        self.last = p;
    }

    fn close(&mut self) {
        if let Some(m) = self.start.take() {
            self.curves.push(Curve::Line(self.last, m));
        }
    }
}

/// The walk along a contour's points, which turns on- and off-curve points into lines and
/// quadratic curves (two off-curve points in a row imply the on-curve point between them; a
/// contour may start off the curve), transformed and boxed as they go out.
struct Contour {
    transform: Transform,
    bbox: Bounds,
    first_on: Option<Point>,
    first_off: Option<Point>,
    last_off: Option<Point>,
}

/// The point a fraction `t` of the way from `a` to `b`, in ttf-parser's operations.
fn lerp(a: Point, b: Point, t: f32) -> Point {
    point(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y))
}

impl Contour {
    fn new(transform: Transform, bbox: Bounds) -> Contour {
        Contour { transform, bbox, first_on: None, first_off: None, last_off: None }
    }

    fn out(&mut self, p: Point) -> Point {
        let (x, y) = self.transform.apply(p.x, p.y);
        self.bbox.grow(x, y);
        point(x, y)
    }

    fn move_to(&mut self, p: Point, sink: &mut Sink) {
        let p = self.out(p);
        sink.move_to(p);
    }

    fn line_to(&mut self, p: Point, sink: &mut Sink) {
        let p = self.out(p);
        sink.line_to(p);
    }

    fn quad_to(&mut self, c: Point, p: Point, sink: &mut Sink) {
        let (c, p) = (self.out(c), self.out(p));
        sink.quad_to(c, p);
    }

    fn push(&mut self, x: f32, y: f32, on_curve: bool, last: bool, sink: &mut Sink) {
        let p = point(x, y);
        if self.first_on.is_none() {
            if on_curve {
                self.first_on = Some(p);
                self.move_to(p, sink);
            } else if let Some(off) = self.first_off {
                let mid = lerp(off, p, 0.5);
                self.first_on = Some(mid);
                self.last_off = Some(p);
                self.move_to(mid, sink);
            } else {
                self.first_off = Some(p);
            }
        } else {
            match (self.last_off, on_curve) {
                (Some(off), true) => {
                    self.last_off = None;
                    self.quad_to(off, p, sink);
                }
                (Some(off), false) => {
                    self.last_off = Some(p);
                    self.quad_to(off, lerp(off, p, 0.5), sink);
                }
                (None, true) => self.line_to(p, sink),
                (None, false) => self.last_off = Some(p),
            }
        }
        if last {
            self.finish(sink);
        }
    }

    fn finish(&mut self, sink: &mut Sink) {
        if let (Some(first), Some(off)) = (self.first_off, self.last_off) {
            self.last_off = None;
            self.quad_to(off, lerp(off, first, 0.5), sink);
        }
        match (self.first_on, self.first_off, self.last_off) {
            (Some(p), Some(off), _) | (Some(p), None, Some(off)) => self.quad_to(off, p, sink),
            (Some(p), None, None) => self.line_to(p, sink),
            _ => {}
        }
        (self.first_on, self.first_off, self.last_off) = (None, None, None);
        sink.close();
    }
}

/// A glyph outlined at a pixel scale and pen position (ab_glyph's `OutlinedGlyph`).
pub(crate) struct Placed {
    outline: Outline,
    /// Pixels per font unit.
    factor: f32,
    position: Point,
    /// The whole pixels the glyph covers: top left, bottom right (exclusive).
    pub min: Point,
    pub max: Point,
}

impl Placed {
    /// `outline` at `factor` px per font unit with its origin at `position` (y down). The
    /// pixel box is floored and ceiled with the position's fraction first, so that glyphs at
    /// the same sub-pixel offset round alike.
    pub(crate) fn new(outline: Outline, factor: f32, position: Point) -> Placed {
        let (xt, xf) = (position.x.trunc(), position.x.fract());
        let (yt, yf) = (position.y.trunc(), position.y.fract());
        let min = point((outline.min.x * factor + xf).floor() + xt, (outline.min.y * -factor + yf).floor() + yt);
        let max = point((outline.max.x * factor + xf).ceil() + xt, (outline.max.y * -factor + yf).ceil() + yt);
        Placed { outline, factor, position, min, max }
    }

    /// Calls `o(x, y, coverage)` for each pixel of the box, coverage in [0, 1] (x, y from the
    /// box's top left).
    pub(crate) fn draw(&self, o: impl FnMut(u32, u32, f32)) {
        let (h, v) = (self.factor, -self.factor);
        let offset = self.position - self.min;
        let (w, ht) = ((self.max.x - self.min.x) as usize, (self.max.y - self.min.y) as usize);
        let px = |p: Point| point(p.x * h, p.y * v) + offset;
        let mut r = Rasterizer::new(w, ht);
        for c in &self.outline.curves {
            match *c {
                Curve::Line(p0, p1) => r.draw_line(px(p0), px(p1)),
                Curve::Quad(p0, p1, p2) => r.draw_quad(px(p0), px(p1), px(p2)),
            }
        }
        r.for_each_pixel_2d(o);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::font;
    use ab_glyph::{Font as _, FontRef, OutlineCurve, PxScale};

    /// ab_glyph (with ttf-parser) is the oracle: every glyph of the font, its curves and box.
    #[test]
    fn every_glyph_is_outlined_as_ab_glyph_outlines_it() {
        let theirs = FontRef::try_from_slice(font::SANS).unwrap();
        let ours = Font::parse(font::SANS).unwrap();
        assert_eq!(usize::from(ours.glyph_count), theirs.glyph_count());
        let mut composites = 0;
        for id in 0..ours.glyph_count {
            let (a, b) = (ours.outline(id), theirs.outline(ab_glyph::GlyphId(id)));
            composites += usize::from(ours.glyph(id).and_then(|g| i16_at(g, 0)).is_some_and(|n| n < 0));
            match (a, b) {
                (None, None) => {}
                (Some(a), Some(b)) => {
                    assert_eq!((a.min, a.max), (b.bounds.min, b.bounds.max), "glyph {id}'s box");
                    let b: Vec<Curve> = b
                        .curves
                        .iter()
                        .map(|c| match *c {
                            OutlineCurve::Line(p, q) => Curve::Line(p, q),
                            OutlineCurve::Quad(p, q, r) => Curve::Quad(p, q, r),
                            OutlineCurve::Cubic(..) => panic!("a cubic in a TrueType font"),
                        })
                        .collect();
                    assert_eq!(a.curves, b, "glyph {id}'s curves");
                }
                (a, b) => panic!("glyph {id}: ours {a:?}, ab_glyph's {b:?}"),
            }
        }
        assert!(ours.glyph_count > 200 && composites > 10, "the font has {} glyphs, {composites} of them composite", ours.glyph_count);
    }

    /// The pixel boxes and coverage of glyphs placed at fractional positions and odd sizes.
    #[test]
    fn placed_glyphs_cover_the_pixels_ab_glyph_covers() {
        let theirs = FontRef::try_from_slice(font::SANS).unwrap();
        let ours = Font::parse(font::SANS).unwrap();
        let height = theirs.height_unscaled();
        let upem = theirs.units_per_em().unwrap();
        for (k, c) in "gλq·₀θ→Ω ±Å".chars().enumerate() {
            let em = 7.3 + 4.1 * k as f32;
            let position = point(10.37 * k as f32 - 3.2, 40.61 + 0.13 * k as f32);
            let scale = PxScale::from(em * height / upem);
            let g = theirs.glyph_id(c).with_scale_and_position(scale, position);
            let theirs_placed = theirs.outline_glyph(g);
            let ours_placed = ours.outline(font::glyph_id(c)).map(|o| Placed::new(o, scale.x / height, position));
            let (t, o) = match (theirs_placed, ours_placed) {
                (Some(t), Some(o)) => (t, o),
                (None, None) => {
                    assert!(c == ' ' || !font::has_glyph(c), "{c:?} has an outline");
                    continue;
                }
                (t, o) => panic!("{c:?}: ab_glyph's {}, ours {}", t.is_some(), o.is_some()),
            };
            assert_eq!((o.min, o.max), (t.px_bounds().min, t.px_bounds().max), "{c:?}");
            let (mut a, mut b) = (Vec::new(), Vec::new());
            o.draw(|x, y, v| a.push((x, y, v.to_bits())));
            t.draw(|x, y, v| b.push((x, y, v.to_bits())));
            assert_eq!(a, b, "{c:?}'s coverage");
        }
    }

    #[test]
    fn characters_map_to_ab_glyph_s_glyphs() {
        let theirs = FontRef::try_from_slice(font::SANS).unwrap();
        for c in (0..0x11_0000u32).step_by(7).chain(0..0x1_0000).filter_map(char::from_u32) {
            assert_eq!(font::glyph_id(c), theirs.glyph_id(c).0, "{c:?}");
        }
    }

    #[test]
    fn a_broken_font_outlines_nothing_and_does_not_panic() {
        assert!(Font::parse(b"").is_none());
        assert!(Font::parse(&font::SANS[..100]).is_none());
        let ours = Font::parse(font::SANS).unwrap();
        assert!(ours.outline(u16::MAX).is_none());
        assert!(ours.outline(ours.glyph_count).is_none());
        // Every glyph cut short: no panic, an outline or none.
        for id in 0..ours.glyph_count {
            if let Some(g) = ours.glyph(id) {
                for cut in [0, 1, 9, 10, 11, g.len() / 2, g.len() - 1] {
                    let short = &g[..cut.min(g.len())];
                    let mut sink = Sink::default();
                    let _ = ours.walk(short, 0, &mut Contour::new(Transform::IDENTITY, Bounds::EMPTY), &mut sink);
                }
            }
        }
    }
}
