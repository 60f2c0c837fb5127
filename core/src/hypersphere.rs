//! The hypersphere S³ of unit quaternions, seen through a stereographic projection
//! (ERRATA point 10: an arc of `x` on S³ is a rotation by `2x`, and `q`, `-q` are the same
//! rotation; the picture must show both).
//!
//! The projection is from the pole `-1 = [w, x, y, z] = [-1, 0, 0, 0]` (the 360° turn) onto the
//! 3-space `w = 0`: the point `s` where the line from the pole through `q` meets `w = 0`. That
//! line is `-1 + λ (q + 1)`, whose `w` is `-1 + λ (1 + w)`, zero for `λ = 1 / (1 + w)`, so
//!
//! ```text
//! s = (x, y, z) / (1 + w),      and back:  w = (1 - |s|²) / (1 + |s|²),  v = 2 s / (1 + |s|²).
//! ```
//!
//! What the picture shows, for `q = [cos(α/2), sin(α/2) u]` (a rotation by `α` about `u`):
//! `s = tan(α/4) u`. So the identity is the origin, every rotation by `α` lies on the sphere
//! of radius `tan(α/4)` ([`shell_radius`]), the 180° rotations on the unit sphere, and the
//! angle keeps growing past 180° (`w < 0`) out to infinity at 360° (`q = -1`). The two
//! quaternions `q` and `-q` of one rotation land at `s` and `-s / |s|²` ([`antipode`]):
//! inversion in the unit sphere followed by a point reflection, one inside and one outside the
//! unit sphere (both on it for 180° rotations).
//!
//! Stereographic projection maps circles of S³ to circles or lines (great circles through the
//! pole become lines), and [`project_r4`], the same central projection of all of R⁴, maps lines
//! to lines: the naive lerp's chord shows as a straight segment.
//!
//! 4-vectors ([`DVec4`]) are laid out as glam stores a quaternion: `DVec4::new(x, y, z, w)`,
//! i.e. `DVec4::from(q)`.

use glam::{DQuat, DVec3, DVec4};

use crate::interp::{self, Way};
use crate::quat;

/// Where a quaternion lands in the projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stereo {
    Finite(DVec3),
    /// The projection's pole q = -1 (a full 360° turn) has no image point.
    Infinity,
}

impl Stereo {
    /// The image point, or `None` for [`Stereo::Infinity`].
    #[must_use]
    pub fn finite(self) -> Option<DVec3> {
        match self {
            Stereo::Finite(s) => Some(s),
            Stereo::Infinity => None,
        }
    }

    /// True for [`Stereo::Infinity`].
    #[must_use]
    pub fn is_infinity(self) -> bool {
        self == Stereo::Infinity
    }
}

/// A finite point, or [`Stereo::Infinity`] when the value overflowed (or is not finite).
fn finite_or_infinity(s: DVec3) -> Stereo {
    if s.is_finite() { Stereo::Finite(s) } else { Stereo::Infinity }
}

/// `s / |s|²` without overflowing or underflowing `|s|²` (scaled by the largest component);
/// `None` for `s = 0` or when the result does not fit in an `f64`.
fn invert_radius(s: DVec3) -> Option<DVec3> {
    let k = s.abs().max_element();
    if k == 0.0 || !k.is_finite() {
        return None;
    }
    let u = s / k; // largest component ±1, |u|² in [1, 3]
    let r = u / u.length_squared() / k;
    r.is_finite().then_some(r)
}

/// The stereographic image `s = (x, y, z) / (1 + w)` of the orientation `q` (normalized first;
/// a zero or non-finite `q` is projected as it is by [`project_r4`]).
///
/// `q = -1` exactly is [`Stereo::Infinity`], never NaN. For `w < 0` the value is computed as
/// `s = (1 - w) v / |v|²`, which equals `v / (1 + w)` on S³ (multiply by `(1 - w)/(1 - w)` and
/// use `1 - w² = |v|²`): near the pole `1 + w` cancels catastrophically (for `|v| = 1e-8` it
/// is about `5e-17`, below the rounding of `w`, and a naive division would return infinity or
/// garbage), whereas `1 - w ≈ 2` and `|v|²` keep their digits. So a `q` within rounding of -1
/// but not equal to it gets its true, huge but finite image (`|s| ≈ 2 / |v|`); only when that
/// overflows an `f64` (`|v|` below about `1e-308`) is it reported as `Infinity`.
#[must_use]
pub fn stereographic(q: DQuat) -> Stereo {
    let Some(q) = quat::normalize(q) else {
        return project_r4(DVec4::from(q));
    };
    let v = q.xyz();
    if q.w >= 0.0 {
        return Stereo::Finite(v / (1.0 + q.w));
    }
    match invert_radius(v) {
        // (1 - w) v / |v|²
        Some(r) => finite_or_infinity(r * (1.0 - q.w)),
        None => Stereo::Infinity,
    }
}

/// The central projection of any point `p = DVec4::new(x, y, z, w)` of R⁴ from the pole
/// `(w = -1, 0, 0, 0)` onto `w = 0`: `(x, y, z) / (1 + w)`, the formula of [`stereographic`]
/// without assuming `|p| = 1`. A central projection (a perspective seen from the pole) maps
/// lines to lines, so a chord between two unit quaternions (what [`interp::lerp`] walks)
/// becomes the straight segment between their images.
///
/// Points with `w = -1` (the hyperplane through the pole, parallel to the image space) and
/// non-finite points are [`Stereo::Infinity`], as is any image too large for an `f64`. Points
/// with `w < -1` (never on S³ nor on a chord of it) project through the pole to the far side.
/// Unlike [`stereographic`] this is the plain division, so for unit points near the pole it has
/// fewer correct digits.
#[must_use]
pub fn project_r4(p: DVec4) -> Stereo {
    let denom = 1.0 + p.w;
    if !p.is_finite() || denom == 0.0 {
        return Stereo::Infinity;
    }
    finite_or_infinity(p.truncate() / denom)
}

/// The unit quaternion with image `s`: `w = (1 - |s|²) / (1 + |s|²)`, `v = 2 s / (1 + |s|²)`.
///
/// For `|s| > 1` the same fractions are evaluated divided through by `|s|²`, in terms of
/// `s / |s|²` (see [`antipode`]): `w = (1/|s|² - 1) / (1/|s|² + 1)`, so that a huge `s` (near the
/// pole) neither overflows `|s|²` nor loses `v`. A non-finite `s` (a point at infinity) gives
/// the pole `-1`.
#[must_use]
pub fn inverse_stereographic(s: DVec3) -> DQuat {
    if !s.is_finite() {
        return -DQuat::IDENTITY;
    }
    let r2 = s.length_squared();
    if r2 <= 1.0 {
        let d = 1.0 + r2;
        let v = s * (2.0 / d);
        return DQuat::from_xyzw(v.x, v.y, v.z, (1.0 - r2) / d);
    }
    // |s| > 1: with u = s / |s|² (|u| < 1), 1/|s|² = |u|², and s / |s|² = u.
    let Some(u) = invert_radius(s) else {
        return -DQuat::IDENTITY;
    };
    let i2 = u.length_squared();
    let d = i2 + 1.0;
    let v = u * (2.0 / d);
    DQuat::from_xyzw(v.x, v.y, v.z, (i2 - 1.0) / d)
}

/// The image of -q given the image `s` of q: `-s / |s|²` (the origin and infinity swap).
///
/// Why: `-q = (-v, -w)` projects to `-v / (1 - w)`, and on S³ `(1 + w)(1 - w) = |v|²` gives
/// `|s|² = (1 - w) / (1 + w)`, so `-v / (1 - w) = -(v / (1 + w)) / |s|² = -s / |s|²`. The
/// radius `tan(α/4)` becomes `1 / tan(α/4) = tan((360° - α)/4)`: the same rotation the other
/// way round. An image too small to invert within `f64` goes to `Infinity`.
#[must_use]
pub fn antipode(s: Stereo) -> Stereo {
    match s {
        Stereo::Infinity => Stereo::Finite(DVec3::ZERO),
        Stereo::Finite(s) => match invert_radius(s) {
            Some(r) => Stereo::Finite(-r),
            None if !s.is_finite() => Stereo::Finite(DVec3::ZERO),
            None => Stereo::Infinity,
        },
    }
}

/// `|s|` of every rotation by `angle` radians: `|tan(angle / 4)|`.
///
/// `q = [cos(α/2), sin(α/2) u]` projects to `sin(α/2) / (1 + cos(α/2)) u = tan(α/4) u` (the
/// half-angle identity). With the quaternion's sign kept, `α` runs over `[0, 2π]`: 90° lies on
/// the shell `tan(22.5°) ≈ 0.414`, 180° on the unit sphere, 270° on `tan(67.5°) ≈ 2.414`.
/// A negative angle is the same rotation about the opposite axis, hence the absolute value;
/// the shells repeat every 4π (the period of the quaternion). At exactly 2π the result is the
/// f64 value of `tan(π/2)`, about `1.6e16`, not infinity, because `π/2` is not representable
/// (and that matches the image of `from_axis_angle(u, 2π)`, which is not exactly -1 either).
#[must_use]
pub fn shell_radius(angle: f64) -> f64 {
    (angle / 4.0).tan().abs()
}

/// `n` points (`n >= 2` includes both ends) along the short great-circle arc from `a` to `b`
/// (or `-b`, whichever is nearer `a`), evenly spaced: [`interp::slerp`] at `t = i / (n - 1)`.
/// `n = 1` gives `[a]` and `n = 0` nothing.
#[must_use]
pub fn great_circle(a: DQuat, b: DQuat, n: usize) -> Vec<DQuat> {
    arc(a, b, Way::Short, n)
}

/// [`great_circle`] for either [`Way`]: the long way covers the complementary arc from `a` to
/// the far one of `±b`.
#[must_use]
pub fn arc(a: DQuat, b: DQuat, way: Way, n: usize) -> Vec<DQuat> {
    match n {
        0 => Vec::new(),
        1 => vec![interp::slerp(a, b, 0.0, way)],
        _ => {
            let last = (n - 1) as f64;
            (0..n).map(|i| interp::slerp(a, b, i as f64 / last, way)).collect()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{arb_dir, arb_quat, arb_unit_quat, arb_vec3, assert_close};
    use proptest::prelude::*;
    use std::f64::consts::{PI, TAU};

    fn rot(axis: DVec3, angle: f64) -> DQuat {
        quat::from_axis_angle(axis, angle).unwrap()
    }

    fn fin(s: Stereo) -> DVec3 {
        s.finite().expect("finite image")
    }

    #[test]
    fn examples() {
        assert_eq!(stereographic(DQuat::IDENTITY), Stereo::Finite(DVec3::ZERO));
        assert_eq!(stereographic(-DQuat::IDENTITY), Stereo::Infinity);
        assert_eq!(project_r4(DVec4::new(0.0, 0.0, 0.0, -1.0)), Stereo::Infinity);
        assert_eq!(project_r4(DVec4::new(3.0, 0.0, 0.0, -1.0)), Stereo::Infinity);
        // 180° rotations (w = 0) land on the unit sphere, at their axis.
        for axis in [DVec3::X, DVec3::Y, DVec3::Z, DVec3::new(0.6, 0.0, -0.8)] {
            let q = DQuat::from_xyzw(axis.x, axis.y, axis.z, 0.0);
            assert_eq!(stereographic(q), Stereo::Finite(axis));
            assert_eq!(stereographic(-q), Stereo::Finite(-axis));
        }
        assert_eq!(inverse_stereographic(DVec3::ZERO), DQuat::IDENTITY);
        assert_eq!(inverse_stereographic(DVec3::Y), DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0));
        assert_eq!(inverse_stereographic(DVec3::new(f64::INFINITY, 0.0, 0.0)), -DQuat::IDENTITY);
        assert_eq!(antipode(Stereo::Finite(DVec3::ZERO)), Stereo::Infinity);
        assert_eq!(antipode(Stereo::Infinity), Stereo::Finite(DVec3::ZERO));
        assert_eq!(antipode(Stereo::Finite(DVec3::new(0.0, 2.0, 0.0))), Stereo::Finite(DVec3::new(0.0, -0.5, 0.0)));
        assert_eq!(Stereo::Infinity.finite(), None);
        assert!(Stereo::Infinity.is_infinity() && !Stereo::Finite(DVec3::ONE).is_infinity());
    }

    #[test]
    fn shells_of_90_and_270_degrees() {
        let r90 = (22.5f64).to_radians().tan();
        let r270 = (67.5f64).to_radians().tan();
        assert!((shell_radius(PI / 2.0) - r90).abs() < 1e-15);
        assert!((shell_radius(1.5 * PI) - r270).abs() < 1e-15);
        assert!((shell_radius(-PI / 2.0) - r90).abs() < 1e-15);
        assert_eq!(shell_radius(PI), (PI / 4.0).tan());
        for axis in [DVec3::X, DVec3::new(1.0, -2.0, 0.5)] {
            let s90 = fin(stereographic(rot(axis, PI / 2.0)));
            let s270 = fin(stereographic(rot(axis, 1.5 * PI)));
            assert!((s90.length() - r90).abs() < 1e-15);
            assert!((s270.length() - r270).abs() < 1e-14);
            assert_close(s90.normalize().to_array(), axis.normalize().to_array(), 1e-15);
            assert_close(s270.normalize().to_array(), axis.normalize().to_array(), 1e-15);
            // 270° about u is -(90° about -u): the antipode of that one's image.
            let other = antipode(stereographic(rot(-axis, PI / 2.0)));
            assert_close(fin(other).to_array(), s270.to_array(), 1e-14);
        }
        // 2π: a huge finite shell, matching the (not exactly -1) quaternion of a 2π turn.
        let q = rot(DVec3::Z, TAU);
        let s = fin(stereographic(q));
        assert!((s.length() / shell_radius(TAU) - 1.0).abs() < 1e-12, "{s} {}", shell_radius(TAU));
    }

    #[test]
    fn near_the_pole() {
        // Within rounding of -1 but not -1: finite and correct (|s| ≈ 2/|v|), not NaN or inf.
        for e in [1e-9, 1e-15, 1e-30, 1e-150, 1e-300] {
            let q = DQuat::from_xyzw(e, 0.0, 0.0, -1.0);
            let s = fin(stereographic(q));
            assert!((s.x * e / 2.0 - 1.0).abs() < 1e-15, "{e}: {s}");
            assert_eq!((s.y, s.z), (0.0, 0.0));
            // and back
            let back = inverse_stereographic(s);
            assert_close(quat::to_wxyz(back), [-1.0, e, 0.0, 0.0], 1e-15);
            assert!((back.x / e - 1.0).abs() < 1e-14);
        }
        // Too close for f64: infinity.
        assert_eq!(stereographic(DQuat::from_xyzw(1e-320, 0.0, 0.0, -1.0)), Stereo::Infinity);
        // Precision on the far side: 350° about Y, |s| = tan(87.5°).
        let s = fin(stereographic(rot(DVec3::Y, 350f64.to_radians())));
        assert!((s.y / 87.5f64.to_radians().tan() - 1.0).abs() < 1e-14);
    }

    #[test]
    fn lerp_chord_projects_to_a_segment() {
        let a = rot(DVec3::X, 2.0);
        let b = rot(DVec3::new(0.0, 1.0, 1.0), 4.0);
        let (sa, sb) = (fin(stereographic(a)), fin(stereographic(b)));
        for i in 0..=10 {
            let p = interp::lerp(a, b, f64::from(i) / 10.0);
            let s = fin(project_r4(DVec4::from(p)));
            // collinear with sa, sb
            let c = (s - sa).cross(sb - sa).length();
            assert!(c < 1e-12, "{c}");
        }
        // And project_r4 agrees with stereographic on S³.
        assert_close(fin(project_r4(DVec4::from(a))).to_array(), sa.to_array(), 1e-15);
    }

    #[test]
    fn great_circles() {
        let a = quat::normalize(rot(DVec3::X, 0.5)).unwrap();
        let b = quat::normalize(rot(DVec3::Y, 2.5)).unwrap();
        assert!(great_circle(a, b, 0).is_empty());
        assert_eq!(great_circle(a, b, 1), vec![a]);
        let pts = great_circle(a, b, 9);
        assert_eq!(pts.len(), 9);
        assert_eq!((pts[0], pts[8]), (a, b));
        let step = quat::angle_between(pts[0], pts[1]);
        for w in pts.windows(2) {
            assert!((quat::angle_between(w[0], w[1]) - step).abs() < 1e-12);
        }
        let long = arc(a, b, Way::Long, 5);
        assert_eq!(long[4], -b);
        // Points of a great circle through the identity about one axis lie on a line.
        let line = great_circle(DQuat::IDENTITY, rot(DVec3::Z, 3.0), 7);
        for q in line {
            let s = fin(stereographic(q));
            assert!(s.x == 0.0 && s.y == 0.0);
        }
    }

    proptest! {
        #[test]
        fn round_trip(q in arb_unit_quat()) {
            prop_assume!(quat::length(q + DQuat::IDENTITY) > 1e-3);
            let back = inverse_stereographic(fin(stereographic(q)));
            assert_close(quat::to_wxyz(back), quat::to_wxyz(q), 1e-13);
        }

        #[test]
        fn round_trip_from_image(s in arb_vec3()) {
            let q = inverse_stereographic(s);
            prop_assert!((quat::length(q) - 1.0).abs() < 1e-15);
            let back = fin(stereographic(q));
            assert_close(back.to_array(), s.to_array(), 1e-13 * (1.0 + s.length_squared()));
        }

        #[test]
        fn radius_is_tan_quarter_angle(q in arb_unit_quat()) {
            let (_, angle) = quat::to_axis_angle(q); // in [0, 2π], sign kept
            prop_assume!(angle < TAU - 1e-3);
            let r = fin(stereographic(q)).length();
            prop_assert!((r - shell_radius(angle)).abs() < 1e-12 * (1.0 + r * r), "{} vs {}", r, shell_radius(angle));
            // Inside the unit sphere exactly for the angles below 180° (w > 0).
            if q.w.abs() > 1e-12 {
                prop_assert_eq!(r < 1.0, q.w > 0.0);
            }
        }

        #[test]
        fn antipode_is_the_image_of_minus_q(q in arb_unit_quat()) {
            let s = stereographic(q);
            let want = fin(stereographic(-q));
            let got = fin(antipode(s));
            assert_close(got.to_array(), want.to_array(), 1e-12 * (1.0 + want.length_squared()));
            // involution
            let twice = fin(antipode(antipode(s)));
            assert_close(twice.to_array(), fin(s).to_array(), 1e-12 * (1.0 + twice.length_squared()));
        }

        #[test]
        fn rotation_about_an_axis_lands_on_it(axis in arb_dir(), angle in 0.0..6.2f64) {
            let s = fin(stereographic(rot(axis, angle)));
            assert_close(s.to_array(), (axis * (angle / 4.0).tan()).to_array(), 1e-12 * (1.0 + s.length_squared()));
        }

        #[test]
        fn no_nan_from_finite_input(
            c in prop::array::uniform4(prop::num::f64::POSITIVE | prop::num::f64::NEGATIVE
                | prop::num::f64::NORMAL | prop::num::f64::SUBNORMAL | prop::num::f64::ZERO),
            q in arb_quat(),
        ) {
            let wild = DQuat::from_array(c);
            for q in [wild, q] {
                for s in [stereographic(q), project_r4(DVec4::from(q)), antipode(stereographic(q))] {
                    if let Stereo::Finite(s) = s {
                        prop_assert!(s.is_finite());
                        prop_assert!(quat::is_finite(inverse_stereographic(s)));
                    }
                }
            }
            let v = DVec3::new(c[0], c[1], c[2]);
            let back = inverse_stereographic(v);
            prop_assert!(quat::is_finite(back) && (quat::length(back) - 1.0).abs() < 1e-15);
        }
    }
}
