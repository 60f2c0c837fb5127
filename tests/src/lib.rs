//! The named states of the snapshot tests: each is rendered by the tiny-skia renderer and
//! compared pixel for pixel with `tests/snapshots/NAME.png`.
//!
//! The state string is exactly what a lecturer would put in the URL hash or give the CLI
//! (`hypercam render 'STATE' -o NAME.png --size 800x450 --view ...` makes the same picture).

use hypercam_core::scene::ViewChoice;

/// One snapshot: a file name, a state string and the views drawn.
#[derive(Clone, Copy, Debug)]
pub struct Snapshot {
    pub name: &'static str,
    pub state: &'static str,
    pub view: ViewChoice,
}

/// The size of every snapshot, in pixels (at scale 1: widths and text at their CSS size).
pub const SIZE: (u32, u32) = (800, 450);

/// A golden may take at most this many bytes, so the repository stays small.
pub const MAX_GOLDEN_BYTES: usize = 160 * 1024;

const fn both(name: &'static str, state: &'static str) -> Snapshot {
    Snapshot { name, state, view: ViewChoice::Both }
}

pub const SNAPSHOTS: &[Snapshot] = &[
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
    both(
        "trail",
        "q=0.7071067811865476,0,0.7071067811865476,0&trail=1,0,0,0;0.9914448613738104,0,0.13052619222005157,0;\
0.9659258262890683,0,0.25881904510252074,0;0.9238795325112867,0,0.3826834323650898,0;\
0.8660254037844387,0,0.49999999999999994,0;0.7933533402912352,0,0.6087614290087207,0",
    ),
    Snapshot { name: "camera-only", state: "q=0.9,0.2,0.35,0.1&fov=45", view: ViewChoice::Camera },
    Snapshot { name: "hypersphere-only", state: "q=-0.3,0.5,0.7,0.4", view: ViewChoice::Hypersphere },
];
