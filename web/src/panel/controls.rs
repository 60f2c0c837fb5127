//! The side panel's controls: the rotation model and its values, the lens, the arcball
//! settings, reset, and the state string itself (copy it, or type one and press Enter).
//!
//! Every control edits the `State` directly; values it cannot hold (a zero quaternion,
//! near ≥ far) are refused with a message rather than applied.

use eframe::egui;
use glam::DQuat;
use hypercam_core::arcball::{Constraint, Mapping};
use hypercam_core::axis::Axis;
use hypercam_core::euler::EulerOrder;
use hypercam_core::interp::{Method, Way};
use hypercam_core::lessons::LESSONS;
use hypercam_core::numbers::fixed;
use hypercam_core::quat;
use hypercam_core::report::Report;
use hypercam_core::state::{State, limits};

use crate::host::shared::PageAction;
use crate::lessons::Panels;

/// What the controls remember between frames.
#[derive(Default)]
pub struct Controls {
    /// The quaternion as typed (before normalization), so its length can be shown.
    typed: Option<[f64; 4]>,
    /// The state string being edited, and the error of the last attempt to apply it.
    editing: Option<String>,
    error: String,
    /// Buttons of this frame by name, for the page's `layout()` (tests click them).
    pub buttons: Vec<(&'static str, egui::Rect)>,
    /// What the panel said this frame by name (the conventions view's answers), for `layout()`.
    pub said: Vec<(&'static str, String)>,
    /// What the user asked the page to do this frame (a button here or a key); the app hands
    /// them to the page after the frame.
    pub requested: Vec<PageAction>,
    /// Whether the state's exercise, if it has one, may show its answer yet.
    pub exercise: crate::panel::exercise::ExerciseGate,
    /// The conventions view (`conv=`): its typed fields and "Which convention is this?".
    pub conventions: crate::panel::conventions::ConventionsView,
}

impl Controls {
    /// Forgets what was being typed (the state was replaced as a whole); the caller pauses
    /// the lessons' players ([`Panels::stop_players`]).
    pub fn forget_typing(&mut self) {
        self.typed = None;
        self.editing = None;
        self.error.clear();
    }

    /// Shows the controls; returns true when the state was replaced as a whole (reset or a
    /// typed state string), so the caller clears the trail.
    pub fn show(&mut self, ui: &mut egui::Ui, state: &mut State, report: &Report, lessons: &mut Panels) -> bool {
        let mut replaced = false;
        self.buttons.clear();
        self.said.clear();
        // One row (the panel and the drawer are wider than it). Not `horizontal_wrapped`: with
        // it a one-finger swipe no longer scrolled the panel on a touch screen
        // (keys-touch.test.mjs).
        ui.horizontal(|ui| {
            ui.heading("Hypercam");
            if ui.button("Reset").on_hover_text("Back to the default state").clicked() {
                *state = State::default();
                self.forget_typing();
                lessons.stop_players();
                replaced = true;
            }
            let save = ui.button("Save picture").on_hover_text("The views as a PNG of 1920 × 1080, named after the lesson (S)");
            self.buttons.push(("save-picture", save.rect));
            if save.clicked() {
                self.requested.push(PageAction::SavePicture);
            }
            let share = ui.button("Share").on_hover_text("The link to this state as a QR code for the room, to copy or embed (L)");
            self.buttons.push(("share", share.rect));
            if share.clicked() {
                self.requested.push(PageAction::Share);
            }
        });
        if self.exercise.hides(state) {
            // Until the answer may be shown, the rest would give it away (a rotation model
            // converts the givens): the state string alone stays; the page's Exercise card asks.
            replaced |= self.state_string(ui, state);
            return replaced;
        }
        replaced |= self.lessons(ui, state, report, lessons);
        replaced |= self.state_string(ui, state);
        ui.separator();
        self.model(ui, state, lessons);
        ui.separator();
        lens(ui, state);
        ui.separator();
        arcball(ui, state);
        ui.separator();
        if self.conventions.show(ui, state, &mut self.buttons, &mut self.said) {
            self.requested.push(PageAction::LoadConventions);
        }
        ui.separator();
        replaced
    }

    /// The lessons in the lecture's order (from the core's registry) and the free camera;
    /// the active lesson's text below them.
    fn lessons(&mut self, ui: &mut egui::Ui, state: &mut State, report: &Report, lessons: &mut Panels) -> bool {
        let mut chosen: Option<State> = None;
        egui::CollapsingHeader::new("Lessons").default_open(state.lesson.is_none()).show(ui, |ui| {
            if ui.selectable_label(state.lesson.is_none(), "Free camera · turn it any way you like").clicked() {
                chosen = Some(State::default());
            }
            for lesson in LESSONS {
                let l = lesson.info();
                let entry = ui.selectable_label(state.lesson == Some(*lesson), format!("{} · {}", l.title, l.summary));
                if entry.clicked() {
                    // The registry's tests guarantee that every lesson state parses.
                    chosen = State::parse(l.state).ok().map(|p| p.state);
                }
            }
        });
        let mut panel = lessons.of(state);
        if let Some(l) = state.lesson.map(|l| l.info()) {
            egui::Frame::group(ui.style()).show(ui, |ui| {
                ui.horizontal(|ui| {
                    ui.strong(l.title);
                    // A URL may name just the lesson (`#lesson=euler`): this opens the
                    // lesson's own state, the one that shows its point (also a restart).
                    let start = ui.small_button("Start the lesson").on_hover_text("Open the lesson's opening state");
                    self.buttons.push(("lesson-start", start.rect));
                    if start.clicked() {
                        chosen = State::parse(l.state).ok().map(|p| p.state);
                    }
                });
                ui.label(l.text);
                if let Some(panel) = panel.as_mut() {
                    panel.show(ui, state, report, &mut self.buttons);
                }
            });
        }
        if let Some(panel) = panel {
            panel.sections(ui, state, report);
        }
        let replaced = chosen.is_some();
        if let Some(next) = chosen {
            *state = next;
            self.forget_typing();
            lessons.stop_players();
        }
        replaced
    }

    /// The canonical state string, editable: Enter applies it (or says what is wrong).
    fn state_string(&mut self, ui: &mut egui::Ui, state: &mut State) -> bool {
        let canonical = state.to_string();
        let text = self.editing.get_or_insert_with(|| canonical.clone());
        let response = ui.add(egui::TextEdit::singleline(text).hint_text("state, e.g. model=euler&euler=30,90,0").desired_width(f32::INFINITY));
        let mut replaced = false;
        if response.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
            match State::parse(text) {
                Ok(p) => {
                    *state = p.state;
                    self.error = p.warnings.iter().map(ToString::to_string).collect::<Vec<_>>().join("; ");
                    self.typed = None;
                    replaced = true;
                }
                Err(e) => self.error = e.to_string(),
            }
        }
        if !response.has_focus() {
            // Not being edited: follow the state.
            self.editing = Some(state.to_string());
        }
        if !self.error.is_empty() {
            ui.colored_label(crate::ui::labels::color(state.presentation.theme.palette().alert), &self.error);
        }
        replaced
    }

    fn model(&mut self, ui: &mut egui::Ui, state: &mut State, lessons: &mut Panels) {
        let current = state.rotation.model();
        let mut chosen = current;
        ui.horizontal(|ui| {
            ui.label("Model:");
            for (m, name) in [("quat", "Quaternion"), ("euler", "Euler"), ("polar", "Polar")] {
                ui.selectable_value(&mut chosen, m, name);
            }
        });
        if chosen != current {
            let (next, dropped) = state.with_model(chosen);
            *state = next;
            self.typed = None;
            if dropped.abs() > 1e-9 {
                self.error = format!("polar coordinates cannot roll: dropped a roll of {}°", fixed(dropped.to_degrees(), 2));
            }
        }
        if state.interp.is_some() {
            // Unless the lesson's panel has these controls (the interpolation lesson's, and more).
            if !lessons.of(state).is_some_and(|p| p.has_interp_controls()) {
                interp(ui, state);
            }
            return;
        }
        match state.rotation {
            hypercam_core::state::Rotation::Quat(q) => self.quaternion(ui, state, q),
            hypercam_core::state::Rotation::Euler { deg } => euler(ui, state, deg),
            hypercam_core::state::Rotation::Polar { azimuth, elevation, radius } => polar(ui, state, [azimuth, elevation, radius]),
        }
        if !matches!(state.rotation, hypercam_core::state::Rotation::Polar { .. }) {
            ui.add(egui::Slider::new(&mut state.dist, 0.5..=30.0).clamping(KEEP).text("distance").logarithmic(true));
        }
    }

    /// Four typed components, normalized visibly: the typed length is shown next to them. With
    /// `conv=NAME` they are that system's quaternion in its order (for a camera, its own stored
    /// quaternion), read back into the lecture's q the state keeps.
    fn quaternion(&mut self, ui: &mut egui::Ui, state: &mut State, q: DQuat) {
        use hypercam_core::conventions::read::{self, ReadError};
        use hypercam_core::conventions::{QuatOrder, entry};
        let system = state.presentation.conv.and_then(|c| c.system());
        let (name, letters, shown) = match system {
            Some(s) => (format!("q as {} =", s.name), s.quat_order.letters(), s.quat_order.components(entry(s, state).quat)),
            None => (String::new(), QuatOrder::Wxyz.letters(), quat::to_wxyz(q)),
        };
        // The lecture's q of typed components.
        let lecture = |c: [f64; 4]| match system {
            Some(s) => read::quaternion(s, c, q),
            None => quat::normalize(quat::from_wxyz(c)).ok_or(ReadError::Zero),
        };
        let mut c = self.typed.unwrap_or(shown);
        if crate::ui::quat_edit::row_in(ui, name, letters, &mut c, f64::NEG_INFINITY..=f64::INFINITY) {
            match lecture(c) {
                Ok(n) => {
                    state.rotation = hypercam_core::state::Rotation::Quat(n);
                    self.typed = Some(c);
                }
                Err(e) => self.error = format!("q: {e}"),
            }
        } else if self.typed.is_some_and(|t| lecture(t).ok() != Some(q)) {
            // The orientation changed by other means (a drag): show the real q again.
            self.typed = None;
        }
        if let Some(t) = self.typed {
            let len = quat::length(quat::from_wxyz(t));
            if (len - 1.0).abs() > 1e-12 {
                ui.label(format!("typed |q| = {}, normalized to 1", fixed(len, 4)));
            }
        }
    }
}

/// The sliders' ranges are for dragging; a value from the URL outside them is shown as it is,
/// never changed by being shown (the parser's `limits` are the only ranges a state has).
const KEEP: egui::SliderClamping = egui::SliderClamping::Edits;

fn euler(ui: &mut egui::Ui, state: &mut State, mut deg: [f64; 3]) {
    egui::ComboBox::from_label("order (intrinsic)").selected_text(state.order.name()).show_ui(ui, |ui| {
        for o in EulerOrder::ALL {
            ui.selectable_value(&mut state.order, o, o.name());
        }
    });
    let axes = state.order.axes();
    let mut changed = false;
    for (i, (d, axis)) in deg.iter_mut().zip(axes).enumerate() {
        let range = if i == 1 { -90.0..=90.0 } else { -180.0..=180.0 };
        let text = format!("{} about {} ({})", ["1st", "2nd", "3rd"][i], axis.letter(), axis_name(axis));
        changed |= ui.add(egui::Slider::new(d, range).clamping(KEEP).text(text).suffix("°").max_decimals(2)).changed();
    }
    if changed {
        state.rotation = hypercam_core::state::Rotation::Euler { deg };
    }
}

/// The usual Y-up names (ERRATA point 4: names are a convention; the axis is what counts).
fn axis_name(a: Axis) -> &'static str {
    match a {
        Axis::X => "pitch",
        Axis::Y => "yaw",
        Axis::Z => "roll",
    }
}

fn polar(ui: &mut egui::Ui, state: &mut State, mut v: [f64; 3]) {
    let mut changed = ui.add(egui::Slider::new(&mut v[0], -180.0..=180.0).clamping(KEEP).text("azimuth (about Y)").suffix("°")).changed();
    changed |= ui.add(egui::Slider::new(&mut v[1], limits::ELEVATION.inclusive()).clamping(KEEP).text("elevation").suffix("°")).changed();
    changed |= ui.add(egui::Slider::new(&mut v[2], 0.5..=30.0).clamping(KEEP).text("radius").logarithmic(true)).changed();
    if changed {
        state.rotation = hypercam_core::state::Rotation::Polar { azimuth: v[0], elevation: v[1], radius: v[2] };
    }
    ui.horizontal(|ui| {
        ui.label("center");
        for c in [&mut state.target.x, &mut state.target.y, &mut state.target.z] {
            ui.add(egui::DragValue::new(c).speed(0.05).range(limits::TARGET.inclusive()).max_decimals(3));
        }
    });
}

fn interp(ui: &mut egui::Ui, state: &mut State) {
    let Some(i) = state.interp.as_mut() else { return };
    ui.add(egui::Slider::new(&mut i.t, 0.0..=1.0).text("t"));
    ui.horizontal(|ui| {
        for m in Method::ALL {
            ui.selectable_value(&mut i.method, m, m.name());
        }
    });
    ui.horizontal(|ui| {
        for w in Way::ALL {
            ui.selectable_value(&mut i.way, w, format!("{} way", w.name()));
        }
    });
}

fn lens(ui: &mut egui::Ui, state: &mut State) {
    let l = &mut state.lens;
    ui.add(egui::Slider::new(&mut l.fov, 5.0..=150.0).clamping(KEEP).text("fov (vertical)").suffix("°"));
    ui.add(egui::Slider::new(&mut l.aspect, 0.5..=3.0).clamping(KEEP).text("aspect"));
    let (mut near, mut far) = (l.near, l.far);
    ui.horizontal(|ui| {
        ui.label("near");
        ui.add(egui::DragValue::new(&mut near).speed(0.01).range(limits::NEAR.inclusive()).clamp_existing_to_range(false).max_decimals(3));
        ui.label("far");
        ui.add(egui::DragValue::new(&mut far).speed(0.5).range(limits::FAR.inclusive()).clamp_existing_to_range(false).max_decimals(3));
    });
    // near < far always: a change that would break it is not taken.
    if near < far {
        (l.near, l.far) = (near, far);
    }
}

fn arcball(ui: &mut egui::Ui, state: &mut State) {
    let a = &mut state.arcball;
    ui.horizontal(|ui| {
        ui.label("Drag:");
        ui.selectable_value(&mut a.mapping, Mapping::Shoemake, "Shoemake arcball");
        ui.selectable_value(&mut a.mapping, Mapping::Screen, "screen = full turns");
    });
    egui::ComboBox::from_label("constraint").selected_text(a.constraint.name()).show_ui(ui, |ui| {
        for (c, name) in Constraint::WORDS {
            ui.selectable_value(&mut a.constraint, *c, *name);
        }
    });
}
