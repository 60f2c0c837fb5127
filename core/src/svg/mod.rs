//! The SVG writer: the same picture as the raster's PNG, as vectors and text, for LaTeX/Beamer
//! handouts and papers (`hypercam render STATE -o out.svg`).
//!
//! It paints the shared walk (`crate::draw`), as the raster does: the same depth-sorted shapes
//! with the same geometry, the same label and caption layout, the same clips and borders. Only
//! the painting differs: each shape is an element (`<line>`, a `<path>` per fill, `<circle>`),
//! each label or caption line a `<text>` with its halo as a stroke painted under the letters,
//! each panel a `<g>` clipped to its pixels. Numbers have 2 decimals, so the output is
//! byte-identical run to run.
//!
//! The font is embedded: an `@font-face` whose source is the TTF as a base64 `data:` URL (some
//! 56 KB; the subset is 42 KB), and the `font-family` names it first, then `'DejaVu Sans'`,
//! then `sans-serif`. Embedded, the file is self-contained and every browser engine (the
//! Chromium that checks it in `tests/e2e/export/svg.test.mjs`, a PDF viewer of a browser, an HTML
//! handout) draws the demo's own glyphs at the advances the layout placed them by: lines are
//! positioned by their start, so right-aligned and centred labels only end where the raster's
//! do with the same font. The tools LaTeX uses for SVG, Inkscape (the `svg` package's
//! `\includesvg`) and librsvg (`rsvg-convert`), do not load web fonts, as far as we know: they
//! take the next family, DejaVu Sans, from the system, which is the font the subset was cut
//! from, with the same outlines and advances (TeX Live and most Linux systems have it): in
//! Chromium, the SVG with its `@font-face` removed and DejaVu Sans installed is as close to the
//! PNG as with it (0.002% more pixels differ). Naming alone would save the 56 KB but leave a
//! system without DejaVu Sans (macOS, Windows) to a fallback with other widths; paths instead
//! of text would be exact everywhere but neither searchable nor editable.

use crate::draw::{self, RenderError};
use crate::font;
use crate::scene::{Card, Panel};
use crate::state::State;
use crate::theme::Palette;

mod base64;
mod canvas;
mod xml;

#[cfg(test)]
mod tests;

/// The `font-family` of every text: the embedded font, then what the LaTeX tools find.
const FONT_FAMILY: &str = "HypercamSans, 'DejaVu Sans', sans-serif";

/// The SVG of `panels` in `palette` on a `width` x `height` picture (device px, the SVG's user
/// units), `scale` device px per CSS px: what the raster's `render_panels` draws.
pub fn render_panels(panels: &[Panel], palette: &Palette, width: u32, height: u32, scale: f32) -> Result<String, RenderError> {
    draw::check_scale(scale)?;
    if width == 0 || height == 0 {
        return Err(RenderError::InvalidSize { width, height });
    }
    let mut svg = canvas::Svg::new(head(width, height));
    draw::panels(&mut svg, panels, palette, width, height, scale);
    Ok(svg.finish())
}

/// The SVG of `state` at `width` x `height`, `base_scale` device px per CSS px (the size's
/// default when `None`) times the state's `scale=`, with its exercise's `card`: the picture
/// `raster::render_state` draws.
pub fn render_svg(state: &State, card: Option<&Card>, width: u32, height: u32, base_scale: Option<f64>) -> Result<String, RenderError> {
    let (panels, palette, scale) = draw::state_panels(state, card, width, height, base_scale);
    render_panels(&panels, palette, width, height, scale)
}

/// The document up to the first shape: the root element (the family, the round caps of every
/// line and `xml:space` so that a label's spaces are kept, as the raster keeps them) and the
/// embedded font.
fn head(width: u32, height: u32) -> String {
    let mut s = String::with_capacity(96 * 1024);
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\" \
         font-family=\"{FONT_FAMILY}\" stroke-linecap=\"round\" xml:space=\"preserve\">\n"
    ));
    // The raster sets text without kerning or ligatures; so must the browser, with the same font.
    s.push_str("<style>text{font-kerning:none;font-variant-ligatures:none}@font-face{font-family:");
    s.push_str(font::SANS_NAME);
    s.push_str(";src:url(data:font/ttf;base64,");
    base64::encode(&mut s, font::SANS);
    s.push_str(") format(\"truetype\")}</style>\n");
    s
}
