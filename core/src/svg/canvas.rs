//! The SVG backend of the walk: one element a shape, one `<text>` a piece of text, one clipped
//! `<g>` a panel.

use std::fmt::Write;

use super::xml::{Hex, Num, Opacity, escape, paint};
use crate::display::Rgba;
use crate::draw::text::HALO_ALPHA;
use crate::draw::{Canvas, PixelRect, Shape, Text};

/// The document being written (`String` writes cannot fail, hence the ignored results).
pub(super) struct Svg {
    out: String,
    /// Panels so far, for the clip paths' ids.
    panels: usize,
}

impl Svg {
    pub(super) fn new(head: String) -> Svg {
        Svg { out: head, panels: 0 }
    }

    pub(super) fn finish(mut self) -> String {
        self.out.push_str("</svg>\n");
        self.out
    }
}

impl Canvas for Svg {
    fn clear(&mut self, color: Rgba) {
        self.out.push_str("<rect width=\"100%\" height=\"100%\"");
        paint(&mut self.out, "fill", color);
        self.out.push_str("/>\n");
    }

    /// The clip is the panel's whole pixels, so it cuts exactly where the raster's mask does.
    fn begin_panel(&mut self, p: PixelRect, background: Rgba) {
        let id = self.panels;
        self.panels += 1;
        let (x, y, w, h) = (p.x0, p.y0, p.x1 - p.x0, p.y1 - p.y0);
        let rect = format!("x=\"{x}\" y=\"{y}\" width=\"{w}\" height=\"{h}\"");
        let _ = writeln!(self.out, "<clipPath id=\"panel{id}\"><rect {rect}/></clipPath>\n<g clip-path=\"url(#panel{id})\">");
        if background.a > 0 {
            let _ = write!(self.out, "<rect {rect}");
            paint(&mut self.out, "fill", background);
            self.out.push_str(" shape-rendering=\"crispEdges\"/>\n");
        }
    }

    fn shape(&mut self, shape: &Shape) {
        let o = &mut self.out;
        match shape {
            Shape::Line { a, b, width, color } => {
                let _ = write!(o, "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"", Num(a.x), Num(a.y), Num(b.x), Num(b.y));
                paint(o, "stroke", *color);
                let _ = writeln!(o, " stroke-width=\"{}\"/>", Num(f64::from(*width)));
            }
            Shape::Fill { polygons, color } => {
                o.push_str("<path d=\"");
                for polygon in polygons {
                    for (i, p) in polygon.iter().enumerate() {
                        let _ = write!(o, "{}{} {}", if i == 0 { 'M' } else { 'L' }, Num(p.x), Num(p.y));
                    }
                    o.push('Z');
                }
                o.push('"');
                paint(o, "fill", *color);
                o.push_str("/>\n");
            }
            Shape::Circle { center, r, fill, stroke } => {
                let _ = write!(o, "<circle cx=\"{}\" cy=\"{}\" r=\"{}\"", Num(center.x), Num(center.y), Num(f64::from(*r)));
                match fill {
                    Some(c) => paint(o, "fill", *c),
                    None => o.push_str(" fill=\"none\""),
                }
                if let Some((width, c)) = stroke {
                    paint(o, "stroke", *c);
                    let _ = write!(o, " stroke-width=\"{}\"", Num(f64::from(*width)));
                }
                o.push_str("/>\n");
            }
        }
    }

    /// The halo is a stroke of the letters in the background colour, twice the halo radius
    /// wide (it reaches the radius beyond the outline, as the raster's dilation does), painted
    /// first (`paint-order`), so it goes under the letters; round joins, as a dilation is round.
    fn text(&mut self, t: &Text) {
        if t.lines.iter().all(|l| l.text.is_empty()) {
            return;
        }
        let o = &mut self.out;
        o.push_str("<text");
        if let [line] = t.lines.as_slice() {
            let _ = write!(o, " x=\"{}\" y=\"{}\"", Num(f64::from(line.x)), Num(f64::from(line.baseline)));
        }
        let _ = write!(o, " font-size=\"{}\"", Num(f64::from(t.em)));
        paint(o, "fill", t.color);
        let halo = f64::from(HALO_ALPHA) / 255.0 * f64::from(t.halo.a) / 255.0;
        if halo > 0.0 && t.halo_radius > 0.0 {
            let _ = write!(
                o,
                " stroke=\"{}\" stroke-opacity=\"{}\" stroke-width=\"{}\" stroke-linejoin=\"round\" paint-order=\"stroke\"",
                Hex(t.halo),
                Opacity(halo),
                Num(f64::from(2.0 * t.halo_radius))
            );
        }
        o.push('>');
        if let [line] = t.lines.as_slice() {
            escape(o, &line.text);
        } else {
            // One tspan a line, with nothing between them: with xml:space="preserve" a newline
            // there would be a space of the text.
            for line in &t.lines {
                let _ = write!(o, "<tspan x=\"{}\" y=\"{}\">", Num(f64::from(line.x)), Num(f64::from(line.baseline)));
                escape(o, &line.text);
                o.push_str("</tspan>");
            }
        }
        o.push_str("</text>\n");
    }

    fn end_panel(&mut self) {
        self.out.push_str("</g>\n");
    }

    fn border(&mut self, [l, t, r, b]: [f32; 4], width: f32, color: Rgba) {
        if !(r >= l && b >= t && width > 0.0) {
            return;
        }
        let (x, y, w, h) = (Num(f64::from(l)), Num(f64::from(t)), Num(f64::from(r - l)), Num(f64::from(b - t)));
        let _ = write!(self.out, "<rect x=\"{x}\" y=\"{y}\" width=\"{w}\" height=\"{h}\" fill=\"none\"");
        paint(&mut self.out, "stroke", color);
        let _ = writeln!(self.out, " stroke-width=\"{}\"/>", Num(f64::from(width)));
    }
}
