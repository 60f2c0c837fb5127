//! The polar lesson's extras in the world view: the sphere the eye lives on, the camera's up
//! vector, and the eye's trail with the up vector at each point of it.
//!
//! The pole problem is a picture here: away from the poles a change of azimuth moves the eye
//! along its circle of latitude, so the trail is a curve with the up ticks riding along it.
//! At a pole every azimuth puts the eye on the same point, so the trail collapses to one
//! point while the up ticks fan round it: the view twists about the line of sight and the eye
//! stays put.

use glam::DVec3;

use crate::camera::orbit_eye;
use crate::display::{Align, DisplayList, Marker};
use crate::numbers::fixed;
use crate::polar::Polar;
use crate::quat;
use crate::scene::shapes::{arrow, circle, dashed_circle};
use crate::state::State;

/// The latitudes drawn faintly on the eye's sphere, degrees (the equator is drawn apart).
const LATITUDES: [f64; 4] = [-60.0, -30.0, 30.0, 60.0];
/// The length of the trail's up ticks, in the camera body's size.
const TICK: f64 = 2.0;
/// Segments per circle.
const SEGMENTS: usize = 96;

/// The sphere of radius `state.distance()` around the target (equator, a few latitudes, the
/// meridian of the camera's azimuth, the poles), the up vector at the eye, and the trail of
/// `state.trail` as eye positions `target + q (0, 0, distance)` with an up tick `q (0, 1, 0)`
/// at each, fading from the oldest to the newest. The trail holds orientations only, so its
/// eyes are placed with the current target and distance.
#[must_use]
pub fn polar_extras(state: &State) -> DisplayList {
    let pal = state.presentation.theme.palette();
    let mut list = DisplayList::new();
    let (c, r) = (state.target, state.distance());
    // Sizes as the camera body's, so the ticks read at any zoom.
    let s = crate::scene::camera_body::size(r);
    let (x, y, z) = (DVec3::X, DVec3::Y, DVec3::Z);

    circle(&mut list, c, (x, -z), r, SEGMENTS, 1.25, pal.grid_major);
    for lat in LATITUDES {
        let lat = lat.to_radians();
        dashed_circle(&mut list, c + y * (r * lat.sin()), (x, -z), r * lat.cos(), SEGMENTS, 1.0, pal.grid.with_alpha(200));
    }
    // The meridian the eye moves on when the elevation changes, at the camera's azimuth (as
    // the report gives it: at a pole that is the azimuth of the state).
    let q = state.orientation();
    let (polar, _) = Polar::from_quat(q, r);
    let toward = DVec3::new(polar.azimuth.sin(), 0.0, polar.azimuth.cos());
    circle(&mut list, c, (toward, y), r, SEGMENTS, 1.5, pal.q.with_alpha(110));
    for (sign, name) in [(1.0, "pole el +90°"), (-1.0, "pole el −90°")] {
        let pole = c + y * (sign * r);
        list.point(pole, 4.5, pal.text_muted, Marker::Ring);
        // North to the left (the camera's labels are right of it there), south to the right
        // (clear of the camera inset in the bottom-left corner).
        let (offset, align) = if sign > 0.0 { ([-14.0, 0.0], Align::Right) } else { ([14.0, 0.0], Align::Left) };
        list.label(pole, name, 12.0, pal.text_muted, offset, align);
    }

    // The trail: eyes joined by a line, an up tick at each (long enough to reach out of the
    // camera body), and the ticks' tips joined, so that at a pole the ticks read as a fan.
    let n = state.trail.len();
    let eyes: Vec<DVec3> = state.trail.iter().map(|q| orbit_eye(c, *q, r)).collect();
    let tips: Vec<DVec3> = state.trail.iter().zip(&eyes).map(|(q, eye)| *eye + quat::rotate(*q, y) * (TICK * s)).collect();
    for i in 0..n {
        let age = if n > 1 { i as f64 / (n - 1) as f64 } else { 1.0 };
        let fade = 0.3 + 0.7 * age;
        if i > 0 {
            list.segment(eyes[i - 1], eyes[i], 2.0, pal.q.fade(fade));
            list.segment(tips[i - 1], tips[i], 1.0, pal.y.fade(0.6 * fade));
        }
        list.segment(eyes[i], tips[i], 2.0, pal.y.fade(fade));
        list.point(eyes[i], 2.5, pal.q.fade(fade), Marker::Disc);
    }

    // The camera's up vector at the eye, longer than its y axis so it reads as its own arrow.
    let eye = orbit_eye(c, q, r);
    let up = quat::rotate(q, y);
    let tip = eye + up * (1.25 * TICK * s);
    arrow(&mut list, eye, tip, 0.2 * s, 3.0, pal.y);
    list.label(tip, "up", 14.0, pal.y, [8.0, -10.0], Align::Left);
    list
}

/// The caption lines of the lesson: the twist about the line of sight the report gives (and
/// the roll the polar coordinates drop, when the model is not polar).
#[must_use]
pub fn caption_lines(state: &State) -> Vec<String> {
    let q = state.orientation();
    let (_, roll) = Polar::from_quat(q, state.distance());
    let twist = Polar::twist(q);
    let mut line = format!("view twist about the line of sight {}°", fixed(twist.to_degrees(), 2));
    if roll.abs() > 1e-9 {
        line.push_str(&format!(", dropped roll {}°", fixed(roll.to_degrees(), 2)));
    }
    vec![line]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_util::state;

    /// The up ticks of the trail: segments of the light palette's y of width 2.
    fn ticks(list: &DisplayList) -> Vec<(DVec3, DVec3)> {
        list.segments
            .iter()
            .filter(|s| s.color.r == crate::theme::LIGHT.y.r && s.color.g == crate::theme::LIGHT.y.g && s.width == 2.0)
            .map(|s| (s.a, s.b))
            .collect()
    }

    fn trail_at(el: f64, azimuths: &[f64]) -> String {
        let qs: Vec<String> = azimuths
            .iter()
            .map(|az| {
                let q = Polar { azimuth: az.to_radians(), elevation: el.to_radians(), radius: 5.0 }.orientation();
                quat::to_wxyz(q).map(|x| x.to_string()).join(",")
            })
            .collect();
        format!("lesson=polar&model=polar&polar=40,{el},5&trail={}", qs.join(";"))
    }

    #[test]
    fn at_the_pole_the_trail_is_one_eye_with_fanning_up_ticks() {
        let s = state(&trail_at(90.0, &[-20.0, 0.0, 20.0, 40.0]));
        let t = ticks(&polar_extras(&s));
        assert_eq!(t.len(), 4);
        let eye = s.pose().eye;
        for (a, b) in &t {
            assert!((*a - eye).length() < 1e-12, "every tick starts at the one eye");
            assert!((*b - *a).y.abs() < 1e-12, "at the pole up is horizontal");
        }
        // Consecutive ticks are 20° apart: the fan.
        for w in t.windows(2) {
            let angle = (w[0].1 - w[0].0).angle_between(w[1].1 - w[1].0).to_degrees();
            assert!((angle - 20.0).abs() < 1e-9, "{angle}");
        }
    }

    #[test]
    fn away_from_the_pole_the_trail_moves() {
        let s = state(&trail_at(20.0, &[-20.0, 0.0, 20.0, 40.0]));
        let t = ticks(&polar_extras(&s));
        assert_eq!(t.len(), 4);
        assert!((t[0].0 - t[3].0).length() > 1.0);
        // Every eye is on the sphere around the target.
        for (a, _) in &t {
            assert!(((*a - s.target).length() - 5.0).abs() < 1e-12);
        }
    }

    #[test]
    fn the_caption_says_the_reports_twist() {
        assert_eq!(caption_lines(&state("model=polar&polar=40,90,5")), ["view twist about the line of sight 40°"]);
        assert_eq!(caption_lines(&state("model=polar&polar=40,-90,5")), ["view twist about the line of sight −40°"]);
        assert_eq!(caption_lines(&state("model=polar&polar=40,20,5")), ["view twist about the line of sight 0°"]);
    }
}
