//! What the panels' tests share: the texts a pass painted.

use eframe::egui;

/// The texts `out` (one pass of egui) painted, in paint order; its textures dropped.
pub fn painted(out: egui::FullOutput) -> Vec<String> {
    fn texts(shape: &egui::Shape, out: &mut Vec<String>) {
        match shape {
            egui::Shape::Text(t) => out.push(t.galley.text().to_owned()),
            egui::Shape::Vec(v) => v.iter().for_each(|s| texts(s, out)),
            _ => {}
        }
    }
    let mut found = Vec::new();
    for clipped in &out.shapes {
        texts(&clipped.shape, &mut found);
    }
    out.drop_without_applying_deltas();
    found
}
