//! Quaternion operations exactly as the lecture writes them, on glam's `DQuat`.
//!
//! glam stores a quaternion as `(x, y, z, w)`; the lecture, the UI and the state format write
//! `[w, x, y, z]`. [`to_wxyz`] and [`from_wxyz`] are the only places that reorder.
//!
//! The functions spell the lecture's formulas out (rather than calling glam) so that the
//! demo shows the maths it teaches; the tests check every one against glam.

use glam::{DMat3, DQuat, DVec3};

/// `[w, x, y, z]`, the lecture's order.
#[must_use]
pub fn to_wxyz(q: DQuat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

/// A quaternion from `[w, x, y, z]`, the lecture's order.
#[must_use]
pub fn from_wxyz([w, x, y, z]: [f64; 4]) -> DQuat {
    DQuat::from_xyzw(x, y, z, w)
}

/// Length `sqrt(w² + x² + y² + z²)`.
#[must_use]
pub fn length(q: DQuat) -> f64 {
    dot(q, q).sqrt()
}

/// `q / |q|`, or `None` when `q` is zero or not finite (no direction to keep).
#[must_use]
pub fn normalize(q: DQuat) -> Option<DQuat> {
    let len = length(q);
    if !len.is_finite() || len == 0.0 {
        return None;
    }
    // Dividing by a length that is already 1 within rounding would move the last bits of an
    // already-normalized input; leaving it alone makes normalization idempotent, which the
    // state format relies on (parse then print is the identity).
    if (len - 1.0).abs() <= 4.0 * f64::EPSILON {
        return Some(q);
    }
    Some(DQuat::from_xyzw(q.x / len, q.y / len, q.z / len, q.w / len))
}

/// `dot(q1, q2) = w1 w2 + x1 x2 + y1 y2 + z1 z2 = |q1| |q2| cos(angle on the hypersphere)`.
#[must_use]
pub fn dot(a: DQuat, b: DQuat) -> f64 {
    a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z
}

/// `q* = (w, -x, -y, -z)`.
#[must_use]
pub fn conjugate(q: DQuat) -> DQuat {
    DQuat::from_xyzw(-q.x, -q.y, -q.z, q.w)
}

/// `q⁻¹ = q* / |q|²` (equal to the conjugate for a unit quaternion), or `None` for zero.
#[must_use]
pub fn inverse(q: DQuat) -> Option<DQuat> {
    let n2 = dot(q, q);
    if !n2.is_finite() || n2 == 0.0 {
        return None;
    }
    let c = conjugate(q);
    Some(DQuat::from_xyzw(c.x / n2, c.y / n2, c.z / n2, c.w / n2))
}

/// The Hamilton product `q1 q2`, with the lecture's four component formulas.
#[must_use]
pub fn hamilton(q1: DQuat, q2: DQuat) -> DQuat {
    let [w1, x1, y1, z1] = to_wxyz(q1);
    let [w2, x2, y2, z2] = to_wxyz(q2);
    from_wxyz([
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ])
}

/// The commutator `q1 q2 - q2 q1`, which is `2 (0, v1 × v2)`: two quaternions commute exactly
/// when their vector parts are parallel (ERRATA point 2: non-commutative, not anti-commutative).
#[must_use]
pub fn commutator(q1: DQuat, q2: DQuat) -> DQuat {
    hamilton(q1, q2) - hamilton(q2, q1)
}

/// `q = [cos(θ/2), sin(θ/2) v]`: the rotation by `angle` radians about `axis` (normalized
/// here). `None` when the axis is zero or not finite, or the angle is not finite.
#[must_use]
pub fn from_axis_angle(axis: DVec3, angle: f64) -> Option<DQuat> {
    let len = axis.length();
    if !len.is_finite() || len == 0.0 || !angle.is_finite() {
        return None;
    }
    let v = axis / len;
    let (s, c) = (angle * 0.5).sin_cos();
    Some(from_wxyz([c, s * v.x, s * v.y, s * v.z]))
}

/// Axis and angle (radians, in `[0, 2π]`) of a unit quaternion. The sign is kept: `-q` gives
/// `2π - θ` about the opposite axis... which is the same rotation, the double cover.
/// When the rotation angle is 0 or 2π the axis is arbitrary and reported as +X.
///
/// `θ = 2 atan2(|v|, w)` is used instead of `2 acos(w)`: it equals it for unit `q` and keeps
/// full precision near 0 and 2π, where `acos` loses half of the digits.
#[must_use]
pub fn to_axis_angle(q: DQuat) -> (DVec3, f64) {
    let v = q.xyz();
    let s = v.length();
    let angle = 2.0 * s.atan2(q.w);
    if s == 0.0 || !s.is_finite() {
        return (DVec3::X, if q.w < 0.0 { std::f64::consts::TAU } else { 0.0 });
    }
    (v / s, angle)
}

/// The lecture's quaternion-to-matrix formula (the upper 3x3 of its 4x4).
///
/// ```text
/// | w²+x²-y²-z²   2xy-2wz       2xz+2wy     |
/// | 2xy+2wz       w²-x²+y²-z²   2yz-2wx     |
/// | 2xz-2wy       2yz+2wx       w²-x²-y²+z² |
/// ```
/// This is a rotation only when `|q| = 1` (ERRATA point 6): for other `q` it is `|q|²` times
/// a rotation. Normalize first if a rotation is wanted.
#[must_use]
pub fn to_matrix(q: DQuat) -> DMat3 {
    let [w, x, y, z] = to_wxyz(q);
    // glam's matrices are column-major: each DVec3 below is a column of the slide's matrix.
    DMat3::from_cols(
        DVec3::new(w * w + x * x - y * y - z * z, 2.0 * x * y + 2.0 * w * z, 2.0 * x * z - 2.0 * w * y),
        DVec3::new(2.0 * x * y - 2.0 * w * z, w * w - x * x + y * y - z * z, 2.0 * y * z + 2.0 * w * x),
        DVec3::new(2.0 * x * z + 2.0 * w * y, 2.0 * y * z - 2.0 * w * x, w * w - x * x - y * y + z * z),
    )
}

/// The rotation angle (radians, `[0, π]`) between two orientations:
/// `2 acos(|dot(q1, q2)|)` for unit quaternions (ERRATA point 5: the absolute value makes
/// q and -q the same orientation, angle 0 rather than 360°).
///
/// Computed as `4 atan2(|a - b'|, |a + b'|)` with `b' = ±b` on the side of `a`: the same value
/// (for unit vectors at hypersphere angle φ, `|a-b'| = 2 sin(φ/2)` and `|a+b'| = 2 cos(φ/2)`),
/// without the lost digits of `acos` near 1. Inputs are normalized first.
#[must_use]
pub fn angle_between(q1: DQuat, q2: DQuat) -> f64 {
    let (Some(a), Some(b)) = (normalize(q1), normalize(q2)) else {
        return 0.0;
    };
    let b = if dot(a, b) < 0.0 { -b } else { b };
    4.0 * length(a - b).atan2(length(a + b))
}

/// `q_new * q`: apply `q_new` in the world frame, after `q` (the lecture's
/// `q_total = q_new * q_original`).
#[must_use]
pub fn compose_world(q: DQuat, q_new: DQuat) -> DQuat {
    hamilton(q_new, q)
}

/// `q * q_new`: apply `q_new` in the object's own (local) frame.
#[must_use]
pub fn compose_local(q: DQuat, q_new: DQuat) -> DQuat {
    hamilton(q, q_new)
}

/// Rotate a vector by a unit quaternion: `q (0, v) q*`.
#[must_use]
pub fn rotate(q: DQuat, v: DVec3) -> DVec3 {
    hamilton(hamilton(q, DQuat::from_xyzw(v.x, v.y, v.z, 0.0)), conjugate(q)).xyz()
}

/// True when all four components are finite.
#[must_use]
pub fn is_finite(q: DQuat) -> bool {
    q.x.is_finite() && q.y.is_finite() && q.z.is_finite() && q.w.is_finite()
}

/// A rotation as its axis and angle in degrees, as the report writes it (`{ axis, angle_deg }`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisAngle {
    pub axis: [f64; 3],
    pub angle_deg: f64,
}

impl AxisAngle {
    /// [`to_axis_angle`] of `q`, in degrees.
    #[must_use]
    pub fn of(q: DQuat) -> AxisAngle {
        let (axis, angle) = to_axis_angle(q);
        AxisAngle { axis: axis.to_array(), angle_deg: angle.to_degrees() }
    }

    /// `{ axis, angle_deg }`.
    #[must_use]
    pub fn to_json(&self) -> crate::json::Json {
        use crate::json::Json;
        Json::obj([("axis", Json::nums(&self.axis)), ("angle_deg", Json::Num(self.angle_deg))])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{arb_quat, arb_unit_quat, assert_close};
    use proptest::prelude::*;

    const I: DQuat = DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0);
    const J: DQuat = DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0);
    const K: DQuat = DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0);
    const ONE: DQuat = DQuat::IDENTITY;

    #[test]
    fn the_nine_products_of_i_j_k() {
        // ERRATA point 1: kj = -i (the slide says -j).
        let table = [(I, I, -ONE), (J, J, -ONE), (K, K, -ONE), (I, J, K), (J, K, I), (K, I, J), (J, I, -K), (K, J, -I), (I, K, -J)];
        for (a, b, want) in table {
            assert_eq!(hamilton(a, b), want, "{a:?} * {b:?}");
        }
        assert_eq!(hamilton(hamilton(I, J), K), -ONE, "ijk = -1");
    }

    #[test]
    fn slide_wrong_kj_is_not_minus_j() {
        assert_ne!(hamilton(K, J), -J);
    }

    #[test]
    fn axis_angle_examples() {
        let q = from_axis_angle(DVec3::Y, std::f64::consts::FRAC_PI_2).unwrap();
        assert_close(to_wxyz(q), [0.5f64.sqrt(), 0.0, 0.5f64.sqrt(), 0.0], 1e-15);
        assert_eq!(from_axis_angle(DVec3::ZERO, 1.0), None);
        assert_eq!(to_axis_angle(ONE), (DVec3::X, 0.0));
        assert_eq!(to_axis_angle(-ONE).1, std::f64::consts::TAU);
    }

    #[test]
    fn zero_has_no_normal_or_inverse() {
        assert_eq!(normalize(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), None);
        assert_eq!(inverse(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), None);
        assert_eq!(normalize(DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)), None);
    }

    #[test]
    fn angle_between_q_and_minus_q_is_zero() {
        let q = from_axis_angle(DVec3::new(1.0, 2.0, 3.0), 1.0).unwrap();
        assert!(angle_between(q, -q) < 1e-15);
        // ...whereas 2 acos(dot) without the absolute value says 360°.
        assert_close([2.0 * dot(q, -q).clamp(-1.0, 1.0).acos()], [std::f64::consts::TAU], 1e-7);
    }

    #[test]
    fn composition_frames() {
        // A camera yawed 90° about world Y, then pitched by 90° "about X":
        // in the world frame the pitch is about world X, in the local frame about the camera's X.
        let yaw = from_axis_angle(DVec3::Y, std::f64::consts::FRAC_PI_2).unwrap();
        let pitch = from_axis_angle(DVec3::X, std::f64::consts::FRAC_PI_2).unwrap();
        let local_x = rotate(yaw, DVec3::X);
        let world = compose_world(yaw, pitch);
        let local = compose_local(yaw, pitch);
        // Local: the camera's own X axis is unchanged by a rotation about it.
        assert_close(rotate(local, DVec3::X).to_array(), local_x.to_array(), 1e-15);
        // World: world X is the rotation axis, so the camera's X (= -Z world) goes to +Y.
        assert_close(rotate(world, DVec3::X).to_array(), [0.0, 1.0, 0.0], 1e-15);
    }

    proptest! {
        #[test]
        fn hamilton_equals_glam(a in arb_quat(), b in arb_quat()) {
            let ours = hamilton(a, b);
            let glam = a * b;
            let scale = 1.0 + length(a) * length(b);
            assert_close(to_wxyz(ours), to_wxyz(glam), 1e-12 * scale);
        }

        #[test]
        fn commutator_is_twice_the_cross_product(a in arb_quat(), b in arb_quat()) {
            let c = commutator(a, b);
            let want = 2.0 * a.xyz().cross(b.xyz());
            let scale = 1.0 + length(a) * length(b);
            assert_close(to_wxyz(c), [0.0, want.x, want.y, want.z], 1e-12 * scale);
        }

        #[test]
        fn matrix_equals_glam(q in arb_unit_quat()) {
            let ours = to_matrix(q);
            let glam = DMat3::from_quat(q);
            assert_close(ours.to_cols_array(), glam.to_cols_array(), 1e-14);
        }

        #[test]
        fn matrix_of_non_unit_is_scaled_rotation(q in arb_quat()) {
            let n2 = dot(q, q);
            let m = to_matrix(q);
            let r = DMat3::from_quat(normalize(q).unwrap());
            assert_close(m.to_cols_array(), (r * n2).to_cols_array(), 1e-12 * (1.0 + n2));
        }

        #[test]
        fn normalize_gives_unit_and_is_idempotent(q in arb_quat()) {
            let n = normalize(q).unwrap();
            prop_assert!((length(n) - 1.0).abs() < 1e-15);
            prop_assert_eq!(normalize(n), Some(n));
        }

        #[test]
        fn inverse_is_inverse(q in arb_quat()) {
            let p = hamilton(q, inverse(q).unwrap());
            assert_close(to_wxyz(p), [1.0, 0.0, 0.0, 0.0], 1e-12);
        }

        #[test]
        fn axis_angle_round_trip(q in arb_unit_quat()) {
            let (axis, angle) = to_axis_angle(q);
            prop_assert!((0.0..=std::f64::consts::TAU).contains(&angle));
            prop_assert!((axis.length() - 1.0).abs() < 1e-12);
            let back = from_axis_angle(axis, angle).unwrap();
            assert_close(to_wxyz(back), to_wxyz(q), 1e-12);
        }

        #[test]
        fn axis_angle_equals_glam(axis in crate::test_util::arb_dir(), angle in -10.0..10.0f64) {
            let ours = from_axis_angle(axis, angle).unwrap();
            let glam = DQuat::from_axis_angle(axis, angle);
            assert_close(to_wxyz(ours), to_wxyz(glam), 1e-14);
        }

        #[test]
        fn angle_between_matches_the_lecture_formula(a in arb_unit_quat(), b in arb_unit_quat()) {
            let lecture = 2.0 * dot(a, b).abs().min(1.0).acos();
            let ours = angle_between(a, b);
            prop_assert!((0.0..=std::f64::consts::PI + 1e-15).contains(&ours));
            prop_assert!((ours - lecture).abs() < 1e-6, "{} vs {}", ours, lecture);
            // And with glam's angle_between, which is the same quantity.
            prop_assert!((ours - a.angle_between(b)).abs() < 1e-6);
        }

        #[test]
        fn rotate_equals_glam(q in arb_unit_quat(), v in crate::test_util::arb_vec3()) {
            assert_close(rotate(q, v).to_array(), (q * v).to_array(), 1e-12 * (1.0 + v.length()));
        }

        #[test]
        fn unit_products_stay_unit(a in arb_unit_quat(), b in arb_unit_quat()) {
            prop_assert!((length(hamilton(a, b)) - 1.0).abs() < 1e-14);
            prop_assert!((length(compose_world(a, b)) - 1.0).abs() < 1e-14);
            prop_assert!((length(compose_local(a, b)) - 1.0).abs() < 1e-14);
        }
    }
}
