//! `q1=w,x,y,z` and `q2=w,x,y,z`: the lesson's two quaternions as typed (not normalized:
//! their lengths are part of the lesson), each component within ±1000, length at least 1e-6.

use glam::DQuat;

use super::model::{MAX_COMPONENT, MIN_LENGTH, Pair};
use crate::quat;
use crate::state::parse::{Pairs, numbers};
use crate::state::print::quaternion;
use crate::state::{Key, Keys, Problem, State, StateError, Warning};

/// The lesson's `lesson=` value (its keys need it to know they are at home).
pub const NAME: &str = "algebra";

pub const KEYS: Keys = Keys { keys: &[Key { name: "q1", after: "axis" }, Key { name: "q2", after: "axis" }], parse, print };

pub fn parse(pairs: &Pairs, state: &mut State, warnings: &mut Vec<Warning>) -> Result<(), StateError> {
    if !state.lesson_is(NAME) {
        pairs.ignored(warnings, "q1", "it needs lesson=algebra");
        pairs.ignored(warnings, "q2", "it needs lesson=algebra");
        return Ok(());
    }
    for (key, q) in [("q1", &mut state.algebra.q1), ("q2", &mut state.algebra.q2)] {
        if let Some(v) = pairs.get(key) {
            *q = check(numbers::<4>(key, v)?).map_err(|e| StateError::new(key, e))?;
        }
    }
    Ok(())
}

pub fn print(state: &State, out: &mut Vec<(&'static str, String)>) {
    let d = Pair::default();
    for (key, q, default) in [("q1", state.algebra.q1, d.q1), ("q2", state.algebra.q2, d.q2)] {
        if q != default {
            out.push((key, quaternion(q)));
        }
    }
}

/// A typed quaternion checked against the limits: every component in
/// [−[`MAX_COMPONENT`], [`MAX_COMPONENT`]] (finite is the caller's job: the state format's
/// numbers are), length at least [`MIN_LENGTH`].
pub fn check(c: [f64; 4]) -> Result<DQuat, Problem> {
    if let Some(x) = c.iter().find(|x| !x.is_finite() || x.abs() > MAX_COMPONENT) {
        return Err(Problem::OutOfRange { value: *x, allowed: "each component must be in [-1000, 1000]" });
    }
    if c.iter().all(|x| *x == 0.0) {
        return Err(Problem::ZeroQuaternion);
    }
    let q = quat::from_wxyz(c);
    let len = quat::length(q);
    if len < MIN_LENGTH {
        return Err(Problem::OutOfRange { value: len, allowed: "its length must be at least 1e-6, to normalize it" });
    }
    Ok(q)
}
