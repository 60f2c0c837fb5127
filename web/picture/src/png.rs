//! The picture the page saves and prints: the CLI's own renderer (the core's tiny-skia
//! raster, compiled into the picture module), so a saved PNG is byte for byte `hypercam render` of the
//! same state, size and scale (ARCHITECTURE.md, decision 59; `tests/e2e/export/picture.test.mjs`).

use hypercam_core::exercises::Exercise;
use hypercam_core::raster;
use hypercam_core::scene::Card;
use hypercam_core::state::State;

/// The sides a saved picture may have, device px: up to 4K (3840 × 2160) and a little more
/// for a 4096-wide cinema frame. The pixmap lives in the wasm's memory, which never shrinks
/// (4096 × 4096 × 4 bytes is 64 MiB): the CLI, with no such cost, goes to 8192.
pub const SIDES: std::ops::RangeInclusive<u32> = 16..=4096;

/// The PNG of the state `canonical` at `width` × `height` device px, at `scale` device px per
/// CSS px (the size's default when `None`) times the state's `scale=`, with its exercise's
/// `card` ([`Card::to_text`], the exercise module's `pose()` says it; empty without an
/// exercise): this module does not link the kinds that make the words (decision 85). An error
/// names the argument that is wrong (the page rejects `png()`'s Promise with it).
pub fn png(canonical: &str, card: &str, width: u32, height: u32, scale: Option<f64>) -> Result<Vec<u8>, String> {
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
    let card = Card::from_text(card)?;
    // The card and the state go together: an exercise drawn without its question would be
    // another picture than the CLI's.
    match (state.params.get::<Exercise>().kind, &card) {
        (Some(kind), None) => return Err(format!("the state has an exercise (ex={kind}): its card must be handed over")),
        (None, Some(_)) => return Err("a card was handed over for a state without an exercise".to_owned()),
        _ => {}
    }
    raster::render_state(&state, card.as_ref(), width, height, scale).map(|p| raster::encode_png(&p)).map_err(|e| e.to_string())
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
        let ours = png(state, "", 320, 180, None).unwrap();
        let parsed = State::parse(state).unwrap().state;
        let cli = raster::encode_png(&raster::render_state(&parsed, None, 320, 180, None).unwrap());
        assert_eq!(ours, cli);
        assert_eq!(&ours[..8], b"\x89PNG\r\n\x1a\n");
        let scaled = png(state, "", 320, 180, Some(2.0)).unwrap();
        assert_ne!(scaled, ours, "the scale is used");
    }

    #[test]
    fn an_exercise_s_picture_is_the_clis_with_the_card_handed_over() {
        with_font();
        let state = "ex=matrix&seed=4";
        let parsed = State::parse(state).unwrap().state;
        let card = hypercam_core::exercises::card::of(&parsed).unwrap().unwrap();
        let ours = png(state, &card.to_text(), 480, 270, None).unwrap();
        let cli = raster::encode_png(&raster::render_state(&parsed, Some(&card), 480, 270, None).unwrap());
        assert_eq!(ours, cli);
        let without = raster::encode_png(&raster::render_state(&parsed, None, 480, 270, None).unwrap());
        assert_ne!(ours, without, "the card is drawn");
        // The state and the card go together.
        assert!(png(state, "", 480, 270, None).unwrap_err().contains("ex=matrix"), "no card for an exercise");
        assert!(png("q=1,0,0,0", &card.to_text(), 480, 270, None).unwrap_err().contains("without an exercise"));
        assert!(png(state, "one line", 480, 270, None).unwrap_err().contains("three lines"));
    }

    #[test]
    fn bad_arguments_are_named() {
        with_font();
        assert!(png("", "", 15, 100, None).unwrap_err().starts_with("width 15 "));
        assert!(png("", "", 100, 5000, None).unwrap_err().starts_with("height 5000 "));
        assert!(png("", "", 100, 100, Some(f64::NAN)).unwrap_err().starts_with("scale NaN "));
        assert!(png("", "", 100, 100, Some(0.1)).unwrap_err().starts_with("scale 0.1 "));
        assert!(png("q=0,0,0,0", "", 100, 100, None).unwrap_err().starts_with("the state cannot be drawn: q"));
    }
}
