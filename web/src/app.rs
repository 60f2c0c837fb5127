//! The eframe app: the views of the current state, drawn from the core's display lists by
//! the wgpu renderer (labels by egui), the controls and the live numbers.
//!
//! One frame, in order: apply a state queued by the page; continue or start a drag (from the
//! view rectangles of the previous frame, so nothing drawn this frame can disagree with the
//! state); the side panel's controls may change the state; then the report of the final
//! state is computed once, and the numbers panel, the views, `state()` and `layout()` all
//! come from that same state.

use eframe::egui;
use glam::DQuat;
use hypercam_core::report::report;
use hypercam_core::scene::{self, ViewKind};
use hypercam_core::state::{Rotation, State};
use hypercam_core::{hypersphere, quat};

use crate::drag::{self, Target};
use crate::shared::SharedRef;
use crate::{controls, labels, layout_json, numbers};

/// The most orientations the live trail keeps.
const TRAIL_LEN: usize = 48;
/// A new trail point is recorded when q has turned this far (radians) from the last one.
const TRAIL_STEP: f64 = 0.02;
/// Below this width (CSS px) the controls go under the views instead of beside them.
const NARROW: f32 = 760.0;

pub struct HypercamApp {
    shared: SharedRef,
    state: State,
    /// The recent path of q, shown on the hypersphere; ephemeral, so not part of the URL.
    trail: Vec<DQuat>,
    drag: Option<drag::Active>,
    /// A lesson's own drag in the world view (polar orbit, arcball-lesson drag), if any.
    lesson_drag: Option<crate::lesson_drag::Active>,
    /// The view rectangles of the last frame (points), for starting drags.
    rects: Vec<(ViewKind, egui::Rect)>,
    controls: controls::Controls,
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
        let mut app = HypercamApp {
            shared,
            state: State::default(),
            trail: Vec::new(),
            drag: None,
            lesson_drag: None,
            rects: Vec::new(),
            controls: controls::Controls::default(),
        };
        app.apply(initial, "URL");
        app
    }

    /// Applies a state string; on error keeps the current state and says why, naming the key.
    fn apply(&mut self, text: &str, source: &str) {
        let notice = match State::parse(text) {
            Ok(parsed) => {
                self.state = parsed.state;
                self.trail = std::mem::take(&mut self.state.trail);
                self.controls.reset_from(&self.state);
                let warnings: Vec<String> = parsed.warnings.iter().map(ToString::to_string).collect();
                if warnings.is_empty() { String::new() } else { format!("Ignored in the {source}: {}", warnings.join("; ")) }
            }
            Err(e) => format!("Bad state in the {source}: {e}. Showing the last good state instead."),
        };
        self.shared.borrow_mut().notice = notice;
    }

    /// Continues the drag in progress or starts one.
    fn handle_drag(&mut self, ctx: &egui::Context) {
        let rect_of = |k: ViewKind| self.rects.iter().find(|(kind, _)| *kind == k).map(|(_, r)| *r);
        let Some(world) = rect_of(ViewKind::World) else { return };
        // A lesson may show another view in the hypersphere's place: then there is no sphere to turn.
        let sphere = rect_of(ViewKind::Hypersphere).unwrap_or(egui::Rect::NOTHING);
        // A lesson's own mouse comes first; the live trail follows it.
        if self.drag.is_none() && ctx.input(|i| crate::lesson_drag::handle(i, &mut self.lesson_drag, world, &mut self.state)) {
            self.record_trail();
            return;
        }
        let started = ctx.input(|i| {
            if self.drag.is_none() { drag::begin(i, world, sphere, self.state.orientation(), self.state.sphere, self.state.arcball) } else { None }
        });
        if started.is_some() {
            self.drag = started;
        }
        let Some(mut active) = self.drag else { return };
        let (q, going_on) = ctx.input(|i| active.update(i));
        match active.target {
            Target::Camera => self.set_orientation(q),
            Target::Sphere => self.state.sphere = q,
        }
        self.drag = going_on.then_some(active);
    }

    /// Sets the camera's orientation in the current model (an interpolation becomes a free
    /// quaternion; the polar model keeps what it can, dropping the roll).
    fn set_orientation(&mut self, q: DQuat) {
        // A lesson's motion (q is the turned orientation) is folded into the model's values.
        (self.state.turn, self.state.replay) = (0.0, 0.0);
        self.controls.stop_animations();
        if self.state.interp.is_some() {
            self.state = self.state.with_model("quat").0;
        }
        // q comes from the drag's start, self.state.orientation(), which includes a held
        // arcball-lesson drag (p0, p1): it is folded in, not applied twice.
        self.state.ball_drag = None;
        self.state.rotation = match self.state.rotation {
            Rotation::Quat(_) => Rotation::Quat(q),
            _ => {
                let model = self.state.rotation.model();
                let mut s = self.state.clone();
                s.rotation = Rotation::Quat(q);
                s.with_model(model).0.rotation
            }
        };
        self.record_trail();
    }

    fn record_trail(&mut self) {
        let q = self.state.orientation();
        if self.trail.last().is_none_or(|last| quat::angle_between(*last, q) > TRAIL_STEP || quat::dot(*last, q) < 0.0) {
            self.trail.push(q);
            if self.trail.len() > TRAIL_LEN {
                self.trail.remove(0);
            }
        }
    }

    /// The state as drawn: with the live trail.
    fn drawn_state(&self) -> State {
        let mut s = self.state.clone();
        s.trail.clone_from(&self.trail);
        s
    }
}

impl eframe::App for HypercamApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        // The page's tests check that a panic is shown to the user instead of a frozen canvas.
        assert!(!self.shared.borrow().panic_requested, "a test panic, requested by the page");
        let pending = self.shared.borrow_mut().pending.take();
        if let Some(text) = pending {
            self.apply(&text, "state given");
        }
        self.handle_drag(&ctx);

        let narrow = ctx.content_rect().width() < NARROW;
        let before = self.state.clone();
        let notice = self.shared.borrow().notice.clone();
        // The lesson panels among the controls show the numbers of the state the frame began
        // with (after the drag). The controls may change the state: then the report is made
        // again, from the final state, for the numbers panel, `state()` and the views, and the
        // next frame is asked for, so the lesson panels catch up at once.
        let start_report = report(&self.state);
        let panel = |ui: &mut egui::Ui, app: &mut HypercamApp| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                if !notice.is_empty() {
                    ui.colored_label(egui::Color32::from_rgb(0xa0, 0x30, 0x10), &notice);
                    ui.separator();
                }
                if app.controls.show(ui, &mut app.state, &start_report) {
                    app.trail.clear();
                }
                // The live trail changes no number (and is not part of the URL): report the state.
                let remade;
                let report = if app.state == before {
                    &start_report
                } else {
                    ui.ctx().request_repaint();
                    remade = report(&app.state);
                    &remade
                };
                let shown = numbers::show(ui, report);
                let mut shared = app.shared.borrow_mut();
                shared.report = report.to_text();
                shared.numbers = shown;
            });
        };
        if narrow {
            egui::Panel::bottom("controls").resizable(true).default_size(280.0).show(ui, |ui| panel(ui, self));
        } else {
            egui::Panel::left("controls").resizable(true).default_size(310.0).show(ui, |ui| panel(ui, self));
        }
        if self.state != before && self.drag.map(|d| d.target) != Some(Target::Camera) {
            self.record_trail();
        }

        let state = self.drawn_state();
        egui::CentralPanel::default().frame(egui::Frame::NONE).show(ui, |ui| {
            let area = ui.max_rect();
            let painter = ui.painter();
            self.rects.clear();
            let mut sphere_view = None;
            for scene::Panel { view, rect: r } in scene::frame(&state, f64::from(area.width()), f64::from(area.height()), &[]) {
                let kind = view.kind;
                let rect = egui::Rect::from_min_size(area.min + egui::vec2(r.x as f32, r.y as f32), egui::vec2(r.w as f32, r.h as f32));
                crate::gpu::paint_view(painter, rect, &view, kind);
                labels::draw(painter, rect, &view);
                painter.rect_stroke(rect, 0.0, egui::Stroke::new(1.0, labels::color(hypercam_core::theme::PANEL_BORDER)), egui::StrokeKind::Inside);
                self.rects.push((kind, rect));
                if kind == ViewKind::Hypersphere {
                    sphere_view = Some((view, rect));
                }
            }
            let q_point = sphere_view.and_then(|(view, rect)| {
                let s = hypersphere::stereographic(state.orientation());
                let at = scene::sphere::marker_position(s)?;
                view.viewport(labels::rect(rect)).project(at).map(|p| [p.px.x, p.px.y])
            });
            let world = self.rects.iter().find(|(k, _)| *k == ViewKind::World).map(|(_, r)| *r);
            self.shared.borrow_mut().layout = layout_json::layout(&self.rects, world.map(drag::ball), q_point, &self.controls.buttons).to_text();
        });

        let canonical = self.state.to_string();
        let on_change = {
            let mut shared = self.shared.borrow_mut();
            shared.frames += 1;
            let changed = canonical != shared.canonical;
            if changed {
                shared.canonical.clone_from(&canonical);
            }
            changed.then(|| shared.on_change.clone()).flatten()
        };
        // Called with the shared state released: the listener may call back into the handle.
        if let Some(on_change) = on_change {
            on_change(&canonical);
        }
    }
}
