//! `q1=w,x,y,z` and `q2=w,x,y,z`: the lesson's two quaternions as typed (not normalized:
//! their lengths are part of the lesson), each component within ±1000, length at least 1e-6.

use glam::DQuat;

use super::model::{MAX_COMPONENT, MIN_LENGTH, Pair};
use crate::quat;
use crate::state::key::wxyz;
use crate::state::limits::{Range, closed};
use crate::state::parse::Reader;
use crate::state::print::quaternion;
use crate::state::{Family, Form, Key, Keys, Problem, StateError};

/// The lesson's `lesson=` value (its keys need it to know they are at home).
pub const NAME: &str = "algebra";

/// Each component of q1 and q2.
pub const COMPONENT: Range = closed(-MAX_COMPONENT, MAX_COMPONENT, "each component must be in [-1000, 1000]");

/// One of the pair's keys: `get` and `set` pick its quaternion.
macro_rules! pair_key {
    ($name:literal, $q:ident, $doc:literal, $default:literal) => {
        Key {
            name: $name,
            after: Some("axis"),
            doc: $doc,
            default: $default,
            form: Form::Numbers { numbers: &wxyz(Some(COMPONENT)), now: |s| Some(quat::to_wxyz(s.params.get::<Pair>().$q).to_vec()) },
            read: |r, v| read(r, v, |p, q| p.$q = q),
            print: |s| Some(s.params.get::<Pair>().$q).filter(|q| *q != Pair::default().$q).map(quaternion),
            ..Key::BLANK
        }
    };
}

pub const KEYS: Keys = Keys {
    keys: &[
        pair_key!("q1", q1, "`w,x,y,z` as typed (not normalized), length at least 1e-6", "`1,1,0,0`"),
        pair_key!("q2", q2, "`w,x,y,z` as typed, the second of the pair", "`1,0,1,0`"),
    ],
};

impl Family for Pair {
    const KEYS: &'static Keys = &KEYS;
}

/// Reads one of the pair, checked, into the lesson's pair (elsewhere checked and ignored).
fn read(r: &mut Reader<'_>, v: Option<&str>, set: fn(&mut Pair, DQuat)) -> Result<(), StateError> {
    let Some(v) = v else { return Ok(()) };
    let q = check(r.numbers::<4>(v)?).map_err(|e| r.error(e))?;
    let mut pair = r.state.params.get::<Pair>();
    set(&mut pair, q);
    r.keep(r.state.lesson_is(NAME), pair, "it needs lesson=algebra");
    Ok(())
}

/// A typed quaternion checked against the limits: every component in
/// [−[`MAX_COMPONENT`], [`MAX_COMPONENT`]] (finite is the caller's job: the state format's
/// numbers are), length at least [`MIN_LENGTH`].
pub fn check(c: [f64; 4]) -> Result<DQuat, Problem> {
    if let Some(x) = c.iter().find(|x| !x.is_finite() || x.abs() > MAX_COMPONENT) {
        return Err(Problem::OutOfRange { value: *x, allowed: COMPONENT.text });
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
