//! The live numbers: read straight from the frame's typed report (the structs the JSON
//! `state()` returns is written from), so the panel, the page API and the picture cannot disagree. Returns what it showed, as JSON
//! `[[label, text], ...]`, for `window.hypercam.numbers()`.

use eframe::egui;
use hypercam_core::json::Json;
use hypercam_core::numbers::{fixed, list};
use hypercam_core::report::Report;
use hypercam_core::state::State;
use hypercam_core::theme::Palette;

/// The widest usual value: four negative numbers (q, the matrices' rows).
const WIDEST: &str = "[−0.0000, −0.0000, −0.0000, −0.0000]";

use crate::rows::{DECIMALS, Rows};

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

#[cfg(test)]
mod tests {
    use hypercam_core::lessons::key_states;
    use hypercam_core::report::{Report, report};
    use hypercam_core::state::State;

    // The rows written from the typed report are the rows read from the JSON before (`old`):
    // the page's `numbers()` does not change.
    #[test]
    fn the_typed_rows_are_the_rows_read_from_the_json() {
        let more = ["lesson=matrices&probe=0,0,7", "q=-1,0,0,0", "lesson=polar&model=polar&polar=40,90,5", "p0=0,0&p1=0.5,0&constraint=y"];
        for s in std::iter::once("").chain(key_states().map(|(_, _, s)| s)).chain(more) {
            let state = State::parse(s).unwrap().state;
            assert_eq!(super::rows(&Report::new(&state), &state), old::rows(&report(&state)), "{s}");
        }
    }

    mod old {
        #![allow(clippy::all)]
        use crate::rows::DECIMALS;
        use hypercam_core::json::Json;
        use hypercam_core::numbers::{fixed, list};

        #[derive(Default)]
        pub struct OldRows {
            pub shown: Vec<(String, String)>,
        }

        impl OldRows {
            fn row(&mut self, label: &str, value: String) {
                self.shown.push((label.to_owned(), value));
            }
        }

        fn matrix(rows: &mut OldRows, label: &str, m: Option<&Json>) {
            let r: Vec<Vec<f64>> = match m {
                Some(Json::Arr(rows)) => rows.iter().map(|r| nums(Some(r))).collect(),
                _ => Vec::new(),
            };
            let text = r.iter().map(|r| r.iter().map(|x| format!("{:>8}", fixed(*x, DECIMALS))).collect::<String>()).collect::<Vec<_>>().join("\n");
            rows.row(label, text);
        }

        pub fn nums(j: Option<&Json>) -> Vec<f64> {
            match j {
                Some(Json::Arr(items)) => items.iter().filter_map(|i| if let Json::Num(x) = i { Some(*x) } else { None }).collect(),
                _ => Vec::new(),
            }
        }

        pub fn num(j: Option<&Json>) -> f64 {
            match j {
                Some(Json::Num(x)) => *x,
                _ => f64::NAN,
            }
        }

        pub fn text(j: Option<&Json>) -> String {
            match j {
                Some(Json::Str(s)) => s.clone(),
                Some(Json::Bool(b)) => b.to_string(),
                _ => String::new(),
            }
        }

        /// The numbers of `report`, as the panel shows them.
        #[must_use]
        pub fn rows(report: &Json) -> Vec<(String, String)> {
            let get = |k: &str| report.get(k);
            let mut rows = OldRows::default();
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
            matrix(&mut rows, "rotation (lecture)", get("rotation"));
            matrix(&mut rows, "view", get("view"));
            matrix(&mut rows, "projection", get("projection"));
            matrices_rows(&mut rows, report);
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
        /// The rows of the report's `matrices` object (absent outside the lesson).
        fn matrices_rows(rows: &mut OldRows, report: &Json) {
            let Some(m) = report.get("matrices") else { return };
            let Some(p) = m.get("probe") else { return };
            let vector = |key: &str| list(&nums(p.get(key)), DECIMALS);
            rows.row("probe p (world)", vector("world"));
            rows.row("view V·p", vector("view"));
            rows.row("clip P·V·p", vector("clip"));
            rows.row("w (in front of the eye)", fixed(num(p.get("w")), DECIMALS));
            let reason = match p.get("outside") {
                Some(Json::Str(s)) => s.clone(),
                _ => "inside the frustum".to_owned(),
            };
            if nums(p.get("ndc")).is_empty() {
                rows.row("NDC = clip ÷ w", format!("none: {reason}"));
            } else {
                rows.row("NDC = clip ÷ w", vector("ndc"));
                rows.row("depth, GL [−1, 1]", fixed(num(p.get("depth")), DECIMALS));
                rows.row("depth, WebGPU [0, 1]", fixed(num(p.get("depth_zero_one")), DECIMALS));
                let size = nums(p.get("image_size"));
                let of = if size.len() == 2 { format!(" of {} × {}", fixed(size[0], 0), fixed(size[1], 0)) } else { String::new() };
                rows.row("pixel", format!("{}{of}", list(&nums(p.get("pixel")), 1)));
                rows.row("frustum", reason);
            }
            matrix(rows, "P₀₁ (WebGPU depth)", report.get("projection_zero_one"));
            matrix(rows, "camera M = T(eye)·R", m.get("camera_to_world"));
            matrix(rows, "V·M (the identity)", m.get("view_times_world"));
            rows.row("max |V·M − I|", format!("{:.1e}", num(m.get("max_deviation"))));
        }
    }
}
