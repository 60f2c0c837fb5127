//! The one font of the demo: the tiny-skia renderer draws labels with it and the web app
//! installs it as egui's font, so a label looks the same in a snapshot and in the browser.
//!
//! It is DejaVu Sans, subset by `tools/subset-font.sh` to what a lecture on camera models
//! writes (ASCII, Greek, °, ±, ×, ·, super- and subscripts, arrows, maths signs); its
//! licence is `core/assets/fonts/LICENSE-DejaVu.txt`.

/// The TrueType bytes, in every build but the page's picture module (feature `bundled-font`).
#[cfg(feature = "bundled-font")]
pub const SANS: &[u8] = include_bytes!("../assets/fonts/HypercamSans.ttf");

/// The length and the FNV-1a hash of [`SANS`]: [`install`] takes only these bytes, so that a
/// picture drawn with an installed font is the CLI's, byte for byte (a test pins both to the
/// file).
const SANS_LEN: usize = 41_864;
const SANS_FNV1A: u64 = 0xe98c_20b9_7c73_c5ab;

/// The font's bytes: [`SANS`], or in the picture module the bytes [`install`]ed (the page's
/// main module hands over its copy, so the lazily loaded module carries none: issue 20). `None`
/// only there, before the page installed them.
#[cfg(feature = "bundled-font")]
#[must_use]
pub fn sans() -> Option<&'static [u8]> {
    Some(SANS)
}

/// The installed font's bytes (see the bundled build's `sans`).
#[cfg(not(feature = "bundled-font"))]
#[must_use]
pub fn sans() -> Option<&'static [u8]> {
    INSTALLED.get().map(|b| &**b)
}

#[cfg(not(feature = "bundled-font"))]
static INSTALLED: std::sync::OnceLock<Box<[u8]>> = std::sync::OnceLock::new();

/// Installs the font's bytes for [`sans`] in a build without them. They must be the demo's
/// font (its length and hash); installing it again is allowed, and with the font bundled the
/// bytes are only checked.
pub fn install(bytes: Vec<u8>) -> Result<(), String> {
    if bytes.len() != SANS_LEN || fnv1a(&bytes) != SANS_FNV1A {
        return Err(format!("the font handed over ({} bytes) is not the demo's ({SANS_LEN} bytes of HypercamSans.ttf)", bytes.len()));
    }
    #[cfg(not(feature = "bundled-font"))]
    let _ = INSTALLED.set(bytes.into_boxed_slice());
    Ok(())
}

/// FNV-1a, 64 bits: enough to tell the demo's font from any other file handed over by mistake
/// (not a defence against forgery: the page is the one handing it over).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

/// The family name, for egui's font definitions.
pub const SANS_NAME: &str = "HypercamSans";

/// The pixel width of `text` set in [`SANS`] at `size` px: the sum of the glyphs' advance
/// widths (no kerning: the font has no layout tables, so the tiny-skia renderer and egui both
/// set text that way). Both renderers shorten captions to the same widths with it (`scene::caption`), so
/// the core must measure text without either renderer's font machinery.
#[must_use]
pub fn text_width(text: &str, size: f64) -> f64 {
    let m = metrics();
    let units: u32 = text.chars().map(|c| u32::from(m.advance(c))).sum();
    f64::from(units) * size / f64::from(m.units_per_em)
}

/// Whether [`SANS`] has a glyph of its own for `c` (not `.notdef`, the box a renderer draws for
/// a character the font lacks). The subset has what a lecture on camera models writes; the UI
/// tests its own words with this.
#[must_use]
pub fn has_glyph(c: char) -> bool {
    metrics().glyphs.get(c as usize).is_some_and(|&g| g != 0)
}

/// The glyph of `c` in the font (0, `.notdef`, for a character it lacks): what the raster
/// outlines (`raster::glyphs`).
#[cfg(feature = "raster")]
#[must_use]
pub(crate) fn glyph_id(c: char) -> u16 {
    metrics().glyphs.get(c as usize).copied().unwrap_or(0)
}

/// The horizontal metrics of [`SANS`], read once from its `head`, `hhea`, `hmtx` and `cmap`
/// tables (the few dozen lines of TrueType this needs are cheaper than a font crate in the wasm).
struct Metrics {
    units_per_em: u16,
    /// Advance width of each glyph id.
    advances: Vec<u16>,
    /// Glyph id of each Basic Multilingual Plane character (0, `.notdef`, when it has none).
    glyphs: Vec<u16>,
}

impl Metrics {
    fn advance(&self, c: char) -> u16 {
        let g = self.glyphs.get(c as usize).copied().unwrap_or(0);
        self.advances.get(usize::from(g)).or(self.advances.last()).copied().unwrap_or(0)
    }
}

/// The metrics of the font; with no font yet (the picture module before [`install`]) or a
/// broken one, none: every width 0 and no glyph, rather than a panic (the picture module
/// refuses to draw without the font).
fn metrics() -> &'static Metrics {
    static METRICS: std::sync::OnceLock<Metrics> = std::sync::OnceLock::new();
    static NONE: Metrics = Metrics { units_per_em: 1, advances: Vec::new(), glyphs: Vec::new() };
    if let Some(m) = METRICS.get() {
        return m;
    }
    match sans().and_then(read_metrics) {
        Some(m) => METRICS.get_or_init(|| m),
        None => &NONE,
    }
}

/// The big-endian `u16` at byte `at` of a font file (or of one of its tables).
pub(crate) fn u16_at(data: &[u8], at: usize) -> Option<u16> {
    data.get(at..at + 2).map(|b| u16::from_be_bytes([b[0], b[1]]))
}

/// The big-endian `u32` at byte `at`, as a byte count.
pub(crate) fn u32_at(data: &[u8], at: usize) -> Option<usize> {
    data.get(at..at + 4).map(|b| u32::from_be_bytes([b[0], b[1], b[2], b[3]]) as usize)
}

/// The byte offset and length of the table `tag` in a font file, from its table directory.
fn table_record(font: &[u8], tag: &[u8; 4]) -> Option<(usize, usize)> {
    (0..usize::from(u16_at(font, 4)?)).find_map(|i| {
        let record = 12 + 16 * i;
        (font.get(record..record + 4)? == tag).then(|| Some((u32_at(font, record + 8)?, u32_at(font, record + 12)?))).flatten()
    })
}

/// The bytes of the table `tag` of a font file (the raster's glyph outlines read `glyf` so).
#[cfg(any(feature = "raster", feature = "svg"))]
pub(crate) fn table<'a>(font: &'a [u8], tag: &[u8; 4]) -> Option<&'a [u8]> {
    let (offset, length) = table_record(font, tag)?;
    font.get(offset..offset.checked_add(length)?)
}

fn read_metrics(font: &[u8]) -> Option<Metrics> {
    let u16_at = |at: usize| u16_at(font, at);
    let u32_at = |at: usize| u32_at(font, at);
    let table = |tag: &[u8; 4]| table_record(font, tag).map(|(offset, _)| offset);
    let units_per_em = u16_at(table(b"head")? + 18)?;
    let metrics_count = usize::from(u16_at(table(b"hhea")? + 34)?);
    let hmtx = table(b"hmtx")?;
    let advances = (0..metrics_count).map(|g| u16_at(hmtx + 4 * g)).collect::<Option<Vec<u16>>>()?;

    // cmap: the Windows Unicode BMP subtable (3, 1) or a Unicode one (0, 3), in format 4:
    // segments of consecutive characters, each mapped by a delta or through an array.
    let cmap = table(b"cmap")?;
    let sub = (0..usize::from(u16_at(cmap + 2)?)).find_map(|i| {
        let r = cmap + 4 + 8 * i;
        let (platform, encoding) = (u16_at(r)?, u16_at(r + 2)?);
        let at = cmap + u32_at(r + 4)?;
        (matches!((platform, encoding), (3, 1) | (0, 3)) && u16_at(at)? == 4).then_some(at)
    })?;
    let segments = usize::from(u16_at(sub + 6)? / 2);
    let (ends, starts) = (sub + 14, sub + 16 + 2 * segments);
    let (deltas, range_offsets) = (starts + 2 * segments, starts + 4 * segments);
    let mut glyphs = vec![0u16; 0x1_0000];
    for s in 0..segments {
        let (start, end) = (u16_at(starts + 2 * s)?, u16_at(ends + 2 * s)?);
        let delta = u16_at(deltas + 2 * s)?;
        let range_offset = usize::from(u16_at(range_offsets + 2 * s)?);
        for c in start..=end.min(0xfffe) {
            let g = if range_offset == 0 {
                c.wrapping_add(delta)
            } else {
                // idRangeOffset counts bytes from its own position to the glyph id array entry.
                match u16_at(range_offsets + 2 * s + range_offset + 2 * usize::from(c - start))? {
                    0 => 0,
                    g => g.wrapping_add(delta),
                }
            };
            glyphs[usize::from(c)] = g;
        }
    }
    Some(Metrics { units_per_em, advances, glyphs })
}

/// The vertical metrics of [`SANS`] in font units, as ab_glyph (ttf-parser) reads them: the
/// `hhea` ascender, descender and line gap (the font does not ask for its typographic ones),
/// and the em. The renderers' text layout (`draw::text`) places lines with them, so that the
/// SVG backend, which has no font machinery, puts baselines where the raster does.
#[cfg(any(feature = "raster", feature = "svg"))]
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LineMetrics {
    pub ascent: f32,
    pub descent: f32,
    pub line_gap: f32,
    pub units_per_em: f32,
}

/// [`LineMetrics`] of [`SANS`]; `None` only if the bundled font were broken.
#[cfg(any(feature = "raster", feature = "svg"))]
#[must_use]
pub(crate) fn line_metrics() -> Option<LineMetrics> {
    let font = sans()?;
    let hhea = table(font, b"hhea")?;
    let signed = |at: usize| u16_at(hhea, at).map(|v| f32::from(v.cast_signed()));
    Some(LineMetrics { ascent: signed(4)?, descent: signed(6)?, line_gap: signed(8)?, units_per_em: f32::from(metrics().units_per_em) })
}

/// The advance width of `c` in font units (`.notdef`'s for a character the font lacks): what
/// the renderers' text layout sums, as [`text_width`] does.
#[cfg(any(feature = "raster", feature = "svg"))]
#[must_use]
pub(crate) fn advance_units(c: char) -> u16 {
    metrics().advance(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widths_add_up_and_scale_with_the_size() {
        let (a, b) = (text_width("q = ", 13.5), text_width("0.5, −0.6", 13.5));
        assert!((text_width("q = 0.5, −0.6", 13.5) - (a + b)).abs() < 1e-9);
        assert!((text_width("Hypersphere S³", 27.0) - 2.0 * text_width("Hypersphere S³", 13.5)).abs() < 1e-9);
        assert_eq!(text_width("", 13.5), 0.0);
        // DejaVu Sans: the em is 2048 units, a space 651 of them, "m" wider than "i".
        assert_eq!(metrics().units_per_em, 2048);
        assert!((text_width(" ", 2048.0) - 651.0).abs() < 1e-9);
        assert!(text_width("m", 10.0) > 2.0 * text_width("i", 10.0));
        // Every character the captions use has a glyph of its own (not .notdef).
        for c in "abcxyzABCXYZ0123456789 .,:;·−±×°θαβπ³₀₁²…()[]=/".chars() {
            assert_ne!(metrics().glyphs[c as usize], 0, "{c:?} has no glyph");
        }
    }

    #[cfg(feature = "bundled-font")]
    #[test]
    fn only_the_demo_s_font_can_be_installed() {
        assert_eq!((SANS.len(), fnv1a(SANS)), (SANS_LEN, SANS_FNV1A), "the pinned length and hash are the file's");
        assert_eq!(install(SANS.to_vec()), Ok(()));
        let mut other = SANS.to_vec();
        other[1000] ^= 1;
        assert!(install(other).unwrap_err().contains("is not the demo's (41864 bytes"));
        assert!(install(Vec::new()).unwrap_err().starts_with("the font handed over (0 bytes)"));
    }
}
