//! The double-cover lesson's pictures: the camera through q and through −q side by side (the
//! same picture: a rotation matrix has every entry quadratic in q), the eye's orbit for the
//! turn in the world, and on the hypersphere the great circle the turn walks along, the arc
//! walked so far and its angles.

use glam::DVec3;

use super::keys::numbers;
use crate::display::{Align, DisplayList, Marker};
use crate::hypersphere;
use crate::motion::{self, MAX_TURN};
use crate::numbers::fixed;
use crate::scene::camera_view;
use crate::scene::shapes::circle;
use crate::scene::sphere::{finite_within, for_each_step};
use crate::state::{Rotation, State};
use crate::view::{View, ViewKind};
use crate::viewport::Rect;

/// The two cameras, q and −q: insets of the world view side by side, or halves of `cell` each
/// letterboxed to the lens.
#[must_use]
pub fn cameras(cell: Rect, aspect: f64, inset: bool) -> Vec<(ViewKind, Rect)> {
    crate::scene::layout::two_cameras(cell, aspect, inset, ViewKind::CameraMinus)
}

/// The camera through q, captioned as such.
#[must_use]
pub fn camera_q_view(state: &State) -> View {
    View { caption: vec!["Camera · q".to_owned()], ..camera_view(state) }
}

/// The same camera with its orientation negated: a state whose quaternion is −q (no turn on
/// top), drawn by the same camera view. Its view matrix equals q's (tested), so the picture
/// is the same.
#[must_use]
pub fn camera_minus_view(state: &State) -> View {
    let mut minus = state.clone();
    minus.rotation = Rotation::Quat(-state.orientation());
    minus.interp = None;
    minus.fold_motion();
    // The quaternion model keeps the distance in `dist` (polar has it in its radius).
    minus.dist = state.distance();
    View { kind: ViewKind::CameraMinus, caption: vec!["Camera · −q (the same)".to_owned()], ..camera_view(&minus) }
}

/// The world view's extra: the horizontal circle the eye travels on during the turn (about the
/// vertical through the target).
pub fn world_extras(list: &mut DisplayList, state: &State) {
    let pal = state.presentation.theme.palette();
    let q0 = state.rotation.orientation(state.order);
    let eye0 = crate::camera::orbit_eye(state.target, q0, state.distance());
    let center = DVec3::new(state.target.x, eye0.y, state.target.z);
    let radius = (eye0 - center).length();
    if radius > 1e-9 {
        circle(list, center, (DVec3::X, DVec3::Z), radius, 96, 1.25, pal.q.with_alpha(150));
    }
}

/// The hypersphere view's extras: the great circle `rot(Y, φ) q₀` for φ in [0°, 720°] (faint),
/// the arc walked so far (bold) and q₀ marked; the angles are in the caption.
pub fn sphere_extras(list: &mut DisplayList, state: &State) {
    let d = numbers(state);
    let pal = state.presentation.theme.palette();
    let n = 240;
    let point = |phi: f64| finite_within(hypersphere::stereographic(motion::turned(d.q0, phi)), 6.0);
    let circle: Vec<_> = (0..=n).map(|k| point(MAX_TURN * k as f64 / n as f64)).collect();
    for_each_step(&circle, |_, a, b| list.segment(a, b, 1.25, pal.q.with_alpha(90)));
    let steps = ((d.turn_deg / MAX_TURN * n as f64).ceil() as usize).max(1);
    let walked: Vec<_> = (0..=steps).map(|k| point(d.turn_deg * k as f64 / steps as f64)).collect();
    for_each_step(&walked, |_, a, b| list.segment(a, b, 3.5, pal.q.mix(pal.background, 0.25)));
    // q₀, labelled below its point: at a full turn −q is there too, labelled above it.
    if d.turn_deg != 0.0
        && let Some(at) = finite_within(hypersphere::stereographic(d.q0), 6.0)
    {
        let color = pal.q.mix(pal.text, 0.4);
        list.point(at, 5.0, color, Marker::Ring);
        list.label(at, "q₀ (turn 0)", 13.0, color, [12.0, 12.0], Align::Left);
    }
}

/// The hypersphere caption's lines for the lesson: the two angles, named.
#[must_use]
pub fn caption(state: &State) -> Vec<String> {
    let d = numbers(state);
    vec![
        format!("turn {}° about Y: q walked {}° along a great circle", fixed(d.turn_deg, 1), fixed(d.s3_travelled_deg, 1)),
        format!("q₀ to q: {}° apart on S³, a rotation of {}°", fixed(d.s3_arc_deg, 1), fixed(d.rotation_deg, 1)),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::layout;
    use crate::test_util::state;
    use glam::DVec2;

    #[test]
    fn q_and_minus_q_give_the_same_camera() {
        for s in ["lesson=doublecover&q=0.5,0.5,0.5,0.5", "lesson=doublecover&q=0.3,-0.2,0.9,0.1&turn=130&dist=3", "lesson=doublecover&q=-1,0,0,0"] {
            let s = state(s);
            let (q, minus) = (camera_q_view(&s), camera_minus_view(&s));
            // Exactly: every entry of the rotation matrix is a product of two components
            // (or 1 minus twice a sum of squares), unchanged by negating all four.
            assert_eq!(q.view, minus.view, "{s}");
            assert_eq!(q.projection, minus.projection);
            assert_eq!(q.list, minus.list);
            assert_eq!(q.view, s.pose().view());
        }
    }

    #[test]
    fn the_lesson_has_two_insets_side_by_side_inside_the_world() {
        let s = state("lesson=doublecover&q=0.5,0.5,0.5,0.5");
        let l = layout(800.0, 450.0, &s);
        let kinds: Vec<_> = l.iter().map(|(k, _)| *k).collect();
        assert_eq!(kinds, [ViewKind::World, ViewKind::Hypersphere, ViewKind::Camera, ViewKind::CameraMinus]);
        let (world, a, b) = (l[0].1, l[2].1, l[3].1);
        assert!(a.x + a.w < b.x && b.x + b.w <= world.x + world.w && a.y == b.y && a.w == b.w);
        assert!((a.aspect() - s.lens.aspect).abs() < 1e-12);
        // Elsewhere there is one inset.
        assert_eq!(layout(800.0, 450.0, &State::default()).len(), 3);
    }

    #[test]
    fn the_walked_arc_grows_with_the_turn() {
        let v = |turn: f64| {
            let s = state(&format!("lesson=doublecover&q=0.5,0.5,0.5,0.5&turn={turn}"));
            crate::scene::hypersphere_view(&s, DVec2::new(400.0, 450.0)).list.segments.iter().filter(|g| g.width == 3.5).count()
        };
        assert!(v(0.0) < v(180.0) && v(180.0) < v(540.0));
    }
}
