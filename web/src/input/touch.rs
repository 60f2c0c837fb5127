//! Two fingers on the views: pinch moves the camera nearer or farther, twist rolls it about its
//! line of sight. Like the arcball, both are measured from the gesture's start (the distance
//! and the angle between the two fingers when the second one landed), not added up frame by
//! frame, so a gesture that comes back to where it started puts the camera back exactly.
//!
//! egui's `multi_touch()` gives per-frame deltas; the touches themselves (`Event::Touch`, one
//! per finger and phase, eframe sends them from the browser's touch events) are what is
//! needed for "from the start", so they are tracked here. One finger stays the arcball drag:
//! eframe turns the first touch into the pointer.

use eframe::egui;
use glam::{DQuat, DVec3};

/// The fingers down, by id, and the gesture in progress.
#[derive(Clone, Debug, Default)]
pub struct Touches {
    down: Vec<(egui::TouchId, egui::Pos2)>,
    gesture: Option<Gesture>,
}

/// A two-finger gesture from its start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gesture {
    fingers: [egui::TouchId; 2],
    /// The fingers' distance (points) and angle (radians, screen y down) at the start.
    start_len: f32,
    start_angle: f32,
    /// The camera at the start.
    pub q0: DQuat,
    pub distance0: f64,
}

/// What a gesture asks of the camera this frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub q: DQuat,
    pub distance: f64,
}

impl Touches {
    /// Whether two fingers are turning or pinching (the arcball drag must not run then).
    #[must_use]
    pub fn gesture(&self) -> bool {
        self.gesture.is_some()
    }

    /// Takes this frame's touch events. A gesture starts when a second finger lands while the
    /// first is in `area` (the views); `camera` gives the orientation and distance it starts
    /// from. Returns the pose the gesture asks for, while it lasts.
    pub fn update(&mut self, events: &[egui::Event], area: egui::Rect, camera: impl Fn() -> (DQuat, f64)) -> Option<Pose> {
        for e in events {
            if let egui::Event::Touch { id, phase, pos, .. } = e {
                self.down.retain(|(i, _)| i != id);
                if matches!(phase, egui::TouchPhase::Start | egui::TouchPhase::Move) {
                    self.down.push((*id, *pos));
                }
            }
        }
        // Keep the order of landing: the first two fingers make the gesture.
        let pos = |id: egui::TouchId| self.down.iter().find(|(i, _)| *i == id).map(|(_, p)| *p);
        if let Some(g) = self.gesture
            && (pos(g.fingers[0]).is_none() || pos(g.fingers[1]).is_none())
        {
            self.gesture = None;
        }
        if self.gesture.is_none()
            && let [(a, pa), (b, pb), ..] = self.down[..]
            && (area.contains(pa) || area.contains(pb))
        {
            let (q0, distance0) = camera();
            let (start_len, start_angle) = span(pa, pb);
            if start_len > 1.0 {
                self.gesture = Some(Gesture { fingers: [a, b], start_len, start_angle, q0, distance0 });
            }
        }
        let g = self.gesture?;
        let (len, angle) = span(pos(g.fingers[0])?, pos(g.fingers[1])?);
        Some(g.pose(len, angle))
    }
}

/// The distance and angle from finger a to finger b.
fn span(a: egui::Pos2, b: egui::Pos2) -> (f32, f32) {
    let d = b - a;
    (d.length(), d.y.atan2(d.x))
}

impl Gesture {
    /// The pose for fingers `len` apart at `angle`: the distance shrinks as the fingers spread
    /// (the picture grows under them), and the camera rolls by the twist. A twist clockwise on
    /// the screen (the angle grows: y points down) turns the picture clockwise with the
    /// fingers, which is a roll of the camera by the same angle about its own +z (the axis back
    /// towards the viewer): q = q₀ · rot(z, twist).
    #[must_use]
    pub fn pose(&self, len: f32, angle: f32) -> Pose {
        let zoom = f64::from(self.start_len) / f64::from(len.max(1.0));
        let twist = f64::from(wrap(angle - self.start_angle));
        let r = hypercam_core::quat::from_axis_angle(DVec3::Z, twist).unwrap_or(DQuat::IDENTITY);
        let q = hypercam_core::quat::normalize(hypercam_core::quat::compose_local(self.q0, r)).unwrap_or(self.q0);
        Pose { q, distance: self.distance0 * zoom }
    }
}

/// An angle in (−π, π].
fn wrap(a: f32) -> f32 {
    let tau = std::f32::consts::TAU;
    let a = a.rem_euclid(tau);
    if a > std::f32::consts::PI { a - tau } else { a }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hypercam_core::camera::Pose as CameraPose;
    use hypercam_core::camera::perspective_gl;
    use hypercam_core::viewport::{Rect, Viewport};

    fn touch(id: u64, phase: egui::TouchPhase, x: f32, y: f32) -> egui::Event {
        egui::Event::Touch { device_id: egui::TouchDeviceId(0), id: egui::TouchId(id), phase, pos: egui::pos2(x, y), force: None }
    }

    const AREA: egui::Rect = egui::Rect { min: egui::pos2(0.0, 0.0), max: egui::pos2(800.0, 450.0) };

    #[test]
    fn one_finger_is_no_gesture() {
        let mut t = Touches::default();
        assert_eq!(t.update(&[touch(1, egui::TouchPhase::Start, 100.0, 100.0)], AREA, || (DQuat::IDENTITY, 5.0)), None);
        assert!(!t.gesture());
    }

    #[test]
    fn a_pinch_and_a_twist_are_measured_from_the_start() {
        use egui::TouchPhase::{End, Move, Start};
        let mut t = Touches::default();
        let cam = || (DQuat::IDENTITY, 5.0);
        t.update(&[touch(1, Start, 300.0, 200.0)], AREA, cam);
        let p = t.update(&[touch(2, Start, 400.0, 200.0)], AREA, cam).unwrap();
        assert_eq!(p, Pose { q: DQuat::IDENTITY, distance: 5.0 });
        // Fingers twice as far apart: half the distance.
        let p = t.update(&[touch(1, Move, 250.0, 200.0), touch(2, Move, 450.0, 200.0)], AREA, cam).unwrap();
        assert!((p.distance - 2.5).abs() < 1e-6);
        // A quarter turn clockwise on the screen (b straight below a), at the start's spread.
        let p = t.update(&[touch(1, Move, 300.0, 150.0), touch(2, Move, 300.0, 250.0)], AREA, cam).unwrap();
        assert!((p.distance - 5.0).abs() < 1e-6);
        assert!((hypercam_core::quat::angle_between(p.q, DQuat::IDENTITY).to_degrees() - 90.0).abs() < 1e-4);
        // The picture turns with the fingers: world +x, on the right at the start, is now below
        // the centre (screen y grows downwards).
        let vp = |q: DQuat| {
            Viewport::new(perspective_gl(1.0, 1.0, 0.1, 100.0), CameraPose::orbit(DVec3::ZERO, q, 5.0).view(), Rect::new(0.0, 0.0, 400.0, 400.0))
        };
        let at = vp(p.q).project(DVec3::X).unwrap().px;
        assert!(at.y > 250.0 && (at.x - 200.0).abs() < 1.0, "{at}");
        // Back to the start: the camera is back exactly where it was (to float rounding).
        let p = t.update(&[touch(1, Move, 300.0, 200.0), touch(2, Move, 400.0, 200.0)], AREA, cam).unwrap();
        assert!(hypercam_core::quat::angle_between(p.q, DQuat::IDENTITY) < 1e-6 && (p.distance - 5.0).abs() < 1e-9);
        // A finger lifts: the gesture ends.
        assert_eq!(t.update(&[touch(2, End, 400.0, 200.0)], AREA, cam), None);
        assert!(!t.gesture());
    }

    #[test]
    fn fingers_outside_the_views_do_not_pinch() {
        use egui::TouchPhase::Start;
        let mut t = Touches::default();
        let far = 900.0;
        t.update(&[touch(1, Start, far, 10.0)], AREA, || (DQuat::IDENTITY, 5.0));
        assert_eq!(t.update(&[touch(2, Start, far + 50.0, 10.0)], AREA, || (DQuat::IDENTITY, 5.0)), None);
    }
}
