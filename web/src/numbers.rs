//! The live numbers: read straight from the frame's report (the JSON `state()` returns), so
//! the panel, the page API and the picture cannot disagree. Returns what it showed, as JSON
//! `[[label, text], ...]`, for `window.hypercam.numbers()`.

use eframe::egui;
use hypercam_core::json::Json;
use hypercam_core::numbers::{fixed, list};

/// Decimals shown for every number.
const DECIMALS: usize = 4;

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

fn text(j: Option<&Json>) -> String {
    match j {
        Some(Json::Str(s)) => s.clone(),
        Some(Json::Bool(b)) => b.to_string(),
        _ => String::new(),
    }
}

/// Collects the rows shown, so the page can check them.
struct Rows<'a> {
    ui: &'a mut egui::Ui,
    shown: Vec<(String, String)>,
}

impl Rows<'_> {
    fn row(&mut self, label: &str, value: String) {
        self.ui.label(egui::RichText::new(label).color(crate::labels::color(hypercam_core::theme::TEXT_MUTED)));
        self.ui.label(egui::RichText::new(&value).monospace());
        self.ui.end_row();
        self.shown.push((label.to_owned(), value));
    }

    fn matrix(&mut self, label: &str, m: Option<&Json>) {
        let rows: Vec<Vec<f64>> = match m {
            Some(Json::Arr(rows)) => rows.iter().map(|r| nums(Some(r))).collect(),
            _ => Vec::new(),
        };
        let text = rows.iter().map(|r| r.iter().map(|x| format!("{:>8}", fixed(*x, DECIMALS))).collect::<String>()).collect::<Vec<_>>().join("\n");
        self.row(label, text);
    }
}

/// Shows the numbers of `report`; returns the JSON of what was shown.
pub fn show(ui: &mut egui::Ui, report: &Json) -> String {
    let get = |k: &str| report.get(k);
    let mut shown = Vec::new();
    egui::CollapsingHeader::new("Numbers").default_open(true).show(ui, |ui| {
        egui::Grid::new("numbers").num_columns(2).striped(true).spacing([12.0, 4.0]).show(ui, |ui| {
            let mut rows = Rows { ui, shown: Vec::new() };
            rows.row("q [w x y z]", list(&nums(get("q")), DECIMALS));
            rows.row("|q|", fixed(num(get("norm")), 6));
            let aa = get("axis_angle");
            rows.row("axis", list(&nums(aa.and_then(|a| a.get("axis"))), DECIMALS));
            rows.row("angle", format!("{}°", fixed(num(aa.and_then(|a| a.get("angle_deg"))), 2)));
            if let Some(e) = get("euler") {
                let axes: Vec<String> = match e.get("axes") {
                    Some(Json::Arr(a)) => a.iter().map(|x| text(Some(x))).collect(),
                    _ => Vec::new(),
                };
                let deg = nums(e.get("deg"));
                let labelled: Vec<String> = axes.iter().zip(&deg).map(|(a, d)| format!("{a} {}°", fixed(*d, 2))).collect();
                rows.row(&format!("Euler {}", text(e.get("order"))), labelled.join("  "));
                let lock = text(e.get("gimbal_lock")) == "true";
                rows.row("degrees of freedom", format!("{}{}", num(e.get("dof")), if lock { " (gimbal lock)" } else { "" }));
            }
            rows.matrix("rotation (lecture)", get("rotation"));
            rows.matrix("view", get("view"));
            rows.matrix("projection", get("projection"));
            rows.row("eye", list(&nums(get("eye")), DECIMALS));
            let stereo = nums(get("stereo"));
            rows.row("s of q", if stereo.is_empty() { "∞".to_owned() } else { list(&stereo, DECIMALS) });
            let anti = nums(get("stereo_antipode"));
            rows.row("s of −q", if anti.is_empty() { "∞".to_owned() } else { list(&anti, DECIMALS) });
            if let Some(i) = get("interp") {
                rows.row("slerp", list(&nums(i.get("slerp")), DECIMALS));
                rows.row("nlerp", list(&nums(i.get("nlerp")), DECIMALS));
                rows.row("lerp", list(&nums(i.get("lerp")), DECIMALS));
                rows.row("|lerp|", fixed(num(i.get("lerp_norm")), 6));
            }
            shown = rows.shown;
        });
    });
    Json::Arr(shown.into_iter().map(|(l, v)| Json::Arr(vec![Json::Str(l), Json::Str(v)])).collect()).to_text()
}
