//! The eframe app: the views of the current state, drawn from the core's display lists by
//! the wgpu renderer (labels by egui), the controls and the live numbers.
//!
//! One frame, in order: apply a state queued by the page; the keyboard, a two-finger gesture,
//! or a drag (from the view rectangles of the previous frame, so nothing drawn this frame can
//! disagree with the state); the controls (beside the views, in a drawer over them, or not at
//! all: `panel=`) may change the state; then the report of the final state is computed once,
//! and the numbers panel, the views, `state()`, `numbers()` and `layout()` all come from that
//! same state.

use std::rc::Rc;

use eframe::egui;
use glam::DQuat;
use hypercam_core::presentation::PanelMode;
use hypercam_core::report::{self, Report};
use hypercam_core::scene::{self, ViewKind};
use hypercam_core::state::{Parsed, State, StateError};
use hypercam_core::viewport::Rect;
use hypercam_core::{hypersphere, quat};

use crate::drag::{self, Target};
use crate::lessons::RowsFn;
use crate::shared::SharedRef;
use crate::{controls, keys, labels, layout_json, numbers, touch};

/// The most orientations the live trail keeps.
const TRAIL_LEN: usize = 48;
/// A new trail point is recorded when q has turned this far (radians) from the last one.
const TRAIL_STEP: f64 = 0.02;
/// Below this width (CSS px) an open panel goes under the views instead of beside them.
const NARROW: f32 = 760.0;
/// The corner the controls button takes with `panel=closed`, points.
const BUTTON_CORNER: (f32, f32) = (120.0, 40.0);
/// The widest the controls drawer gets, points (at most 90% of the page).
const DRAWER_WIDTH: f32 = 340.0;

pub struct HypercamApp {
    shared: SharedRef,
    /// The state, whole as given (a given `trail=` is part of it, drawn and printed).
    state: State,
    /// The live trail: the recent path of q while the user turns the camera, drawn after the
    /// state's own trail; ephemeral, so not part of the URL (decision 20).
    trail: Vec<DQuat>,
    drag: Option<drag::Active>,
    /// The view rectangles of the last frame (points), for starting drags.
    rects: Vec<(ViewKind, egui::Rect)>,
    controls: controls::Controls,
    /// Two fingers on the views (pinch and twist).
    touches: touch::Touches,
    /// With `panel=closed`: whether the controls drawer is open (not part of the URL: a slide
    /// opens with its views).
    drawer_open: bool,
    /// Whether the list of keys (`?`) is shown.
    help_open: bool,
    /// Lets a frame be drawn only when something changed (one frame per pointer move).
    gate: crate::repaint::RepaintGate,
}

impl HypercamApp {
    /// The app starting from `initial` (the URL hash); a bad string gives the default state
    /// and a notice naming the bad key.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, shared: SharedRef, initial: &str) -> HypercamApp {
        cc.egui_ctx.set_fonts(crate::fonts::definitions());
        // `scale=` is the zoom (set each frame from the state); Ctrl +/- stay the browser's.
        cc.egui_ctx.options_mut(|o| o.zoom_with_keyboard = false);
        if let Some(rs) = &cc.wgpu_render_state {
            crate::gpu::install(rs);
        }
        shared.borrow_mut().ctx = Some(cc.egui_ctx.clone());
        let mut app = HypercamApp {
            shared,
            state: State::default(),
            trail: Vec::new(),
            drag: None,
            rects: Vec::new(),
            controls: controls::Controls::default(),
            touches: touch::Touches::default(),
            drawer_open: false,
            help_open: false,
            gate: crate::repaint::RepaintGate::install(&cc.egui_ctx),
        };
        app.apply(State::parse(initial), "URL");
        crate::visuals::apply(&cc.egui_ctx, app.state.presentation.theme);
        app
    }

    /// Applies a parsed state string (parsed once, where it was given); on error keeps the
    /// current state and says why, naming the key.
    fn apply(&mut self, parsed: Result<Parsed, StateError>, source: &str) {
        let notice = match parsed {
            Ok(parsed) => {
                self.state = parsed.state;
                self.trail.clear();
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
        // What a press turns is said by the view under it (`Target::of`), among the views drawn.
        let Some(camera) = Target::Camera.view(&self.rects) else { return };
        let sphere = Target::Sphere.view(&self.rects).unwrap_or(egui::Rect::NOTHING);
        // A lesson's own mouse is in the world view.
        let world = self.rects.iter().find(|(kind, _)| *kind == ViewKind::World).map(|(_, r)| *r);
        // A press on something over the views (the drawer, the controls button, the keys) is
        // theirs, not a drag's.
        let press = ctx.input(|i| i.pointer.press_origin());
        let over_views = press.and_then(|p| ctx.layer_id_at(p)).is_some_and(|l| l.order != egui::Order::Background);
        if over_views && self.drag.is_none() && !self.controls.lesson_dragging() {
            return;
        }
        // A lesson's own mouse comes first (in its world view); the live trail follows it.
        if self.drag.is_none()
            && let Some(world) = world
            && ctx.input(|i| self.controls.lesson_pointer(i, world, &mut self.state))
        {
            self.record_trail();
            return;
        }
        let started = ctx.input(|i| {
            if self.drag.is_none() { drag::begin(i, camera, sphere, self.state.orientation(), self.state.sphere, self.state.arcball) } else { None }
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

    /// The keys of this frame (with the canvas focused and no text field editing).
    fn handle_keys(&mut self, ctx: &egui::Context) {
        for command in keys::commands(ctx) {
            match command {
                keys::Command::Turn { axis, deg } => self.set_orientation(keys::turned(self.state.orientation(), axis, deg)),
                keys::Command::Nearer(nearer) => {
                    let d = keys::stepped(self.state.distance(), nearer);
                    keys::set_distance(&mut self.state, d);
                }
                keys::Command::Reset => {
                    self.set_orientation(DQuat::IDENTITY);
                    keys::set_distance(&mut self.state, State::default().dist);
                }
                keys::Command::Help => self.help_open = !self.help_open,
                keys::Command::Page(action) => self.controls.requested.push(action),
            }
        }
    }

    /// Two fingers on the views: pinch and twist, from the gesture's start. True while a
    /// gesture goes on (one finger's arcball drag must not run then).
    fn handle_touch(&mut self, ctx: &egui::Context) -> bool {
        let area = self.rects.iter().map(|(_, r)| *r).reduce(|a, b| a.union(b)).unwrap_or(egui::Rect::NOTHING);
        let (q, d) = (self.state.orientation(), self.state.distance());
        let pose = ctx.input(|i| self.touches.update(&i.events, area, || (q, d)));
        let Some(pose) = pose else { return self.touches.gesture() };
        // The second finger ends the first one's drag where it got to.
        self.drag = None;
        self.controls.end_lesson_drags();
        self.set_orientation(pose.q);
        keys::set_distance(&mut self.state, pose.distance);
        true
    }

    /// Turns the camera to `q` in the current model ([`State::with_orientation`]: a drag, a key
    /// or a gesture); the players pause, and the live trail follows.
    fn set_orientation(&mut self, q: DQuat) {
        let next = self.state.with_orientation(q);
        if next == self.state {
            return;
        }
        self.state = next;
        self.controls.stop_animations();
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

    /// The state as drawn: its own trail, then the live trail.
    fn drawn_state(&self) -> State {
        let mut s = self.state.clone();
        s.trail.extend_from_slice(&self.trail);
        s
    }
}

/// The report of one frame: of the state the frame began with (the lesson panels among the
/// controls show it), made again if the controls changed the state, with the state it is of
/// (the lessons' numbers and the JSON are of that state), and the numbers' rows of the latest,
/// made once if the panel shows them, or when the page reads them.
struct FrameReport {
    state: State,
    report: Report,
    /// The rows the state's lesson adds to the numbers.
    lesson_rows: Option<RowsFn>,
    rows: Option<Vec<(String, String)>>,
}

impl FrameReport {
    fn new(state: &State, lesson_rows: Option<RowsFn>) -> FrameReport {
        FrameReport { state: state.clone(), report: Report::new(state), lesson_rows, rows: None }
    }

    /// The controls changed the state: its report again (and its rows, when asked for).
    fn remake(&mut self, state: &State, lesson_rows: Option<RowsFn>) {
        *self = FrameReport::new(state, lesson_rows);
    }

    fn rows(&mut self) -> &[(String, String)] {
        if self.rows.is_none() {
            self.rows = Some(numbers::rows(&self.report, &self.state, self.lesson_rows));
        }
        self.rows.as_deref().unwrap_or_default()
    }

    /// The numbers' rows, made now if the panel did not ask for them (`numbers()`).
    fn rows_or_make(&self) -> std::borrow::Cow<'_, [(String, String)]> {
        match &self.rows {
            Some(rows) => std::borrow::Cow::Borrowed(rows),
            None => std::borrow::Cow::Owned(numbers::rows(&self.report, &self.state, self.lesson_rows)),
        }
    }

    /// The report's JSON text (`state()`).
    fn json(&self) -> String {
        report::json(&self.state, &self.report).to_text()
    }
}

impl HypercamApp {
    /// The controls and the numbers (the side panel, the bottom panel or the drawer). The
    /// controls may change the state; the numbers are of the state after them.
    fn panel(&mut self, ui: &mut egui::Ui, frame: &mut FrameReport, notice: &str) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            if !notice.is_empty() {
                ui.colored_label(labels::color(self.state.presentation.theme.palette().alert), notice);
                ui.separator();
            }
            let before = self.state.clone();
            if self.controls.show(ui, &mut self.state, &frame.report) {
                self.trail.clear();
            }
            if self.state != before {
                // The lesson panels showed the numbers of the state the frame began with: they
                // catch up at the next frame.
                ui.ctx().request_repaint();
                frame.remake(&self.state, self.controls.lesson_rows(&self.state));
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

impl eframe::App for HypercamApp {
    fn raw_input_hook(&mut self, _ctx: &egui::Context, raw_input: &mut egui::RawInput) {
        self.gate.admit(raw_input);
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.gate.pass_started(ui.ctx());
        let ctx = ui.ctx().clone();
        // The page's tests check that a panic is shown to the user instead of a frozen canvas.
        assert!(!self.shared.borrow().panic_requested, "a test panic, requested by the page");
        let pending = self.shared.borrow_mut().pending.take();
        if let Some(parsed) = pending {
            // A state given mid-drag ends the drag: the drag would otherwise overwrite it at once.
            self.drag = None;
            self.controls.end_lesson_drags();
            self.apply(Ok(parsed), "state given");
        }
        crate::visuals::apply(&ctx, self.state.presentation.theme);
        let reduced_motion = self.shared.borrow().reduced_motion;
        crate::animation::set_reduced_motion(&ctx, reduced_motion);
        // `scale=`: egui's zoom makes the UI and the views' text, lines and markers larger
        // together (the views are laid out in points, as the core lays them out in CSS px).
        let zoom = self.state.presentation.scale as f32;
        if ctx.zoom_factor() != zoom {
            ctx.set_zoom_factor(zoom);
            ctx.request_repaint();
        }
        self.handle_keys(&ctx);
        if !self.handle_touch(&ctx) {
            self.handle_drag(&ctx);
        }

        let screen = ctx.content_rect();
        let css = screen.size() * ctx.zoom_factor();
        let mode = PanelMode::resolve(self.state.presentation.panel, f64::from(css.x), f64::from(css.y));
        let before = self.state.clone();
        let notice = self.shared.borrow().notice.clone();
        // The lesson panels among the controls show the numbers of the state the frame began
        // with (after the drag); if the controls change it, the report is made again from the
        // final state for the numbers, `state()` and the views.
        let mut frame = FrameReport::new(&self.state, self.controls.lesson_rows(&self.state));
        self.controls.buttons.clear();
        match mode {
            PanelMode::Open if css.x < NARROW => {
                egui::Panel::bottom("controls-bottom").resizable(true).default_size(280.0).show(ui, |ui| self.panel(ui, &mut frame, &notice));
            }
            PanelMode::Open => {
                egui::Panel::left("controls-side").resizable(true).default_size(310.0).show(ui, |ui| self.panel(ui, &mut frame, &notice));
            }
            PanelMode::Closed => self.drawer(&ctx, screen, &mut frame, &notice),
            PanelMode::None => {}
        }
        self.help(&ctx);
        if self.state != before && self.drag.map(|d| d.target) != Some(Target::Camera) {
            self.record_trail();
        }

        // What the page's link and the controls button cover at the top right: captions clear it.
        let zoom = ctx.zoom_factor();
        let corner = match mode {
            PanelMode::Open => None,
            PanelMode::Closed => Some(BUTTON_CORNER),
            PanelMode::None => self.shared.borrow().corner.map(|(w, h)| (w / zoom, h / zoom)),
        };
        let state = self.drawn_state();
        egui::CentralPanel::default().frame(egui::Frame::NONE).show(ui, |ui| {
            let area = ui.max_rect();
            let reserved: Vec<Rect> =
                corner.map(|(w, h)| Rect::new(f64::from(area.width() - w), 0.0, f64::from(w), f64::from(h))).into_iter().collect();
            let painter = ui.painter();
            self.rects.clear();
            let mut sphere_view = None;
            for scene::Panel { view, rect: r } in scene::frame(&state, f64::from(area.width()), f64::from(area.height()), &reserved) {
                let kind = view.kind;
                let rect = egui::Rect::from_min_size(area.min + egui::vec2(r.x as f32, r.y as f32), egui::vec2(r.w as f32, r.h as f32));
                crate::gpu::paint_view(painter, rect, &view, kind);
                labels::draw(painter, rect, &view);
                let border = egui::Stroke::new(view.palette.line_scale, labels::color(view.palette.panel_border));
                painter.rect_stroke(rect, 0.0, border, egui::StrokeKind::Inside);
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
            let layout = layout_json::Frame {
                zoom,
                panel: mode,
                reduced_motion,
                views: self.rects.clone(),
                ball: world.map(drag::ball),
                q_point,
                buttons: self.controls.buttons.clone(),
            };
            self.shared.borrow_mut().layout.set(move || layout.to_json().to_text());
        });

        let canonical = self.state.to_string();
        let (on_change, on_action, on_frame) = {
            let mut shared = self.shared.borrow_mut();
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
