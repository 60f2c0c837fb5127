//! `probe=x,y,z`: the world point the lesson traces to NDC (each coordinate within ±1000).

use glam::DVec3;

use super::model::PROBE_LIMIT;
use super::params::Probe;
use crate::state::key::xyz;
use crate::state::limits::{Range, closed};
use crate::state::print::list;
use crate::state::{Family, Form, Key, Keys};

/// The lesson's `lesson=` value (its keys need it to know they are at home).
pub const NAME: &str = "matrices";

/// Each coordinate of the probe.
pub const PROBE: Range = closed(-PROBE_LIMIT, PROBE_LIMIT, "each coordinate must be within ±1000");

pub const KEYS: Keys = Keys {
    keys: &[Key {
        after: Some("far"),
        form: Form::Numbers { numbers: &xyz(PROBE), now: |s| Some(s.params.get::<Probe>().0.to_array().to_vec()) },
        read: |r, v| {
            let Some(v) = v else { return Ok(()) };
            let probe = Probe(DVec3::from_array(r.numbers::<3>(v)?));
            r.keep(r.state.lesson_is(NAME), probe, "only lesson=matrices has a probe");
            Ok(())
        },
        print: |s| {
            let p = s.params.get::<Probe>();
            (p != Probe::default()).then(|| list(&p.0.to_array()))
        },
        ..Key::new("probe", "`x,y,z`, a world point traced to NDC", "`1.2,1,0.6`")
    }],
};

impl Family for Probe {
    const KEYS: &'static Keys = &KEYS;
}
