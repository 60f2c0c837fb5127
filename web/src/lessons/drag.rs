//! The lessons' own mouse in the world view (the polar lesson orbits, pans and zooms; the
//! arcball lesson holds its drag in the state), tried before the free arcball drag.

use eframe::egui;
use hypercam_core::state::State;

use super::{arcball as lesson_arcball, polar as lesson_polar};

/// A lesson's drag in progress.
#[derive(Clone, Copy, Debug)]
pub enum Active {
    Polar(lesson_polar::Drag),
    Arcball(lesson_arcball::Drag),
}

/// Continues or starts a lesson's drag, and zooms with the wheel in the polar lesson. True
/// when a lesson used the pointer this frame: the free drag must not start then.
pub fn handle(input: &egui::InputState, active: &mut Option<Active>, world: egui::Rect, state: &mut State) -> bool {
    if active.is_none() {
        *active = if lesson_polar::applies(state) {
            lesson_polar::begin(input, world, state).map(Active::Polar)
        } else if lesson_arcball::applies(state) {
            lesson_arcball::begin(input, world, state).map(Active::Arcball)
        } else {
            None
        };
    }
    let mut used = false;
    if let Some(a) = active.as_mut() {
        let going_on = match a {
            Active::Polar(d) => d.update(input, state),
            Active::Arcball(d) => d.update(input, state),
        };
        if !going_on {
            *active = None;
        }
        used = true;
    }
    if lesson_polar::applies(state) && lesson_polar::wheel(input, world, state) {
        used = true;
    }
    used
}
