//! The rows of the numbers panel (label, text), written from the typed report, and the width
//! of their values' column.

use eframe::egui;
use hypercam_core::numbers::fixed;

/// Decimals shown for every number.
pub(crate) const DECIMALS: usize = 4;

/// The widest usual value: four negative numbers (q, the matrices' rows).
const WIDEST: &str = "[−0.0000, −0.0000, −0.0000, −0.0000]";

/// The least width of a column of values: four negative numbers. Values changing sign or
/// length while dragging then do not widen the panel and move the views under the pointer (the
/// drag's ball would move mid-drag), and a grid's column keeps its width, so egui does not
/// ask for another frame to lay it out again.
#[must_use]
pub fn value_width(ui: &egui::Ui) -> f32 {
    egui::WidgetText::from(egui::RichText::new(WIDEST).monospace())
        .into_galley(ui, Some(egui::TextWrapMode::Extend), f32::INFINITY, egui::TextStyle::Monospace)
        .size()
        .x
}

/// A value in monospace, at least `min` wide (from [`value_width`]).
pub fn value(ui: &mut egui::Ui, min: f32, text: impl Into<egui::RichText>) -> egui::Response {
    ui.scope(|ui| {
        ui.set_min_width(min);
        ui.label(text.into().monospace())
    })
    .inner
}

/// Collects the rows of the panel (label, value text), so the panel, the page's `numbers()`
/// and its screen-reader mirror show the same text, also while the panel is hidden.
#[derive(Default)]
pub struct Rows {
    pub(crate) shown: Vec<(String, String)>,
    /// Where the next row goes (after [`Rows::after`]), else at the end.
    at: Option<usize>,
}

impl Rows {
    pub fn row(&mut self, label: &str, value: String) {
        let row = (label.to_owned(), value);
        match self.at.as_mut() {
            Some(at) => {
                self.shown.insert(*at, row);
                *at += 1;
            }
            None => self.shown.push(row),
        }
    }

    /// The next rows go right after the row labelled `label` (a lesson's rows beside the shared
    /// numbers they follow from), or at the end if there is none.
    pub fn after(&mut self, label: &str) {
        self.at = self.shown.iter().position(|(l, _)| l == label).map(|i| i + 1);
    }

    /// A matrix, one line per row.
    pub fn matrix<const N: usize>(&mut self, label: &str, rows: &[[f64; N]]) {
        self.row(label, matrix(rows));
    }
}

/// A matrix as the panel writes it: one line per row, each number [`DECIMALS`] decimals in a
/// column of 8 (no wider than [`value_width`] for three or four columns).
#[must_use]
pub fn matrix<const N: usize>(rows: &[[f64; N]]) -> String {
    rows.iter().map(|r| r.iter().map(|x| format!("{:>8}", fixed(*x, DECIMALS))).collect::<String>()).collect::<Vec<_>>().join("\n")
}
