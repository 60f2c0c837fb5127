//! Step 2 of a frame: the controls and the numbers (the side panel, the bottom panel under
//! narrow views, the drawer with `panel=closed`, or nothing with `panel=none`), and the list
//! of keys. The controls may change the state; the numbers are of the state after them.

use eframe::egui;
use hypercam_core::presentation::PanelMode;

use super::HypercamApp;
use super::frame_report::FrameReport;
use crate::input::keys;
use crate::panel::numbers;
use crate::ui::labels;

/// Below this width (CSS px) an open panel goes under the views instead of beside them.
const NARROW: f32 = 760.0;
/// The widest the controls drawer gets, points (at most 90% of the page).
const DRAWER_WIDTH: f32 = 340.0;

impl HypercamApp {
    /// The panel as `panel=` and the page's size say, then the keys' list; returns how the
    /// panel was shown and the report of the state after the controls.
    pub(super) fn controls(&mut self, ui: &mut egui::Ui, ctx: &egui::Context) -> (PanelMode, FrameReport) {
        let screen = ctx.content_rect();
        let css = screen.size() * ctx.zoom_factor();
        let mode = PanelMode::resolve(self.state.presentation.panel, f64::from(css.x), f64::from(css.y));
        let before = self.state.clone();
        let notice = self.shared.borrow().notice.clone();
        self.controls.conventions.module.clone_from(&self.shared.borrow().conventions);
        // The lesson panels among the controls show the numbers of the state the frame began
        // with (after the drag); if the controls change it, the report is made again from the
        // final state for the numbers, `state()` and the views.
        let mut frame = FrameReport::new(&self.state, self.lessons.rows(&self.state), self.controls.exercise.hides(&self.state));
        self.controls.buttons.clear();
        match mode {
            PanelMode::Open if css.x < NARROW => {
                egui::Panel::bottom("controls-bottom").resizable(true).default_size(280.0).show(ui, |ui| self.panel(ui, &mut frame, &notice));
            }
            PanelMode::Open => {
                egui::Panel::left("controls-side").resizable(true).default_size(310.0).show(ui, |ui| self.panel(ui, &mut frame, &notice));
            }
            PanelMode::Closed => self.drawer(ctx, screen, &mut frame, &notice),
            PanelMode::None => {}
        }
        self.help(ctx);
        if self.state != before && self.drag.map(|d| d.target) != Some(crate::input::drag::Target::Camera) {
            self.record_trail();
        }
        (mode, frame)
    }

    /// The controls, then the numbers, in a scroll area.
    fn panel(&mut self, ui: &mut egui::Ui, frame: &mut FrameReport, notice: &str) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            if !notice.is_empty() {
                ui.colored_label(labels::color(self.state.presentation.theme.palette().alert), notice);
                ui.separator();
            }
            let before = self.state.clone();
            if self.controls.show(ui, &mut self.state, &frame.report, &mut self.lessons) {
                self.trail.clear();
            }
            if self.state != before {
                // The lesson panels showed the numbers of the state the frame began with: they
                // catch up at the next frame.
                ui.ctx().request_repaint();
                let hidden = self.controls.exercise.hides(&self.state);
                frame.remake(&self.state, self.lessons.rows(&self.state), hidden);
            }
            numbers::show(ui, frame.rows(), self.state.presentation.theme.palette());
        });
    }

    /// `panel=closed`: the button that opens and closes the drawer, at the top right, and the
    /// drawer of controls over the left of the views.
    fn drawer(&mut self, ctx: &egui::Context, screen: egui::Rect, frame: &mut FrameReport, notice: &str) {
        let label = if self.drawer_open { "× Close" } else { "▤ Controls" };
        let button = egui::Area::new(egui::Id::unique("controls-button"))
            .anchor(egui::Align2::RIGHT_TOP, egui::vec2(-8.0, 8.0))
            .order(egui::Order::Foreground)
            .show(ctx, |ui| ui.button(label).on_hover_text("The controls and the numbers"))
            .inner;
        if button.clicked() {
            self.drawer_open = !self.drawer_open;
        }
        if self.drawer_open {
            let width = DRAWER_WIDTH.min(0.9 * screen.width());
            egui::Area::new(egui::Id::unique("controls-drawer")).fixed_pos(screen.min).order(egui::Order::Middle).show(ctx, |ui| {
                let look = egui::Frame::side_top_panel(ui.style());
                let margin = look.total_margin().sum();
                look.show(ui, |ui| {
                    ui.set_width(width - margin.x);
                    ui.set_height(screen.height() - margin.y);
                    self.panel(ui, frame, notice);
                });
            });
        }
        // After the panel, which lists its own buttons afresh.
        self.controls.buttons.push(("controls", button.rect));
    }

    /// The list of keys (`?`).
    fn help(&mut self, ctx: &egui::Context) {
        let shown = egui::Window::new("Keys")
            .open(&mut self.help_open)
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
            .show(ctx, |ui| {
                ui.label("With the picture focused (click it):");
                egui::Grid::new("keys").num_columns(2).spacing([16.0, 6.0]).show(ui, |ui| {
                    for (keys, what) in keys::HELP {
                        ui.strong(*keys);
                        ui.label(*what);
                        ui.end_row();
                    }
                });
            });
        if let Some(window) = shown {
            self.controls.buttons.push(("keys", window.response.rect));
        }
    }
}
