//! The eframe app: the views of the current state, drawn from the core's display lists by
//! the wgpu renderer, with labels by egui.

use eframe::egui;
use hypercam_core::report::report;
use hypercam_core::scene::{self, ViewChoice};
use hypercam_core::state::State;

use crate::labels;
use crate::shared::SharedRef;

pub struct HypercamApp {
    shared: SharedRef,
    state: State,
}

impl HypercamApp {
    /// The app starting from `initial` (the URL hash); a bad string gives the default state
    /// and a notice naming the bad key.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, shared: SharedRef, initial: &str) -> HypercamApp {
        cc.egui_ctx.set_fonts(crate::fonts::definitions());
        cc.egui_ctx.set_visuals(egui::Visuals::light());
        if let Some(rs) = &cc.wgpu_render_state {
            crate::gpu::install(rs);
        }
        shared.borrow_mut().ctx = Some(cc.egui_ctx.clone());
        let mut app = HypercamApp { shared, state: State::default() };
        app.apply(initial);
        app
    }

    /// Applies a state string; on error keeps the current state and says why.
    fn apply(&mut self, text: &str) {
        match State::parse(text) {
            Ok(parsed) => {
                self.state = parsed.state;
                let notice = parsed.warnings.iter().map(ToString::to_string).collect::<Vec<_>>().join("; ");
                self.shared.borrow_mut().notice = notice;
            }
            Err(e) => self.shared.borrow_mut().notice = format!("Bad state in the URL, kept the previous one: {e}"),
        }
    }
}

impl eframe::App for HypercamApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let pending = self.shared.borrow_mut().pending.take();
        if let Some(text) = pending {
            self.apply(&text);
        }
        egui::CentralPanel::default().show(ui, |ui| {
            let area = ui.max_rect();
            let painter = ui.painter();
            for (kind, r) in scene::layout(ViewChoice::Both, f64::from(area.width()), f64::from(area.height()), self.state.lens.aspect) {
                let rect = egui::Rect::from_min_size(area.min + egui::vec2(r.x as f32, r.y as f32), egui::vec2(r.w as f32, r.h as f32));
                let view = scene::build(&self.state, kind, r.aspect());
                crate::gpu::paint_view(painter, rect, &view, kind);
                labels::draw(painter, rect, &view);
            }
        });
        let mut shared = self.shared.borrow_mut();
        shared.report = report(&self.state).to_text();
        shared.canonical = self.state.to_string();
        shared.frames += 1;
    }
}
