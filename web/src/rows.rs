//! The rows of the numbers panel (label, text), written from the typed report.

use hypercam_core::numbers::fixed;

/// Decimals shown for every number.
pub(crate) const DECIMALS: usize = 4;

/// Collects the rows of the panel (label, value text), so the panel, the page's `numbers()`
/// and its screen-reader mirror show the same text, also while the panel is hidden.
#[derive(Default)]
pub(crate) struct Rows {
    pub(crate) shown: Vec<(String, String)>,
}

impl Rows {
    pub(crate) fn row(&mut self, label: &str, value: String) {
        self.shown.push((label.to_owned(), value));
    }

    /// A matrix, one line per row.
    pub(crate) fn matrix<const N: usize>(&mut self, label: &str, rows: &[[f64; N]]) {
        let text = rows.iter().map(|r| r.iter().map(|x| format!("{:>8}", fixed(*x, DECIMALS))).collect::<String>()).collect::<Vec<_>>().join("\n");
        self.row(label, text);
    }
}
