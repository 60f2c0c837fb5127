//! The polar (spherical-coordinate) camera and its pole problem.
//!
//! The eye sits on a sphere around the center, at azimuth `az` (about world +Y, 0 = on +Z,
//! positive towards +X) and elevation `el` (positive above the horizon):
//!
//! ```text
//! direction = (cos el sin az, sin el, cos el cos az),    eye = center + radius direction.
//! ```
//!
//! The camera looks back at the center with world up +Y. Its orientation has the closed form
//! `q = Ry(az) Rx(-el)`: first tilt the identity camera (on +Z, looking down -Z) down by `el`
//! about its X axis, which lifts its back axis +Z to `(0, sin el, cos el)`, then swing it
//! round world Y by `az`. That is the intrinsic `YXZ` Euler camera with yaw `az`, pitch `-el`
//! and roll 0 ([`Polar::to_euler`]), and the rest of this module follows from that:
//!
//! - The look-at construction (`right = normalize(up × back)`) gives the same orientation
//!   wherever it is defined, but needs `back` not parallel to +Y: at the poles it is 0/0.
//!   The closed form has no division and goes through the poles finitely.
//! - At a pole the pitch is ±90°, the gimbal lock of `YXZ`: the yaw axis (world Y) has become
//!   the view axis. Changing the azimuth there leaves the eye where it is and only twists the
//!   view, a roll about the view axis: the lecture's "polar coordinates: problem!".
//! - Polar coordinates have two angles for the three degrees of freedom of an orientation;
//!   the missing one is the roll about the view axis, which [`Polar::from_quat`] returns
//!   separately: `q = orientation(polar) Rz(roll)`.

use std::f64::consts::FRAC_PI_2;

use glam::{DQuat, DVec3};

use crate::euler::{Euler, EulerOrder};
use crate::quat;

/// A camera on a sphere of `radius` around a center, at `azimuth` (about world +Y, 0 = on +Z)
/// and `elevation` (radians, -π/2..π/2, positive above the horizon), looking at the center.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polar {
    pub azimuth: f64,
    pub elevation: f64,
    pub radius: f64,
}

/// A non-finite angle has no direction to give and counts as 0, so that the direction, the
/// axes and the orientation agree with each other (and the display never sees NaN). The state
/// format admits only finite angles.
fn finite_or_zero(a: f64) -> f64 {
    if a.is_finite() { a } else { 0.0 }
}

impl Polar {
    /// `(azimuth, elevation)` with non-finite values as 0.
    fn angles(&self) -> (f64, f64) {
        (finite_or_zero(self.azimuth), finite_or_zero(self.elevation))
    }

    /// Unit direction from the center to the eye: `(cos el sin az, sin el, cos el cos az)`,
    /// which is also the camera's back axis `q (0, 0, 1)` (it looks down its -Z at the center).
    #[must_use]
    pub fn direction(&self) -> DVec3 {
        let (az, el) = self.angles();
        let (sa, ca) = az.sin_cos();
        let (se, ce) = el.sin_cos();
        DVec3::new(ce * sa, se, ce * ca)
    }

    /// Where the eye is: `center + radius direction`, the same point as
    /// [`crate::camera::orbit_eye`]`(center, orientation, radius)`.
    #[must_use]
    pub fn eye(&self, center: DVec3) -> DVec3 {
        center + self.radius * self.direction()
    }

    /// The camera's right axis in the world, `q (1, 0, 0) = Ry(az) (1, 0, 0) = (cos az, 0, -sin az)`.
    ///
    /// Always horizontal and independent of the elevation (the pitch is about this very axis):
    /// at the pole it is the only thing the azimuth still sets.
    #[must_use]
    pub fn right(&self) -> DVec3 {
        let (sa, ca) = self.angles().0.sin_cos();
        DVec3::new(ca, 0.0, -sa)
    }

    /// The camera's up axis in the world, `q (0, 1, 0) = back × right`:
    /// `(-sin el sin az, cos el, -sin el cos az)`.
    ///
    /// Its world-Y part `cos el` is never negative for `|el| ≤ 90°`, which is what "world up
    /// +Y" means, and it vanishes at the poles: there the up vector lies in the horizontal
    /// plane, pointing away from the azimuth (north pole) or towards it (south pole), and
    /// turning the azimuth turns it round, the twist of the pole problem.
    #[must_use]
    pub fn up(&self) -> DVec3 {
        let (az, el) = self.angles();
        let (sa, ca) = az.sin_cos();
        let (se, ce) = el.sin_cos();
        DVec3::new(-se * sa, ce, -se * ca)
    }

    /// The orientation looking at the center with world up +Y, continued finitely at the poles.
    ///
    /// `q = Ry(az) Rx(-el)`, the product of two axis-angle quaternions (no division, so no
    /// degenerate case). Wherever the look-at construction is defined it gives the same
    /// rotation: `Ry(az) Rx(-el)` maps +Z to [`Polar::direction`], +X to the horizontal
    /// [`Polar::right`] (the normalized `Y × back`) and +Y to [`Polar::up`] `= back × right`.
    /// At `el = ±90°` the look-at up vector is undefined, and this formula picks the limit
    /// along the meridian of `az`: a different azimuth gives the same eye and a view rolled
    /// about the view axis. The formula is finite for any finite input, also slightly beyond
    /// the poles (where it just continues over the top).
    #[must_use]
    pub fn orientation(&self) -> DQuat {
        let (az, el) = self.angles();
        let yaw = quat::from_axis_angle(DVec3::Y, az).unwrap_or(DQuat::IDENTITY);
        let tilt = quat::from_axis_angle(DVec3::X, -el).unwrap_or(DQuat::IDENTITY);
        quat::hamilton(yaw, tilt)
    }

    /// The same camera as Euler angles: intrinsic `YXZ`, `[azimuth, -elevation, 0]`.
    #[must_use]
    pub fn to_euler(&self) -> Euler {
        let (az, el) = self.angles();
        Euler { order: EulerOrder::YXZ, angles: [az, -el, 0.0] }
    }

    /// True at a pole, where the azimuth no longer moves the eye but rolls the view: exactly
    /// the gimbal lock of [`Polar::to_euler`] (same rank test and tolerance,
    /// [`crate::euler::RANK_TOLERANCE`] on `|cos el|`).
    #[must_use]
    pub fn at_pole(&self) -> bool {
        self.to_euler().dof() == 2
    }

    /// The nearest polar camera to orientation `q`, and the roll (radians) about the view
    /// axis that polar coordinates cannot represent.
    ///
    /// Such that `orientation(polar) Rz(roll)` is `q` (as an orientation; `Rz` about the
    /// camera's local +Z, the view axis), with azimuth and roll in (-π, π] and elevation in
    /// [-π/2, π/2]. Since `orientation = Ry(az) Rx(-el)`, this is the `YXZ` Euler extraction
    /// `q = Ry(az) Rx(-el) Rz(roll)` (see [`Euler::from_quat`]):
    ///
    /// - the view direction `b = q (0, 0, 1)` gives `el = atan2(b.y, hypot(b.x, b.z))` and
    ///   `az = atan2(b.x, b.z)`, so the polar camera looks where `q` looks;
    /// - the roll is then read off with `az` known, so that it absorbs the rounding of `az`
    ///   close to a pole, where `az` is ill-conditioned;
    /// - at a pole (the Euler extraction's gimbal lock) `b` has no horizontal part and says
    ///   nothing about the azimuth: it is chosen so that the roll is 0, from the camera's own
    ///   x axis `x = q (1, 0, 0)`, which must then be [`Polar::right`]: `az = atan2(-x.z, x.x)`.
    ///   So at the pole a roll of `q` comes back as a change of azimuth.
    ///
    /// A `q` that is not unit is normalized; one that cannot be reads as the identity.
    #[must_use]
    pub fn from_quat(q: DQuat, radius: f64) -> (Polar, f64) {
        let ext = Euler::from_quat(q, EulerOrder::YXZ);
        let [azimuth, pitch, roll] = ext.euler.angles;
        // -pitch is in [-π/2, π/2] like pitch; `0.0 - pitch` rather than `-pitch` keeps 0 as +0.
        debug_assert!(pitch.abs() <= FRAC_PI_2);
        (Polar { azimuth, elevation: 0.0 - pitch, radius }, roll)
    }

    /// The twist of the view of `q` about its line of sight, radians in (-π, π]: its roll
    /// against the look-at camera with world up +Y that looks the same way, and at a pole,
    /// where that camera has no up vector, against its limit along the meridian of azimuth 0.
    ///
    /// Away from the poles this is the roll of [`Polar::from_quat`] (0 for every polar camera).
    /// At a pole `from_quat` puts the whole twist into the azimuth (its roll is 0 there), and
    /// `orientation(az, ±90°) = orientation(0, ±90°) Rz(±az)` (north `+`, south `-`): a polar
    /// camera at the pole is the azimuth-0 camera rolled by `±az`. So the twist there is
    /// `±az`, and changing the azimuth by Δ changes it by ±Δ while the eye stays put: the
    /// lecture's pole problem as a number.
    #[must_use]
    pub fn twist(q: DQuat) -> f64 {
        let (polar, roll) = Polar::from_quat(q, 1.0);
        if !polar.at_pole() {
            return roll;
        }
        let t = roll + polar.elevation.signum() * polar.azimuth;
        // Back into (-π, π]: the azimuth and the roll are each in that range.
        let t = t.rem_euclid(std::f64::consts::TAU);
        if t > std::f64::consts::PI { t - std::f64::consts::TAU } else { t }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_positive_twist_turns_the_picture_clockwise() {
        // The camera at the identity rolled by +30° about its own +z: a twist of +30°, and world
        // +x, on the right of the picture before, is now below the right (screen y down).
        let q = crate::quat::from_axis_angle(glam::DVec3::Z, 30f64.to_radians()).unwrap();
        assert!((Polar::twist(q).to_degrees() - 30.0).abs() < 1e-12);
        let vp = crate::viewport::Viewport::new(
            crate::camera::perspective_gl(1.0, 1.0, 0.1, 100.0),
            crate::camera::Pose::orbit(glam::DVec3::ZERO, q, 5.0).view(),
            crate::viewport::Rect::new(0.0, 0.0, 400.0, 400.0),
        );
        let p = vp.project(glam::DVec3::X).unwrap().px - glam::DVec2::new(200.0, 200.0);
        assert!((p.y.atan2(p.x).to_degrees() - 30.0).abs() < 1e-9, "{p}");
    }
    use crate::camera::{Pose, look_at, orbit_eye};
    use crate::test_util::{arb_unit_quat, arb_vec3, assert_close};
    use proptest::prelude::*;
    use std::f64::consts::{PI, TAU};

    fn p(az: f64, el: f64) -> Polar {
        Polar { azimuth: az, elevation: el, radius: 3.0 }
    }

    fn rz(angle: f64) -> DQuat {
        quat::from_axis_angle(DVec3::Z, angle).unwrap()
    }

    /// Same orientation (q or -q), within `eps` radians.
    #[track_caller]
    fn assert_same_orientation(got: DQuat, want: DQuat, eps: f64) {
        let angle = quat::angle_between(got, want);
        assert!(angle <= eps, "orientations differ by {angle:e} rad:\n   got {got:?}\n  want {want:?}");
    }

    /// `a - b` on the circle, in [-π, π).
    fn circle_diff(a: f64, b: f64) -> f64 {
        (a - b + PI).rem_euclid(TAU) - PI
    }

    fn in_ranges(polar: &Polar, roll: f64) -> bool {
        polar.azimuth > -PI && polar.azimuth <= PI && roll > -PI && roll <= PI && (-FRAC_PI_2..=FRAC_PI_2).contains(&polar.elevation)
    }

    #[test]
    fn identity_is_polar_zero() {
        assert_eq!(p(0.0, 0.0).orientation(), DQuat::IDENTITY);
        assert_eq!(p(0.0, 0.0).direction(), DVec3::Z);
        assert_eq!(p(0.0, 0.0).eye(DVec3::new(1.0, 2.0, 3.0)), DVec3::new(1.0, 2.0, 6.0));
        let (polar, roll) = Polar::from_quat(DQuat::IDENTITY, 3.0);
        assert_eq!((polar, roll), (p(0.0, 0.0), 0.0));
        assert!(polar.elevation.is_sign_positive());
        // Azimuth 90° puts the eye on +X, elevation 90° on +Y.
        assert_close(p(FRAC_PI_2, 0.0).direction().to_array(), [1.0, 0.0, 0.0], 1e-16);
        assert_close(p(0.7, FRAC_PI_2).direction().to_array(), [0.0, 1.0, 0.0], 1e-16);
    }

    #[test]
    fn look_at_has_no_answer_exactly_at_the_pole() {
        let center = DVec3::new(1.0, -2.0, 0.5);
        for up in [1.0, -1.0] {
            let polar = Polar { azimuth: 0.4, elevation: up * FRAC_PI_2, radius: 3.0 };
            let pole = center + DVec3::Y * (up * 3.0);
            // The polar eye is the pole (cos(π/2) is 6e-17 in f64, not 0)...
            assert_close(polar.eye(center).to_array(), pole.to_array(), 1e-12);
            // ...where look-at has no right vector: up × back = 0.
            assert_eq!(look_at(pole, center, DVec3::Y), None);
            // The closed form has one, and it is a proper rotation looking at the center.
            let pose = Pose { orientation: polar.orientation(), eye: pole };
            assert!(pose.view().is_finite());
            let v = pose.view() * center.extend(1.0);
            assert_close(v.to_array(), [0.0, 0.0, -3.0, 1.0], 1e-12);
        }
    }

    #[test]
    fn at_the_pole_azimuth_twists_the_view() {
        let center = DVec3::new(0.5, 1.0, -2.0);
        let (az1, az2) = (0.3, 1.5);
        let delta = az2 - az1;
        for (el, sign) in [(FRAC_PI_2, 1.0), (-FRAC_PI_2, -1.0)] {
            let (a, b) = (p(az1, el), p(az2, el));
            assert!(a.at_pole() && b.at_pole());
            // The eye does not move...
            assert_close(a.eye(center).to_array(), b.eye(center).to_array(), 1e-12);
            // ...nor does the view axis...
            let (qa, qb) = (a.orientation(), b.orientation());
            assert_close(quat::rotate(qa, DVec3::Z).to_array(), quat::rotate(qb, DVec3::Z).to_array(), 1e-15);
            // ...but the view turns about it: qb = qa Rz(±Δ), a roll about the camera's own
            // +Z (the view axis, which is world ±Y here) by the azimuth difference.
            let local = quat::hamilton(quat::conjugate(qa), qb);
            assert_same_orientation(local, rz(sign * delta), 1e-15);
            assert_close([quat::angle_between(qa, qb)], [delta], 1e-15);
            assert_close([a.up().angle_between(b.up())], [delta], 1e-12);
        }
        // Away from the pole the same azimuth change moves the eye instead.
        let (a, b) = (p(az1, 0.8), p(az2, 0.8));
        assert!(!a.at_pole());
        assert!(a.eye(center).distance(b.eye(center)) > 1.0);
        let local = quat::hamilton(quat::conjugate(a.orientation()), b.orientation());
        assert!(quat::angle_between(local, rz(delta)) > 0.1);
    }

    #[test]
    fn at_the_pole_roll_comes_back_as_azimuth() {
        for (el, sign) in [(FRAC_PI_2, 1.0), (-FRAC_PI_2, -1.0)] {
            let rolled = quat::hamilton(p(0.3, el).orientation(), rz(0.5));
            let (polar, roll) = Polar::from_quat(rolled, 3.0);
            assert_eq!(roll, 0.0);
            assert_close([polar.azimuth, polar.elevation], [0.3 + sign * 0.5, el], 1e-12);
            assert_same_orientation(polar.orientation(), rolled, 1e-12);
            // The azimuth is read off the camera's x axis.
            assert_close(polar.right().to_array(), quat::rotate(rolled, DVec3::X).to_array(), 1e-12);
        }
    }

    #[test]
    fn away_from_the_pole_roll_is_kept_apart() {
        for (az, el, r) in [(0.3, 0.2, 0.5), (-2.0, -1.2, -3.0), (3.0, 1.5, 2.0), (PI, 0.0, PI)] {
            let q = quat::hamilton(p(az, el).orientation(), rz(r));
            let (polar, roll) = Polar::from_quat(q, 3.0);
            assert_close([polar.azimuth, polar.elevation, roll, polar.radius], [az, el, r, 3.0], 1e-12);
        }
    }

    #[test]
    fn finite_at_and_beyond_the_poles() {
        let mut els = vec![FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2.next_up(), (-FRAC_PI_2).next_down(), FRAC_PI_2 + 1e-12, -FRAC_PI_2 - 1e-12];
        els.extend([1e6, -1e6, 0.0]);
        for el in els {
            for az in [0.0, 1.0, -PI, PI, 1e6] {
                let polar = p(az, el);
                let q = polar.orientation();
                assert!(quat::is_finite(q), "{az} {el}");
                assert!((quat::length(q) - 1.0).abs() < 1e-12);
                for v in [polar.direction(), polar.up(), polar.right(), polar.eye(DVec3::ONE)] {
                    assert!(v.is_finite(), "{az} {el}");
                }
                let (back, roll) = Polar::from_quat(q, 3.0);
                assert!(in_ranges(&back, roll), "{back:?} {roll}");
                // Within 1e-12 of the pole counts as the pole: the roll that then goes into the
                // azimuth costs up to 2 |cos el| (see euler::RANK_TOLERANCE).
                assert_same_orientation(quat::hamilton(back.orientation(), rz(roll)), q, 1e-12 + 2.0 * el.cos().abs());
            }
        }
        // Non-finite angles count as 0, consistently in every output.
        let bad = Polar { azimuth: f64::NAN, elevation: f64::INFINITY, radius: 1.0 };
        assert_eq!(bad.orientation(), DQuat::IDENTITY);
        assert_eq!(bad.direction(), DVec3::Z);
        assert_eq!((bad.up(), bad.right()), (DVec3::Y, DVec3::X));
        assert_eq!(Polar::from_quat(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), 2.0), (Polar { azimuth: 0.0, elevation: 0.0, radius: 2.0 }, 0.0));
    }

    #[test]
    fn at_the_pole_the_azimuth_is_a_twist() {
        for (el, sign) in [(FRAC_PI_2, 1.0), (-FRAC_PI_2, -1.0)] {
            for az in [0.0, 0.3, -1.2, 2.5, PI] {
                let q = p(az, el).orientation();
                let twist = Polar::twist(q);
                assert_close([circle_diff(twist, sign * az)], [0.0], 1e-12);
                assert!(twist > -PI && twist <= PI);
                // It is the roll from the azimuth-0 camera on the same pole.
                assert_same_orientation(quat::hamilton(p(0.0, el).orientation(), rz(twist)), q, 1e-12);
            }
        }
        // Away from the poles a polar camera has no twist, and a rolled one has its roll.
        assert_close([Polar::twist(p(0.4, 0.3).orientation())], [0.0], 1e-15);
        let rolled = quat::hamilton(p(0.4, 0.3).orientation(), rz(0.7));
        assert_close([Polar::twist(rolled)], [0.7], 1e-12);
    }

    proptest! {
        #[test]
        fn orientation_equals_look_at(az in -10.0..10.0f64, el in -89.9..89.9f64, radius in 0.1..100.0f64, center in arb_vec3()) {
            let polar = Polar { azimuth: az, elevation: el.to_radians(), radius };
            let eye = polar.eye(center);
            let pose = Pose { orientation: polar.orientation(), eye };
            let reference = look_at(eye, center, DVec3::Y).unwrap();
            assert_close(pose.view().to_cols_array(), reference.to_cols_array(), 1e-10 * (1.0 + eye.length()));
            prop_assert!(!polar.at_pole());
        }

        #[test]
        fn axes_agree_with_the_orientation(az in -1e6..1e6f64, el in -FRAC_PI_2..=FRAC_PI_2, radius in 0.1..100.0f64, center in arb_vec3()) {
            let polar = Polar { azimuth: az, elevation: el, radius };
            let q = polar.orientation();
            prop_assert!(quat::is_finite(q));
            prop_assert!((quat::length(q) - 1.0).abs() < 1e-12);
            let pose = Pose::orbit(center, q, radius);
            let [right, up, back] = pose.axes();
            assert_close(polar.direction().to_array(), back.to_array(), 1e-12);
            assert_close(polar.up().to_array(), up.to_array(), 1e-12);
            assert_close(polar.right().to_array(), right.to_array(), 1e-12);
            prop_assert!((polar.direction().length() - 1.0).abs() < 1e-15);
            prop_assert!((polar.up().length() - 1.0).abs() < 1e-15);
            prop_assert!(polar.up().y >= 0.0, "world up +Y");
            assert_close(polar.eye(center).to_array(), orbit_eye(center, q, radius).to_array(), 1e-12 * (1.0 + center.length() + radius));
            assert_same_orientation(polar.to_euler().to_quat(), q, 1e-12);
            assert_same_orientation(DQuat::from_rotation_y(az) * DQuat::from_rotation_x(-el), q, 1e-12);
        }

        #[test]
        fn polar_round_trip(az in -10.0..10.0f64, el in -1.5..1.5f64) {
            let polar = p(az, el);
            let (back, roll) = Polar::from_quat(polar.orientation(), 3.0);
            prop_assert!(in_ranges(&back, roll));
            assert_close([circle_diff(back.azimuth, az), back.elevation, roll, back.radius], [0.0, el, 0.0, 3.0], 1e-12);
        }

        #[test]
        fn polar_round_trip_near_and_at_the_pole(az in -10.0..10.0f64, north in any::<bool>(), offset in prop::sample::select(vec![0.0, 1e-13, 1e-11, 1e-9, 1e-6])) {
            let el = if north { FRAC_PI_2 - offset } else { offset - FRAC_PI_2 };
            let polar = p(az, el);
            let q = polar.orientation();
            let (back, roll) = Polar::from_quat(q, 3.0);
            prop_assert!(in_ranges(&back, roll));
            // Near the pole the azimuth is ill-conditioned (the roll makes up for it), at the
            // pole it is kept exactly as it came: the right axis still carries it.
            assert_same_orientation(quat::hamilton(back.orientation(), rz(roll)), q, 1e-12);
            assert_close([back.elevation], [el], 1e-12);
            if offset == 0.0 {
                prop_assert!(back.at_pole());
                prop_assert_eq!(roll, 0.0);
                assert_close([circle_diff(back.azimuth, az)], [0.0], 1e-12);
            }
        }

        #[test]
        fn twist_is_the_roll_against_the_reference(q in arb_unit_quat()) {
            let twist = Polar::twist(q);
            prop_assert!(twist.is_finite() && twist > -PI && twist <= PI);
            // q is a polar camera (looking where q looks) rolled by the twist; at a pole that
            // camera is the azimuth-0 one.
            let (polar, _) = Polar::from_quat(q, 1.0);
            let reference = if polar.at_pole() { Polar { azimuth: 0.0, ..polar } } else { polar };
            assert_same_orientation(quat::hamilton(reference.orientation(), rz(twist)), q, 1e-9);
        }

        #[test]
        fn quat_round_trip(q in arb_unit_quat(), radius in 0.1..100.0f64) {
            let (polar, roll) = Polar::from_quat(q, radius);
            prop_assert!(in_ranges(&polar, roll), "{:?} {}", polar, roll);
            prop_assert_eq!(polar.radius, radius);
            // The polar camera looks where q looks...
            assert_close(polar.direction().to_array(), quat::rotate(q, DVec3::Z).to_array(), 1e-12);
            // ...and the roll is the rest.
            assert_same_orientation(quat::hamilton(polar.orientation(), rz(roll)), q, 1e-12);
            // Going round again changes nothing.
            let (again, roll2) = Polar::from_quat(polar.orientation(), radius);
            assert_close([circle_diff(again.azimuth, polar.azimuth), again.elevation, roll2], [0.0, polar.elevation, 0.0], 1e-9);
        }
    }
}
