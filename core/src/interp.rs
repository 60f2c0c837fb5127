//! Interpolation between orientations: slerp, nlerp and the naive lerp (ERRATA point 7).
//!
//! Unit quaternions live on the hypersphere S³, and an arc of `θ` radians on S³ is a rotation
//! of `2θ` in 3D (ERRATA point 10). Moving along a great circle of S³ at constant speed is
//! therefore turning about a fixed axis at constant angular speed: that is what [`slerp`]
//! does. [`nlerp`] follows the same great circle but at a varying speed (it walks the straight
//! chord and projects back onto the sphere), and the lecture's naive [`lerp`] walks the chord
//! itself, leaving the sphere: its norm dips below 1.
//!
//! `q` and `-q` are the same orientation, so between two keys `a` and `b` there are two arcs:
//! the one from `a` to `b` and the one from `a` to `-b`. [`Way`] picks one of them; the chosen
//! end `b'` (see [`end_point`]) is what the interpolation reaches at `t = 1`, and it may be
//! `-b`: the same orientation as `b`, the other point of S³.

use std::f64::consts::PI;

use glam::DQuat;

use crate::quat;

/// Which of the two arcs between `a` and `b` (or `-b`) to take.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Way {
    /// Towards whichever of `b`, `-b` is on the same side as `a` (`dot(a, b') >= 0`): a
    /// hypersphere arc of at most 90°, a rotation of at most 180°.
    #[default]
    Short,
    /// Towards the other one (`dot(a, b') < 0`, or `<= 0`: see [`end_point`]): the long way
    /// round in 3D, a rotation of 360° minus the short one, about the opposite axis.
    Long,
}

/// An interpolation method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Method {
    /// Spherical linear interpolation: the great circle at constant speed.
    #[default]
    Slerp,
    /// Normalized linear interpolation: the same great circle, at a varying speed.
    Nlerp,
    /// The lecture's naive `(1 - t) a + t b`: off the hypersphere.
    Lerp,
}

impl Way {
    pub const ALL: [Way; 2] = [Way::Short, Way::Long];

    /// `"short"` or `"long"`, the name in the state format.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Way::Short => "short",
            Way::Long => "long",
        }
    }

    /// The way named `"short"` or `"long"` (ASCII case ignored, surrounding blanks too).
    #[must_use]
    pub fn parse(s: &str) -> Option<Way> {
        Way::ALL.into_iter().find(|w| s.trim().eq_ignore_ascii_case(w.name()))
    }
}

impl Method {
    pub const ALL: [Method; 3] = [Method::Slerp, Method::Nlerp, Method::Lerp];

    /// `"slerp"`, `"nlerp"` or `"lerp"`, the name in the state format.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Method::Slerp => "slerp",
            Method::Nlerp => "nlerp",
            Method::Lerp => "lerp",
        }
    }

    /// The method named `"slerp"`, `"nlerp"` or `"lerp"` (ASCII case and surrounding blanks
    /// ignored).
    #[must_use]
    pub fn parse(s: &str) -> Option<Method> {
        Method::ALL.into_iter().find(|m| s.trim().eq_ignore_ascii_case(m.name()))
    }
}

/// Below this hypersphere angle (radians) [`slerp`] uses [`nlerp`], and within this of `π` it
/// takes its fixed great circle (see [`slerp`]).
///
/// Why `1e-6`: for keys `θ` apart, nlerp's angle at `t` is `tθ + O(θ³)` (the error is at most
/// about `θ³ / 60`), so below the threshold nlerp and slerp differ by less than `2e-20`,
/// far below the `1.1e-16` resolution of a unit quaternion: the fallback cannot be seen, and
/// no `sin θ` smaller than about `1e-6` is ever divided by (which would amplify the rounding of
/// the keys by `1 / sin θ`).
pub const SMALL_ANGLE: f64 = 1e-6;

/// A unit quaternion: `q / |q|`, or the identity when `q` has no direction (zero or not
/// finite), so that bad input gives a defined orientation rather than NaN.
fn unit(q: DQuat) -> DQuat {
    quat::normalize(q).unwrap_or(DQuat::IDENTITY)
}

/// The end `b'` that the interpolation from `a` reaches at `t = 1`: `b` or `-b` (normalized),
/// chosen by `way`. [`Way::Short`] keeps `b` when `dot(a, b) >= 0` and takes `-b` otherwise
/// (ERRATA point 7: "negate one of them"); [`Way::Long`] takes the other one, so for
/// `dot(a, b) = 0` exactly (two arcs of 90°, rotations of 180° either way) the short way keeps
/// `b` and the long way takes `-b`.
#[must_use]
pub fn end_point(a: DQuat, b: DQuat, way: Way) -> DQuat {
    let (a, b) = (unit(a), unit(b));
    let same_side = quat::dot(a, b) >= 0.0;
    match (way, same_side) {
        (Way::Short, true) | (Way::Long, false) => b,
        (Way::Short, false) | (Way::Long, true) => -b,
    }
}

/// The hypersphere angle `θ = acos(dot(a, b))` between unit quaternions, in `[0, π]`,
/// computed as `2 atan2(|a - b|, |a + b|)`: the same number (`|a ∓ b| = 2 sin, cos(θ/2)`)
/// without the digits `acos` loses near `±1`, which are exactly the cases slerp has to
/// treat with care.
fn hypersphere_angle(a: DQuat, b: DQuat) -> f64 {
    2.0 * quat::length(a - b).atan2(quat::length(a + b))
}

/// Spherical linear interpolation, the lecture's formula
///
/// ```text
/// slerp(t, a, b') = sin((1 - t) θ) / sin θ · a + sin(t θ) / sin θ · b',   θ = acos(dot(a, b'))
/// ```
///
/// with `b' = ±b` chosen by `way` ([`end_point`]): `t = 0` gives `a` and `t = 1` gives `b'`
/// exactly, and `b'` can be `-b` (the same orientation as `b`). The point moves along the
/// great circle through `a` and `b'` at the constant hypersphere speed `θ`, i.e. it turns
/// about one fixed axis at the constant angular speed `2θ` per unit `t`. Values of `t` outside
/// `[0, 1]` continue along the same circle.
///
/// The inputs are normalized first (a zero or non-finite key counts as the identity), and so is
/// the result (a no-op within rounding; it removes the rounding that `1 / sin θ` amplifies for
/// `θ` near `π`). Two cases would divide by `sin θ ≈ 0` and are handled apart (threshold
/// [`SMALL_ANGLE`]):
/// - `θ ≈ 0` (the keys are nearly the same point): [`nlerp`], indistinguishable there;
/// - `θ ≈ π` (only the long way from an orientation to itself, `b' ≈ -a`): every great circle
///   through `a` passes through `-a`, so the arc is not unique. This one takes a fixed one, the
///   full 360° turn about the world Y axis (the turntable): `cos(πt) a + sin(πt) (j a)`, where
///   `j a` is perpendicular to `a` on S³ (plus `(1 - cos πt)/2 · (a + b')`, a correction below
///   `SMALL_ANGLE` that makes it end exactly at `b'`).
#[must_use]
pub fn slerp(a: DQuat, b: DQuat, t: f64, way: Way) -> DQuat {
    let b1 = end_point(a, b, way);
    let a = unit(a);
    let theta = hypersphere_angle(a, b1);
    if theta < SMALL_ANGLE {
        return chord_point(a, b1, t).unwrap_or(a);
    }
    if PI - theta < SMALL_ANGLE {
        return full_turn(a, b1, t);
    }
    let s = theta.sin();
    // The weights first: at t = 0 and t = 1 they are exactly 1 and 0, so the ends are exact.
    let (w0, w1) = (((1.0 - t) * theta).sin() / s, (t * theta).sin() / s);
    unit(a * w0 + b1 * w1)
}

/// The long way from `a` to `b' ≈ -a`: the 360° turn about world Y, `γ(t) = (cos πt + j sin πt) a`
/// (the world-frame composition of a turn by `2πt` about Y with `a`), bent by the tiny
/// `b' + a` so that it ends at `b'`. Written with the weights `(1 ± cos πt)/2` and
/// `sin(π min(t, 1 - t))` so that `t = 0` and `t = 1` give `a` and `b'` exactly:
/// `(1 + c)/2 · a + (1 - c)/2 · b' + s · j a = c a + s · j a + (1 - c)/2 · (a + b')`.
fn full_turn(a: DQuat, b1: DQuat, t: f64) -> DQuat {
    let j = DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0);
    let p = quat::hamilton(j, a);
    let c = (PI * t).cos();
    // sin(πt) = sin(π(1 - t)); the second form is exactly 0 at t = 1.
    let s = if t <= 0.5 { (PI * t).sin() } else { (PI * (1.0 - t)).sin() };
    unit(a * (0.5 * (1.0 + c)) + b1 * (0.5 * (1.0 - c)) + p * s)
}

/// `normalize((1 - t) a + t b')`, or `None` where the chord passes through the origin.
fn chord_point(a: DQuat, b1: DQuat, t: f64) -> Option<DQuat> {
    quat::normalize(a * (1.0 - t) + b1 * t)
}

/// Normalized linear interpolation: `normalize((1 - t) a + t b')`, with `b' = ±b` chosen by
/// `way` as in [`slerp`] (inputs normalized first).
///
/// The chord from `a` to `b'` projected back onto S³ is the same great-circle arc as slerp's,
/// but not at constant speed: equal steps along the chord subtend larger angles in its middle,
/// where it is closer to the centre. For keys `θ` apart on S³ the point at `t` is
/// `atan((2t - 1) tan(θ/2))` past the middle of the arc, so its hypersphere speed is
/// `2 tan(θ/2) / (1 + (2t - 1)² tan²(θ/2))`: `sin θ` at the ends, `2 tan(θ/2)` in the middle,
/// a ratio of `1 / cos²(θ/2)` (4/3 for a 120° rotation, θ = 60°), against slerp's constant `θ`.
/// The speed is constant only in the limit `θ → 0`, which is why nlerp is a good small-angle
/// fallback for slerp.
///
/// The chord passes through the origin only on the long way between equal keys (`b' = -a`) at
/// `t = 1/2`; there (and near it, where the direction is pure rounding) the fixed great circle
/// of [`slerp`] is used instead.
#[must_use]
pub fn nlerp(a: DQuat, b: DQuat, t: f64, way: Way) -> DQuat {
    let b1 = end_point(a, b, way);
    let a = unit(a);
    if PI - hypersphere_angle(a, b1) < SMALL_ANGLE {
        return full_turn(a, b1, t);
    }
    chord_point(a, b1, t).unwrap_or(a)
}

/// The lecture's naive `(1 - t) a + t b`, exactly: no choice of `±b`, no normalization of the
/// inputs or of the result. It is the straight chord through the inside of the hypersphere, so
/// for unit keys at hypersphere angle `θ` (`cos θ = dot(a, b)`) its norm at `t = 1/2` is
/// `|a + b| / 2 = cos(θ/2) < 1`, and `0` for `b = -a` (the same orientation!).
///
/// Not glam's `DQuat::lerp`, which flips the sign of `b` and normalizes: that is [`nlerp`].
#[must_use]
pub fn lerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    a * (1.0 - t) + b * t
}

/// [`slerp`], [`nlerp`] or [`lerp`] (which ignores `way`).
#[must_use]
pub fn interpolate(method: Method, a: DQuat, b: DQuat, t: f64, way: Way) -> DQuat {
    match method {
        Method::Slerp => slerp(a, b, t, way),
        Method::Nlerp => nlerp(a, b, t, way),
        Method::Lerp => lerp(a, b, t),
    }
}

/// The angular speed of the interpolated orientation at `t`, in radians of 3D rotation per
/// unit of `t`: the central difference `angle(q(t - h/2), q(t + h/2)) / h`, with
/// [`quat::angle_between`] (`2 acos |dot|` on normalized quaternions, so a non-unit lerp point
/// counts as the orientation it represents). For slerp it is the constant `2θ` (θ the
/// hypersphere angle of the keys); for nlerp and lerp it varies with `t`.
///
/// `h` is the step (e.g. `1e-4`; its absolute value is used); `h = 0` or a non-finite `h`
/// gives 0. Where the speed is not defined (lerp through the origin) the value is just
/// whatever the two neighbours give, never NaN for finite input.
#[must_use]
pub fn angular_speed(method: Method, a: DQuat, b: DQuat, t: f64, way: Way, h: f64) -> f64 {
    let h = h.abs();
    if h == 0.0 || !h.is_finite() {
        return 0.0;
    }
    let q0 = interpolate(method, a, b, t - 0.5 * h, way);
    let q1 = interpolate(method, a, b, t + 0.5 * h, way);
    let speed = quat::angle_between(q0, q1) / h;
    if speed.is_finite() { speed } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{arb_dir, arb_quat, arb_unit_quat, assert_close};
    use glam::DVec3;
    use proptest::prelude::*;

    fn rot(axis: DVec3, angle: f64) -> DQuat {
        quat::from_axis_angle(axis, angle).unwrap()
    }

    fn wxyz(q: DQuat) -> [f64; 4] {
        quat::to_wxyz(q)
    }

    /// Angle on S³ (not the rotation angle): acos of the dot without absolute value.
    fn arc(a: DQuat, b: DQuat) -> f64 {
        hypersphere_angle(unit(a), unit(b))
    }

    #[test]
    fn names_round_trip() {
        for m in Method::ALL {
            assert_eq!(Method::parse(m.name()), Some(m));
        }
        for w in Way::ALL {
            assert_eq!(Way::parse(w.name()), Some(w));
        }
        assert_eq!(Method::parse(" SLERP "), Some(Method::Slerp));
        assert_eq!(Method::parse("squad"), None);
        assert_eq!(Way::parse("Long"), Some(Way::Long));
        assert_eq!(Way::parse(""), None);
        assert_eq!(Method::default(), Method::Slerp);
        assert_eq!(Way::default(), Way::Short);
    }

    #[test]
    fn end_point_choice() {
        let a = DQuat::IDENTITY;
        let b = rot(DVec3::Z, 1.0); // w > 0: same side
        assert_eq!(end_point(a, b, Way::Short), b);
        assert_eq!(end_point(a, b, Way::Long), -b);
        assert_eq!(end_point(a, -b, Way::Short), b);
        assert_eq!(end_point(a, -b, Way::Long), -b);
        // dot = 0 exactly: short keeps b, long flips.
        let half = DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0);
        assert_eq!(end_point(a, half, Way::Short), half);
        assert_eq!(end_point(a, half, Way::Long), -half);
    }

    #[test]
    fn long_way_is_the_complementary_rotation() {
        // 90° about Z the short way; the long way is 270° about -Z: at t = 1/2 it has turned
        // 135° about -Z, i.e. it is 135° away from both keys.
        let a = DQuat::IDENTITY;
        let b = rot(DVec3::Z, PI / 2.0);
        let mid_short = slerp(a, b, 0.5, Way::Short);
        let mid_long = slerp(a, b, 0.5, Way::Long);
        assert_close(wxyz(mid_short), wxyz(rot(DVec3::Z, PI / 4.0)), 1e-15);
        assert_close(wxyz(mid_long), wxyz(rot(-DVec3::Z, 3.0 * PI / 4.0)), 1e-15);
        assert!((quat::angle_between(mid_long, a) - 3.0 * PI / 4.0).abs() < 1e-14);
        // Constant speed 3π/2 per unit t (270° in all).
        let speed = angular_speed(Method::Slerp, a, b, 0.3, Way::Long, 1e-4);
        assert!((speed - 1.5 * PI).abs() < 1e-9, "{speed}");
    }

    #[test]
    fn lerp_is_off_the_sphere() {
        let a = DQuat::IDENTITY;
        let b = rot(DVec3::new(1.0, 1.0, 0.0), 2.0);
        let theta = arc(a, b); // = 1.0 on S³
        let m = lerp(a, b, 0.5);
        assert!(quat::length(m) < 1.0);
        assert!((quat::length(m) - (theta / 2.0).cos()).abs() < 1e-15);
        // No sign flip: lerp towards -b goes through the origin at t = 1/2.
        assert_eq!(quat::length(lerp(a, -a, 0.5)), 0.0);
        // The exact endpoints, as given.
        assert_eq!(lerp(a, b, 0.0), a);
        assert_eq!(lerp(a, b, 1.0), b);
        assert_eq!(interpolate(Method::Lerp, a, -b, 1.0, Way::Short), -b);
    }

    #[test]
    fn nlerp_speed_is_not_constant() {
        let a = DQuat::IDENTITY;
        let b = rot(DVec3::Y, 120f64.to_radians());
        let at = |t| angular_speed(Method::Nlerp, a, b, t, Way::Short, 1e-5);
        let (s0, s_mid) = (at(0.0), at(0.5));
        assert!((s_mid / s0 - 4.0 / 3.0).abs() < 1e-6, "{s0} {s_mid}");
        assert!((s0 - 2.0 * 60f64.to_radians().sin()).abs() < 1e-6);
        // Both nlerp and lerp have that same speed profile (the same chord), but slerp not.
        let lerp_mid = angular_speed(Method::Lerp, a, b, 0.5, Way::Short, 1e-5);
        assert!((lerp_mid - s_mid).abs() < 1e-6);
        let sl = |t| angular_speed(Method::Slerp, a, b, t, Way::Short, 1e-5);
        assert!((sl(0.0) - sl(0.5)).abs() < 1e-8);
        assert!((sl(0.5) - 120f64.to_radians()).abs() < 1e-8);
    }

    #[test]
    fn nearly_equal_keys() {
        let a = rot(DVec3::new(1.0, 2.0, 3.0), 0.7);
        for eps in [0.0, 1e-300, 1e-17, 1e-12, 1e-8, 1e-6, 3e-6] {
            let b = quat::compose_local(a, rot(DVec3::X, eps));
            for way in Way::ALL {
                for b in [b, -b] {
                    check_path(a, b, way);
                }
            }
        }
    }

    #[test]
    fn nearly_opposite_keys() {
        let a = rot(DVec3::new(-1.0, 0.5, 2.0), 2.5);
        for eps in [0.0, 1e-15, 1e-9, 1e-7, 5e-7, 2e-6, 1e-3] {
            let b = -quat::compose_local(a, rot(DVec3::new(0.0, 1.0, 1.0), eps));
            for way in Way::ALL {
                for b in [b, -b] {
                    check_path(a, b, way);
                }
            }
        }
        // The long way from a to itself: the 360° turn about world Y, through j a at t = 1/2.
        let mid = slerp(a, a, 0.5, Way::Long);
        assert_close(wxyz(mid), wxyz(quat::hamilton(DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0), a)), 1e-15);
        let quarter = slerp(a, a, 0.25, Way::Long);
        assert_close(wxyz(quarter), wxyz(quat::compose_world(a, rot(DVec3::Y, PI / 2.0))), 1e-15);
        assert_eq!(slerp(a, a, 1.0, Way::Long), -a);
        assert!(quat::length(nlerp(a, a, 0.5, Way::Long)) > 0.999);
    }

    /// Finite, unit, exact ends, and the hypersphere angle from `a` grows monotonically.
    fn check_path(a: DQuat, b: DQuat, way: Way) {
        let a = unit(a);
        let b1 = end_point(a, b, way);
        for method in [Method::Slerp, Method::Nlerp] {
            assert_eq!(interpolate(method, a, b, 0.0, way), a, "{method:?} {way:?}");
            assert_eq!(interpolate(method, a, b, 1.0, way), b1, "{method:?} {way:?}");
            let mut last = -1.0;
            for i in 0..=64 {
                let q = interpolate(method, a, b, f64::from(i) / 64.0, way);
                assert!(quat::is_finite(q));
                assert!((quat::length(q) - 1.0).abs() < 1e-14, "{method:?} {way:?} {q:?}");
                let d = arc(a, q);
                assert!(d >= last - 1e-15, "{method:?} {way:?} not monotone at {i}: {d} < {last}");
                last = d;
            }
        }
    }

    #[test]
    fn bad_input_is_not_garbage() {
        let z = DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0);
        let nan = DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0);
        let b = rot(DVec3::X, 1.0);
        for method in [Method::Slerp, Method::Nlerp] {
            for way in Way::ALL {
                for (x, y) in [(z, b), (b, z), (nan, b), (z, z)] {
                    let q = interpolate(method, x, y, 0.4, way);
                    assert!(quat::is_finite(q) && (quat::length(q) - 1.0).abs() < 1e-15);
                }
            }
        }
        // Non-unit keys are normalized: scaling changes nothing.
        let a = rot(DVec3::Y, 0.3);
        assert_close(wxyz(slerp(a * 3.0, b * 0.01, 0.3, Way::Short)), wxyz(slerp(a, b, 0.3, Way::Short)), 1e-15);
        assert_eq!(angular_speed(Method::Slerp, a, b, 0.5, Way::Short, 0.0), 0.0);
    }

    proptest! {
        #[test]
        fn endpoints(a in arb_unit_quat(), b in arb_unit_quat()) {
            for way in Way::ALL {
                let b1 = end_point(a, b, way);
                prop_assert!(b1 == b || b1 == -b);
                match way {
                    Way::Short => prop_assert!(quat::dot(a, b1) >= 0.0),
                    Way::Long => prop_assert!(quat::dot(a, b1) <= 0.0),
                }
                prop_assert_eq!(slerp(a, b, 0.0, way), a);
                prop_assert_eq!(slerp(a, b, 1.0, way), b1);
                prop_assert_eq!(nlerp(a, b, 0.0, way), a);
                prop_assert_eq!(nlerp(a, b, 1.0, way), b1);
            }
        }

        #[test]
        fn unit_length(a in arb_unit_quat(), b in arb_unit_quat(), t in -0.5..1.5f64) {
            for way in Way::ALL {
                prop_assert!((quat::length(slerp(a, b, t, way)) - 1.0).abs() < 1e-14);
                prop_assert!((quat::length(nlerp(a, b, t, way)) - 1.0).abs() < 1e-14);
            }
        }

        #[test]
        fn non_unit_input_is_normalized(a in arb_quat(), b in arb_quat(), t in 0.0..1.0f64) {
            let (ua, ub) = (unit(a), unit(b));
            for way in Way::ALL {
                assert_close(wxyz(slerp(a, b, t, way)), wxyz(slerp(ua, ub, t, way)), 1e-14);
                assert_close(wxyz(nlerp(a, b, t, way)), wxyz(nlerp(ua, ub, t, way)), 1e-14);
            }
        }

        #[test]
        fn constant_angular_speed(a in arb_unit_quat(), b in arb_unit_quat()) {
            for way in Way::ALL {
                let theta = arc(a, end_point(a, b, way));
                let h = 1.0 / 64.0;
                for i in 0..64 {
                    let t = f64::from(i) * h;
                    let step = quat::angle_between(slerp(a, b, t, way), slerp(a, b, t + h, way));
                    // Each step turns by 2θh, the rotation angle of a hypersphere arc θh.
                    prop_assert!((step - 2.0 * theta * h).abs() < 1e-12, "{} vs {}", step, 2.0 * theta * h);
                }
            }
        }

        #[test]
        fn slerp_on_the_great_circle(a in arb_unit_quat(), b in arb_unit_quat(), t in 0.0..1.0f64) {
            // arc(a, q) + arc(q, b') = arc(a, b') only on the shorter great-circle arc from a to
            // b', and the split is t : 1 - t.
            for way in Way::ALL {
                let b1 = end_point(a, b, way);
                let theta = arc(a, b1);
                if PI - theta < 1e-3 {
                    continue; // through b' ≈ -a the circle is a choice, checked elsewhere
                }
                let q = slerp(a, b, t, way);
                prop_assert!((arc(a, q) - t * theta).abs() < 1e-12);
                prop_assert!((arc(q, b1) - (1.0 - t) * theta).abs() < 1e-12);
            }
        }

        #[test]
        fn agrees_with_glam(a in arb_unit_quat(), b in arb_unit_quat(), t in 0.0..1.0f64) {
            let ours = slerp(a, b, t, Way::Short);
            let glam = a.slerp(b, t);
            assert_close(wxyz(ours), wxyz(glam), 1e-10);
            // glam's slerp_long keeps b as given, which is our long way when dot(a, b) < 0.
            if quat::dot(a, b) < -1e-3 {
                assert_close(wxyz(slerp(a, b, t, Way::Long)), wxyz(a.slerp_long(b, t)), 1e-10);
            }
        }

        #[test]
        fn lerp_norm_is_cos_half_angle(a in arb_unit_quat(), b in arb_unit_quat()) {
            let m = lerp(a, b, 0.5);
            let theta = arc(a, b); // acos(dot(a, b)), without absolute value
            prop_assert!((quat::length(m) - (theta / 2.0).cos()).abs() < 1e-15);
            if arc(a, b) > 1e-6 {
                prop_assert!(quat::length(m) < 1.0);
            }
        }

        #[test]
        fn small_rotations_about_an_axis(axis in arb_dir(), angle in -3.0..3.0f64, t in 0.0..1.0f64) {
            // slerp from 1 to a rotation about `axis` is the rotation by t·angle about it.
            let q = slerp(DQuat::IDENTITY, rot(axis, angle), t, Way::Short);
            assert_close(wxyz(q), wxyz(rot(axis, t * angle)), 1e-14);
        }
    }
}
