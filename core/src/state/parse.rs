//! Text to [`State`]: split, read every key with its record's rule, name the key of the first
//! problem.

use glam::DQuat;

use super::error::{Problem, StateError, Warning};
use super::key::{Key, Keys};
use super::keys;
use super::lesson::Lesson;
use super::limits;
use super::{Family, Parsed, State};
use crate::exact as number;
use crate::quat;

type Result<T> = std::result::Result<T, StateError>;

/// The raw `key=value` pairs of the known keys (the shared ones and every family's).
pub struct Pairs {
    values: Vec<(&'static str, String)>,
}

impl Pairs {
    /// The value given for `key`, as written (words in lower case).
    #[must_use]
    pub fn get(&self, key: &str) -> Option<&str> {
        self.values.iter().find(|(k, _)| *k == key).map(|(_, v)| v.as_str())
    }

    /// The pairs of `values`, as if split from a string (the property tests make states so).
    #[cfg(test)]
    pub(crate) fn of(values: Vec<(&'static str, String)>) -> Pairs {
        Pairs { values }
    }
}

/// What a key's [`Key::read`] reads from and into: the pairs given, the state so far (the keys
/// before it in the order of reading are in it), the warnings, the lessons `lesson=` may name,
/// and the key itself (its name for the messages, its numbers' ranges for [`Reader::numbers`]).
pub struct Reader<'a> {
    pub pairs: &'a Pairs,
    pub state: &'a mut State,
    pub warnings: &'a mut Vec<Warning>,
    pub lessons: &'a [&'static dyn Lesson],
    key: &'static Key,
}

impl<'a> Reader<'a> {
    /// A reader of `key` (the parser makes one for every key; the property tests read a lesson's
    /// keys into a state they drew).
    #[cfg(test)]
    pub(crate) fn for_key(
        pairs: &'a Pairs,
        state: &'a mut State,
        warnings: &'a mut Vec<Warning>,
        lessons: &'a [&'static dyn Lesson],
        key: &'static Key,
    ) -> Reader<'a> {
        Reader { pairs, state, warnings, lessons, key }
    }

    /// Whether the string gives `key`.
    #[must_use]
    pub fn given(&self, key: &str) -> bool {
        self.pairs.get(key).is_some()
    }

    /// Warns that this key, when given, is ignored and why.
    pub fn ignored(&mut self, why: &str) {
        if self.given(self.key.name) {
            self.warnings.push(Warning { key: self.key.name.to_owned(), message: format!("ignored: {why}") });
        }
    }

    /// The error `problem` of this key.
    #[must_use]
    pub fn error(&self, problem: Problem) -> StateError {
        StateError::new(self.key.name, problem)
    }

    /// A family's values read from this key, kept where the key is at home (its lesson, its
    /// model), else ignored with a warning saying `why` (a bad value was an error either way).
    pub fn keep<T: Family>(&mut self, at_home: bool, value: T, why: &str) {
        if at_home {
            self.state.params.set(value);
        } else {
            self.ignored(why);
        }
    }

    /// `N` comma-separated finite numbers, each within its range in the key's record.
    pub fn numbers<const N: usize>(&self, v: &str) -> Result<[f64; N]> {
        let xs = numbers::<N>(self.key.name, v)?;
        for (x, n) in xs.iter().zip(self.key.numbers().unwrap_or_default()) {
            if let Some(range) = &n.range {
                within(self.key.name, *x, range)?;
            }
        }
        Ok(xs)
    }

    /// One number within the key's range.
    pub fn single(&self, v: &str) -> Result<f64> {
        self.numbers::<1>(v).map(|[x]| x)
    }

    /// A unit quaternion `w,x,y,z` (normalized, sign kept).
    pub fn quaternion(&self, v: &str) -> Result<DQuat> {
        quaternion(self.key.name, v)
    }

    /// When given, one of an enum's words into the field of the state `at` picks.
    pub fn word_into<T>(
        &mut self,
        v: Option<&str>,
        parse: fn(&str) -> Option<T>,
        allowed: &'static [&'static str],
        at: fn(&mut State) -> &mut T,
    ) -> Result<()> {
        if let Some(v) = v {
            *at(self.state) = self.word(v, parse, allowed)?;
        }
        Ok(())
    }

    /// When given, one number within the key's range into the field of the state `at` picks.
    pub fn single_into(&mut self, v: Option<&str>, at: fn(&mut State) -> &mut f64) -> Result<()> {
        if let Some(v) = v {
            *at(self.state) = self.single(v)?;
        }
        Ok(())
    }

    /// One of an enum's words (`parse` is its table's), or the error listing `allowed`.
    pub fn word<T>(&self, v: &str, parse: fn(&str) -> Option<T>, allowed: &'static [&'static str]) -> Result<T> {
        parse(v).ok_or_else(|| unknown(self.key.name, v, allowed))
    }
}

/// Parses `input` with the lessons of `lessons` (the registry: `lesson=` names one of them, and
/// their keys are known keys) and the families of keys that belong to no lesson, `families`.
pub fn parse(input: &str, lessons: &[&'static dyn Lesson], families: &[&'static Keys]) -> Result<Parsed> {
    if input.len() > keys::MAX_LEN {
        return Err(StateError::new("state", Problem::TooLarge { limit: keys::MAX_LEN, what: "bytes" }));
    }
    let families: Vec<&'static Keys> = lessons.iter().map(|l| l.keys()).chain(families.iter().copied()).collect();
    let mut warnings = Vec::new();
    let pairs = split(input, &keys::all(families.iter().copied()), &mut warnings)?;
    let mut state = State::default();
    let mut reader = Reader { pairs: &pairs, state: &mut state, warnings: &mut warnings, lessons, key: &keys::SHARED[0] };
    // The shared keys in their order (a rule across keys reads the keys before it), then the families'.
    for key in keys::SHARED.iter().chain(families.iter().flat_map(|f| f.keys)) {
        reader.key = key;
        (key.read)(&mut reader, pairs.get(key.name))?;
    }
    Ok(Parsed { state, warnings })
}

/// At most this many unknown keys are named one by one; the rest are counted in one warning,
/// so 64 KiB of `x&` cannot push every control out of the page's panel.
pub const MAX_UNKNOWN_WARNINGS: usize = 8;

/// Splits `k=v&k=v` (a leading `#` or `?` is allowed, empty pieces are skipped). The input is
/// percent-decoded as a whole first, as the page's address bar and a chat program may have
/// encoded it (`q%3D0,1,0,0`, `%20q=...`), so the page and the CLI read a pasted URL alike;
/// invalid escapes are kept as written.
fn split(input: &str, known: &[&'static Key], warnings: &mut Vec<Warning>) -> Result<Pairs> {
    let decoded = percent_decode(input);
    let body = decoded.trim().trim_start_matches(['#', '?']);
    let mut values: Vec<(&'static str, String)> = Vec::new();
    let mut unknown_keys = 0usize;
    for piece in body.split('&').filter(|p| !p.trim().is_empty()) {
        let (key, value) = match piece.split_once('=') {
            Some((k, v)) => (k.trim(), Some(v.trim())),
            None => (piece.trim(), None),
        };
        let Some(known_key) = known.iter().find(|k| k.name == key) else {
            unknown_keys += 1;
            if unknown_keys <= MAX_UNKNOWN_WARNINGS {
                warnings.push(Warning { key: key.to_owned(), message: "unknown key, ignored".to_owned() });
            }
            continue;
        };
        let Some(value) = value else {
            return Err(StateError::new(key, Problem::NoValue));
        };
        if values.iter().any(|(k, _)| *k == key) {
            return Err(StateError::new(key, Problem::Duplicate));
        }
        // Words are read in any case (`model=QUAT` as `order=xyz` always was); numbers as they are.
        values.push((known_key.name, if known_key.any_case { value.to_ascii_lowercase() } else { value.to_owned() }));
    }
    if unknown_keys > MAX_UNKNOWN_WARNINGS {
        let more = unknown_keys - MAX_UNKNOWN_WARNINGS;
        warnings
            .push(Warning { key: "…".to_owned(), message: format!("and {more} more unknown key{}, ignored", if more == 1 { "" } else { "s" }) });
    }
    Ok(Pairs { values })
}

/// `w,x,y,z` normalized (sign kept); the scale is taken out first so that no finite input
/// overflows or underflows on the way.
pub fn quaternion(key: &str, v: &str) -> Result<DQuat> {
    let c = numbers::<4>(key, v)?;
    let m = c.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 {
        return Err(StateError::new(key, Problem::ZeroQuaternion));
    }
    let c = if !(1e-100..=1e100).contains(&m) { c.map(|x| x / m) } else { c };
    quat::normalize(quat::from_wxyz(c)).ok_or_else(|| StateError::new(key, Problem::ZeroQuaternion))
}

pub fn numbers<const N: usize>(key: &str, v: &str) -> Result<[f64; N]> {
    let items: Vec<&str> = v.split(',').collect();
    if items.len() != N {
        return Err(StateError::new(key, Problem::WrongCount { expected: N, got: items.len() }));
    }
    let mut out = [0.0; N];
    for (o, item) in out.iter_mut().zip(items) {
        *o = number::parse(item).ok_or_else(|| StateError::new(key, Problem::NotANumber(item.trim().to_owned())))?;
    }
    Ok(out)
}

/// `x` within the key's range of [`limits`], or the error naming the key and the range.
pub fn within(key: &str, x: f64, range: &limits::Range) -> Result<()> {
    if range.contains(x) { Ok(()) } else { Err(out_of_range(key, x, range.text)) }
}

#[must_use]
pub fn out_of_range(key: &str, value: f64, allowed: &'static str) -> StateError {
    StateError::new(key, Problem::OutOfRange { value, allowed })
}

#[must_use]
pub fn unknown(key: &str, value: &str, allowed: &'static [&'static str]) -> StateError {
    StateError::new(key, Problem::UnknownValue { value: value.to_owned(), allowed: allowed.to_vec() })
}

/// `%XX` escapes decoded (invalid escapes and non-UTF-8 results are kept as written).
fn percent_decode(s: &str) -> String {
    if !s.contains('%') {
        return s.to_owned();
    }
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |b: u8| (b as char).to_digit(16);
        if bytes[i] == b'%'
            && let (Some(Some(h)), Some(Some(l))) = (bytes.get(i + 1).map(|b| hex(*b)), bytes.get(i + 2).map(|b| hex(*b)))
        {
            out.push((h * 16 + l) as u8);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).unwrap_or_else(|_| s.to_owned())
}
