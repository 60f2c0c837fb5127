//! The report's `arcball` object: a drag held in the state (`p0`, `p1`), as the lesson shows it.

use crate::arcball::Mapping;
use crate::json::Json;
use crate::lessons::arcball::model::{BallDrag, arc_angle};
use crate::quat;
use crate::state::State;

/// `{ p0, p1, v0, v1, arc_deg, rotation: { axis, angle_deg }, scene_rotation, q0, q, mapping,
/// constraint, constraint_axis }`: the two points in ball coordinates and lifted onto the ball
/// (view space, as the rotation uses them), the arc between the lifted points, the scene's
/// rotation in view space (Shoemake's: about `v0 × v1` by twice the arc) as axis-angle and as
/// a quaternion, the orientation before the drag and after it (the state's), the mapping, the
/// constraint and its axis in view space (null when free).
#[must_use]
pub fn arcball(state: &State, drag: &BallDrag) -> Json {
    let q0 = state.rotation.orientation(state.order);
    let settings = state.arcball;
    let (v0, v1) = drag.arc_points(q0, settings);
    let d = drag.scene_rotation(q0, settings);
    let (axis, angle) = quat::to_axis_angle(d);
    let axis_of_constraint = drag.drag(q0, settings).constraint_axis();
    Json::obj([
        ("p0", Json::nums(&drag.p0.to_array())),
        ("p1", Json::nums(&drag.p1.to_array())),
        ("v0", Json::nums(&v0.to_array())),
        ("v1", Json::nums(&v1.to_array())),
        ("arc_deg", Json::Num(arc_angle(v0, v1).to_degrees())),
        ("rotation", Json::obj([("axis", Json::nums(&axis.to_array())), ("angle_deg", Json::Num(angle.to_degrees()))])),
        ("scene_rotation", Json::nums(&quat::to_wxyz(d))),
        ("q0", Json::nums(&quat::to_wxyz(q0))),
        ("q", Json::nums(&quat::to_wxyz(state.orientation()))),
        (
            "mapping",
            Json::Str(
                match settings.mapping {
                    Mapping::Shoemake => "shoemake",
                    Mapping::Screen => "screen",
                }
                .to_owned(),
            ),
        ),
        ("constraint", Json::Str(settings.constraint.name().to_owned())),
        ("constraint_axis", axis_of_constraint.map_or(Json::Null, |a| Json::nums(&a.to_array()))),
    ])
}

#[cfg(test)]
mod tests {
    use crate::json::Json;
    use crate::report::report;
    use crate::state::State;

    fn num(j: Option<&Json>) -> f64 {
        match j {
            Some(Json::Num(x)) => *x,
            other => panic!("not a number: {other:?}"),
        }
    }

    #[test]
    fn the_drag_turns_by_twice_the_arc_and_q_is_the_states() {
        let s = State::parse("lesson=arcball&q=0.9,0.1,0.3,0.1&p0=0,0&p1=0.5,0").unwrap().state;
        let j = report(&s);
        let a = j.get("arcball").expect("an arcball object");
        let arc = num(a.get("arc_deg"));
        assert!((arc - 30.0).abs() < 1e-12, "{arc}");
        assert!((num(a.get("rotation").unwrap().get("angle_deg")) - 60.0).abs() < 1e-12);
        assert_eq!(a.get("q"), j.get("q"), "the report's q is the dragged one");
        assert_ne!(a.get("q0"), a.get("q"));
        assert_eq!(a.get("constraint_axis"), Some(&Json::Null));
        assert!(report(&State::default()).get("arcball").is_none());
    }
}
