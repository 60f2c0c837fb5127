//! One key of the state format as one record: its name, its one line of documentation and its
//! default for the table of keys, whether it can be animated (its numbers, their names and
//! their ranges), and the two functions that read it into a [`State`] and print it back. The
//! shared keys are a table of these ([`super::keys::SHARED`]); a lesson's own keys are another
//! ([`Keys`], its [`super::Lesson::keys`]), and so would be a family of keys that belongs to no
//! lesson. The parser, the printer, the `--animate` spec and the generated table of keys
//! (`hypercam keys`, `docs/state-format.md`) all read the records, so a key is written once.

use super::State;
use super::error::StateError;
use super::limits::Range;
use super::parse::Reader;

/// One key of the state format.
#[derive(Clone, Copy)]
pub struct Key {
    pub name: &'static str,
    /// A family's key (a lesson's): the shared key it is written right after, so that adding a
    /// lesson never moves a key of a canonical string. `None` for a shared key, which has its
    /// own place in the shared table.
    pub after: Option<&'static str>,
    /// What the value is, in one line (the table of keys).
    pub doc: &'static str,
    /// Its default, as the table says it (a value, or in words: "none", "all three").
    pub default: &'static str,
    /// Its value is read in any case (lower-cased before [`Key::read`]: `model=QUAT`).
    pub any_case: bool,
    /// The numbers `--animate` sweeps, or what the value is instead.
    pub form: Form,
    /// Reads the key's value (`None` when the string does not give it) into the reader's
    /// state. Every key is read, given or not, the shared ones in the table's order and then
    /// the families' (a lesson's keys in every lesson: a bad value is an error wherever it
    /// is, and is then ignored with a warning outside its lesson), so a rule across keys sits
    /// in the read of the later key (`far` checks `near`, `p0` that `p1` comes with it).
    pub read: fn(&mut Reader<'_>, Option<&str>) -> Result<(), StateError>,
    /// Its canonical text in `state`, or `None` when it is left out (its default, or absent).
    pub print: fn(&State) -> Option<String>,
}

/// What a key's value is, for `--animate`.
#[derive(Clone, Copy)]
pub enum Form {
    /// Numbers that can be swept: each with its names (`polar.el`) and its range, and the
    /// values a state holds (its defaults where it does not write them; `None` where it has
    /// none: no interpolation, no drag).
    Numbers { numbers: &'static [Number], now: fn(&State) -> Option<Vec<f64>> },
    /// One of `words` (its enum's table; none listed: the lesson's names, the registry's), or
    /// a comma list of them when `list`.
    Words { words: &'static [&'static str], list: bool },
    /// Anything else: what it is ("a list of orientations").
    Other(&'static str),
}

impl Form {
    /// What a value of this form is, for `--animate`'s refusal ("a word").
    #[must_use]
    pub fn what(&self) -> &'static str {
        match self {
            Form::Numbers { .. } => "numbers",
            Form::Words { list: false, .. } => "a word",
            Form::Words { list: true, .. } => "a list of words",
            Form::Other(what) => what,
        }
    }
}

/// One number of a key: the names `--animate KEY.NAME` knows it by (none: only its position)
/// and the range the parser holds it to (none: any finite number).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Number {
    pub names: &'static [&'static str],
    pub range: Option<Range>,
}

impl Number {
    /// A number known by its position only, of any finite value.
    pub const ANY: Number = Number { names: &[], range: None };

    /// A number known by its position, within `range`.
    #[must_use]
    pub const fn within(range: Range) -> Number {
        Number { names: &[], range: Some(range) }
    }
}

/// `w`, `x`, `y`, `z`: a quaternion's numbers (each within `range`, if any).
#[must_use]
pub const fn wxyz(range: Option<Range>) -> [Number; 4] {
    [Number { names: &["w"], range }, Number { names: &["x"], range }, Number { names: &["y"], range }, Number { names: &["z"], range }]
}

/// `x`, `y`, `z`: a point's numbers, each within `range`.
#[must_use]
pub const fn xyz(range: Range) -> [Number; 3] {
    let range = Some(range);
    [Number { names: &["x"], range }, Number { names: &["y"], range }, Number { names: &["z"], range }]
}

/// `x`, `y`: a point of the plane's numbers, each within `range`.
#[must_use]
pub const fn xy(range: Range) -> [Number; 2] {
    let range = Some(range);
    [Number { names: &["x"], range }, Number { names: &["y"], range }]
}

impl Key {
    /// A key with nothing to read or print, for the records to start from (`..Key::BLANK`).
    pub const BLANK: Key =
        Key { name: "", after: None, doc: "", default: "", any_case: false, form: Form::Other("a value"), read: |_, _| Ok(()), print: |_| None };

    /// A key named `name` with its table's `doc` and `default` that reads and prints nothing: a
    /// record says what it adds (`Key { read, print, ..Key::new(name, doc, default) }`).
    #[must_use]
    pub const fn new(name: &'static str, doc: &'static str, default: &'static str) -> Key {
        // Without the tables (feature `key-docs`), their words are not kept in the binary: no
        // static refers to them, so the linker drops them (the page's modules).
        #[cfg(not(feature = "key-docs"))]
        let (doc, default) = {
            let _ = (doc, default);
            ("", "")
        };
        Key { name, doc, default, ..Key::BLANK }
    }

    /// This key with its value one of `words` (read in any case), or a comma list of them.
    #[must_use]
    pub const fn words(self, words: &'static [&'static str], list: bool) -> Key {
        Key { any_case: true, form: Form::Words { words, list }, ..self }
    }

    /// Its numbers, when it holds numbers that can be animated.
    #[must_use]
    pub fn numbers(&self) -> Option<&'static [Number]> {
        match self.form {
            Form::Numbers { numbers, .. } => Some(numbers),
            Form::Words { .. } | Form::Other(_) => None,
        }
    }
}

/// A family of keys and the rules that read and write them: a lesson's own keys (each placed
/// after a shared key), or a family that belongs to no lesson. Its values live in the state's
/// [`super::params::Params`], as one value of a type that names this record
/// ([`super::params::Family`]).
#[derive(Clone, Copy)]
pub struct Keys {
    pub keys: &'static [Key],
}

impl Keys {
    /// A lesson without keys of its own.
    pub const NONE: Keys = Keys { keys: &[] };
}
