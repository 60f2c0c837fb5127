//! The camera-matrices lesson's part of the side panel: the probe's controls (in the lesson
//! section) and its numbers (in the numbers panel, read from the lesson's typed
//! `matrices` numbers, the ones `state()`'s `matrices` object is written from and the NDC view draws).

use eframe::egui;
use hypercam_core::lessons::matrices::model::PROBE_LIMIT;
use hypercam_core::lessons::matrices::params::Probe;
use hypercam_core::numbers::{fixed, list};
use hypercam_core::report::Report;
use hypercam_core::state::State;

use crate::ui::rows::Rows;

/// Decimals of the trace's numbers.
const DECIMALS: usize = 4;

/// The probe's x, y, z (world), when the lesson is on. The lens (fov, aspect, near, far)
/// has its own controls below, shown for every state.
pub struct Panel;

impl super::LessonPanel for Panel {
    fn sections(&mut self, ui: &mut egui::Ui, state: &mut State, _report: &Report) {
        controls(ui, state);
    }
    fn rows(&self) -> Option<super::RowsFn> {
        Some(rows)
    }
}

fn controls(ui: &mut egui::Ui, state: &mut State) {
    let mut probe = state.params.get::<Probe>();
    ui.horizontal(|ui| {
        ui.label("probe p");
        for (c, axis) in [&mut probe.0.x, &mut probe.0.y, &mut probe.0.z].into_iter().zip(["x", "y", "z"]) {
            ui.add(egui::DragValue::new(c).speed(0.02).range(-PROBE_LIMIT..=PROBE_LIMIT).max_decimals(3)).accessible_name(format!("probe p {axis}"));
        }
        if ui.small_button("reset").on_hover_text("Back to the default probe").clicked() {
            probe = Probe::default();
        }
    });
    state.params.set(probe);
    ui.label("Move p, and change fov, aspect, near and far below: the NDC view and the numbers follow.");
}

/// The rows of the lesson's `matrices` numbers for `state`, whose shared report is `report`,
/// after the shared projection matrix.
fn rows(rows: &mut Rows, report: &Report, state: &State) {
    let m = hypercam_core::lessons::matrices::report::report(state);
    rows.after("projection");
    let p = &m.probe;
    rows.row("probe p (world)", list(&p.world, DECIMALS));
    rows.row("view V·p", list(&p.view, DECIMALS));
    rows.row("clip P·V·p", list(&p.clip, DECIMALS));
    rows.row("w (in front of the eye)", fixed(p.w, DECIMALS));
    let reason = p.outside.unwrap_or("inside the frustum").to_owned();
    if let (Some(ndc), Some(depth), Some(depth_zero_one), Some(pixel)) = (p.ndc, p.depth, p.depth_zero_one, p.pixel) {
        rows.row("NDC = clip ÷ w", list(&ndc, DECIMALS));
        rows.row("depth, GL [−1, 1]", fixed(depth, DECIMALS));
        rows.row("depth, WebGPU [0, 1]", fixed(depth_zero_one, DECIMALS));
        let [w, h] = p.image_size;
        rows.row("pixel", format!("{} of {} × {}", list(&pixel, 1), fixed(w, 0), fixed(h, 0)));
        rows.row("frustum", reason);
    } else {
        rows.row("NDC = clip ÷ w", format!("none: {reason}"));
    }
    rows.matrix("P₀₁ (WebGPU depth)", &report.projection_zero_one);
    rows.matrix("camera M = T(eye)·R", &m.camera_to_world);
    rows.matrix("V·M (the identity)", &m.view_times_world);
    rows.row("max |V·M − I|", format!("{:.1e}", m.max_deviation));
}
