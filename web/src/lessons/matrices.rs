//! The camera-matrices lesson's part of the side panel: the probe's controls (in the lesson
//! section) and its numbers (in the numbers panel, read from the report's `matrices` object,
//! so every number shown is the one `state()` returns and the NDC view draws).

use eframe::egui;
use hypercam_core::json::Json;
use hypercam_core::lessons::matrices::model::{DEFAULT_PROBE, PROBE_LIMIT};
use hypercam_core::numbers::{fixed, list};
use hypercam_core::state::State;

use crate::rows::{Rows, num, nums};

/// Decimals of the trace's numbers.
const DECIMALS: usize = 4;

/// The probe's x, y, z (world), when the lesson is on. The lens (fov, aspect, near, far)
/// has its own controls below, shown for every state.
pub struct Panel;

impl super::LessonPanel for Panel {
    fn sections(&mut self, ui: &mut egui::Ui, state: &mut State, _report: &Json) {
        controls(ui, state);
    }
}

fn controls(ui: &mut egui::Ui, state: &mut State) {
    ui.horizontal(|ui| {
        ui.label("probe p");
        for (c, axis) in [&mut state.probe.x, &mut state.probe.y, &mut state.probe.z].into_iter().zip(["x", "y", "z"]) {
            ui.add(egui::DragValue::new(c).speed(0.02).range(-PROBE_LIMIT..=PROBE_LIMIT).max_decimals(3)).accessible_name(format!("probe p {axis}"));
        }
        if ui.small_button("reset").on_hover_text("Back to the default probe").clicked() {
            state.probe = DEFAULT_PROBE;
        }
    });
    ui.label("Move p, and change fov, aspect, near and far below: the NDC view and the numbers follow.");
}

/// The rows of the report's `matrices` object (absent outside the lesson).
pub(crate) fn rows(rows: &mut Rows, report: &Json) {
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
    rows.matrix("P₀₁ (WebGPU depth)", report.get("projection_zero_one"));
    rows.matrix("camera M = T(eye)·R", m.get("camera_to_world"));
    rows.matrix("V·M (the identity)", m.get("view_times_world"));
    rows.row("max |V·M − I|", format!("{:.1e}", num(m.get("max_deviation"))));
}
