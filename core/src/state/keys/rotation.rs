//! The rotation model and its values: `model=`, `q=`, `euler=`, `order=`, `polar=`. The model
//! is read first (named, or inferred from the values given), so each value's key knows whether
//! its model is the state's; the others are ignored with a warning.

use glam::DQuat;

use super::super::key::{Form, Key, Number, wxyz};
use super::super::limits::{ELEVATION, RADIUS};
use super::super::parse::Reader;
use super::super::print::{list, quaternion};
use super::super::{Problem, Rotation};
use crate::euler::EulerOrder;
use crate::quat;

/// The models' words, in the order the errors list them.
pub const MODELS: &[&str] = &["quat", "euler", "polar"];

/// Whether `a`, `b` or `t` is given: the interpolant is then the orientation (model=quat).
fn interpolating(r: &Reader<'_>) -> bool {
    ["a", "b", "t"].iter().any(|k| r.given(k))
}

pub const MODEL: Key = Key {
    read: |r, v| {
        let model = match v {
            Some(v) => r.word(v, |v| MODELS.iter().find(|m| **m == v).copied(), MODELS)?,
            // No model named: the one whose values are given (the quaternion when none is).
            None => match (r.given("euler"), r.given("polar")) {
                (true, true) => return Err(r.error(Problem::Conflict("euler= and polar= are both given: say model=euler or model=polar"))),
                (true, false) => "euler",
                (false, true) => "polar",
                (false, false) => "quat",
            },
        };
        if interpolating(r) && model != "quat" {
            return Err(r.error(Problem::Conflict("a, b and t drive the orientation: they need model=quat")));
        }
        // The model's defaults; its key below sets its values.
        r.state.rotation = match model {
            "euler" => Rotation::Euler { deg: [0.0; 3] },
            "polar" => Rotation::Polar { azimuth: 0.0, elevation: 0.0, radius: 5.0 },
            _ => Rotation::Quat(DQuat::IDENTITY),
        };
        Ok(())
    },
    print: |s| (!matches!(s.rotation, Rotation::Quat(_))).then(|| s.rotation.model().to_owned()),
    ..Key::new("model", "the rotation model (inferred from `euler=`/`polar=` when absent)", "`quat`").words(MODELS, false)
};

pub const Q: Key = Key {
    form: Form::Numbers {
        numbers: &wxyz(None),
        now: |s| {
            Some(match s.rotation {
                Rotation::Quat(q) if s.interp.is_none() => quat::to_wxyz(q).to_vec(),
                _ => vec![1.0, 0.0, 0.0, 0.0],
            })
        },
    },
    read: |r, v| {
        match r.state.rotation {
            Rotation::Euler { .. } => r.ignored("model=euler takes its orientation from euler="),
            Rotation::Polar { .. } => r.ignored("model=polar takes its orientation from polar="),
            // The interpolant is the orientation: a q beside it would be a second truth.
            Rotation::Quat(_) if interpolating(r) => r.ignored("a, b and t give the orientation"),
            Rotation::Quat(_) => {
                if let Some(v) = v {
                    r.state.rotation = Rotation::Quat(r.quaternion(v)?);
                }
            }
        }
        Ok(())
    },
    print: |s| match s.rotation {
        Rotation::Quat(q) if q != DQuat::IDENTITY && s.interp.is_none() => Some(quaternion(q)),
        _ => None,
    },
    ..Key::new("q", "`w,x,y,z`, normalized, sign kept", "`1,0,0,0`")
};

pub const EULER: Key = Key {
    form: Form::Numbers {
        numbers: &[Number::ANY; 3],
        now: |s| {
            Some(match s.rotation {
                Rotation::Euler { deg } => deg.to_vec(),
                _ => vec![0.0; 3],
            })
        },
    },
    read: |r, v| {
        match r.state.rotation {
            Rotation::Euler { .. } => {
                if let Some(v) = v {
                    r.state.rotation = Rotation::Euler { deg: r.numbers::<3>(v)? };
                }
            }
            Rotation::Polar { .. } => r.ignored("model=polar does not use euler="),
            Rotation::Quat(_) => r.ignored("model=quat does not use euler= (say model=euler)"),
        }
        Ok(())
    },
    print: |s| match s.rotation {
        Rotation::Euler { deg } if deg != [0.0; 3] => Some(list(&deg)),
        _ => None,
    },
    ..Key::new("euler", "three angles in degrees, in `order`", "`0,0,0`")
};

pub const ORDER: Key = Key {
    // Matched in any case by `EulerOrder::parse`, and echoed as typed in an error.
    any_case: false,
    ..word_key!("order", EulerOrder, order, "the Tait-Bryan order of the Euler angles (every model reports its angles in it)", "`YXZ`")
};

pub const POLAR: Key = Key {
    form: Form::Numbers {
        numbers: &[
            Number { names: &["azimuth", "az"], range: None },
            Number { names: &["elevation", "el"], range: Some(ELEVATION) },
            Number { names: &["radius", "r"], range: Some(RADIUS) },
        ],
        now: |s| {
            Some(match s.rotation {
                Rotation::Polar { azimuth, elevation, radius } => vec![azimuth, elevation, radius],
                _ => vec![0.0, 0.0, s.dist],
            })
        },
    },
    read: |r, v| {
        match r.state.rotation {
            Rotation::Polar { .. } => {
                if let Some(v) = v {
                    let [azimuth, elevation, radius] = r.numbers::<3>(v)?;
                    r.state.rotation = Rotation::Polar { azimuth, elevation, radius };
                }
            }
            Rotation::Euler { .. } => r.ignored("model=euler does not use polar="),
            Rotation::Quat(_) => r.ignored("model=quat does not use polar= (say model=polar)"),
        }
        Ok(())
    },
    print: |s| match s.rotation {
        Rotation::Polar { azimuth, elevation, radius } if [azimuth, elevation, radius] != [0.0, 0.0, 5.0] => {
            Some(list(&[azimuth, elevation, radius]))
        }
        _ => None,
    },
    ..Key::new("polar", "`azimuth,elevation,radius`: degrees, degrees, and the distance to the target", "`0,0,5`")
};
