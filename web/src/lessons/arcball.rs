//! The arcball lesson's mouse: a drag in the world view is held in the state as `p0` (the
//! press) and `p1` (now), in ball coordinates, so the URL and `state()` show the drag in
//! progress and the core computes the orientation from them (`ball_drag`), exactly as
//! `hypercam inspect` does for the same state. The model's `q` stays the orientation at the
//! press during the drag; the drag stays displayed after the release, and the next press
//! folds it into `q` (q ← the dragged orientation) before a new `p0` begins.

use eframe::egui;
use glam::DVec2;
use hypercam_core::arcball::Ball;
use hypercam_core::lessons::arcball::model::BallDrag;
use hypercam_core::state::{Rotation, State};

use crate::input::drag;

/// The lesson's panel: its control is the drag in the world view, held in the state.
#[derive(Default)]
pub struct Panel {
    drag: Option<Drag>,
}

impl super::LessonPanel for Panel {
    fn pointer(&mut self, input: &egui::InputState, world: egui::Rect, state: &mut State) -> bool {
        super::follow(&mut self.drag, input, world, state)
    }
    fn dragging(&self) -> bool {
        self.drag.is_some()
    }
    fn end_drag(&mut self) {
        self.drag = None;
    }
}

/// Whether the lesson's drag applies: the quaternion model driving (the lesson's panel asks).
#[must_use]
pub fn applies(state: &State) -> bool {
    state.interp.is_none() && matches!(state.rotation, Rotation::Quat(_))
}

/// An arcball-lesson drag in progress.
#[derive(Clone, Copy, Debug)]
pub struct Drag {
    /// The ball of the world view at the press (the overlay draws the same one).
    ball: Ball,
    last: DVec2,
}

fn point(p: egui::Pos2) -> DVec2 {
    DVec2::new(f64::from(p.x), f64::from(p.y))
}

impl super::WorldDrag for Drag {
    /// Starts a drag if the primary button was just pressed inside the world view: folds the
    /// previous drag into `q` and sets `p0 = p1 =` the press point.
    fn begin(input: &egui::InputState, world: egui::Rect, state: &mut State) -> Option<Drag> {
        if !applies(state) || !input.pointer.primary_pressed() {
            return None;
        }
        let press = input.pointer.press_origin().filter(|p| world.contains(*p))?;
        let ball = drag::ball(world);
        let p0 = BallDrag::ball_point(ball, point(press))?;
        if state.ball_drag.is_some() {
            state.rotation = Rotation::Quat(state.orientation());
        }
        state.ball_drag = Some(BallDrag { p0, p1: p0 });
        Some(Drag { ball, last: point(press) })
    }

    /// Moves `p1` to the pointer; false once the buttons are up (`p0`, `p1` stay).
    fn update(&mut self, input: &egui::InputState, state: &mut State) -> bool {
        if let Some(p) = input.pointer.latest_pos() {
            self.last = point(p);
        }
        if let (Some(d), Some(p1)) = (state.ball_drag.as_mut(), BallDrag::ball_point(self.ball, self.last)) {
            d.p1 = p1;
        }
        input.pointer.any_down()
    }
}
