//! Reading the inspection report's JSON into the rows of the numbers panel (label, text). The
//! lessons' panels read their objects of the report through these too.

use hypercam_core::json::Json;
use hypercam_core::numbers::fixed;

/// Decimals shown for every number.
pub(crate) const DECIMALS: usize = 4;

pub(crate) fn nums(j: Option<&Json>) -> Vec<f64> {
    match j {
        Some(Json::Arr(items)) => items.iter().filter_map(|i| if let Json::Num(x) = i { Some(*x) } else { None }).collect(),
        _ => Vec::new(),
    }
}

pub(crate) fn num(j: Option<&Json>) -> f64 {
    match j {
        Some(Json::Num(x)) => *x,
        _ => f64::NAN,
    }
}

pub(crate) fn text(j: Option<&Json>) -> String {
    match j {
        Some(Json::Str(s)) => s.clone(),
        Some(Json::Bool(b)) => b.to_string(),
        _ => String::new(),
    }
}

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

    pub(crate) fn matrix(&mut self, label: &str, m: Option<&Json>) {
        let rows: Vec<Vec<f64>> = match m {
            Some(Json::Arr(rows)) => rows.iter().map(|r| nums(Some(r))).collect(),
            _ => Vec::new(),
        };
        let text = rows.iter().map(|r| r.iter().map(|x| format!("{:>8}", fixed(*x, DECIMALS))).collect::<String>()).collect::<Vec<_>>().join("\n");
        self.row(label, text);
    }
}
