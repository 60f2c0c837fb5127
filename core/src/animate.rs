//! `--animate KEY=FROM..TO`: one number of the state swept over the frames of an animation.
//!
//! An animation is a list of states, one a frame, each an ordinary state string: frame k is
//! the base state with the key set to the k-th value of the range, written into the state's
//! canonical text and parsed again by the state parser (so its range checks, its conflicts and
//! its warnings are the still picture's), then drawn by the same renderer as
//! `hypercam render` draws that frame's text. The encoders (GIF, APNG, a folder of PNGs) live in
//! `raster::animation`; this module only knows the state format.
//!
//! The spec:
//! - `KEY=FROM..TO` for a key holding one number (`turn=0..720`, `t=0..1`, `fov=30..90`);
//! - `KEY.C=FROM..TO` for one number of a key holding several, the others kept as the state has
//!   them: `C` counts from 1 as the numbers are written (`euler.3=0..90` is the third angle of
//!   `euler=30,-90,0`), or names the number (`polar.elevation`, `polar.el`, `p1.x`,
//!   `target.z`, `q1.w`);
//! - `KEY=F1,F2..T1,T2` for the whole tuple, every number interpolated (`p1=0,0..0.5,0.3`);
//! - `..` (or `..=`) includes both ends: the first frame is FROM, the last exactly TO. `..<`
//!   stops one step short of TO, for a loop: `turn=0..<720` over 60 frames is 0°, 12°, …, 708°,
//!   so a looping GIF does not show the same picture twice where it wraps (turn 720 is turn 0).
//!
//! Frame k of n is `(1 − s) FROM + s TO` with `s = k / (n − 1)` (`..`) or `s = k / n` (`..<`):
//! this form gives exactly FROM at s = 0 and exactly TO at s = 1, and the result is clamped to
//! the range's ends, so rounding can never step outside a range whose ends are allowed (a frame
//! of `polar.el=-90..90` is never 90.00000000000001).

use crate::exact;
use crate::state::print::list;
use crate::state::{Form, Key, Number, State, StateError, Warning};

/// The frame counts and frame rates accepted: at least two frames (one is a still), at most a
/// thousand (33 s at 30 fps; each 1080p frame is 8 MB while it is drawn). The rate is whole
/// frames a second up to 50: a GIF counts its delays in hundredths of a second and browsers
/// play a delay under 2 hundredths as a tenth of a second.
pub const FRAMES: std::ops::RangeInclusive<usize> = 2..=1000;
pub const FPS: std::ops::RangeInclusive<u32> = 1..=50;
/// Without `--frames` and `--fps`: two seconds at 30 frames a second.
pub const DEFAULT_FRAMES: usize = 60;
pub const DEFAULT_FPS: u32 = 30;

/// The keys `--animate` accepts (those whose records hold numbers: [`Form::Numbers`]), in
/// canonical order, for the messages and the documentation.
#[must_use]
pub fn keys() -> Vec<&'static str> {
    crate::lessons::keys().into_iter().filter(|k| k.numbers().is_some()).map(|k| k.name).collect()
}

/// Whether the range includes TO.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// `..` or `..=`: the last frame is TO.
    Inclusive,
    /// `..<`: TO is where the next frame would be (for loops).
    Exclusive,
}

/// A parsed `--animate` spec.
#[derive(Clone, Debug, PartialEq)]
pub struct Spec {
    /// The state key.
    pub key: &'static str,
    /// The index of the one number swept (0-based), or `None` for all of the key's numbers.
    pub component: Option<usize>,
    pub from: Vec<f64>,
    pub to: Vec<f64>,
    pub end: End,
    /// As given, for messages.
    pub text: String,
}

/// Why an animation cannot be made: a bad spec or option (the CLI's usage error), or a frame
/// whose state the parser refuses or that ignores the animated key (a bad state).
#[derive(Clone, Debug, PartialEq)]
pub enum AnimateError {
    Spec(String),
    Frame { index: usize, state: String, error: StateError },
    Ignored { spec: String, warning: Warning },
}

impl std::fmt::Display for AnimateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AnimateError::Spec(m) => f.write_str(m),
            AnimateError::Frame { index, state, error } => write!(f, "frame {} ({}): {error}", index + 1, shorten(state)),
            AnimateError::Ignored { spec, warning } => {
                write!(f, "--animate {spec}: the state ignores it, so nothing would move ({warning})")
            }
        }
    }
}

impl std::error::Error for AnimateError {}

/// A state in a message: at most 80 characters (a trail can be long).
fn shorten(s: &str) -> String {
    if s.chars().count() <= 80 { s.to_owned() } else { format!("{}…", s.chars().take(80).collect::<String>()) }
}

impl Spec {
    /// Parses `KEY=FROM..TO`, `KEY.C=FROM..TO` or `KEY=F1,F2..T1,T2` (see the module docs).
    /// Errors name the spec and what is wrong with it.
    pub fn parse(text: &str) -> Result<Spec, AnimateError> {
        let bad = |why: String| AnimateError::Spec(format!("--animate '{}': {why}", shorten(text)));
        let (name, range) = text.split_once('=').ok_or_else(|| bad("is not KEY=FROM..TO (e.g. turn=0..720)".to_owned()))?;
        let name = name.trim();
        let (key, component) = match name.split_once('.') {
            Some((k, c)) => (k, Some(c)),
            None => (name, None),
        };
        let record = crate::lessons::keys().into_iter().find(|k| k.name == key);
        let Some((a, numbers)) = record.and_then(|k| Some((k, k.numbers()?))) else {
            let why = match record {
                Some(k) => format!("{key} is {}, not a number: it cannot be animated", k.form.what()),
                None => format!("'{}' is not a number of the state", shorten(key)),
            };
            return Err(bad(format!("{why}; the keys that animate are {}", keys().join(", "))));
        };
        let count = numbers.len();
        let component = match component {
            None => None,
            Some(_) if count == 1 => return Err(bad(format!("{key} holds one number: write {key}=FROM..TO"))),
            Some(c) => Some(component_index(numbers, c.trim()).ok_or_else(|| {
                let named: Vec<String> =
                    numbers.iter().enumerate().map(|(i, n)| n.names.first().map_or((i + 1).to_string(), |n| format!("{} or {n}", i + 1))).collect();
                bad(format!("{key} has no number '{}': its numbers are {}", shorten(c), named.join(", ")))
            })?),
        };
        let (from, to, end) = split_range(range).ok_or_else(|| bad(format!("'{}' is not FROM..TO (or FROM..<TO)", shorten(range.trim()))))?;
        let wanted = if component.is_some() { 1 } else { count };
        let numbers = |side: &str, what: &str| -> Result<Vec<f64>, AnimateError> {
            let items: Vec<&str> = side.split(',').collect();
            if items.len() != wanted {
                let how = if wanted == 1 {
                    "one number".to_owned()
                } else {
                    format!("{wanted} comma-separated numbers (or animate one: {key}.1=FROM..TO)")
                };
                return Err(bad(format!("{what} '{}' must be {how}", shorten(side.trim()))));
            }
            items.iter().map(|i| exact::parse(i).ok_or_else(|| bad(format!("{what} '{}' is not a finite number", shorten(i.trim()))))).collect()
        };
        let from = numbers(from, "FROM")?;
        let to = numbers(to, "TO")?;
        Ok(Spec { key: a.name, component, from, to, end, text: text.trim().to_owned() })
    }

    /// The swept numbers at frame `k` of `n` (see the module docs for the formula).
    #[must_use]
    pub fn values(&self, k: usize, n: usize) -> Vec<f64> {
        let steps = match self.end {
            End::Inclusive => n.saturating_sub(1).max(1),
            End::Exclusive => n.max(1),
        };
        let s = k as f64 / steps as f64;
        self.from.iter().zip(&self.to).map(|(&a, &b)| ((1.0 - s) * a + s * b).clamp(a.min(b), a.max(b)) + 0.0).collect()
    }
}

/// A component written as a number counted from 1 or as one of its names.
fn component_index(numbers: &[Number], c: &str) -> Option<usize> {
    if let Ok(i) = c.parse::<usize>() {
        return (1..=numbers.len()).contains(&i).then(|| i - 1);
    }
    numbers.iter().position(|n| n.names.iter().any(|name| name.eq_ignore_ascii_case(c)))
}

/// `FROM..TO`, `FROM..=TO` or `FROM..<TO` at the first `..`.
fn split_range(range: &str) -> Option<(&str, &str, End)> {
    let at = range.find("..")?;
    let (from, rest) = (&range[..at], &range[at + 2..]);
    let (to, end) =
        if let Some(to) = rest.strip_prefix('<') { (to, End::Exclusive) } else { (rest.strip_prefix('=').unwrap_or(rest), End::Inclusive) };
    Some((from, to, end))
}

/// `--frames N`: a count in [`FRAMES`].
pub fn parse_frames(text: &str) -> Result<usize, AnimateError> {
    text.trim()
        .parse::<usize>()
        .ok()
        .filter(|n| FRAMES.contains(n))
        .ok_or_else(|| AnimateError::Spec(format!("--frames '{}' is not a whole number from {} to {}", shorten(text), FRAMES.start(), FRAMES.end())))
}

/// `--fps F`: whole frames a second in [`FPS`].
pub fn parse_fps(text: &str) -> Result<u32, AnimateError> {
    text.trim().parse::<u32>().ok().filter(|f| FPS.contains(f)).ok_or_else(|| {
        AnimateError::Spec(format!("--fps '{}' is not a whole number of frames a second from {} to {}", shorten(text), FPS.start(), FPS.end()))
    })
}

/// One frame: its canonical state string (what `hypercam render` would be given to draw it
/// alone) and the parsed state.
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    pub text: String,
    pub state: State,
}

/// The `n` frames of `spec` over `base`, every one parsed by the state parser, and the warnings
/// of their states that do not name the animated key (each once, for the caller to show).
/// A frame the parser refuses is an error naming the frame, its state and the parser's message;
/// so is a frame whose state ignores the animated key (a still picture, not an animation).
pub fn frames(base: &State, spec: &Spec, n: usize) -> Result<(Vec<Frame>, Vec<Warning>), AnimateError> {
    let pairs = base_pairs(base);
    let kept = current(base, spec.key);
    let make = |k: usize| -> Result<crate::state::Parsed, AnimateError> {
        let swept = spec.values(k, n);
        let value = match (spec.component, &kept) {
            (None, _) => swept,
            (Some(i), Some(now)) => {
                let mut v = now.clone();
                v[i] = swept[0];
                v
            }
            (Some(_), None) => {
                return Err(AnimateError::Spec(format!(
                    "--animate '{}': the state has no {} to take the other numbers from: give the whole {} (e.g. {}=FROM..TO with every number)",
                    spec.text, spec.key, spec.key, spec.key
                )));
            }
        };
        let text = with_value(&pairs, spec.key, &list(&value));
        State::parse(&text).map_err(|error| AnimateError::Frame { index: k, state: text, error })
    };
    // The ends first: a range that leaves the key's allowed range is named at its end (frame
    // 60, turn=800), not at the first frame past the limit.
    make(0)?;
    make(n.saturating_sub(1))?;
    let mut frames = Vec::with_capacity(n);
    let mut warnings: Vec<Warning> = Vec::new();
    for k in 0..n {
        let parsed = make(k)?;
        for w in parsed.warnings {
            if w.key == spec.key {
                return Err(AnimateError::Ignored { spec: spec.text.clone(), warning: w });
            }
            if !warnings.contains(&w) {
                warnings.push(w);
            }
        }
        frames.push(Frame { text: parsed.state.to_string(), state: parsed.state });
    }
    Ok((frames, warnings))
}

/// The base state's canonical `key=value` pairs (no escapes, words in lower case).
fn base_pairs(base: &State) -> Vec<(String, String)> {
    let text = base.to_string();
    text.split('&').filter(|p| !p.is_empty()).filter_map(|p| p.split_once('=')).map(|(k, v)| (k.to_owned(), v.to_owned())).collect()
}

/// The pairs with `key=value` set (replaced where the key is, else added at the end: the
/// parser does not mind the order, and the frame's text is printed canonically after).
fn with_value(pairs: &[(String, String)], key: &str, value: &str) -> String {
    let mut out: Vec<String> = Vec::with_capacity(pairs.len() + 1);
    let mut set = false;
    for (k, v) in pairs {
        if k == key {
            out.push(format!("{k}={value}"));
            set = true;
        } else {
            out.push(format!("{k}={v}"));
        }
    }
    if !set {
        out.push(format!("{key}={value}"));
    }
    out.join("&")
}

/// The numbers the state holds for `key` (its defaults where the state does not give them),
/// or `None` where the key is absent without a default (`a`, `b`, `t`, `p0`, `p1`): the record's.
fn current(s: &State, key: &str) -> Option<Vec<f64>> {
    match crate::lessons::keys().into_iter().find(|k| k.name == key).map(|k: &Key| k.form) {
        Some(Form::Numbers { now, .. }) => now(s),
        _ => None,
    }
}

#[cfg(test)]
mod tests;
