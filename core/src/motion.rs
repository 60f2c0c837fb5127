//! The lessons' motions: a parameter of the state that turns the camera on top of its rotation
//! model, so that every frame of an animation is a state string (a URL, a golden, a CLI
//! picture). The web app's player only advances the parameter; the maths is here.
//!
//! - `turn` (degrees in [0, 720], lesson `doublecover`): the camera is turned about the world's
//!   vertical axis, `q(turn) = rot(Y, turn) · q₀`, so it orbits the target once per 360°. On S³
//!   the point moves along a great circle by half the turn: 360° takes q₀ to −q₀ and 720° brings
//!   it back. The half angle's sine and cosine are exact at multiples of 90°, so `turn=360`
//!   gives exactly `−q₀` and `turn=720` exactly `q₀`.
//! - `replay` (s in [0, 1], lesson `euler`): the camera is turned about the axis the Euler
//!   angles cannot turn it about at gimbal lock ([`replay_axis`]) by [`replay_angle`]`(s)`,
//!   out and back, with the quaternion product: the camera moves smoothly while the Euler
//!   angles read off it must jump.

use glam::{DQuat, DVec3};

use crate::euler::Euler;
use crate::quat;

/// The largest `turn`, degrees: two full turns bring q back to itself.
pub const MAX_TURN: f64 = 720.0;
/// The largest angle of the replay's turn about the lost axis, degrees (reached at s = 1/2).
pub const REPLAY_AMPLITUDE: f64 = 60.0;

/// `(sin, cos)` of an angle in degrees, exact at every multiple of 90° (the angle is reduced to
/// `[-45°, 45°]` first and the quadrant applied by swapping and negating, which is exact), so
/// that a half-turn gives exactly −1 rather than `cos(π) ± rounding`. Zeros come out as +0.
#[must_use]
pub fn sin_cos_deg(deg: f64) -> (f64, f64) {
    if !deg.is_finite() {
        return (0.0, 1.0);
    }
    let k = (deg / 90.0).round();
    let (s, c) = (deg - 90.0 * k).to_radians().sin_cos();
    let (s, c) = match (k % 4.0 + 4.0) % 4.0 {
        0.0 => (s, c),
        1.0 => (c, -s),
        2.0 => (-s, -c),
        _ => (-c, s),
    };
    (s + 0.0, c + 0.0)
}

/// The rotation by `deg` degrees about a unit `axis`: `[cos(deg/2), sin(deg/2) axis]`, with the
/// half angle's sine and cosine from [`sin_cos_deg`].
#[must_use]
pub fn rotation_deg(axis: DVec3, deg: f64) -> DQuat {
    let (s, c) = sin_cos_deg(0.5 * deg);
    let v = axis * s;
    DQuat::from_xyzw(v.x + 0.0, v.y + 0.0, v.z + 0.0, c)
}

/// The camera turned by `turn_deg` about the world's vertical axis: `rot(Y, turn) · q₀` (the
/// world-frame composition, ERRATA point 8, so the camera orbits the target).
#[must_use]
pub fn turned(q0: DQuat, turn_deg: f64) -> DQuat {
    quat::compose_world(q0, rotation_deg(DVec3::Y, turn_deg))
}

/// The world axis that the three Euler angles cannot turn the camera about at gimbal lock: the
/// normal of the plane of the Jacobian's first two columns (`e1` and `R1 e2`, always
/// perpendicular for Tait-Bryan angles). At lock the third column lies on the first, so this
/// normal is perpendicular to everything the angles can do; away from lock the third column
/// has a component along it, and it is just one more axis the angles can reach.
#[must_use]
pub fn replay_axis(e: &Euler) -> DVec3 {
    let j = e.jacobian();
    // Unit and perpendicular columns: the cross product is a unit vector (normalized against rounding).
    j.x_axis.cross(j.y_axis).normalize_or(DVec3::Z)
}

/// The replay's angle at `s` in degrees: `A · sin(180° · s)`, from 0 out to the amplitude at
/// s = 1/2 and exactly back to 0 at s = 1.
#[must_use]
pub fn replay_angle(s: f64) -> f64 {
    REPLAY_AMPLITUDE * sin_cos_deg(180.0 * s).0
}

/// The replay's orientation: `rot(axis, angle(s)) · q₀`, the Euler orientation `e` turned in the
/// world frame about [`replay_axis`].
#[must_use]
pub fn replayed(e: &Euler, s: f64) -> DQuat {
    quat::compose_world(e.to_quat(), rotation_deg(replay_axis(e), replay_angle(s)))
}

/// The world axis lost at gimbal lock ([`motion::replay_axis`]), `None` with 3 dof.
#[must_use]
pub fn lost_axis(e: &Euler) -> Option<glam::DVec3> {
    (e.dof() < 3).then(|| replay_axis(e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::euler::EulerOrder;
    use crate::test_util::{arb_dir, arb_unit_quat};
    use proptest::prelude::*;

    #[test]
    fn sine_and_cosine_are_exact_at_right_angles() {
        for (deg, want) in
            [(0.0, (0.0, 1.0)), (90.0, (1.0, 0.0)), (180.0, (0.0, -1.0)), (270.0, (-1.0, 0.0)), (360.0, (0.0, 1.0)), (-90.0, (-1.0, 0.0))]
        {
            let got = sin_cos_deg(deg);
            assert_eq!(got, want, "{deg}°");
            assert!(got.0.is_sign_positive() || got.0 != 0.0, "+0, not -0, at {deg}°");
        }
        let (s, c) = sin_cos_deg(30.0);
        assert!((s - 0.5).abs() < 1e-15 && (c - 0.75f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn a_full_turn_is_minus_q_and_two_are_q_exactly() {
        let q0 = quat::normalize(quat::from_wxyz([0.3, -0.5, 0.7, 0.1])).unwrap();
        assert_eq!(turned(q0, 0.0), q0);
        assert_eq!(turned(q0, 360.0), -q0);
        assert_eq!(turned(q0, 720.0), q0);
        // A turn of 90° about Y is glam's.
        let want = DQuat::from_rotation_y(90f64.to_radians()) * q0;
        assert!(quat::angle_between(turned(q0, 90.0), want) < 1e-15);
    }

    #[test]
    fn the_lost_axis_at_lock_is_out_of_reach_of_the_angles() {
        let e = Euler { order: EulerOrder::YXZ, angles: [30f64.to_radians(), -90f64.to_radians(), 0.0] };
        let lost = replay_axis(&e);
        let j = e.jacobian();
        for c in [j.x_axis, j.y_axis, j.z_axis] {
            assert!(c.dot(lost).abs() < 1e-15, "a column along the lost axis: {c:?}");
        }
        assert!((lost.length() - 1.0).abs() < 1e-15);
        // The replay turns about it, out and back.
        assert_eq!(replayed(&e, 0.0), e.to_quat());
        assert_eq!(replayed(&e, 1.0), e.to_quat());
        let r = quat::hamilton(replayed(&e, 0.5), quat::conjugate(e.to_quat()));
        let (axis, angle) = quat::to_axis_angle(r);
        assert!((angle.to_degrees() - REPLAY_AMPLITUDE).abs() < 1e-12);
        assert!((axis - lost).length() < 1e-12);
    }

    proptest! {
        #[test]
        fn turned_is_a_unit_rotation_about_y(q0 in arb_unit_quat(), turn in 0.0..=720.0f64) {
            let q = turned(q0, turn);
            prop_assert!((quat::length(q) - 1.0).abs() < 1e-14);
            let want = DQuat::from_rotation_y(turn.to_radians()) * q0;
            prop_assert!(quat::dot(q, want) > 1.0 - 1e-12, "the sign follows the turn too");
        }

        #[test]
        fn rotation_deg_agrees_with_glam(axis in arb_dir(), deg in -1000.0..1000.0f64) {
            let got = rotation_deg(axis, deg);
            let want = DQuat::from_axis_angle(axis, deg.to_radians());
            prop_assert!((got - want).length() < 1e-12, "{got:?} vs {want:?}");
        }

        #[test]
        fn the_replay_is_finite_for_any_angles(a in -4.0..4.0f64, b in -2.0..2.0f64, c in -4.0..4.0f64, s in 0.0..=1.0f64, o in 0..6usize) {
            let e = Euler { order: EulerOrder::ALL[o], angles: [a, b, c] };
            let q = replayed(&e, s);
            prop_assert!(quat::is_finite(q) && (quat::length(q) - 1.0).abs() < 1e-12);
            prop_assert!((replay_axis(&e).length() - 1.0).abs() < 1e-12);
        }
    }
}
