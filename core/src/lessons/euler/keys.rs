//! `replay=`: s in [0, 1] of the turn about the axis gimbal lock loses, on top of the Euler
//! model's angles (see [`crate::motion`]); it needs the Euler model.

use super::params::Replay;
use crate::exact::format;
use crate::state::limits::UNIT;
use crate::state::{Family, Form, Key, Keys, Number, Rotation};

/// The lesson's `lesson=` value (its keys need it to know they are at home).
pub const NAME: &str = "euler";

pub const KEYS: Keys = Keys {
    keys: &[Key {
        after: Some("p1"),
        form: Form::Numbers { numbers: &[Number::within(UNIT)], now: |s| Some(vec![s.params.get::<Replay>().0]) },
        read: |r, v| {
            let Some(v) = v else { return Ok(()) };
            // -0 is 0: one canonical form.
            let replay = Replay(r.single(v)? + 0.0);
            let home = r.state.lesson_is(NAME) && matches!(r.state.rotation, Rotation::Euler { .. });
            r.keep(home, replay, "it needs lesson=euler and model=euler");
            Ok(())
        },
        print: |s| Some(s.params.get::<Replay>().0).filter(|t| *t != 0.0).map(format),
        ..Key::new("replay", "s of the turn about the axis gimbal lock loses, out and back (model=euler)", "`0`")
    }],
};

impl Family for Replay {
    const KEYS: &'static Keys = &KEYS;
}
