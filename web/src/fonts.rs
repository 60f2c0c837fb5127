//! The core's font installed as egui's only font, so the UI and the snapshots share it
//! (and the wasm carries no other).

use std::sync::Arc;

use eframe::egui;
use hypercam_core::font;

/// egui font definitions with the demo's font for both families.
#[must_use]
pub fn definitions() -> egui::FontDefinitions {
    let mut fonts = egui::FontDefinitions::empty();
    fonts.font_data.insert(font::SANS_NAME.to_owned(), Arc::new(egui::FontData::from_static(font::SANS)));
    for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
        fonts.families.entry(family).or_default().push(font::SANS_NAME.to_owned());
    }
    fonts
}
