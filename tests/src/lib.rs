//! The named states of the snapshot tests: each is rendered by the tiny-skia renderer and
//! compared pixel for pixel with `tests/snapshots/NAME.png` (and a few as SVG, compared as
//! text with `NAME.svg`: [`SVG_GOLDENS`]).
//!
//! The state string is exactly what a lecturer would put in the URL hash or give the CLI
//! (`hypercam render 'STATE' -o NAME.png --size 800x450` makes the same picture); which views
//! it shows, at which `scale=` and in which `theme=`, is part of the state.

use hypercam_core::lessons::key_states;

pub mod xml;

/// One snapshot: a file name and a state string.
#[derive(Clone, Debug)]
pub struct Snapshot {
    pub name: String,
    pub state: &'static str,
}

/// The size of every snapshot, in pixels (at scale 1: widths and text at their CSS size).
pub const SIZE: (u32, u32) = (800, 450);

/// A golden may take at most this many bytes, so the repository stays small.
pub const MAX_GOLDEN_BYTES: usize = 160 * 1024;

/// The snapshots whose SVG is a golden too (`tests/tests/svg.rs`): the default, one view alone,
/// the hypersphere alone, and a lesson in the dark theme. Few, since each is some 20 to 100 KB
/// of text (without the embedded font, which is the same in every file and checked apart).
pub const SVG_GOLDENS: &[&str] = &["identity", "camera-only", "hypersphere-only", "theme-dark-algebra"];

/// A named state.
#[derive(Clone, Copy, Debug)]
pub struct Named {
    pub name: &'static str,
    pub state: &'static str,
}

const fn named(name: &'static str, state: &'static str) -> Named {
    Named { name, state }
}

/// The states of the core's conventions; [`snapshots`] adds every lesson's key states.
pub const NAMED: &[Named] = &[
    named("identity", ""),
    named("x-90", "q=1,1,0,0"),
    named("y-90", "q=1,0,1,0"),
    named("z-90", "q=1,0,0,1"),
    named("y-180", "q=0,0,1,0"),
    named("gimbal-lock-yxz", "model=euler&euler=30,-90,0"),
    named("polar-pole", "model=polar&polar=40,90,5"),
    named("q", "q=0.5,0.5,0.5,0.5"),
    named("minus-q", "q=-0.5,-0.5,-0.5,-0.5"),
    named("slerp-midpoint", "a=1,1,0,0&b=0,0,0,1&t=0.5"),
    // A turn about world Y of a camera pitched by 50°: a curve on S³ that passes through no axis.
    named(
        "trail",
        "q=0.3686,0.1719,0.828,-0.3861&trail=0.9063,0.4226,0,0;0.9013,0.4203,0.0947,-0.0442;\
0.8865,0.4134,0.1884,-0.0879;0.8619,0.4019,0.2801,-0.1306;0.828,0.3861,0.3686,-0.1719;0.7849,0.366,0.4532,-0.2113;\
0.7332,0.3419,0.5327,-0.2484;0.6735,0.3141,0.6064,-0.2828;0.6064,0.2828,0.6735,-0.3141;0.5327,0.2484,0.7332,-0.3419;\
0.4532,0.2113,0.7849,-0.366;0.3686,0.1719,0.828,-0.3861",
    ),
    named("camera-only", "q=0.9,0.2,0.35,0.1&fov=45&views=camera"),
    named("hypersphere-only", "q=-0.3,0.5,0.7,0.4&views=hypersphere"),
    // Presentation: which views (laid out to fill the frame), and text and lines twice as large
    // (an 800x450 picture at scale=2 is laid out like a 400x225 embed: the captions shorten).
    named("views-world-camera", "q=0.9,0.2,0.35,0.1&views=world,camera"),
    named("views-camera-hypersphere", "lesson=doublecover&q=0.5,0.5,0.5,0.5&views=camera,hypersphere"),
    named("scale-2", "lesson=euler&model=euler&euler=30,-90,0&scale=2"),
    // The three themes on one picture with most of the colour roles (axes, shells, q and −q, the
    // keys a and b, slerp, nlerp and lerp), then the Euler lock on a washed-out projector
    // (rings, the lost axis), the algebra lesson in a dark hall (q1, q2, the products, the two
    // ghosts) and the arcball lesson's overlay in contrast (no veil, thick arcs).
    named("theme-light", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.7&theme=light"),
    named("theme-dark", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.7&theme=dark"),
    named("theme-contrast", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.7&theme=contrast"),
    named("theme-contrast-euler-lock", "lesson=euler&model=euler&euler=30,-90,0&theme=contrast"),
    named("theme-dark-algebra", "lesson=algebra&q=0.5,-0.6123724356957945,-0.6123724356957945,0&theme=dark"),
    named("theme-contrast-arcball", "lesson=arcball&q=0.9,0.1,0.3,0.1&p0=-0.45,0.25&p1=0.25,0.4&theme=contrast"),
];

/// Every snapshot: the named states, then each lesson's key states (`lesson-NAME-KEY`), walked
/// from the lesson registry so that no lesson can go without its goldens.
#[must_use]
pub fn snapshots() -> Vec<Snapshot> {
    let named = NAMED.iter().map(|n| Snapshot { name: n.name.to_owned(), state: n.state });
    let lessons = key_states().map(|(l, key, state)| Snapshot { name: format!("lesson-{}-{key}", l.info().name), state });
    named.chain(lessons).collect()
}

/// One lesson's animation for the goldens: its state, the `--animate` spec and the number of
/// frames (the chosen frames are the first, the middle and the last).
#[derive(Clone, Copy, Debug)]
pub struct Animation {
    pub lesson: &'static str,
    pub state: &'static str,
    pub spec: &'static str,
}

/// The size of the animation goldens (small: each golden holds several frames).
pub const ANIMATION_SIZE: (u32, u32) = (320, 180);
/// The frames of each animation golden, and their rate.
pub const ANIMATION_FRAMES: usize = 3;
pub const ANIMATION_FPS: u32 = 10;

/// A motion per lesson, the one a lecturer would put on a slide (each lesson has one: tested).
pub const ANIMATIONS: &[Animation] = &[
    // The probe walks across the frustum, leaving NDC's cube at both sides.
    Animation { lesson: "matrices", state: "lesson=matrices&model=polar&polar=-55,25,5&fov=50&near=1&far=8", spec: "probe.x=-3..3" },
    // Up to the pole, where azimuth stops meaning anything.
    Animation { lesson: "polar", state: "lesson=polar&model=polar&polar=40,20,5", spec: "polar.el=20..90" },
    // The smooth turn about the lost axis, out and back, while the Euler angles jump.
    Animation { lesson: "euler", state: "lesson=euler&model=euler&euler=30,-90,0", spec: "replay=0..1" },
    // q2 grows an i component: the two products part.
    Animation { lesson: "algebra", state: "lesson=algebra&q=0.5,-0.6123724356957945,-0.6123724356957945,0", spec: "q2.x=0..1" },
    // Two full turns: q to −q and back.
    Animation { lesson: "doublecover", state: "lesson=doublecover&q=0.5,0.5,0.5,0.5", spec: "turn=0..720" },
    // The drag from its press point to where the opening state has it.
    Animation { lesson: "arcball", state: "lesson=arcball&q=0.9,0.1,0.3,0.1&p0=-0.45,0.25&p1=0.25,0.4", spec: "p1=-0.45,0.25..0.25,0.4" },
    // From key a to key b.
    Animation { lesson: "slerp", state: "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.5", spec: "t=0..1" },
];
