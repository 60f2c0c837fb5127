//! [`State`] to its canonical text: keys in canonical order ([`keys::position`]) (sorted at the end, so each
//! value is pushed where it is easiest to read), values equal to their
//! defaults left out, numbers in their shortest exact form.

use glam::DQuat;

use super::keys;
use super::{Lens, Rotation, State, default_sphere_view};
use crate::arcball::Mapping;
use crate::euler::EulerOrder;
use crate::exact::format;
use crate::interp::{Method, Way};
use crate::quat;

pub(super) fn print(s: &State) -> String {
    let mut out: Vec<(&'static str, String)> = Vec::new();
    let defaults = State::default();
    if let Some(l) = s.lesson {
        out.push(("lesson", l.info().name.to_owned()));
    }
    match s.rotation {
        Rotation::Quat(q) => {
            if q != DQuat::IDENTITY && s.interp.is_none() {
                out.push(("q", quaternion(q)));
            }
        }
        Rotation::Euler { deg } => {
            out.push(("model", "euler".to_owned()));
            if deg != [0.0; 3] {
                out.push(("euler", list(&deg)));
            }
        }
        Rotation::Polar { azimuth, elevation, radius } => {
            out.push(("model", "polar".to_owned()));
            if [azimuth, elevation, radius] != [0.0, 0.0, 5.0] {
                out.push(("polar", list(&[azimuth, elevation, radius])));
            }
        }
    }
    if s.order != EulerOrder::default() {
        out.push(("order", s.order.name().to_owned()));
    }
    if s.target != defaults.target {
        out.push(("target", list(&s.target.to_array())));
    }
    if s.dist != defaults.dist && !matches!(s.rotation, Rotation::Polar { .. }) {
        out.push(("dist", format(s.dist)));
    }
    if let Some(i) = &s.interp {
        out.push(("a", quaternion(i.a)));
        out.push(("b", quaternion(i.b)));
        out.push(("t", format(i.t)));
        if i.method != Method::default() {
            out.push(("interp", i.method.name().to_owned()));
        }
        if i.way != Way::default() {
            out.push(("way", i.way.name().to_owned()));
        }
    }
    let lens = Lens::default();
    for (key, value, default) in
        [("fov", s.lens.fov, lens.fov), ("aspect", s.lens.aspect, lens.aspect), ("near", s.lens.near, lens.near), ("far", s.lens.far, lens.far)]
    {
        if value != default {
            out.push((key, format(value)));
        }
    }
    if s.sphere != default_sphere_view() {
        out.push(("sphere", quaternion(s.sphere)));
    }
    if !s.trail.is_empty() {
        out.push(("trail", s.trail.iter().map(|q| quaternion(*q)).collect::<Vec<_>>().join(";")));
    }
    if s.arcball.mapping != Mapping::default() {
        out.push(("arcball", s.arcball.mapping.name().to_owned()));
    }
    if s.arcball.constraint != Default::default() {
        out.push(("axis", s.arcball.constraint.name().to_owned()));
    }
    if let Some(d) = &s.ball_drag {
        out.push(("p0", list(&d.p0.to_array())));
        out.push(("p1", list(&d.p1.to_array())));
    }
    if let Some(l) = s.lesson {
        (l.keys().print)(s, &mut out);
    }
    let shown = &s.presentation;
    if shown.views != defaults.presentation.views {
        out.push(("views", shown.views.name()));
    }
    if let Some(panel) = shown.panel {
        out.push(("panel", panel.name().to_owned()));
    }
    if shown.scale != defaults.presentation.scale {
        out.push(("scale", format(shown.scale)));
    }
    if shown.theme != defaults.presentation.theme {
        out.push(("theme", shown.theme.name().to_owned()));
    }
    out.sort_by_key(|(k, _)| keys::position(k, s.lesson).unwrap_or((usize::MAX, 0)));
    out.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join("&")
}

/// `w,x,y,z`.
#[must_use]
pub fn quaternion(q: DQuat) -> String {
    list(&quat::to_wxyz(q))
}

/// Numbers separated by commas, each in its shortest exact form.
#[must_use]
pub fn list(xs: &[f64]) -> String {
    xs.iter().map(|x| format(*x)).collect::<Vec<_>>().join(",")
}
