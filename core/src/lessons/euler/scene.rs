//! The Euler lesson's replay in the world view: the lost axis drawn through the camera (the
//! world direction no small change of the three angles turns it about, at gimbal lock), and a
//! caption line saying how far the replay has turned the camera about it with quaternions. The
//! gimbal rings meanwhile follow the angles read off the turned camera, so they jump.

use super::params::Replay;
use crate::display::DisplayList;
use crate::euler::Euler;
use crate::motion;
use crate::numbers::fixed;
use crate::scene::shapes::{arrow, tip_label};
use crate::state::{Rotation, State};

/// The replay's s of `state` (0 outside the lesson).
fn replay(state: &State) -> f64 {
    state.params.get::<Replay>().0
}

/// The lesson's Euler angles (as typed), when the state is the Euler lesson's Euler model.
fn typed(state: &State) -> Option<Euler> {
    match (state.rotation, &state.interp) {
        (Rotation::Euler { deg }, None) => Some(Euler { order: state.order, angles: deg.map(f64::to_radians) }),
        _ => None,
    }
}

/// The lost axis through the eye, both ways, at lock or while replaying.
pub fn world_extras(list: &mut DisplayList, state: &State) {
    let Some(e) = typed(state) else { return };
    if e.dof() == 3 && replay(state) == 0.0 {
        return;
    }
    let axis = motion::replay_axis(&e);
    let eye = state.pose().eye;
    // Longer than the outer gimbal ring (radius 1.3 at the default distance), so its name is clear of them.
    let size = 2.4 * crate::scene::camera_body::size(state.distance());
    let color = state.presentation.theme.palette().antipode;
    list.segment(eye - axis * size, eye, 2.0, color.with_alpha(160));
    arrow(list, eye, eye + axis * size, 0.12 * size, 2.5, color);
    let name = if e.dof() < 3 { "lost axis" } else { "replay axis" };
    tip_label(list, eye + axis * (1.15 * size), name, color);
}

/// The world caption's line for the replay.
#[must_use]
pub fn caption(state: &State) -> Vec<String> {
    let Some(e) = typed(state) else {
        return Vec::new();
    };
    let s = replay(state);
    if s == 0.0 {
        return Vec::new();
    }
    let name = if e.dof() < 3 { "the lost axis" } else { "the replay axis" };
    vec![format!("replay s = {}: q₀ turned {}° about {name}", fixed(s, 3), fixed(motion::replay_angle(s), 1),)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::shown::euler_angles;
    use crate::test_util::state;

    #[test]
    fn the_replay_moves_the_camera_a_little_and_the_angles_a_lot() {
        // A small step of the replay near its start turns the camera by a small angle, while
        // the angles read off it jump by tens of degrees (the first and third together).
        let a = state("lesson=euler&model=euler&euler=30,-90,0");
        let b = state("lesson=euler&model=euler&euler=30,-90,0&replay=0.01");
        let turned = crate::quat::angle_between(a.orientation(), b.orientation()).to_degrees();
        assert!(turned < 2.0, "{turned}");
        let (_, da, _) = euler_angles(&a);
        let (_, db, _) = euler_angles(&b);
        let jump = (da[0] - db[0]).abs().max((da[2] - db[2]).abs());
        assert!(jump > 45.0, "{da:?} -> {db:?}");
    }

    #[test]
    fn the_axis_is_drawn_at_lock_and_the_caption_names_the_replay() {
        let mut lock = DisplayList::new();
        world_extras(&mut lock, &state("lesson=euler&model=euler&euler=30,-90,0"));
        assert!(lock.labels.iter().any(|l| l.text == "lost axis"));
        let mut free = DisplayList::new();
        world_extras(&mut free, &state("lesson=euler&model=euler&euler=30,-45,20"));
        assert!(free.is_empty());
        assert_eq!(caption(&state("lesson=euler&model=euler&euler=30,-90,0&replay=0.5")).len(), 1);
    }
}
