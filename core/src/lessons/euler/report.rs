//! The `replay` object of the report (lesson `euler`): the camera turned about the axis the
//! Euler angles lost at gimbal lock, by quaternion multiplication, and the Euler angles that
//! the turned orientation needs, read off it. The camera moves smoothly with s; the angles jump.

use crate::euler::Euler;
use crate::json::Json;
use crate::motion;
use crate::quat;
use crate::state::{Rotation, State};

/// The replay's numbers, `None` outside the Euler lesson's Euler model.
#[must_use]
pub fn json(state: &State) -> Option<Json> {
    let (Rotation::Euler { deg }, None) = (state.rotation, &state.interp) else {
        return None;
    };
    let e = Euler { order: state.order, angles: deg.map(f64::to_radians) };
    let q = state.orientation();
    // The angles the turned camera needs (at the replay's ends, where q is exactly q₀, the
    // typed ones: the same as `euler.deg`, see `report::euler_angles`).
    let (_, needed, _) = crate::state::shown::euler_angles(state);
    Some(Json::obj([
        ("s", Json::Num(state.replay)),
        ("angle_deg", Json::Num(motion::replay_angle(state.replay))),
        ("axis", Json::nums(&motion::replay_axis(&e).to_array())),
        ("axis_is_lost", Json::Bool(e.dof() < 3)),
        ("q0", Json::nums(&quat::to_wxyz(e.to_quat()))),
        ("q", Json::nums(&quat::to_wxyz(q))),
        ("euler_deg", Json::nums(&needed)),
    ]))
}
