//! `lesson=`: the lesson the state is in, one of the registry's.

use crate::state::error::Problem;
use crate::state::key::Key;

pub const LESSON: Key = Key {
    read: |r, v| {
        if let Some(v) = v {
            let found = r.lessons.iter().find(|l| l.info().name == v).copied();
            // The error lists the registry's names.
            let allowed = || Problem::UnknownValue { value: v.to_owned(), allowed: r.lessons.iter().map(|l| l.info().name).collect() };
            r.state.lesson = Some(found.ok_or_else(|| r.error(allowed()))?);
        }
        Ok(())
    },
    print: |s| s.lesson.map(|l| l.info().name.to_owned()),
    ..Key::new("lesson", "the lesson: a name `hypercam lessons` lists (its own keys are read in it only)", "none").words(&[], false)
};
