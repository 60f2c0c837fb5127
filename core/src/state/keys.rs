//! The keys of the state format, in canonical order, and the words they accept.
//!
//! | key      | value                                  | default          |
//! |----------|----------------------------------------|------------------|
//! | `lesson` | `matrices`, `polar`, `euler`, `algebra`, `doublecover`, `arcball`, `slerp` | none |
//! | `model`  | `quat`, `euler`, `polar` (inferred from `euler=`/`polar=` when absent) | `quat` |
//! | `q`      | `w,x,y,z`, normalized, sign kept       | `1,0,0,0`        |
//! | `euler`  | three angles in degrees, in `order`    | `0,0,0`          |
//! | `order`  | one of the six Tait-Bryan orders       | `YXZ`            |
//! | `polar`  | `azimuth,elevation,radius` (degrees, degrees, > 0; elevation in [-90, 90]) | `0,0,5` |
//! | `target` | `x,y,z`, the point the camera orbits    | `0,0,0`          |
//! | `dist`   | distance to the target (quat and euler models), > 0 | `5` |
//! | `a`, `b`, `t` | two key quaternions and t in [0, 1]: the camera follows the interpolant | none |
//! | `interp` | `slerp`, `nlerp`, `lerp`: which interpolant the camera follows | `slerp` |
//! | `way`    | `short`, `long`                        | `short`          |
//! | `fov`    | vertical field of view, degrees, in (0, 180) | `60`       |
//! | `aspect` | width / height of the camera image, > 0 | `1.5`           |
//! | `near`, `far` | clip planes, 0 < near < far        | `0.1`, `100`     |
//! | `probe`  | `x,y,z`, a world point traced to NDC (lesson=matrices only), each coordinate within ±1000 | `1.2,1,0.6` |
//! | `sphere` | `w,x,y,z`, the hypersphere view's observer orientation | a view from the front right |
//! | `trail`  | `w,x,y,z;w,x,y,z;...`, recent orientations, oldest first | empty |
//! | `arcball`| `shoemake`, `screen` (the lecture's screen-as-full-turns mapping) | `shoemake` |
//! | `axis`   | `free`, `camera-x`, `camera-y`, `camera-z`, `body-x`, `body-y`, `body-z` | `free` |
//! | `q1`, `q2` | `w,x,y,z` as typed (not normalized), components in [-1000, 1000], length ≥ 1e-6; with `lesson=algebra` | `1,1,0,0`, `1,0,1,0` |
//! | `p0`, `p1` | `x,y` each, an arcball drag's press and current point in ball coordinates (centre 0, radius 1, y up; each in [-100, 100]); together, model=quat only: the camera is `q` followed by the drag | none |
//! | `turn`   | degrees in [0, 720] the camera is turned about world Y (`lesson=doublecover`, `model=quat`, no a, b, t) | `0` |
//! | `replay` | s in [0, 1] of the turn about the lost axis (`lesson=euler`, `model=euler`) | `0` |
//! | `views`  | a comma list of `world`, `camera`, `hypersphere`: the views drawn | all three |
//! | `panel`  | `open`, `closed`, `none`: the controls beside the views, behind a button, or none | by the page's size |
//! | `scale`  | in [0.5, 4]: text, line widths and markers of the views and the UI | `1` |
//! | `theme`  | `light`, `dark`, `contrast` | `light` |

/// The shared keys, in the order the canonical string writes them. A lesson's own keys
/// ([`super::Lesson::keys`]: `probe`, `q1`, `q2`, `turn`, `replay`) go right after the shared
/// key each names; [`all`] lists them in place.
pub const SHARED: &[&str] = &[
    "lesson", "model", "q", "euler", "order", "polar", "target", "dist", "a", "b", "t", "interp", "way", "fov", "aspect", "near", "far", "sphere",
    "trail", "arcball", "axis", "p0", "p1",
    // How the state is shown (see `crate::presentation`), last: a lesson's URL reads first what it shows.
    "views", "panel", "scale", "theme",
];

/// Where `key` goes in the canonical string: the shared keys in [`SHARED`] order, each
/// followed by the keys of `lesson` placed after it. `None` for a key that is neither.
#[must_use]
pub fn position(key: &str, lesson: Option<&dyn super::Lesson>) -> Option<(usize, usize)> {
    if let Some(i) = SHARED.iter().position(|k| *k == key) {
        return Some((i, 0));
    }
    let own = lesson?.keys().keys;
    let i = own.iter().position(|k| k.name == key)?;
    Some((SHARED.iter().position(|k| *k == own[i].after)?, 1 + i))
}

/// Every key of the format, shared and the lessons', in canonical order.
#[must_use]
pub fn all(lessons: &[&'static dyn super::Lesson]) -> Vec<&'static str> {
    let mut keys: Vec<((usize, usize, usize), &'static str)> = SHARED.iter().enumerate().map(|(i, k)| ((i, 0, 0), *k)).collect();
    for (l, lesson) in lessons.iter().enumerate() {
        for key in lesson.keys().keys {
            let (at, sub) = position(key.name, Some(*lesson)).expect("a lesson key names a shared key to follow");
            keys.push(((at, 1 + l, sub), key.name));
        }
    }
    keys.sort_by_key(|(at, _)| *at);
    keys.into_iter().map(|(_, k)| k).collect()
}

/// The keys whose values are words (read in any case; `order` is matched in any case by
/// `EulerOrder::parse`).
pub const WORDS: &[&str] = &["lesson", "model", "interp", "way", "arcball", "axis", "views", "panel", "theme"];

pub const MODELS: &[&str] = &["quat", "euler", "polar"];

/// The most orientations a trail may hold (a hostile URL cannot make the picture expensive).
pub const MAX_TRAIL: usize = 1024;
/// The longest state string accepted.
pub const MAX_LEN: usize = 64 * 1024;
