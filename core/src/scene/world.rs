//! The world view (subject and camera, from an observer) and the camera's own view.

use glam::DVec2;

use super::camera_body::camera_body;
use super::gimbal::gimbal_rings;
use super::observer::observer;
use super::subject::subject;
use super::{View, ViewKind};
use crate::polar::Polar;
use crate::state::Rotation;
use crate::state::State;
use crate::state::shown::euler_angles;

/// The outer gimbal ring's radius, world units at the default distance of 5.
const RING_RADIUS: f64 = 1.9;

/// The world seen from a fixed observer (from the front right, a little above), framing the
/// camera's orbit around the target whatever the orientation, so dragging never reframes it.
/// `size` is the view's size in CSS px (for its aspect, and the band its caption takes).
#[must_use]
pub fn world_view(state: &State, size: DVec2) -> View {
    let pal = state.presentation.theme.palette();
    let pose = state.pose();
    let mut list = subject(pal);
    list.extend(camera_body(pal, &pose, &state.lens, state.distance(), state.target));
    // The scale of what is drawn around the camera, and the margin the framing leaves for it
    // beyond the orbit: the camera's body, or in the Euler model its three gimbal rings (large
    // enough to read on a projector: they are the lesson), driven by the angles.
    let scale = super::camera_body::size(state.distance());
    let rings = matches!((state.rotation, &state.interp), (Rotation::Euler { .. }, None));
    let margin = if rings { RING_RADIUS } else { 1.2 } * scale;
    if rings {
        let (euler, _, _) = euler_angles(state);
        list.extend(gimbal_rings(pal, &euler, pose.eye, RING_RADIUS * scale));
    }
    let look = Polar { azimuth: 35f64.to_radians(), elevation: 24f64.to_radians(), radius: 1.0 }.orientation();
    let radius = state.distance() + margin;
    let mut caption = super::caption::world(state);
    if let Some(lesson) = state.lesson {
        lesson.world(state, &mut list, &mut caption);
    }
    super::exercise::world(state, &mut list, &mut caption);
    let band = super::caption::band(caption.len(), size.y);
    let (observer, projection) = observer(look, state.target, radius, 0.95, size.x / size.y, band);
    pal.adapt(&mut list, pal.background);
    View {
        kind: ViewKind::World,
        list,
        view: observer.view(),
        projection,
        background: pal.background,
        palette: pal,
        caption,
        caption_corner: super::Corner::TopLeft,
    }
}

/// What the camera sees: the subject through the state's pose and lens (its aspect is the
/// state's, not the picture's: the renderer letterboxes it).
#[must_use]
pub fn camera_view(state: &State) -> View {
    let pal = state.presentation.theme.palette();
    let pose = state.pose();
    let mut list = subject(pal);
    if let Some(lesson) = state.lesson {
        lesson.camera(state, &mut list);
    }
    pal.adapt(&mut list, pal.camera_background);
    View {
        kind: ViewKind::Camera,
        list,
        view: pose.view(),
        projection: state.lens.projection(),
        background: pal.camera_background,
        palette: pal,
        caption: super::caption::camera(),
        caption_corner: super::Corner::TopLeft,
    }
}
