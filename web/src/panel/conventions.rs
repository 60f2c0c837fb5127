//! The conventions view (issue 22): the camera as scipy, Eigen, three.js, Blender, OpenCV,
//! COLMAP… write it, each with code that builds it in that library; the fields that take a
//! system's own numbers (its quaternion, its Euler angles); and "Which convention is this?".
//!
//! Its openness is the state's: `conv=` opens it (on one system, or on all), opening it writes
//! `conv=all` and closing it removes the key, so a shared link opens it as it was. Closed, it is
//! one header: its body is not laid out (a drag frame pays nothing for it).
//!
//! The code and the answers to "Which convention is this?" are the conventions module's
//! ([`crate::host::conventions`]), which the page loads the first time they are shown: until it
//! has, the view says so and asks for it (its numbers and typed fields need none of it).

use std::rc::Rc;

use eframe::egui;
use hypercam_core::conventions::read::{self, ReadError};
use hypercam_core::conventions::{Entry, QuatOrder, SYSTEMS, System, entry};
use hypercam_core::presentation::Conv;
use hypercam_core::state::{Rotation, State};

use crate::host::conventions::Module;
use crate::ui::labels;
use crate::ui::rows::DECIMALS;

/// The lecture's conventions in one paragraph: what every number of the lecture's side means.
pub const LECTURE: &str = "The lecture's: right-handed, Y up; the camera looks down its −Z with +Y up; q turns camera-local \
     vectors into the world, written w, x, y, z; Hamilton's product (kj = −i).";

/// The page that states them, with every system's table, on the page's own origin.
pub const STATEMENT: &str = "conventions.html";

/// What the view remembers between frames: the typed fields and their last error, and the
/// "Which convention is this?" pair and its answer.
#[derive(Default)]
pub struct ConventionsView {
    quat: String,
    euler: String,
    error: String,
    which_quat: String,
    which_beside: String,
    /// The answer shown, in sentences; asked for while the module was loading (shown once it is).
    answer: Option<Vec<String>>,
    asked: bool,
    /// The conventions module, once the page handed it over (the app sets it each frame).
    pub module: Option<Rc<Module>>,
    /// The snippets made for the current state, by system (`conv=all` may show several), made
    /// again only when the state changes.
    snippets: Vec<(String, &'static str, crate::host::conventions::Made)>,
    /// Whether the view needs the module and has not asked for it yet this time.
    wants: bool,
}

impl ConventionsView {
    /// The view, a collapsing section; its openness is `conv=`'s. Its fields and buttons go to
    /// `buttons`, and what it answered to `said`, for the page's `layout()`. True when the page
    /// should load the conventions module (once, until the view is closed and opened again: a
    /// load that failed, said in the page's notice, is then tried again).
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        state: &mut State,
        buttons: &mut Vec<(&'static str, egui::Rect)>,
        said: &mut Vec<(&'static str, String)>,
    ) -> bool {
        self.wants = false;
        let open = state.presentation.conv.is_some();
        let shown = egui::CollapsingHeader::new("Conventions: scipy, Eigen, OpenCV, COLMAP…")
            .id_salt("conventions")
            .open(Some(open))
            .show(ui, |ui| self.body(ui, state, buttons, said));
        buttons.push(("conventions", shown.header_response.rect));
        if shown.header_response.clicked() {
            state.presentation.conv = if open { None } else { Some(Conv::All) };
        }
        let ask = self.wants && self.module.is_none() && !self.asked;
        self.asked = (self.asked || ask) && state.presentation.conv.is_some();
        ask
    }

    fn body(&mut self, ui: &mut egui::Ui, state: &mut State, buttons: &mut Vec<(&'static str, egui::Rect)>, said: &mut Vec<(&'static str, String)>) {
        let Some(conv) = state.presentation.conv else { return };
        ui.label(LECTURE);
        ui.hyperlink_to("Hypercam's conventions, and every system's", STATEMENT)
            .on_hover_text("The lecture's conventions and the table of systems, with their sources");
        let mut chosen = conv;
        egui::ComboBox::from_label("speak").selected_text(conv.name()).show_ui(ui, |ui| {
            for name in Conv::NAMES {
                if let Some(c) = Conv::parse(name) {
                    ui.selectable_value(&mut chosen, c, name);
                }
            }
        });
        if chosen != conv {
            state.presentation.conv = Some(chosen);
            self.error.clear();
        }
        match chosen {
            Conv::One(system) => {
                let e = entry(system, state);
                details(ui, &e, state.presentation.theme.palette());
                if let Some(code) = self.code(ui, state, system, buttons) {
                    said.push(("conv-snippet", code));
                }
                self.typed(ui, state, system, buttons);
                if !self.error.is_empty() {
                    said.push(("conv-error", self.error.clone()));
                }
            }
            Conv::All => {
                ui.label("Each system: open it to see its numbers and code, or speak it (the numbers panel then does too).");
                for system in SYSTEMS {
                    egui::CollapsingHeader::new(system.name).id_salt(("conventions system", system.name)).show(ui, |ui| {
                        if ui.small_button(format!("Speak {}", system.name)).clicked() {
                            state.presentation.conv = Some(Conv::One(system));
                        }
                        details(ui, &entry(system, state), state.presentation.theme.palette());
                        self.code(ui, state, system, &mut Vec::new());
                    });
                }
            }
        }
        ui.separator();
        if let Some(answer) = self.which(ui, buttons) {
            said.push(("which-answer", answer));
        }
    }

    /// The fields that take the system's own numbers: a quaternion as it prints one, and its
    /// Euler angles; Enter turns the camera there (the state keeps the lecture's q).
    fn typed(&mut self, ui: &mut egui::Ui, state: &mut State, system: &'static System, buttons: &mut Vec<(&'static str, egui::Rect)>) {
        if state.interp.is_some() {
            ui.label("Here the camera follows the interpolation: its keys a and b are the lecture's quaternions.");
            return;
        }
        let near = state.orientation();
        let order = system.quat_order.words();
        ui.label(format!("Paste q as {} prints it ({order}):", system.name));
        let field =
            ui.add(egui::TextEdit::singleline(&mut self.quat).hint_text(format!("e.g. [{}]", hint(system.quat_order))).desired_width(f32::INFINITY));
        buttons.push(("conv-quat", field.rect));
        if entered(ui, &field) {
            self.apply(state, read::exactly::<4>(&self.quat, "q").and_then(|c| read::quaternion(system, c, near)));
        }
        if let Some(e) = system.euler {
            let axes: Vec<String> = e.order.axes().iter().map(|a| a.letter().to_string()).collect();
            ui.label(format!("Paste its Euler angles, degrees ({}, {}):", axes.join(", "), turned(e.intrinsic)));
            let field = ui.add(egui::TextEdit::singleline(&mut self.euler).hint_text("e.g. 10, 20, 30").desired_width(f32::INFINITY));
            buttons.push(("conv-euler", field.rect));
            if entered(ui, &field) {
                self.apply(state, read::exactly::<3>(&self.euler, "Euler angles").and_then(|d| read::euler(system, d, near)));
            }
        }
        if !self.error.is_empty() {
            ui.colored_label(labels::color(state.presentation.theme.palette().alert), &self.error);
        }
    }

    fn apply(&mut self, state: &mut State, q: Result<glam::DQuat, ReadError>) {
        match q {
            Ok(q) => {
                state.rotation = Rotation::Quat(q);
                self.error.clear();
            }
            Err(e) => self.error = e.to_string(),
        }
    }

    /// "Which convention is this?": a quaternion and, beside it, a matrix, Euler angles or a
    /// COLMAP line, and the systems in which they agree. Returns the answer shown, if any.
    fn which(&mut self, ui: &mut egui::Ui, buttons: &mut Vec<(&'static str, egui::Rect)>) -> Option<String> {
        ui.strong("Which convention is this?");
        ui.label("A quaternion your code printed:");
        let q = ui.add(
            egui::TextEdit::singleline(&mut self.which_quat).hint_text(format!("e.g. [{}]", hint(QuatOrder::Xyzw))).desired_width(f32::INFINITY),
        );
        buttons.push(("which-quat", q.rect));
        ui.label("and beside it its matrix (9 numbers, row by row), its Euler angles (3) or a line of COLMAP's images.txt:");
        let beside = ui.add(egui::TextEdit::multiline(&mut self.which_beside).desired_rows(3).desired_width(f32::INFINITY));
        buttons.push(("which-beside", beside.rect));
        let check = ui.button("Which?");
        buttons.push(("which-check", check.rect));
        if check.clicked() || entered(ui, &q) {
            // Asked while the module loads: answered when it is here.
            self.answer = Some(Vec::new());
        }
        if self.answer.as_ref().is_some_and(Vec::is_empty) {
            match &self.module {
                Some(m) => self.answer = Some((m.which)(&self.which_quat, &self.which_beside)),
                None => {
                    self.wants = true;
                    ui.label("Loading the conventions module…");
                    return None;
                }
            }
        }
        let lines = self.answer.as_ref()?;
        for line in lines {
            ui.label(line);
        }
        Some(lines.join(" "))
    }

    /// The code that builds this camera in `system`'s library and prints it, with a Copy
    /// button: the conventions module's, made again when the state changes.
    fn code(&mut self, ui: &mut egui::Ui, state: &State, system: &'static System, buttons: &mut Vec<(&'static str, egui::Rect)>) -> Option<String> {
        let Some(module) = self.module.clone() else {
            self.wants = true;
            ui.label("Loading the code…");
            return None;
        };
        let canonical = state.to_string();
        self.snippets.retain(|(s, _, _)| *s == canonical);
        if !self.snippets.iter().any(|(_, n, _)| *n == system.name) {
            self.snippets.push((canonical.clone(), system.name, (module.snippet)(&canonical, system.name)));
        }
        let (_, _, made) = self.snippets.iter().find(|(_, n, _)| *n == system.name)?;
        match made {
            Err(why) => {
                ui.label(format!("No code: {why}"));
                None
            }
            Ok((language, code)) => {
                let muted = labels::color(state.presentation.theme.palette().text_muted);
                ui.horizontal(|ui| {
                    ui.label(egui::RichText::new(format!("{language} that builds it and prints the matrix:")).color(muted));
                    let copy = ui.small_button("Copy");
                    buttons.push(("conv-copy", copy.rect));
                    if copy.clicked() {
                        ui.ctx().copy_text(code.clone());
                    }
                });
                let mut text = code.as_str();
                egui::ScrollArea::horizontal().id_salt(("snippet", system.name)).show(ui, |ui| {
                    ui.add(egui::TextEdit::multiline(&mut text).code_editor().desired_width(f32::INFINITY));
                });
                Some(code.clone())
            }
        }
    }
}

/// Whether Enter was pressed in `field` (it loses the focus then).
fn entered(ui: &egui::Ui, field: &egui::Response) -> bool {
    field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter))
}

/// An example quaternion in `o`'s order, as a library prints it.
fn hint(o: QuatOrder) -> String {
    o.components(glam::DQuat::from_xyzw(0.1026, 0.3078, -0.2052, 0.9234)).map(|v| v.to_string()).join(", ")
}

fn turned(intrinsic: bool) -> &'static str {
    if intrinsic { "about the turned axes" } else { "about the fixed axes" }
}

/// What `e`'s system writes: its words (order, world, camera, direction), its numbers and the
/// code that builds them in its library.
fn details(ui: &mut egui::Ui, e: &Entry, palette: &hypercam_core::theme::Palette) {
    let s = e.system;
    // The numbers panel's rows of this system (its widths: the panel does not widen; the code
    // below carries every digit), and OpenCV's Rodrigues vector.
    let mut rows = crate::ui::rows::Rows::default();
    crate::panel::numbers::convention(&mut rows, e);
    if s.name == "opencv" {
        rows.row("opencv\nrvec", hypercam_core::numbers::list(&e.rodrigues().to_array(), DECIMALS));
    }
    let muted = labels::color(palette.text_muted);
    egui::Grid::new(("convention", s.name)).num_columns(2).spacing([10.0, 3.0]).show(ui, |ui| {
        for (label, value) in &rows.shown {
            ui.label(egui::RichText::new(label).color(muted));
            ui.label(egui::RichText::new(value).monospace());
            ui.end_row();
        }
    });
    if s.name == "colmap" {
        ui.label(egui::RichText::new("Its line of images.txt:").color(muted));
        ui.label(egui::RichText::new(e.colmap_line()).monospace());
    }
    // Its words, wrapped to the panel.
    let vectors = match s.vectors {
        hypercam_core::conventions::Vectors::Column => "column vectors (M v)",
        hypercam_core::conventions::Vectors::Row => "row vectors (v M): it stores the transpose of the matrix above",
    };
    let euler = match s.euler {
        Some(c) => {
            let axes: Vec<String> = c.order.axes().iter().map(|a| a.letter().to_string()).collect();
            format!("{}, {}", axes.join(", "), turned(c.intrinsic))
        }
        None => "none".to_owned(),
    };
    for (what, words) in [("q is written", s.quat_order.words()), ("World", s.world), ("Camera", s.camera), ("Its matrices multiply", vectors)] {
        ui.label(format!("{what}: {words}."));
    }
    ui.label(format!("Its default Euler angles: {euler}."));
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DQuat;
    use hypercam_core::quat;

    /// One frame of the view in a panel 400 points wide and `height` tall, with `events`; the
    /// texts painted and the rectangles the view listed.
    fn frame(
        ctx: &egui::Context,
        view: &mut ConventionsView,
        state: &mut State,
        events: Vec<egui::Event>,
    ) -> (Vec<String>, Vec<(&'static str, egui::Rect)>) {
        let raw = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(400.0, 3000.0))),
            events,
            ..Default::default()
        };
        let mut buttons = Vec::new();
        let out = ctx.run_ui(raw, |ui| {
            view.show(ui, state, &mut buttons, &mut Vec::new());
        });
        (crate::test_util::painted(out), buttons)
    }

    fn click(at: egui::Pos2) -> Vec<egui::Event> {
        let button =
            |pressed| egui::Event::PointerButton { pos: at, button: egui::PointerButton::Primary, pressed, modifiers: egui::Modifiers::NONE };
        vec![egui::Event::PointerMoved(at), button(true), button(false)]
    }

    fn rect(buttons: &[(&'static str, egui::Rect)], name: &str) -> egui::Rect {
        buttons.iter().find(|(n, _)| *n == name).unwrap_or_else(|| panic!("no {name} in {buttons:?}")).1
    }

    /// The conventions module, natively (the page's is its wasm build).
    fn module() -> Rc<Module> {
        Rc::new(Module { snippet: Box::new(hypercam_conventions::snippet), which: Box::new(hypercam_conventions::which) })
    }

    fn context() -> egui::Context {
        let ctx = egui::Context::default();
        ctx.set_fonts(crate::ui::fonts::definitions());
        // No opening animation: a frame shows what is open whole.
        ctx.global_style_mut(|s| s.animation_time = 0.0);
        ctx
    }

    #[test]
    fn closed_it_lays_out_nothing_but_its_header_and_a_click_opens_it_on_all() {
        let ctx = context();
        let (mut view, mut state) = (ConventionsView::default(), State::default());
        let (texts, buttons) = frame(&ctx, &mut view, &mut state, Vec::new());
        assert_eq!(texts.len(), 1, "the header alone: {texts:?}");
        assert_eq!(buttons.iter().map(|(n, _)| *n).collect::<Vec<_>>(), ["conventions"]);
        // Laid out: the header's galley and nothing of the body (no system, no field).
        assert!(texts[0].starts_with("Conventions"), "{texts:?}");
        let header = rect(&buttons, "conventions");
        frame(&ctx, &mut view, &mut state, click(header.center()));
        assert_eq!(state.presentation.conv, Some(Conv::All));
        assert_eq!(state.to_string(), "conv=all", "the link opens it too");
        let (texts, _) = (0..3).fold((Vec::new(), Vec::new()), |_, _| frame(&ctx, &mut view, &mut state, Vec::new()));
        assert!(SYSTEMS.iter().all(|s| texts.iter().any(|t| t == s.name)), "every system's header: {texts:?}");
        // And closing it takes the key away.
        frame(&ctx, &mut view, &mut state, click(header.center()));
        assert_eq!(state.presentation.conv, None);
    }

    #[test]
    fn one_system_shows_its_numbers_and_its_code() {
        let ctx = context();
        let mut view = ConventionsView { module: Some(module()), ..ConventionsView::default() };
        let mut state = State::parse("q=0.9,0.1,0.3,-0.2&conv=scipy").unwrap().state;
        let (texts, buttons) = (0..3).fold((Vec::new(), Vec::new()), |_, _| frame(&ctx, &mut view, &mut state, Vec::new()));
        let e = entry(hypercam_core::conventions::find("scipy").unwrap(), &state);
        let q = hypercam_core::numbers::list(&e.system.quat_order.components(e.quat), DECIMALS);
        assert!(texts.contains(&q), "scipy's q {q} in {texts:?}");
        assert!(texts.iter().any(|t| t.contains("Rotation.from_quat")), "its snippet");
        assert!(texts.iter().any(|t| t == LECTURE), "the lecture's own");
        assert!(["conv-quat", "conv-copy", "which-quat", "which-beside", "which-check"].iter().all(|n| buttons.iter().any(|(b, _)| b == n)));
        assert!(!buttons.iter().any(|(b, _)| *b == "conv-euler"), "scipy has no default Euler angles");
    }

    #[test]
    fn without_the_module_the_code_says_it_is_loading_and_the_page_is_asked_once() {
        let ctx = context();
        let mut view = ConventionsView::default();
        let mut state = State::parse("conv=opencv").unwrap().state;
        let raw =
            || egui::RawInput { screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(400.0, 3000.0))), ..Default::default() };
        let mut asked = Vec::new();
        for _ in 0..3 {
            let out = ctx.run_ui(raw(), |ui| asked.push(view.show(ui, &mut state, &mut Vec::new(), &mut Vec::new())));
            out.drop_without_applying_deltas();
        }
        assert_eq!(asked.iter().filter(|a| **a).count(), 1, "asked once: {asked:?}");
        assert!(asked[0], "at the first frame");
        let (texts, buttons) = frame(&ctx, &mut view, &mut state, Vec::new());
        assert!(texts.iter().any(|t| t == "Loading the code…"), "{texts:?}");
        assert!(!buttons.iter().any(|(b, _)| *b == "conv-copy"));
        // The numbers and the typed fields need no module.
        assert!(buttons.iter().any(|(b, _)| *b == "conv-quat"));
        view.module = Some(module());
        let (texts, buttons) = frame(&ctx, &mut view, &mut state, Vec::new());
        assert!(texts.iter().any(|t| t.contains("cv2.Rodrigues")), "{texts:?}");
        assert!(buttons.iter().any(|(b, _)| *b == "conv-copy"));
    }

    /// Types `text` into the field `name` and presses Enter.
    fn type_into(ctx: &egui::Context, view: &mut ConventionsView, state: &mut State, name: &str, text: &str) {
        // A few frames first: a grid new this frame takes its widths at the next one.
        let (_, buttons) = (0..3).fold((Vec::new(), Vec::new()), |_, _| frame(ctx, view, state, Vec::new()));
        frame(ctx, view, state, click(rect(&buttons, name).center()));
        let enter = egui::Event::Key { key: egui::Key::Enter, physical_key: None, pressed: true, repeat: false, modifiers: egui::Modifiers::NONE };
        frame(ctx, view, state, vec![egui::Event::Text(text.to_owned())]);
        frame(ctx, view, state, vec![enter]);
    }

    #[test]
    fn scipy_s_quaternion_pasted_turns_the_camera_there_and_the_state_stays_the_lecture_s() {
        let ctx = context();
        let mut view = ConventionsView::default();
        let mut state = State::parse("conv=scipy").unwrap().state;
        // scipy's as_quat() of a turn: x, y, z, w.
        type_into(&ctx, &mut view, &mut state, "conv-quat", "[0.10259784, 0.30779351, -0.20519567, 0.92338052]");
        let want = quat::normalize(DQuat::from_xyzw(0.10259784, 0.30779351, -0.20519567, 0.92338052)).unwrap();
        let Rotation::Quat(q) = state.rotation else { panic!("{state}") };
        assert!(q.abs_diff_eq(want, 1e-15), "{q:?}");
        assert!(state.to_string().starts_with("q=0.92338"), "q= is w first: {state}");
        // Euler angles of three.js (intrinsic XYZ) too.
        state.presentation.conv = Some(Conv::One(hypercam_core::conventions::find("threejs").unwrap()));
        type_into(&ctx, &mut view, &mut state, "conv-euler", "90, 0, 0");
        let Rotation::Quat(q) = state.rotation else { panic!() };
        assert!(quat::angle_between(q, DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2)) < 1e-12, "{q:?}");
        // A wrong count says so and keeps the camera.
        view.quat.clear();
        type_into(&ctx, &mut view, &mut state, "conv-quat", "1, 2, 3");
        assert_eq!(view.error, "q: 4 numbers wanted, 3 found");
        assert_eq!(state.rotation, Rotation::Quat(q));
    }

    #[test]
    fn which_convention_is_this_names_the_systems() {
        let ctx = context();
        let mut view = ConventionsView { module: Some(module()), ..ConventionsView::default() };
        let mut state = State::parse("conv=all").unwrap().state;
        view.which_quat = "[0.10259784, 0.30779351, -0.20519567, 0.92338052]".to_owned();
        let m = quat::to_matrix(DQuat::from_xyzw(0.10259784, 0.30779351, -0.20519567, 0.92338052).normalize());
        view.which_beside = format!("{:?}", hypercam_core::conventions::rows(m));
        let (_, buttons) = frame(&ctx, &mut view, &mut state, Vec::new());
        frame(&ctx, &mut view, &mut state, click(rect(&buttons, "which-check").center()));
        let (texts, _) = frame(&ctx, &mut view, &mut state, Vec::new());
        let agree = texts.iter().find(|t| t.starts_with("They agree in: ")).unwrap_or_else(|| panic!("{texts:?}"));
        assert!(agree.contains("scipy") && !agree.contains("transforms3d"), "{agree}");
        assert!(texts.iter().any(|t| t.contains("x, y, z, w: the scalar last")), "{texts:?}");
    }
}
