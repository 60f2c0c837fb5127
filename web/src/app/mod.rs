//! The eframe app: the views of the current state, drawn from the core's display lists by
//! the wgpu renderer (labels by egui), the controls and the live numbers.
//!
//! One frame is four steps, each in its own file, in this order:
//! 1. [`input`]: a state the page gave (queued by the handle), the look it asks for, then the
//!    keyboard, a two-finger gesture or a drag, from the view rectangles of the previous frame
//!    (so nothing drawn this frame can disagree with the state);
//! 2. [`controls`]: the side panel, the drawer or nothing (`panel=`), which may change the
//!    state; the report of the final state is made once ([`frame_report`]);
//! 3. [`scene`]: the views of that state, painted, and the layout the page reads;
//! 4. [`publish`]: the canonical state, the report and the numbers handed to the page, then
//!    its listeners called.
//!
//! The numbers panel, the views, `state()`, `numbers()` and `layout()` all come from the
//! same state.

use eframe::egui;
use glam::DQuat;
use hypercam_core::state::{Parsed, State, StateError};

use crate::host::shared::SharedRef;
use crate::input::{drag, touch};
use crate::lessons::Panels;
use crate::panel::controls::Controls;

mod controls;
mod frame_report;
mod input;
mod publish;
mod scene;

pub struct HypercamApp {
    shared: SharedRef,
    /// The state, whole as given (a given `trail=` is part of it, drawn and printed).
    state: State,
    /// The live trail: the recent path of q while the user turns the camera, drawn after the
    /// state's own trail; ephemeral, so not part of the URL (decision 20).
    trail: Vec<DQuat>,
    drag: Option<drag::Active>,
    /// The view rectangles of the last frame (points), for starting drags.
    rects: Vec<(hypercam_core::scene::ViewKind, egui::Rect)>,
    controls: Controls,
    /// The lessons' panels: their sections among the controls, their rows among the numbers,
    /// their own drags and players.
    lessons: Panels,
    /// Two fingers on the views (pinch and twist).
    touches: touch::Touches,
    /// With `panel=closed`: whether the controls drawer is open (not part of the URL: a slide
    /// opens with its views).
    drawer_open: bool,
    /// Whether the list of keys (`?`) is shown.
    help_open: bool,
    /// Lets a frame be drawn only when something changed (one frame per pointer move).
    gate: crate::host::repaint::RepaintGate,
}

impl HypercamApp {
    /// The app starting from `initial` (the URL hash); a bad string gives the default state
    /// and a notice naming the bad key.
    #[must_use]
    pub fn new(cc: &eframe::CreationContext<'_>, shared: SharedRef, initial: &str) -> HypercamApp {
        cc.egui_ctx.set_fonts(crate::ui::fonts::definitions());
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
            controls: Controls::default(),
            lessons: Panels::default(),
            touches: touch::Touches::default(),
            drawer_open: false,
            help_open: false,
            gate: crate::host::repaint::RepaintGate::install(&cc.egui_ctx),
        };
        app.apply(State::parse(initial), "URL");
        crate::ui::visuals::apply(&cc.egui_ctx, app.state.presentation.theme);
        app
    }

    /// Applies a parsed state string (parsed once, where it was given); on error keeps the
    /// current state and says why, naming the key.
    fn apply(&mut self, parsed: Result<Parsed, StateError>, source: &str) {
        let notice = match parsed {
            Ok(parsed) => {
                self.state = parsed.state;
                self.trail.clear();
                self.controls.forget_typing();
                self.lessons.stop_players();
                let warnings: Vec<String> = parsed.warnings.iter().map(ToString::to_string).collect();
                if warnings.is_empty() { String::new() } else { format!("Ignored in the {source}: {}", warnings.join("; ")) }
            }
            Err(e) => format!("Bad state in the {source}: {e}. Showing the last good state instead."),
        };
        self.shared.borrow_mut().notice = notice;
    }

    /// The look of this frame, from the state and the page: the theme, reduced motion, and
    /// `scale=` as egui's zoom (the UI and the views' text, lines and markers larger together:
    /// the views are laid out in points, as the core lays them out in CSS px).
    fn look(&self, ctx: &egui::Context) {
        crate::ui::visuals::apply(ctx, self.state.presentation.theme);
        crate::ui::animation::set_reduced_motion(ctx, self.shared.borrow().reduced_motion);
        let zoom = self.state.presentation.scale as f32;
        if ctx.zoom_factor() != zoom {
            ctx.set_zoom_factor(zoom);
            ctx.request_repaint();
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
        self.given();
        self.look(&ctx);
        self.input(&ctx);
        let (mode, report) = self.controls(ui, &ctx);
        let layout = self.scene(ui, &ctx, mode);
        self.publish(mode, report, layout);
    }
}
