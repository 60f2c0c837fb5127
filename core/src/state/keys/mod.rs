//! The keys of the state format: the shared keys' records in canonical order ([`SHARED`]),
//! where a family's keys go among them, and the limits on a whole string. Each record is in
//! the file of what it sets (the lesson, the rotation, the orbit, the interpolation, the lens,
//! the hypersphere view, the arcball, the presentation); the table of keys for people is
//! generated from the records (`hypercam keys`, [`table::table`]).

use super::key::{Key, Keys};

/// A key whose value is a word of the `words!` enum `$ty` (read in any case), held at the
/// state's `$field` and printed unless it is the enum's default.
macro_rules! word_key {
    ($name:literal, $ty:ty, $($field:ident).+, $doc:literal, $default:literal) => {
        Key {
            read: |r, v| r.word_into(v, <$ty>::parse, <$ty>::NAMES, |s| &mut s.$($field).+),
            print: |s| (s.$($field).+ != <$ty>::default()).then(|| s.$($field).+.name().to_owned()),
            ..Key::new($name, $doc, $default).words(<$ty>::NAMES, false)
        }
    };
}

mod arcball;
mod interp;
mod lens;
mod lesson;
mod orbit;
mod presentation;
mod rotation;
mod sphere;
pub mod table;

pub use orbit::DEFAULT_DIST;
pub use rotation::MODELS;

/// The shared keys, in the order the canonical string writes them. A family's keys (a lesson's:
/// `probe`, `q1`, `q2`, `turn`, `replay`) go right after the shared key each names; [`all`]
/// lists them in place.
pub const SHARED: &[Key] = &[
    lesson::LESSON,
    rotation::MODEL,
    rotation::Q,
    rotation::EULER,
    rotation::ORDER,
    rotation::POLAR,
    orbit::TARGET,
    orbit::DIST,
    interp::A,
    interp::B,
    interp::T,
    interp::INTERP,
    interp::WAY,
    lens::FOV,
    lens::ASPECT,
    lens::NEAR,
    lens::FAR,
    sphere::SPHERE,
    sphere::TRAIL,
    arcball::ARCBALL,
    arcball::AXIS,
    arcball::P0,
    arcball::P1,
    // How the state is shown (see `crate::presentation`), last: a lesson's URL reads first what it shows.
    presentation::VIEWS,
    presentation::PANEL,
    presentation::SCALE_KEY,
    presentation::THEME,
    presentation::CONV,
];

/// Where `key` of `family` goes in the canonical string: a shared key at its place in
/// [`SHARED`], a family's right after the shared key it names, in its family's order (keys of
/// two families after the same shared key by name, so the order never depends on which family
/// came first). `None` for a family's key that names no shared key.
#[must_use]
pub fn position(key: &Key, family: &Keys) -> Option<(usize, usize, &'static str)> {
    let at = |name: &str| SHARED.iter().position(|k| k.name == name);
    match key.after {
        None => Some((at(key.name)?, 0, "")),
        Some(after) => Some((at(after)?, 1 + family.keys.iter().position(|k| k.name == key.name)?, key.name)),
    }
}

/// Every key of the format, the shared ones and those of `families`, in canonical order.
#[must_use]
pub fn all<'f>(families: impl IntoIterator<Item = &'f Keys>) -> Vec<&'static Key> {
    let shared = SHARED.iter().map(|k| (position(k, &Keys::NONE), k));
    let own = families.into_iter().flat_map(|f| f.keys.iter().map(move |k| (position(k, f), k)));
    let mut keys: Vec<_> = shared.chain(own).collect();
    keys.sort_by_key(|(at, _)| at.unwrap_or((usize::MAX, 0, "")));
    keys.into_iter().map(|(_, k)| k).collect()
}

/// The most orientations a trail may hold (a hostile URL cannot make the picture expensive).
pub const MAX_TRAIL: usize = 1024;
/// The longest state string accepted.
pub const MAX_LEN: usize = 64 * 1024;
