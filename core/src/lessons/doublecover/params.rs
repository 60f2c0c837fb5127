//! The lesson's parameter: the turn about world Y on top of the quaternion model's q (`turn=`).

/// Degrees in [0, 720] the camera is turned about world Y (see [`crate::motion`]); 0 is no turn.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Turn(pub f64);
