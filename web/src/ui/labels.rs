//! Display-list labels drawn by egui at their projected anchors (over the 3D picture, never
//! occluded, in the demo's font), through the core's one world-to-pixel mapping.

use eframe::egui;
use hypercam_core::display::{Align, Rgba};
use hypercam_core::scene::{View, caption};
use hypercam_core::viewport::Rect;

/// An egui colour from the core's (sRGB, straight alpha).
#[must_use]
pub fn color(c: Rgba) -> egui::Color32 {
    egui::Color32::from_rgba_unmultiplied(c.r, c.g, c.b, c.a)
}

/// The core's rectangle type from egui's (both in CSS px).
#[must_use]
pub fn rect(r: egui::Rect) -> Rect {
    Rect::new(f64::from(r.min.x), f64::from(r.min.y), f64::from(r.width()), f64::from(r.height()))
}

/// Draws the labels and the caption of `view` shown in `area` (the caption in the view's
/// palette's text colours, as the tiny-skia renderer draws it).
pub fn draw(painter: &egui::Painter, area: egui::Rect, view: &View) {
    let vp = view.viewport(rect(area));
    let painter = painter.with_clip_rect(area);
    for label in &view.list.labels {
        let Some(p) = vp.project(label.anchor) else { continue };
        let pos = egui::pos2(p.px.x as f32 + label.offset[0], p.px.y as f32 + label.offset[1]);
        let align = match label.align {
            Align::Left => egui::Align2::LEFT_CENTER,
            Align::Center => egui::Align2::CENTER_CENTER,
            Align::Right => egui::Align2::RIGHT_CENTER,
        };
        halo_text(&painter, pos, align, &label.text, label.size, color(label.color), color(view.background));
    }
    let n = view.caption.len();
    for (i, text) in view.caption.iter().enumerate() {
        let c = if i == 0 { view.palette.text } else { view.palette.text_muted };
        let at = caption::line_anchor(view.caption_corner, rect(area), n, i, 1.0);
        let pos = egui::pos2(at.x as f32, at.y as f32);
        halo_text(&painter, pos, egui::Align2::LEFT_CENTER, text, caption::EM, color(c), color(view.background));
    }
}

/// Text with a soft halo of the background behind it, so it reads over lines (as in the
/// snapshots).
fn halo_text(painter: &egui::Painter, pos: egui::Pos2, align: egui::Align2, text: &str, size: f32, fg: egui::Color32, bg: egui::Color32) {
    // Laid out once, painted five times: four offset copies in the background colour make
    // the halo, the fifth is the text.
    let galley = painter.layout_no_wrap(text.to_owned(), egui::FontId::proportional(size), fg);
    let top_left = align.anchor_size(pos, galley.size()).min;
    let halo = bg.gamma_multiply(0.8);
    for (dx, dy) in [(-1.0, 0.0), (1.0, 0.0), (0.0, -1.0), (0.0, 1.0)] {
        painter.galley_with_override_text_color(top_left + egui::vec2(dx, dy), galley.clone(), halo);
    }
    painter.galley(top_left, galley, fg);
}
