//! What an exercise adds to the views (`ex=KIND`): for `reach`, the target orientation as a
//! ghost camera in the world, labelled, with a caption line saying what to do, and the target's
//! picture beside the camera's (`ViewKind::Target`). The other kinds add nothing: their givens
//! are numbers in the page's Exercise card, and the views draw the student's own camera.

use crate::camera::Pose;
use crate::display::{Align, DisplayList};
use crate::exercises::Exercise;
use crate::exercises::kinds::reach;
use crate::state::{Rotation, State};
use crate::view::{View, ViewKind};

/// Whether the state's exercise has a target to show (`reach`): its picture goes beside the
/// camera's.
#[must_use]
pub fn has_target(state: &State) -> bool {
    reach::target(&state.params.get::<Exercise>()).is_some()
}

/// What the camera sees once turned onto the target: the camera view of the state with the
/// target's orientation (its distance, target and lens as they are).
#[must_use]
pub fn target_view(state: &State) -> View {
    let mut at = state.clone();
    if let Some(q) = reach::target(&state.params.get::<Exercise>()) {
        at.rotation = Rotation::Quat(q);
        at.interp = None;
        at.fold_motion();
        at.dist = state.distance();
    }
    View { kind: ViewKind::Target, caption: vec!["Target view".to_owned()], ..super::camera_view(&at) }
}

/// Adds the exercise's extras and caption lines to the world view.
pub fn world(state: &State, list: &mut DisplayList, caption: &mut Vec<String>) {
    let Some(target) = reach::target(&state.params.get::<Exercise>()) else { return };
    let pal = state.presentation.theme.palette();
    let pose = Pose::orbit(state.target, target, state.distance());
    list.extend(super::camera_body::ghost_body(pal, &pose, &state.lens, state.distance(), state.target));
    list.label(pose.eye, "target", 15.0, pal.key_b.mix(pal.text, 0.3), [0.0, -18.0], Align::Center);
    caption.push("reach: turn the camera onto the ghost (the target)".to_owned());
}

#[cfg(test)]
mod tests {
    use crate::scene::{View, ViewKind, world_view};
    use crate::state::State;

    fn world_of(s: &str) -> View {
        world_view(&State::parse(s).unwrap().state, glam::DVec2::new(800.0, 450.0))
    }

    #[test]
    fn a_reach_exercise_draws_its_target_as_a_labelled_ghost_and_other_exercises_draw_nothing_more() {
        let plain = world_of("q=1,0,0,0");
        let reach = world_of("ex=reach&seed=3");
        assert!(reach.list.labels.iter().any(|l| l.text == "target"), "the ghost is labelled");
        assert!(reach.list.segments.len() > plain.list.segments.len(), "the ghost's lines are drawn");
        assert!(reach.caption.iter().any(|c| c.starts_with("reach:")));
        let quat = world_of("ex=quat&seed=3");
        assert_eq!(quat.list.segments.len(), plain.list.segments.len(), "a quat exercise gives nothing away in the world");
        assert!(!quat.list.labels.iter().any(|l| l.text == "target"));
    }

    #[test]
    fn a_reach_exercise_shows_the_target_s_picture_beside_the_camera_s() {
        let state = State::parse("ex=reach&seed=3").unwrap().state;
        let kinds: Vec<ViewKind> = crate::scene::layout(1280.0, 720.0, &state).into_iter().map(|(k, _)| k).collect();
        assert_eq!(kinds, [ViewKind::World, ViewKind::Hypersphere, ViewKind::Camera, ViewKind::Target]);
        let plain: Vec<ViewKind> = crate::scene::layout(1280.0, 720.0, &State::parse("ex=quat").unwrap().state).into_iter().map(|(k, _)| k).collect();
        assert!(!plain.contains(&ViewKind::Target), "only reach has a target");
        // The target's picture is the camera's once turned onto it.
        let target = super::reach::target(&state.params.get::<super::Exercise>()).unwrap();
        let turned = State::parse(&format!("{}&{}", state, crate::exercises::Answer::quat(target))).unwrap().state;
        let view = super::target_view(&state);
        let camera = crate::scene::camera_view(&turned);
        assert!(view.view.abs_diff_eq(camera.view, 1e-12), "the same view matrix");
        assert_eq!(view.list, camera.list);
    }
}
