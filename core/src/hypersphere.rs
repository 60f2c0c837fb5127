//! The hypersphere S³ of unit quaternions, seen through a stereographic projection.
//! HELPER-OWNED STUB: replaced by the full implementation.

use glam::{DQuat, DVec3, DVec4};

/// Where a quaternion lands in the projection.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Stereo {
    Finite(DVec3),
    /// The projection's pole q = -1 (a full 360° turn) has no image point.
    Infinity,
}

/// `s = (x, y, z) / (1 + w)`.
#[must_use]
pub fn stereographic(q: DQuat) -> Stereo {
    let _ = q;
    todo!()
}

/// The central projection of any point of R⁴ from (-1, 0, 0, 0) onto w = 0.
#[must_use]
pub fn project_r4(p: DVec4) -> Stereo {
    let _ = p;
    todo!()
}

#[must_use]
pub fn inverse_stereographic(s: DVec3) -> DQuat {
    let _ = s;
    todo!()
}

/// The image of -q given the image of q: `-s / |s|²` (origin and infinity swap).
#[must_use]
pub fn antipode(s: Stereo) -> Stereo {
    let _ = s;
    todo!()
}

/// `|s|` of every rotation by `angle` radians: `tan(angle / 4)`.
#[must_use]
pub fn shell_radius(angle: f64) -> f64 {
    let _ = angle;
    todo!()
}
