//! The arcball lesson's overlay: the ball drawn over the world view exactly where the drag
//! uses it, in ball units, with the drag held in the state (`p0`, `p1`).
//!
//! The overlay is a view of its own ([`ViewKind::Ball`]) on the world view's rectangle, with a
//! transparent background and an orthographic projection whose unit is the ball's radius:
//! the ball is centred, its radius half the shorter side (`arcball::Ball::fit`, the page's
//! `drag::ball`). Looking along view -Z, the lift of a point `(x, y)` onto the ball,
//! `(x, y, sqrt(1 - x² - y²))`, is drawn exactly at `(x, y)`: under the pointer.
//!
//! Shoemake's mapping: the rim; p₀ and p₁ lifted; the drag arc between them (α); the rotation
//! arc from p₀ twice as long (2α, on the same great circle: the rotation is about p₀ × p₁, at
//! right angles to both); the axis p₀ × p₁; for a constrained drag the constraint axis and its
//! great circle, on which the constrained points lie. Behind the ball (z < 0) lines fade.
//! The lecture's screen mapping draws its own picture: the square around the ball as the
//! screen, each side a full turn, with the drag's yaw and pitch legs.

use std::f64::consts::TAU;

use glam::{DMat4, DVec2, DVec3, DVec4};

use crate::arcball::{Constraint, Mapping};
use crate::display::{Align, DisplayList, Marker, Rgba};
use crate::lessons::arcball::model::{BallDrag, arc_angle};
use crate::numbers::fixed;
use crate::quat;
use crate::scene::shapes::{arrow, circle, dashed_circle, plane_basis};
use crate::state::State;
use crate::theme::Palette;
use crate::view::{Corner, View, ViewKind};

/// The overlay's background: fully transparent, the world view shows through.
pub const TRANSPARENT: Rgba = Rgba { r: 0, g: 0, b: 0, a: 0 };
// The palette's roles here: the rim and the ball's faint veil are `text_muted`, the drag arc
// (α) is `text`, the rotation arc (2α) `q`, the rotation axis p₀ × p₁ `antipode`, and p₀, p₁
// are the keys `key_a`, `key_b`.
/// Segments per full turn of an arc.
const SEGMENTS: usize = 144;

/// The orthographic projection of the overlay on a `size` (CSS px) view: ball units, the unit
/// ball centred with radius half the shorter side; view space is ball space seen from +Z at
/// distance 3 (the lecture's OpenGL depth, near 1, far 5).
#[must_use]
pub fn projection(size: DVec2) -> DMat4 {
    let r = 0.5 * size.min_element();
    // Half the view's extent in ball units; guarded so a degenerate size stays finite.
    let half = if r > 0.0 && r.is_finite() { 0.5 * size / r } else { DVec2::ONE };
    let (near, far) = (1.0, 5.0);
    DMat4::from_cols(
        DVec4::new(1.0 / half.x, 0.0, 0.0, 0.0),
        DVec4::new(0.0, 1.0 / half.y, 0.0, 0.0),
        DVec4::new(0.0, 0.0, -2.0 / (far - near), 0.0),
        DVec4::new(0.0, 0.0, -(far + near) / (far - near), 1.0),
    )
}

/// The overlay view for a world view of `size` CSS px.
#[must_use]
pub fn ball_view(state: &State, size: DVec2) -> View {
    let pal = state.presentation.theme.palette();
    let mut list = DisplayList::new();
    match (&state.ball_drag, state.arcball.mapping) {
        (_, Mapping::Screen) => screen_picture(&mut list, state),
        (Some(d), Mapping::Shoemake) => shoemake_picture(&mut list, state, d),
        (None, Mapping::Shoemake) => {
            rim(&mut list, pal);
            // Bottom right: the camera inset is bottom left.
            list.label(DVec3::new(0.95, -0.95, 0.0), "drag: p₀ at the press, p₁ now", 13.0, pal.text_muted, [0.0, 0.0], Align::Right);
        }
    }
    if let Some(a) = constraint_axis(state) {
        constraint_picture(&mut list, pal, state.arcball.constraint, a);
    }
    // Its labels lie on the world view's background.
    pal.adapt(&mut list, pal.background);
    View {
        kind: ViewKind::Ball,
        list,
        view: DMat4::from_translation(DVec3::new(0.0, 0.0, -3.0)),
        projection: projection(size),
        background: TRANSPARENT,
        palette: pal,
        caption: Vec::new(),
        caption_corner: Corner::TopLeft,
    }
}

/// The constraint axis in view space (None when free), as the drag uses it.
fn constraint_axis(state: &State) -> Option<DVec3> {
    let q0 = state.rotation.orientation(state.order);
    let d = state.ball_drag.unwrap_or(BallDrag { p0: DVec2::ZERO, p1: DVec2::ZERO });
    d.drag(q0, state.arcball).constraint_axis()
}

fn rim(list: &mut DisplayList, pal: &Palette) {
    // A faint veil marks the ball's disc; the rim is the circle the lift sends outside points to.
    let n = 72;
    for i in 0..n {
        let at = |k: usize| {
            let a = TAU * k as f64 / n as f64;
            DVec3::new(a.cos(), a.sin(), 0.0)
        };
        list.triangle([DVec3::ZERO, at(i), at(i + 1)], pal.veil);
    }
    circle(list, DVec3::ZERO, (DVec3::X, DVec3::Y), 1.0, n, 1.5, pal.text_muted);
}

/// An arc from `from` about the unit `axis` by `angle`, as segments; the part behind the ball
/// (z < 0) faded.
fn arc(list: &mut DisplayList, from: DVec3, axis: DVec3, angle: f64, width: f32, color: Rgba) {
    let n = ((angle.abs() / TAU * SEGMENTS as f64).ceil() as usize).max(1);
    let at = |i: usize| {
        let r = quat::from_axis_angle(axis, angle * i as f64 / n as f64).unwrap_or(glam::DQuat::IDENTITY);
        quat::rotate(r, from)
    };
    for i in 0..n {
        let (a, b) = (at(i), at(i + 1));
        let behind = (a.z + b.z) < 0.0;
        list.segment(a, b, if behind { 0.6 * width } else { width }, if behind { color.fade(0.45) } else { color });
    }
}

fn shoemake_picture(list: &mut DisplayList, state: &State, d: &BallDrag) {
    let pal = state.presentation.theme.palette();
    rim(list, pal);
    let q0 = state.rotation.orientation(state.order);
    let (v0, v1) = d.arc_points(q0, state.arcball);
    // The raw lifts, when a constraint moved the points onto its circle.
    let ball = crate::lessons::arcball::model::UNIT_BALL;
    for (raw, used) in [(d.p0, v0), (d.p1, v1)] {
        let lifted = ball.lift(DVec2::new(raw.x, -raw.y));
        if (lifted - used).length() > 1e-9 {
            list.point(lifted, 3.5, pal.text_muted, Marker::Ring);
            list.dashed(lifted, used, 6, 1.0, pal.text_muted);
        }
    }
    let alpha = arc_angle(v0, v1);
    let n = v0.cross(v1);
    if let Some(axis) = n.try_normalize().filter(|_| alpha > 1e-9) {
        // The rotation arc first, so the drag arc (its first half) reads on top of it.
        arc(list, v0, axis, 2.0 * alpha, 3.0, pal.q);
        arc(list, v0, axis, alpha, 4.0, pal.text);
        let end = quat::rotate(quat::from_axis_angle(axis, 2.0 * alpha).unwrap_or(glam::DQuat::IDENTITY), v0);
        list.point(end, 4.0, pal.q, Marker::Ring);
        list.label(end, format!("2α = {}°", fixed((2.0 * alpha).to_degrees(), 1)), 13.0, pal.q, [0.0, -16.0], Align::Center);
        let mid = quat::rotate(quat::from_axis_angle(axis, 0.5 * alpha).unwrap_or(glam::DQuat::IDENTITY), v0);
        list.label(mid, format!("α = {}°", fixed(alpha.to_degrees(), 1)), 13.0, pal.text, [0.0, 16.0], Align::Center);
        // The axis p₀ × p₁, through the ball's centre.
        let tip = axis * 1.05;
        list.dashed(-tip, DVec3::ZERO, 8, 1.25, pal.antipode.fade(0.6));
        arrow(list, DVec3::ZERO, tip, 0.1, 2.0, pal.antipode);
        list.label(tip, "p₀ × p₁", 13.0, pal.antipode, [0.0, -14.0], Align::Center);
    }
    list.point(v0, 5.0, pal.key_a, Marker::Disc);
    list.label(v0, "p₀", 15.0, pal.key_a, [-14.0, 0.0], Align::Center);
    list.point(v1, 5.0, pal.key_b, Marker::Disc);
    list.label(v1, "p₁", 15.0, pal.key_b, [14.0, 0.0], Align::Center);
}

/// The constraint: its axis through the ball and the great circle around it, on which the
/// constrained points move.
fn constraint_picture(list: &mut DisplayList, pal: &Palette, c: Constraint, a: DVec3) {
    let color = match c {
        Constraint::Free => pal.text_muted,
        Constraint::Camera(axis) | Constraint::Body(axis) => pal.axis(axis),
    };
    list.dashed(-1.35 * a, 1.35 * a, 14, 1.5, color);
    list.label(1.35 * a, c.name(), 13.0, color, [0.0, -12.0], Align::Center);
    let (u, v) = plane_basis(a);
    dashed_circle(list, DVec3::ZERO, (u, v), 1.0, 96, 1.25, color.fade(0.8));
}

/// The lecture's mapping: the square around the ball is the screen, each side a full turn;
/// a drag's horizontal offset is a yaw about view Y, its vertical one a pitch about view X.
fn screen_picture(list: &mut DisplayList, state: &State) {
    let pal = state.presentation.theme.palette();
    let corners = [DVec3::new(-1.0, -1.0, 0.0), DVec3::new(1.0, -1.0, 0.0), DVec3::new(1.0, 1.0, 0.0), DVec3::new(-1.0, 1.0, 0.0)];
    list.polyline(&[corners[0], corners[1], corners[2], corners[3], corners[0]], 1.5, pal.text_muted);
    // Quarter turns along the bottom and the left edge.
    for i in 0..=4 {
        let t = -1.0 + 0.5 * f64::from(i);
        list.segment(DVec3::new(t, -1.0, 0.0), DVec3::new(t, -0.94, 0.0), 1.25, pal.text_muted);
        list.segment(DVec3::new(-1.0, t, 0.0), DVec3::new(-0.94, t, 0.0), 1.25, pal.text_muted);
    }
    list.label(DVec3::new(0.0, -1.0, 0.0), "screen: each side a full turn (360°)", 13.0, pal.text_muted, [0.0, 14.0], Align::Center);
    let Some(d) = &state.ball_drag else { return };
    let (p0, p1) = (d.p0.extend(0.0), d.p1.extend(0.0));
    let corner = DVec3::new(p1.x, p0.y, 0.0);
    // Offsets in screen units (2 = the side), as the mapping reads them (y up here).
    let (dx, dy) = (d.p1.x - d.p0.x, d.p1.y - d.p0.y);
    list.dashed(p0, corner, 10, 1.5, pal.y);
    list.dashed(corner, p1, 10, 1.5, pal.x);
    list.label(0.5 * (p0 + corner), format!("yaw {}°", fixed(180.0 * dx, 1)), 13.0, pal.y, [0.0, 14.0], Align::Center);
    list.label(0.5 * (corner + p1), format!("pitch {}°", fixed(-180.0 * dy, 1)), 13.0, pal.x, [10.0, 0.0], Align::Left);
    if (p1 - p0).length() > 1e-9 {
        arrow(list, p0, p1, 0.08, 2.5, pal.text);
    }
    list.point(p0, 5.0, pal.key_a, Marker::Disc);
    list.label(p0, "p₀", 15.0, pal.key_a, [-14.0, 0.0], Align::Center);
    list.point(p1, 5.0, pal.key_b, Marker::Disc);
    list.label(p1, "p₁", 15.0, pal.key_b, [14.0, 0.0], Align::Center);
}

/// The caption lines the lesson adds to the world view: the drag and its rotation.
#[must_use]
pub fn caption_lines(state: &State) -> Vec<String> {
    let Some(d) = &state.ball_drag else {
        return Vec::new();
    };
    let q0 = state.rotation.orientation(state.order);
    let (v0, v1) = d.arc_points(q0, state.arcball);
    let (axis, angle) = quat::to_axis_angle(d.scene_rotation(q0, state.arcball));
    let turn = format!("turn {}°", fixed(angle.to_degrees(), 1));
    let first = match state.arcball.mapping {
        Mapping::Shoemake => format!("drag arc α = {}° → {turn} = 2α", fixed(arc_angle(v0, v1).to_degrees(), 1)),
        Mapping::Screen => format!("screen drag → {turn}"),
    };
    vec![first, format!("about {} (view space)", crate::numbers::vector(axis, 2))]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arcball::Ball;
    use crate::test_util::state;
    use crate::viewport::Rect;

    #[test]
    fn the_ball_is_drawn_where_the_drag_lifts() {
        // On a 480 x 540 view the ball is the page's: centre (240, 270), radius 240.
        let size = DVec2::new(480.0, 540.0);
        let s = state("lesson=arcball&q=0.9,0.1,0.3,0.1&p0=0.2,0.1&p1=-0.4,0.5");
        let v = ball_view(&s, size);
        let vp = v.viewport(Rect::new(0.0, 0.0, size.x, size.y));
        let ball = Ball::fit(size);
        for (p, color) in [(DVec2::new(0.2, 0.1), crate::theme::LIGHT.key_a), (DVec2::new(-0.4, 0.5), crate::theme::LIGHT.key_b)] {
            let drawn = v.list.points.iter().find(|x| x.color == color).unwrap();
            let px = vp.project(drawn.p).unwrap().px;
            let want = ball.center + ball.radius * DVec2::new(p.x, -p.y);
            assert!((px - want).length() < 1e-9, "{px} vs {want}");
            // It is the lifted point: on the unit sphere, in front.
            assert!((drawn.p.length() - 1.0).abs() < 1e-12 && drawn.p.z > 0.0);
        }
        // The rim passes through the ball's edge.
        let rim = vp.project(DVec3::X).unwrap().px;
        assert!((rim - DVec2::new(480.0, 270.0)).length() < 1e-9);
        assert_eq!(v.background.a, 0);
    }

    #[test]
    fn the_overlay_lies_on_the_world_view_in_the_arcball_lesson_only() {
        use crate::scene::layout;
        for views in ["", "&views=world", "&views=world,hypersphere"] {
            let l = layout(960.0, 540.0, &state(&format!("lesson=arcball{views}")));
            let world = l.iter().find(|(k, _)| *k == ViewKind::World).unwrap().1;
            assert_eq!(l.last(), Some(&(ViewKind::Ball, world)), "drawn last, over the world view");
            assert!(layout(960.0, 540.0, &state(&format!("lesson=polar{views}"))).iter().all(|(k, _)| *k != ViewKind::Ball));
        }
        assert!(layout(960.0, 540.0, &state("lesson=arcball&views=camera")).iter().all(|(k, _)| *k != ViewKind::Ball));
    }

    #[test]
    fn the_rotation_arc_is_twice_the_drag_arc() {
        let s = state("lesson=arcball&p0=-0.3,0.2&p1=0.4,-0.1");
        let v = ball_view(&s, DVec2::new(400.0, 400.0));
        let length = |c: Rgba, w: f32| v.list.segments.iter().filter(|x| x.color == c && x.width == w).map(|x| (x.b - x.a).length()).sum::<f64>();
        let (drag, rotation) = (length(crate::theme::LIGHT.text, 4.0), length(crate::theme::LIGHT.q, 3.0));
        assert!(drag > 0.1);
        // Chords of a fine polygon: equal to the arcs to a small fraction (both in front here).
        assert!((rotation / drag - 2.0).abs() < 1e-3, "{rotation} / {drag}");
    }

    #[test]
    fn every_mapping_and_constraint_draws_finitely() {
        for s in [
            "lesson=arcball",
            "lesson=arcball&arcball=screen",
            "lesson=arcball&arcball=screen&p0=0,0&p1=0.5,0.5",
            "lesson=arcball&axis=body-y&p0=0,0&p1=0.5,0.5",
            "lesson=arcball&p0=1,1&p1=1,1",
        ] {
            let v = ball_view(&state(s), DVec2::new(300.0, 200.0));
            assert!(v.list.is_finite() && !v.list.is_empty(), "{s}");
        }
        assert!(caption_lines(&state("lesson=arcball&p0=0,0&p1=0.5,0"))[0].starts_with("drag arc α = 30° → turn 60° = 2α"));
    }
}
