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
}

crate::words::words!(Way { Way::Short => "short", Way::Long => "long" });

impl Method {
    pub const ALL: [Method; 3] = [Method::Slerp, Method::Nlerp, Method::Lerp];
}

crate::words::words!(Method { Method::Slerp => "slerp", Method::Nlerp => "nlerp", Method::Lerp => "lerp" });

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

/// Below this length the direction from `a` towards `b'` on S³ (the part of `b'`
/// perpendicular to `a`) is rounding noise: the keys are opposite to the last digits, every
/// great circle through `a` passes through `b' = -a`, and [`slerp`] takes its fixed one.
///
/// Why `1e-14`: the keys' components are rounded to about `1.1e-16`, so the perpendicular part
/// is known to about `2e-16` absolutely; at `1e-14` its direction is still right to 2%, above
/// it to better than that (1e-10 at a length of 1e-6, where an earlier threshold gave up).
pub const UNDEFINED_CIRCLE: f64 = 1e-14;

/// Which great circle of S³ [`slerp`] follows from `a` to `b'`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Circle {
    /// The one great circle through `a` and `b'` (they are neither equal nor opposite).
    Through,
    /// `b'` is `a` to the last digits: the point does not move (it is [`nlerp`] there).
    Still,
    /// `b'` is `-a` to the last digits (only the long way from an orientation to itself): every
    /// great circle through `a` passes through `-a`, and the fixed one, the 360° turn about
    /// world Y, is taken.
    Fixed,
}

impl Circle {
    /// What the report says of it.
    #[must_use]
    pub const fn describe(self) -> &'static str {
        match self {
            Circle::Through => "the great circle through a and b'",
            Circle::Still => "none: a and b' are the same point",
            Circle::Fixed => "the turn about world Y: a and b' are opposite, so every great circle through a passes through b'",
        }
    }
}

/// The unit direction of `b1` seen from `a` on S³ (the part of `b1` perpendicular to `a`), or
/// `None` when it is shorter than [`UNDEFINED_CIRCLE`]. On the far side of S³ it is computed
/// from `d = a + b1`, small and exact there, as `d - (a·d) a` (equal to `b1 - (a·b1) a` for a
/// unit `a`), so no two numbers near 1 are subtracted.
fn towards(a: DQuat, b1: DQuat) -> Option<DQuat> {
    let dot = quat::dot(a, b1);
    let p = if dot < 0.0 {
        let d = b1 + a;
        d - a * quat::dot(a, d)
    } else {
        b1 - a * dot
    };
    let len = quat::length(p);
    (len > UNDEFINED_CIRCLE && len.is_finite()).then(|| p * (1.0 / len))
}

/// The circle [`slerp`] follows between `a` and `b` the `way` asked.
#[must_use]
pub fn circle(a: DQuat, b: DQuat, way: Way) -> Circle {
    let b1 = end_point(a, b, way);
    let a = unit(a);
    if hypersphere_angle(a, b1) < SMALL_ANGLE {
        Circle::Still
    } else if towards(a, b1).is_none() {
        Circle::Fixed
    } else {
        Circle::Through
    }
}

/// The hypersphere angle `θ` from `a` to the end `b'` the `way` asks for, in `[0, π]`: slerp
/// turns the camera by `2θ` (the long way, more than 180°).
#[must_use]
pub fn arc(a: DQuat, b: DQuat, way: Way) -> f64 {
    hypersphere_angle(unit(a), end_point(a, b, way))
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
/// the result. On the far side (`θ > 90°`, the long way) the same point is computed as
/// `cos(tθ) a + sin(tθ) v`, with `v` the unit direction of `b'` seen from `a` ([`towards`]):
/// the lecture's weights grow like `1 / sin θ` there and would cancel each other's rounding
/// into the result. Two cases are handled apart ([`circle`]):
/// - `θ < SMALL_ANGLE` (the keys are nearly the same point): [`nlerp`], indistinguishable there;
/// - `b'` is `-a` to the last digits ([`UNDEFINED_CIRCLE`]; only the long way from an
///   orientation to itself): every great circle through `a` passes through `-a`, so the arc is
///   not unique. This one takes a fixed one, the full 360° turn about the world Y axis (the
///   turntable): `cos(πt) a + sin(πt) (j a)`, where `j a` is perpendicular to `a` on S³ (plus
///   `(1 - cos πt)/2 · (a + b')`, a correction that makes it end exactly at `b'`).
#[must_use]
pub fn slerp(a: DQuat, b: DQuat, t: f64, way: Way) -> DQuat {
    let b1 = end_point(a, b, way);
    let a = unit(a);
    let theta = hypersphere_angle(a, b1);
    if theta < SMALL_ANGLE {
        return chord_point(a, b1, t).unwrap_or(a);
    }
    if theta > 0.5 * PI {
        let Some(v) = towards(a, b1) else { return full_turn(a, b1, t) };
        if t == 1.0 {
            return b1;
        }
        return unit(a * (t * theta).cos() + v * (t * theta).sin());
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
/// For opposite keys (`b' = -a`, the long way from an orientation to itself) the chord runs
/// through the origin: nlerp stays at `a` until `t = 1/2` and is `-a` after it, the same
/// orientation, and it is what the formula says. Only at the origin itself (`t = 1/2` exactly)
/// has the chord no direction; there the fixed great circle of [`slerp`] gives the point.
#[must_use]
pub fn nlerp(a: DQuat, b: DQuat, t: f64, way: Way) -> DQuat {
    let b1 = end_point(a, b, way);
    let a = unit(a);
    chord_point(a, b1, t).unwrap_or_else(|| full_turn(a, b1, t))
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
/// unit of `t`, from the derivative (not a difference: a difference quotient steps over the
/// instant where lerp spins through a full turn and reports a fraction of its speed):
/// - slerp: the constant `2θ` (θ the hypersphere angle from `a` to `b'`), `2π` on the fixed
///   circle of opposite keys;
/// - nlerp and lerp follow `q = p / |p|` for the chord `p(t) = (1 - t) a + t b'` (lerp: `b`,
///   unnormalized and unflipped); a unit quaternion moving at `q̇` turns at `2 |q̇|`, and
///   `q̇ = (ṗ - q (q·ṗ)) / |p|`, so the speed is `2 |ṗ⊥| / |p|`, with `ṗ = b' - a` and `ṗ⊥` its
///   part perpendicular to `p`. Near the origin it grows like `1 / |p|`: for keys `ε` from
///   opposite, lerp spins at about `8 / ε` there.
///
/// `None` where it is not defined: the chord through the origin (nlerp between opposite keys at
/// `t = 1/2`, lerp between `a` and `-a` at `t = 1/2`). Never NaN for finite input.
#[must_use]
pub fn angular_speed(method: Method, a: DQuat, b: DQuat, t: f64, way: Way) -> Option<f64> {
    let speed = match method {
        Method::Slerp => match circle(a, b, way) {
            Circle::Fixed => Some(2.0 * PI),
            Circle::Still => chord_speed(unit(a), end_point(a, b, way), t),
            Circle::Through => Some(2.0 * arc(a, b, way)),
        },
        Method::Nlerp => chord_speed(unit(a), end_point(a, b, way), t),
        Method::Lerp => chord_speed(a, b, t),
    };
    speed.filter(|s| s.is_finite())
}

/// `2 |ṗ⊥| / |p|` for the chord `p(t) = (1 - t) a + t b` (see [`angular_speed`]).
fn chord_speed(a: DQuat, b: DQuat, t: f64) -> Option<f64> {
    let p = a * (1.0 - t) + b * t;
    let n = quat::length(p);
    if !(n > 0.0 && n.is_finite()) {
        return None;
    }
    let q = p * (1.0 / n);
    let dp = b - a;
    let perp = dp - q * quat::dot(q, dp);
    Some(2.0 * quat::length(perp) / n)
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
        assert_eq!(Method::parse("SLERP"), Some(Method::Slerp));
        assert_eq!(Method::parse(" slerp"), None, "the state parser trims; a word is a word");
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
        let speed = angular_speed(Method::Slerp, a, b, 0.3, Way::Long).unwrap();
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
        let at = |t| angular_speed(Method::Nlerp, a, b, t, Way::Short).unwrap();
        let (s0, s_mid) = (at(0.0), at(0.5));
        assert!((s_mid / s0 - 4.0 / 3.0).abs() < 1e-6, "{s0} {s_mid}");
        assert!((s0 - 2.0 * 60f64.to_radians().sin()).abs() < 1e-6);
        // Both nlerp and lerp have that same speed profile (the same chord), but slerp not.
        let lerp_mid = angular_speed(Method::Lerp, a, b, 0.5, Way::Short).unwrap();
        assert!((lerp_mid - s_mid).abs() < 1e-6);
        let sl = |t| angular_speed(Method::Slerp, a, b, t, Way::Short).unwrap();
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

    #[test]
    fn the_long_way_between_nearly_opposite_keys_takes_their_great_circle() {
        // Issue 9: a = 1, b = -1 + 1e-6 i (normalized), t = 0.3, the long way: the one great
        // circle through them is the turn about X, not the fixed turn about Y.
        let a = DQuat::IDENTITY;
        for eps in [1e-6, 1e-7, 1e-9, 1e-12] {
            let b = quat::normalize(quat::from_wxyz([-1.0, eps, 0.0, 0.0])).unwrap();
            assert_eq!(circle(a, b, Way::Long), Circle::Through, "{eps}");
            let theta = PI - eps.atan();
            let want = [(0.3 * theta).cos(), (0.3 * theta).sin(), 0.0, 0.0];
            assert_close(wxyz(slerp(a, b, 0.3, Way::Long)), want, 1e-9f64.max(1e-15 / eps));
            assert!((angular_speed(Method::Slerp, a, b, 0.3, Way::Long).unwrap() - 2.0 * theta).abs() < 1e-12);
        }
        // Exactly opposite: the fixed circle, and the report says why.
        assert_eq!(circle(a, -a, Way::Long), Circle::Fixed);
        assert_eq!(circle(a, a, Way::Long), Circle::Fixed);
        assert_eq!(circle(a, -a, Way::Short), Circle::Still);
        assert_eq!(angular_speed(Method::Slerp, a, a, 0.3, Way::Long), Some(2.0 * PI));
    }

    #[test]
    fn nlerp_between_opposite_keys_is_the_formula_not_a_great_circle() {
        // normalize((1 - t) a + t b') with b' = -a: a until t = 1/2, -a after it; it does not move.
        let (a, minus) = (DQuat::IDENTITY, -DQuat::IDENTITY);
        assert_eq!(nlerp(a, minus, 0.3, Way::Long), a);
        assert_eq!(nlerp(a, a, 0.7, Way::Long), minus);
        assert!(angular_speed(Method::Nlerp, a, minus, 0.3, Way::Long).unwrap() < 1e-12);
        assert_eq!(angular_speed(Method::Nlerp, a, minus, 0.5, Way::Long), None, "undefined at the origin only");
        assert!(quat::is_finite(nlerp(a, minus, 0.5, Way::Long)));
    }

    #[test]
    fn lerp_spins_at_8_over_epsilon_through_nearly_the_origin() {
        // The registry's nearly opposite key state: the chord passes 5e-7 from the origin.
        let n = |c| quat::normalize(quat::from_wxyz(c)).unwrap();
        let (a, b) = (n([-0.6, 0.0, 0.8, 0.0]), n([0.6, 1e-6, -0.8, 0.0]));
        let speed = angular_speed(Method::Lerp, a, b, 0.5, Way::Short).unwrap();
        assert!((speed / (8.0 / 1e-6) - 1.0).abs() < 1e-6, "{speed}");
        assert!((speed.to_degrees() - 4.58e8).abs() < 0.01e8);
        // The derivative agrees with a fine difference where the speed is smooth.
        let (s0, s1) = (lerp(a, b, 0.2 - 1e-7), lerp(a, b, 0.2 + 1e-7));
        let diff = quat::angle_between(unit(s0), unit(s1)) / 2e-7;
        assert!((angular_speed(Method::Lerp, a, b, 0.2, Way::Short).unwrap() / diff - 1.0).abs() < 1e-5);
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
        assert_eq!(angular_speed(Method::Lerp, a, -a, 0.5, Way::Short), None, "lerp through the origin");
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
        fn slerp_and_nlerp_follow_the_great_circle_of_nearly_opposite_or_equal_keys(
            a in arb_unit_quat(), c in arb_unit_quat(), log_delta in -12.0..-3.0f64, opposite in any::<bool>(), t in 0.0..=1.0f64,
        ) {
            // An exact unit v perpendicular to a, and b' = cos θ a + sin θ v at θ = δ or π − δ.
            let v = unit(c - a * quat::dot(a, c));
            prop_assume!((quat::length(c - a * quat::dot(a, c))) > 0.1);
            let delta = 10f64.powf(log_delta);
            let theta = if opposite { PI - delta } else { delta };
            let b = unit(a * theta.cos() + v * theta.sin());
            let way = if opposite { Way::Long } else { Way::Short };
            let tol = 1e-9f64.max(1e-15 / delta);
            let on_circle = |q: DQuat| {
                // The distance of q from the plane of a and v, and q stays unit.
                let inplane = a * quat::dot(a, q) + v * quat::dot(v, q);
                quat::length(q - inplane)
            };
            let s = slerp(a, b, t, way);
            prop_assert!(on_circle(s) < tol, "slerp off the circle by {}", on_circle(s));
            let want = unit(a * (t * theta).cos() + v * (t * theta).sin());
            prop_assert!(quat::length(s - want) < tol, "slerp {:?} vs {:?}", s, want);
            let n = nlerp(a, b, t, way);
            prop_assert!(on_circle(n) < tol, "nlerp off the circle by {}", on_circle(n));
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
