//! An interpolation between two key orientations: `a=`, `b=`, `t=` (together; they drive the
//! camera), and `interp=` and `way=` (which interpolant the camera follows, which way round).

use glam::DQuat;

use super::super::key::{Form, Key, Number, wxyz};
use super::super::limits::UNIT;
use super::super::parse::Reader;
use super::super::print::quaternion;
use super::super::{Interp, Problem, StateError};
use crate::exact::format;
use crate::interp::{Method, Way};
use crate::quat;

const TOGETHER: [&str; 3] = ["a", "b", "t"];

/// Sets a value of the interpolation `a` started (the three keys come together, so there is
/// one when `b` or `t` is read with a value).
fn set(r: &mut Reader<'_>, f: impl FnOnce(&mut Interp)) {
    if let Some(i) = r.state.interp.as_mut() {
        f(i);
    }
}

/// `b=` and `t=`: a value of the interpolation `a` started.
fn value<'a, T>(
    r: &mut Reader<'a>,
    v: Option<&str>,
    read: fn(&Reader<'a>, &str) -> Result<T, StateError>,
    f: impl FnOnce(&mut Interp, T),
) -> Result<(), StateError> {
    if let Some(v) = v {
        let x = read(r, v)?;
        set(r, |i| f(i, x));
    }
    Ok(())
}

/// `interp=` and `way=`: a word of the interpolation `a` started, else ignored.
fn choice<T>(
    r: &mut Reader<'_>,
    v: Option<&str>,
    parse: fn(&str) -> Option<T>,
    names: &'static [&'static str],
    f: impl FnOnce(&mut Interp, T),
) -> Result<(), StateError> {
    match v {
        Some(v) if r.state.interp.is_some() => {
            let word = r.word(v, parse, names)?;
            set(r, |i| f(i, word));
        }
        _ => r.ignored("it needs a, b and t"),
    }
    Ok(())
}

pub const A: Key = Key {
    form: Form::Numbers { numbers: &wxyz(None), now: |s| Some(quat::to_wxyz(s.interp?.a).to_vec()) },
    read: |r, v| {
        // The three come together: all, or none; else the first one missing is named.
        let given = TOGETHER.map(|k| r.given(k));
        if let Some(missing) = given.iter().position(|g| !g).filter(|_| given.contains(&true)) {
            return Err(StateError::new(TOGETHER[missing], Problem::Missing { needs: "a, b and t (they come together)" }));
        }
        if let Some(v) = v {
            let a = r.quaternion(v)?;
            r.state.interp = Some(Interp { a, b: DQuat::IDENTITY, t: 0.0, method: Method::default(), way: Way::default() });
        }
        Ok(())
    },
    print: |s| s.interp.map(|i| quaternion(i.a)),
    ..Key::new("a", "`w,x,y,z`: the first key orientation; with `b` and `t` the camera follows the interpolant (model=quat)", "none")
};

pub const B: Key = Key {
    form: Form::Numbers { numbers: &wxyz(None), now: |s| Some(quat::to_wxyz(s.interp?.b).to_vec()) },
    read: |r, v| value(r, v, Reader::quaternion, |i, b| i.b = b),
    print: |s| s.interp.map(|i| quaternion(i.b)),
    ..Key::new("b", "`w,x,y,z`: the second key orientation", "none")
};

pub const T: Key = Key {
    form: Form::Numbers { numbers: &[Number::within(UNIT)], now: |s| Some(vec![s.interp?.t]) },
    read: |r, v| value(r, v, Reader::single, |i, t| i.t = t),
    print: |s| s.interp.map(|i| format(i.t)),
    ..Key::new("t", "the interpolation parameter, from `a` (0) to `b` (1)", "none")
};

/// `interp=` and `way=`: a word of the `words!` enum `$ty` for the interpolation's `$field`.
macro_rules! interp_word {
    ($name:literal, $ty:ty, $field:ident, $doc:literal, $default:literal) => {
        Key {
            read: |r, v| choice(r, v, <$ty>::parse, <$ty>::NAMES, |i, w| i.$field = w),
            print: |s| s.interp.filter(|i| i.$field != <$ty>::default()).map(|i| i.$field.name().to_owned()),
            ..Key::new($name, $doc, $default).words(<$ty>::NAMES, false)
        }
    };
}

pub const INTERP: Key = interp_word!("interp", Method, method, "which interpolant the camera follows (all three are reported)", "`slerp`");
pub const WAY: Key = interp_word!("way", Way, way, "which way round the interpolation goes", "`short`");
