//! The arcball lesson: Shoemake's ball over the world view, the drag's p₀ and p₁ (shared keys
//! `p0`, `p1`: any quaternion state may hold a drag) and the rotation by twice their arc.

pub mod model;
pub mod report;
pub mod scene;

use glam::DVec2;

use crate::state::{Animation, Info, Lesson, State};
use crate::view::{View, ViewKind};

/// The lesson (its hooks are below; the registry holds it).
pub struct ArcballLesson;

/// Its `lesson=` value.
pub const NAME: &str = "arcball";

const INFO: Info = Info {
    name: NAME,
    title: "Arcball",
    summary: "Shoemake's arcball: drag to turn by twice the arc",
    text: "A drag lifts the press point p₀ and the current point p₁ onto a ball and turns by q = p₁p₀*: about p₀ × p₁, by twice the arc between them, so a drag across the whole ball is a full turn. \
It is computed from the press point, so a drag that comes back to its start restores the orientation. \
The lecture's own mapping, the screen's width and height as full turns, is the other choice under Drag. \
Drag in the world view: p₀ and p₁ stay in the URL until the next press starts a new drag from the turned camera.",
    // It opens on a drag in progress, so the arcs show at once; the next press starts anew.
    state: "lesson=arcball&q=0.9,0.1,0.3,0.1&p0=-0.45,0.25&p1=0.25,0.4",
    // The drag from its press point to where the opening state has it.
    animation: Animation { state: "lesson=arcball&q=0.9,0.1,0.3,0.1&p0=-0.45,0.25&p1=0.25,0.4", spec: "p1=-0.45,0.25..0.25,0.4" },
    key_states: &[
        // A drag in progress: p₀ at the press, p₁ now; the rotation arc is twice the drag arc.
        ("drag", "lesson=arcball&q=0.9,0.1,0.3,0.1&p0=-0.45,0.25&p1=0.25,0.4"),
        // Constrained to the body's Y axis: both points go onto the great circle around it.
        ("constrained", "lesson=arcball&q=0.9,0.1,0.3,0.1&axis=body-y&p0=-0.45,0.25&p1=0.25,0.4"),
        // The lecture's mapping, the same drag: the square's sides are full turns.
        ("screen", "lesson=arcball&q=0.9,0.1,0.3,0.1&arcball=screen&p0=-0.45,0.25&p1=0.25,0.4"),
    ],
}
.kept();

impl Lesson for ArcballLesson {
    fn info(&self) -> &'static Info {
        &INFO
    }
    fn world_numbers(&self, state: &State) -> Vec<String> {
        scene::caption_lines(state)
    }
    fn world_overlay(&self) -> Option<ViewKind> {
        Some(ViewKind::Ball)
    }
    fn view(&self, state: &State, kind: ViewKind, size: DVec2) -> Option<View> {
        (kind == ViewKind::Ball).then(|| scene::ball_view(state, size))
    }
}
