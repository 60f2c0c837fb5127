//! Euler angles (intrinsic Tait-Bryan, all six orders) and gimbal lock.
//!
//! # Convention
//!
//! An order names three distinct axes `(e1, e2, e3)` in the order they are applied, each one
//! about the axes of the frame rotated by the previous ones (intrinsic). For `YXZ` that is yaw
//! about Y, then pitch about the new X, then roll about the new Z. Intrinsic rotations compose
//! to the right, so
//!
//! ```text
//! R = R_e1(a1) R_e2(a2) R_e3(a3)        (YXZ: R = Ry(a1) Rx(a2) Rz(a3))
//! ```
//!
//! (the same matrix read right to left is the extrinsic order Z, X, Y about fixed world axes).
//! `angles[i]` is always about `order.axes()[i]`; the lecture's names pitch / yaw / roll
//! depend on a convention (ERRATA point 4), so the code names angles by their axis only.
//! glam 0.34's `EulerRot::XYZ` etc. are the same intrinsic sequences; the tests check all six.
//!
//! # Gimbal lock
//!
//! Turning the middle axis by ±90° lays the third axis onto the first: `R_e2(±π/2)` maps `e3`
//! to `±s e1`, where `s = e1 · (e2 × e3)` is the parity of the order (+1 for the cyclic orders
//! XYZ, YZX, ZXY; -1 for the others). Then
//!
//! ```text
//! R_e1(a1) R_e2(±π/2) R_e3(a3) = R_e1(a1 + σ a3) R_e2(±π/2),    σ = s sin(a2) = ±1,
//! ```
//!
//! so only the combination `a1 + σ a3` matters and one degree of freedom is gone. The
//! [`Euler::jacobian`] makes this measurable: its columns are the world angular velocities of
//! the three angles, its determinant is `s cos(a2)`, and at lock its first and third columns
//! are parallel. [`Euler::dof`] is its numerical rank, and [`Euler::from_quat`] reports lock
//! with exactly that criterion.

use std::f64::consts::{PI, TAU};

use glam::{DMat3, DQuat, DVec3};

use crate::axis::Axis;
use crate::quat;

/// The tolerance of the numerical rank in [`Euler::dof`] (and so of gimbal lock in
/// [`Euler::from_quat`]): a determinant (or a cross product of two unit columns) at most this
/// large in absolute value counts as zero.
///
/// Why `1e-12`: the columns of the Jacobian are unit vectors, so the determinant is the sine of
/// the angle between the third column and the plane of the first two; for Tait-Bryan angles
/// it is `±cos(a2)`. The tolerance must sit above rounding noise, since the f64 closest to π/2
/// has `cos = 6.1e-17` and a middle angle read off a quaternion that is exactly at lock (and
/// unit only within a few ulps) has `|cos|` of a few 1e-16. It must also be small enough that
/// declaring lock costs nothing visible: putting the whole rotation into the first angle with
/// the third set to 0 replaces a turn by `a3` about the third axis with one about the first
/// axis, which lies `|cos(a2)|` rad away from it; that moves the orientation by
/// `2 |sin(a3/2)| |cos(a2)|`, at most 2e-12 rad. A middle angle 1e-9 rad away from ±90° is
/// mathematically full rank and reported as such.
pub const RANK_TOLERANCE: f64 = 1e-12;

/// The order in which the three intrinsic rotations are applied; `YXZ` means yaw about Y,
/// then pitch about the new X, then roll about the new Z: `R = Ry(a1) Rx(a2) Rz(a3)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum EulerOrder {
    XYZ,
    XZY,
    #[default]
    YXZ,
    YZX,
    ZXY,
    ZYX,
}

impl EulerOrder {
    pub const ALL: [EulerOrder; 6] = [EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX];

    /// The three axes, in the order applied.
    #[must_use]
    pub fn axes(self) -> [Axis; 3] {
        use Axis::{X, Y, Z};
        match self {
            EulerOrder::XYZ => [X, Y, Z],
            EulerOrder::XZY => [X, Z, Y],
            EulerOrder::YXZ => [Y, X, Z],
            EulerOrder::YZX => [Y, Z, X],
            EulerOrder::ZXY => [Z, X, Y],
            EulerOrder::ZYX => [Z, Y, X],
        }
    }

    /// The order of the same axes backwards (`XYZ` → `ZYX`): extrinsic rotations about the
    /// axes of `self` by a, b, c are the intrinsic rotations about those of `reversed()` by c,
    /// b, a (`R = R₃ R₂ R₁` read left to right).
    #[must_use]
    pub fn reversed(self) -> EulerOrder {
        match self {
            EulerOrder::XYZ => EulerOrder::ZYX,
            EulerOrder::XZY => EulerOrder::YZX,
            EulerOrder::YXZ => EulerOrder::ZXY,
            EulerOrder::YZX => EulerOrder::XZY,
            EulerOrder::ZXY => EulerOrder::YXZ,
            EulerOrder::ZYX => EulerOrder::XYZ,
        }
    }

    /// The parity `s = e1 · (e2 × e3)` of the axis permutation: `+1.0` for the cyclic orders
    /// XYZ, YZX, ZXY and `-1.0` for XZY, YXZ, ZYX. It is the only thing in which the matrix
    /// formulas of the six orders differ (besides which rows and columns they read), and the
    /// sign of the Jacobian's determinant `s cos(a2)`.
    #[must_use]
    pub fn parity(self) -> f64 {
        match self {
            EulerOrder::XYZ | EulerOrder::YZX | EulerOrder::ZXY => 1.0,
            EulerOrder::XZY | EulerOrder::YXZ | EulerOrder::ZYX => -1.0,
        }
    }
}

crate::words::words!(EulerOrder {
    EulerOrder::XYZ => "XYZ",
    EulerOrder::XZY => "XZY",
    EulerOrder::YXZ => "YXZ",
    EulerOrder::YZX => "YZX",
    EulerOrder::ZXY => "ZXY",
    EulerOrder::ZYX => "ZYX",
});

/// Three intrinsic angles (radians), `angles[i]` about `order.axes()[i]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Euler {
    pub order: EulerOrder,
    pub angles: [f64; 3],
}

/// The result of reading Euler angles off an orientation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extraction {
    pub euler: Euler,
    /// True at the singularity (middle angle ±90°), where only the sum or difference of the
    /// first and third angles is determined; the third angle is then reported as 0.
    /// Always equal to `euler.dof() == 2` (the same rank test, [`RANK_TOLERANCE`]).
    pub gimbal_lock: bool,
}

/// How the first and third angles combine at gimbal lock.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum LockCombination {
    /// The third axis lies along the first (`σ = +1`): only `a1 + a3` is determined, and
    /// raising `a1` by δ while lowering `a3` by δ changes nothing.
    Sum,
    /// The third axis lies against the first (`σ = -1`): only `a1 - a3` is determined, and
    /// raising both by δ changes nothing.
    Difference,
}

impl LockCombination {
    /// `σ`: `+1.0` for [`LockCombination::Sum`], `-1.0` for [`LockCombination::Difference`].
    #[must_use]
    pub fn sign(self) -> f64 {
        match self {
            LockCombination::Sum => 1.0,
            LockCombination::Difference => -1.0,
        }
    }

    /// `'+'` or `'-'`.
    #[must_use]
    pub fn symbol(self) -> char {
        match self {
            LockCombination::Sum => '+',
            LockCombination::Difference => '-',
        }
    }
}

/// What is lost at gimbal lock, for the UI: the first and third rotations turn about the same
/// world axis, so their two sliders now do the same thing (or exactly opposite things).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GimbalLock {
    /// The axis of the first angle (`order.axes()[0]`).
    pub first: Axis,
    /// The axis of the third angle (`order.axes()[2]`), now lying on the first in the world.
    pub third: Axis,
    /// Only `a1 + σ a3` is determined.
    pub combination: LockCombination,
    /// The world direction both rotations now turn about: the first Jacobian column, `e1`.
    pub world_axis: DVec3,
}

impl GimbalLock {
    /// One line for the UI, e.g.
    /// `"gimbal lock: Y and Z turn about the same world axis; only Y + Z is determined"`.
    #[must_use]
    pub fn describe(&self) -> String {
        let (a, b) = (self.first.letter(), self.third.letter());
        format!("gimbal lock: {a} and {b} turn about the same world axis; only {a} {} {b} is determined", self.combination.symbol())
    }
}

/// `atan2` returns `[-π, π]`; the ranges here are `(-π, π]`, so `-π` (which `atan2(-0.0, x<0)`
/// gives) becomes `π`, the same angle.
fn half_open(a: f64) -> f64 {
    if a <= -PI { a + TAU } else { a }
}

/// The rotation by `angle` about a coordinate axis, as the lecture's `[cos(θ/2), sin(θ/2) v]`.
/// A non-finite angle has no rotation to give and contributes none (identity): the state
/// format only admits finite angles, and the display must never see NaN.
fn axis_quat(axis: Axis, angle: f64) -> DQuat {
    quat::from_axis_angle(axis.unit(), angle).unwrap_or(DQuat::IDENTITY)
}

impl Euler {
    /// `R = R_a1(angles[0]) R_a2(angles[1]) R_a3(angles[2])`, as a unit quaternion.
    ///
    /// The three axis-angle quaternions are multiplied with the Hamilton product in the order
    /// written: the rightmost (third) rotation acts first on a camera-local vector, which is
    /// what makes the later rotations turn about already-rotated axes (intrinsic). Each factor
    /// is unit, so the product is unit up to rounding; non-finite angles count as 0.
    #[must_use]
    pub fn to_quat(&self) -> DQuat {
        let [e1, e2, e3] = self.order.axes();
        let [a1, a2, a3] = self.angles;
        quat::hamilton(quat::hamilton(axis_quat(e1, a1), axis_quat(e2, a2)), axis_quat(e3, a3))
    }

    /// Angles of `q` in `order`: first and third in (-π, π], middle in [-π/2, π/2].
    ///
    /// One algorithm for all six orders, read off the rotation matrix `R = to_matrix(q)`.
    /// With axis indices `(i, j, k)` of the order and parity `s` (see
    /// [`EulerOrder::parity`]), writing `cn = cos(an)`, `sn = sin(an)`:
    ///
    /// ```text
    /// R[i][k] = s s2                     (row i of R_i R_j R_k is row i of R_j R_k)
    /// R[i][i] = c2 c3,  R[i][j] = -s c2 s3
    /// R[k][k] = c1 c2,  R[j][k] = -s s1 c2
    /// ```
    ///
    /// so `a2 = atan2(s R[i][k], hypot(R[i][i], R[i][j]))` and `a1 = atan2(-s R[j][k], R[k][k])`.
    /// Taking `c2 ≥ 0` (the hypot) picks the solution with the middle angle in [-π/2, π/2];
    /// the other one, `(a1 + π, π - a2, a3 + π)`, is the same orientation. `atan2` of sine
    /// against a cosine-sized hypot keeps full precision near ±90°, where `asin` of a clamped
    /// value would lose half of the digits.
    ///
    /// The third angle could be read the same way from row i, `atan2(-s R[i][j], R[i][i])`, but
    /// near lock that pair and the one for `a1` are both of size `c2` with independent rounding
    /// errors, so each angle is off by `ε / c2` and the errors do not cancel (1e-9 rad from
    /// lock the round trip would be off by 4e-8 rad). Instead `a3` is read off
    /// `R_i(a1)ᵀ R = R_j(a2) R_k(a3)`, whose row j is `(R_i(a1) e_j)ᵀ R` with
    /// `R_i(a1) e_j = c1 e_j + s s1 e_k`, and equals row j of `R_k(a3)`: `[j][i] = s s3`,
    /// `[j][j] = c3`. So
    ///
    /// ```text
    /// a3 = atan2(s (c1 R[j][i] + s s1 R[k][i]),  c1 R[j][j] + s s1 R[k][j]),
    /// ```
    ///
    /// which gives the `a3` that completes whatever `a1` was computed: the orientation comes
    /// back to rounding even where the individual angles are ill-conditioned.
    ///
    /// When `c2` vanishes the pairs for `a1` and `a3` are both (0, 0) up to rounding. Lock is
    /// decided by [`Euler::dof`] at the extracted angles (the rank test with
    /// [`RANK_TOLERANCE`], never a comparison with 90°). At lock `a3 = 0` and the whole
    /// remaining rotation goes into the first angle: `R = R_i(a1) R_j(a2)`, whose column j is
    /// `R_i(a1) e_j = c1 e_j + s s1 e_k`, so `a1 = atan2(s R[k][j], R[j][j])`.
    ///
    /// A `q` that is not unit is normalized first; one that cannot be (zero, non-finite) reads
    /// as the identity.
    #[must_use]
    pub fn from_quat(q: DQuat, order: EulerOrder) -> Extraction {
        let q = quat::normalize(q).unwrap_or(DQuat::IDENTITY);
        let m = quat::to_matrix(q);
        // glam's matrices are column-major: entry (row, col) is column col, component row.
        let r = |row: Axis, col: Axis| m.col(col.index())[row.index()];
        let [i, j, k] = order.axes();
        let s = order.parity();

        let a2 = (s * r(i, k)).atan2(r(i, i).hypot(r(i, j)));
        let a1 = half_open((-s * r(j, k)).atan2(r(k, k)));
        // Not atan2(-s R[i][j], R[i][i]): near lock both pairs are tiny and carry independent
        // rounding errors of relative size ε/cos(a2), which would not cancel. Reading a3 off
        // R_i(a1)ᵀ R = R_j(a2) R_k(a3) instead lets a3 absorb the error of a1.
        let (s1, c1) = a1.sin_cos();
        let a3 = half_open((s * (c1 * r(j, i) + s * s1 * r(k, i))).atan2(c1 * r(j, j) + s * s1 * r(k, j)));
        let general = Euler { order, angles: [a1, a2, a3] };
        if general.dof() == 3 {
            return Extraction { euler: general, gimbal_lock: false };
        }

        let a1 = half_open((s * r(k, j)).atan2(r(j, j)));
        let locked = Euler { order, angles: [a1, a2, 0.0] };
        // The rank depends on a2 only (up to the last bit), so this is `true`; asking again
        // makes `gimbal_lock == euler.dof() == 2` hold by construction, to the last bit.
        Extraction { euler: locked, gimbal_lock: locked.dof() == 2 }
    }

    /// Columns: the world-frame angular velocity produced by a unit rate of each angle.
    ///
    /// Differentiating `R = R1(a1) R2(a2) R3(a3)` with respect to one angle gives
    /// `dR R⁻¹ = [ω]×` with `ω` the axis of that factor carried into the world by the factors
    /// on its left:
    ///
    /// ```text
    /// col0 = e1,    col1 = R1(a1) e2,    col2 = R1(a1) R2(a2) e3.
    /// ```
    ///
    /// Its determinant is `s cos(a2)` (rotations keep volumes, and the `e1` part of `col2`,
    /// `s sin(a2) e1`, does not count): singular exactly when the middle angle is ±90°.
    #[must_use]
    pub fn jacobian(&self) -> DMat3 {
        let [e1, e2, e3] = self.order.axes();
        let [a1, a2, _] = self.angles;
        let q1 = axis_quat(e1, a1);
        let q12 = quat::hamilton(q1, axis_quat(e2, a2));
        DMat3::from_cols(e1.unit(), quat::rotate(q1, e2.unit()), quat::rotate(q12, e3.unit()))
    }

    /// Degrees of freedom the three angles still control here: the numerical rank of
    /// [`Euler::jacobian`] (3, or 2 at gimbal lock).
    ///
    /// Rank 3 when `|det| > RANK_TOLERANCE`; otherwise the rank is 2 if some pair of columns
    /// spans a plane (`|ci × cj| > RANK_TOLERANCE`), else 1. The columns are unit vectors, so
    /// both tests compare sines of angles with the tolerance (see [`RANK_TOLERANCE`]). For
    /// Tait-Bryan angles `col0 ⊥ col1` always, so the answer is 3 or 2.
    #[must_use]
    pub fn dof(&self) -> usize {
        let jac = self.jacobian();
        if jac.determinant().abs() > RANK_TOLERANCE {
            return 3;
        }
        let c = [jac.x_axis, jac.y_axis, jac.z_axis];
        let spans_plane = [(0, 1), (0, 2), (1, 2)].into_iter().any(|(a, b)| c[a].cross(c[b]).length() > RANK_TOLERANCE);
        if spans_plane { 2 } else { 1 }
    }

    /// At gimbal lock, the first and third axes (whose world directions, Jacobian columns 0
    /// and 2, now coincide up to sign); `None` when all three degrees of freedom are there.
    #[must_use]
    pub fn locked_axes(&self) -> Option<(Axis, Axis)> {
        self.gimbal_lock().map(|l| (l.first, l.third))
    }

    /// What gimbal lock costs here, or `None` when [`Euler::dof`] is 3.
    ///
    /// At lock `col2 = σ col0` with `σ = sign(col0 · col2) = s sin(a2)`, so the Jacobian sends
    /// the rate `(1, 0, -σ)` to zero: raising `a1` by δ and changing `a3` by `-σ δ` leaves
    /// the orientation unchanged, and only `a1 + σ a3` is determined.
    #[must_use]
    pub fn gimbal_lock(&self) -> Option<GimbalLock> {
        if self.dof() == 3 {
            return None;
        }
        let jac = self.jacobian();
        let [first, _, third] = self.order.axes();
        let combination = if jac.x_axis.dot(jac.z_axis) >= 0.0 { LockCombination::Sum } else { LockCombination::Difference };
        Some(GimbalLock { first, third, combination, world_axis: jac.x_axis })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::{arb_unit_quat, assert_close};
    use glam::EulerRot;
    use proptest::prelude::*;
    use std::f64::consts::FRAC_PI_2;

    fn glam_rot(order: EulerOrder) -> EulerRot {
        match order {
            EulerOrder::XYZ => EulerRot::XYZ,
            EulerOrder::XZY => EulerRot::XZY,
            EulerOrder::YXZ => EulerRot::YXZ,
            EulerOrder::YZX => EulerRot::YZX,
            EulerOrder::ZXY => EulerRot::ZXY,
            EulerOrder::ZYX => EulerRot::ZYX,
        }
    }

    fn e(order: EulerOrder, angles: [f64; 3]) -> Euler {
        Euler { order, angles }
    }

    /// Same orientation (q or -q), within `eps` radians.
    #[track_caller]
    fn assert_same_orientation(got: DQuat, want: DQuat, eps: f64) {
        let angle = quat::angle_between(got, want);
        assert!(angle <= eps, "orientations differ by {angle:e} rad:\n   got {got:?}\n  want {want:?}");
    }

    fn in_ranges(x: &Euler) -> bool {
        let [a1, a2, a3] = x.angles;
        a1 > -PI && a1 <= PI && a3 > -PI && a3 <= PI && (-FRAC_PI_2..=FRAC_PI_2).contains(&a2)
    }

    fn arb_order() -> impl Strategy<Value = EulerOrder> {
        (0..6usize).prop_map(|i| EulerOrder::ALL[i])
    }

    /// World angular velocity of angle `n` by a central difference of the orientation:
    /// `q(a + h) q(a - h)⁻¹` is the rotation by `2h |ω|` about `ω`.
    fn finite_difference_omega(x: &Euler, n: usize, h: f64) -> DVec3 {
        let (mut plus, mut minus) = (*x, *x);
        plus.angles[n] += h;
        minus.angles[n] -= h;
        let mut dq = quat::hamilton(plus.to_quat(), quat::conjugate(minus.to_quat()));
        if dq.w < 0.0 {
            dq = -dq;
        }
        let (axis, angle) = quat::to_axis_angle(dq);
        axis * (angle / (2.0 * h))
    }

    #[test]
    fn names_axes_and_parse() {
        for order in EulerOrder::ALL {
            let letters: String = order.axes().iter().map(|a| a.letter()).collect();
            assert_eq!(letters, order.name());
            assert_eq!(EulerOrder::parse(order.name()), Some(order));
            assert_eq!(EulerOrder::parse(&order.name().to_lowercase()), Some(order));
            // The parity is the handedness of the three axes in the order applied.
            let [a, b, c] = order.axes().map(Axis::unit);
            assert_eq!(order.parity(), a.dot(b.cross(c)));
        }
        assert_eq!(EulerOrder::parse("yXz"), Some(EulerOrder::YXZ));
        for bad in ["", "XYX", "XY", "XYZW", "ABC", " YXZ", "ZYZ"] {
            assert_eq!(EulerOrder::parse(bad), None, "{bad:?}");
        }
        assert_eq!(EulerOrder::default(), EulerOrder::YXZ);
    }

    #[test]
    fn yxz_is_yaw_then_pitch_then_roll() {
        let (a, b, c) = (0.3, -0.7, 1.1);
        let want = DQuat::from_rotation_y(a) * DQuat::from_rotation_x(b) * DQuat::from_rotation_z(c);
        assert_same_orientation(e(EulerOrder::YXZ, [a, b, c]).to_quat(), want, 1e-15);
        // Pitch about the *new* X: after a 90° yaw, the camera's X is world -Z.
        let yawed_pitch = e(EulerOrder::YXZ, [FRAC_PI_2, 0.4, 0.0]).to_quat();
        let world = DQuat::from_axis_angle(DVec3::NEG_Z, 0.4) * DQuat::from_rotation_y(FRAC_PI_2);
        assert_same_orientation(yawed_pitch, world, 1e-15);
    }

    #[test]
    fn non_finite_angles_are_no_rotation() {
        let x = e(EulerOrder::YXZ, [f64::NAN, 0.5, f64::INFINITY]);
        assert_same_orientation(x.to_quat(), DQuat::from_rotation_x(0.5), 1e-15);
        let ext = Euler::from_quat(DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0), EulerOrder::XYZ);
        assert_eq!(ext.euler.angles, [0.0, 0.0, 0.0]);
        let ext = Euler::from_quat(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), EulerOrder::XYZ);
        assert_eq!(ext.euler.angles, [0.0, 0.0, 0.0]);
    }

    #[test]
    fn identity_reads_as_zero() {
        for order in EulerOrder::ALL {
            let ext = Euler::from_quat(DQuat::IDENTITY, order);
            assert_eq!(ext.euler.angles, [0.0, 0.0, 0.0], "{order:?}");
            assert!(!ext.gimbal_lock);
            // -1 is the same orientation and must read the same (no -π at the range edge).
            let ext = Euler::from_quat(-DQuat::IDENTITY, order);
            assert_close(ext.euler.angles, [0.0, 0.0, 0.0], 0.0);
        }
    }

    #[test]
    fn half_turns_are_in_range() {
        // 180° turns put atan2 on its branch cut; the ranges say π, never -π.
        for order in EulerOrder::ALL {
            for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
                for q in [DQuat::from_axis_angle(axis, PI), -DQuat::from_axis_angle(axis, PI)] {
                    let ext = Euler::from_quat(q, order);
                    assert!(in_ranges(&ext.euler), "{order:?} {axis} {:?}", ext.euler.angles);
                    assert_same_orientation(ext.euler.to_quat(), q, 1e-12);
                }
            }
        }
    }

    #[test]
    fn gimbal_lock_exactly_where_each_order_predicts() {
        for order in EulerOrder::ALL {
            for (a1, a3) in [(0.0, 0.0), (0.4, -1.3), (-2.9, 3.1)] {
                for middle in [FRAC_PI_2, -FRAC_PI_2, 90f64.to_radians(), -(90f64.to_radians()), 3.0 * FRAC_PI_2] {
                    let x = e(order, [a1, middle, a3]);
                    assert_eq!(x.dof(), 2, "{order:?} at {middle}");
                    assert_eq!(x.locked_axes(), Some((order.axes()[0], order.axes()[2])));
                }
                for middle in [89f64.to_radians(), -(89f64.to_radians()), 91f64.to_radians(), 0.0, FRAC_PI_2 - 1e-9, FRAC_PI_2 + 1e-9] {
                    let x = e(order, [a1, middle, a3]);
                    assert_eq!(x.dof(), 3, "{order:?} at {middle}");
                    assert_eq!(x.locked_axes(), None);
                    assert_eq!(x.gimbal_lock(), None);
                }
                // The first and third angles at 90° cost nothing: only the middle one matters.
                assert_eq!(e(order, [FRAC_PI_2, a1, FRAC_PI_2]).dof(), 3);
            }
        }
    }

    #[test]
    fn determinant_is_parity_times_cos_of_middle() {
        for order in EulerOrder::ALL {
            for &(a1, a2, a3) in &[(0.1, 0.2, 0.3), (-2.0, 1.5, 0.7), (3.0, -1.2, -3.0), (1.0, FRAC_PI_2, 2.0), (0.5, 2.5, 0.0)] {
                let det = e(order, [a1, a2, a3]).jacobian().determinant();
                assert_close([det], [order.parity() * a2.cos()], 1e-15);
            }
        }
    }

    #[test]
    fn jacobian_columns_are_angular_velocities() {
        for order in EulerOrder::ALL {
            for angles in [[0.3, -0.4, 1.2], [-2.5, 1.4, 0.2], [1.0, FRAC_PI_2, -0.6], [0.0, -1.0, 3.0]] {
                let x = e(order, angles);
                let jac = x.jacobian();
                for n in 0..3 {
                    let fd = finite_difference_omega(&x, n, 1e-6);
                    assert_close(fd.to_array(), jac.col(n).to_array(), 1e-8);
                }
            }
        }
    }

    #[test]
    fn at_lock_two_sliders_do_the_same_thing() {
        let delta = 0.37;
        for order in EulerOrder::ALL {
            for (middle, want) in [(FRAC_PI_2, order.parity()), (-FRAC_PI_2, -order.parity())] {
                let x = e(order, [0.8, middle, -0.5]);
                let lock = x.gimbal_lock().expect("locked");
                assert_eq!(lock.combination.sign(), want, "{order:?} at {middle}: σ = s sin(a2)");
                assert_eq!((lock.first, lock.third), (order.axes()[0], order.axes()[2]));
                let jac = x.jacobian();
                assert_close(jac.z_axis.to_array(), (jac.x_axis * want).to_array(), 1e-15);
                assert_close(lock.world_axis.to_array(), order.axes()[0].unit().to_array(), 0.0);
                // a1 + δ with a3 - σδ: nothing moves.
                let sigma = lock.combination.sign();
                let same = e(order, [0.8 + delta, middle, -0.5 - sigma * delta]);
                assert_same_orientation(same.to_quat(), x.to_quat(), 1e-14);
                // a1 + δ with a3 + σδ: the determined combination moves by 2δ, and so does the camera.
                let moved = e(order, [0.8 + delta, middle, -0.5 + sigma * delta]);
                assert_close([quat::angle_between(moved.to_quat(), x.to_quat())], [2.0 * delta], 1e-12);
                let text = lock.describe();
                assert!(text.contains(&format!("only {} {} {}", lock.first.letter(), lock.combination.symbol(), lock.third.letter())), "{text}");
            }
        }
        let yxz = e(EulerOrder::YXZ, [0.0, FRAC_PI_2, 0.0]).gimbal_lock().unwrap();
        assert_eq!(yxz.describe(), "gimbal lock: Y and Z turn about the same world axis; only Y - Z is determined");
    }

    #[test]
    fn round_trip_at_and_near_lock() {
        for order in EulerOrder::ALL {
            for (a1, a3) in [(0.0, 0.0), (0.7, -0.2), (-3.0, 2.9), (PI, PI), (1.0, -1.0)] {
                for middle in [FRAC_PI_2, -FRAC_PI_2] {
                    let q = e(order, [a1, middle, a3]).to_quat();
                    let ext = Euler::from_quat(q, order);
                    assert!(ext.gimbal_lock, "{order:?} {a1} {middle} {a3}: {ext:?}");
                    assert_eq!(ext.gimbal_lock, ext.euler.dof() == 2);
                    assert_eq!(ext.euler.angles[2], 0.0);
                    assert!(in_ranges(&ext.euler), "{:?}", ext.euler.angles);
                    assert_same_orientation(ext.euler.to_quat(), q, 1e-12);
                    // The whole rotation went into the first angle: a1 + σ a3 (mod 2π).
                    let sigma = order.parity() * middle.sin();
                    let want = a1 + sigma * a3;
                    let diff = (ext.euler.angles[0] - want).rem_euclid(TAU);
                    assert!(diff < 1e-12 || TAU - diff < 1e-12, "{:?} vs {want}", ext.euler.angles);

                    for near in [middle - 1e-9, middle + 1e-9, middle - 1e-6, middle + 1e-6] {
                        let q = e(order, [a1, near, a3]).to_quat();
                        let ext = Euler::from_quat(q, order);
                        assert!(!ext.gimbal_lock, "{order:?} {near}: {ext:?}");
                        assert_eq!(ext.euler.dof(), 3);
                        assert!(in_ranges(&ext.euler), "{:?}", ext.euler.angles);
                        assert_same_orientation(ext.euler.to_quat(), q, 1e-12);
                    }
                }
            }
        }
    }

    #[test]
    fn extraction_matches_known_angles() {
        for order in EulerOrder::ALL {
            let angles = [0.3, -1.1, 2.4];
            let ext = Euler::from_quat(e(order, angles).to_quat(), order);
            assert_close(ext.euler.angles, angles, 1e-14);
            // The other solution (a1 + π, π - a2, a3 + π) reads back as the canonical one.
            let other = e(order, [angles[0] + PI, PI - angles[1], angles[2] + PI]);
            let ext = Euler::from_quat(other.to_quat(), order);
            assert_close(ext.euler.angles, angles, 1e-14);
        }
    }

    proptest! {
        #[test]
        fn to_quat_equals_glam(order in arb_order(), a in -10.0..10.0f64, b in -10.0..10.0f64, c in -10.0..10.0f64) {
            let ours = e(order, [a, b, c]).to_quat();
            let glam = DQuat::from_euler(glam_rot(order), a, b, c);
            assert_same_orientation(ours, glam, 1e-12);
            let sign = if quat::dot(ours, glam) < 0.0 { -1.0 } else { 1.0 };
            assert_close(quat::to_wxyz(ours), quat::to_wxyz(glam * sign), 1e-14);
        }

        #[test]
        fn extraction_matches_glam_away_from_lock(order in arb_order(), q in arb_unit_quat()) {
            let ext = Euler::from_quat(q, order);
            prop_assume!(ext.euler.angles[1].cos() > 1e-3);
            let (a, b, c) = q.to_euler(glam_rot(order));
            let mut ours = ext.euler.angles;
            let mut theirs = [a, b, c];
            for n in [0, 2] {
                // glam's range is [-π, π]: compare on the circle.
                ours[n] = (ours[n] - theirs[n] + PI).rem_euclid(TAU) - PI;
                theirs[n] = 0.0;
            }
            assert_close(ours, theirs, 1e-9);
        }

        #[test]
        fn quat_round_trip(order in arb_order(), q in arb_unit_quat()) {
            let ext = Euler::from_quat(q, order);
            prop_assert!(in_ranges(&ext.euler), "{:?}", ext.euler.angles);
            prop_assert_eq!(ext.gimbal_lock, ext.euler.dof() == 2);
            assert_same_orientation(ext.euler.to_quat(), q, 1e-12);
        }

        #[test]
        fn angles_round_trip(order in arb_order(), a in -1e6..1e6f64, b in -1e6..1e6f64, c in -1e6..1e6f64, small in any::<bool>()) {
            let angles = if small { [a * 1e-5, b * 1e-5, c * 1e-5] } else { [a, b, c] };
            let x = e(order, angles);
            let q = x.to_quat();
            prop_assert!(quat::is_finite(q));
            prop_assert!((quat::length(q) - 1.0).abs() < 1e-12);
            let ext = Euler::from_quat(q, order);
            prop_assert!(ext.euler.angles.iter().all(|v| v.is_finite()));
            prop_assert!(in_ranges(&ext.euler), "{:?}", ext.euler.angles);
            prop_assert_eq!(ext.gimbal_lock, ext.euler.dof() == 2);
            assert_same_orientation(ext.euler.to_quat(), q, 1e-12);
            let jac = x.jacobian();
            prop_assert!(jac.is_finite());
            prop_assert!((2..=3).contains(&x.dof()));
        }

        #[test]
        fn locked_states_round_trip(order in arb_order(), a1 in -10.0..10.0f64, a3 in -10.0..10.0f64, up in any::<bool>(), offset in prop::sample::select(vec![0.0, 1e-9, -1e-9, 1e-7])) {
            let middle = if up { FRAC_PI_2 } else { -FRAC_PI_2 } + offset;
            let q = e(order, [a1, middle, a3]).to_quat();
            let ext = Euler::from_quat(q, order);
            prop_assert_eq!(ext.gimbal_lock, offset == 0.0);
            prop_assert_eq!(ext.gimbal_lock, ext.euler.dof() == 2);
            prop_assert!(in_ranges(&ext.euler), "{:?}", ext.euler.angles);
            assert_same_orientation(ext.euler.to_quat(), q, 1e-12);
        }
    }
}
