//! Step 4 of a frame: what the page reads, handed over (the canonical state, the report's
//! JSON, the numbers, the layout, all of the state this frame drew), then the page's
//! listeners called: a change of the state, the actions asked for, the frame itself.

use std::rc::Rc;

use hypercam_core::presentation::PanelMode;

use super::HypercamApp;
use super::frame_report::FrameReport;
use crate::host::layout_json;
use crate::panel::numbers;

impl HypercamApp {
    pub(super) fn publish(&mut self, mode: PanelMode, frame: FrameReport, layout: layout_json::Frame) {
        let canonical = self.state.to_string();
        let (on_change, on_action, on_frame) = {
            let mut shared = self.shared.borrow_mut();
            shared.layout.set(move || layout.to_json().to_text());
            shared.frames += 1;
            shared.panel = Some(mode);
            let frame = Rc::new(frame);
            let of_report = Rc::clone(&frame);
            shared.report.set(move || of_report.json());
            shared.numbers.set(move || numbers::to_json(&frame.rows_or_make()));
            let changed = canonical != shared.canonical;
            if changed {
                shared.canonical.clone_from(&canonical);
                shared.state.clone_from(&self.state);
            }
            (changed.then(|| shared.on_change.clone()).flatten(), shared.on_action.clone(), shared.on_frame.clone())
        };
        // Called with the shared state released: the listeners may call back into the handle.
        if let Some(on_change) = on_change {
            on_change(&canonical);
        }
        let actions = std::mem::take(&mut self.controls.requested);
        if let Some(on_action) = on_action {
            for action in actions {
                on_action(action.name());
            }
        }
        if let Some(on_frame) = on_frame {
            on_frame();
        }
    }
}
