//! The live numbers: read straight from the frame's typed report (the structs the JSON that
//! `state()` returns is written from), so the panel, the page API and the picture cannot
//! disagree. Returns what it showed, as JSON `[[label, text], ...]`, for
//! `window.hypercam.numbers()`.

use eframe::egui;
use hypercam_core::json::Json;
use hypercam_core::numbers::{fixed, list};
use hypercam_core::report::Report;
use hypercam_core::state::State;
use hypercam_core::theme::Palette;

use crate::rows::{DECIMALS, Rows};

/// The widest usual value: four negative numbers (q, the matrices' rows).
const WIDEST: &str = "[−0.0000, −0.0000, −0.0000, −0.0000]";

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

/// The numbers of `report`, the report of `state`, as the panel shows them.
#[must_use]
pub fn rows(report: &Report, state: &State) -> Vec<(String, String)> {
    let mut rows = Rows::default();
    rows.row("q [w x y z]", list(&report.q, DECIMALS));
    rows.row("|q|", fixed(report.norm, 6));
    rows.row("axis", list(&report.axis_angle.axis, DECIMALS));
    rows.row("angle", format!("{}°", fixed(report.axis_angle.angle_deg, 2)));
    let e = &report.euler;
    let labelled: Vec<String> = e.order.axes().iter().zip(&e.deg).map(|(a, d)| format!("{} {}°", a.letter(), fixed(*d, 2))).collect();
    rows.row(&format!("Euler {}", e.order.name()), labelled.join("  "));
    rows.row("degrees of freedom", format!("{}{}", e.dof, if e.gimbal_lock { " (gimbal lock)" } else { "" }));
    rows.matrix("rotation (lecture)", &report.rotation);
    rows.matrix("view", &report.view);
    rows.matrix("projection", &report.projection);
    crate::lessons::matrices::rows(&mut rows, report, state);
    rows.row("eye", list(&report.eye, DECIMALS));
    let point = |s: Option<[f64; 3]>| s.map_or_else(|| "∞".to_owned(), |s| list(&s, DECIMALS));
    rows.row("s of q", point(report.stereo));
    rows.row("s of −q", point(report.stereo_antipode));
    if report.lesson == Some(hypercam_core::lessons::polar::NAME) {
        let p = &report.polar;
        rows.row("polar az, el, r", format!("{}°, {}°, {}", fixed(p.azimuth_deg, 2), fixed(p.elevation_deg, 2), fixed(p.radius, DECIMALS)));
        rows.row("view twist", format!("{}°", fixed(p.twist_deg, 2)));
    }
    if let Some(a) = &report.arcball {
        // Short rows: a wider one would widen the panel and move the views mid-drag.
        rows.row("drag p₀", list(&a.p0, DECIMALS));
        rows.row("drag p₁", list(&a.p1, DECIMALS));
        rows.row("drag arc α", format!("{}°", fixed(a.arc_deg, 2)));
        rows.row("turn", format!("{}°", fixed(a.rotation.angle_deg, 2)));
        rows.row("turn axis (view)", list(&a.rotation.axis, DECIMALS));
    }
    if let Some(i) = &report.interp {
        rows.row("slerp", list(&i.slerp, DECIMALS));
        rows.row("nlerp", list(&i.nlerp, DECIMALS));
        rows.row("lerp", list(&i.lerp, DECIMALS));
        rows.row("|lerp|", fixed(i.lerp_norm, 6));
    }
    rows.shown
}
