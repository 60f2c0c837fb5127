//! Interpolation between orientations: slerp, nlerp and the naive lerp.
//! HELPER-OWNED STUB: replaced by the full implementation.

use glam::DQuat;

/// Which of the two arcs between `a` and `b` (or `-b`) to take.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Way {
    #[default]
    Short,
    Long,
}

/// An interpolation method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Method {
    #[default]
    Slerp,
    Nlerp,
    Lerp,
}

#[must_use]
pub fn slerp(a: DQuat, b: DQuat, t: f64, way: Way) -> DQuat {
    let _ = (a, b, t, way);
    todo!()
}

#[must_use]
pub fn nlerp(a: DQuat, b: DQuat, t: f64, way: Way) -> DQuat {
    let _ = (a, b, t, way);
    todo!()
}

#[must_use]
pub fn lerp(a: DQuat, b: DQuat, t: f64) -> DQuat {
    let _ = (a, b, t);
    todo!()
}

#[must_use]
pub fn interpolate(method: Method, a: DQuat, b: DQuat, t: f64, way: Way) -> DQuat {
    let _ = (method, a, b, t, way);
    todo!()
}
