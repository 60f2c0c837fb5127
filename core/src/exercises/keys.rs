//! The exercise's keys, a family that belongs to no lesson: `ex=KIND`, `seed=N`, `tol=`,
//! `answers=hidden`, and the givens written out, each `ex_NAME=` after the lecture's name of
//! the given (`ex_q`, `ex_euler`…: `q=` is the live camera, `axis=` the arcball's constraint).
//! They go after the arcball's keys in the canonical string, before the presentation's. A
//! given or a setting without `ex=` is ignored with a warning; a bad value is an error either
//! way, naming the key.

use glam::{DVec2, DVec3};

use super::{Exercise, Givens, NAMES};
use crate::euler::EulerOrder;
use crate::exact::format;
use crate::interp::Way;
use crate::state::key::{Form, Key, Keys, Number};
use crate::state::limits::{ASPECT, BALL, DIST, FAR, FOV, NEAR, Range, TARGET, UNIT, closed};
use crate::state::params::Family;
use crate::state::parse::Reader;
use crate::state::print::{list, quaternion};
use crate::state::{Problem, State, StateError};

/// `seed=`: a whole number.
pub const SEED: Range = closed(0.0, super::MAX_SEED as f64, "must be a whole number from 0 to 4294967295");
/// `tol=`, degrees.
pub const TOL: Range = closed(1e-9, 90.0, "must be in (0, 90]");
/// `ex_euler=` and `ex_angle=`, degrees.
pub const DEGREES: Range = closed(-720.0, 720.0, "must be in [-720, 720] degrees");
/// Each coordinate of `ex_axis=` and `ex_probe=`.
pub const AXIS: Range = closed(-1000.0, 1000.0, "each coordinate must be in [-1000, 1000]");

const AFTER: Option<&str> = Some("p1");
const OUTSIDE: &str = "it needs ex=";

/// The state's exercise.
fn exercise(s: &State) -> Exercise {
    s.params.get::<Exercise>()
}

/// Changes the exercise the reader holds, kept when it has a kind.
fn update(r: &mut Reader<'_>, f: impl FnOnce(&mut Exercise)) {
    let mut e = exercise(r.state);
    let posed = e.kind.is_some();
    f(&mut e);
    r.keep(posed, e, OUTSIDE);
}

/// Reads a given, when given, with `read`, into the written givens.
fn given<'a, T>(
    r: &mut Reader<'a>,
    v: Option<&str>,
    read: impl FnOnce(&Reader<'a>, &str) -> Result<T, StateError>,
    set: impl FnOnce(&mut Givens, T),
) -> Result<(), StateError> {
    if let Some(v) = v {
        let x = read(r, v)?;
        update(r, |e| set(&mut e.written, x));
    }
    Ok(())
}

macro_rules! quat_given {
    ($key:literal, $field:ident, $doc:literal) => {
        Key {
            after: AFTER,
            form: GIVEN,
            read: |r, v| given(r, v, Reader::quaternion, |g, q| g.$field = Some(q)),
            print: |s| exercise(s).written.$field.map(quaternion),
            ..Key::new($key, $doc, "the seed's")
        }
    };
}

/// A given of one number within a range (`ex_fov=`…).
macro_rules! number_given {
    ($key:literal, $field:ident, $range:expr, $doc:literal) => {
        Key {
            after: AFTER,
            form: GIVEN,
            read: |r, v| given(r, v, |r, v| within(r, [r.single(v)?], $range).map(|[x]| x), |g, x| g.$field = Some(x)),
            print: |s| exercise(s).written.$field.map(format),
            ..Key::new($key, $doc, "the seed's")
        }
    };
}

/// A given of `N` numbers within a range, a point (`ex_p0=`, `ex_probe=`…), made by `make`.
macro_rules! point_given {
    ($key:literal, $field:ident, $n:literal, $make:expr, $range:expr, $doc:literal) => {
        Key {
            after: AFTER,
            form: GIVEN,
            read: |r, v| given(r, v, |r, v| within(r, r.numbers::<$n>(v)?, $range).map($make), |g, p| g.$field = Some(p)),
            print: |s| exercise(s).written.$field.map(|p| list(&p.to_array())),
            ..Key::new($key, $doc, "the seed's")
        }
    };
}

/// What a given is to `--animate`: not a number to sweep (an exercise's numbers are asked,
/// not shown moving).
const GIVEN: Form = Form::Other("an exercise's given");

/// `xs`, each within `range`, or the error naming the key and the range.
fn within<const N: usize>(r: &Reader<'_>, xs: [f64; N], range: Range) -> Result<[f64; N], StateError> {
    match xs.iter().find(|x| !range.contains(**x)) {
        Some(&value) => Err(r.error(Problem::OutOfRange { value, allowed: range.text })),
        None => Ok(xs),
    }
}

/// A nonzero axis as written.
fn axis(r: &Reader<'_>, v: &str) -> Result<DVec3, StateError> {
    let a = DVec3::from_array(within(r, r.numbers::<3>(v)?, AXIS)?);
    if a == DVec3::ZERO {
        return Err(r.error(Problem::Conflict("the axis must not be (0, 0, 0)")));
    }
    Ok(a)
}

pub const KEYS: Keys = Keys {
    keys: &[
        Key {
            after: AFTER,
            read: |r, v| {
                if let Some(v) = v {
                    let kind = r.word(v, |w| NAMES.iter().copied().find(|n| *n == w), NAMES)?;
                    r.state.params.set(Exercise { kind: Some(kind), ..exercise(r.state) });
                }
                Ok(())
            },
            print: |s| exercise(s).kind.map(str::to_owned),
            ..Key::new("ex", "the exercise's kind (docs/exercises.md)", "none").words(NAMES, false)
        },
        Key {
            after: AFTER,
            form: Form::Numbers { numbers: &[Number::within(SEED)], now: |s| Some(vec![exercise(s).seed as f64]) },
            read: |r, v| {
                if let Some(v) = v {
                    let x = r.single(v)?;
                    if x.fract() != 0.0 {
                        return Err(r.error(Problem::OutOfRange { value: x, allowed: SEED.text }));
                    }
                    update(r, |e| e.seed = x as u64);
                }
                Ok(())
            },
            print: |s| Some(exercise(s).seed).filter(|&n| n != super::DEFAULT_SEED).map(|n| n.to_string()),
            ..Key::new("seed", "the exercise's numbers: each seed draws other givens, the same in every release", "`1`")
        },
        Key {
            after: AFTER,
            form: Form::Numbers {
                numbers: &[Number::within(TOL)],
                now: |s| {
                    let e = exercise(s);
                    Some(vec![e.tol.unwrap_or_else(|| super::default_tolerance(e.kind.unwrap_or_default()))])
                },
            },
            read: |r, v| {
                if let Some(v) = v {
                    let t = r.single(v)?;
                    update(r, |e| e.tol = Some(t));
                }
                Ok(())
            },
            print: |s| exercise(s).tol.map(format),
            ..Key::new(
                "tol",
                "the tolerance of the marking (degrees of rotation; a distance in NDC for `ndc`)",
                "`0.25` (`3` for `reach`, `0.002` for `ndc`)",
            )
        },
        Key {
            after: AFTER,
            read: |r, v| {
                if let Some(v) = v {
                    let hidden = r.word(v, |w| ["shown", "hidden"].iter().position(|n| *n == w), &["shown", "hidden"])? == 1;
                    update(r, |e| e.answers_hidden = hidden);
                }
                Ok(())
            },
            print: |s| exercise(s).answers_hidden.then(|| "hidden".to_owned()),
            ..Key::new("answers", "`hidden`: the page offers no *Show the answer* (an exam)", "`shown`").words(&["shown", "hidden"], false)
        },
        Key {
            after: AFTER,
            form: GIVEN,
            read: |r, v| given(r, v, |r, v| within(r, r.numbers::<3>(v)?, DEGREES), |g, e| g.euler = Some(e)),
            print: |s| exercise(s).written.euler.map(|e| list(&e)),
            ..Key::new("ex_euler", "`A,B,C`: an exercise's Euler angles, degrees", "the seed's")
        },
        Key {
            after: AFTER,
            read: |r, v| given(r, v, |r, v| r.word(v, EulerOrder::parse, EulerOrder::NAMES), |g, o| g.order = Some(o)),
            print: |s| exercise(s).written.order.map(|o| o.name().to_owned()),
            ..Key::new("ex_order", "the order of an exercise's Euler angles", "the seed's").words(EulerOrder::NAMES, false)
        },
        Key {
            after: AFTER,
            read: |r, v| {
                given(
                    r,
                    v,
                    |r, v| r.word(v, |w| ["intrinsic", "extrinsic"].iter().position(|n| *n == w), &["intrinsic", "extrinsic"]),
                    |g, k| {
                        g.extrinsic = Some(k == 1);
                    },
                )
            },
            print: |s| exercise(s).written.extrinsic.map(|e| if e { "extrinsic" } else { "intrinsic" }.to_owned()),
            ..Key::new("ex_frame", "`intrinsic` (about the turned axes) or `extrinsic` (about the fixed ones)", "the seed's")
                .words(&["intrinsic", "extrinsic"], false)
        },
        quat_given!("ex_q", q, "`w,x,y,z`: an exercise's rotation (the target view of `reach`, the camera of `ndc`; normalized, sign kept)"),
        quat_given!("ex_q1", q1, "`w,x,y,z`: a product's first factor"),
        quat_given!("ex_q2", q2, "`w,x,y,z`: a product's second factor"),
        quat_given!("ex_a", a, "`w,x,y,z`: an interpolation exercise's first key"),
        quat_given!("ex_b", b, "`w,x,y,z`: its second key"),
        number_given!("ex_t", t, UNIT, "an interpolation exercise's t, in [0, 1]"),
        Key {
            after: AFTER,
            read: |r, v| given(r, v, |r, v| r.word(v, Way::parse, Way::NAMES), |g, w| g.way = Some(w)),
            print: |s| exercise(s).written.way.map(|w| w.name().to_owned()),
            ..Key::new("ex_way", "an interpolation exercise's way round", "`short`").words(Way::NAMES, false)
        },
        Key {
            after: AFTER,
            form: GIVEN,
            read: |r, v| given(r, v, axis, |g, a| g.axis = Some(a)),
            print: |s| exercise(s).written.axis.map(|a| list(&a.to_array())),
            ..Key::new("ex_axis", "`x,y,z`: an exercise's axis as written (not normalized)", "the seed's")
        },
        number_given!("ex_angle", angle, DEGREES, "an exercise's angle, degrees"),
        point_given!("ex_p0", p0, 2, DVec2::from_array, BALL, "`x,y`: an arcball exercise's press point, ball coordinates"),
        point_given!("ex_p1", p1, 2, DVec2::from_array, BALL, "`x,y`: its current point"),
        point_given!("ex_target", target, 3, DVec3::from_array, TARGET, "`x,y,z`: the target an NDC exercise's camera orbits"),
        number_given!("ex_dist", dist, DIST, "its distance from the target"),
        number_given!("ex_fov", fov, FOV, "its vertical field of view, degrees"),
        number_given!("ex_aspect", aspect, ASPECT, "its aspect (width / height)"),
        number_given!("ex_near", near, NEAR, "its near plane's distance"),
        number_given!("ex_far", far, FAR, "its far plane's distance"),
        point_given!(
            "ex_probe",
            probe,
            3,
            DVec3::from_array,
            AXIS,
            "`x,y,z`: the world point an NDC exercise takes to NDC (its camera is `ex_q`, `ex_target`…)"
        ),
    ],
};

impl Family for Exercise {
    const KEYS: &'static Keys = &KEYS;
}
