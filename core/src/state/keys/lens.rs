//! The camera's lens: `fov=`, `aspect=`, `near=`, `far=` (and far beyond near).

use super::super::Problem;
use super::super::key::{Form, Key, Number};
use super::super::limits;
use crate::camera::Lens;
use crate::exact::format;

/// A number of the lens: read within its range into `Lens::$field`, printed when not the
/// default lens's.
macro_rules! lens_key {
    ($name:literal, $field:ident, $range:expr, $doc:literal, $default:literal, $rule:expr) => {
        Key {
            name: $name,
            doc: $doc,
            default: $default,
            form: Form::Numbers { numbers: &[Number::within($range)], now: |s| Some(vec![s.lens.$field]) },
            read: |r, v| {
                r.single_into(v, |s| &mut s.lens.$field)?;
                $rule(r)
            },
            print: |s| (s.lens.$field != Lens::default().$field).then(|| format(s.lens.$field)),
            ..Key::BLANK
        }
    };
}

/// No rule across keys.
fn none(_: &mut super::super::parse::Reader<'_>) -> Result<(), super::super::StateError> {
    Ok(())
}

pub const FOV: Key = lens_key!("fov", fov, limits::FOV, "the vertical field of view, degrees", "`60`", none);
pub const ASPECT: Key = lens_key!("aspect", aspect, limits::ASPECT, "width / height of the camera image", "`1.5`", none);
pub const NEAR: Key = lens_key!("near", near, limits::NEAR, "the near clip plane", "`0.1`", none);
pub const FAR: Key = lens_key!("far", far, limits::FAR, "the far clip plane, beyond `near`", "`100`", |r: &mut super::super::parse::Reader<'_>| {
    let l = r.state.lens;
    if l.far <= l.near {
        // Name the key the user wrote (far, unless only near was given).
        let (key, value) = if r.given("far") { ("far", l.far) } else { ("near", l.near) };
        return Err(super::super::StateError::new(key, Problem::OutOfRange { value, allowed: "far must be greater than near" }));
    }
    Ok(())
});
