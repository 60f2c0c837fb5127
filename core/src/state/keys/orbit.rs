//! Where the camera orbits: `target=` (the point it looks at) and `dist=` (how far from it, in
//! the quaternion and Euler models; the polar model has its radius).

use glam::DVec3;

use super::super::Rotation;
use super::super::key::{Form, Key, Number, xyz};
use super::super::limits;
use super::super::print::list;
use crate::exact::format;

pub const TARGET: Key = Key {
    form: Form::Numbers { numbers: &xyz(limits::TARGET), now: |s| Some(s.target.to_array().to_vec()) },
    read: |r, v| {
        if let Some(v) = v {
            r.state.target = DVec3::from_array(r.numbers::<3>(v)?);
        }
        Ok(())
    },
    print: |s| (s.target != DVec3::ZERO).then(|| list(&s.target.to_array())),
    ..Key::new("target", "`x,y,z`, the point the camera orbits and looks at", "`0,0,0`")
};

/// The distance of the default state (and of a polar state, which keeps its own in its radius).
pub const DEFAULT_DIST: f64 = 5.0;

pub const DIST: Key = Key {
    form: Form::Numbers { numbers: &[Number::within(limits::DIST)], now: |s| Some(vec![s.dist]) },
    read: |r, v| {
        if matches!(r.state.rotation, Rotation::Polar { .. }) {
            r.ignored("model=polar takes its distance from the radius in polar=");
        }
        // Still read (and its range checked): a bad value is an error wherever it is.
        if let Some(v) = v {
            r.state.dist = r.single(v)?;
        }
        Ok(())
    },
    // Polar keeps its distance in its radius, and its `dist` is not written: one canonical form.
    print: |s| (s.dist != DEFAULT_DIST && !matches!(s.rotation, Rotation::Polar { .. })).then(|| format(s.dist)),
    ..Key::new("dist", "the distance to the target (quat and euler models)", "`5`")
};
