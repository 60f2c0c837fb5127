//! The double-cover lesson's panel: the turn about the world's vertical axis (slider and
//! Play/Pause, looping 0° → 720°) and the angles of the report's `doublecover` object.

use eframe::egui;
use hypercam_core::lessons::doublecover::params::Turn;
use hypercam_core::motion::MAX_TURN;
use hypercam_core::numbers::{fixed, list};
use hypercam_core::quat;
use hypercam_core::report::Report;
use hypercam_core::state::{Rotation, State};

use crate::ui::animation::{End, Motion, Player};

/// The turn: the two full turns in 8 s, looping.
const TURN: Motion =
    Motion { id: "play-turn", play: "Play the turn", slider: "turn about Y", suffix: "°", range: 0.0..=MAX_TURN, per_second: 90.0, end: End::Loop };

#[derive(Default)]
pub struct Panel {
    player: Player,
}

impl super::LessonPanel for Panel {
    fn player(&mut self) -> Option<&mut Player> {
        Some(&mut self.player)
    }

    /// Shown in the lesson only; `buttons` gets the Play button's rect (for the page's tests).
    fn show(&mut self, ui: &mut egui::Ui, state: &mut State, _report: &Report, buttons: &mut super::Buttons) {
        if !matches!(state.rotation, Rotation::Quat(_)) || state.interp.is_some() {
            ui.label("The turn turns the quaternion: choose the Quaternion model.");
            return;
        }
        let mut turn = state.params.get::<Turn>();
        self.player.row(ui, &TURN, &mut turn.0, buttons);
        state.params.set(turn);
        // The numbers of the state as it is now (after the slider and the player).
        let d = hypercam_core::lessons::doublecover::report::report(state);
        let deg = |x: f64| format!("{}°", fixed(x, 2));
        let q = |x: glam::DQuat| list(&quat::to_wxyz(x), 4);
        egui::Grid::new("doublecover").num_columns(2).striped(true).show(ui, |ui| {
            let min = crate::ui::rows::value_width(ui);
            let mut row = |label: &str, value: String| {
                ui.label(label);
                crate::ui::rows::value(ui, min, value);
                ui.end_row();
            };
            row("turned the camera", deg(d.turn_deg));
            row("walked on S³ (turn / 2)", deg(d.s3_travelled_deg));
            row("q₀ to q on S³, acos(q₀·q)", deg(d.s3_arc_deg));
            row("rotation q₀ → q, 2 acos|q₀·q|", deg(d.rotation_deg));
            row("q₀ (turn 0)", q(d.q0));
            row("q", q(d.q));
            row("−q", q(d.minus_q()));
        });
        ui.label(format!("q₀·q = {}: at 360° it is −1, q = −q₀, and the camera is where it started.", fixed(d.dot_q0_q(), 4)));
    }
}
