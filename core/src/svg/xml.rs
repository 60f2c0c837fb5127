//! The few pieces of XML the SVG writer needs: escaped text, short fixed-precision numbers and
//! colours, all deterministic (the same picture is the same bytes, so goldens can be exact).

use std::fmt::{self, Write};

use crate::display::Rgba;

/// A coordinate or length, written with at most 2 decimals and no trailing zeros: 1/100 px is
/// far below what any viewer resolves, and short numbers keep the file small. `-0` is `0`, and
/// a non-finite value (which the walk never hands over) is `0` rather than invalid XML.
#[derive(Clone, Copy, Debug)]
pub(super) struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fixed(f, self.0, 2)
    }
}

/// An opacity in `[0, 1]`, with 3 decimals (1/255 is 0.0039: 2 would merge neighbours).
#[derive(Clone, Copy, Debug)]
pub(super) struct Opacity(pub f64);

impl fmt::Display for Opacity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fixed(f, self.0.clamp(0.0, 1.0), 3)
    }
}

/// The UI's rounding rule (`numbers::fixed_ascii`), a non-finite value written as 0.
fn fixed(f: &mut fmt::Formatter<'_>, v: f64, decimals: usize) -> fmt::Result {
    f.write_str(&crate::numbers::fixed_ascii(if v.is_finite() { v } else { 0.0 }, decimals))
}

/// `#rrggbb` (the alpha goes in its own opacity attribute: `#rrggbbaa` is not SVG 1.1, which
/// Inkscape and librsvg read).
#[derive(Clone, Copy, Debug)]
pub(super) struct Hex(pub Rgba);

impl fmt::Display for Hex {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "#{:02x}{:02x}{:02x}", self.0.r, self.0.g, self.0.b)
    }
}

/// ` NAME="#rrggbb"`, and ` NAME-opacity="…"` when the colour is translucent.
pub(super) fn paint(out: &mut String, name: &str, c: Rgba) {
    let _ = write!(out, " {name}=\"{}\"", Hex(c));
    if c.a < 255 {
        let _ = write!(out, " {name}-opacity=\"{}\"", Opacity(f64::from(c.a) / 255.0));
    }
}

/// `text` as XML character data (in an element or in a double-quoted attribute): the markup
/// characters escaped, and the two characters XML 1.0 does not allow at all (U+FFFE, U+FFFF)
/// replaced. Control characters never get here: the layout leaves them out, as the raster
/// does.
pub(super) fn escape(out: &mut String, text: &str) {
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\u{FFFE}' | '\u{FFFF}' => out.push('\u{FFFD}'),
            c if c.is_control() && !matches!(c, '\t' | '\n' | '\r') => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_short_and_fixed() {
        let s = |v: f64| Num(v).to_string();
        assert_eq!(
            [s(0.0), s(-0.0), s(-0.001), s(1.0), s(1.5), s(1.255), s(-2.499), s(960.0), s(f64::NAN)],
            ["0", "0", "0", "1", "1.5", "1.25", "-2.5", "960", "0"]
        );
        assert_eq!([Opacity(200.0 / 255.0).to_string(), Opacity(1.0).to_string(), Opacity(2.0).to_string()], ["0.784", "1", "1"]);
        assert_eq!(Hex(Rgba::rgb(1, 0xab, 255)).to_string(), "#01abff");
    }

    #[test]
    fn text_is_escaped() {
        let mut out = String::new();
        escape(&mut out, "a < b && c > \"d\" θ ≤ 90° \u{FFFF}\u{7}");
        assert_eq!(out, "a &lt; b &amp;&amp; c &gt; &quot;d&quot; θ ≤ 90° \u{FFFD}\u{FFFD}");
    }
}
