//! What a lesson is to the rest of the demo: the one trait every lesson implements.
//!
//! A lesson lives in its own folder, `core/src/lessons/NAME/`, and is one line of the registry
//! (`crate::lessons::LESSONS`). The shared code never asks which lesson a state is in: the
//! parser, the printer, the report, the layout and the view builders call the hooks of
//! `state.lesson`, each of which defaults to nothing, so a lesson says only what it adds. Its
//! parameters are its own too: a value of its own type in the state's `params`, read and
//! written by its keys.
//!
//! The trait is declared here, in the state layer, because the state holds its lesson
//! (`State::lesson`) and every hook's signature uses types of this layer or below; the
//! lessons implement it in the layers above (their `keys`, `report` and `scene` files).

use std::any::Any;

use glam::{DQuat, DVec2, DVec3};

use super::State;
use super::key::Keys;
use crate::display::DisplayList;
use crate::json::Json;
use crate::view::{View, ViewKind};
use crate::viewport::Rect;

/// What the menu lists, what the panel says, the states that show the lesson and its motion.
#[derive(Clone, Copy, Debug)]
pub struct Info {
    /// The `lesson=` value, and the name of its folder, panel, tests and goldens.
    pub name: &'static str,
    pub title: &'static str,
    /// One line for the menu.
    pub summary: &'static str,
    /// Two to four sentences for the panel.
    pub text: &'static str,
    /// The state the lesson opens with: it shows its point at once.
    pub state: &'static str,
    /// Its key states, `(name, state)`, rendered as snapshot goldens (the first is `state`).
    pub key_states: &'static [(&'static str, &'static str)],
    /// The motion a lecturer would put on a slide (`hypercam render --animate`): an animation
    /// golden, and the property tests' frames.
    pub animation: Animation,
}

impl Info {
    /// What this build keeps of it (each lesson's `INFO` ends in `.kept()`): the words of the
    /// menu and the panel (`summary`, `text`, `state`) only with the feature `lesson-texts`
    /// (the app's main module, the CLI), its key states and animation only with
    /// `lesson-states` (the goldens, the CLI's `lessons` and `render --animate`). What is left
    /// out is "" or empty, and no static refers to it, so the linker drops it: the picture
    /// module, which only draws (a caption needs the title), carries none of the words
    /// (decision 85), and neither page module carries the key states.
    #[must_use]
    pub const fn kept(self) -> Info {
        let info = self;
        #[cfg(not(feature = "lesson-texts"))]
        let info = Info { summary: "", text: "", state: "", ..info };
        #[cfg(not(feature = "lesson-states"))]
        let info = Info { key_states: &[], animation: Animation { state: "", spec: "" }, ..info };
        info
    }
}

/// An animation of a state: `spec` (`KEY=FROM..TO`, see [`crate::animate`]) swept over `state`.
#[derive(Clone, Copy, Debug)]
pub struct Animation {
    pub state: &'static str,
    pub spec: &'static str,
}

/// The lesson's hooks into the shared parts, in the order a state goes through them. Only
/// [`Lesson::info`] is required.
pub trait Lesson: Sync + Any {
    fn info(&self) -> &'static Info;

    // The state format.

    /// Its own keys and their rules (the shared parser, printer, `--animate` and table of keys
    /// walk them); their values are its parameters, one value of a type of its own in the
    /// state's `params` ([`super::params::Family`]).
    fn keys(&self) -> &'static Keys {
        &Keys::NONE
    }
    /// The camera's orientation once the lesson's motion is applied on top of the rotation
    /// model's `q` (the double cover's turn, the Euler replay).
    fn orientation(&self, state: &State, q: DQuat) -> DQuat {
        let _ = state;
        q
    }
    /// Whether its motion turns the camera away from the model's values now (the Euler replay
    /// between its ends): the values shown are then read off the orientation.
    fn moves(&self, state: &State) -> bool {
        let _ = state;
        false
    }
    /// Stops its motion, where the caller folds the orientation it gave into the model's values
    /// (a new model, a drag): the turn and the replay go back to 0; parameters that are not
    /// motions stay.
    fn fold_motion(&self, state: &mut State) {
        let _ = state;
    }

    // The report.

    /// Its objects of the inspection report, appended after the shared ones.
    fn report(&self, state: &State, fields: &mut Vec<(&'static str, Json)>) {
        let _ = (state, fields);
    }

    // The views.

    /// What it draws in the world view, over the shared picture; `caption` is the view's
    /// caption so far, to which it may add lines at the end.
    fn world(&self, state: &State, list: &mut DisplayList, caption: &mut Vec<String>) {
        let _ = (state, list, caption);
    }
    /// Lines of the world caption about the rotation model's values, before the `q = …` line.
    fn world_numbers(&self, state: &State) -> Vec<String> {
        let _ = state;
        Vec::new()
    }
    /// What it draws in the camera's own view, over the subject.
    fn camera(&self, state: &State, list: &mut DisplayList) {
        let _ = (state, list);
    }
    /// What it draws on the hypersphere, before q and −q (which stay on top); `axes` are the
    /// observer's right, up and back, for placing labels.
    fn sphere(&self, state: &State, list: &mut DisplayList, axes: [DVec3; 3]) {
        let _ = (state, list, axes);
    }
    /// Lines it adds at the end of the hypersphere caption.
    fn sphere_caption(&self, state: &State, caption: &mut Vec<String>) {
        let _ = (state, caption);
    }

    // The layout.

    /// The view in the hypersphere's share of the picture (the camera-matrices lesson shows NDC).
    fn sphere_view(&self) -> ViewKind {
        ViewKind::Hypersphere
    }
    /// A transparent view drawn over the world view, last (the arcball lesson's ball).
    fn world_overlay(&self) -> Option<ViewKind> {
        None
    }
    /// The camera pictures in `cell` (CSS px) when the lesson shows more than one: as insets of
    /// the world view when `inset`, else filling the cell. `None`: the shared single camera.
    fn cameras(&self, cell: Rect, aspect: f64, inset: bool) -> Option<Vec<(ViewKind, Rect)>> {
        let _ = (cell, aspect, inset);
        None
    }
    /// The lesson's own build of a view of `kind` (`size` CSS px), for the views it adds or
    /// captions differently; `None` leaves it to the shared builders.
    fn view(&self, state: &State, kind: ViewKind, size: DVec2) -> Option<View> {
        let _ = (state, kind, size);
        None
    }
}

impl PartialEq for dyn Lesson {
    /// Two lessons are the same when they are of the same type (not when their names are: two
    /// lessons that claimed one name would be one lesson to the registry's check).
    fn eq(&self, other: &dyn Lesson) -> bool {
        (self as &dyn Any).type_id() == (other as &dyn Any).type_id()
    }
}

impl std::fmt::Debug for dyn Lesson {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.info().name)
    }
}
