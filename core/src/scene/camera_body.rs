//! The camera drawn in the world: a body, its frustum, its image plane with an "up" tab, its
//! local axes and its line of sight, all from its pose and lens.

use glam::DVec3;

use super::shapes::{arrow, boxed, tip_label};
use crate::axis::Axis;
use crate::camera::Pose;
use crate::display::{Align, DisplayList, Marker};
use crate::state::Lens;
use crate::theme::Palette;

/// The camera of `pose` with `lens` in palette `pal`, its frustum drawn out to the plane through
/// the target at `dist` (the picture it takes is what lies inside).
#[must_use]
pub fn camera_body(pal: &Palette, pose: &Pose, lens: &Lens, dist: f64, target: DVec3) -> DisplayList {
    let mut list = DisplayList::new();
    let [right, up, back] = pose.axes();
    let eye = pose.eye;
    // Sizes scale gently with the distance so that a far camera stays visible.
    let s = size(dist);

    let body = pal.camera;
    let light = body.mix(pal.background, 0.25);
    let dark = body.mix(pal.background, 0.08);
    boxed(
        &mut list,
        eye + back * (0.2 * s),
        [right, up, back],
        DVec3::new(0.22, 0.15, 0.16) * s,
        [dark, dark, light, dark, dark, light],
        Some((1.0, pal.text)),
    );

    // The frustum: its edges run from the eye through the corners of the picture out to the
    // plane through the target, where the rectangle is what fills the picture. Lines only,
    // with a faint fill, so the subject stays visible through it.
    let half_h = (0.5 * lens.fov.to_radians()).tan();
    let half_w = half_h * lens.aspect;
    let forward = -back;
    let corner = |d: f64, sx: f64, sy: f64| eye + d * (forward + sx * half_w * right + sy * half_h * up);
    let plane = [corner(dist, -1., -1.), corner(dist, 1., -1.), corner(dist, 1., 1.), corner(dist, -1., 1.)];
    for i in 0..4 {
        list.segment(eye, plane[i], 1.0, pal.frustum.with_alpha(150));
        list.segment(plane[i], plane[(i + 1) % 4], 1.5, pal.frustum.with_alpha(190));
    }
    list.quad(plane, pal.frustum.with_alpha(14));
    // The near plane, when it is far enough from the eye to be seen.
    if lens.near < dist && lens.near > 0.02 * dist {
        let near = [corner(lens.near, -1., -1.), corner(lens.near, 1., -1.), corner(lens.near, 1., 1.), corner(lens.near, -1., 1.)];
        list.polyline(&[near[0], near[1], near[2], near[3], near[0]], 1.25, pal.frustum);
    }
    // A small "up" tab on top of the picture's rectangle: the camera's roll at a glance.
    let top_mid = corner(dist, 0.0, 1.0);
    let tab = 0.12 * half_w.min(half_h) * dist;
    list.triangle([top_mid - right * tab, top_mid + right * tab, top_mid + up * (tab * 1.3)], pal.y.with_alpha(200));

    // The camera's local axes (lower case: x, y, z of the camera; the world's are upper case).
    for axis in Axis::ALL {
        let dir = pose.axes()[axis.index()];
        let tip = eye + dir * (0.9 * s);
        arrow(&mut list, eye, tip, 0.16 * s, 2.5, pal.axis(axis));
        tip_label(&mut list, tip + dir * (0.18 * s), &axis.letter().to_ascii_lowercase().to_string(), pal.axis(axis));
    }
    // Line of sight to the target.
    list.dashed(eye, target, 14, 1.25, pal.text_muted);
    list.point(target, 3.5, pal.text_muted, Marker::Disc);
    list.label(eye - up * (0.3 * s), "camera", 13.0, pal.text, [0.0, 14.0], Align::Center);
    list
}

/// The camera of `pose` faded towards the background and without its labels: an orientation
/// to compare the real camera with (the interpolation's keys, a `reach` exercise's target).
#[must_use]
pub fn ghost_body(pal: &Palette, pose: &Pose, lens: &Lens, dist: f64, target: DVec3) -> DisplayList {
    let mut ghost = camera_body(pal, pose, lens, dist, target);
    ghost.labels.clear();
    let faded = |c: crate::display::Rgba| c.mix(pal.background.with_alpha(c.a), 0.7);
    for s in &mut ghost.segments {
        s.color = faded(s.color);
    }
    for t in &mut ghost.triangles {
        t.color = faded(t.color);
    }
    for p in &mut ghost.points {
        p.color = faded(p.color);
    }
    ghost
}

/// The size of what is drawn around a camera at distance `dist` from its target (its body, the
/// gimbal rings, a lesson's ghosts), relative to the default distance of 5: it grows with the
/// orbit so that it reads at any zoom, within [0.4, 4].
#[must_use]
pub fn size(dist: f64) -> f64 {
    (dist / 5.0).clamp(0.4, 4.0)
}
