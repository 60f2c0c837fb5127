//! The algebra lesson's extras (`lesson=algebra`): in the world view, the camera turned by q1
//! in the world frame (q1·q, the lecture's q_new * q_original) and in its own frame (q·q1)
//! as two ghost cameras; on the hypersphere, q1, q2 (normalized) and the two products q1q2
//! and q2q1, which differ unless the vector parts are parallel.

use glam::DVec3;

use super::model::{self as algebra, Pair, compositions, unit};
use crate::axis::Axis;
use crate::camera::Pose;
use crate::display::{Align, DisplayList, Marker, Rgba};
use crate::hypersphere::{self, Stereo};
use crate::numbers;
use crate::quat;
use crate::scene::shapes::{arrow, boxed, tip_label};
use crate::state::State;
use crate::theme::Palette;

/// Adds the two ghost cameras and their caption lines to the world view.
pub fn world(state: &State, list: &mut DisplayList, caption: &mut Vec<String>) {
    let pal = state.presentation.theme.palette();
    let (world, local) = compositions(state.orientation(), state.params.get::<Pair>().q1);
    let s = crate::scene::camera_body::size(state.distance());
    for (q, color, name) in [(world, pal.ghost_world, "q₁·q (world frame)"), (local, pal.ghost_local, "q·q₁ (local frame)")] {
        ghost(list, pal, &Pose::orbit(state.target, q, state.distance()), state.target, s, color, name);
    }
    caption.push(format!("world frame: q₁·q = {}", numbers::list(&quat::to_wxyz(world), 3)));
    caption.push(format!("local frame: q·q₁ = {}", numbers::list(&quat::to_wxyz(local), 3)));
}

/// A camera body like [`super::camera_body`]'s, in one colour and without its frustum, with its
/// local axes, its line of sight and a name: a pose to compare with the real camera.
fn ghost(list: &mut DisplayList, pal: &Palette, pose: &Pose, target: DVec3, s: f64, color: Rgba, name: &str) {
    let [right, up, back] = pose.axes();
    let eye = pose.eye;
    let (light, dark) = (color.mix(pal.background, 0.45), color.mix(pal.background, 0.25));
    boxed(
        list,
        eye + back * (0.2 * s),
        [right, up, back],
        DVec3::new(0.22, 0.15, 0.16) * s,
        [dark, dark, light, dark, dark, light],
        Some((1.0, color)),
    );
    for axis in Axis::ALL {
        let dir = pose.axes()[axis.index()];
        let tip = eye + dir * (0.7 * s);
        arrow(list, eye, tip, 0.13 * s, 2.0, pal.axis(axis));
        tip_label(list, tip + dir * (0.16 * s), &axis.letter().to_ascii_lowercase().to_string(), pal.axis(axis));
    }
    list.dashed(eye, target, 14, 1.25, color.with_alpha(170));
    list.label(eye - up * (0.3 * s), name, 13.0, color.mix(pal.text, 0.3), [0.0, 14.0], Align::Center);
}

/// The hypersphere caption's lines for the lesson (before the view is framed: the caption's
/// band depends on its length).
pub fn sphere_caption(state: &State, caption: &mut Vec<String>) {
    let Pair { q1, q2 } = state.params.get::<Pair>();
    caption.push("q₁, q₂ and the products q₁q₂, q₂q₁ (normalized)".to_owned());
    caption.push(if algebra::commute(q1, q2) {
        "v₁ ∥ v₂: q₁q₂ = q₂q₁, the two points coincide".to_owned()
    } else {
        "q₁q₂ − q₂q₁ = 2(0, v₁ × v₂) ≠ 0: two points".to_owned()
    });
}

/// Adds q1, q2 and the two products to the hypersphere view (normalized: S³ holds only unit
/// quaternions, and normalizing the product is the product of the normalized). `axes` are the
/// observer's right, up and back: the points of a 90° pair crowd inside the 90° shell, so each
/// label goes on the side away from the middle of the group, where the others are not.
pub fn sphere(state: &State, list: &mut DisplayList, axes: [DVec3; 3]) {
    let pal = state.presentation.theme.palette();
    let Pair { q1, q2 } = state.params.get::<Pair>();
    let p12 = unit(quat::hamilton(q1, q2));
    let p21 = unit(quat::hamilton(q2, q1));
    let mut points = vec![(unit(q1), "q₁", pal.q1), (unit(q2), "q₂", pal.q2)];
    if algebra::commute(q1, q2) {
        // One point: say so in its label rather than print two labels on top of each other.
        points.push((p12, "q₁q₂ = q₂q₁", pal.q1q2));
    } else {
        points.push((p12, "q₁q₂", pal.q1q2));
        points.push((p21, "q₂q₁", pal.q2q1));
    }
    let images: Vec<Stereo> = points.iter().map(|(q, _, _)| hypersphere::stereographic(*q)).collect();
    let near: Vec<DVec3> = images
        .iter()
        .filter_map(|s| match s {
            Stereo::Finite(p) if p.length() <= 2.0 => Some(*p),
            _ => None,
        })
        .collect();
    let middle = near.iter().sum::<DVec3>() / near.len().max(1) as f64;
    // Commuting quaternions lie in the plane of 1 and their common axis v, so their images lie
    // on the line through the origin along v: there the labels go across the line, alternately.
    let line = (q1.xyz() + q2.xyz()).normalize_or_zero();
    let across = axes[2].cross(line);
    let commuting = algebra::commute(q1, q2) && across.length() > 1e-6;
    for (k, ((_, name, color), s)) in points.iter().zip(images).enumerate() {
        match (s, crate::scene::sphere::marker_position(s)) {
            (Stereo::Finite(p), Some(at)) if at == p => {
                let away = if commuting { across * if k % 2 == 0 { 1.0 } else { -1.0 } } else { p - middle };
                let (dx, dy) = (away.dot(axes[0]), away.dot(axes[1]));
                let len = dx.hypot(dy);
                let (dx, dy) = if len < 1e-9 { (0.7, 0.7) } else { (dx / len, dy / len) };
                list.point(p, 7.0, *color, Marker::Disc);
                let offset = [(14.0 * dx) as f32, (-14.0 * dy - 2.0) as f32];
                let align = if dx.abs() < 0.5 {
                    Align::Center
                } else if dx > 0.0 {
                    Align::Left
                } else {
                    Align::Right
                };
                list.label(p, *name, 15.0, color.mix(pal.text, 0.3), offset, align);
            }
            _ => crate::scene::sphere::marker(list, pal, s, name, *color, Marker::Disc, axes[0]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{hypersphere_view, world_view};
    use crate::test_util::state;
    use glam::DVec2;

    #[test]
    fn the_ghosts_are_only_in_the_algebra_lesson() {
        let size = DVec2::new(800.0, 450.0);
        let with = world_view(&state("lesson=algebra&q=0.9537169507482269,0,0.3007057995042731,0"), size);
        let without = world_view(&state("q=0.9537169507482269,0,0.3007057995042731,0"), size);
        assert!(with.list.labels.iter().any(|l| l.text.contains("world frame")));
        assert!(with.list.labels.iter().any(|l| l.text.contains("local frame")));
        assert!(!without.list.labels.iter().any(|l| l.text.contains("frame")));
    }

    #[test]
    fn the_ghosts_sit_where_the_compositions_put_the_eye() {
        let s = state("lesson=algebra&q=0.9537169507482269,0,0.3007057995042731,0");
        let (world, local) = compositions(s.orientation(), s.params.get::<Pair>().q1);
        let mut list = DisplayList::new();
        world_view_extras(&s, &mut list);
        let dashes: Vec<DVec3> = list.segments.iter().map(|g| g.a).collect();
        for q in [world, local] {
            let eye = crate::camera::orbit_eye(s.target, q, s.distance());
            assert!(dashes.iter().any(|a| (*a - eye).length() < 1e-12), "no line of sight from {eye:?}");
        }
        assert!((crate::camera::orbit_eye(s.target, world, 5.0) - crate::camera::orbit_eye(s.target, local, 5.0)).length() > 1.0);
    }

    fn world_view_extras(s: &State, list: &mut DisplayList) {
        world(s, list, &mut Vec::new());
    }

    #[test]
    fn the_products_are_two_points_unless_they_commute() {
        let size = DVec2::new(800.0, 450.0);
        let count = |s: &str, name: &str| hypersphere_view(&state(s), size).list.labels.iter().filter(|l| l.text == name).count();
        assert_eq!(count("lesson=algebra", "q₁q₂"), 1);
        assert_eq!(count("lesson=algebra", "q₂q₁"), 1);
        assert_eq!(count("q=1,0,0,0", "q₁q₂"), 0);
        let v = hypersphere_view(&state("lesson=algebra"), size);
        let at = |name: &str| v.list.labels.iter().find(|l| l.text == name).unwrap().anchor;
        assert!((at("q₁q₂") - at("q₂q₁")).length() > 0.1);
        // Parallel vector parts: one point, labelled as both.
        let v = hypersphere_view(&state("lesson=algebra&q2=0.5,2,0,0"), size);
        assert!(v.list.labels.iter().any(|l| l.text == "q₁q₂ = q₂q₁"));
        assert!(!v.list.labels.iter().any(|l| l.text == "q₂q₁"));
    }
}
