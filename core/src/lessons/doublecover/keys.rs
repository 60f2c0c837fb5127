//! `turn=`: degrees in [0, 720] the camera is turned about world Y, on top of the quaternion
//! model's q (see [`crate::motion`]); it needs the quaternion model without a, b, t.

use crate::exact::format;
use crate::state::parse::{Pairs, single, within};
use crate::state::{Key, Keys, Rotation, State, StateError, Warning, limits};

/// The lesson's `lesson=` value (its keys need it to know they are at home).
pub const NAME: &str = "doublecover";

pub const KEYS: Keys = Keys { keys: &[Key { name: "turn", after: "p1" }], parse, print };

pub fn parse(pairs: &Pairs, state: &mut State, warnings: &mut Vec<Warning>) -> Result<(), StateError> {
    let Some(v) = pairs.get("turn") else { return Ok(()) };
    let turn = single("turn", v)?;
    within("turn", turn, &limits::TURN)?;
    let quat_model = matches!(state.rotation, Rotation::Quat(_)) && state.interp.is_none();
    if state.lesson_is(NAME) && quat_model {
        // -0 is 0: one canonical form.
        state.turn = turn + 0.0;
    } else {
        pairs.ignored(warnings, "turn", "it needs lesson=doublecover and model=quat without a, b, t");
    }
    Ok(())
}

pub fn print(state: &State, out: &mut Vec<(&'static str, String)>) {
    if state.turn != 0.0 {
        out.push(("turn", format(state.turn)));
    }
}

/// The lesson's numbers of `state`: its report object and its captions show these.
#[must_use]
pub fn numbers(state: &State) -> super::model::DoubleCover {
    super::model::numbers(state.rotation.orientation(state.order), state.orientation(), state.turn)
}
