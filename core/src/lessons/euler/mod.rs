//! The Euler-angles lesson: the gimbal rings, gimbal lock, and the replay about the lost axis
//! (`replay=`).

pub mod keys;
pub mod params;
pub mod report;
pub mod scene;

use glam::DQuat;

use crate::display::DisplayList;
use crate::euler::Euler;
use crate::json::Json;
use crate::state::{Animation, Info, Keys, Lesson, Rotation, State};

/// The lesson (its hooks are below; the registry holds it).
pub struct EulerLesson;

pub use keys::NAME;

const INFO: Info = Info {
    name: NAME,
    title: "Euler angles and gimbal lock",
    summary: "Three rotations in a chosen order, and the lost degree of freedom",
    text: "Pitch, yaw and roll are names from a convention (the lecture pairs them with other axes); what counts is each angle's axis and the order, here Y, then X, then Z by default, each about the already rotated axes. \
When the middle rotation reaches ±90°, the first and third axes line up: the three angles control only two degrees of freedom. \
That is gimbal lock, and it happens exactly where the order predicts.",
    state: "lesson=euler&model=euler&euler=30,-90,0",
    // The smooth turn about the lost axis, out and back, while the Euler angles jump.
    animation: Animation { state: "lesson=euler&model=euler&euler=30,-90,0", spec: "replay=0..1" },
    key_states: &[
        ("lock", "lesson=euler&model=euler&euler=30,-90,0"),
        ("free", "lesson=euler&model=euler&euler=30,-45,20"),
        // Halfway through the replay: 60° about the lost axis, by quaternions.
        ("replay", "lesson=euler&model=euler&euler=30,-90,0&replay=0.5"),
    ],
}
.kept();

impl Lesson for EulerLesson {
    fn info(&self) -> &'static Info {
        &INFO
    }
    fn keys(&self) -> &'static Keys {
        &keys::KEYS
    }
    fn orientation(&self, state: &State, q: DQuat) -> DQuat {
        let replay = state.params.get::<params::Replay>().0;
        match (state.rotation, &state.interp) {
            (Rotation::Euler { deg }, None) if replay != 0.0 => {
                crate::motion::replayed(&Euler { order: state.order, angles: deg.map(f64::to_radians) }, replay)
            }
            _ => q,
        }
    }
    fn moves(&self, state: &State) -> bool {
        // At its ends (s = 0 and s = 1) the turn is exactly 0° and q exactly q₀: the typed angles again.
        crate::motion::replay_angle(state.params.get::<params::Replay>().0) != 0.0
    }
    fn fold_motion(&self, state: &mut State) {
        state.params.set(params::Replay::default());
    }
    fn report(&self, state: &State, fields: &mut Vec<(&'static str, Json)>) {
        if let Some(r) = report::report(state) {
            fields.push(("replay", r.to_json()));
        }
    }
    fn world(&self, state: &State, list: &mut DisplayList, _caption: &mut Vec<String>) {
        scene::world_extras(list, state);
    }
    fn world_numbers(&self, state: &State) -> Vec<String> {
        scene::caption(state)
    }
}
