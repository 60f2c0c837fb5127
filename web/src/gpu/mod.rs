//! The wgpu renderer of the core's display lists, inside egui (paint callbacks).
//! HELPER-OWNED STUB: replaced by the full implementation.

use eframe::{egui, egui_wgpu};
use hypercam_core::scene::{View, ViewKind};

/// Creates the pipelines once and stores them in egui-wgpu's callback resources.
pub fn install(render_state: &egui_wgpu::RenderState) {
    let _ = render_state;
}

/// Paints `view` into `rect` (egui points = CSS px) as a paint callback; `key` names the view
/// so that its offscreen targets are kept between frames.
pub fn paint_view(painter: &egui::Painter, rect: egui::Rect, view: &View, key: ViewKind) {
    let _ = (painter, rect, view, key);
}
