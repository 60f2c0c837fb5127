//! `turn=`: degrees in [0, 720] the camera is turned about world Y, on top of the quaternion
//! model's q (see [`crate::motion`]); it needs the quaternion model without a, b, t.

use super::params::Turn;
use crate::exact::format;
use crate::state::limits::{Range, closed};
use crate::state::{Family, Form, Key, Keys, Number, Rotation, State};

/// The lesson's `lesson=` value (its keys need it to know they are at home).
pub const NAME: &str = "doublecover";

/// The turn, degrees: two full turns bring q back.
pub const TURN: Range = closed(0.0, crate::motion::MAX_TURN, "must be in [0, 720] degrees");

pub const KEYS: Keys = Keys {
    keys: &[Key {
        after: Some("p1"),
        form: Form::Numbers { numbers: &[Number::within(TURN)], now: |s| Some(vec![s.params.get::<Turn>().0]) },
        read: |r, v| {
            let Some(v) = v else { return Ok(()) };
            // -0 is 0: one canonical form.
            let turn = Turn(r.single(v)? + 0.0);
            let home = r.state.lesson_is(NAME) && matches!(r.state.rotation, Rotation::Quat(_)) && r.state.interp.is_none();
            r.keep(home, turn, "it needs lesson=doublecover and model=quat without a, b, t");
            Ok(())
        },
        print: |s| Some(s.params.get::<Turn>().0).filter(|t| *t != 0.0).map(format),
        ..Key::new("turn", "degrees the camera is turned about world Y (model=quat, no a, b, t)", "`0`")
    }],
};

impl Family for Turn {
    const KEYS: &'static Keys = &KEYS;
}

/// The lesson's numbers of `state`: its report object and its captions show these.
#[must_use]
pub fn numbers(state: &State) -> super::model::DoubleCover {
    super::model::numbers(state.rotation.orientation(state.order), state.orientation(), state.params.get::<Turn>().0)
}
