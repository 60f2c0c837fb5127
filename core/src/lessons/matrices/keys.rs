//! `probe=x,y,z`: the world point the lesson traces to NDC (each coordinate within ±1000).

use glam::DVec3;

use super::model::DEFAULT_PROBE;
use crate::state::parse::{Pairs, numbers, within};
use crate::state::print::list;
use crate::state::{Key, Keys, State, StateError, Warning, limits};

/// The lesson's `lesson=` value (its keys need it to know they are at home).
pub const NAME: &str = "matrices";

pub const KEYS: Keys = Keys { keys: &[Key { name: "probe", after: "far" }], parse, print };

pub fn parse(pairs: &Pairs, state: &mut State, warnings: &mut Vec<Warning>) -> Result<(), StateError> {
    let Some(v) = pairs.get("probe") else { return Ok(()) };
    let probe = numbers::<3>("probe", v)?;
    for c in probe {
        within("probe", c, &limits::PROBE)?;
    }
    if state.lesson_is(NAME) {
        state.probe = DVec3::from_array(probe);
    } else {
        pairs.ignored(warnings, "probe", "only lesson=matrices has a probe");
    }
    Ok(())
}

pub fn print(state: &State, out: &mut Vec<(&'static str, String)>) {
    if state.probe != DEFAULT_PROBE {
        out.push(("probe", list(&state.probe.to_array())));
    }
}
