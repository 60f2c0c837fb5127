//! [`State`] to its canonical text: keys in [`keys::ALL`] order (sorted at the end, so each
//! value is pushed where it is easiest to read), values equal to their
//! defaults left out, numbers in their shortest exact form.

use glam::DQuat;

use super::keys::{self, Lesson};
use super::number::format;
use super::{Lens, Rotation, State, default_sphere_view};
use crate::arcball::Mapping;
use crate::euler::EulerOrder;
use crate::interp::{Method, Way};
use crate::quat;

pub(super) fn print(s: &State) -> String {
    let mut out: Vec<(&str, String)> = Vec::new();
    let defaults = State::default();
    if let Some(l) = s.lesson {
        out.push(("lesson", Lesson::name(l).to_owned()));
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
    if s.lesson == Some(Lesson::Matrices) && s.probe != defaults.probe {
        out.push(("probe", list(&s.probe.to_array())));
    }
    if s.sphere != default_sphere_view() {
        out.push(("sphere", quaternion(s.sphere)));
    }
    if !s.trail.is_empty() {
        out.push(("trail", s.trail.iter().map(|q| quaternion(*q)).collect::<Vec<_>>().join(";")));
    }
    if s.arcball.mapping != Mapping::default() {
        let name = match s.arcball.mapping {
            Mapping::Shoemake => "shoemake",
            Mapping::Screen => "screen",
        };
        out.push(("arcball", name.to_owned()));
    }
    if s.arcball.constraint != Default::default() {
        out.push(("axis", keys::constraint_name(s.arcball.constraint).to_owned()));
    }
    if s.lesson == Some(Lesson::Algebra) {
        let d = crate::algebra::Pair::default();
        for (key, q, default) in [("q1", s.algebra.q1, d.q1), ("q2", s.algebra.q2, d.q2)] {
            if q != default {
                out.push((key, quaternion(q)));
            }
        }
    }
    if let Some(d) = &s.ball_drag {
        out.push(("p0", list(&d.p0.to_array())));
        out.push(("p1", list(&d.p1.to_array())));
    }
    for (key, value) in [("turn", s.turn), ("replay", s.replay)] {
        if value != 0.0 {
            out.push((key, format(value)));
        }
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
    out.sort_by_key(|(k, _)| key_index(k));
    out.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join("&")
}

fn key_index(key: &str) -> usize {
    keys::ALL.iter().position(|k| *k == key).unwrap_or(usize::MAX)
}

/// `w,x,y,z`.
pub(crate) fn quaternion(q: DQuat) -> String {
    list(&quat::to_wxyz(q))
}

fn list(xs: &[f64]) -> String {
    xs.iter().map(|x| format(*x)).collect::<Vec<_>>().join(",")
}
