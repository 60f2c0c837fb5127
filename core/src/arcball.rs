//! Shoemake's arcball (Graphics Interface 1992, ERRATA point 9) and the lecture's
//! screen-as-full-rotations mapping.
//!
//! The arcball lifts the 2D pointer onto a sphere drawn around the target: a point inside the
//! ball's circle goes to the front hemisphere above it, a point outside to the rim. A drag from
//! `v0` (the press) to `v1` (now), two unit vectors read as pure quaternions, gives
//!
//! ```text
//! q = v1 v0* = (v0 · v1, v0 × v1) = [cos α, sin α n],   α = the arc angle from v0 to v1,
//! ```
//!
//! a rotation about `n = v0 × v1 / |v0 × v1|` by **twice** `α`: the lifted point moves ahead of
//! the pointer, and a drag straight across the ball (`α` = 180°) turns a full 360° (q = -1).
//! Everything is computed from the press to the current point, never summed over small steps,
//! so a drag that comes back to where it started restores the orientation it started with
//! exactly (no hysteresis), and a drag along a closed loop is path independent.
//!
//! All rotations here are in view space (x right, y up, z towards the viewer, as the lifted
//! points are); [`Drag::orientation_at`] turns them into the camera's new orientation.

use std::f64::consts::TAU;

use glam::{DQuat, DVec2, DVec3};

use crate::axis::Axis;
use crate::quat;

/// How a drag becomes a rotation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Mapping {
    /// Shoemake's arcball: `q = v1 v0*` of the two lifted points.
    #[default]
    Shoemake,
    /// The lecture's: the width and the height of the view are each a full turn.
    Screen,
}

/// An optional axis a drag is constrained to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Constraint {
    #[default]
    Free,
    /// An axis of the camera (view space: X right, Y up, Z towards the viewer).
    Camera(Axis),
    /// An axis of the body being looked at (the world axes, as seen at the press).
    Body(Axis),
}

/// The ball on screen, in pixels (top-left origin, y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ball {
    pub center: DVec2,
    pub radius: f64,
}

/// One drag, from its press to wherever the pointer is now.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drag {
    pub ball: Ball,
    pub mapping: Mapping,
    pub constraint: Constraint,
    /// The camera orientation at the press.
    pub start: DQuat,
    /// The press point, pixels.
    pub press: DVec2,
    /// The view's size in pixels (for the screen mapping).
    pub view_size: DVec2,
}

/// `v / |v|` computed after scaling by the largest component, so that neither huge nor tiny
/// vectors overflow or underflow `|v|²`; `None` for zero or non-finite `v`.
fn direction2(v: DVec2) -> Option<DVec2> {
    let k = v.abs().max_element();
    if k == 0.0 || !k.is_finite() {
        return None;
    }
    let u = v / k;
    Some(u / u.length())
}

/// A pure quaternion `(0, v)`.
fn pure(v: DVec3) -> DQuat {
    DQuat::from_xyzw(v.x, v.y, v.z, 0.0)
}

impl Ball {
    /// The ball centred in a view of `view_size` pixels, touching its shorter sides.
    #[must_use]
    pub fn fit(view_size: DVec2) -> Ball {
        Ball { center: 0.5 * view_size, radius: 0.5 * view_size.min_element() }
    }

    /// A screen point lifted onto the unit sphere, in view space (x right, y up, z towards the
    /// viewer); a point outside the ball goes to its rim.
    ///
    /// With `n = ((p.x - c.x) / r, -(p.y - c.y) / r)` (y flipped: pixels grow downwards, view y
    /// upwards): inside (`|n|² <= 1`) the point is `(n, sqrt(1 - |n|²))`, on the front of the
    /// sphere; outside it is `(n / |n|, 0)`, on the rim facing the viewer's side, the limit of the
    /// inside points in that direction, so the lift is continuous.
    ///
    /// Degenerate input gives a defined value rather than NaN: a radius that is not a positive
    /// finite number, or a non-finite `p` or centre, gives `+Z` (the ball's centre: no rotation
    /// from it). A point so far outside (or a radius so small) that `n` overflows still goes to
    /// the rim in the direction of `p - c`.
    #[must_use]
    pub fn lift(&self, p: DVec2) -> DVec3 {
        let (c, r) = (self.center, self.radius);
        let usable = r > 0.0 && r.is_finite() && p.is_finite() && c.is_finite();
        if !usable {
            return DVec3::Z;
        }
        let n = DVec2::new((p.x - c.x) / r, (c.y - p.y) / r);
        let n2 = n.length_squared();
        if n2 <= 1.0 {
            return DVec3::new(n.x, n.y, (1.0 - n2).sqrt());
        }
        // Outside: the rim. If n overflowed, its direction is that of p - c, computed halved
        // so that the difference of two finite numbers cannot overflow either.
        let d = if n.is_finite() { n } else { DVec2::new(0.5 * p.x - 0.5 * c.x, 0.5 * c.y - 0.5 * p.y) };
        direction2(d).map_or(DVec3::Z, |u| u.extend(0.0))
    }
}

impl Drag {
    /// A drag starting at `press` with the camera at orientation `start`.
    #[must_use]
    pub fn new(ball: Ball, mapping: Mapping, constraint: Constraint, start: DQuat, press: DVec2, view_size: DVec2) -> Drag {
        Drag { ball, mapping, constraint, start, press, view_size }
    }

    /// A free Shoemake drag on the ball fitted to the view ([`Ball::fit`]).
    #[must_use]
    pub fn shoemake(view_size: DVec2, start: DQuat, press: DVec2) -> Drag {
        Drag::new(Ball::fit(view_size), Mapping::Shoemake, Constraint::Free, start, press, view_size)
    }

    /// `start` normalized; a start that cannot be (zero or not finite) counts as the identity.
    fn start_unit(&self) -> DQuat {
        quat::normalize(self.start).unwrap_or(DQuat::IDENTITY)
    }

    /// The constraint axis in view space, or `None` for a free drag. A camera axis is used as
    /// it is; a body axis is the world axis seen from the camera at the press:
    /// `conj(start) a conj(start)*`, since `start` maps view space to world space.
    #[must_use]
    pub fn constraint_axis(&self) -> Option<DVec3> {
        match self.constraint {
            Constraint::Free => None,
            Constraint::Camera(axis) => Some(axis.unit()),
            Constraint::Body(axis) => {
                let a = quat::rotate(quat::conjugate(self.start_unit()), axis.unit());
                Some(a.try_normalize().unwrap_or(axis.unit()))
            }
        }
    }

    /// The press point and the current point on the ball, in view space, as the rotation uses
    /// them: lifted by [`Ball::lift`] and, for a constrained drag, projected onto the plane
    /// perpendicular to the constraint axis and renormalized (Shoemake's constrained arcball:
    /// both points then lie on the great circle around the axis, so `v0 × v1` is along it).
    ///
    /// A point (nearly) on the axis has no projection; Shoemake's choice is used for it, a fixed
    /// perpendicular `(-a.y, a.x, 0)` normalized (or `+X` when the axis is ±Z). As in Shoemake's
    /// `ConstrainToAxis` (Graphics Gems IV, `BallMath.c`), a projected point behind the ball
    /// (`z < 0`) is flipped to the front: the point on the constraint's great circle is then
    /// the one the user sees under the pointer, the arc drawn runs over the front of the ball
    /// and α is the arc the pointer made (at most 90° from the press across the rim, not 130°).
    /// When the current point crosses to the back, the flip negates `q = v1 v0*`: the same
    /// rotation (ERRATA point 10), and the quaternion shown moves to its antipode on S³, which
    /// is what Shoemake's arcball does.
    ///
    /// For [`Mapping::Screen`] these points are only informative (that mapping does not use the
    /// ball).
    #[must_use]
    pub fn arc_points(&self, p: DVec2) -> (DVec3, DVec3) {
        let (v0, v1) = (self.ball.lift(self.press), self.ball.lift(p));
        match self.constraint_axis() {
            None => (v0, v1),
            Some(a) => (constrain(v0, a), constrain(v1, a)),
        }
    }

    /// The rotation of the scene in view space from the press to `p`.
    ///
    /// [`Mapping::Shoemake`]: `q = v1 v0*` with `(v0, v1) =` [`Drag::arc_points`], a rotation
    /// about `v0 × v1` by twice the arc between them (about the constraint axis exactly, for a
    /// constrained drag). Returning to the press point gives exactly the identity.
    ///
    /// [`Mapping::Screen`], the lecture's "width and height of the view screen as full
    /// rotations": with the offset `(dx, dy)` in pixels from the press (y down), a yaw by
    /// `2π dx / width` about view +Y, then a pitch by `2π dy / height` about view +X, both view
    /// axes (fixed): `q = pitch · yaw`. The signs match Shoemake's: dragging right turns the
    /// front of the scene to the right (+Y for `dx > 0`), dragging down turns it down (+X for
    /// `dy > 0`, pixels growing downwards), so a small drag from the centre of the ball gives
    /// (to first order) the same axis either way. A drag across the whole width is a full turn,
    /// `q = -1`, as across the whole ball. A constrained screen drag turns about the constraint
    /// axis `a` only, by the component of the free rotation vector along it:
    /// `2π (dy / height · a.x + dx / width · a.y)` (a straight drag has no twist about the view
    /// Z axis, so `Camera(Z)` gives no rotation with this mapping). A view size component that
    /// is not a positive finite number contributes no rotation.
    #[must_use]
    pub fn scene_rotation(&self, p: DVec2) -> DQuat {
        match self.mapping {
            Mapping::Shoemake => {
                let (v0, v1) = self.arc_points(p);
                if v0 == v1 {
                    return DQuat::IDENTITY;
                }
                let q = quat::hamilton(pure(v1), quat::conjugate(pure(v0)));
                quat::normalize(q).unwrap_or(DQuat::IDENTITY)
            }
            Mapping::Screen => {
                let turns = |offset: f64, size: f64| {
                    if !(size > 0.0 && size.is_finite()) {
                        return 0.0;
                    }
                    let angle = TAU * (offset / size);
                    if angle.is_finite() { angle } else { 0.0 }
                };
                // Halved differences cannot overflow; doubling back is exact when it does not.
                let d = DVec2::new(0.5 * p.x - 0.5 * self.press.x, 0.5 * p.y - 0.5 * self.press.y);
                let (yaw, pitch) = (turns(d.x, 0.5 * self.view_size.x), turns(d.y, 0.5 * self.view_size.y));
                let q = match self.constraint_axis() {
                    None => {
                        let yaw = quat::from_axis_angle(DVec3::Y, yaw).unwrap_or(DQuat::IDENTITY);
                        let pitch = quat::from_axis_angle(DVec3::X, pitch).unwrap_or(DQuat::IDENTITY);
                        quat::compose_world(yaw, pitch)
                    }
                    Some(a) => {
                        let angle = pitch * a.x + yaw * a.y;
                        quat::from_axis_angle(a, if angle.is_finite() { angle } else { 0.0 }).unwrap_or(DQuat::IDENTITY)
                    }
                };
                quat::normalize(q).unwrap_or(DQuat::IDENTITY)
            }
        }
    }

    /// The camera orientation with the pointer at `p`: `start · conj(d)`, with `d` the
    /// [`Drag::scene_rotation`].
    ///
    /// Why the inverse, on the right: dragging should feel like grabbing the scene (the point
    /// under the cursor follows it), so the scene turns by `d` in view space about the target
    /// and the camera turns the other way. The camera orbits the target, `eye = target + q (0, 0,
    /// dist)`, and a world point `p_w` is seen in camera space at
    /// `p_c = q⁻¹ (p_w - eye) = q⁻¹ (p_w - target) - (0, 0, dist)`. For its part relative to the
    /// target, `r_c = q⁻¹ (p_w - target)`, to become `d r_c` for every point, the new `q'` needs
    /// `q'⁻¹ = d q⁻¹`, i.e. `q' = q d⁻¹ = start · conj(d)`: the inverse rotation composed in
    /// the camera's local frame (`quat::compose_local`). The target stays where it is on
    /// screen, the eye moves on its orbit.
    ///
    /// Back at the press point `d` is exactly the identity, so the result is exactly `start`
    /// (normalized: a no-op for a unit `start`; a zero or non-finite `start` counts as the
    /// identity). The result is unit and never NaN for finite input.
    #[must_use]
    pub fn orientation_at(&self, p: DVec2) -> DQuat {
        let start = self.start_unit();
        let d = self.scene_rotation(p);
        if d == DQuat::IDENTITY {
            return start;
        }
        let q = quat::compose_local(start, quat::conjugate(d));
        quat::normalize(q).unwrap_or(start)
    }
}

/// `v` projected onto the plane perpendicular to the unit `axis`, renormalized; for `v`
/// (nearly) along the axis, Shoemake's fixed perpendicular.
fn constrain(v: DVec3, axis: DVec3) -> DVec3 {
    let on_plane = v - axis * v.dot(axis);
    let len = on_plane.length();
    if len > 1e-9 && len.is_finite() {
        // Shoemake's flip: the front of the two points of the great circle under the pointer.
        let front = if on_plane.z < 0.0 { -on_plane } else { on_plane };
        return front / len;
    }
    DVec3::new(-axis.y, axis.x, 0.0).try_normalize().unwrap_or(DVec3::X)
}

crate::words::words!(Mapping { Mapping::Shoemake => "shoemake", Mapping::Screen => "screen" });

crate::words::words!(Constraint {
    Constraint::Free => "free",
    Constraint::Camera(Axis::X) => "camera-x",
    Constraint::Camera(Axis::Y) => "camera-y",
    Constraint::Camera(Axis::Z) => "camera-z",
    Constraint::Body(Axis::X) => "body-x",
    Constraint::Body(Axis::Y) => "body-y",
    Constraint::Body(Axis::Z) => "body-z",
});

/// How drags turn the camera.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct ArcballSettings {
    pub mapping: Mapping,
    pub constraint: Constraint,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::Pose;
    use crate::test_util::{arb_dir, arb_quat, arb_unit_quat, assert_close};
    use proptest::prelude::*;
    use std::f64::consts::PI;

    const SIZE: DVec2 = DVec2::new(800.0, 600.0);

    fn ball() -> Ball {
        Ball::fit(SIZE) // centre (400, 300), radius 300
    }

    fn drag(mapping: Mapping, constraint: Constraint, start: DQuat, press: DVec2) -> Drag {
        Drag::new(ball(), mapping, constraint, start, press, SIZE)
    }

    fn wxyz(q: DQuat) -> [f64; 4] {
        quat::to_wxyz(q)
    }

    #[test]
    fn lift_examples() {
        let b = ball();
        assert_eq!(b.lift(b.center), DVec3::Z);
        assert_eq!(b.lift(DVec2::new(700.0, 300.0)), DVec3::new(1.0, 0.0, 0.0));
        assert_eq!(b.lift(DVec2::new(400.0, 0.0)), DVec3::new(0.0, 1.0, 0.0)); // up on screen = +y
        assert_eq!(b.lift(DVec2::new(400.0, 1000.0)), DVec3::new(0.0, -1.0, 0.0)); // outside: rim
        let v = b.lift(DVec2::new(550.0, 300.0));
        assert_close(v.to_array(), [0.5, 0.0, 0.75f64.sqrt()], 1e-16);
        // Degenerate balls and points: +Z, no NaN.
        for r in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert_eq!(Ball { center: b.center, radius: r }.lift(DVec2::ZERO), DVec3::Z);
        }
        assert_eq!(b.lift(DVec2::new(f64::NAN, 0.0)), DVec3::Z);
        // Overflowing offsets still go to the rim in the right direction.
        let tiny = Ball { center: DVec2::new(-f64::MAX, 0.0), radius: 1e-300 };
        assert_eq!(tiny.lift(DVec2::new(f64::MAX, 0.0)), DVec3::X);
    }

    #[test]
    fn drag_across_the_ball_is_a_full_turn() {
        let d = drag(Mapping::Shoemake, Constraint::Free, DQuat::IDENTITY, DVec2::new(100.0, 300.0));
        let q = d.scene_rotation(DVec2::new(700.0, 300.0));
        assert_eq!(wxyz(q), [-1.0, 0.0, 0.0, 0.0]);
        // Halfway: from the rim to the centre is a 180° turn about +Y.
        let half = d.scene_rotation(DVec2::new(400.0, 300.0));
        assert_close(wxyz(half), [0.0, 0.0, 1.0, 0.0], 1e-16);
        // The screen mapping: the whole width is a full turn too.
        let s = drag(Mapping::Screen, Constraint::Free, DQuat::IDENTITY, DVec2::new(0.0, 300.0));
        assert_close(wxyz(s.scene_rotation(DVec2::new(800.0, 300.0))), [-1.0, 0.0, 0.0, 0.0], 1e-15);
        let s = drag(Mapping::Screen, Constraint::Free, DQuat::IDENTITY, DVec2::new(0.0, 0.0));
        assert_close(wxyz(s.scene_rotation(DVec2::new(0.0, 600.0))), [-1.0, 0.0, 0.0, 0.0], 1e-15);
        // Half the height: 180° about view X.
        assert_close(wxyz(s.scene_rotation(DVec2::new(0.0, 300.0))), [0.0, 1.0, 0.0, 0.0], 1e-15);
    }

    #[test]
    fn twice_the_arc_angle() {
        // From the centre to a point lifted at arc α from +Z: rotation by 2α about +Y.
        let d = drag(Mapping::Shoemake, Constraint::Free, DQuat::IDENTITY, ball().center);
        for a in [1.0, 50.0, 150.0, 299.0] {
            let alpha = (a / 300.0f64).asin();
            let q = d.scene_rotation(DVec2::new(400.0 + a, 300.0));
            assert_close(wxyz(q), wxyz(quat::from_axis_angle(DVec3::Y, 2.0 * alpha).unwrap()), 1e-15);
        }
    }

    #[test]
    fn horizontal_drag_turns_the_camera_about_its_vertical() {
        let target = DVec3::new(1.0, -2.0, 0.5);
        let dist = 5.0;
        for start in [DQuat::IDENTITY, quat::from_axis_angle(DVec3::new(1.0, 2.0, -0.5), 1.1).unwrap()] {
            let start = quat::normalize(start).unwrap();
            for mapping in [Mapping::Shoemake, Mapping::Screen] {
                let d = drag(mapping, Constraint::Free, start, ball().center);
                let a = 120.0;
                let q = d.orientation_at(DVec2::new(400.0 + a, 300.0));
                let want_angle = match mapping {
                    Mapping::Shoemake => 2.0 * (a / 300.0f64).asin(),
                    Mapping::Screen => TAU * a / 800.0,
                };
                // The camera turned about its own vertical axis by -want (the scene by +want).
                let turn = quat::hamilton(quat::conjugate(start), q); // local-frame turn
                assert_close(wxyz(turn), wxyz(quat::from_axis_angle(DVec3::Y, -want_angle).unwrap()), 1e-14);
                assert!((quat::angle_between(start, q) - want_angle).abs() < 1e-12);
                // The scene point in front of the target (towards the camera) moves right.
                let front = target + quat::rotate(start, DVec3::new(0.0, 0.0, 1.0));
                let before = Pose::orbit(target, start, dist).view() * front.extend(1.0);
                let after = Pose::orbit(target, q, dist).view() * front.extend(1.0);
                assert_close([before.x, before.y], [0.0, 0.0], 1e-12);
                assert!(after.x > 0.0);
                assert_close([after.x, after.y], [want_angle.sin(), 0.0], 1e-12);
                // The target stays in the centre of the view.
                let t = Pose::orbit(target, q, dist).view() * target.extend(1.0);
                assert_close([t.x, t.y, t.z], [0.0, 0.0, -dist], 1e-12);
            }
        }
    }

    #[test]
    fn vertical_drag_has_the_same_sense_in_both_mappings() {
        // Dragging down turns the front of the scene down: +X in view space for both.
        for mapping in [Mapping::Shoemake, Mapping::Screen] {
            let d = drag(mapping, Constraint::Free, DQuat::IDENTITY, ball().center);
            let q = d.scene_rotation(DVec2::new(400.0, 330.0));
            let (axis, angle) = quat::to_axis_angle(q);
            assert!(angle > 0.0 && angle < PI);
            assert_close(axis.to_array(), [1.0, 0.0, 0.0], 1e-15);
            assert!(quat::rotate(q, DVec3::Z).y < 0.0);
        }
        // And a diagonal drag in the screen mapping: yaw then pitch, both about view axes.
        let d = drag(Mapping::Screen, Constraint::Free, DQuat::IDENTITY, DVec2::new(10.0, 20.0));
        let q = d.scene_rotation(DVec2::new(210.0, 170.0));
        let yaw = quat::from_axis_angle(DVec3::Y, TAU * 200.0 / 800.0).unwrap();
        let pitch = quat::from_axis_angle(DVec3::X, TAU * 150.0 / 600.0).unwrap();
        assert_close(wxyz(q), wxyz(quat::hamilton(pitch, yaw)), 1e-15);
    }

    #[test]
    fn constrained_drags_turn_about_the_axis() {
        let start = quat::normalize(quat::from_axis_angle(DVec3::new(0.3, 1.0, 0.2), 0.8).unwrap()).unwrap();
        let press = DVec2::new(350.0, 260.0);
        for mapping in [Mapping::Shoemake, Mapping::Screen] {
            for axis in Axis::ALL {
                for constraint in [Constraint::Camera(axis), Constraint::Body(axis)] {
                    let d = drag(mapping, constraint, start, press);
                    let a = d.constraint_axis().unwrap();
                    for p in [DVec2::new(500.0, 200.0), DVec2::new(100.0, 590.0), DVec2::new(399.0, 301.0)] {
                        let q = d.scene_rotation(p);
                        // The axis is fixed by the rotation: it turns about exactly that axis.
                        assert_close(quat::rotate(q, a).to_array(), a.to_array(), 1e-14);
                        let q_cam = d.orientation_at(p);
                        if let Constraint::Body(axis) = constraint {
                            // A body axis stays put in the world: the camera orbits about it.
                            let turn = quat::hamilton(q_cam, quat::conjugate(start)); // world-frame
                            assert_close(quat::rotate(turn, axis.unit()).to_array(), axis.unit().to_array(), 1e-14);
                        }
                    }
                    assert_eq!(d.orientation_at(press), start);
                }
            }
        }
        // A Body(Y) drag is a turntable about world Y: the height (world y) of each camera axis
        // is unchanged, so a level horizon stays level.
        let d = drag(Mapping::Shoemake, Constraint::Body(Axis::Y), start, press);
        let q = d.orientation_at(DVec2::new(600.0, 100.0));
        assert!(quat::angle_between(q, start) > 0.1);
        for v in [DVec3::X, DVec3::Y, DVec3::Z] {
            assert!((quat::rotate(start, v).y - quat::rotate(q, v).y).abs() < 1e-14);
        }
    }

    #[test]
    fn a_constrained_point_behind_the_ball_is_flipped_to_the_front() {
        // Issue 9's example: the camera turned 60° about Y, constrained to the body's X axis,
        // pressed at (0.9, 0) on the unit ball and dragged to (0, 0.5). The press lifts to
        // (0.9, 0, 0.436), whose projection on the great circle about the body X axis
        // (0.5, 0, 0.866 in view space) lies behind the ball: Shoemake flips it to the front.
        let q0 = quat::normalize(quat::from_wxyz([0.8660254037844387, 0.0, 0.5, 0.0])).unwrap();
        let unit = Ball { center: DVec2::ZERO, radius: 1.0 };
        let at = |x: f64, y: f64| DVec2::new(x, -y); // ball y up, pixels y down
        let d = Drag::new(unit, Mapping::Shoemake, Constraint::Body(Axis::X), q0, at(0.9, 0.0), DVec2::new(2.0, 2.0));
        let (v0, v1) = d.arc_points(at(0.0, 0.5));
        assert_close(v0.to_array(), [-0.8660254037844386, 0.0, 0.5], 1e-12);
        assert!(v0.z >= 0.0 && v1.z >= 0.0, "{v0} {v1}");
        let arc = v0.dot(v1).clamp(-1.0, 1.0).acos().to_degrees();
        let (_, angle) = quat::to_axis_angle(d.scene_rotation(at(0.0, 0.5)));
        assert!((arc - 49.1).abs() < 0.05, "arc {arc}");
        assert!((angle.to_degrees() - 98.2).abs() < 0.1, "rotation {}", angle.to_degrees());
    }

    #[test]
    fn constraint_with_the_press_on_the_axis() {
        // Camera(Z) constrains to the screen plane; the ball centre lies on Z: fixed perpendicular.
        let d = drag(Mapping::Shoemake, Constraint::Camera(Axis::Z), DQuat::IDENTITY, ball().center);
        let (v0, v1) = d.arc_points(DVec2::new(400.0, 100.0));
        assert_eq!(v0, DVec3::X);
        assert_close(v1.to_array(), [0.0, 1.0, 0.0], 1e-15);
        // A twist by twice 90°: 180° about view Z.
        assert_close(wxyz(d.scene_rotation(DVec2::new(400.0, 100.0))), [0.0, 0.0, 0.0, 1.0], 1e-15);
        assert_eq!(constrain(DVec3::X, DVec3::X), DVec3::new(0.0, 1.0, 0.0));
    }

    #[test]
    fn arc_points_are_the_lifted_points() {
        let d = drag(Mapping::Shoemake, Constraint::Free, DQuat::IDENTITY, DVec2::new(300.0, 250.0));
        let p = DVec2::new(480.0, 390.0);
        assert_eq!(d.arc_points(p), (ball().lift(d.press), ball().lift(p)));
        let (v0, v1) = d.arc_points(p);
        // q = v1 v0*, in the dot/cross form.
        let q = d.scene_rotation(p);
        let c = v0.cross(v1);
        assert_close(wxyz(q), [v0.dot(v1), c.x, c.y, c.z], 1e-15);
    }

    #[test]
    fn shoemake_convenience() {
        let d = Drag::shoemake(SIZE, DQuat::IDENTITY, DVec2::new(1.0, 2.0));
        assert_eq!(d.ball, Ball { center: DVec2::new(400.0, 300.0), radius: 300.0 });
        assert_eq!((d.mapping, d.constraint, d.view_size), (Mapping::Shoemake, Constraint::Free, SIZE));
        // A degenerate start counts as the identity.
        let z = Drag { start: DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), ..d };
        assert_eq!(z.orientation_at(d.press), DQuat::IDENTITY);
    }

    fn any_finite() -> impl Strategy<Value = f64> {
        prop_oneof![
            -2000.0..2000.0f64,
            prop::num::f64::POSITIVE | prop::num::f64::NEGATIVE | prop::num::f64::NORMAL | prop::num::f64::SUBNORMAL | prop::num::f64::ZERO,
        ]
    }

    fn arb_point() -> impl Strategy<Value = DVec2> {
        (-200.0..1000.0f64, -200.0..800.0f64).prop_map(|(x, y)| DVec2::new(x, y))
    }

    fn arb_constraint() -> impl Strategy<Value = Constraint> {
        (0..7usize).prop_map(|i| match i {
            0 => Constraint::Free,
            1..=3 => Constraint::Camera(Axis::ALL[i - 1]),
            _ => Constraint::Body(Axis::ALL[i - 4]),
        })
    }

    fn arb_mapping() -> impl Strategy<Value = Mapping> {
        prop_oneof![Just(Mapping::Shoemake), Just(Mapping::Screen)]
    }

    proptest! {
        #[test]
        fn lift_is_on_the_front_unit_hemisphere(p in arb_point()) {
            let v = ball().lift(p);
            prop_assert!((v.length() - 1.0).abs() < 1e-15);
            prop_assert!(v.z >= 0.0);
        }

        #[test]
        fn closed_loops_return_to_start(
            start in arb_unit_quat(), press in arb_point(),
            path in prop::collection::vec(arb_point(), 1..8),
            mapping in arb_mapping(), constraint in arb_constraint(),
        ) {
            let d = drag(mapping, constraint, start, press);
            for p in path {
                let q = d.orientation_at(p);
                prop_assert!((quat::length(q) - 1.0).abs() < 1e-12);
            }
            prop_assert_eq!(d.scene_rotation(press), DQuat::IDENTITY);
            prop_assert_eq!(d.orientation_at(press), start);
        }

        #[test]
        fn shoemake_rotation_is_twice_the_arc(start in arb_unit_quat(), press in arb_point(), p in arb_point()) {
            let d = drag(Mapping::Shoemake, Constraint::Free, start, press);
            let (v0, v1) = d.arc_points(p);
            let q = d.scene_rotation(p);
            let arc = v0.dot(v1).clamp(-1.0, 1.0).acos();
            let (_, angle) = quat::to_axis_angle(q);
            prop_assert!((angle - 2.0 * arc).abs() < 1e-7);
            // It takes v0 along the great circle through v1, past v1 by the same arc again.
            let moved = quat::rotate(q, v0);
            prop_assert!((moved.dot(v1) - v0.dot(v1)).abs() < 1e-12);
            prop_assert!((moved.dot(v0) - (2.0 * arc).cos()).abs() < 1e-12);
        }

        #[test]
        fn constrained_points_stay_on_the_front_hemisphere(
            start in arb_unit_quat(), press in arb_point(), p in arb_point(), constraint in arb_constraint(),
        ) {
            let d = drag(Mapping::Shoemake, constraint, start, press);
            let (v0, v1) = d.arc_points(p);
            prop_assert!(v0.z >= 0.0 && v1.z >= 0.0, "{:?}: {} {}", constraint, v0, v1);
            prop_assert!((v0.length() - 1.0).abs() < 1e-12 && (v1.length() - 1.0).abs() < 1e-12);
        }

        #[test]
        fn constrained_is_about_the_axis(
            start in arb_unit_quat(), press in arb_point(), p in arb_point(),
            mapping in arb_mapping(), constraint in arb_constraint(),
        ) {
            let d = drag(mapping, constraint, start, press);
            if let Some(a) = d.constraint_axis() {
                let q = d.scene_rotation(p);
                assert_close(quat::rotate(q, a).to_array(), a.to_array(), 1e-13);
            }
        }

        #[test]
        fn body_axis_is_the_world_axis_in_view_space(start in arb_unit_quat(), axis in 0..3usize) {
            let axis = Axis::ALL[axis];
            let d = drag(Mapping::Shoemake, Constraint::Body(axis), start, DVec2::ZERO);
            let a = d.constraint_axis().unwrap();
            // Seen from the camera: back to world by start gives the world axis.
            assert_close(quat::rotate(start, a).to_array(), axis.unit().to_array(), 1e-14);
        }

        #[test]
        fn no_nan_for_finite_input(
            cx in any_finite(), cy in any_finite(), r in any_finite(),
            px in any_finite(), py in any_finite(), qx in any_finite(), qy in any_finite(),
            w in any_finite(), h in any_finite(), start in arb_quat(),
            mapping in arb_mapping(), constraint in arb_constraint(),
        ) {
            let d = Drag::new(
                Ball { center: DVec2::new(cx, cy), radius: r },
                mapping, constraint, start, DVec2::new(px, py), DVec2::new(w, h),
            );
            let p = DVec2::new(qx, qy);
            let v = d.ball.lift(p);
            prop_assert!(v.is_finite() && (v.length() - 1.0).abs() < 1e-15, "{:?}", v);
            let (v0, v1) = d.arc_points(p);
            prop_assert!(v0.is_finite() && v1.is_finite());
            let q = d.orientation_at(p);
            prop_assert!(quat::is_finite(q) && (quat::length(q) - 1.0).abs() < 1e-12, "{:?}", q);
            prop_assert!(quat::is_finite(d.scene_rotation(p)));
        }

        #[test]
        fn small_drags_agree_between_mappings(dir in arb_dir()) {
            // From the ball centre both turn, to first order, about (dy, dx, 0) (view space,
            // pixel offsets): the same sense. Compare the axes (the speeds differ).
            let off = DVec2::new(dir.x, dir.y) * 1e-3;
            prop_assume!(off.length() > 1e-5);
            let p = ball().center + off;
            let a = quat::to_axis_angle(drag(Mapping::Shoemake, Constraint::Free, DQuat::IDENTITY, ball().center).scene_rotation(p)).0;
            // Square view so that the screen mapping is isotropic.
            let sq = Drag::new(ball(), Mapping::Screen, Constraint::Free, DQuat::IDENTITY, ball().center, DVec2::splat(600.0));
            let b = quat::to_axis_angle(sq.scene_rotation(p)).0;
            prop_assert!(a.dot(b) > 1.0 - 1e-6, "{} vs {}", a, b);
        }
    }
}
