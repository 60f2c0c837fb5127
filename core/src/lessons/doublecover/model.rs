//! The double cover's numbers: how far q walked on S³ and how far the camera turned.

use glam::DQuat;

use crate::quat;

/// The numbers of the double-cover lesson (the caption, the panel and the report share them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DoubleCover {
    pub turn_deg: f64,
    /// The orientation before the turn (the state's `q`).
    pub q0: DQuat,
    /// The orientation now.
    pub q: DQuat,
    /// The arc walked along the great circle: `turn / 2`, in [0°, 360°].
    pub s3_travelled_deg: f64,
    /// The angle between q₀ and q as points of S³, in [0°, 180°].
    pub s3_arc_deg: f64,
    /// The angle of the rotation from q₀ to q, in [0°, 180°].
    pub rotation_deg: f64,
}

/// The numbers of a camera at `q`, turned by `turn_deg` from `q0`.
#[must_use]
pub fn numbers(q0: DQuat, q: DQuat, turn_deg: f64) -> DoubleCover {
    DoubleCover {
        turn_deg,
        q0,
        q,
        s3_travelled_deg: 0.5 * turn_deg,
        // 2 atan2(|a − b|, |a + b|) is acos(a·b) without acos' lost digits near ±1.
        s3_arc_deg: (2.0 * quat::length(q0 - q).atan2(quat::length(q0 + q))).to_degrees(),
        rotation_deg: quat::angle_between(q0, q).to_degrees(),
    }
}
