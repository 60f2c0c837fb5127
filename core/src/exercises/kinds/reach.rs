//! `ex=reach`: turn the camera onto a target orientation, drawn as a ghost camera in the world
//! and as the target's picture beside the camera's (`scene/exercise.rs`). The answer is the
//! camera's orientation, as the page holds it after a drag, the keys or the turn buttons; −q is
//! the same view. The target is a turn the keys reach exactly from the start (the identity): a
//! turn about the camera's up axis, then about its right axis, each a whole number of the keys'
//! 15° steps.

use glam::DQuat;

use crate::exercises::answer::{Answer, Form};
use crate::exercises::draw::Draw;
use crate::exercises::{Givens, Kind, Mistake};

pub struct Reach;

/// The target orientation of a `reach` exercise, `None` for another state: what the views draw
/// as the ghost camera. Drawn here, not posed through the registry, so the page's first view
/// links this kind alone (decision 83).
#[must_use]
pub fn target(e: &crate::exercises::Exercise) -> Option<DQuat> {
    (e.kind == Some(Reach.name())).then(|| Reach.givens(&mut Draw::new(Reach.name(), e.seed), &e.written).q).flatten()
}

/// The default tolerance, degrees: a view matched by eye, with a drag (the keys and the turn
/// buttons reach the target exactly).
pub const TOLERANCE_DEG: f64 = 3.0;

impl Kind for Reach {
    fn name(&self) -> &'static str {
        "reach"
    }
    fn title(&self) -> &'static str {
        "Turn the camera to a target view"
    }
    fn form(&self) -> Form {
        Form::Quat
    }
    fn givens(&self, draw: &mut Draw, written: &Givens) -> Givens {
        let mut yaw = draw.degrees(-90, 90, 15);
        if yaw == 0.0 {
            yaw = 105.0; // never the start itself
        }
        let pitch = draw.degrees(-45, 45, 15);
        let q = DQuat::from_rotation_y(yaw.to_radians()) * DQuat::from_rotation_x(pitch.to_radians());
        Givens { q: Some(q), ..Givens::default() }.or_written(written)
    }
    fn question(&self, _: &Givens) -> String {
        "Turn the camera onto the target (the ghost camera in the world; its picture is the Target view): drag, Shift + the arrows, or the turn buttons.".to_owned()
    }
    fn answer(&self, g: &Givens) -> Answer {
        Answer::quat(g.q.unwrap_or_default())
    }
    fn hints(&self, _: &Givens) -> Vec<String> {
        vec![
            "Match the view first by turning about the camera's up axis (Shift + ← or →), then about its right axis (Shift + ↑ or ↓): each press is 15°.".to_owned(),
            "Compare the horizon and the grid in the two pictures: the target was reached by at most two such turns from the start.".to_owned(),
        ]
    }
    fn mistakes(&self, _: &Givens) -> Vec<(Mistake, Answer)> {
        Vec::new()
    }
}
