//! The picture the page saves and prints: the CLI's own renderer (the core's tiny-skia
//! raster, compiled into the picture module), so a saved PNG is byte for byte `hypercam render` of the
//! same state, size and scale (ARCHITECTURE.md, decision 59; `tests/e2e/export/picture.test.mjs`).

use hypercam_core::raster;
use hypercam_core::state::State;

/// The sides a saved picture may have, device px: up to 4K (3840 × 2160) and a little more
/// for a 4096-wide cinema frame. The pixmap lives in the wasm's memory, which never shrinks
/// (4096 × 4096 × 4 bytes is 64 MiB): the CLI, with no such cost, goes to 8192.
pub const SIDES: std::ops::RangeInclusive<u32> = 16..=4096;

/// The PNG of the state `canonical` at `width` × `height` device px, at `scale` device px per
/// CSS px (the size's default when `None`) times the state's `scale=`. An error names the
/// argument that is wrong (the page rejects `png()`'s Promise with it).
pub fn png(canonical: &str, width: u32, height: u32, scale: Option<f64>) -> Result<Vec<u8>, String> {
    for (name, side) in [("width", width), ("height", height)] {
        if !SIDES.contains(&side) {
            return Err(format!("{name} {side} is not a whole number of pixels from {} to {}", SIDES.start(), SIDES.end()));
        }
    }
    if let Some(s) = scale
        && !raster::SCALES.contains(&s)
    {
        return Err(format!("scale {s} is not a number from {} to {}", raster::SCALES.start(), raster::SCALES.end()));
    }
    if hypercam_core::font::sans().is_none() {
        return Err("the font has not been handed over yet (install_font)".to_owned());
    }
    let state = State::parse(canonical).map_err(|e| format!("the state cannot be drawn: {e}"))?.state;
    raster::render_state(&state, width, height, scale).map(|p| raster::encode_png(&p)).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The font, installed as the page does it (the bytes the main module hands over); with the
    /// core's `bundled-font` on (a workspace build) they are only checked.
    fn with_font() {
        hypercam_core::font::install(include_bytes!("../../../core/assets/fonts/HypercamSans.ttf").to_vec()).unwrap();
    }

    #[test]
    fn a_picture_is_the_clis_render_of_the_same_state() {
        with_font();
        let state = "lesson=euler&model=euler&euler=30,90,0";
        let ours = png(state, 320, 180, None).unwrap();
        let parsed = State::parse(state).unwrap().state;
        let cli = raster::encode_png(&raster::render_state(&parsed, 320, 180, None).unwrap());
        assert_eq!(ours, cli);
        assert_eq!(&ours[..8], b"\x89PNG\r\n\x1a\n");
        let scaled = png(state, 320, 180, Some(2.0)).unwrap();
        assert_ne!(scaled, ours, "the scale is used");
    }

    #[test]
    fn bad_arguments_are_named() {
        with_font();
        assert!(png("", 15, 100, None).unwrap_err().starts_with("width 15 "));
        assert!(png("", 100, 5000, None).unwrap_err().starts_with("height 5000 "));
        assert!(png("", 100, 100, Some(f64::NAN)).unwrap_err().starts_with("scale NaN "));
        assert!(png("", 100, 100, Some(0.1)).unwrap_err().starts_with("scale 0.1 "));
        assert!(png("q=0,0,0,0", 100, 100, None).unwrap_err().starts_with("the state cannot be drawn: q"));
    }
}
