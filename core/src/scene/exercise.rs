//! What an exercise adds to the views (`ex=KIND`): for `reach`, the target orientation as a
//! ghost camera in the world, labelled, with a caption line saying what to do. The other kinds
//! add nothing: their givens are numbers in the page's Exercise card, and the views draw the
//! student's own camera.

use crate::camera::Pose;
use crate::display::{Align, DisplayList};
use crate::exercises::Exercise;
use crate::exercises::kinds::reach;
use crate::state::State;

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
    use crate::scene::{View, world_view};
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
}
