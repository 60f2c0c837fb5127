//! The lessons' panels, one file each (`NAME.rs`, named as the core's `lessons/NAME/`), and
//! their registry: [`registry`] has one line per lesson, and a test checks it against the core's
//! registry, so a lesson cannot go without its panel.

use eframe::egui;
use hypercam_core::lessons as core;
use hypercam_core::report::Report;
use hypercam_core::state::State;

use crate::ui::rows::Rows;

pub mod algebra;
pub mod arcball;
pub mod doublecover;
pub mod euler;
pub mod matrices;
pub mod polar;
pub mod slerp;

/// Named buttons of a frame (the page's `layout()` reports them; tests click them).
pub type Buttons = Vec<(&'static str, egui::Rect)>;

/// A lesson's rows of the numbers panel: written from the frame's report and state alone (a
/// function, not a method of the panel), so the page can read them after the frame
/// (`numbers()`); [`Rows::after`] places them after the shared row they follow from.
pub type RowsFn = fn(&mut Rows, &Report, &State);

/// A lesson's part of the app: its side-panel sections and its own mouse in the world view. The
/// controls call the hooks of the state's lesson only; each defaults to nothing. `report` is the shared report of the state the frame began with;
/// a lesson's own numbers come from its core `report.rs` (`lessons::NAME::report::report`),
/// the function its objects of the JSON are written from, called with `state` as the hook gets
/// it (before the hook's edits: the same state).
pub trait LessonPanel {
    /// Inside the lesson's box, below its text: the lesson's own controls and numbers.
    fn show(&mut self, ui: &mut egui::Ui, state: &mut State, report: &Report, buttons: &mut Buttons) {
        let _ = (ui, state, report, buttons);
    }
    /// Below the lesson's box: sections of their own (the probe, the quaternion pair).
    fn sections(&mut self, ui: &mut egui::Ui, state: &mut State, report: &Report) {
        let _ = (ui, state, report);
    }
    /// Its rows in the numbers panel, shown in the lesson only (the probe's trace, the polar values).
    fn rows(&self) -> Option<RowsFn> {
        None
    }
    /// Whether its own controls replace the shared ones of the interpolation (t, the method and
    /// the way: the slerp lesson's panel has them, and more).
    fn has_interp_controls(&self) -> bool {
        false
    }
    /// Its own mouse in the world view (`world` is its rect), tried before the free arcball
    /// drag: true when it used the pointer this frame (the free drag must not start then).
    fn pointer(&mut self, input: &egui::InputState, world: egui::Rect, state: &mut State) -> bool {
        let _ = (input, world, state);
        false
    }
    /// Whether one of its drags is going on.
    fn dragging(&self) -> bool {
        false
    }
    /// Ends its drag where it got to (a state given from outside, a second finger).
    fn end_drag(&mut self) {}
    /// The player of its animated parameter, if it has one ([`crate::ui::animation::Motion`]): the
    /// controls pause it when the state is replaced or the camera is dragged.
    fn player(&mut self) -> Option<&mut crate::ui::animation::Player> {
        None
    }
}

/// A lesson's drag in the world view: it starts with a press there and follows the pointer
/// until the button is up.
pub trait WorldDrag: Sized {
    /// The drag a press in `world` starts, if this frame has one that applies to `state`.
    fn begin(input: &egui::InputState, world: egui::Rect, state: &mut State) -> Option<Self>;
    /// Follows the pointer; false once the drag is over.
    fn update(&mut self, input: &egui::InputState, state: &mut State) -> bool;
}

/// A panel's drag slot through one frame: starts a drag, follows it, ends it; true when a drag
/// used the pointer (the one [`LessonPanel::pointer`] of every lesson with a drag).
pub fn follow<D: WorldDrag>(slot: &mut Option<D>, input: &egui::InputState, world: egui::Rect, state: &mut State) -> bool {
    if slot.is_none() {
        *slot = D::begin(input, world, state);
    }
    let Some(drag) = slot.as_mut() else { return false };
    if !drag.update(input, state) {
        *slot = None;
    }
    true
}

/// Every lesson's panel, by the core lesson's name, in the registry's order: the one line a
/// lesson adds here.
fn registry() -> Vec<(&'static str, Box<dyn LessonPanel>)> {
    vec![
        (core::matrices::NAME, Box::new(matrices::Panel)),
        (core::polar::NAME, Box::<polar::Panel>::default()),
        (core::euler::NAME, Box::<euler::Panel>::default()),
        (core::algebra::NAME, Box::new(algebra::Panel)),
        (core::doublecover::NAME, Box::<doublecover::Panel>::default()),
        (core::arcball::NAME, Box::<arcball::Panel>::default()),
        (core::slerp::NAME, Box::<slerp::Panel>::default()),
    ]
}

/// The lessons' panels the app keeps between frames (a player's time, a drag in progress),
/// asked for the state's lesson's hooks.
pub struct Panels(Vec<(&'static str, Box<dyn LessonPanel>)>);

impl Default for Panels {
    fn default() -> Panels {
        Panels(registry())
    }
}

impl Panels {
    /// Where the panel of `state`'s lesson is (none for the free camera).
    fn index(&self, state: &State) -> Option<usize> {
        let name = state.lesson?.info().name;
        self.0.iter().position(|(n, _)| *n == name)
    }

    /// The panel of `state`'s lesson (none for the free camera).
    pub fn of(&mut self, state: &State) -> Option<&mut dyn LessonPanel> {
        let i = self.index(state)?;
        Some(self.0[i].1.as_mut())
    }

    /// The rows `state`'s lesson adds to the numbers panel ([`LessonPanel::rows`]).
    #[must_use]
    pub fn rows(&self, state: &State) -> Option<RowsFn> {
        self.0[self.index(state)?].1.rows()
    }

    /// The lesson's own mouse in the world view ([`LessonPanel::pointer`]); true when it used it.
    pub fn pointer(&mut self, input: &egui::InputState, world: egui::Rect, state: &mut State) -> bool {
        self.of(state).is_some_and(|panel| panel.pointer(input, world, state))
    }

    /// Whether a lesson's drag is going on.
    #[must_use]
    pub fn dragging(&self) -> bool {
        self.0.iter().any(|(_, p)| p.dragging())
    }

    /// Ends every lesson's drag where it got to.
    pub fn end_drags(&mut self) {
        for (_, panel) in &mut self.0 {
            panel.end_drag();
        }
    }

    /// Pauses every player (the state was replaced, or the camera is being turned).
    pub fn stop_players(&mut self) {
        for player in self.0.iter_mut().filter_map(|(_, panel)| panel.player()) {
            player.stop();
        }
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_lesson_of_the_core_has_its_panel_in_the_same_order() {
        let names: Vec<&str> = super::registry().iter().map(|(n, _)| *n).collect();
        let core: Vec<&str> = hypercam_core::lessons::LESSONS.iter().map(|l| l.info().name).collect();
        assert_eq!(names, core);
    }
}
