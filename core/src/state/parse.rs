//! Text to [`State`]: split, validate every value, name the key of the first problem.

use glam::{DQuat, DVec3};

use super::error::{Problem, StateError, Warning};
use super::keys;
use super::lesson::Lesson;
use super::limits;
use super::{ArcballSettings, Interp, Lens, Parsed, Rotation, State};
use crate::arcball::{Constraint, Mapping};
use crate::euler::EulerOrder;
use crate::exact as number;
use crate::interp::{Method, Way};
use crate::presentation::{PanelMode, Presentation, Views, ViewsError};
use crate::quat;
use crate::theme::Theme;

type Result<T> = std::result::Result<T, StateError>;

/// The raw `key=value` pairs of the known keys (the shared ones and every lesson's).
pub struct Pairs {
    values: Vec<(&'static str, String)>,
}

impl Pairs {
    /// The value given for `key`, as written (words in lower case).
    #[must_use]
    pub fn get(&self, key: &str) -> Option<&str> {
        self.values.iter().find(|(k, _)| *k == key).map(|(_, v)| v.as_str())
    }

    /// Warns that `key`, when given, is ignored and why.
    pub fn ignored(&self, warnings: &mut Vec<Warning>, key: &str, why: &str) {
        if self.get(key).is_some() {
            warnings.push(Warning { key: key.to_owned(), message: format!("ignored: {why}") });
        }
    }
}

/// Parses `input` with the lessons of `lessons` (the registry: `lesson=` names one of them,
/// and their keys are known keys).
pub fn parse(input: &str, lessons: &[&'static dyn Lesson]) -> Result<Parsed> {
    if input.len() > keys::MAX_LEN {
        return Err(StateError::new("state", Problem::TooLarge { limit: keys::MAX_LEN, what: "bytes" }));
    }
    let mut warnings = Vec::new();
    let pairs = split(input, &keys::all(lessons), &mut warnings)?;
    let mut state = build(&pairs, lessons, &mut warnings)?;
    for lesson in lessons {
        (lesson.keys().parse)(&pairs, &mut state, &mut warnings)?;
    }
    state.presentation = presentation(&pairs)?;
    Ok(Parsed { state, warnings })
}

/// At most this many unknown keys are named one by one; the rest are counted in one warning,
/// so 64 KiB of `x&` cannot push every control out of the page's panel.
pub const MAX_UNKNOWN_WARNINGS: usize = 8;

/// Splits `k=v&k=v` (a leading `#` or `?` is allowed, empty pieces are skipped). The input is
/// percent-decoded as a whole first, as the page's address bar and a chat program may have
/// encoded it (`q%3D0,1,0,0`, `%20q=...`), so the page and the CLI read a pasted URL alike;
/// invalid escapes are kept as written.
fn split(input: &str, known: &[&'static str], warnings: &mut Vec<Warning>) -> Result<Pairs> {
    let decoded = percent_decode(input);
    let body = decoded.trim().trim_start_matches(['#', '?']);
    let mut values: Vec<(&'static str, String)> = Vec::new();
    let mut unknown_keys = 0usize;
    for piece in body.split('&').filter(|p| !p.trim().is_empty()) {
        let (key, value) = match piece.split_once('=') {
            Some((k, v)) => (k.trim(), Some(v.trim())),
            None => (piece.trim(), None),
        };
        let Some(&known_key) = known.iter().find(|k| **k == key) else {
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
        values.push((known_key, if keys::WORDS.contains(&key) { value.to_ascii_lowercase() } else { value.to_owned() }));
    }
    if unknown_keys > MAX_UNKNOWN_WARNINGS {
        let more = unknown_keys - MAX_UNKNOWN_WARNINGS;
        warnings
            .push(Warning { key: "…".to_owned(), message: format!("and {more} more unknown key{}, ignored", if more == 1 { "" } else { "s" }) });
    }
    Ok(Pairs { values })
}

/// The shared keys into a state (the lessons' keys and the presentation follow).
fn build(p: &Pairs, lessons: &[&'static dyn Lesson], warnings: &mut Vec<Warning>) -> Result<State> {
    let mut s = State::default();
    let ignored = |warnings: &mut Vec<Warning>, key: &str, why: &str| p.ignored(warnings, key, why);

    if let Some(v) = p.get("lesson") {
        s.lesson = Some(*lessons.iter().find(|l| l.info().name == v).ok_or_else(|| unknown_lesson(v, lessons))?);
    }
    if let Some(v) = p.get("order") {
        s.order = EulerOrder::parse(v).ok_or_else(|| unknown("order", v, EulerOrder::NAMES))?;
    }

    let interpolating = p.get("a").is_some() || p.get("b").is_some() || p.get("t").is_some();
    let model = match p.get("model") {
        Some(v) => *keys::MODELS.iter().find(|m| **m == v).ok_or_else(|| unknown("model", v, keys::MODELS))?,
        // No model named: the one whose values are given (the quaternion when none is).
        None => match (p.get("euler").is_some(), p.get("polar").is_some()) {
            (true, true) => {
                return Err(StateError::new("model", Problem::Conflict("euler= and polar= are both given: say model=euler or model=polar")));
            }
            (true, false) => "euler",
            (false, true) => "polar",
            (false, false) => "quat",
        },
    };
    if interpolating && model != "quat" {
        return Err(StateError::new("model", Problem::Conflict("a, b and t drive the orientation: they need model=quat")));
    }

    s.rotation = match model {
        "euler" => {
            ignored(warnings, "q", "model=euler takes its orientation from euler=");
            ignored(warnings, "polar", "model=euler does not use polar=");
            let deg = p.get("euler").map(|v| numbers::<3>("euler", v)).transpose()?.unwrap_or([0.0; 3]);
            Rotation::Euler { deg }
        }
        "polar" => {
            ignored(warnings, "q", "model=polar takes its orientation from polar=");
            ignored(warnings, "euler", "model=polar does not use euler=");
            ignored(warnings, "dist", "model=polar takes its distance from the radius in polar=");
            let [azimuth, elevation, radius] = p.get("polar").map(|v| numbers::<3>("polar", v)).transpose()?.unwrap_or([0.0, 0.0, 5.0]);
            within("polar", elevation, &limits::ELEVATION)?;
            within("polar", radius, &limits::RADIUS)?;
            Rotation::Polar { azimuth, elevation, radius }
        }
        _ => {
            ignored(warnings, "euler", "model=quat does not use euler= (say model=euler)");
            ignored(warnings, "polar", "model=quat does not use polar= (say model=polar)");
            if interpolating {
                // The interpolant is the orientation: a q beside it would be a second truth.
                ignored(warnings, "q", "a, b and t give the orientation");
                Rotation::Quat(DQuat::IDENTITY)
            } else {
                Rotation::Quat(p.get("q").map(|v| quaternion("q", v)).transpose()?.unwrap_or(DQuat::IDENTITY))
            }
        }
    };

    if let Some(v) = p.get("target") {
        let target = numbers::<3>("target", v)?;
        for c in target {
            within("target", c, &limits::TARGET)?;
        }
        s.target = DVec3::from_array(target);
    }
    if let Some(v) = p.get("dist") {
        s.dist = single("dist", v)?;
        within("dist", s.dist, &limits::DIST)?;
    }

    s.interp = interp(p)?;
    if s.interp.is_none() {
        ignored(warnings, "interp", "it needs a, b and t");
        ignored(warnings, "way", "it needs a, b and t");
    }

    s.lens = lens(p)?;
    if let Some(v) = p.get("sphere") {
        s.sphere = quaternion("sphere", v)?;
    }
    if let Some(v) = p.get("trail") {
        let items: Vec<&str> = v.split(';').filter(|i| !i.trim().is_empty()).collect();
        if items.len() > keys::MAX_TRAIL {
            return Err(StateError::new("trail", Problem::TooLarge { limit: keys::MAX_TRAIL, what: "orientations" }));
        }
        s.trail = items.into_iter().map(|i| quaternion("trail", i)).collect::<Result<_>>()?;
    }
    s.arcball = ArcballSettings {
        mapping: match p.get("arcball") {
            None => Mapping::default(),
            Some(v) => Mapping::parse(v).ok_or_else(|| unknown("arcball", v, Mapping::NAMES))?,
        },
        constraint: match p.get("axis") {
            None => Default::default(),
            Some(v) => Constraint::parse(v).ok_or_else(|| unknown("axis", v, Constraint::NAMES))?,
        },
    };
    s.ball_drag = ball_drag(p, &s)?;
    Ok(s)
}

/// `views`, `panel`, `scale`, `theme`: how the state is shown.
fn presentation(p: &Pairs) -> Result<Presentation> {
    let mut out = Presentation::default();
    if let Some(v) = p.get("views") {
        out.views = Views::parse(v).map_err(|e| {
            let problem = match e {
                ViewsError::Empty => Problem::Conflict("needs at least one of world, camera, hypersphere, comma-separated"),
                ViewsError::Twice(word) => Problem::ListedTwice(word),
                ViewsError::Unknown(word) => Problem::UnknownValue { value: word, allowed: Views::NAMES.to_vec() },
            };
            StateError::new("views", problem)
        })?;
    }
    if let Some(v) = p.get("panel") {
        out.panel = Some(PanelMode::parse(v).ok_or_else(|| unknown("panel", v, PanelMode::NAMES))?);
    }
    if let Some(v) = p.get("scale") {
        out.scale = single("scale", v)?;
        within("scale", out.scale, &limits::SCALE)?;
    }
    if let Some(v) = p.get("theme") {
        out.theme = Theme::parse(v).ok_or_else(|| unknown("theme", v, Theme::NAMES))?;
    }
    Ok(out)
}

/// `p0` and `p1`: both or neither, finite, within [`limits::BALL`], and only where
/// the quaternion model's q is what they turn.
fn ball_drag(p: &Pairs, s: &State) -> Result<Option<crate::lessons::arcball::model::BallDrag>> {
    let (p0, p1) = match (p.get("p0"), p.get("p1")) {
        (None, None) => return Ok(None),
        (Some(a), Some(b)) => (a, b),
        (None, Some(_)) => {
            return Err(StateError::new("p0", Problem::Missing { needs: "p0 and p1 (they come together)" }));
        }
        (Some(_), None) => {
            return Err(StateError::new("p1", Problem::Missing { needs: "p0 and p1 (they come together)" }));
        }
    };
    if !matches!(s.rotation, Rotation::Quat(_)) || s.interp.is_some() {
        return Err(StateError::new("p0", Problem::Conflict("p0 and p1 drag the quaternion model's q: they need model=quat without a, b, t")));
    }
    let point = |key: &str, v: &str| -> Result<glam::DVec2> {
        let xy = numbers::<2>(key, v)?;
        for c in xy {
            within(key, c, &limits::BALL)?;
        }
        Ok(glam::DVec2::from_array(xy))
    };
    Ok(Some(crate::lessons::arcball::model::BallDrag { p0: point("p0", p0)?, p1: point("p1", p1)? }))
}

fn interp(p: &Pairs) -> Result<Option<Interp>> {
    let (a, b, t) = (p.get("a"), p.get("b"), p.get("t"));
    let (a, b, t) = match (a, b, t) {
        (None, None, None) => return Ok(None),
        (Some(a), Some(b), Some(t)) => (a, b, t),
        _ => {
            let key = if a.is_none() {
                "a"
            } else if b.is_none() {
                "b"
            } else {
                "t"
            };
            return Err(StateError::new(key, Problem::Missing { needs: "a, b and t (they come together)" }));
        }
    };
    let t = single("t", t)?;
    within("t", t, &limits::UNIT)?;
    let method = match p.get("interp") {
        None => Method::default(),
        Some(v) => Method::parse(v).ok_or_else(|| unknown("interp", v, Method::NAMES))?,
    };
    let way = match p.get("way") {
        None => Way::default(),
        Some(v) => Way::parse(v).ok_or_else(|| unknown("way", v, Way::NAMES))?,
    };
    Ok(Some(Interp { a: quaternion("a", a)?, b: quaternion("b", b)?, t, method, way }))
}

fn lens(p: &Pairs) -> Result<Lens> {
    let mut l = Lens::default();
    if let Some(v) = p.get("fov") {
        l.fov = single("fov", v)?;
        within("fov", l.fov, &limits::FOV)?;
    }
    if let Some(v) = p.get("aspect") {
        l.aspect = single("aspect", v)?;
        within("aspect", l.aspect, &limits::ASPECT)?;
    }
    if let Some(v) = p.get("near") {
        l.near = single("near", v)?;
        within("near", l.near, &limits::NEAR)?;
    }
    if let Some(v) = p.get("far") {
        l.far = single("far", v)?;
        within("far", l.far, &limits::FAR)?;
    }
    if l.far <= l.near {
        // Name the key the user wrote (far, unless only near was given).
        let key = if p.get("far").is_some() { "far" } else { "near" };
        let value = if key == "far" { l.far } else { l.near };
        return Err(out_of_range(key, value, "far must be greater than near"));
    }
    Ok(l)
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

pub fn single(key: &str, v: &str) -> Result<f64> {
    numbers::<1>(key, v).map(|[x]| x)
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

/// `lesson=` naming no lesson of the registry: the error lists the registry's names.
fn unknown_lesson(value: &str, lessons: &[&'static dyn Lesson]) -> StateError {
    StateError::new("lesson", Problem::UnknownValue { value: value.to_owned(), allowed: lessons.iter().map(|l| l.info().name).collect() })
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
