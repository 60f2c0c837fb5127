//! The arcball: `arcball=` (the mapping of a drag to a rotation), `axis=` (its constraint), and
//! a drag held in the state, `p0=` and `p1=` (any quaternion state may hold one; the arcball
//! lesson draws it).

use glam::DVec2;

use super::super::key::{Form, Key, xy};
use super::super::limits::BALL;
use super::super::print::list;
use super::super::{Problem, Rotation};
use crate::arcball::{Constraint, Mapping};
use crate::lessons::arcball::model::BallDrag;

pub const ARCBALL: Key =
    word_key!("arcball", Mapping, arcball.mapping, "how a drag turns: Shoemake's arcball, or the lecture's screen as full turns", "`shoemake`");

pub const AXIS: Key =
    word_key!("axis", Constraint, arcball.constraint, "the drag's constraint: none, or an axis of the camera or of the body", "`free`");

const TOGETHER: &str = "p0 and p1 (they come together)";

pub const P0: Key = Key {
    form: Form::Numbers { numbers: &xy(BALL), now: |s| Some(s.ball_drag?.p0.to_array().to_vec()) },
    read: |r, v| {
        let Some(v) = v else {
            return if r.given("p1") { Err(r.error(Problem::Missing { needs: TOGETHER })) } else { Ok(()) };
        };
        if !r.given("p1") {
            return Err(super::super::StateError::new("p1", Problem::Missing { needs: TOGETHER }));
        }
        if !matches!(r.state.rotation, Rotation::Quat(_)) || r.state.interp.is_some() {
            return Err(r.error(Problem::Conflict("p0 and p1 drag the quaternion model's q: they need model=quat without a, b, t")));
        }
        let p0 = DVec2::from_array(r.numbers::<2>(v)?);
        r.state.ball_drag = Some(BallDrag { p0, p1: p0 });
        Ok(())
    },
    print: |s| s.ball_drag.map(|d| list(&d.p0.to_array())),
    ..Key::new(
        "p0",
        "`x,y`, an arcball drag's press point in ball coordinates (centre 0, radius 1, y up); with `p1`, model=quat only: the camera is `q` followed by the drag",
        "none",
    )
};

pub const P1: Key = Key {
    form: Form::Numbers { numbers: &xy(BALL), now: |s| Some(s.ball_drag?.p1.to_array().to_vec()) },
    read: |r, v| {
        if let Some(v) = v {
            let p1 = DVec2::from_array(r.numbers::<2>(v)?);
            if let Some(d) = r.state.ball_drag.as_mut() {
                d.p1 = p1;
            }
        }
        Ok(())
    },
    print: |s| s.ball_drag.map(|d| list(&d.p1.to_array())),
    ..Key::new("p1", "`x,y`, the drag's current point in ball coordinates", "none")
};
