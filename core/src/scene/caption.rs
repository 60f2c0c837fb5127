//! The captions of the views: a title and the numbers that view is about, so a picture on a
//! slide says what it shows. Every number comes from the same state methods the views use.

use glam::DVec2;

use super::Corner;
use crate::euler::Euler;
use crate::hypersphere::{self, Stereo};
use crate::numbers::{degrees, fixed, quaternion, vector};
use crate::polar::Polar;
use crate::quat;
use crate::report::euler_angles;
use crate::state::{Rotation, State};
use crate::viewport::Rect;

/// The world view: which model drives the camera, with its values.
#[must_use]
pub fn world(state: &State) -> Vec<String> {
    let q = state.orientation();
    let title = match state.lesson {
        Some(l) => format!("{} · world view", crate::lessons::info(l).title),
        None => format!("World · camera at distance {}", fixed(state.distance(), 3)),
    };
    let mut lines = vec![title];
    match (&state.interp, state.rotation) {
        (Some(i), _) => lines.push(format!("{}(a, b, t = {}), {} way", i.method.name(), fixed(i.t, 3), i.way.name())),
        (None, Rotation::Euler { .. }) => {
            let (e, deg, _) = euler_angles(state);
            lines.push(euler_line(&e, deg));
            if let Some(lock) = e.gimbal_lock() {
                let (a, b) = (lock.first.letter(), lock.third.letter());
                lines.push(format!("gimbal lock: 2 dof, only {a} {} {b} counts", lock.combination.symbol()));
            }
            lines.extend(super::lesson_euler_replay::caption(state));
        }
        (None, Rotation::Polar { azimuth, elevation, radius }) => {
            lines.push(format!("polar: az {}°, el {}°, r {}", fixed(azimuth, 2), fixed(elevation, 2), fixed(radius, 3)));
            let polar = Polar { azimuth: azimuth.to_radians(), elevation: elevation.to_radians(), radius };
            if polar.at_pole() {
                lines.push("at the pole: azimuth only twists the view".to_owned());
            }
        }
        (None, Rotation::Quat(_)) => {}
    }
    if state.lesson == Some(crate::state::Lesson::Polar) {
        lines.extend(super::lesson_polar::caption_lines(state));
    }
    if state.lesson == Some(crate::state::Lesson::Arcball) {
        lines.extend(super::lesson_arcball::caption_lines(state));
    }
    lines.push(format!("q = {}", quaternion(q)));
    lines
}

fn euler_line(e: &Euler, deg: [f64; 3]) -> String {
    let parts: Vec<String> = e.order.axes().iter().zip(deg).map(|(a, d)| format!("{} {}°", a.letter(), fixed(d, 2))).collect();
    format!("Euler {} (intrinsic): {}", e.order.name(), parts.join(", "))
}

/// The camera's own view (small: an inset has room for its title only).
#[must_use]
pub fn camera() -> Vec<String> {
    vec!["Camera view".to_owned()]
}

/// The hypersphere view: the projection and where q and -q land.
#[must_use]
pub fn hypersphere(state: &State) -> Vec<String> {
    let q = state.orientation();
    let (axis, angle) = quat::to_axis_angle(q);
    let at = |s: Stereo| match s {
        Stereo::Finite(p) => format!("|s| = {}", fixed(p.length(), 3)),
        Stereo::Infinity => "at infinity".to_owned(),
    };
    let s = hypersphere::stereographic(q);
    let mut lines = vec![
        "Hypersphere S³ · s = (x, y, z) / (1 + w)".to_owned(),
        format!("q: {} about {}", degrees(angle), vector(axis, 3)),
        format!("q {} = tan(θ/4), −q {}", at(s), at(hypersphere::antipode(s))),
    ];
    lines.extend(super::lesson_doublecover::caption(state));
    lines.extend(super::lesson_slerp::caption(state));
    lines
}

/// The caption's text size and its distance from the view's edges, CSS px.
pub const EM: f32 = 13.5;
pub const PAD: f32 = 9.0;
/// The distance between caption lines, CSS px.
pub const LINE: f32 = 1.3 * EM;

/// Where line `i` of an `n`-line caption in `corner` of `rect` is anchored (left edge,
/// vertical centre); `rect` and the result in device px, `scale` device px per CSS px. Both
/// renderers place captions through this one function.
#[must_use]
pub fn line_anchor(corner: Corner, rect: Rect, n: usize, i: usize, scale: f64) -> DVec2 {
    let (pad, line) = (f64::from(PAD) * scale, f64::from(LINE) * scale);
    let top = match corner {
        Corner::TopLeft => rect.y + pad,
        Corner::BottomLeft => rect.y + rect.h - pad - line * n as f64,
    };
    DVec2::new(rect.x + pad, top + (i as f64 + 0.5) * line)
}

/// The share of a view's height that an `n`-line caption takes, with its padding: the observer
/// keeps that band free (at most 45%, for tiny pictures).
#[must_use]
pub fn band(n: usize, height: f64) -> f64 {
    if n == 0 || height.is_nan() || height <= 0.0 {
        return 0.0;
    }
    ((n as f64 * f64::from(LINE) + 2.0 * f64::from(PAD)) / height).clamp(0.0, 0.45)
}
