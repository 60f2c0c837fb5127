//! [`State`] to its canonical text: every key's record prints its value (defaults left out,
//! numbers in their shortest exact form), the shared keys' and those of every family the state
//! holds (its lesson's parameters), sorted into canonical order ([`keys::position`]).

use glam::DQuat;

use super::State;
use super::key::{Key, Keys};
use super::keys;
use crate::exact::format;
use crate::quat;

pub(super) fn print(s: &State) -> String {
    let shared = keys::SHARED.iter().map(|k| (k, &Keys::NONE));
    let own = s.params.families().flat_map(|f| f.keys.iter().map(move |k| (k, f)));
    let mut out: Vec<((usize, usize, &str), &Key, String)> =
        shared.chain(own).filter_map(|(k, f)| Some((keys::position(k, f).unwrap_or((usize::MAX, 0, "")), k, (k.print)(s)?))).collect();
    out.sort_by_key(|(at, _, _)| *at);
    out.iter().map(|(_, k, v)| format!("{}={v}", k.name)).collect::<Vec<_>>().join("&")
}

/// `w,x,y,z`.
#[must_use]
pub fn quaternion(q: DQuat) -> String {
    list(&quat::to_wxyz(q))
}

/// Numbers separated by commas, each in its shortest exact form.
#[must_use]
pub fn list(xs: &[f64]) -> String {
    xs.iter().map(|x| format(*x)).collect::<Vec<_>>().join(",")
}
