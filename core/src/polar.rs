//! The polar (spherical-coordinate) camera and its pole problem.
//! HELPER-OWNED STUB: replaced by the full implementation.

use glam::{DQuat, DVec3};

/// A camera on a sphere of `radius` around a center, at `azimuth` (about world +Y, 0 = on +Z)
/// and `elevation` (radians, -π/2..π/2, positive above the horizon), looking at the center.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polar {
    pub azimuth: f64,
    pub elevation: f64,
    pub radius: f64,
}

impl Polar {
    /// Unit direction from the center to the eye.
    #[must_use]
    pub fn direction(&self) -> DVec3 {
        todo!()
    }

    /// The orientation looking at the center with world up +Y, continued finitely at the poles.
    #[must_use]
    pub fn orientation(&self) -> DQuat {
        todo!()
    }

    /// The nearest polar camera to orientation `q`, and the roll (radians) about the view
    /// axis that polar coordinates cannot represent.
    #[must_use]
    pub fn from_quat(q: DQuat, radius: f64) -> (Polar, f64) {
        let _ = (q, radius);
        todo!()
    }
}
