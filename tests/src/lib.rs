//! The named states of the snapshot tests: each is rendered by the tiny-skia renderer and
//! compared pixel for pixel with `tests/snapshots/NAME.png`.
//!
//! The state string is exactly what a lecturer would put in the URL hash or give the CLI
//! (`hypercam render 'STATE' -o NAME.png --size 800x450 --view ...` makes the same picture).

use hypercam_core::lessons::LESSONS;
use hypercam_core::scene::ViewChoice;

/// One snapshot: a file name, a state string and the views drawn.
#[derive(Clone, Debug)]
pub struct Snapshot {
    pub name: String,
    pub state: &'static str,
    pub view: ViewChoice,
}

/// The size of every snapshot, in pixels (at scale 1: widths and text at their CSS size).
pub const SIZE: (u32, u32) = (800, 450);

/// A golden may take at most this many bytes, so the repository stays small.
pub const MAX_GOLDEN_BYTES: usize = 160 * 1024;

/// A named state of both views.
#[derive(Clone, Copy, Debug)]
pub struct Named {
    pub name: &'static str,
    pub state: &'static str,
    pub view: ViewChoice,
}

const fn both(name: &'static str, state: &'static str) -> Named {
    Named { name, state, view: ViewChoice::Both }
}

/// The states of the core's conventions; [`snapshots`] adds every lesson's key states.
pub const NAMED: &[Named] = &[
    both("identity", ""),
    both("x-90", "q=1,1,0,0"),
    both("y-90", "q=1,0,1,0"),
    both("z-90", "q=1,0,0,1"),
    both("y-180", "q=0,0,1,0"),
    both("gimbal-lock-yxz", "model=euler&euler=30,-90,0"),
    both("polar-pole", "model=polar&polar=40,90,5"),
    both("q", "q=0.5,0.5,0.5,0.5"),
    both("minus-q", "q=-0.5,-0.5,-0.5,-0.5"),
    both("slerp-midpoint", "a=1,1,0,0&b=0,0,0,1&t=0.5"),
    // A turn about world Y of a camera pitched by 50°: a curve on S³ that passes through no axis.
    both(
        "trail",
        "q=0.3686,0.1719,0.828,-0.3861&trail=0.9063,0.4226,0,0;0.9013,0.4203,0.0947,-0.0442;\
0.8865,0.4134,0.1884,-0.0879;0.8619,0.4019,0.2801,-0.1306;0.828,0.3861,0.3686,-0.1719;0.7849,0.366,0.4532,-0.2113;\
0.7332,0.3419,0.5327,-0.2484;0.6735,0.3141,0.6064,-0.2828;0.6064,0.2828,0.6735,-0.3141;0.5327,0.2484,0.7332,-0.3419;\
0.4532,0.2113,0.7849,-0.366;0.3686,0.1719,0.828,-0.3861",
    ),
    Named { name: "camera-only", state: "q=0.9,0.2,0.35,0.1&fov=45", view: ViewChoice::Camera },
    Named { name: "hypersphere-only", state: "q=-0.3,0.5,0.7,0.4", view: ViewChoice::Hypersphere },
];

/// Every snapshot: the named states, then each lesson's key states (`lesson-NAME-KEY`), walked
/// from the lesson registry so that no lesson can go without its goldens.
#[must_use]
pub fn snapshots() -> Vec<Snapshot> {
    let named = NAMED.iter().map(|n| Snapshot { name: n.name.to_owned(), state: n.state, view: n.view });
    let lessons = LESSONS.iter().flat_map(|l| {
        l.key_states.iter().map(move |(key, state)| Snapshot { name: format!("lesson-{}-{key}", l.lesson.name()), state, view: ViewChoice::Both })
    });
    named.chain(lessons).collect()
}
