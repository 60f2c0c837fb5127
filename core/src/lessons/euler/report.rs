//! The `replay` object of the report (lesson `euler`): the camera turned about the axis the
//! Euler angles lost at gimbal lock, by quaternion multiplication, and the Euler angles that
//! the turned orientation needs, read off it. The camera moves smoothly with s; the angles jump.

use crate::euler::Euler;
use crate::json::Json;
use crate::motion;
use crate::quat;
use crate::state::{Rotation, State};

/// The report's `replay` object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Replay {
    /// The replay's parameter, in [0, 1].
    pub s: f64,
    pub angle_deg: f64,
    /// The axis turned about (the lost one at gimbal lock).
    pub axis: [f64; 3],
    pub axis_is_lost: bool,
    /// The typed angles' orientation and the turned one.
    pub q0: [f64; 4],
    pub q: [f64; 4],
    /// The Euler angles the turned camera needs.
    pub euler_deg: [f64; 3],
}

/// The replay's numbers, `None` outside the Euler lesson's Euler model.
#[must_use]
pub fn report(state: &State) -> Option<Replay> {
    let (Rotation::Euler { deg }, None) = (state.rotation, &state.interp) else {
        return None;
    };
    let e = Euler { order: state.order, angles: deg.map(f64::to_radians) };
    // The angles the turned camera needs (at the replay's ends, where q is exactly q₀, the
    // typed ones: the same as `euler.deg`, see `state::shown::euler_angles`).
    let (_, needed, _) = crate::state::shown::euler_angles(state);
    let s = state.params.get::<super::params::Replay>().0;
    Some(Replay {
        s,
        angle_deg: motion::replay_angle(s),
        axis: motion::replay_axis(&e).to_array(),
        axis_is_lost: e.dof() < 3,
        q0: quat::to_wxyz(e.to_quat()),
        q: quat::to_wxyz(state.orientation()),
        euler_deg: needed,
    })
}

impl Replay {
    /// `{ s, angle_deg, axis, axis_is_lost, q0, q, euler_deg }`.
    #[must_use]
    pub fn to_json(&self) -> Json {
        Json::obj([
            ("s", Json::Num(self.s)),
            ("angle_deg", Json::Num(self.angle_deg)),
            ("axis", Json::nums(&self.axis)),
            ("axis_is_lost", Json::Bool(self.axis_is_lost)),
            ("q0", Json::nums(&self.q0)),
            ("q", Json::nums(&self.q)),
            ("euler_deg", Json::nums(&self.euler_deg)),
        ])
    }
}
