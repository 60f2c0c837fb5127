//! The world view (subject and camera, from an observer) and the camera's own view.

use super::camera_body::camera_body;
use super::observer::observer;
use super::subject::subject;
use super::{View, ViewKind};
use crate::polar::Polar;
use crate::state::State;
use crate::theme;

/// The share of the world view's height kept free at the top for its caption.
const CAPTION_BAND: f64 = 0.18;

/// The world seen from a fixed observer (from the front right, a little above), framing the
/// camera's orbit around the target whatever the orientation, so dragging never reframes it.
#[must_use]
pub fn world_view(state: &State, aspect: f64) -> View {
    let pose = state.pose();
    let mut list = subject();
    list.extend(camera_body(&pose, &state.lens, state.distance(), state.target));
    let look = Polar { azimuth: 35f64.to_radians(), elevation: 24f64.to_radians(), radius: 1.0 }.orientation();
    let radius = state.distance() + 1.2 * (state.distance() / 5.0).clamp(0.4, 4.0);
    let (observer, projection) = observer(look, state.target, radius, 0.95, aspect, CAPTION_BAND);
    View {
        kind: ViewKind::World,
        list,
        view: observer.view(),
        projection,
        background: theme::BACKGROUND,
        caption: super::caption::world(state),
        caption_corner: super::Corner::TopLeft,
    }
}

/// What the camera sees: the subject through the state's pose and lens (its aspect is the
/// state's, not the picture's: the renderer letterboxes it).
#[must_use]
pub fn camera_view(state: &State) -> View {
    let pose = state.pose();
    View {
        kind: ViewKind::Camera,
        list: subject(),
        view: pose.view(),
        projection: state.lens.projection(),
        background: theme::CAMERA_BACKGROUND,
        caption: super::caption::camera(),
        caption_corner: super::Corner::TopLeft,
    }
}
