//! What can be wrong with a state string: one typed error naming the key, and warnings.

use std::fmt;

/// Why a state string was refused. Always names the key (or the part of the input) at fault,
/// so the page's notice and the CLI's one-line message can say exactly what to fix.
#[derive(Clone, Debug, PartialEq)]
pub struct StateError {
    /// The key at fault, e.g. `"q"`, or `"state"` for the string as a whole.
    pub key: String,
    pub problem: Problem,
}

/// What was wrong with the value of a key.
#[derive(Clone, Debug, PartialEq)]
pub enum Problem {
    /// A `key` with no `=value`.
    NoValue,
    /// The same key twice.
    Duplicate,
    /// The same word twice in a list (`views=camera,camera`).
    ListedTwice(String),
    /// A number that does not parse, or is NaN or infinite.
    NotANumber(String),
    /// The wrong count of comma-separated numbers.
    WrongCount { expected: usize, got: usize },
    /// A number outside its allowed range; the text says the range.
    OutOfRange { value: f64, allowed: &'static str },
    /// A quaternion with zero length (no orientation).
    ZeroQuaternion,
    /// A word that is not one of the allowed ones.
    UnknownValue { value: String, allowed: Vec<&'static str> },
    /// Keys that only make sense together (a, b and t), with the missing ones.
    Missing { needs: &'static str },
    /// Two keys that contradict each other; the text says how.
    Conflict(&'static str),
    /// Too long, too many entries: a limit that keeps hostile URLs harmless.
    TooLarge { limit: usize, what: &'static str },
}

impl StateError {
    #[must_use]
    pub fn new(key: &str, problem: Problem) -> StateError {
        StateError { key: key.to_owned(), problem }
    }
}

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: ", self.key)?;
        match &self.problem {
            Problem::NoValue => write!(f, "has no value (write {}=...)", self.key),
            Problem::Duplicate => write!(f, "is given twice"),
            Problem::ListedTwice(word) => write!(f, "'{}' is listed twice", truncate(word)),
            Problem::NotANumber(s) => write!(f, "'{}' is not a finite number", truncate(s)),
            Problem::WrongCount { expected, got } => {
                write!(f, "needs {expected} comma-separated numbers, got {got}")
            }
            // In the state format's own shortest form (1e-300, not 300 digits).
            Problem::OutOfRange { value, allowed } => write!(f, "{} is out of range ({allowed})", crate::exact::format(*value)),
            Problem::ZeroQuaternion => write!(f, "a zero quaternion has no orientation"),
            Problem::UnknownValue { value, allowed } => {
                write!(f, "'{}' is not one of {}", truncate(value), allowed.join(", "))
            }
            Problem::Missing { needs } => write!(f, "needs {needs} as well"),
            Problem::Conflict(why) => write!(f, "{why}"),
            Problem::TooLarge { limit, what } => write!(f, "too large (at most {limit} {what})"),
        }
    }
}

impl std::error::Error for StateError {}

/// Something in the input that was ignored, e.g. an unknown key. Not fatal, but reported.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    pub key: String,
    pub message: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", truncate(&self.key), self.message)
    }
}

/// Echoed input is cut to 40 characters, so a hostile string cannot flood a notice.
/// Echoed input is cut to 40 characters, so a hostile string cannot flood a notice, and the
/// characters that would hide or rearrange text are written as escapes: controls, zero-width
/// and bidirectional marks (a U+202E would reverse the rest of the notice; a key with a
/// zero-width space would read as a plain `q`).
fn truncate(s: &str) -> String {
    const MAX: usize = 40;
    let shown = |c: char| if invisible(c) { format!("\\u{{{:04x}}}", u32::from(c)) } else { c.to_string() };
    let head: String = s.chars().take(MAX).map(shown).collect();
    if s.chars().count() <= MAX { head } else { format!("{head}…") }
}

/// Characters that change how the text around them reads without being seen themselves.
fn invisible(c: char) -> bool {
    c.is_control()
        || matches!(c, '\u{00ad}' | '\u{061c}' | '\u{115f}' | '\u{1160}' | '\u{180e}' | '\u{200b}'..='\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2060}'..='\u{2069}' | '\u{3164}' | '\u{feff}' | '\u{ffa0}')
}
