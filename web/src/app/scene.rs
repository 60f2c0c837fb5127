//! Step 3 of a frame: the views of the state after the controls (with the live trail), painted
//! by the gpu renderer with egui's labels over them, and the layout the page reads
//! (`layout()`: where each view, the ball, q and the buttons are).

use eframe::egui;
use hypercam_core::hypersphere;
use hypercam_core::presentation::PanelMode;
use hypercam_core::scene::{self, ViewKind};
use hypercam_core::viewport::Rect;

use super::HypercamApp;
use crate::host::layout_json;
use crate::input::drag;
use crate::ui::labels;

/// The corner the controls button takes with `panel=closed`, points.
const BUTTON_CORNER: (f32, f32) = (120.0, 40.0);

impl HypercamApp {
    /// Paints the views in the central area and returns the frame's layout.
    pub(super) fn scene(&mut self, ui: &mut egui::Ui, ctx: &egui::Context, mode: PanelMode) -> layout_json::Frame {
        // What the page's link and the controls button cover at the top right: captions clear it.
        let zoom = ctx.zoom_factor();
        let corner = match mode {
            PanelMode::Open => None,
            PanelMode::Closed => Some(BUTTON_CORNER),
            PanelMode::None => self.shared.borrow().corner.map(|(w, h)| (w / zoom, h / zoom)),
        };
        let state = self.drawn_state();
        let reduced_motion = self.shared.borrow().reduced_motion;
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                let area = ui.max_rect();
                let painter = ui.painter();
                self.rects.clear();
                let panels: Vec<(egui::Rect, scene::View)> =
                    scene::frame(&state, f64::from(area.width()), f64::from(area.height()), &reserved(area, corner))
                        .into_iter()
                        .map(|scene::Panel { view, rect: r }| {
                            (egui::Rect::from_min_size(area.min + egui::vec2(r.x as f32, r.y as f32), egui::vec2(r.w as f32, r.h as f32)), view)
                        })
                        .collect();
                // The pictures of views that do not overlap are painted by one callback (one
                // blit pipeline switch in egui's pass, not one per view), then their labels.
                let rects: Vec<egui::Rect> = panels.iter().map(|(rect, _)| *rect).collect();
                for run in crate::gpu::groups(&rects) {
                    let group: Vec<(egui::Rect, &scene::View)> = panels[run.clone()].iter().map(|(rect, view)| (*rect, view)).collect();
                    crate::gpu::paint_views(painter, &group);
                    for &(rect, view) in &group {
                        labels::draw(painter, rect, view);
                        // Clipped to the view as its labels are: one clip rectangle, so egui
                        // tessellates the labels and the border into one mesh (one draw, not two).
                        let border = egui::Stroke::new(view.palette.line_scale, labels::color(view.palette.panel_border));
                        painter.with_clip_rect(rect).rect_stroke(rect, 0.0, border, egui::StrokeKind::Inside);
                        self.rects.push((view.kind, rect));
                    }
                }
                let sphere_view = panels.into_iter().rfind(|(_, view)| view.kind == ViewKind::Hypersphere).map(|(rect, view)| (view, rect));
                let q_point = sphere_view.and_then(|(view, rect)| {
                    let s = hypersphere::stereographic(state.orientation());
                    let at = scene::sphere::marker_position(s)?;
                    view.viewport(labels::rect(rect)).project(at).map(|p| [p.px.x, p.px.y])
                });
                let world = self.rects.iter().find(|(k, _)| *k == ViewKind::World).map(|(_, r)| *r);
                layout_json::Frame {
                    zoom,
                    panel: mode,
                    reduced_motion,
                    views: self.rects.clone(),
                    ball: world.map(drag::ball),
                    q_point,
                    buttons: self.controls.buttons.clone(),
                    said: self.controls.said.clone(),
                }
            })
            .inner
    }
}

/// The corner of the views at the top right that `corner` (width, height in points) covers, in
/// the views' own coordinates: captions keep clear of it.
fn reserved(area: egui::Rect, corner: Option<(f32, f32)>) -> Vec<Rect> {
    corner.map(|(w, h)| Rect::new(f64::from(area.width() - w), 0.0, f64::from(w), f64::from(h))).into_iter().collect()
}
