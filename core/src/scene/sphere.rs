//! The hypersphere view: the camera's orientation q as a point of S³, stereographically
//! projected from -1 into the w = 0 space (`s = v / (1 + w)`).
//!
//! What the picture teaches:
//! - the identity is the origin; a rotation by θ lies on the shell |s| = tan(θ/4): 90° on
//!   the small sphere of radius tan 22.5° ≈ 0.414, 180° on the unit sphere, 270° on the big
//!   one of radius tan 67.5° ≈ 2.414, and 360° (q = -1) at infinity;
//! - the direction of s from the origin is the rotation axis, so the i, j, k axes are the
//!   rotations about X, Y and Z;
//! - -q, the same orientation, is the other point, at -s/|s|² on the far side: every
//!   orientation appears twice (the double cover), once inside the unit sphere and once
//!   outside (or both on it for 180°).

use glam::{DQuat, DVec2, DVec3, DVec4};

use super::observer::observer;
use super::shapes::{arrow, circle, dashed_circle, plane_basis, tip_label};
use super::{View, ViewKind};
use crate::axis::Axis;
use crate::display::{Align, DisplayList, Marker};
use crate::hypersphere::{self, Stereo};
use crate::interp::{self, Method};
use crate::quat;
use crate::state::State;
use crate::theme::Palette;

/// The half extent of the picture: a little beyond the 270° shell.
pub const EXTENT: f64 = 2.55;
/// Points further out than this are pinned to the edge of the picture (and say how far they are).
const PIN: f64 = 2.85;

/// The hypersphere view of a state; `size` is the view's size in CSS px (for its aspect, and
/// the band its caption takes).
#[must_use]
pub fn hypersphere_view(state: &State, size: DVec2) -> View {
    let mut caption = super::caption::hypersphere(state);
    if let Some(lesson) = state.lesson {
        lesson.sphere_caption(state, &mut caption);
    }
    let band = super::caption::band(caption.len(), size.y);
    let (observer, projection) = observer(state.sphere, DVec3::ZERO, EXTENT, 0.86, size.x / size.y, -band);
    let pal = state.presentation.theme.palette();
    let eye = observer.eye;
    let mut list = DisplayList::new();
    shells(&mut list, pal, eye);
    axes(&mut list, pal);
    trail(&mut list, pal, &state.trail);
    if let Some(i) = &state.interp {
        interpolation(&mut list, pal, i, observer.axes()[0]);
    }
    if let Some(lesson) = state.lesson {
        lesson.sphere(state, &mut list, observer.axes());
    }
    // Which way is right on screen: labels of points pinned at the edge go inwards.
    let right = observer.axes()[0];
    orientation(&mut list, pal, state.orientation(), right);
    pal.adapt(&mut list, pal.background);
    View {
        kind: ViewKind::Hypersphere,
        list,
        view: observer.view(),
        projection,
        background: pal.background,
        palette: pal,
        caption,
        // The top is where j points; the bottom has only the faint negative half-axes.
        caption_corner: super::Corner::BottomLeft,
    }
}

/// The shells of 90°, 180° and 270° rotations: each drawn by its outline as the observer sees
/// it (the circle where the lines of sight graze the sphere), plus, for the unit sphere,
/// its three great circles in the coordinate planes.
fn shells(list: &mut DisplayList, pal: &Palette, eye: DVec3) {
    let unit = 1.0;
    for (axis_u, axis_v) in [(DVec3::X, DVec3::Y), (DVec3::Y, DVec3::Z), (DVec3::Z, DVec3::X)] {
        circle(list, DVec3::ZERO, (axis_u, axis_v), unit, 96, 1.0, pal.shell_180.with_alpha(110));
    }
    let shells = [(90.0, pal.shell_90, 1.75, false), (180.0, pal.shell_180, 2.25, false), (270.0, pal.shell_270, 1.75, true)];
    let d = eye.length();
    let (u, v) = plane_basis(eye);
    for (deg, color, width, dashed) in shells {
        let r = hypersphere::shell_radius(f64::to_radians(deg));
        // A sphere of radius r seen from distance d: its outline is the circle of radius
        // r·sqrt(1 - r²/d²) centred r²/d towards the eye.
        let center = eye * (r * r / (d * d));
        let radius = r * (1.0 - r * r / (d * d)).max(0.0).sqrt();
        if dashed {
            dashed_circle(list, center, (u, v), radius, 120, width, color);
        } else {
            circle(list, center, (u, v), radius, 120, width, color);
        }
        // The label sits on the outline, up and to the left, where no axis runs.
        let at = center + radius * (-0.6 * u + 0.8 * v).normalize();
        list.label(at, format!("{deg}°"), 13.0, color.mix(pal.text, 0.35), [0.0, -9.0], Align::Center);
    }
}

/// The i, j, k axes (the rotations about X, Y, Z), with the points ±1 where they pierce the
/// unit sphere (the 180° turns about them).
fn axes(list: &mut DisplayList, pal: &Palette) {
    for (axis, name) in Axis::ALL.into_iter().zip(["i", "j", "k"]) {
        let dir = axis.unit();
        let color = pal.axis(axis);
        list.segment(-dir * EXTENT, DVec3::ZERO, 1.25, color.with_alpha(120));
        arrow(list, DVec3::ZERO, dir * EXTENT, 0.14, 1.75, color);
        tip_label(list, dir * (EXTENT + 0.2), name, color);
    }
}

/// The recent path, fading from old to new.
fn trail(list: &mut DisplayList, pal: &Palette, trail: &[DQuat]) {
    let n = trail.len() as f64;
    let images: Vec<Option<DVec3>> = trail.iter().map(|q| finite_within(hypersphere::stereographic(*q), 6.0)).collect();
    // Faded by mixing towards the background rather than by alpha: opaque pieces overlap at
    // their round caps without darker beads at the joints.
    for_each_step(&images, |i, a, b| list.segment(a, b, 3.0, pal.q.mix(pal.background, 0.85 - 0.75 * (i + 1) as f64 / n)));
}

/// Calls `f(i, a, b)` for each consecutive pair of points that are both drawn and close: a
/// path is broken where a point is off the picture or where it jumps (passing near the pole,
/// where the projection tears S³ open).
pub fn for_each_step(points: &[Option<DVec3>], mut f: impl FnMut(usize, DVec3, DVec3)) {
    for (i, w) in points.windows(2).enumerate() {
        if let [Some(a), Some(b)] = *w
            && (a - b).length() < 1.0
        {
            f(i, a, b);
        }
    }
}

/// The keys a and b, the slerp path between them (a great arc of S³, a circle arc here) and
/// the naive lerp's chord through the inside of S³ (central projection keeps it straight).
fn interpolation(list: &mut DisplayList, pal: &Palette, i: &crate::state::Interp, right: DVec3) {
    let b_end = interp::slerp(i.a, i.b, 1.0, i.way);
    let n = 64;
    let path: Vec<Option<DVec3>> =
        (0..=n).map(|k| finite_within(hypersphere::stereographic(interp::slerp(i.a, i.b, k as f64 / n as f64, i.way)), 6.0)).collect();
    for_each_step(&path, |_, a, b| list.segment(a, b, 2.5, pal.slerp));
    let chord: Vec<Option<DVec3>> = (0..=16)
        .map(|k| {
            let l = interp::interpolate(Method::Lerp, i.a, i.b, k as f64 / 16.0, i.way);
            finite_within(hypersphere::project_r4(DVec4::new(l.x, l.y, l.z, l.w)), 6.0)
        })
        .collect();
    // Dashed: every other step.
    for_each_step(&chord, |k, a, b| {
        if k % 2 == 0 {
            list.segment(a, b, 1.5, pal.lerp);
        }
    });
    marker(list, pal, hypersphere::stereographic(i.a), "a", pal.key_a, Marker::Disc, right);
    marker(list, pal, hypersphere::stereographic(i.b), "b", pal.key_b, Marker::Disc, right);
    if quat::dot(b_end, i.b) < 0.0 {
        marker(list, pal, hypersphere::stereographic(b_end), "−b", pal.key_b, Marker::Ring, right);
    }
}

/// q, its antipode -q, and the dashed line through the origin that joins them.
fn orientation(list: &mut DisplayList, pal: &Palette, q: DQuat, right: DVec3) {
    let s = hypersphere::stereographic(q);
    let anti = hypersphere::antipode(s);
    if let (Some(a), Some(b)) = (finite_within(s, PIN), finite_within(anti, PIN)) {
        list.dashed(a, b, 9, 1.25, pal.text_muted);
    }
    marker(list, pal, anti, "−q", pal.antipode, Marker::Ring, right);
    marker(list, pal, s, "q", pal.q, Marker::Disc, right);
}

/// A labelled point at a projected position; one beyond the edge of the picture is pinned to
/// the edge in its direction and its label says how far out it really is; infinity is said.
/// Where a point with image `s` is drawn in the hypersphere view: at `s` itself, or pinned
/// to the edge of the picture in its direction when it is further out; `None` at infinity.
/// (The page's `layout()` reports q's position through this too.)
#[must_use]
pub fn marker_position(s: Stereo) -> Option<DVec3> {
    match s {
        Stereo::Finite(p) if p.length() <= PIN => Some(p),
        Stereo::Finite(p) => Some(p.normalize() * PIN),
        Stereo::Infinity => None,
    }
}

pub fn marker(list: &mut DisplayList, pal: &Palette, s: Stereo, name: &str, color: crate::display::Rgba, marker: Marker, right: DVec3) {
    match (s, marker_position(s)) {
        (Stereo::Finite(p), Some(at)) if at == p => {
            list.point(p, 7.0, color, marker);
            list.label(p, name, 15.0, color.mix(pal.text, 0.3), [14.0, -12.0], Align::Left);
        }
        (Stereo::Finite(p), Some(pinned)) => {
            list.point(pinned, 5.0, color.fade(0.6), marker);
            // On the right half of the picture the text runs leftwards, so it stays inside.
            let (offset, align) = if pinned.dot(right) > 0.0 { ([-12.0, -12.0], Align::Right) } else { ([12.0, -12.0], Align::Left) };
            list.label(pinned, format!("{name} far out (|s| = {:.0})", p.length()), 13.0, color.mix(pal.text, 0.3), offset, align);
        }
        _ => {
            // The pole -1 itself: no direction to pin it in, so say it in words at the bottom.
            list.label(
                DVec3::new(0.0, -PIN, 0.0),
                format!("{name} = −1 is at infinity (a 360° turn)"),
                13.0,
                color.mix(pal.text, 0.3),
                [0.0, 0.0],
                Align::Center,
            );
        }
    }
}

#[must_use]
pub fn finite_within(s: Stereo, limit: f64) -> Option<DVec3> {
    match s {
        Stereo::Finite(p) if p.length() <= limit => Some(p),
        _ => None,
    }
}
