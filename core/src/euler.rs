//! Euler angles (intrinsic Tait-Bryan, all six orders) and gimbal lock.
//! HELPER-OWNED STUB: replaced by the full implementation.

use glam::{DMat3, DQuat};

use crate::axis::Axis;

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
        todo!()
    }

    /// `"YXZ"` etc.
    #[must_use]
    pub fn name(self) -> &'static str {
        todo!()
    }

    /// Parses `"YXZ"` (either case); `None` for anything that is not one of the six.
    #[must_use]
    pub fn parse(s: &str) -> Option<EulerOrder> {
        let _ = s;
        todo!()
    }
}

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
    pub gimbal_lock: bool,
}

impl Euler {
    /// `R = R_a1(angles[0]) R_a2(angles[1]) R_a3(angles[2])`, as a unit quaternion.
    #[must_use]
    pub fn to_quat(&self) -> DQuat {
        todo!()
    }

    /// Angles of `q` in `order`: first and third in (-π, π], middle in [-π/2, π/2].
    #[must_use]
    pub fn from_quat(q: DQuat, order: EulerOrder) -> Extraction {
        let _ = (q, order);
        todo!()
    }

    /// Columns: the world-frame angular velocity produced by a unit rate of each angle.
    #[must_use]
    pub fn jacobian(&self) -> DMat3 {
        todo!()
    }

    /// Degrees of freedom the three angles still control here: the numerical rank of
    /// [`Euler::jacobian`] (3, or 2 at gimbal lock).
    #[must_use]
    pub fn dof(&self) -> usize {
        todo!()
    }
}
