//! The keyboard, with the canvas focused: turn the camera about its own axes in steps, roll
//! it, move it nearer or farther, put it back; `?` lists the keys.
//!
//! The plain arrows, Space, PageUp/PageDown, Home, End, N, P, Esc, F, O, B and the period
//! belong to a slide deck: in an iframe the page forwards them to the deck (site/app.js), so a
//! lecturer who clicked into the demo can still step through the slides. The camera's turns
//! are therefore on Shift+arrows, and no key here is one of the deck's.

use eframe::egui;
use glam::{DQuat, DVec3};
use hypercam_core::quat;
use hypercam_core::state::{Rotation, State};

use crate::host::shared::PageAction;

/// One step of a turn, degrees.
pub const STEP_DEG: f64 = 15.0;
/// One step nearer or farther: the distance is divided or multiplied by this.
pub const DISTANCE_STEP: f64 = 1.25;
/// The distance stays in this range (the default is 5).
pub const DISTANCE_RANGE: std::ops::RangeInclusive<f64> = 0.2..=200.0;

/// What a key does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// A turn about the camera's own axis (x right, y up, z back towards the viewer), degrees.
    Turn { axis: DVec3, deg: f64 },
    /// One step nearer (true) or farther (false).
    Nearer(bool),
    /// The camera back to the default orientation and distance (the lesson and the rest stay).
    Reset,
    /// Show or hide the list of keys.
    Help,
    /// Something the page does outside the canvas: save the picture, share the link.
    Page(PageAction),
}

/// The keys and what they do, for the `?` list and the README.
pub const HELP: &[(&str, &str)] = &[
    ("Shift + ← / →", "turn the camera left / right (about its own up axis)"),
    ("Shift + ↑ / ↓", "tilt the camera up / down (about its own right axis)"),
    ("Q / E", "roll the camera left / right (about its line of sight)"),
    ("+ / −", "move the camera nearer / farther"),
    ("R", "put the camera back (default orientation and distance)"),
    ("S", "save the picture (a PNG, 1920 × 1080)"),
    ("L", "share: the link as a QR code, to copy or embed"),
    ("?", "show or hide these keys"),
    ("drag", "turn the camera (arcball); right-drag turns the hypersphere"),
    ("two fingers", "pinch: nearer / farther; twist: roll"),
];

/// The camera's turns by name, one step each, as their keys turn it (Shift + the arrows, Q and
/// E): the page's turn buttons ask for them (`WebHandle::turn`, the Exercise card's, so that no
/// answer needs a drag: WCAG 2.2 SC 2.5.7). A positive turn about the local +z (pointing back
/// at the viewer) is counterclockwise as the camera looks: a roll to the left.
pub const TURNS: [(&str, DVec3, f64); 6] = [
    ("left", DVec3::Y, 1.0),
    ("right", DVec3::Y, -1.0),
    ("up", DVec3::X, 1.0),
    ("down", DVec3::X, -1.0),
    ("roll-left", DVec3::Z, 1.0),
    ("roll-right", DVec3::Z, -1.0),
];

/// The turn named `name` ([`TURNS`]).
#[must_use]
pub fn turn_named(name: &str) -> Option<Command> {
    TURNS.iter().find(|(n, _, _)| *n == name).map(|&(_, axis, sign)| Command::Turn { axis, deg: sign * STEP_DEG })
}

/// The command of a key press, if it has one.
#[must_use]
pub fn command(key: egui::Key, m: egui::Modifiers) -> Option<Command> {
    use egui::Key;
    if m.ctrl || m.command || m.alt || m.mac_cmd {
        // Ctrl and Cmd combinations are the browser's (zoom, print, save): the page also keeps
        // eframe from swallowing Ctrl+P and Ctrl+S (site/app.js).
        return None;
    }
    match key {
        Key::ArrowLeft if m.shift => turn_named("left"),
        Key::ArrowRight if m.shift => turn_named("right"),
        Key::ArrowUp if m.shift => turn_named("up"),
        Key::ArrowDown if m.shift => turn_named("down"),
        Key::Q => turn_named("roll-left"),
        Key::E => turn_named("roll-right"),
        Key::Plus | Key::Equals => Some(Command::Nearer(true)),
        Key::Minus => Some(Command::Nearer(false)),
        Key::R if !m.shift => Some(Command::Reset),
        Key::S if !m.shift => Some(Command::Page(PageAction::SavePicture)),
        Key::L if !m.shift => Some(Command::Page(PageAction::Share)),
        Key::Questionmark => Some(Command::Help),
        Key::Slash if m.shift => Some(Command::Help),
        _ => None,
    }
}

/// The commands of this frame's key presses (none while a text field has the keyboard).
#[must_use]
pub fn commands(ctx: &egui::Context) -> Vec<Command> {
    if ctx.egui_wants_keyboard_input() {
        return Vec::new();
    }
    ctx.input(|i| {
        i.events
            .iter()
            .filter_map(|e| match e {
                egui::Event::Key { key, pressed: true, modifiers, .. } => command(*key, *modifiers),
                _ => None,
            })
            .collect()
    })
}

/// The orientation after a turn of `deg` about the camera's own `axis`: q · rot(axis, deg).
#[must_use]
pub fn turned(q: DQuat, axis: DVec3, deg: f64) -> DQuat {
    let r = quat::from_axis_angle(axis, deg.to_radians()).unwrap_or(DQuat::IDENTITY);
    quat::normalize(quat::compose_local(q, r)).unwrap_or(q)
}

/// The distance one step nearer or farther than `d` (divided or multiplied by
/// [`DISTANCE_STEP`], so that a step and its opposite are exact inverses for most distances).
#[must_use]
pub fn stepped(d: f64, nearer: bool) -> f64 {
    if nearer { d / DISTANCE_STEP } else { d * DISTANCE_STEP }
}

/// Sets the distance to the target (the polar model's radius, else `dist`), kept in
/// [`DISTANCE_RANGE`].
pub fn set_distance(state: &mut State, d: f64) {
    let d = d.clamp(*DISTANCE_RANGE.start(), *DISTANCE_RANGE.end());
    match &mut state.rotation {
        Rotation::Polar { radius, .. } if state.interp.is_none() => *radius = d,
        _ => state.dist = d,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use hypercam_core::camera::Pose;

    fn press(key: egui::Key, shift: bool) -> Option<Command> {
        command(key, egui::Modifiers { shift, ..Default::default() })
    }

    #[test]
    fn the_words_the_app_writes_itself_have_glyphs_in_the_one_font() {
        let words = ["▮▮ Pause", "▶ Play", "▤ Controls", "× Close"];
        for text in words.iter().copied().chain(HELP.iter().flat_map(|(k, w)| [*k, *w])) {
            for c in text.chars() {
                assert!(hypercam_core::font::has_glyph(c), "{c:?} in {text:?} has no glyph: egui would draw a box");
            }
        }
    }

    #[test]
    fn no_key_of_a_slide_deck_moves_the_camera() {
        use egui::Key;
        for key in [
            Key::ArrowLeft,
            Key::ArrowRight,
            Key::ArrowUp,
            Key::ArrowDown,
            Key::PageUp,
            Key::PageDown,
            Key::Space,
            Key::Home,
            Key::End,
            Key::N,
            Key::P,
            Key::Escape,
            Key::F,
            Key::O,
            Key::B,
            Key::Period,
        ] {
            assert_eq!(press(key, false), None, "{key:?} is a deck's key");
        }
        assert_eq!(command(Key::R, egui::Modifiers::CTRL), None, "Ctrl+R reloads the page");
        assert_eq!(command(Key::P, egui::Modifiers::CTRL), None, "Ctrl+P prints");
        assert_eq!(command(Key::S, egui::Modifiers::COMMAND), None, "Cmd+S saves the page");
    }

    #[test]
    fn s_saves_the_picture_and_l_shares_the_link() {
        assert_eq!(press(egui::Key::S, false), Some(Command::Page(PageAction::SavePicture)));
        assert_eq!(press(egui::Key::L, false), Some(Command::Page(PageAction::Share)));
        for (key, what) in [("S", "save the picture"), ("L", "share")] {
            assert!(HELP.iter().any(|(k, w)| *k == key && w.starts_with(what)), "the ? list names {key}");
        }
    }

    #[test]
    fn shift_arrows_turn_the_view_the_way_they_point() {
        let q = DQuat::IDENTITY;
        let forward = |q: DQuat| -Pose::orbit(DVec3::ZERO, q, 5.0).axes()[2];
        let apply = |c: Option<Command>| match c {
            Some(Command::Turn { axis, deg }) => turned(q, axis, deg),
            other => panic!("{other:?}"),
        };
        // The camera looks down −z; a turn left swings its line of sight towards −x.
        assert!(forward(apply(press(egui::Key::ArrowLeft, true))).x < -0.2);
        assert!(forward(apply(press(egui::Key::ArrowRight, true))).x > 0.2);
        assert!(forward(apply(press(egui::Key::ArrowUp, true))).y > 0.2);
        assert!(forward(apply(press(egui::Key::ArrowDown, true))).y < -0.2);
        // A roll keeps the line of sight and turns the up vector by one step.
        let rolled = apply(press(egui::Key::Q, false));
        assert!((forward(rolled) - forward(q)).length() < 1e-12);
        assert!((quat::angle_between(rolled, q).to_degrees() - STEP_DEG).abs() < 1e-9);
        // Left then right is where it started.
        let back = turned(apply(press(egui::Key::ArrowLeft, true)), DVec3::Y, -STEP_DEG);
        assert!(quat::angle_between(back, q) < 1e-12);
    }

    #[test]
    fn distance_steps_are_inverse_and_bounded() {
        let mut s = State::default();
        let nearer = stepped(s.distance(), true);
        set_distance(&mut s, nearer);
        assert_eq!(s.distance(), 4.0);
        let back = stepped(s.distance(), false);
        set_distance(&mut s, back);
        assert!((s.distance() - 5.0).abs() < 1e-12);
        set_distance(&mut s, 1e9);
        assert_eq!(s.distance(), *DISTANCE_RANGE.end());
        let mut polar = State::parse("model=polar&polar=10,20,6").unwrap().state;
        set_distance(&mut polar, stepped(6.0, true));
        assert_eq!(polar.to_string(), "model=polar&polar=10,20,4.8", "a short number in the URL");
    }
}
