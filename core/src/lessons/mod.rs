//! The lessons of the lecture, registered in one place. The parser, the printer, the report,
//! the views, the app's menu and panels, the CLI's `lessons`, the snapshot goldens, the property
//! tests' states and the browser tests all walk [`LESSONS`], so a lesson cannot exist without
//! its text, its URL and its goldens.
//!
//! A lesson is a folder here (`NAME/mod.rs` holds its [`Info`] and its hooks of the
//! [`Lesson`] trait; `params.rs`, `keys.rs`, `model.rs`, `report.rs`, `scene.rs` the parts it
//! has; `README.md` and `picture.png`), a panel in `web/src/lessons/NAME.rs`, one line of
//! [`LESSONS`] (and of the web's panel list), and its browser test
//! `tests/e2e/lessons/NAME.test.mjs`.
//!
//! Each text is two to four sentences that are right where the lecture is not
//! (`shared/lecture/ERRATA.md`).

pub mod algebra;
pub mod arcball;
pub mod doublecover;
pub mod euler;
pub mod matrices;
pub mod polar;
pub mod slerp;
pub mod table;

pub use crate::state::{Info, Lesson};
use crate::state::{Key, Keys, Parsed, State, StateError};

/// The lessons in the lecture's order.
pub static LESSONS: &[&dyn Lesson] = &[
    &matrices::Matrices,
    &polar::PolarLesson,
    &euler::EulerLesson,
    &algebra::Algebra,
    &doublecover::DoubleCover,
    &arcball::ArcballLesson,
    &slerp::Slerp,
];

/// The families of keys that belong to no lesson (the exercise's), read and printed like a
/// lesson's keys, their values in the state's `params` beside a lesson's.
pub static FAMILIES: &[&Keys] = &[&crate::exercises::keys::KEYS];

impl State {
    /// Parses a state string with the lessons of the registry; see [`crate::state::keys`] for the
    /// keys. Unknown keys become warnings. (Written here, not in `state`, because it walks the
    /// registry, which sits above the state: the state's own parser takes the lessons it knows.)
    pub fn parse(s: &str) -> Result<Parsed, StateError> {
        crate::state::parse::parse(s, LESSONS, FAMILIES)
    }
}

/// Every key of the format in canonical order: the shared ones, the lessons' and the other
/// families' (what `split` knows, `--animate` sweeps and the table of keys lists).
#[must_use]
pub fn keys() -> Vec<&'static Key> {
    crate::state::keys::all(LESSONS.iter().map(|l| l.keys()).chain(FAMILIES.iter().copied()))
}

impl std::str::FromStr for State {
    type Err = StateError;
    fn from_str(s: &str) -> Result<State, StateError> {
        State::parse(s).map(|p| p.state)
    }
}

/// Every key state of every lesson, `(lesson, name, state)`, in the registry's order (the first
/// of each lesson is its opening state): what the goldens, the property tests and the
/// captions' checks walk.
pub fn key_states() -> impl Iterator<Item = (&'static dyn Lesson, &'static str, &'static str)> {
    LESSONS.iter().flat_map(|l| l.info().key_states.iter().map(move |(name, s)| (*l, *name, *s)))
}

/// The lesson named `name` (its `lesson=` value).
#[must_use]
pub fn find(name: &str) -> Option<&'static dyn Lesson> {
    index(name).map(|i| LESSONS[i])
}

/// The place in the registry of the lesson named `name`.
#[must_use]
pub fn index(name: &str) -> Option<usize> {
    LESSONS.iter().position(|l| l.info().name == name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::{Rotation, keys};

    fn open(name: &str) -> State {
        State::parse(find(name).unwrap().info().state).unwrap().state
    }

    #[test]
    fn the_registry_holds_each_lesson_once_under_its_folders_name() {
        let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lessons");
        for (i, l) in LESSONS.iter().enumerate() {
            let name = l.info().name;
            // Its name finds it, at its own place: not another lesson that claims the name first,
            // not the same lesson registered twice.
            assert_eq!(index(name), Some(i), "{name}: the registry's entry {i} is found at {:?}", index(name));
            assert!(find(name).is_some_and(|found| found == *l), "{name}: found as another lesson");
            assert_eq!(LESSONS.iter().filter(|m| ***m == **l).count(), 1, "{name}: registered more than once");
            assert!(folder.join(name).join("mod.rs").is_file(), "{name}: its folder core/src/lessons/{name}/");
        }
        assert_eq!(find("nope"), None);
    }

    #[test]
    fn every_lesson_key_has_one_place_and_one_owner() {
        let all: Vec<&str> = keys().iter().map(|k| k.name).collect();
        let mut sorted = all.clone();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), all.len(), "a key is declared twice: {all:?}");
        for l in LESSONS {
            for k in l.keys().keys {
                let after = k.after.unwrap_or_else(|| panic!("{}: {} names no shared key to follow", l.info().name, k.name));
                assert!(keys::SHARED.iter().any(|s| s.name == after), "{}: {} follows the unknown key {after}", l.info().name, k.name);
            }
        }
    }

    #[test]
    fn every_lesson_state_parses_cleanly_and_names_its_lesson() {
        for l in LESSONS {
            let info = l.info();
            assert_eq!(info.key_states[0].1, info.state, "{}: the first key state is the opening state", info.title);
            for (name, s) in info.key_states {
                let p = State::parse(s).unwrap_or_else(|e| panic!("{} {name}: {e}", info.title));
                assert!(p.warnings.is_empty(), "{} {name}: {:?}", info.title, p.warnings);
                assert_eq!(p.state.lesson, Some(*l), "{} {name}", info.title);
                assert_eq!(State::parse(&p.state.to_string()).unwrap().state, p.state, "{} {name}: prints and reads back", info.title);
            }
        }
    }

    #[test]
    fn each_lesson_opens_in_the_model_its_panel_drives() {
        assert!(open("slerp").interp.is_some(), "the slerp panel's keys come from its opening state");
        assert!(matches!(open("euler").rotation, Rotation::Euler { .. }));
        assert!(matches!(open("polar").rotation, Rotation::Polar { .. }));
        assert!(matches!(open("doublecover").rotation, Rotation::Quat(_)));
        assert!(open("arcball").ball_drag.is_some(), "the arcball lesson opens on a drag");
    }

    #[test]
    fn every_lesson_has_its_readme_and_picture_and_an_animation_in_it() {
        let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lessons");
        for l in LESSONS {
            let info = l.info();
            let dir = folder.join(info.name);
            let readme = std::fs::read_to_string(dir.join("README.md")).unwrap_or_else(|_| panic!("{}: no README.md in its folder", info.name));
            assert!(readme.starts_with(&format!("# {}\n", info.title)), "{}: the README's title is the lesson's", info.name);
            assert!(readme.contains("(picture.png)") && dir.join("picture.png").is_file(), "{}: the README shows its picture.png", info.name);
            assert!(readme.contains(info.state), "{}: the README gives its opening state", info.name);
            let a = info.animation;
            let base = State::parse(a.state).unwrap_or_else(|e| panic!("{}: {e}", info.name));
            assert_eq!(base.state.lesson, Some(*l), "{}: the animation's state is in the lesson", info.name);
        }
    }

    #[test]
    fn texts_have_two_to_four_sentences() {
        for l in LESSONS {
            let info = l.info();
            let sentences = info.text.matches(". ").count() + 1;
            assert!((2..=4).contains(&sentences), "{}: {sentences} sentences", info.title);
            assert!(info.summary.len() < 80, "{}: the menu line is too long", info.title);
        }
    }

    #[test]
    fn the_texts_say_what_the_errata_say() {
        let text = |name| find(name).unwrap().info().text;
        assert!(text("algebra").contains("kj = −i"));
        assert!(text("algebra").contains("non-commutative"));
        assert!(text("doublecover").contains("|q₁·q₂|"));
        assert!(text("arcball").contains("twice the arc"));
    }
}
