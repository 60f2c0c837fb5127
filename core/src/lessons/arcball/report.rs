//! The report's `arcball` object: a drag held in the state (`p0`, `p1`), as the lesson shows it.

use crate::arcball::{Constraint, Mapping};
use crate::json::Json;
use crate::lessons::arcball::model::{BallDrag, arc_angle};
use crate::quat::{self, AxisAngle};
use crate::state::State;

/// The report's `arcball` object: the two points in ball coordinates and lifted onto the ball
/// (view space, as the rotation uses them), the arc between the lifted points, the scene's
/// rotation in view space (Shoemake's: about `v0 × v1` by twice the arc) as axis-angle and as
/// a quaternion, the orientation before the drag and after it (the state's), the mapping, the
/// constraint and its axis in view space (`None` when free).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArcballReport {
    pub p0: [f64; 2],
    pub p1: [f64; 2],
    pub v0: [f64; 3],
    pub v1: [f64; 3],
    pub arc_deg: f64,
    pub rotation: AxisAngle,
    pub scene_rotation: [f64; 4],
    pub q0: [f64; 4],
    pub q: [f64; 4],
    pub mapping: Mapping,
    pub constraint: Constraint,
    pub constraint_axis: Option<[f64; 3]>,
}

/// The numbers of the drag `drag` held in `state`.
#[must_use]
pub fn arcball(state: &State, drag: &BallDrag) -> ArcballReport {
    let q0 = state.rotation.orientation(state.order);
    let settings = state.arcball;
    let (v0, v1) = drag.arc_points(q0, settings);
    let d = drag.scene_rotation(q0, settings);
    ArcballReport {
        p0: drag.p0.to_array(),
        p1: drag.p1.to_array(),
        v0: v0.to_array(),
        v1: v1.to_array(),
        arc_deg: arc_angle(v0, v1).to_degrees(),
        rotation: AxisAngle::of(d),
        scene_rotation: quat::to_wxyz(d),
        q0: quat::to_wxyz(q0),
        q: quat::to_wxyz(state.orientation()),
        mapping: settings.mapping,
        constraint: settings.constraint,
        constraint_axis: drag.drag(q0, settings).constraint_axis().map(|a| a.to_array()),
    }
}

impl ArcballReport {
    /// `{ p0, p1, v0, v1, arc_deg, rotation: { axis, angle_deg }, scene_rotation, q0, q, mapping,
    /// constraint, constraint_axis }`.
    #[must_use]
    pub fn to_json(&self) -> Json {
        let mapping = match self.mapping {
            Mapping::Shoemake => "shoemake",
            Mapping::Screen => "screen",
        };
        Json::obj([
            ("p0", Json::nums(&self.p0)),
            ("p1", Json::nums(&self.p1)),
            ("v0", Json::nums(&self.v0)),
            ("v1", Json::nums(&self.v1)),
            ("arc_deg", Json::Num(self.arc_deg)),
            ("rotation", self.rotation.to_json()),
            ("scene_rotation", Json::nums(&self.scene_rotation)),
            ("q0", Json::nums(&self.q0)),
            ("q", Json::nums(&self.q)),
            ("mapping", Json::Str(mapping.to_owned())),
            ("constraint", Json::Str(self.constraint.name().to_owned())),
            ("constraint_axis", self.constraint_axis.map_or(Json::Null, |a| Json::nums(&a))),
        ])
    }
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
