//! The interpolation lesson: slerp, nlerp and the naive lerp between the keys a and b (shared
//! keys: any state may interpolate), drawn on S³ and as ghost cameras, with their speeds.

pub mod report;
pub mod scene;

use glam::DVec3;

use crate::display::DisplayList;
use crate::state::{Animation, Info, Lesson, State};

/// The lesson (its hooks are below; the registry holds it).
pub struct Slerp;

/// Its `lesson=` value.
pub const NAME: &str = "slerp";

const INFO: Info = Info {
    name: NAME,
    title: "Interpolation",
    summary: "slerp, nlerp and the naive lerp between two orientations",
    text: "slerp(t) = sin((1−t)θ)/sin θ · q₁ + sin(tθ)/sin θ · q₂, with cos θ = q₁·q₂ (q₂ negated first when that is negative, to go the short way), moves along the great arc at constant speed. \
The naive (1−t)q₁ + tq₂ cuts the chord: its norm dips below 1 and its speed is not constant. \
nlerp normalizes it back onto the sphere, but its speed still varies.",
    // Keys of 2·acos(−0.6) ≈ 254° about Y and about X (exact decimals): on the picture the arc runs outside the unit sphere
    // and the chord well inside it.
    state: "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.5",
    // From key a to key b.
    animation: Animation { state: "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.5", spec: "t=0..1" },
    key_states: &[
        ("midpoint", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.5"),
        ("quarter", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.25&interp=nlerp"),
        ("long-way", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.8,0,0&t=0.25&way=long"),
        ("nearly-equal", "lesson=slerp&a=-0.6,0,0.8,0&b=-0.6,0.000001,0.8,0&t=0.5"),
        ("nearly-opposite", "lesson=slerp&a=-0.6,0,0.8,0&b=0.6,0.000001,-0.8,0&t=0.5&interp=lerp"),
    ],
}
.kept();

impl Lesson for Slerp {
    fn info(&self) -> &'static Info {
        &INFO
    }
    fn world(&self, state: &State, list: &mut DisplayList, _caption: &mut Vec<String>) {
        scene::world_extras(list, state);
    }
    fn sphere(&self, state: &State, list: &mut DisplayList, _axes: [DVec3; 3]) {
        scene::sphere_extras(list, state);
    }
    fn sphere_caption(&self, state: &State, caption: &mut Vec<String>) {
        caption.extend(scene::caption(state));
    }
}
