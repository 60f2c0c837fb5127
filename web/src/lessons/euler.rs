//! The Euler lesson's replay: at gimbal lock, the camera turned about the lost axis with
//! quaternion control (a smooth motion), while the panel shows the Euler angles that orientation
//! needs, read off it: they jump, because the three angles cannot follow that motion smoothly.
//! The replay is the state's `replay` parameter, advanced by the shared player.

use eframe::egui;
use hypercam_core::lessons::euler::params::Replay;
use hypercam_core::numbers::{fixed, list};
use hypercam_core::report::Report;
use hypercam_core::state::{Rotation, State};

use crate::ui::animation::{End, Motion, Player};

/// The replay: s out and back in 4 s, once.
const REPLAY: Motion =
    Motion { id: "replay", play: "Replay with quaternions", slider: "replay s", suffix: "", range: 0.0..=1.0, per_second: 0.25, end: End::Once };

#[derive(Default)]
pub struct Panel {
    player: Player,
}

impl super::LessonPanel for Panel {
    fn player(&mut self) -> Option<&mut Player> {
        Some(&mut self.player)
    }

    fn show(&mut self, ui: &mut egui::Ui, state: &mut State, _report: &Report, buttons: &mut super::Buttons) {
        if !matches!(state.rotation, Rotation::Euler { .. }) || state.interp.is_some() {
            return;
        }
        let Some(replay) = hypercam_core::lessons::euler::report::report(state) else {
            return;
        };
        // Whether the slider angles (not the ones read off the turned camera) are at lock.
        let lost = replay.axis_is_lost;
        let axis = replay.axis;
        if !lost {
            ui.label(format!("3 degrees of freedom: no axis is lost. The replay turns about {} anyway.", list(&axis, 3)));
        } else {
            ui.label(format!("Lost: no small change of the three angles turns the camera about {} (world).", list(&axis, 3)));
        }
        let mut s = state.params.get::<Replay>();
        self.player.row(ui, &REPLAY, &mut s.0, buttons);
        state.params.set(s);
        let needed = replay.euler_deg;
        ui.label(format!(
            "turned {}° about that axis by q·q₀; the angles it needs: {}",
            fixed(replay.angle_deg, 1),
            needed.iter().map(|d| format!("{}°", fixed(*d, 1))).collect::<Vec<_>>().join(", ")
        ));
        ui.label("The camera moves smoothly; the first and third angles jump to follow it.");
    }
}
