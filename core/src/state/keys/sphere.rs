//! The hypersphere view: `sphere=` (its observer's orientation, to turn S³'s picture) and
//! `trail=` (recent orientations, drawn as a fading path).

use super::super::key::{Form, Key, wxyz};
use super::super::print::quaternion;
use super::super::{Problem, default_sphere_view};
use crate::quat;

pub const SPHERE: Key = Key {
    form: Form::Numbers { numbers: &wxyz(None), now: |s| Some(quat::to_wxyz(s.sphere).to_vec()) },
    read: |r, v| {
        if let Some(v) = v {
            r.state.sphere = r.quaternion(v)?;
        }
        Ok(())
    },
    print: |s| (s.sphere != default_sphere_view()).then(|| quaternion(s.sphere)),
    ..Key::new("sphere", "`w,x,y,z`, the orientation of the hypersphere view's observer", "a view from the front right")
};

pub const TRAIL: Key = Key {
    form: Form::Other("a list of orientations"),
    read: |r, v| {
        let Some(v) = v else { return Ok(()) };
        let items: Vec<&str> = v.split(';').filter(|i| !i.trim().is_empty()).collect();
        if items.len() > super::MAX_TRAIL {
            return Err(r.error(Problem::TooLarge { limit: super::MAX_TRAIL, what: "orientations" }));
        }
        r.state.trail = items.into_iter().map(|i| r.quaternion(i)).collect::<Result<_, _>>()?;
        Ok(())
    },
    print: |s| (!s.trail.is_empty()).then(|| s.trail.iter().map(|q| quaternion(*q)).collect::<Vec<_>>().join(";")),
    ..Key::new("trail", "`w,x,y,z;w,x,y,z;...`, recent orientations, oldest first (at most 1024)", "empty")
};
