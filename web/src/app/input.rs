//! Step 1 of a frame: what came from outside the panel. A state the page gave, then the
//! keyboard, two fingers or a drag; each turns the camera in the current model
//! ([`State::with_orientation`]), pauses the players and extends the live trail.

use eframe::egui;
use glam::DQuat;
use hypercam_core::quat;
use hypercam_core::scene::ViewKind;
use hypercam_core::state::State;

use super::HypercamApp;
use crate::input::drag::{self, Target};
use crate::input::keys;

/// The most orientations the live trail keeps.
const TRAIL_LEN: usize = 48;
/// A new trail point is recorded when q has turned this far (radians) from the last one.
const TRAIL_STEP: f64 = 0.02;

impl HypercamApp {
    /// A state the page gave (`set()`, a hash change), parsed once where it was given, then
    /// whether its exercise's answer may now be shown.
    pub(super) fn given(&mut self) {
        let pending = self.shared.borrow_mut().pending.take();
        if let Some(parsed) = pending {
            // A state given mid-drag ends the drag: the drag would otherwise overwrite it at once.
            self.drag = None;
            self.lessons.end_drags();
            self.apply(Ok(parsed), "state given");
        }
        // After the state given before it: the page's answer was to that state's exercise.
        if std::mem::take(&mut self.shared.borrow_mut().reveal) {
            self.controls.exercise.reveal(&self.state);
        }
    }

    /// The keys, then two fingers or else a drag.
    pub(super) fn input(&mut self, ctx: &egui::Context) {
        self.handle_keys(ctx);
        if !self.handle_touch(ctx) {
            self.handle_drag(ctx);
        }
    }

    /// Continues the drag in progress or starts one.
    fn handle_drag(&mut self, ctx: &egui::Context) {
        // What a press turns is said by the view under it (`Target::of`), among the views drawn.
        let Some(camera) = Target::Camera.view(&self.rects) else { return };
        let sphere = Target::Sphere.view(&self.rects).unwrap_or(egui::Rect::NOTHING);
        // A lesson's own mouse is in the world view.
        let world = self.rects.iter().find(|(kind, _)| *kind == ViewKind::World).map(|(_, r)| *r);
        // A press on something over the views (the drawer, the controls button, the keys) is
        // theirs, not a drag's.
        let press = ctx.input(|i| i.pointer.press_origin());
        let over_views = press.and_then(|p| ctx.layer_id_at(p)).is_some_and(|l| l.order != egui::Order::Background);
        if over_views && self.drag.is_none() && !self.lessons.dragging() {
            return;
        }
        // A lesson's own mouse comes first (in its world view); the live trail follows it.
        if self.drag.is_none()
            && let Some(world) = world
            && ctx.input(|i| self.lessons.pointer(i, world, &mut self.state))
        {
            self.record_trail();
            return;
        }
        let started = ctx.input(|i| {
            if self.drag.is_none() { drag::begin(i, camera, sphere, self.state.orientation(), self.state.sphere, self.state.arcball) } else { None }
        });
        if started.is_some() {
            self.drag = started;
        }
        let Some(mut active) = self.drag else { return };
        let (q, going_on) = ctx.input(|i| active.update(i));
        match active.target {
            Target::Camera => self.set_orientation(q),
            Target::Sphere => self.state.sphere = q,
        }
        self.drag = going_on.then_some(active);
    }

    /// The keys of this frame (with the canvas focused and no text field editing).
    fn handle_keys(&mut self, ctx: &egui::Context) {
        // The page's turn buttons (`WebHandle::turn`) are keys too.
        let given = std::mem::take(&mut self.shared.borrow_mut().turns);
        for command in keys::commands(ctx).into_iter().chain(given.into_iter().filter_map(keys::turn_named)) {
            match command {
                keys::Command::Turn { axis, deg } => self.set_orientation(keys::turned(self.state.orientation(), axis, deg)),
                keys::Command::Nearer(nearer) => {
                    let d = keys::stepped(self.state.distance(), nearer);
                    keys::set_distance(&mut self.state, d);
                }
                keys::Command::Reset => {
                    self.set_orientation(DQuat::IDENTITY);
                    keys::set_distance(&mut self.state, State::default().dist);
                }
                keys::Command::Help => self.help_open = !self.help_open,
                keys::Command::Page(action) => self.controls.requested.push(action),
            }
        }
    }

    /// Two fingers on the views: pinch and twist, from the gesture's start. True while a
    /// gesture goes on (one finger's arcball drag must not run then).
    fn handle_touch(&mut self, ctx: &egui::Context) -> bool {
        let area = self.rects.iter().map(|(_, r)| *r).reduce(|a, b| a.union(b)).unwrap_or(egui::Rect::NOTHING);
        let (q, d) = (self.state.orientation(), self.state.distance());
        let pose = ctx.input(|i| self.touches.update(&i.events, area, || (q, d)));
        let Some(pose) = pose else { return self.touches.gesture() };
        // The second finger ends the first one's drag where it got to.
        self.drag = None;
        self.lessons.end_drags();
        self.set_orientation(pose.q);
        keys::set_distance(&mut self.state, pose.distance);
        true
    }

    /// Turns the camera to `q` in the current model ([`State::with_orientation`]: a drag, a key
    /// or a gesture); the players pause, and the live trail follows.
    fn set_orientation(&mut self, q: DQuat) {
        let next = self.state.with_orientation(q);
        if next == self.state {
            return;
        }
        self.state = next;
        self.lessons.stop_players();
        self.record_trail();
    }

    pub(super) fn record_trail(&mut self) {
        let q = self.state.orientation();
        if self.trail.last().is_none_or(|last| quat::angle_between(*last, q) > TRAIL_STEP || quat::dot(*last, q) < 0.0) {
            self.trail.push(q);
            if self.trail.len() > TRAIL_LEN {
                self.trail.remove(0);
            }
        }
    }

    /// The state as drawn: its own trail, then the live trail.
    pub(super) fn drawn_state(&self) -> State {
        let mut s = self.state.clone();
        s.trail.extend_from_slice(&self.trail);
        s
    }
}
