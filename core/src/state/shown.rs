//! The values the UI shows for a state's Euler angles and polar coordinates: the state's own
//! where its model holds them (as typed), else read off its orientation. The captions, the
//! panel and the report all show these.

use crate::euler::Euler;
use crate::polar::Polar;

use super::{Rotation, State};

/// The Euler angles the UI shows for a state, with their degrees and whether they are at
/// gimbal lock: the state's own angles in the Euler model (the degrees exactly as typed, not
/// re-extracted), otherwise the angles read off its orientation in its order.
#[must_use]
pub fn euler_angles(state: &State) -> (Euler, [f64; 3], bool) {
    match state.rotation {
        // A lesson's motion (the replay) turns the camera away from its angles: then they are
        // read off it. Where it does not (the replay's ends, s = 0 and s = 1, where the turn is
        // exactly 0° and q is exactly q₀) the camera is the typed angles' again, and so are the
        // angles shown (and the lost axis, which at lock depends on the triple, not only on the
        // orientation).
        Rotation::Euler { deg } if state.interp.is_none() && !state.moving() => {
            let e = Euler { order: state.order, angles: deg.map(f64::to_radians) };
            (e, deg, e.dof() < 3)
        }
        _ => {
            let x = Euler::from_quat(state.orientation(), state.order);
            (x.euler, x.euler.angles.map(f64::to_degrees), x.gimbal_lock)
        }
    }
}

/// The polar values the UI shows: the state's own in the polar model (as typed, like the Euler
/// model's angles: re-extracted from q at the pole they read 39.99999999999999 and
/// 89.99999999999999), otherwise read off the orientation; and the roll polar cannot hold.
#[must_use]
pub fn polar_values(state: &State) -> (Polar, f64) {
    match state.rotation {
        Rotation::Polar { azimuth, elevation, radius } => (Polar { azimuth: azimuth.to_radians(), elevation: elevation.to_radians(), radius }, 0.0),
        _ => Polar::from_quat(state.orientation(), state.distance()),
    }
}
