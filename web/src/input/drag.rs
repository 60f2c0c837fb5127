//! Dragging: the arcball turns the camera (in the camera panel), or turns the hypersphere
//! view on its own (in the hypersphere panel).
//!
//! A drag is tracked from the raw pointer state rather than from a widget response, so it
//! keeps going when the pointer leaves the canvas (eframe listens for moves and releases on
//! the whole document) and ends only when the button is released. Every frame the
//! orientation is recomputed from the press point ([`arcball::Drag::orientation_at`]), so
//! dragging back to the start restores the start exactly.

use eframe::egui;
use glam::{DQuat, DVec2};
use hypercam_core::arcball::{self, Ball};
use hypercam_core::scene::ViewKind;
use hypercam_core::state::ArcballSettings;

/// What a drag turns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    Camera,
    Sphere,
}

impl Target {
    /// What a drag in a view of `kind` turns: the camera in the world and in the camera's own
    /// picture, the hypersphere in its view; nothing in a lesson's views (the NDC cube, the −q
    /// camera), a `reach` exercise's target (the picture to match) and the ball (a lesson's own
    /// mouse drags there).
    #[must_use]
    pub fn of(kind: ViewKind) -> Option<Target> {
        match kind {
            ViewKind::World | ViewKind::Camera => Some(Target::Camera),
            ViewKind::Hypersphere => Some(Target::Sphere),
            ViewKind::CameraMinus | ViewKind::Target | ViewKind::Ndc | ViewKind::Ball | ViewKind::Card => None,
        }
    }

    /// The view a drag of this target starts in among the frame's `views` (in drawing order):
    /// the first that turns it, so the camera turns in the world view when it is shown (its
    /// inset lies inside it) and in its own picture when it is not.
    #[must_use]
    pub fn view(self, views: &[(ViewKind, egui::Rect)]) -> Option<egui::Rect> {
        views.iter().find(|(kind, _)| Target::of(*kind) == Some(self)).map(|(_, r)| *r)
    }
}

/// A drag in progress.
#[derive(Clone, Copy, Debug)]
pub struct Active {
    pub target: Target,
    pub drag: arcball::Drag,
    /// The last known pointer position (kept while the pointer is outside the page).
    pub last: DVec2,
}

/// The ball of a view rectangle: centred, radius half its shorter side.
#[must_use]
pub fn ball(rect: egui::Rect) -> Ball {
    Ball::of_view(crate::ui::labels::rect(rect))
}

/// Starts a drag if the primary button was just pressed inside one of the targets' rects.
#[must_use]
pub fn begin(
    input: &egui::InputState,
    camera_rect: egui::Rect,
    sphere_rect: egui::Rect,
    camera_q: DQuat,
    sphere_q: DQuat,
    settings: ArcballSettings,
) -> Option<Active> {
    if !input.pointer.primary_pressed() && !input.pointer.secondary_pressed() {
        return None;
    }
    let press = input.pointer.press_origin()?;
    // Presses at two places in one frame are two fingers landing together: a pinch, not a drag.
    if press_away_from(input, press) {
        return None;
    }
    // A right-drag anywhere turns the hypersphere view; a left-drag turns what is under it.
    // (Only when the hypersphere is shown: `sphere_rect` is empty when it is not.)
    let on_sphere = sphere_rect.is_positive() && (input.pointer.secondary_pressed() || sphere_rect.contains(press));
    let (target, rect, start) = if on_sphere {
        (Target::Sphere, sphere_rect, sphere_q)
    } else if camera_rect.contains(press) {
        (Target::Camera, camera_rect, camera_q)
    } else {
        return None;
    };
    let p = DVec2::new(f64::from(press.x), f64::from(press.y));
    let size = DVec2::new(f64::from(rect.width()), f64::from(rect.height()));
    // The hypersphere view always turns freely with Shoemake's ball; the camera uses the settings.
    let (mapping, constraint) = match target {
        Target::Camera => (settings.mapping, settings.constraint),
        Target::Sphere => (arcball::Mapping::Shoemake, arcball::Constraint::Free),
    };
    let drag = arcball::Drag::new(ball(rect), mapping, constraint, start, p, size);
    Some(Active { target, drag, last: p })
}

/// Whether this frame has a press more than 2 points away from `at`. A touch screen's second
/// finger is such a press: the browser sends a pointerdown for it, and eframe moves egui's
/// pointer there. (eframe reports one finger's press twice, from its pointerdown and its
/// touchstart, at the same place: that is not another press.)
fn press_away_from(input: &egui::InputState, at: egui::Pos2) -> bool {
    input.events.iter().any(|e| matches!(e, egui::Event::PointerButton { pressed: true, pos, .. } if pos.distance(at) > 2.0))
}

impl Active {
    /// The orientation for the pointer now, and whether the drag goes on (false once the
    /// buttons are up: the orientation of the release is the last one). A press during the
    /// drag (a second finger landing: a pinch begins) ends it where it was, before the pointer
    /// jumped to the new finger.
    pub fn update(&mut self, input: &egui::InputState) -> (DQuat, bool) {
        if press_away_from(input, egui::pos2(self.last.x as f32, self.last.y as f32)) {
            return (self.drag.orientation_at(self.last), false);
        }
        if let Some(p) = input.pointer.latest_pos() {
            self.last = DVec2::new(f64::from(p.x), f64::from(p.y));
        }
        (self.drag.orientation_at(self.last), input.pointer.any_down())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_press_turns_what_the_view_under_it_shows_the_world_before_its_inset() {
        let world = egui::Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(400.0, 300.0));
        let inset = egui::Rect::from_min_size(egui::pos2(10.0, 200.0), egui::vec2(120.0, 80.0));
        let sphere = egui::Rect::from_min_size(egui::pos2(400.0, 0.0), egui::vec2(400.0, 300.0));
        let frame = [(ViewKind::World, world), (ViewKind::Ndc, sphere), (ViewKind::Camera, inset), (ViewKind::Ball, world)];
        assert_eq!(Target::Camera.view(&frame), Some(world), "the camera turns in the world view, its inset inside it");
        assert_eq!(Target::Sphere.view(&frame), None, "the NDC cube in the hypersphere's place turns nothing");
        let alone = [(ViewKind::Camera, inset), (ViewKind::CameraMinus, world), (ViewKind::Hypersphere, sphere)];
        assert_eq!(Target::Camera.view(&alone), Some(inset), "without the world, in the camera's own picture");
        assert_eq!(Target::Sphere.view(&alone), Some(sphere));
    }
}
