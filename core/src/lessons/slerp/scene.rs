//! The interpolation lesson's pictures: ghost cameras at the keys a and b in the world, and on
//! the hypersphere the three interpolants side by side, each with ticks at t = 0, 1/8, ..., 1
//! (equal steps of t: their spacing is the speed) and its point at the current t.
//!
//! How the naive lerp is shown: its points are not on S³ (|q| < 1 inside the chord), so they
//! are drawn where the 4D points themselves project, `(x, y, z) / (1 + w)` (a central
//! projection from the pole, which keeps the chord straight), not where q/|q| would go. The
//! orientation the camera takes from a lerp point is q/|q|, which is nlerp's point on the arc
//! (the short way); the label at the lerp point gives its norm, the caption names the colours. slerp and nlerp walk the same
//! great arc, so they are told apart by their ticks: slerp's evenly spaced, nlerp's crowded
//! at the ends.

use glam::{DQuat, DVec3, DVec4};

use crate::camera::Pose;
use crate::display::{Align, DisplayList, Marker, Rgba};
use crate::hypersphere::{self, Stereo};
use crate::interp::Method;
use crate::numbers::fixed;
use crate::quat;
use crate::scene::camera_body::ghost_body;
use crate::scene::sphere::{finite_within, for_each_step};
use crate::state::{Interp, State};
use crate::theme::Palette;

/// The interpolation of `state` when it is in this lesson.
fn lesson_interp(state: &State) -> Option<&Interp> {
    state.interp.as_ref()
}

/// Where a quaternion (unit or not) is drawn: the projection of the 4D point itself.
fn image(q: DQuat) -> Option<DVec3> {
    let s =
        if (quat::length(q) - 1.0).abs() < 1e-12 { hypersphere::stereographic(q) } else { hypersphere::project_r4(DVec4::new(q.x, q.y, q.z, q.w)) };
    finite_within(s, 6.0)
}

/// The colour of a method's path in palette `pal`.
#[must_use]
pub fn color(pal: &Palette, m: Method) -> Rgba {
    match m {
        Method::Slerp => pal.slerp,
        Method::Nlerp => pal.nlerp,
        Method::Lerp => pal.lerp,
    }
}

/// The world view's extra: faint cameras at the keys a and b (the orientation the camera has at
/// t = 0, and the one it reaches at t = 1), labelled.
pub fn world_extras(list: &mut DisplayList, state: &State) {
    let Some(i) = lesson_interp(state) else {
        return;
    };
    let pal = state.presentation.theme.palette();
    for (q, name, key) in [(i.a, "a", pal.key_a), (i.b, "b", pal.key_b)] {
        let pose = Pose::orbit(state.target, q, state.distance());
        list.extend(ghost_body(pal, &pose, &state.lens, state.distance(), state.target));
        list.label(pose.eye, name, 15.0, key.mix(pal.text, 0.3), [0.0, -18.0], Align::Center);
    }
}

/// The hypersphere view's extras: each method's ticks and its point at t.
pub fn sphere_extras(list: &mut DisplayList, state: &State) {
    let Some(i) = lesson_interp(state) else {
        return;
    };
    let pal = state.presentation.theme.palette();
    // nlerp's path is slerp's arc: drawn over it, thinner, so both colours show.
    let n = 64;
    let path: Vec<_> = (0..=n).map(|k| image(crate::interp::nlerp(i.a, i.b, k as f64 / n as f64, i.way))).collect();
    for_each_step(&path, |_, a, b| list.segment(a, b, 1.0, pal.nlerp));
    for m in Method::ALL {
        for k in 0..=8 {
            let t = f64::from(k) / 8.0;
            if let Some(p) = image(crate::interp::interpolate(m, i.a, i.b, t, i.way)) {
                list.point(p, 2.5, color(pal, m), Marker::Disc);
            }
        }
        let q = crate::interp::interpolate(m, i.a, i.b, i.t, i.way);
        if let Some(p) = image(q) {
            list.point(p, 5.0, color(pal, m), Marker::Ring);
        }
    }
    // Only the lerp point is labelled (its norm is the point); the caption names the colours.
    let lerp = image(i.value(Method::Lerp));
    let text = |m: Method| color(pal, m).mix(pal.text, 0.3);
    if let Some(p) = lerp {
        let norm = norm_text(quat::length(i.value(Method::Lerp)));
        list.label(p, format!("lerp, |q| = {norm}"), 12.5, text(Method::Lerp), [10.0, 14.0], Align::Left);
    }
}

/// A norm with 3 decimals, or in full when below them, so "0" never hides a tiny one.
fn norm_text(norm: f64) -> String {
    if norm >= 1e-3 { fixed(norm, 3) } else { format!("{norm:.1e}") }
}

/// The hypersphere caption's lines for the lesson.
#[must_use]
pub fn caption(state: &State) -> Vec<String> {
    let Some(i) = lesson_interp(state) else {
        return Vec::new();
    };
    let lerp = i.value(Method::Lerp);
    let off = match hypersphere::project_r4(DVec4::new(lerp.x, lerp.y, lerp.z, lerp.w)) {
        Stereo::Finite(_) => "",
        Stereo::Infinity => " (at infinity)",
    };
    vec![
        "blue slerp, green nlerp (one arc), red lerp (the chord)".to_owned(),
        "dots at t = 0, 1/8, …, 1: their spacing is the speed".to_owned(),
        format!("lerp: its 4D point projected{off}, |q(t)| = {}", norm_text(quat::length(lerp))),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;

    fn view(s: &str) -> crate::scene::View {
        crate::scene::hypersphere_view(&State::parse(s).unwrap().state, DVec2::new(400.0, 450.0))
    }

    #[test]
    fn each_method_has_its_ticks_and_the_lerp_point_is_inside_the_chord() {
        let v = view("lesson=slerp&a=1,0,0,0&b=0,0.6,0.8,0&t=0.5");
        for m in Method::ALL {
            let ticks = v.list.points.iter().filter(|p| p.color == color(&crate::theme::LIGHT, m) && p.marker == Marker::Disc).count();
            assert_eq!(ticks, 9, "{m:?}");
        }
        // The lerp point at t = 1/2 is (1/2, 0.3i + 0.4j): it projects to 1/3 of b's direction,
        // nearer than slerp's tan(22.5°).
        let lerp = v.list.points.iter().find(|p| p.color == crate::theme::LIGHT.lerp && p.marker == Marker::Ring).unwrap();
        assert!((lerp.p - DVec3::new(0.6, 0.8, 0.0) / 3.0).length() < 1e-12, "{:?}", lerp.p);
        assert!(v.list.labels.iter().any(|l| l.text == "lerp, |q| = 0.707"));
        // Not drawn outside the lesson.
        let plain = view("a=1,0,0,0&b=0,0.6,0.8,0&t=0.5");
        assert!(plain.list.points.len() < v.list.points.len());
    }

    #[test]
    fn nearly_equal_and_nearly_opposite_keys_draw_finite_pictures() {
        for s in [
            "lesson=slerp&a=1,0,0,0&b=1,0.000001,0,0&t=0.5",
            "lesson=slerp&a=1,0,0,0&b=-1,0,0.000001,0&t=0.5",
            "lesson=slerp&a=1,0,0,0&b=-1,0,0.000001,0&t=0.5&way=long&interp=lerp",
        ] {
            let st = State::parse(s).unwrap().state;
            for p in crate::scene::panels(&st, None, 800, 450, 1.0) {
                assert!(p.view.list.is_finite(), "{s} {:?}", p.view.kind);
                assert!(p.view.caption.iter().all(|l| !l.contains("NaN")), "{s}");
            }
        }
    }
}
