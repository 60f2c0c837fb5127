//! The live numbers: read straight from the frame's report (the JSON `state()` returns), so
//! the panel, the page API and the picture cannot disagree. Returns what it showed, as JSON
//! `[[label, text], ...]`, for `window.hypercam.numbers()`.

use eframe::egui;
use hypercam_core::json::Json;
use hypercam_core::numbers::{fixed, list};
use hypercam_core::theme::Palette;

/// The widest usual value: four negative numbers (q, the matrices' rows).
const WIDEST: &str = "[−0.0000, −0.0000, −0.0000, −0.0000]";

use crate::rows::{DECIMALS, Rows, num, nums, text};

/// The JSON `[[label, text], ...]` of `rows` (`window.hypercam.numbers()`).
#[must_use]
pub fn to_json(rows: &[(String, String)]) -> String {
    Json::Arr(rows.iter().map(|(l, v)| Json::Arr(vec![Json::Str(l.clone()), Json::Str(v.clone())])).collect()).to_text()
}

/// Shows `rows` (from [`rows`]) as the panel's grid of numbers, labels in `palette`'s muted text.
pub fn show(ui: &mut egui::Ui, rows: &[(String, String)], palette: &Palette) {
    egui::CollapsingHeader::new("Numbers").default_open(true).show(ui, |ui| {
        egui::Grid::new("numbers").num_columns(2).striped(true).spacing([12.0, 4.0]).show(ui, |ui| {
            // The value column is at least as wide as four negative numbers, so that values
            // changing sign while dragging do not widen the panel and move the views under the
            // pointer (the drag's ball would move mid-drag).
            let min = egui::WidgetText::from(egui::RichText::new(WIDEST).monospace())
                .into_galley(ui, Some(egui::TextWrapMode::Extend), f32::INFINITY, egui::TextStyle::Monospace)
                .size()
                .x;
            for (label, value) in rows {
                ui.label(egui::RichText::new(label).color(crate::labels::color(palette.text_muted)));
                ui.scope(|ui| {
                    ui.set_min_width(min);
                    ui.label(egui::RichText::new(value).monospace());
                });
                ui.end_row();
            }
        });
    });
}

/// The numbers of `report`, as the panel shows them.
#[must_use]
pub fn rows(report: &Json) -> Vec<(String, String)> {
    let get = |k: &str| report.get(k);
    let mut rows = Rows::default();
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
    crate::lessons::matrices::rows(&mut rows, report);
    rows.row("eye", list(&nums(get("eye")), DECIMALS));
    let stereo = nums(get("stereo"));
    rows.row("s of q", if stereo.is_empty() { "∞".to_owned() } else { list(&stereo, DECIMALS) });
    let anti = nums(get("stereo_antipode"));
    rows.row("s of −q", if anti.is_empty() { "∞".to_owned() } else { list(&anti, DECIMALS) });
    if text(get("lesson")) == "polar"
        && let Some(p) = get("polar")
    {
        let (az, el, r) = (num(p.get("azimuth_deg")), num(p.get("elevation_deg")), num(p.get("radius")));
        rows.row("polar az, el, r", format!("{}°, {}°, {}", fixed(az, 2), fixed(el, 2), fixed(r, DECIMALS)));
        rows.row("view twist", format!("{}°", fixed(num(p.get("twist_deg")), 2)));
    }
    if let Some(a) = get("arcball") {
        // Short rows: a wider one would widen the panel and move the views mid-drag.
        rows.row("drag p₀", list(&nums(a.get("p0")), DECIMALS));
        rows.row("drag p₁", list(&nums(a.get("p1")), DECIMALS));
        rows.row("drag arc α", format!("{}°", fixed(num(a.get("arc_deg")), 2)));
        let r = a.get("rotation");
        rows.row("turn", format!("{}°", fixed(num(r.and_then(|r| r.get("angle_deg"))), 2)));
        rows.row("turn axis (view)", list(&nums(r.and_then(|r| r.get("axis"))), DECIMALS));
    }
    if let Some(i) = get("interp") {
        rows.row("slerp", list(&nums(i.get("slerp")), DECIMALS));
        rows.row("nlerp", list(&nums(i.get("nlerp")), DECIMALS));
        rows.row("lerp", list(&nums(i.get("lerp")), DECIMALS));
        rows.row("|lerp|", fixed(num(i.get("lerp_norm")), 6));
    }
    rows.shown
}
