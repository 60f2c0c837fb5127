//! The captions of the views: a title and the numbers that view is about, so a picture on a
//! slide says what it shows. Every number comes from the same state methods the views use.

use glam::DVec2;

use super::Corner;
use crate::euler::Euler;
use crate::hypersphere::{self, Stereo};
use crate::numbers::{degrees, fixed, quaternion, vector};
use crate::polar::Polar;
use crate::quat;
use crate::state::shown::euler_angles;
use crate::state::{Rotation, State};
use crate::viewport::Rect;

/// The world view: which model drives the camera, with its values.
#[must_use]
pub fn world(state: &State) -> Vec<String> {
    let q = state.orientation();
    let title = match state.lesson {
        Some(l) => format!("{} · world view", l.info().title),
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
    if let Some(lesson) = state.lesson {
        lines.extend(lesson.world_numbers(state));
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
    let lines = vec![
        "Hypersphere S³ · s = (x, y, z) / (1 + w)".to_owned(),
        format!("q: {} about {}", degrees(angle), vector(axis, 3)),
        format!("q {} = tan(θ/4), −q {}", at(s), at(hypersphere::antipode(s))),
    ];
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

/// The gap kept between a caption and what is drawn over its view, CSS px.
const GAP: f64 = 6.0;
/// A line with less room than this is not shown at all (it would be a lone "…").
const MIN_ROOM: f64 = 40.0;

/// `lines`, a caption for `corner` of `rect` (CSS px), fitted to the room left by `over` (the
/// rectangles drawn over the view: the camera inset, the page's buttons): lines are dropped
/// from the end (the title is first, the numbers follow in order of importance) until every
/// line shown clears everything over it, and a line too wide for its room is shortened at a
/// word boundary, ending in "…", never cut mid-word. Both renderers draw the result, so a
/// caption reads the same on the page and in a picture.
#[must_use]
pub fn fit(lines: &[String], corner: Corner, rect: Rect, over: &[Rect]) -> Vec<String> {
    let (pad, line) = (f64::from(PAD), f64::from(LINE));
    let fits_in_height = ((rect.h - 2.0 * pad) / line).floor().max(0.0) as usize;
    for n in (1..=lines.len().min(fits_in_height)).rev() {
        let rooms: Option<Vec<f64>> = (0..n).map(|i| room(corner, rect, n, i, over)).collect();
        if let Some(rooms) = rooms {
            return lines[..n].iter().zip(rooms).map(|(text, room)| shorten(text, room)).collect();
        }
    }
    Vec::new()
}

/// The width line `i` of an `n`-line caption may take, or `None` when something drawn over
/// the view covers its start.
fn room(corner: Corner, rect: Rect, n: usize, i: usize, over: &[Rect]) -> Option<f64> {
    let at = line_anchor(corner, rect, n, i, 1.0);
    let half = 0.5 * f64::from(LINE);
    let mut right = rect.x + rect.w - f64::from(PAD);
    for o in over {
        let beside = o.y < at.y + half + GAP && at.y - half - GAP < o.y + o.h && o.x + o.w > at.x;
        if beside {
            right = right.min(o.x - GAP);
        }
    }
    let room = right - at.x;
    (room >= MIN_ROOM).then_some(room)
}

/// `text` if it fits in `room` px at the caption's size, else its longest run of whole words
/// that fits with "…" after it (a first word too long for the room is cut to what fits).
#[must_use]
pub fn shorten(text: &str, room: f64) -> String {
    let width = |s: &str| crate::font::text_width(s, f64::from(EM));
    if width(text) <= room {
        return text.to_owned();
    }
    let ends = text.char_indices().filter(|&(_, c)| c == ' ').map(|(i, _)| i);
    let mut best = None;
    for end in ends {
        let head = text[..end].trim_end_matches([' ', ',', ';', ':', '·']);
        if !head.is_empty() && width(head) + width("…") <= room {
            best = Some(head);
        } else {
            break;
        }
    }
    match best {
        Some(head) => format!("{head}…"),
        None => {
            // One long word (a number list): as many characters as fit.
            let mut head = String::new();
            for c in text.chars() {
                head.push(c);
                if width(&head) + width("…") > room {
                    head.pop();
                    break;
                }
            }
            format!("{}…", head.trim_end())
        }
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(texts: &[&str]) -> Vec<String> {
        texts.iter().map(|s| (*s).to_owned()).collect()
    }

    #[test]
    fn a_caption_with_room_is_left_alone() {
        let c = lines(&["World · camera at distance 5", "q = [1, 0, 0, 0]"]);
        assert_eq!(fit(&c, Corner::TopLeft, Rect::new(0.0, 0.0, 480.0, 540.0), &[]), c);
    }

    #[test]
    fn a_wide_line_is_shortened_at_a_word_never_mid_word() {
        let text = "Euler angles and gimbal lock · world view";
        let room = text_width_em(text) * 0.6;
        let short = shorten(text, room);
        assert!(short.ends_with('…'), "{short}");
        assert!(text_width_em(&short) <= room);
        let head = short.trim_end_matches('…');
        assert!(text.starts_with(head) && text[head.len()..].starts_with(' '), "cut mid-word: {short}");
        // A list of numbers without spaces is cut where it must.
        let one = shorten("[0.7071067811865476,0.7071067811865476]", 60.0);
        assert!(one.ends_with('…') && text_width_em(&one) <= 60.0, "{one}");
    }

    fn text_width_em(s: &str) -> f64 {
        crate::font::text_width(s, f64::from(EM))
    }

    #[test]
    fn lines_stop_above_the_inset_and_clear_a_button() {
        let c = lines(&["Title of the view", "line two", "line three", "line four", "line five"]);
        let view = Rect::new(0.0, 0.0, 320.0, 150.0);
        // An inset from y = 70 down: lines whose band reaches it are dropped.
        let inset = Rect::new(10.0, 70.0, 115.0, 70.0);
        let fitted = fit(&c, Corner::TopLeft, view, &[inset]);
        assert!(fitted.len() < c.len() && !fitted.is_empty());
        let n = fitted.len();
        let bottom = line_anchor(Corner::TopLeft, view, n, n - 1, 1.0).y + 0.5 * f64::from(LINE);
        assert!(bottom <= inset.y, "{bottom}");
        // A button at the top right shortens the first line instead of covering it.
        let button = Rect::new(150.0, 0.0, 170.0, 30.0);
        let long = lines(&["A title long enough to run under the button at the top right"]);
        let first = &fit(&long, Corner::TopLeft, view, &[button])[0];
        assert!(f64::from(PAD) + text_width_em(first) <= button.x, "{first}");
    }

    #[test]
    fn a_view_too_small_for_any_line_has_no_caption() {
        assert!(fit(&lines(&["Title"]), Corner::TopLeft, Rect::new(0.0, 0.0, 300.0, 20.0), &[]).is_empty());
        assert!(fit(&lines(&["Title"]), Corner::TopLeft, Rect::new(0.0, 0.0, 30.0, 200.0), &[]).is_empty());
    }
}
