//! The q-and-−q lesson: the camera turned about world Y (`turn=`), q walking half as far on
//! S³, and the two cameras q and −q that see the same picture.

pub mod keys;
pub mod model;
pub mod params;
pub mod report;
pub mod scene;

use glam::{DQuat, DVec2, DVec3};

use crate::display::DisplayList;
use crate::json::Json;
use crate::state::{Animation, Info, Keys, Lesson, State};
use crate::view::{View, ViewKind};
use crate::viewport::Rect;

/// The lesson (its hooks are below; the registry holds it).
pub struct DoubleCover;

pub use keys::NAME;

const INFO: Info = Info {
    name: NAME,
    title: "q and −q",
    summary: "Every orientation is two points of the hypersphere",
    text: "q and −q rotate every vector the same way, so they are the same orientation and give the same camera. \
An arc of x radians on S³ is a rotation by 2x: a full 360° turn takes q to −q, and only 720° brings it back. \
The angle between two orientations is 2·acos(|q₁·q₂|): without the absolute value q and −q would be 360° apart.",
    state: "lesson=doublecover&q=0.5,0.5,0.5,0.5",
    // Two full turns: q to −q and back.
    animation: Animation { state: "lesson=doublecover&q=0.5,0.5,0.5,0.5", spec: "turn=0..720" },
    key_states: &[
        ("q", "lesson=doublecover&q=0.5,0.5,0.5,0.5"),
        ("minus-q", "lesson=doublecover&q=-0.5,-0.5,-0.5,-0.5"),
        ("turn-120", "lesson=doublecover&q=0.5,0.5,0.5,0.5&turn=120"),
        // A full turn of the camera: half of the great circle, q₀ to −q₀.
        ("full-turn", "lesson=doublecover&q=0.5,0.5,0.5,0.5&turn=360"),
        ("turn-540", "lesson=doublecover&q=0.5,0.5,0.5,0.5&turn=540"),
    ],
}
.kept();

impl Lesson for DoubleCover {
    fn info(&self) -> &'static Info {
        &INFO
    }
    fn keys(&self) -> &'static Keys {
        &keys::KEYS
    }
    fn orientation(&self, state: &State, q: DQuat) -> DQuat {
        let turn = state.params.get::<params::Turn>().0;
        if turn != 0.0 { crate::motion::turned(q, turn) } else { q }
    }
    fn moves(&self, state: &State) -> bool {
        state.params.get::<params::Turn>().0 != 0.0
    }
    fn fold_motion(&self, state: &mut State) {
        state.params.set(params::Turn::default());
    }
    fn report(&self, state: &State, fields: &mut Vec<(&'static str, Json)>) {
        fields.push(("doublecover", report::report(state).to_json()));
    }
    fn world(&self, state: &State, list: &mut DisplayList, _caption: &mut Vec<String>) {
        scene::world_extras(list, state);
    }
    fn sphere(&self, state: &State, list: &mut DisplayList, _axes: [DVec3; 3]) {
        scene::sphere_extras(list, state);
    }
    fn sphere_caption(&self, state: &State, caption: &mut Vec<String>) {
        caption.extend(scene::caption(state));
    }
    fn cameras(&self, cell: Rect, aspect: f64, inset: bool) -> Option<Vec<(ViewKind, Rect)>> {
        Some(scene::cameras(cell, aspect, inset))
    }
    fn view(&self, state: &State, kind: ViewKind, _size: DVec2) -> Option<View> {
        match kind {
            ViewKind::Camera => Some(scene::camera_q_view(state)),
            ViewKind::CameraMinus => Some(scene::camera_minus_view(state)),
            _ => None,
        }
    }
}
