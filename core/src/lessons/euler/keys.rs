//! `replay=`: s in [0, 1] of the turn about the axis gimbal lock loses, on top of the Euler
//! model's angles (see [`crate::motion`]); it needs the Euler model.

use crate::exact::format;
use crate::state::parse::{Pairs, single, within};
use crate::state::{Key, Keys, Rotation, State, StateError, Warning, limits};

/// The lesson's `lesson=` value (its keys need it to know they are at home).
pub const NAME: &str = "euler";

pub const KEYS: Keys = Keys { keys: &[Key { name: "replay", after: "p1" }], parse, print };

pub fn parse(pairs: &Pairs, state: &mut State, warnings: &mut Vec<Warning>) -> Result<(), StateError> {
    let Some(v) = pairs.get("replay") else { return Ok(()) };
    let replay = single("replay", v)?;
    within("replay", replay, &limits::UNIT)?;
    if state.lesson_is(NAME) && matches!(state.rotation, Rotation::Euler { .. }) {
        // -0 is 0: one canonical form.
        state.replay = replay + 0.0;
    } else {
        pairs.ignored(warnings, "replay", "it needs lesson=euler and model=euler");
    }
    Ok(())
}

pub fn print(state: &State, out: &mut Vec<(&'static str, String)>) {
    if state.replay != 0.0 {
        out.push(("replay", format(state.replay)));
    }
}
