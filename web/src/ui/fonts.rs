//! The core's font installed as egui's only font, so the UI and the snapshots share it
//! (and the wasm carries no other).

use std::sync::Arc;

use eframe::egui;
use hypercam_core::font;

/// egui font definitions with the demo's font for both families, unhinted.
///
/// Unhinted because the tiny-skia renderer draws the glyphs' outlines as they are (ab_glyph
/// does not hint), so a label in the page has the shapes of the same label in a picture; and
/// because the subset has no hinting instructions, so egui's hinting would be skrifa's
/// autohinter, which analyses the font for every size and fits every glyph: about 60 ms of
/// the first frame, for the first sizes it lays out (the heading, the panel's text).
#[must_use]
pub fn definitions() -> egui::FontDefinitions {
    let mut fonts = egui::FontDefinitions::empty();
    let tweak = egui::FontTweak { hinting: Some(false), ..egui::FontTweak::default() };
    fonts.font_data.insert(font::SANS_NAME.to_owned(), Arc::new(egui::FontData::from_static(font::SANS).tweak(tweak)));
    for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
        fonts.families.entry(family).or_default().push(font::SANS_NAME.to_owned());
    }
    fonts
}
