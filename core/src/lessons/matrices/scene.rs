//! What the camera-matrices lesson adds to the world and camera views: the whole frustum from
//! the near to the far plane (the volume the projection maps to the NDC cube), and the probe
//! with its ray from the eye.

use glam::DVec3;

use crate::display::{Align, DisplayList, Marker};
use crate::lessons::matrices::model::trace;
use crate::state::State;
use crate::theme::Palette;

/// The corners of the frustum's rectangle at distance `d` in front of the eye, counter-clockwise
/// from bottom left.
fn rectangle(state: &State, d: f64) -> [DVec3; 4] {
    let pose = state.pose();
    let [right, up, back] = pose.axes();
    let half_h = (0.5 * state.lens.fov.to_radians()).tan();
    let half_w = half_h * state.lens.aspect;
    let corner = |sx: f64, sy: f64| pose.eye + d * (-back + sx * half_w * right + sy * half_h * up);
    [corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)]
}

/// The frustum between the near and far planes, the two planes named, the probe and its ray.
#[must_use]
pub fn world_extras(state: &State) -> DisplayList {
    let pal = state.presentation.theme.palette();
    let mut list = DisplayList::new();
    let (near, far) = (rectangle(state, state.lens.near), rectangle(state, state.lens.far));
    for (plane, name, alpha) in [(near, "near", 40), (far, "far", 18)] {
        list.polyline(&[plane[0], plane[1], plane[2], plane[3], plane[0]], 2.0, pal.frustum);
        list.quad(plane, pal.frustum.with_alpha(alpha));
        list.label(plane[3].lerp(plane[2], 0.5), name, 13.0, pal.text_muted, [0.0, -10.0], Align::Center);
    }
    for i in 0..4 {
        list.segment(near[i], far[i], 1.25, pal.frustum.with_alpha(200));
    }
    let p = state.params.get::<super::params::Probe>().0;
    let t = trace(&state.pose(), &state.lens, p);
    let eye = state.pose().eye;
    // The ray from the eye through the probe: every point on it lands on the same pixel.
    list.segment(eye, p, 2.0, pal.probe.with_alpha(220));
    probe(&mut list, pal, p, if t.inside { "p" } else { "p (outside)" });
    list
}

/// The probe where the camera sees it (the renderers drop it when it is behind the eye).
#[must_use]
pub fn camera_extras(state: &State) -> DisplayList {
    let mut list = DisplayList::new();
    probe(&mut list, state.presentation.theme.palette(), state.params.get::<super::params::Probe>().0, "p");
    list
}

/// The probe's marker and label at `at` (world or NDC display coordinates), in the palette's
/// probe colour (a magenta that no axis, face or path uses in the light palette).
pub fn probe(list: &mut DisplayList, pal: &Palette, at: DVec3, name: &str) {
    list.point(at, 6.5, pal.probe, Marker::Disc);
    list.label(at, name, 15.0, pal.probe.mix(pal.text, 0.3), [12.0, -12.0], Align::Left);
}
