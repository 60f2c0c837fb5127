//! An arcball drag held in the state: the press point `p0` and the current point `p1`, in
//! ball coordinates (the ball's centre 0, its radius 1, x right, y up).
//!
//! With them the camera's orientation is the model's `q0` followed by the drag, computed by
//! the same [`arcball::Drag`] the page uses for its pixel drags: the ball is the unit ball
//! (centre 0, radius 1) and a ball point `(x, y)` is the "pixel" `(x, -y)` (pixels grow
//! downwards). So a drag in progress is a state like any other: the URL shows it, the CLI
//! renders it, and the page and `hypercam inspect` agree on its orientation to the digit.
//!
//! The lecture's screen mapping needs the size of the screen. Here the screen is the square
//! around the ball, 2 × 2 ball units: a drag across the ball's width or height is a full
//! turn, as it is for Shoemake's mapping, and the state does not depend on the page's shape.

use glam::{DQuat, DVec2, DVec3};

use crate::arcball::ArcballSettings;
use crate::arcball::{self, Ball};

/// The largest |coordinate| of `p0` and `p1`, in ball radii: beyond the rim is allowed (it
/// lifts to the rim; the screen mapping turns on), up to this.
pub const LIMIT: f64 = 100.0;

/// The unit ball: centre 0, radius 1.
pub const UNIT_BALL: Ball = Ball { center: DVec2::ZERO, radius: 1.0 };
/// The screen of the screen mapping: the square around the unit ball.
pub const SCREEN: DVec2 = DVec2::new(2.0, 2.0);

/// The press point and the current point of a drag, ball coordinates (y up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BallDrag {
    pub p0: DVec2,
    pub p1: DVec2,
}

/// A ball point as the arcball's "pixel" (y down) on the unit ball.
fn pixel(p: DVec2) -> DVec2 {
    DVec2::new(p.x, -p.y)
}

impl BallDrag {
    /// The arcball drag from `p0` of the camera at `q0` with `settings`.
    #[must_use]
    pub fn drag(&self, q0: DQuat, settings: ArcballSettings) -> arcball::Drag {
        arcball::Drag::new(UNIT_BALL, settings.mapping, settings.constraint, q0, pixel(self.p0), SCREEN)
    }

    /// The camera's orientation with the pointer at `p1`: [`arcball::Drag::orientation_at`].
    #[must_use]
    pub fn orientation(&self, q0: DQuat, settings: ArcballSettings) -> DQuat {
        self.drag(q0, settings).orientation_at(pixel(self.p1))
    }

    /// The rotation of the scene in view space ([`arcball::Drag::scene_rotation`]).
    #[must_use]
    pub fn scene_rotation(&self, q0: DQuat, settings: ArcballSettings) -> DQuat {
        self.drag(q0, settings).scene_rotation(pixel(self.p1))
    }

    /// `p0` and `p1` lifted onto the ball as the rotation uses them
    /// ([`arcball::Drag::arc_points`]: projected onto the constraint's great circle when
    /// constrained), view space.
    #[must_use]
    pub fn arc_points(&self, q0: DQuat, settings: ArcballSettings) -> (DVec3, DVec3) {
        self.drag(q0, settings).arc_points(pixel(self.p1))
    }

    /// A point of the page in ball coordinates, for a ball of `center` and `radius` in pixels
    /// (y down); scaled back towards the centre, direction kept, so that no coordinate
    /// exceeds [`LIMIT`] (such a point lifts to the same rim point). `None` for a degenerate
    /// ball or a non-finite point.
    #[must_use]
    pub fn ball_point(ball: Ball, p: DVec2) -> Option<DVec2> {
        if !(ball.radius > 0.0 && ball.radius.is_finite() && p.is_finite() && ball.center.is_finite()) {
            return None;
        }
        let v = DVec2::new((p.x - ball.center.x) / ball.radius, (ball.center.y - p.y) / ball.radius);
        let m = v.abs().max_element();
        if !m.is_finite() {
            return None;
        }
        Some(if m > LIMIT { v * (LIMIT / m) } else { v })
    }
}

/// The arc angle between two unit vectors, radians: `atan2(|a × b|, a · b)`, exact near 0
/// and π where `acos` of the dot product loses half of the digits.
#[must_use]
pub fn arc_angle(a: DVec3, b: DVec3) -> f64 {
    a.cross(b).length().atan2(a.dot(b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arcball::{Constraint, Mapping};
    use crate::axis::Axis;
    use crate::quat;
    use crate::test_util::arb_unit_quat;
    use proptest::prelude::*;

    fn settings(mapping: Mapping, constraint: Constraint) -> ArcballSettings {
        ArcballSettings { mapping, constraint }
    }

    #[test]
    fn the_state_drag_is_the_pixel_drag() {
        // A 600 x 400 px view: the ball of radius 200 at (300, 200). A pixel drag and the same
        // drag in ball coordinates turn the camera the same way.
        let size = DVec2::new(600.0, 400.0);
        let ball = Ball::fit(size);
        let q0 = quat::normalize(quat::from_wxyz([0.9, 0.1, 0.3, 0.2])).unwrap();
        let (a, b) = (DVec2::new(350.0, 150.0), DVec2::new(420.0, 260.0));
        let pixels = arcball::Drag::new(ball, Mapping::Shoemake, Constraint::Free, q0, a, size).orientation_at(b);
        let d = BallDrag { p0: BallDrag::ball_point(ball, a).unwrap(), p1: BallDrag::ball_point(ball, b).unwrap() };
        assert_eq!(d.p0, DVec2::new(0.25, 0.25));
        let q = d.orientation(q0, ArcballSettings::default());
        assert!(quat::angle_between(q, pixels) < 1e-14);
    }

    #[test]
    fn twice_the_arc() {
        let d = BallDrag { p0: DVec2::new(0.0, 0.0), p1: DVec2::new(0.5, 0.0) };
        let s = ArcballSettings::default();
        let (v0, v1) = d.arc_points(DQuat::IDENTITY, s);
        let arc = arc_angle(v0, v1);
        assert!((arc - 0.5f64.asin()).abs() < 1e-15);
        let (axis, angle) = quat::to_axis_angle(d.scene_rotation(DQuat::IDENTITY, s));
        assert!((angle - 2.0 * arc).abs() < 1e-15);
        assert!((axis - DVec3::Y).length() < 1e-15, "dragging right turns about view +Y");
        // Across the whole ball: a full turn, the camera back where it was.
        let across = BallDrag { p0: DVec2::new(-1.0, 0.0), p1: DVec2::new(1.0, 0.0) };
        assert_eq!(quat::to_wxyz(across.scene_rotation(DQuat::IDENTITY, s)), [-1.0, 0.0, 0.0, 0.0]);
        // The screen mapping: the square's width is a full turn too.
        let screen = settings(Mapping::Screen, Constraint::Free);
        let q = across.scene_rotation(DQuat::IDENTITY, screen);
        assert!((quat::to_wxyz(q)[0] + 1.0).abs() < 1e-15);
    }

    #[test]
    fn far_points_are_scaled_to_the_limit() {
        let ball = Ball { center: DVec2::new(100.0, 100.0), radius: 1.0 };
        let p = BallDrag::ball_point(ball, DVec2::new(1100.0, 350.0)).unwrap();
        assert_eq!(p, DVec2::new(100.0, -25.0));
        assert_eq!(BallDrag::ball_point(Ball { radius: 0.0, ..ball }, DVec2::ZERO), None);
        assert_eq!(BallDrag::ball_point(ball, DVec2::new(f64::NAN, 0.0)), None);
    }

    proptest! {
        #[test]
        fn back_at_the_press_point_is_the_start(
            q0 in arb_unit_quat(), x in -3.0..3.0f64, y in -3.0..3.0f64,
            screen in any::<bool>(), c in 0..7usize,
        ) {
            let constraint = [Constraint::Free, Constraint::Camera(Axis::X), Constraint::Camera(Axis::Y), Constraint::Camera(Axis::Z),
                Constraint::Body(Axis::X), Constraint::Body(Axis::Y), Constraint::Body(Axis::Z)][c];
            let s = settings(if screen { Mapping::Screen } else { Mapping::Shoemake }, constraint);
            let p = DVec2::new(x, y);
            prop_assert_eq!(BallDrag { p0: p, p1: p }.orientation(q0, s), q0);
        }

        #[test]
        fn shoemake_turns_by_twice_the_arc(q0 in arb_unit_quat(), a in proptest::array::uniform4(-1.5..1.5f64)) {
            let d = BallDrag { p0: DVec2::new(a[0], a[1]), p1: DVec2::new(a[2], a[3]) };
            let s = ArcballSettings::default();
            let (v0, v1) = d.arc_points(q0, s);
            let (_, angle) = quat::to_axis_angle(d.scene_rotation(q0, s));
            prop_assert!((angle - 2.0 * arc_angle(v0, v1)).abs() < 1e-12);
            let q = d.orientation(q0, s);
            prop_assert!(quat::is_finite(q) && (quat::length(q) - 1.0).abs() < 1e-12);
        }
    }
}
