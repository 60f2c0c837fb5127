//! The lesson's parameter: the replay about the lost axis on top of the Euler model (`replay=`).

/// s in [0, 1] of the replay about the lost axis (see [`crate::motion`]); 0 is none.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Replay(pub f64);
